//! `modelDescription.xml`, rendered from a variable table (pure: no IO): any table that
//! implements [`Describe`], the mechanisms' [`VariableTable`] and the spacecraft bus's
//! [`BusTable`], through the same code.
//!
//! The GUID is a 128-bit hash (two independent FNV-1a 64 hashes) of the description rendered
//! with an empty `guid` attribute, so that any change of the table, the capabilities or the
//! crate version gives another GUID, and a stale binary fails at `fmi2Instantiate`.

use crate::variables::bus::{self as busvars, BusTable};
use crate::variables::{
    Causality, Initial, UNITS, UnitDef, VarType, Variability, Variable, VariableTable,
};
use std::fmt::Write as _;

/// The log categories declared in `<LogCategories>` (name, description). The FMU logs each
/// message under one of them; `fmi2SetDebugLogging` switches them, except errors and fatal
/// errors, which are always logged.
pub const LOG_CATEGORIES: [(&str, &str); 5] = [
    (
        "logEvents",
        "Initialization, mobility and state-machine events",
    ),
    ("logStatusWarning", "Messages with status fmi2Warning"),
    ("logStatusDiscard", "Messages with status fmi2Discard"),
    (
        "logStatusError",
        "Messages with status fmi2Error (always logged)",
    ),
    (
        "logStatusFatal",
        "Messages with status fmi2Fatal (always logged)",
    ),
];

/// The crate version written into `generationTool`.
pub const GENERATION_TOOL: &str = concat!("screwfmu ", env!("CARGO_PKG_VERSION"));

/// What the description says about a unit besides its variables.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Header<'a> {
    /// `modelName` and `modelIdentifier`.
    pub model_identifier: &'a str,
    /// `description`.
    pub description: &'a str,
    /// `<DefaultExperiment>`: start, stop, step (s).
    pub default_experiment: (f64, f64, f64),
    /// `maxOutputDerivativeOrder` (what `fmi2GetRealOutputDerivatives` provides).
    pub max_output_derivative_order: u32,
    /// `canInterpolateInputs` (whether `fmi2SetRealInputDerivatives` has an effect).
    pub can_interpolate_inputs: bool,
}

/// A variable table that [`render`] can describe: header, variables (value reference
/// = index), the model structure.
pub trait Describe {
    /// What a variable is inside an instance of the unit (its get/set dispatch).
    type Role;
    /// Model identifier, description, default experiment, capabilities.
    fn header(&self) -> Header<'_>;
    /// The variables; `variables()[k].vr == k`.
    fn variables(&self) -> &[Variable<Self::Role>];
    /// `<InitialUnknowns>`: 0-based index of each output with the 0-based indices of the
    /// knowns it depends on in Initialization Mode.
    fn initial_unknowns(&self) -> Vec<(usize, Vec<usize>)>;
    /// `<Outputs>`: 0-based indices of the outputs, in table order.
    fn outputs(&self) -> Vec<usize> {
        self.variables()
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == Causality::Output)
            .map(|(k, _)| k)
            .collect()
    }
    /// `<Outputs>` with the 0-based indices of the inputs each depends on at a communication
    /// point (direct feedthrough); by default none (outputs change only in `fmi2DoStep`).
    fn output_dependencies(&self) -> Vec<(usize, Vec<usize>)> {
        self.outputs()
            .into_iter()
            .map(|k| (k, Vec::new()))
            .collect()
    }
}

impl Describe for VariableTable {
    type Role = crate::variables::Role;
    fn header(&self) -> Header<'_> {
        let m = &self.mechanism;
        Header {
            model_identifier: &m.model_identifier,
            description: &m.description,
            default_experiment: (m.start_time, m.stop_time, m.step_size),
            max_output_derivative_order: 2,
            // The derivatives of the motion inputs (a jerk): see `fmi2::instance`.
            can_interpolate_inputs: true,
        }
    }
    fn variables(&self) -> &[Variable<Self::Role>] {
        &self.vars
    }
    fn initial_unknowns(&self) -> Vec<(usize, Vec<usize>)> {
        VariableTable::initial_unknowns(self)
    }
    fn outputs(&self) -> Vec<usize> {
        VariableTable::outputs(self)
    }
    fn output_dependencies(&self) -> Vec<(usize, Vec<usize>)> {
        VariableTable::output_dependencies(self)
    }
}

impl Describe for BusTable {
    type Role = busvars::BusRole;
    fn header(&self) -> Header<'_> {
        Header {
            model_identifier: busvars::MODEL_IDENTIFIER,
            description: busvars::DESCRIPTION,
            default_experiment: busvars::DEFAULT_EXPERIMENT,
            // No fmi2GetRealOutputDerivatives: alpha and accel are outputs themselves.
            max_output_derivative_order: 0,
            can_interpolate_inputs: false,
        }
    }
    fn variables(&self) -> &[Variable<Self::Role>] {
        &self.vars
    }
    fn initial_unknowns(&self) -> Vec<(usize, Vec<usize>)> {
        BusTable::initial_unknowns(self)
    }
}

/// The complete `modelDescription.xml` of `table`, GUID included.
pub fn render<T: Describe + ?Sized>(table: &T) -> String {
    let body = render_with_guid(table, "");
    render_with_guid(table, &guid_of(&body))
}

/// The GUID of `table` (the one [`render`] writes).
pub fn guid<T: Describe + ?Sized>(table: &T) -> String {
    guid_of(&render_with_guid(table, ""))
}

fn guid_of(text: &str) -> String {
    let x = crate::sim::fnv::fnv1a_128(text.as_bytes());
    let h = format!("{x:032x}");
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &h[0..8],
        &h[8..12],
        &h[12..16],
        &h[16..20],
        &h[20..32]
    )
}

/// XML attribute escaping.
fn esc(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c => out.push(c),
        }
    }
    out
}

/// A real number as xs:double, round-trip exact (Rust's shortest representation).
fn num(x: f64) -> String {
    format!("{x:?}")
}

fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

fn variability(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

fn initial(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}

fn render_with_guid<T: Describe + ?Sized>(table: &T, guid: &str) -> String {
    let m = table.header();
    let (start_time, stop_time, step_size) = m.default_experiment;
    let mut x = String::new();
    // NOTE: `write!` into a String cannot fail; the results are ignored on purpose.
    let _ = writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        x,
        r#"<fmiModelDescription fmiVersion="2.0" modelName="{}" guid="{}" description="{}" generationTool="{}" variableNamingConvention="structured" numberOfEventIndicators="0">"#,
        esc(m.model_identifier),
        esc(guid),
        esc(m.description),
        esc(GENERATION_TOOL)
    );
    let _ = writeln!(
        x,
        r#"  <CoSimulation modelIdentifier="{}" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="{}" maxOutputDerivativeOrder="{}" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>"#,
        esc(m.model_identifier),
        m.can_interpolate_inputs,
        m.max_output_derivative_order
    );
    let _ = writeln!(x, "  <UnitDefinitions>");
    // The units the variables use, from the one unit table.
    let used = |u: &&UnitDef| table.variables().iter().any(|v| v.unit == Some(u.name));
    for u in UNITS.iter().filter(used) {
        let _ = writeln!(x, r#"    <Unit name="{}">"#, esc(u.name));
        let mut base = String::new();
        for (name, e) in ["kg", "m", "s", "rad"].iter().zip(u.exponents) {
            if e != 0 {
                let _ = write!(base, r#" {name}="{e}""#);
            }
        }
        let _ = writeln!(x, "      <BaseUnit{base}/>");
        for (d, f) in u.display {
            let _ = writeln!(
                x,
                r#"      <DisplayUnit name="{}" factor="{}"/>"#,
                esc(d),
                num(*f)
            );
        }
        let _ = writeln!(x, "    </Unit>");
    }
    let _ = writeln!(x, "  </UnitDefinitions>");
    let _ = writeln!(x, "  <LogCategories>");
    for (n, d) in LOG_CATEGORIES {
        let _ = writeln!(
            x,
            r#"    <Category name="{}" description="{}"/>"#,
            esc(n),
            esc(d)
        );
    }
    let _ = writeln!(x, "  </LogCategories>");
    let _ = writeln!(
        x,
        r#"  <DefaultExperiment startTime="{}" stopTime="{}" stepSize="{}"/>"#,
        num(start_time),
        num(stop_time),
        num(step_size)
    );
    let _ = writeln!(x, "  <ModelVariables>");
    for v in table.variables() {
        let mut attrs = format!(
            r#"name="{}" valueReference="{}" description="{}" causality="{}" variability="{}""#,
            esc(&v.name),
            v.vr,
            esc(&v.description),
            causality(v.causality),
            variability(v.variability)
        );
        if let Some(i) = v.initial {
            let _ = write!(attrs, r#" initial="{}""#, initial(i));
        }
        let _ = writeln!(x, "    <ScalarVariable {attrs}>");
        let mut t = String::new();
        match v.ty {
            VarType::Real => {
                if let Some(u) = v.unit {
                    let _ = write!(t, r#" unit="{}""#, esc(u));
                }
                if let Some(d) = v.display_unit {
                    let _ = write!(t, r#" displayUnit="{}""#, esc(d));
                }
                if let Some(a) = v.min {
                    let _ = write!(t, r#" min="{}""#, num(a));
                }
                if let Some(a) = v.max {
                    let _ = write!(t, r#" max="{}""#, num(a));
                }
                if let Some(s) = v.start {
                    let _ = write!(t, r#" start="{}""#, num(s));
                }
                let _ = writeln!(x, "      <Real{t}/>");
            }
            VarType::Integer => {
                // Integer limits and starts are whole numbers by construction.
                if let Some(a) = v.min {
                    let _ = write!(t, r#" min="{}""#, a as i64);
                }
                if let Some(a) = v.max {
                    let _ = write!(t, r#" max="{}""#, a as i64);
                }
                if let Some(s) = v.start {
                    let _ = write!(t, r#" start="{}""#, s as i64);
                }
                let _ = writeln!(x, "      <Integer{t}/>");
            }
            VarType::Boolean => {
                if let Some(s) = v.start {
                    let _ = write!(t, r#" start="{}""#, s != 0.0);
                }
                let _ = writeln!(x, "      <Boolean{t}/>");
            }
        }
        let _ = writeln!(x, "    </ScalarVariable>");
    }
    let _ = writeln!(x, "  </ModelVariables>");
    let _ = writeln!(x, "  <ModelStructure>");
    let _ = writeln!(x, "    <Outputs>");
    for (k, deps) in table.output_dependencies() {
        let d: Vec<String> = deps.iter().map(|i| (i + 1).to_string()).collect();
        let _ = writeln!(
            x,
            r#"      <Unknown index="{}" dependencies="{}"/>"#,
            k + 1,
            d.join(" ")
        );
    }
    let _ = writeln!(x, "    </Outputs>");
    let _ = writeln!(x, "    <InitialUnknowns>");
    for (k, deps) in table.initial_unknowns() {
        let d: Vec<String> = deps.iter().map(|i| (i + 1).to_string()).collect();
        let _ = writeln!(
            x,
            r#"      <Unknown index="{}" dependencies="{}"/>"#,
            k + 1,
            d.join(" ")
        );
    }
    let _ = writeln!(x, "    </InitialUnknowns>");
    let _ = writeln!(x, "  </ModelStructure>");
    let _ = writeln!(x, "</fmiModelDescription>");
    x
}
