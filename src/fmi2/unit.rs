//! What an instance is: the [`Unit`] trait that the exports and the guard dispatch to, and the
//! models a binary can serve ([`Served`] → [`Table`] → an instance).
//!
//! Two units implement it: a mechanism ([`Instance`]: TripleSLE, DoubleHoopTruss) and the
//! spacecraft bus ([`BusInstance`]). What they share — identity, logging, the state checks of
//! the guard, the argument checks of `fmi2SetupExperiment` and `fmi2DoStep`, the envelope of a
//! serialized FMU state — lives in [`super::common`]; the trait's provided methods are the
//! calls that are the same for every unit. A saved FMU state is an [`FmuState`]: a unit
//! refuses another unit's state with `fmi2Error`.

use super::bus_instance::{BusInstance, BusSaved};
use super::common::{Category, Core, LogRecord, State};
use super::description;
use super::instance::{Instance, SavedState};
use super::status::{Fmi2Error, Fmi2Res};
use crate::sim::{Mechanism, MechanismKind};
use crate::variables::VariableTable;
use crate::variables::bus::{self as busvars, BusTable};

/// A saved FMU state (`fmi2FMUstate` points to one).
#[derive(Clone, Debug, PartialEq)]
pub enum FmuState {
    /// Of a mechanism.
    Mechanism(Box<SavedState>),
    /// Of the spacecraft bus.
    Bus(Box<BusSaved>),
}

/// The error for an FMU state of another unit.
pub fn foreign_state() -> Fmi2Error {
    Fmi2Error::error("the FMU state belongs to another model")
}

/// One FMU instance as the exports see it: every FMI 2.0 call that takes an instance.
/// Arguments are Rust values (the guard and the exports convert the C ones); a rejected call
/// returns `Err` and leaves the instance as it was.
pub trait Unit: Send {
    /// Identity and log.
    fn core(&self) -> &Core;
    /// Identity and log, mutable.
    fn core_mut(&mut self) -> &mut Core;
    /// The state of the FMI state machine.
    fn state(&self) -> State;
    /// Marks the instance poisoned (after a caught panic): only `fmi2FreeInstance` remains.
    fn poison(&mut self);

    /// The instance name.
    fn name(&self) -> &str {
        self.core().name()
    }
    /// Queues a log message if its category is on.
    fn push_log(&mut self, category: Category, message: String) {
        self.core_mut().push_log(category, message);
    }
    /// Takes the queued messages.
    fn drain_log(&mut self) -> Vec<LogRecord> {
        self.core_mut().drain_log()
    }
    /// `fmi2SetDebugLogging`.
    fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Result<Fmi2Res, Fmi2Error> {
        self.core_mut().set_debug_logging(on, categories)
    }
    /// `fmi2GetString`/`fmi2SetString` (and the types a unit has no variables of): any value
    /// reference is unknown.
    fn no_such_type(&self, vrs: &[u32], ty: &str) -> Result<Fmi2Res, Fmi2Error> {
        match vrs.first() {
            None => Ok(Fmi2Res::Ok),
            Some(vr) => Err(Fmi2Error::error(format!(
                "no {ty} variable has value reference {vr} (this FMU has no {ty} variables)"
            ))),
        }
    }

    /// `fmi2SetupExperiment`.
    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<Fmi2Res, Fmi2Error>;
    /// `fmi2EnterInitializationMode`.
    fn enter_initialization_mode(&mut self) -> Result<Fmi2Res, Fmi2Error>;
    /// `fmi2ExitInitializationMode`.
    fn exit_initialization_mode(&mut self) -> Result<Fmi2Res, Fmi2Error>;
    /// `fmi2Terminate`.
    fn terminate(&mut self) -> Result<Fmi2Res, Fmi2Error>;
    /// `fmi2Reset`.
    fn reset(&mut self) -> Result<Fmi2Res, Fmi2Error>;
    /// `fmi2GetReal`.
    fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<Fmi2Res, Fmi2Error>;
    /// `fmi2SetReal` (all or nothing).
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<Fmi2Res, Fmi2Error>;
    /// `fmi2GetInteger`.
    fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<Fmi2Res, Fmi2Error>;
    /// `fmi2SetInteger` (all or nothing).
    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<Fmi2Res, Fmi2Error>;
    /// `fmi2GetBoolean`.
    fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<Fmi2Res, Fmi2Error>;
    /// `fmi2SetBoolean` (the values are not needed: no unit has a settable Boolean).
    fn set_boolean(&mut self, vrs: &[u32]) -> Result<Fmi2Res, Fmi2Error>;
    /// `fmi2GetRealOutputDerivatives`.
    fn get_output_derivatives(
        &self,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> Result<Fmi2Res, Fmi2Error>;
    /// `fmi2SetRealInputDerivatives` (all or nothing); by default not supported
    /// (`canInterpolateInputs="false"`).
    fn set_real_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Result<Fmi2Res, Fmi2Error> {
        let _ = (vrs, orders, values);
        Err(Fmi2Error::error(
            "not supported (canInterpolateInputs=\"false\"): inputs are held over each step",
        ))
    }
    /// `fmi2DoStep(tc, h)`.
    fn do_step(&mut self, tc: f64, h: f64) -> Result<Fmi2Res, Fmi2Error>;
    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`.
    fn last_successful_time(&self) -> f64;
    /// `fmi2GetFMUstate`.
    fn get_state(&self) -> FmuState;
    /// `fmi2SetFMUstate`.
    fn set_state(&mut self, s: &FmuState) -> Result<Fmi2Res, Fmi2Error>;
    /// `fmi2SerializeFMUstate` (and its size).
    fn serialize_state(&self, s: &FmuState) -> Result<Vec<u8>, Fmi2Error>;
    /// `fmi2DeSerializeFMUstate`.
    fn deserialize_state(&self, bytes: &[u8]) -> Result<FmuState, Fmi2Error>;
}

impl Unit for Instance {
    fn core(&self) -> &Core {
        &self.core
    }
    fn core_mut(&mut self) -> &mut Core {
        &mut self.core
    }
    fn state(&self) -> State {
        Instance::state(self)
    }
    fn poison(&mut self) {
        Instance::poison(self);
    }
    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<Fmi2Res, Fmi2Error> {
        Instance::setup_experiment(self, tolerance, start, stop)
    }
    fn enter_initialization_mode(&mut self) -> Result<Fmi2Res, Fmi2Error> {
        Instance::enter_initialization_mode(self)
    }
    fn exit_initialization_mode(&mut self) -> Result<Fmi2Res, Fmi2Error> {
        Instance::exit_initialization_mode(self)
    }
    fn terminate(&mut self) -> Result<Fmi2Res, Fmi2Error> {
        Instance::terminate(self)
    }
    fn reset(&mut self) -> Result<Fmi2Res, Fmi2Error> {
        Instance::reset(self)
    }
    fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<Fmi2Res, Fmi2Error> {
        Instance::get_real(self, vrs, out)
    }
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<Fmi2Res, Fmi2Error> {
        Instance::set_real(self, vrs, values)
    }
    fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<Fmi2Res, Fmi2Error> {
        Instance::get_integer(self, vrs, out)
    }
    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<Fmi2Res, Fmi2Error> {
        Instance::set_integer(self, vrs, values)
    }
    fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<Fmi2Res, Fmi2Error> {
        Instance::get_boolean(self, vrs, out)
    }
    fn set_boolean(&mut self, vrs: &[u32]) -> Result<Fmi2Res, Fmi2Error> {
        Instance::set_boolean(self, vrs)
    }
    fn get_output_derivatives(
        &self,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> Result<Fmi2Res, Fmi2Error> {
        Instance::get_output_derivatives(self, vrs, orders, out)
    }
    fn set_real_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Result<Fmi2Res, Fmi2Error> {
        Instance::set_real_input_derivatives(self, vrs, orders, values)
    }
    fn do_step(&mut self, tc: f64, h: f64) -> Result<Fmi2Res, Fmi2Error> {
        Instance::do_step(self, tc, h)
    }
    fn last_successful_time(&self) -> f64 {
        Instance::last_successful_time(self)
    }
    fn get_state(&self) -> FmuState {
        FmuState::Mechanism(Box::new(Instance::get_state(self)))
    }
    fn set_state(&mut self, s: &FmuState) -> Result<Fmi2Res, Fmi2Error> {
        match s {
            FmuState::Mechanism(s) => Instance::set_state(self, s),
            _ => Err(foreign_state()),
        }
    }
    fn serialize_state(&self, s: &FmuState) -> Result<Vec<u8>, Fmi2Error> {
        match s {
            FmuState::Mechanism(s) => Ok(Instance::serialize_state(self, s)),
            _ => Err(foreign_state()),
        }
    }
    fn deserialize_state(&self, bytes: &[u8]) -> Result<FmuState, Fmi2Error> {
        Instance::deserialize_state(self, bytes).map(|s| FmuState::Mechanism(Box::new(s)))
    }
}

/// A model a binary can serve (see [`Served::from_resources`]).
#[derive(Clone, Debug)]
pub enum Served {
    /// A mechanism.
    Mechanism(Box<Mechanism>),
    /// The spacecraft bus.
    Bus,
}

/// The file in an FMU's `resources/` that names the model the FMU is (see [`super`]'s docs).
pub const MODEL_FILE: &str = "model.toml";

/// The file in the `resources/` of an FMU made from a user's mechanism file (SPEC §5): that
/// file, verbatim.
pub const MECHANISM_FILE: &str = "mechanism.toml";

/// Largest [`MODEL_FILE`] read (bytes): the file is a few lines.
const MODEL_FILE_MAX_BYTES: u64 = 64 * 1024;

/// The contents of [`MODEL_FILE`].
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct ModelFile {
    /// The `modelIdentifier` of a built-in model.
    model: String,
    /// N of the double hoop.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    sides: Option<u32>,
}

impl Served {
    /// Every built-in model with its default options: the mechanisms of
    /// [`MechanismKind::ALL`] and the spacecraft bus.
    pub fn all() -> Vec<Served> {
        MechanismKind::ALL
            .iter()
            .map(|k| Served::Mechanism(Box::new(k.mechanism())))
            .chain([Served::Bus])
            .collect()
    }

    /// The models a binary serves for an FMU whose resource directory is `dir`: the mechanism
    /// of its [`MECHANISM_FILE`] (an FMU made from a user's mechanism file), else the built-in
    /// one its [`MODEL_FILE`] names, else (no directory, or neither file) every built-in model.
    /// An unreadable or invalid file is an error whose message names the file.
    pub fn from_resources(dir: Option<&std::path::Path>) -> Result<Vec<Served>, String> {
        let Some(dir) = dir else {
            return Ok(Self::all());
        };
        let mech_path = dir.join(MECHANISM_FILE);
        if let Some(bytes) = read_bounded(&mech_path, crate::sim::MAX_FILE_BYTES as u64)? {
            let origin = format!("resources/{MECHANISM_FILE}");
            let m = Mechanism::from_file_bytes(&bytes, &origin).map_err(|e| e.to_string())?;
            return Ok(vec![Served::Mechanism(Box::new(m))]);
        }
        let path = dir.join(MODEL_FILE);
        let Some(bytes) = read_bounded(&path, MODEL_FILE_MAX_BYTES)? else {
            return Ok(Self::all());
        };
        let text = String::from_utf8_lossy(&bytes);
        let m: ModelFile =
            toml::from_str(&text).map_err(|e| format!("{}: {}", path.display(), one_line(&e)))?;
        let served = match (m.model.as_str(), m.sides) {
            (busvars::MODEL_IDENTIFIER, None) => Served::Bus,
            (id, sides) => {
                let kind = MechanismKind::from_model_identifier(id).ok_or_else(|| {
                    format!(
                        "{}: model {id:?} is not a model of this binary",
                        path.display()
                    )
                })?;
                let kind = match (kind, sides) {
                    (MechanismKind::DoubleHoop { .. }, Some(n)) => MechanismKind::DoubleHoop { n },
                    (k, None) => k,
                    (_, Some(_)) => {
                        return Err(format!(
                            "{}: sides is an option of the double hoop only",
                            path.display()
                        ));
                    }
                };
                Served::Mechanism(Box::new(kind.mechanism()))
            }
        };
        Ok(vec![served])
    }

    /// The text of the [`MODEL_FILE`] that makes a binary serve this built-in model (a
    /// mechanism file's FMU carries its [`MECHANISM_FILE`] instead).
    pub fn model_file(&self) -> String {
        let m = match self {
            Served::Bus => ModelFile {
                model: busvars::MODEL_IDENTIFIER.into(),
                sides: None,
            },
            Served::Mechanism(m) => ModelFile {
                model: m.model_identifier.clone(),
                sides: match m.source {
                    crate::sim::Source::BuiltIn(MechanismKind::DoubleHoop { n }) => Some(n),
                    _ => None,
                },
            },
        };
        let body = toml::to_string(&m).unwrap_or_default();
        format!(
            "# Which model this FMU is: read by its binary at fmi2Instantiate, which then accepts \
             only this model's GUID.\n{body}"
        )
    }

    /// Its variable table.
    pub fn table(self) -> Table {
        match self {
            Served::Mechanism(m) => Table::Mechanism(Box::new(VariableTable::new(*m))),
            Served::Bus => Table::Bus(BusTable::new()),
        }
    }
}

/// The variable table of a served model: what the description, the GUID and a new instance
/// are made from.
#[derive(Clone, Debug)]
pub enum Table {
    /// A mechanism's.
    Mechanism(Box<VariableTable>),
    /// The bus's.
    Bus(BusTable),
}

impl Table {
    /// `modelIdentifier`.
    pub fn model_identifier(&self) -> &str {
        match self {
            Table::Mechanism(t) => &t.mechanism.model_identifier,
            Table::Bus(_) => busvars::MODEL_IDENTIFIER,
        }
    }

    /// `modelDescription.xml`.
    pub fn render(&self) -> String {
        match self {
            Table::Mechanism(t) => description::render(t.as_ref()),
            Table::Bus(t) => description::render(t),
        }
    }

    /// The GUID.
    pub fn guid(&self) -> String {
        match self {
            Table::Mechanism(t) => description::guid(t.as_ref()),
            Table::Bus(t) => description::guid(t),
        }
    }

    /// A new instance (state Instantiated) of this table, whose description has `guid`.
    pub fn instantiate(
        self,
        name: &str,
        guid: String,
        resource_location: Option<&str>,
        logging_on: bool,
    ) -> Box<dyn Unit> {
        match self {
            Table::Mechanism(t) => Box::new(Instance::with_table(
                name,
                *t,
                guid,
                resource_location,
                logging_on,
            )),
            Table::Bus(t) => Box::new(BusInstance::with_table(
                name,
                t,
                guid,
                resource_location,
                logging_on,
            )),
        }
    }
}

/// The contents of `path`, `None` if it does not exist; an error if it cannot be read or has
/// more than `limit` bytes (at most `limit + 1` bytes are read).
fn read_bounded(path: &std::path::Path, limit: u64) -> Result<Option<Vec<u8>>, String> {
    let f = match std::fs::File::open(path) {
        Ok(f) => f,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
        Err(e) => return Err(format!("{}: {e}", path.display())),
    };
    let mut bytes = Vec::new();
    std::io::Read::read_to_end(&mut std::io::Read::take(f, limit + 1), &mut bytes)
        .map_err(|e| format!("{}: {e}", path.display()))?;
    if bytes.len() as u64 > limit {
        return Err(format!(
            "{}: larger than the {limit} bytes this file may have",
            path.display()
        ));
    }
    Ok(Some(bytes))
}

/// A TOML error on one line.
fn one_line(e: &toml::de::Error) -> String {
    e.to_string()
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_model_file_names_one_model_and_reads_back() {
        let dir = std::env::temp_dir().join(format!("screwfmu-model-file-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let hoop = Served::Mechanism(Box::new(MechanismKind::DoubleHoop { n: 7 }.mechanism()));
        for s in [hoop, Served::Bus] {
            std::fs::write(dir.join(MODEL_FILE), s.model_file()).unwrap();
            let back = Served::from_resources(Some(&dir)).unwrap();
            assert_eq!(back.len(), 1);
            assert_eq!(back[0].clone().table().guid(), s.clone().table().guid());
        }
        std::fs::write(dir.join(MODEL_FILE), "model = \"Nope\"\n").unwrap();
        let e = Served::from_resources(Some(&dir)).unwrap_err();
        assert!(e.contains("\"Nope\" is not a model"), "{e}");
        std::fs::write(dir.join(MODEL_FILE), "model = \"TripleSLE\"\nsides = 3\n").unwrap();
        assert!(Served::from_resources(Some(&dir)).is_err());
        std::fs::write(dir.join(MODEL_FILE), "model = 3").unwrap();
        let e = Served::from_resources(Some(&dir)).unwrap_err();
        assert!(!e.contains('\n'), "{e}");
        std::fs::remove_file(dir.join(MODEL_FILE)).unwrap();
        assert_eq!(Served::from_resources(Some(&dir)).unwrap().len(), 3);
        let _ = std::fs::remove_dir_all(dir);
    }
}
