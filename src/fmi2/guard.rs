//! The one way into an instance from C: null check, state mask, `catch_unwind`, status
//! mapping, poisoning, and delivery of the queued log records to the importer's logger.

use super::common::{Category, State};
use super::ffi::*;
use super::status::{Fmi2Error, Fmi2Res, Severity, to_status};
use super::unit::Unit;
use std::ffi::{CStr, CString, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};

/// What `fmi2Component` points to: the safe instance (a mechanism or the bus, see
/// [`super::unit`]) and the importer's logger.
pub struct Component {
    logger: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    name_c: CString,
    /// The safe instance.
    pub inst: Box<dyn Unit>,
}

impl Component {
    /// Wraps `inst` with the importer's callbacks (copied; `functions` may be NULL).
    pub fn new(inst: Box<dyn Unit>, functions: Option<&fmi2CallbackFunctions>) -> Self {
        Self {
            logger: functions.and_then(|f| f.logger),
            env: functions.map_or(std::ptr::null_mut(), |f| f.componentEnvironment),
            name_c: to_cstring(inst.name()),
            inst,
        }
    }

    /// Sends every queued record to the logger (or drops them when there is none).
    pub fn flush(&mut self) {
        let records = self.inst.drain_log();
        for r in records {
            send(self.logger, self.env, &self.name_c, r.category, &r.message);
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

/// The FMI 2.0 functions that take an instance, for the state mask and the log lines.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[allow(missing_docs)]
pub enum Call {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

impl Call {
    /// The C function's name.
    pub fn name(self) -> &'static str {
        use Call::*;
        match self {
            SetDebugLogging => "fmi2SetDebugLogging",
            FreeInstance => "fmi2FreeInstance",
            SetupExperiment => "fmi2SetupExperiment",
            EnterInitializationMode => "fmi2EnterInitializationMode",
            ExitInitializationMode => "fmi2ExitInitializationMode",
            Terminate => "fmi2Terminate",
            Reset => "fmi2Reset",
            GetReal => "fmi2GetReal",
            GetInteger => "fmi2GetInteger",
            GetBoolean => "fmi2GetBoolean",
            GetString => "fmi2GetString",
            SetReal => "fmi2SetReal",
            SetInteger => "fmi2SetInteger",
            SetBoolean => "fmi2SetBoolean",
            SetString => "fmi2SetString",
            GetFMUstate => "fmi2GetFMUstate",
            SetFMUstate => "fmi2SetFMUstate",
            FreeFMUstate => "fmi2FreeFMUstate",
            SerializedFMUstateSize => "fmi2SerializedFMUstateSize",
            SerializeFMUstate => "fmi2SerializeFMUstate",
            DeSerializeFMUstate => "fmi2DeSerializeFMUstate",
            GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
            SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
            GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
            DoStep => "fmi2DoStep",
            CancelStep => "fmi2CancelStep",
            GetStatus => "fmi2GetStatus",
            GetRealStatus => "fmi2GetRealStatus",
            GetIntegerStatus => "fmi2GetIntegerStatus",
            GetBooleanStatus => "fmi2GetBooleanStatus",
            GetStringStatus => "fmi2GetStringStatus",
        }
    }

    /// Whether the call is legal in state `s`: the Reference FMUs' `MASK_fmi2*` table for
    /// co-simulation (StepInProgress and StepCanceled never occur here; a poisoned instance
    /// only accepts `fmi2FreeInstance`).
    pub fn allowed(self, s: State) -> bool {
        use Call::*;
        use State::*;
        if s == Fatal {
            return self == FreeInstance;
        }
        let any = matches!(
            s,
            Instantiated | InitializationMode | StepComplete | StepFailed | Terminated | Error
        );
        match self {
            SetDebugLogging
            | FreeInstance
            | Reset
            | GetFMUstate
            | SetFMUstate
            | FreeFMUstate
            | SerializedFMUstateSize
            | SerializeFMUstate
            | DeSerializeFMUstate => any,
            SetupExperiment | EnterInitializationMode => s == Instantiated,
            ExitInitializationMode => s == InitializationMode,
            Terminate => matches!(s, StepComplete | StepFailed),
            GetReal | GetInteger | GetBoolean | GetString | GetDirectionalDerivative => matches!(
                s,
                InitializationMode | StepComplete | StepFailed | Terminated | Error
            ),
            SetReal | SetInteger | SetBoolean | SetString | SetRealInputDerivatives => {
                matches!(s, Instantiated | InitializationMode | StepComplete)
            }
            GetRealOutputDerivatives => {
                matches!(s, StepComplete | StepFailed | Terminated | Error)
            }
            DoStep => s == StepComplete,
            CancelStep => false,
            GetStatus | GetRealStatus | GetIntegerStatus | GetBooleanStatus | GetStringStatus => {
                matches!(s, StepComplete | StepFailed | Terminated)
            }
        }
    }
}

/// Runs `f` on the instance behind `c`: see the module docs.
pub fn guard<F>(c: fmi2Component, call: Call, f: F) -> fmi2Status
where
    F: FnOnce(&mut dyn Unit) -> Result<Fmi2Res, Fmi2Error>,
{
    if c.is_null() {
        return fmi2Error;
    }
    // SAFETY: a non-null fmi2Component is, by the FMI 2.0 contract, a pointer returned by our
    // fmi2Instantiate (a `Box<Component>`) and not yet passed to fmi2FreeInstance, and an
    // importer does not call one instance from two threads at the same time.
    let comp = unsafe { &mut *c.cast::<Component>() };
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
        comp.flush();
        return fmi2Error;
    }
    let r = catch_unwind(AssertUnwindSafe(|| f(comp.inst.as_mut())));
    let status = match r {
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
        Err(payload) => {
            let what = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic payload".into());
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
    };
    comp.flush();
    status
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

    #[test]
    fn a_panic_is_fatal_and_poisons_but_free_still_works() {
        let inst = Instance::new("t", MechanismKind::TripleSle.mechanism(), None, false);
        let c = Box::into_raw(Box::new(Component::new(Box::new(inst), None)))
            .cast::<std::ffi::c_void>();
        let s = guard(c, Call::DoStep, |_| panic!("injected"));
        // DoStep is not allowed in Instantiated: the mask answers before the closure runs.
        assert_eq!(s, fmi2Error);
        let s = guard(c, Call::SetupExperiment, |_| panic!("injected"));
        assert_eq!(s, fmi2Fatal);
        let s = guard(c, Call::Reset, |i| i.reset());
        assert_eq!(s, fmi2Error);
        assert!(Call::FreeInstance.allowed(State::Fatal));
        // SAFETY: `c` came from Box::into_raw above and is freed once.
        drop(unsafe { Box::from_raw(c.cast::<Component>()) });
    }

    #[test]
    fn null_component_is_an_error() {
        assert_eq!(
            guard(std::ptr::null_mut(), Call::Reset, |i| i.reset()),
            fmi2Error
        );
    }
}
