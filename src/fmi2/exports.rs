//! The exported C functions: 25 common and 9 co-simulation functions of FMI 2.0, each a short
//! forward into [`guard`] and the safe instance (a [`super::unit::Unit`]). The `exports!` macro
//! also records every signature in [`PROTOTYPES`], from which [`c_prototypes`] writes C
//! declarations that a test compiles against the standard's `fmi2FunctionTypes.h` typedefs.

use super::common::Category;
use super::ffi::*;
use super::guard::{Call, Component, free_instance, guard, send, slice, slice_mut, string};
use super::handles::{self, Kind, Object};
use super::panics::Scope;
use super::status::{Fmi2Error, Fmi2Res};
use std::ffi::{CString, c_char};

macro_rules! exports {
    (@ret) => { "void" };
    (@ret $t:ty) => { stringify!($t) };
    ($( $(#[doc = $doc:literal])* $cname:literal => fn $rname:ident ( $($arg:ident : $ty:ty),* $(,)? ) $(-> $ret:ty)? $body:block )*) => {
        $(
            $(#[doc = $doc])*
            ///
            /// # Safety
            /// The FMI 2.0 contract for what cannot be checked: every array and string pointer
            /// is NULL or valid for the sizes given (docs/robustness.md). Instances and FMU
            /// states are handles, checked against the handle table: any value is safe.
            #[unsafe(export_name = $cname)]
            pub unsafe extern "C" fn $rname($($arg: $ty),*) $(-> $ret)? $body
        )*
        /// Every export: (C name, return type, parameter types), types as Rust source text.
        pub const PROTOTYPES: &[(&str, &str, &[&str])] = &[
            $( ($cname, exports!(@ret $($ret)?), &[$(stringify!($ty)),*]) ),*
        ];
    };
}

/// A Rust type of an export, as C (`*const T` → `const T*`, `usize` → `size_t`).
fn c_type(rust: &str) -> String {
    let t = rust.trim();
    if let Some(rest) = t.strip_prefix("*const") {
        format!("const {}*", c_type(rest))
    } else if let Some(rest) = t.strip_prefix("*mut") {
        format!("{}*", c_type(rest))
    } else {
        match t {
            "usize" => "size_t".into(),
            "c_char" => "char".into(),
            other => other.into(),
        }
    }
}

/// C declarations of every export, one per line, in the standard's type names.
pub fn c_prototypes() -> String {
    let mut s = String::new();
    for (name, ret, params) in PROTOTYPES {
        let ps: Vec<String> = params.iter().map(|p| c_type(p)).collect();
        let ps = if ps.is_empty() {
            "void".to_string()
        } else {
            ps.join(", ")
        };
        s.push_str(&format!("{} {name}({ps});\n", c_type(ret)));
    }
    s
}

fn status_of(r: Result<Fmi2Res, Fmi2Error>) -> Result<Fmi2Res, Fmi2Error> {
    r
}

fn instantiate(
    name: Option<String>,
    fmu_type: fmi2Type,
    guid: Option<String>,
    resource: Option<String>,
    functions: Option<fmi2CallbackFunctions>,
    logging_on: bool,
) -> fmi2Component {
    let name = name.unwrap_or_default();
    let logger = functions.and_then(|f| f.logger);
    let env = functions.map_or(std::ptr::null_mut(), |f| f.componentEnvironment);
    let name_c = CString::new(name.replace('\0', "")).unwrap_or_default();
    let fail = |msg: String| {
        send(
            logger,
            env,
            &name_c,
            Category::Error,
            &format!("fmi2Instantiate: {msg}"),
        );
        std::ptr::null_mut()
    };
    if fmu_type != fmi2CoSimulation {
        return fail(format!(
            "fmuType = {fmu_type}: this FMU implements co-simulation (fmi2CoSimulation = 1) only"
        ));
    }
    let Some(guid) = guid else {
        return fail("fmuGUID is NULL".into());
    };
    let resource_dir = resource.as_deref().and_then(super::common::parse_file_uri);
    let served = match super::unit::Served::from_resources(resource_dir.as_deref()) {
        Ok(s) => s,
        Err(e) => return fail(format!("cannot read the FMU's resources: {e}")),
    };
    let mut known = Vec::new();
    for m in served {
        let table = m.table();
        let g = table.guid();
        if g == guid {
            let inst = table.instantiate(&name, g, resource.as_deref(), logging_on);
            let mut comp = Component::new(inst, functions.as_ref());
            comp.flush();
            return match handles::insert(Kind::Instance, Object::Instance(Box::new(comp))) {
                Ok(h) => h.to_raw(),
                Err(_) => fail(format!(
                    "no room for another instance ({} instances and FMU states are alive)",
                    handles::MAX_SLOTS
                )),
            };
        }
        known.push(g);
    }
    fail(format!(
        "fmuGUID {guid} does not match the model description this binary was built with \
         (expected {}); the FMU's modelDescription.xml and binary are out of step",
        known.join(", ")
    ))
}

exports! {
    /// `fmi2GetTypesPlatform`.
    "fmi2GetTypesPlatform" => fn fmi2_get_types_platform() -> *const c_char {
        TYPES_PLATFORM.as_ptr()
    }
    /// `fmi2GetVersion`.
    "fmi2GetVersion" => fn fmi2_get_version() -> *const c_char {
        VERSION.as_ptr()
    }
    /// `fmi2SetDebugLogging`.
    "fmi2SetDebugLogging" => fn fmi2_set_debug_logging(c: fmi2Component, logging_on: fmi2Boolean, n: usize, categories: *const fmi2String) -> fmi2Status {
        guard(c, Call::SetDebugLogging, |i| {
            // SAFETY: `categories` holds `n` strings by the FMI contract.
            let cats = unsafe { slice(categories, n, "categories[]") }?;
            // SAFETY: each entry is NULL or a NUL-terminated string.
            let names: Vec<String> = cats.iter().map(|&p| unsafe { string(p) }.unwrap_or_default()).collect();
            i.set_debug_logging(logging_on != fmi2False, &names)
        })
    }
    /// `fmi2Instantiate`: checks `fmuType` and `fmuGUID`; NULL callbacks, NULL or any `file:`
    /// form of `fmuResourceLocation` are accepted; every string is copied.
    "fmi2Instantiate" => fn fmi2_instantiate(instance_name: fmi2String, fmu_type: fmi2Type, fmu_guid: fmi2String, resource_location: fmi2String, functions: *const fmi2CallbackFunctions, visible: fmi2Boolean, logging_on: fmi2Boolean) -> fmi2Component {
        let _ = visible;
        // SAFETY: each string is NULL or NUL-terminated, `functions` NULL or valid (FMI contract).
        let args = unsafe { (string(instance_name), string(fmu_guid), string(resource_location), functions.as_ref().copied()) };
        let logger = args.3.and_then(|f| f.logger);
        let name = CString::new(args.0.clone().unwrap_or_default().replace('\0', "")).unwrap_or_default();
        let scope = Scope::new(logger.is_some(), &name);
        match scope.run(|| instantiate(args.0, fmu_type, args.1, args.2, args.3, logging_on != fmi2False)) {
            Ok(c) => c,
            Err(what) => {
                let env = args.3.map_or(std::ptr::null_mut(), |f| f.componentEnvironment);
                send(logger, env, &name, Category::Fatal, &format!("fmi2Instantiate: internal error (panic: {what})"));
                std::ptr::null_mut()
            }
        }
    }
    /// `fmi2FreeInstance`: works in every state, also after a panic; frees the instance's FMU
    /// states; a second call, or any value that is not a live instance, does nothing.
    "fmi2FreeInstance" => fn fmi2_free_instance(c: fmi2Component) {
        free_instance(c)
    }
    /// `fmi2SetupExperiment`.
    "fmi2SetupExperiment" => fn fmi2_setup_experiment(c: fmi2Component, tolerance_defined: fmi2Boolean, tolerance: fmi2Real, start_time: fmi2Real, stop_time_defined: fmi2Boolean, stop_time: fmi2Real) -> fmi2Status {
        guard(c, Call::SetupExperiment, |i| i.setup_experiment((tolerance_defined != fmi2False).then_some(tolerance), start_time, (stop_time_defined != fmi2False).then_some(stop_time)))
    }
    /// `fmi2EnterInitializationMode`.
    "fmi2EnterInitializationMode" => fn fmi2_enter_initialization_mode(c: fmi2Component) -> fmi2Status {
        guard(c, Call::EnterInitializationMode, |i| i.enter_initialization_mode())
    }
    /// `fmi2ExitInitializationMode`.
    "fmi2ExitInitializationMode" => fn fmi2_exit_initialization_mode(c: fmi2Component) -> fmi2Status {
        guard(c, Call::ExitInitializationMode, |i| i.exit_initialization_mode())
    }
    /// `fmi2Terminate`.
    "fmi2Terminate" => fn fmi2_terminate(c: fmi2Component) -> fmi2Status {
        guard(c, Call::Terminate, |i| i.terminate())
    }
    /// `fmi2Reset`.
    "fmi2Reset" => fn fmi2_reset(c: fmi2Component) -> fmi2Status {
        guard(c, Call::Reset, |i| i.reset())
    }
    /// `fmi2GetReal`.
    "fmi2GetReal" => fn fmi2_get_real(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Real) -> fmi2Status {
        // SAFETY: `vr` and `value` hold `nvr` elements (FMI contract).
        guard(c, Call::GetReal, |i| i.get_real(unsafe { slice(vr, nvr, "vr[]") }?, unsafe { slice_mut(value, nvr, "value[]") }?))
    }
    /// `fmi2GetInteger`.
    "fmi2GetInteger" => fn fmi2_get_integer(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Integer) -> fmi2Status {
        // SAFETY: `vr` and `value` hold `nvr` elements (FMI contract).
        guard(c, Call::GetInteger, |i| i.get_integer(unsafe { slice(vr, nvr, "vr[]") }?, unsafe { slice_mut(value, nvr, "value[]") }?))
    }
    /// `fmi2GetBoolean`.
    "fmi2GetBoolean" => fn fmi2_get_boolean(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Boolean) -> fmi2Status {
        // SAFETY: `vr` and `value` hold `nvr` elements (FMI contract).
        guard(c, Call::GetBoolean, |i| i.get_boolean(unsafe { slice(vr, nvr, "vr[]") }?, unsafe { slice_mut(value, nvr, "value[]") }?))
    }
    /// `fmi2GetString` (no String variables).
    "fmi2GetString" => fn fmi2_get_string(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2String) -> fmi2Status {
        let _ = value;
        // SAFETY: `vr` holds `nvr` elements (FMI contract).
        guard(c, Call::GetString, |i| i.no_such_type(unsafe { slice(vr, nvr, "vr[]") }?, "String"))
    }
    /// `fmi2SetReal`.
    "fmi2SetReal" => fn fmi2_set_real(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Real) -> fmi2Status {
        // SAFETY: `vr` and `value` hold `nvr` elements (FMI contract).
        guard(c, Call::SetReal, |i| i.set_real(unsafe { slice(vr, nvr, "vr[]") }?, unsafe { slice(value, nvr, "value[]") }?))
    }
    /// `fmi2SetInteger`.
    "fmi2SetInteger" => fn fmi2_set_integer(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Integer) -> fmi2Status {
        // SAFETY: `vr` and `value` hold `nvr` elements (FMI contract).
        guard(c, Call::SetInteger, |i| i.set_integer(unsafe { slice(vr, nvr, "vr[]") }?, unsafe { slice(value, nvr, "value[]") }?))
    }
    /// `fmi2SetBoolean` (the only Boolean variable is an output).
    "fmi2SetBoolean" => fn fmi2_set_boolean(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Boolean) -> fmi2Status {
        let _ = value;
        // SAFETY: `vr` holds `nvr` elements (FMI contract).
        guard(c, Call::SetBoolean, |i| i.set_boolean(unsafe { slice(vr, nvr, "vr[]") }?))
    }
    /// `fmi2SetString` (no String variables).
    "fmi2SetString" => fn fmi2_set_string(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2String) -> fmi2Status {
        let _ = value;
        // SAFETY: `vr` holds `nvr` elements (FMI contract).
        guard(c, Call::SetString, |i| i.no_such_type(unsafe { slice(vr, nvr, "vr[]") }?, "String"))
    }
    /// `fmi2GetFMUstate`: a new state when `*state` is NULL, else over the given one (which
    /// must be this instance's).
    "fmi2GetFMUstate" => fn fmi2_get_fmu_state(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
        // SAFETY: `state` is NULL or points to an fmi2FMUstate (FMI contract).
        guard(c, Call::GetFMUstate, |i| { let out = unsafe { state.as_mut() }.ok_or_else(|| Fmi2Error::error("argument FMUstate is NULL"))?; let s = i.get_state(); i.store_state(out, s) })
    }
    /// `fmi2SetFMUstate`.
    "fmi2SetFMUstate" => fn fmi2_set_fmu_state(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
        guard(c, Call::SetFMUstate, |i| i.with_state(state, |u, s| u.set_state(s)))
    }
    /// `fmi2FreeFMUstate`: frees `*state` and sets it to NULL (NULL: nothing to do).
    "fmi2FreeFMUstate" => fn fmi2_free_fmu_state(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
        // SAFETY: `state` is NULL or points to an fmi2FMUstate (FMI contract).
        guard(c, Call::FreeFMUstate, |i| unsafe { state.as_mut() }.map_or(Ok(Fmi2Res::Ok), |s| i.free_state(s)))
    }
    /// `fmi2SerializedFMUstateSize`.
    "fmi2SerializedFMUstateSize" => fn fmi2_serialized_fmu_state_size(c: fmi2Component, state: fmi2FMUstate, size: *mut usize) -> fmi2Status {
        guard(c, Call::SerializedFMUstateSize, |i| {
            // SAFETY: `size` is NULL or valid for writing (FMI contract).
            let out = unsafe { size.as_mut() }.ok_or_else(|| Fmi2Error::error("argument size is NULL"))?;
            *out = i.with_state(state, |u, s| u.serialize_state(s))?.len();
            Ok(Fmi2Res::Ok)
        })
    }
    /// `fmi2SerializeFMUstate`: writes nothing unless the whole state fits in `size` bytes.
    "fmi2SerializeFMUstate" => fn fmi2_serialize_fmu_state(c: fmi2Component, state: fmi2FMUstate, serialized_state: *mut fmi2Byte, size: usize) -> fmi2Status {
        guard(c, Call::SerializeFMUstate, |i| {
            let bytes = i.with_state(state, |u, s| u.serialize_state(s))?;
            if size < bytes.len() {
                return Err(Fmi2Error::error(format!("buffer of {size} bytes is smaller than the {} bytes of the state", bytes.len())));
            }
            // SAFETY: `serialized_state` holds `size` bytes (FMI contract).
            let out = unsafe { slice_mut(serialized_state.cast::<u8>(), bytes.len(), "serializedState[]") }?;
            out.copy_from_slice(&bytes);
            Ok(Fmi2Res::Ok)
        })
    }
    /// `fmi2DeSerializeFMUstate`: the header (magic, version, GUID), sizes and checksum are
    /// checked before anything is trusted; a new state when `*state` is NULL, else over the
    /// given one.
    "fmi2DeSerializeFMUstate" => fn fmi2_de_serialize_fmu_state(c: fmi2Component, serialized_state: *const fmi2Byte, size: usize, state: *mut fmi2FMUstate) -> fmi2Status {
        guard(c, Call::DeSerializeFMUstate, |i| {
            // SAFETY: `serialized_state` holds `size` bytes (FMI contract).
            let bytes = unsafe { slice(serialized_state.cast::<u8>(), size, "serializedState[]") }?;
            // SAFETY: `state` is NULL or points to an fmi2FMUstate (FMI contract).
            let out = unsafe { state.as_mut() }.ok_or_else(|| Fmi2Error::error("argument FMUstate is NULL"))?;
            let saved = i.deserialize_state(bytes)?;
            i.store_state(out, saved)
        })
    }
    /// `fmi2GetDirectionalDerivative` (not provided: `providesDirectionalDerivative="false"`).
    "fmi2GetDirectionalDerivative" => fn fmi2_get_directional_derivative(c: fmi2Component, v_unknown: *const fmi2ValueReference, n_unknown: usize, v_known: *const fmi2ValueReference, n_known: usize, dv_known: *const fmi2Real, dv_unknown: *mut fmi2Real) -> fmi2Status {
        let _ = (v_unknown, n_unknown, v_known, n_known, dv_known, dv_unknown);
        guard(c, Call::GetDirectionalDerivative, |_| status_of(Err(Fmi2Error::error("not provided (providesDirectionalDerivative=\"false\")"))))
    }
    /// `fmi2SetRealInputDerivatives`: a mechanism's jerk and snap of the motion inputs
    /// (`canInterpolateInputs="true"`); not supported by the bus.
    "fmi2SetRealInputDerivatives" => fn fmi2_set_real_input_derivatives(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, order: *const fmi2Integer, value: *const fmi2Real) -> fmi2Status {
        // SAFETY: `vr`, `order` and `value` hold `nvr` elements (FMI contract).
        guard(c, Call::SetRealInputDerivatives, |i| i.set_real_input_derivatives(unsafe { slice(vr, nvr, "vr[]") }?, unsafe { slice(order, nvr, "order[]") }?, unsafe { slice(value, nvr, "value[]") }?))
    }
    /// `fmi2GetRealOutputDerivatives` of `angle` and `speed`, orders 1 and 2.
    "fmi2GetRealOutputDerivatives" => fn fmi2_get_real_output_derivatives(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, order: *const fmi2Integer, value: *mut fmi2Real) -> fmi2Status {
        // SAFETY: `vr`, `order` and `value` hold `nvr` elements (FMI contract).
        guard(c, Call::GetRealOutputDerivatives, |i| i.get_output_derivatives(unsafe { slice(vr, nvr, "vr[]") }?, unsafe { slice(order, nvr, "order[]") }?, unsafe { slice_mut(value, nvr, "value[]") }?))
    }
    /// `fmi2DoStep`: lands exactly on `currentCommunicationPoint + communicationStepSize`.
    "fmi2DoStep" => fn fmi2_do_step(c: fmi2Component, current_communication_point: fmi2Real, communication_step_size: fmi2Real, no_set_fmu_state_prior_to_current_point: fmi2Boolean) -> fmi2Status {
        let _ = no_set_fmu_state_prior_to_current_point;
        guard(c, Call::DoStep, |i| i.do_step(current_communication_point, communication_step_size))
    }
    /// `fmi2CancelStep` (no asynchronous steps: never legal).
    "fmi2CancelStep" => fn fmi2_cancel_step(c: fmi2Component) -> fmi2Status {
        guard(c, Call::CancelStep, |_| Ok(Fmi2Res::Ok))
    }
    /// `fmi2GetStatus` (no asynchronous steps: fmi2Discard).
    "fmi2GetStatus" => fn fmi2_get_status(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Status) -> fmi2Status {
        let _ = value;
        guard(c, Call::GetStatus, |_| status_of(Err(Fmi2Error::discard(format!("status kind {s} is not available (no asynchronous steps)")))))
    }
    /// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime`.
    "fmi2GetRealStatus" => fn fmi2_get_real_status(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Real) -> fmi2Status {
        guard(c, Call::GetRealStatus, |i| {
            if s != fmi2LastSuccessfulTime {
                return Err(Fmi2Error::discard(format!("status kind {s} is not a Real status")));
            }
            // SAFETY: `value` is NULL or valid for writing (FMI contract).
            let out = unsafe { value.as_mut() }.ok_or_else(|| Fmi2Error::error("argument value is NULL"))?;
            *out = i.last_successful_time();
            Ok(Fmi2Res::Ok)
        })
    }
    /// `fmi2GetIntegerStatus` (none defined by the standard: fmi2Discard).
    "fmi2GetIntegerStatus" => fn fmi2_get_integer_status(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Integer) -> fmi2Status {
        let _ = value;
        guard(c, Call::GetIntegerStatus, |_| status_of(Err(Fmi2Error::discard(format!("status kind {s} is not an Integer status")))))
    }
    /// `fmi2GetBooleanStatus`: `fmi2Terminated` (this FMU never asks to terminate).
    "fmi2GetBooleanStatus" => fn fmi2_get_boolean_status(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Boolean) -> fmi2Status {
        guard(c, Call::GetBooleanStatus, |_| {
            if s != fmi2Terminated {
                return Err(Fmi2Error::discard(format!("status kind {s} is not a Boolean status")));
            }
            // SAFETY: `value` is NULL or valid for writing (FMI contract).
            let out = unsafe { value.as_mut() }.ok_or_else(|| Fmi2Error::error("argument value is NULL"))?;
            *out = fmi2False;
            Ok(Fmi2Res::Ok)
        })
    }
    /// `fmi2GetStringStatus` (no pending steps: fmi2Discard).
    "fmi2GetStringStatus" => fn fmi2_get_string_status(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2String) -> fmi2Status {
        let _ = value;
        guard(c, Call::GetStringStatus, |_| status_of(Err(Fmi2Error::discard(format!("status kind {s} is not available (no asynchronous steps)")))))
    }
}
