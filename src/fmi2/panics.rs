//! Where a panic's message goes: to the logger of the instance whose call panicked.
//!
//! Every export runs its work inside [`Scope::run`], which notes on the current thread (a
//! thread-local, for the duration of the call only) that a call is in progress and whether the
//! host gave it a logger. The panic hook that this library installs (once, in its own copy of
//! std, chaining to the hook it replaces) reads that note:
//! - inside a call with a logger: the message and its location are kept in the scope, and the
//!   guard sends them to the instance's logger with status `fmi2Fatal` once the panic is caught
//!   (after the instance's lock is released, like every log record);
//! - inside a call without a logger: the message goes to stderr, the only place left;
//! - outside any call of ours (a Rust host's own panics, when this crate is linked as an rlib):
//!   the previous hook, untouched.
//!
//! This is no global mutable state beyond the handle table: the hook is std's, set once and
//! never changed; what it reads is per thread and lives exactly as long as one call (a pointer
//! to the call's own stack frame, cleared when the call returns, also by unwinding).

use std::cell::Cell;
use std::ffi::CStr;
use std::io::Write as _;
use std::panic::{AssertUnwindSafe, PanicHookInfo, catch_unwind};
use std::sync::{Once, OnceLock};

/// One FMI call in progress on this thread.
pub struct Scope<'a> {
    logger_known: bool,
    name: &'a CStr,
    message: Cell<Option<String>>,
}

thread_local! {
    /// The scope of the call in progress on this thread, if any.
    static CURRENT: Cell<*const Scope<'static>> = const { Cell::new(std::ptr::null()) };
}

/// Restores the previous scope on drop (also when a panic unwinds through it).
struct Restore(*const Scope<'static>);

impl Drop for Restore {
    fn drop(&mut self) {
        CURRENT.with(|c| c.set(self.0));
    }
}

impl<'a> Scope<'a> {
    /// A scope for a call on the instance `name`, whose host gave (`logger_known`) a logger.
    pub fn new(logger_known: bool, name: &'a CStr) -> Self {
        install();
        Self {
            logger_known,
            name,
            message: Cell::new(None),
        }
    }

    /// Runs `f` with this scope current and catches a panic; `Err` holds the panic's message
    /// (with its location when the hook saw it).
    pub fn run<R>(&self, f: impl FnOnce() -> R) -> Result<R, String> {
        // The lifetime is erased: the pointer never outlives this call (see `install`).
        let me: *const Scope<'_> = self;
        let previous = CURRENT.with(|c| c.replace(me.cast()));
        let restore = Restore(previous);
        let r = catch_unwind(AssertUnwindSafe(f));
        drop(restore);
        r.map_err(|payload| {
            self.message.take().unwrap_or_else(|| {
                payload
                    .downcast_ref::<&str>()
                    .map(|s| s.to_string())
                    .or_else(|| payload.downcast_ref::<String>().cloned())
                    .unwrap_or_else(|| "unknown panic payload".into())
            })
        })
    }
}

fn describe(info: &PanicHookInfo<'_>) -> String {
    let payload = info.payload();
    let what = payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic payload".into());
    match info.location() {
        Some(l) => format!("{what} (at {}:{})", l.file(), l.line()),
        None => what,
    }
}

type Hook = Box<dyn Fn(&PanicHookInfo<'_>) + Sync + Send + 'static>;

/// The hook this library's hook replaced (std's default one in the FMU binary).
static PREVIOUS: OnceLock<Hook> = OnceLock::new();

/// Installs the hook (idempotent). The hook captures nothing, so its box allocates nothing,
/// and std's default hook is a zero-sized box too: nothing is left behind when a host
/// unloads the library.
fn install() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let _ = PREVIOUS.set(std::panic::take_hook());
        std::panic::set_hook(Box::new(|info| {
            let scope = CURRENT.with(Cell::get);
            if scope.is_null() {
                if let Some(previous) = PREVIOUS.get() {
                    previous(info);
                }
                return;
            }
            // SAFETY: a non-null CURRENT points to the `Scope` of a call in progress on this
            // thread: `Scope::run` sets it from `&self` and resets it before returning (also
            // when unwinding), and the hook runs on the panicking thread, before unwinding.
            let scope = unsafe { &*scope };
            let msg = describe(info);
            if scope.logger_known {
                scope.message.set(Some(msg));
            } else {
                // No logger: stderr is the only place the message can go (a failed write is
                // ignored: a panic in the hook would abort the host).
                let _ = writeln!(
                    std::io::stderr(),
                    "{}: internal error (panic): {msg}",
                    scope.name.to_string_lossy()
                );
                scope.message.set(Some(msg));
            }
        }));
    });
}
