//! The one way into an instance from C: handle check (the [`super::handles`] table), state
//! mask, `catch_unwind` (with the panic's message routed to the logger, [`super::panics`]),
//! status mapping, poisoning, and delivery of the queued log records to the importer's
//! logger (after the instance's slot is unlocked, so a logger may call the FMU again).

pub use super::call::Call;
use super::common::{Category, LogRecord, State};
use super::ffi::*;
use super::handles::{self, Handle, Invalid, Kind, Locked, Object};
use super::panics::Scope;
use super::status::{Fmi2Error, Fmi2Res, Severity, to_status};
use super::unit::{FmuState, Unit};
use std::ffi::{CStr, CString, c_char};
use std::ops::{Deref, DerefMut};

/// What an instance handle names in the table: the safe instance (a mechanism or the bus, see
/// [`super::unit`]), the importer's logger, and the FMU states the instance saved.
pub struct Component {
    logger: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    name_c: CString,
    /// The FMU states this instance saved and has not freed (freed with it).
    states: Vec<Handle>,
    /// The safe instance.
    pub inst: Box<dyn Unit>,
}

// SAFETY: `env` is the importer's opaque value, never dereferenced here, only passed back to
// the importer's own logger; FMI 2.0 lets an importer call an instance from any thread (one
// call at a time, which the handle table's slot lock enforces), so the logger and its
// environment are the importer's to make callable from whichever thread calls. Every other
// field is Send (`Unit: Send`).
unsafe impl Send for Component {}

impl Component {
    /// Wraps `inst` with the importer's callbacks (copied; `functions` may be NULL).
    pub fn new(inst: Box<dyn Unit>, functions: Option<&fmi2CallbackFunctions>) -> Self {
        Self {
            logger: functions.and_then(|f| f.logger),
            env: functions.map_or(std::ptr::null_mut(), |f| f.componentEnvironment),
            name_c: to_cstring(inst.name()),
            states: Vec::new(),
            inst,
        }
    }

    /// The queued records with what is needed to send them, to be sent once the instance is
    /// unlocked (`None` when there is nothing to send).
    fn outbox(&mut self) -> Option<Outbox> {
        let records = self.inst.drain_log();
        if records.is_empty() || self.logger.is_none() {
            return None;
        }
        Some(Outbox {
            logger: self.logger,
            env: self.env,
            name: self.name_c.clone(),
            records,
        })
    }

    /// Sends every queued record to the logger now (or drops them when there is none).
    pub fn flush(&mut self) {
        if let Some(o) = self.outbox() {
            o.send();
        }
    }
}

/// Log records on their way to the logger.
struct Outbox {
    logger: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    name: CString,
    records: Vec<LogRecord>,
}

impl Outbox {
    fn send(self) {
        for r in self.records {
            send(self.logger, self.env, &self.name, r.category, &r.message);
        }
    }
}

fn to_cstring(s: &str) -> CString {
    CString::new(s.replace('\0', "\\0")).unwrap_or_default()
}

/// Calls `logger` with format `"%s"` and `message` as its argument (never user text as a
/// format string).
pub(crate) fn send(
    logger: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    name: &CStr,
    category: Category,
    message: &str,
) {
    let Some(log) = logger else { return };
    let (status, cat) = match category {
        Category::Events => (fmi2OK, c"logEvents"),
        Category::Warning => (fmi2Warning, c"logStatusWarning"),
        Category::Discard => (fmi2Discard, c"logStatusDiscard"),
        Category::Error => (fmi2Error, c"logStatusError"),
        Category::Fatal => (fmi2Fatal, c"logStatusFatal"),
    };
    let msg = to_cstring(message);
    // SAFETY: `log` is the importer's fmi2CallbackLogger, called as the standard prescribes:
    // every string is NUL-terminated and lives for the call, and the variadic argument matches
    // the "%s" format.
    unsafe {
        log(
            env,
            name.as_ptr(),
            status,
            cat.as_ptr(),
            c"%s".as_ptr(),
            msg.as_ptr(),
        )
    };
}

/// The instance of one call as the exports' closures see it: the unit (through `Deref`), and
/// the FMU states it saved, which only it may use.
pub struct Inst<'a> {
    unit: &'a mut (dyn Unit + 'static),
    me: Handle,
    states: &'a mut Vec<Handle>,
}

impl Deref for Inst<'_> {
    type Target = dyn Unit;
    fn deref(&self) -> &Self::Target {
        &*self.unit
    }
}

impl DerefMut for Inst<'_> {
    fn deref_mut(&mut self) -> &mut Self::Target {
        &mut *self.unit
    }
}

fn state_error(why: Invalid) -> Fmi2Error {
    Fmi2Error::error(why.describe(Kind::State))
}

impl Inst<'_> {
    /// Locks the FMU state `s`, which must be one this instance saved and has not freed.
    fn own_state(&self, s: fmi2FMUstate) -> Result<Locked, Fmi2Error> {
        let h = Handle::from_raw(s, Kind::State).map_err(state_error)?;
        let mut locked = handles::lock_nested(h, self.me).map_err(state_error)?;
        match locked.object() {
            Object::State { owner, .. } if *owner == self.me => Ok(locked),
            _ => Err(Fmi2Error::error(
                "the fmi2FMUstate belongs to another instance (an FMU state can only be used \
                 with the instance that saved it)",
            )),
        }
    }

    /// Runs `f` on this instance and its saved FMU state `s`.
    pub fn with_state<R>(
        &mut self,
        s: fmi2FMUstate,
        f: impl FnOnce(&mut dyn Unit, &mut FmuState) -> Result<R, Fmi2Error>,
    ) -> Result<R, Fmi2Error> {
        let mut locked = self.own_state(s)?;
        match locked.object() {
            Object::State { state, .. } => f(&mut *self.unit, state),
            _ => Err(state_error(Invalid::NeverIssued)),
        }
    }

    /// Stores `state` into the host's `*out`: a new FMU state when `*out` is NULL, else over
    /// the one `*out` names (which must be this instance's).
    pub fn store_state(
        &mut self,
        out: &mut fmi2FMUstate,
        state: FmuState,
    ) -> Result<Fmi2Res, Fmi2Error> {
        if !out.is_null() {
            return self.with_state(*out, |_, s| {
                *s = state;
                Ok(Fmi2Res::Ok)
            });
        }
        let object = Object::State {
            owner: self.me,
            state,
        };
        let h = handles::insert(Kind::State, object).map_err(|_| {
            Fmi2Error::error(format!(
                "no room for another FMU state ({} instances and states are alive); free some",
                handles::MAX_SLOTS
            ))
        })?;
        self.states.push(h);
        *out = h.to_raw();
        Ok(Fmi2Res::Ok)
    }

    /// Frees the FMU state `*out` (NULL: nothing to do) and sets `*out` to NULL.
    pub fn free_state(&mut self, out: &mut fmi2FMUstate) -> Result<Fmi2Res, Fmi2Error> {
        if out.is_null() {
            return Ok(Fmi2Res::Ok);
        }
        let h = Handle::from_raw(*out, Kind::State).map_err(state_error)?;
        drop(self.own_state(*out)?.take());
        self.states.retain(|k| *k != h);
        *out = std::ptr::null_mut();
        Ok(Fmi2Res::Ok)
    }
}

/// Runs `f` on the instance behind `c`: see the module docs. A handle that is not a live
/// instance of this FMU is an error, logged when the handle names a state whose instance is
/// alive (its logger is then known), silent otherwise (no logger is known).
pub fn guard<F>(c: fmi2Component, call: Call, f: F) -> fmi2Status
where
    F: FnOnce(&mut Inst<'_>) -> Result<Fmi2Res, Fmi2Error>,
{
    let me = match Handle::from_raw(c, Kind::Instance) {
        Ok(h) => h,
        Err(why) => {
            if why == Invalid::WrongKind {
                log_through_owner(c, call);
            }
            return fmi2Error;
        }
    };
    let Ok(mut locked) = handles::lock(me) else {
        return fmi2Error;
    };
    let Object::Instance(comp) = locked.object() else {
        return fmi2Error;
    };
    let status = run_locked(comp, me, call, f);
    let outbox = comp.outbox();
    drop(locked);
    if let Some(o) = outbox {
        o.send();
    }
    status
}

/// The guard's work on a locked instance: state mask, the call, its status and log lines.
fn run_locked<F>(comp: &mut Component, me: Handle, call: Call, f: F) -> fmi2Status
where
    F: FnOnce(&mut Inst<'_>) -> Result<Fmi2Res, Fmi2Error>,
{
    let state = comp.inst.state();
    if !call.allowed(state) {
        let msg = if state == State::Fatal {
            format!(
                "{}: the instance is unusable after an internal error; only fmi2FreeInstance is \
                 allowed",
                call.name()
            )
        } else {
            format!("{}: not allowed in state {state:?}", call.name())
        };
        comp.inst.push_log(Category::Error, msg);
        return fmi2Error;
    }
    let scope = Scope::new(comp.logger.is_some(), &comp.name_c);
    let mut inst = Inst {
        unit: comp.inst.as_mut(),
        me,
        states: &mut comp.states,
    };
    match scope.run(|| f(&mut inst)) {
        Ok(res) => {
            if let Err(e) = &res {
                let cat = match e.severity {
                    Severity::Discard => Category::Discard,
                    Severity::Error => Category::Error,
                    Severity::Fatal => Category::Fatal,
                };
                comp.inst
                    .push_log(cat, format!("{}: {}", call.name(), e.message));
                if e.severity == Severity::Fatal {
                    comp.inst.poison();
                }
            }
            to_status(&res)
        }
        Err(what) => {
            comp.inst.poison();
            comp.inst.push_log(
                Category::Fatal,
                format!(
                    "{}: internal error (panic: {what}); the instance is unusable, free it",
                    call.name()
                ),
            );
            fmi2Fatal
        }
    }
}

/// An FMU state given where an instance belongs: logged through the logger of the instance
/// that saved it, if it is alive.
fn log_through_owner(c: fmi2Component, call: Call) {
    let Ok(h) = Handle::from_raw(c, Kind::State) else {
        return;
    };
    let owner = match handles::lock(h) {
        Ok(mut l) => match l.object() {
            Object::State { owner, .. } => *owner,
            _ => return,
        },
        Err(_) => return,
    };
    let Ok(mut locked) = handles::lock(owner) else {
        return;
    };
    let Object::Instance(comp) = locked.object() else {
        return;
    };
    comp.inst.push_log(
        Category::Error,
        format!(
            "{}: the fmi2Component is an FMU state of this instance, not an instance",
            call.name()
        ),
    );
    let outbox = comp.outbox();
    drop(locked);
    if let Some(o) = outbox {
        o.send();
    }
}

/// `fmi2FreeInstance`: removes the instance from the table (its handle is freed from now on),
/// frees the FMU states it saved, and drops it (a panic while dropping is caught and logged).
/// Anything but a live instance handle is ignored (the function returns nothing).
pub fn free_instance(c: fmi2Component) {
    let Ok(me) = Handle::from_raw(c, Kind::Instance) else {
        return;
    };
    let Ok(locked) = handles::lock(me) else {
        return;
    };
    let Object::Instance(mut comp) = locked.take() else {
        return;
    };
    let mut states = Vec::new();
    for h in std::mem::take(&mut comp.states) {
        // Blocking is safe here: no instance slot is held any more.
        if let Ok(mut l) = handles::lock(h)
            && matches!(l.object(), Object::State { owner, .. } if *owner == me)
        {
            states.push(l.take());
        }
    }
    let name = comp.name_c.clone();
    let scope = Scope::new(comp.logger.is_some(), &name);
    if let Err(what) = scope.run(move || drop(states)) {
        comp.inst.push_log(
            Category::Fatal,
            format!("fmi2FreeInstance: internal error (panic: {what}) while freeing FMU states"),
        );
    }
    let outbox = comp.outbox();
    let (logger, env) = (comp.logger, comp.env);
    let dropped = scope.run(move || drop(comp));
    if let Some(o) = outbox {
        o.send();
    }
    if let Err(what) = dropped {
        let msg = format!("fmi2FreeInstance: internal error (panic: {what}) while freeing");
        send(logger, env, &name, Category::Fatal, &msg);
    }
}

/// `n` elements at `p` as a slice; NULL is an error unless `n == 0`.
///
/// # Safety
/// When `n > 0` and `p` is not NULL, `p` must point to `n` initialized values valid for the
/// returned lifetime (the importer's arrays for the duration of the call).
pub unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], Fmi2Error> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(Fmi2Error::error(format!("argument {what} is NULL")));
    }
    // SAFETY: non-null, and the caller guarantees `n` valid elements.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// `n` writable elements at `p`; NULL is an error unless `n == 0`.
///
/// # Safety
/// As [`slice`], for writing, and not aliased during the call.
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], Fmi2Error> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(Fmi2Error::error(format!("argument {what} is NULL")));
    }
    // SAFETY: non-null, and the caller guarantees `n` writable, unaliased elements.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// A C string copied into a `String` (lossy UTF-8); `None` for NULL.
///
/// # Safety
/// `p` must be NULL or point to a NUL-terminated string.
pub unsafe fn string(p: *const c_char) -> Option<String> {
    if p.is_null() {
        return None;
    }
    // SAFETY: non-null and NUL-terminated by the caller's contract.
    Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::instance::Instance;
    use crate::sim::MechanismKind;

    fn new_instance() -> fmi2Component {
        let inst = Instance::new("t", MechanismKind::TripleSle.mechanism(), None, false);
        let comp = Box::new(Component::new(Box::new(inst), None));
        match handles::insert(Kind::Instance, Object::Instance(comp)) {
            Ok(h) => h.to_raw(),
            Err(_) => panic!("table full"),
        }
    }

    #[test]
    fn a_panic_is_fatal_and_poisons_but_free_still_works() {
        let c = new_instance();
        let s = guard(c, Call::DoStep, |_| panic!("injected"));
        // DoStep is not allowed in Instantiated: the mask answers before the closure runs.
        assert_eq!(s, fmi2Error);
        let s = guard(c, Call::SetupExperiment, |_| panic!("injected"));
        assert_eq!(s, fmi2Fatal);
        let s = guard(c, Call::Reset, |i| i.reset());
        assert_eq!(s, fmi2Error);
        assert!(Call::FreeInstance.allowed(State::Fatal));
        free_instance(c);
        assert_eq!(guard(c, Call::Reset, |i| i.reset()), fmi2Error, "freed");
        free_instance(c);
    }

    #[test]
    fn null_component_is_an_error() {
        assert_eq!(
            guard(std::ptr::null_mut(), Call::Reset, |i| i.reset()),
            fmi2Error
        );
    }

    #[test]
    fn states_are_freed_with_their_instance_and_only_usable_by_it() {
        let (a, b) = (new_instance(), new_instance());
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        let save = |c, s: &mut fmi2FMUstate| {
            guard(c, Call::GetFMUstate, |i| {
                let st = i.get_state();
                i.store_state(s, st)
            })
        };
        assert_eq!(save(a, &mut s), fmi2OK);
        assert!(!s.is_null());
        let restore = |c, s| {
            guard(c, Call::SetFMUstate, |i| {
                i.with_state(s, |u, st| u.set_state(st))
            })
        };
        assert_eq!(restore(a, s), fmi2OK);
        assert_eq!(restore(b, s), fmi2Error, "another instance's state");
        assert_eq!(restore(a, a), fmi2Error, "an instance as a state");
        assert_eq!(
            guard(s, Call::Reset, |i| i.reset()),
            fmi2Error,
            "a state as an instance"
        );
        free_instance(a);
        assert_eq!(restore(b, s), fmi2Error, "freed with its instance");
        let mut t: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(save(b, &mut t), fmi2OK);
        let mut copy = t;
        let free = |c, s: &mut fmi2FMUstate| guard(c, Call::FreeFMUstate, |i| i.free_state(s));
        assert_eq!(free(b, &mut t), fmi2OK);
        assert!(t.is_null());
        assert_eq!(free(b, &mut copy), fmi2Error, "double free");
        assert_eq!(free(b, &mut t), fmi2OK, "NULL: nothing to do");
        free_instance(b);
    }

    #[test]
    fn a_call_in_progress_blocks_neither_other_instances_nor_itself_but_serializes_its_own() {
        use std::sync::mpsc::channel;
        use std::time::Duration;
        let (a, b) = (new_instance(), new_instance());
        // Handles are plain integers to the host: send them across threads as such.
        let (ua, ub) = (a.addr(), b.addr());
        let raw = |u: usize| std::ptr::without_provenance_mut::<std::ffi::c_void>(u);
        let (inside_tx, inside_rx) = channel();
        let (go_tx, go_rx) = channel::<()>();
        let long = std::thread::spawn(move || {
            guard(raw(ua), Call::Reset, |i| {
                inside_tx.send(()).ok();
                // Hold instance a until the other thread is done (or 10 s passed).
                go_rx.recv_timeout(Duration::from_secs(10)).ok();
                i.reset()
            })
        });
        inside_rx.recv_timeout(Duration::from_secs(10)).ok();
        // Another instance: not blocked by the call in progress on a.
        let (done_tx, done_rx) = channel();
        std::thread::spawn(move || done_tx.send(guard(raw(ub), Call::Reset, |i| i.reset())));
        assert_eq!(
            done_rx.recv_timeout(Duration::from_secs(10)),
            Ok(fmi2OK),
            "a call on another instance waited for a's call"
        );
        // The same instance from a third thread: waits for a's call to end, then runs.
        let (same_tx, same_rx) = channel();
        std::thread::spawn(move || same_tx.send(guard(raw(ua), Call::Reset, |i| i.reset())));
        assert!(
            same_rx.recv_timeout(Duration::from_millis(200)).is_err(),
            "two calls on one instance ran at once"
        );
        go_tx.send(()).ok();
        assert_eq!(long.join().ok(), Some(fmi2OK));
        assert_eq!(same_rx.recv_timeout(Duration::from_secs(10)), Ok(fmi2OK));
        free_instance(a);
        free_instance(b);
    }
}
