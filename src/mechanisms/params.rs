//! Design parameters, declared once: [`parameters!`] defines a mechanism's parameter struct and,
//! from the same declaration, its default, its table of [`ParamSpec`]s (name, unit, range,
//! description — the field's doc comment —, what it influences) and the conversion between the
//! struct and the flat value list an FMU stores ([`Parameters`]).
//!
//! ```
//! use screwfmu::mechanisms::params::{ParamClass, Parameters};
//! screwfmu::parameters! {
//!     /// A pendulum.
//!     #[derive(Clone, Copy, Debug, PartialEq)]
//!     pub struct Pendulum {
//!         /// Length, > 0
//!         pub length: f64 = 1.5 => ("L", "m", Some(0.0), None, Geometry),
//!         /// Gravity
//!         pub g: nalgebra::Vector3<f64> = nalgebra::Vector3::new(0.0, 0.0, -9.8)
//!             => ("g", "m/s2", None, None, Gravity),
//!         /// Not a parameter of the FMU: no table entry.
//!         pub label: u8 = 7,
//!     }
//! }
//! let specs = Pendulum::specs();
//! let names: Vec<&str> = specs.iter().map(|s| s.name.as_str()).collect();
//! assert_eq!(names, ["L", "g[1]", "g[2]", "g[3]"]);
//! assert_eq!(specs[3].description, "Gravity, z component in the world frame");
//! assert_eq!(specs[0].class, ParamClass::Geometry);
//! let p = Pendulum::default().with_values(&[2.0, 0.0, 1.0, -1.0]).unwrap();
//! assert_eq!((p.length, p.g.y, p.label), (2.0, 1.0, 7));
//! assert_eq!(p.values(), vec![2.0, 0.0, 1.0, -1.0]);
//! ```

use nalgebra::Vector3;

/// What a parameter influences, so that the model structure can state exact dependencies.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ParamClass {
    /// Sizes that change the placement (and so everything).
    Geometry,
    /// Sizes that change only the inertia tensors (not masses or placements).
    Section,
    /// Masses (change energies and torque, not kinematics).
    Mass,
    /// Gravity (changes potential energy and torque only).
    Gravity,
}

/// One scalar design parameter as an FMU declares it.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamSpec {
    /// Variable name, e.g. `l` or `g[3]`.
    pub name: String,
    /// SI unit as declared in the model description (`m`, `kg`, `m/s2`, `rad`).
    pub unit: &'static str,
    /// Default value (SI).
    pub default: f64,
    /// Inclusive lower limit declared to importers, if any (the builder may exclude it).
    pub min: Option<f64>,
    /// Inclusive upper limit declared to importers, if any.
    pub max: Option<f64>,
    /// One-line description.
    pub description: String,
    /// What it influences.
    pub class: ParamClass,
}

/// A wrong number of parameter values.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
#[error("expected {expected} parameter values, got {got}")]
pub struct ValueCountError {
    /// Expected.
    pub expected: usize,
    /// Given.
    pub got: usize,
}

/// A parameter struct declared with [`parameters!`].
pub trait Parameters: Sized {
    /// The scalar parameters in declaration order, with the struct's defaults.
    fn specs() -> Vec<ParamSpec>;
    /// The values in [`Parameters::specs`] order.
    fn values(&self) -> Vec<f64>;
    /// `self` with the parameters set from `values` ([`Parameters::specs`] order); the fields
    /// that are not parameters keep their values.
    fn with_values(self, values: &[f64]) -> Result<Self, ValueCountError>;
    /// [`Parameters::specs`] with `self`'s values as the defaults.
    fn specs_with_defaults(&self) -> Vec<ParamSpec> {
        let mut specs = Self::specs();
        for (s, x) in specs.iter_mut().zip(self.values()) {
            s.default = x;
        }
        specs
    }
}

/// A field type a parameter can have: one scalar, or a vector of three (`name[1..3]`, world
/// frame components).
pub trait ParamField {
    /// Number of scalar parameters.
    const LEN: usize;
    /// Component `i`.
    fn component(&self, i: usize) -> f64;
    /// Sets component `i`.
    fn set_component(&mut self, i: usize, x: f64);
    /// Name and description of component `i` of a field named `name` described by `doc`.
    fn component_name(name: &str, doc: &str, i: usize) -> (String, String);
}

impl ParamField for f64 {
    const LEN: usize = 1;
    fn component(&self, _: usize) -> f64 {
        *self
    }
    fn set_component(&mut self, _: usize, x: f64) {
        *self = x;
    }
    fn component_name(name: &str, doc: &str, _: usize) -> (String, String) {
        (name.to_string(), doc.to_string())
    }
}

impl ParamField for Vector3<f64> {
    const LEN: usize = 3;
    fn component(&self, i: usize) -> f64 {
        self.get(i).copied().unwrap_or(f64::NAN)
    }
    fn set_component(&mut self, i: usize, x: f64) {
        if let Some(c) = self.get_mut(i) {
            *c = x;
        }
    }
    fn component_name(name: &str, doc: &str, i: usize) -> (String, String) {
        let axis = ["x", "y", "z"].get(i).copied().unwrap_or("?");
        (
            format!("{name}[{}]", i + 1),
            format!("{doc}, {axis} component in the world frame"),
        )
    }
}

/// One line from a doc comment's lines.
#[doc(hidden)]
pub fn doc_line(lines: &[&str]) -> String {
    lines
        .iter()
        .map(|l| l.trim())
        .filter(|l| !l.is_empty())
        .collect::<Vec<_>>()
        .join(" ")
}

/// Appends the specs of one field (see [`parameters!`]).
#[doc(hidden)]
#[allow(clippy::too_many_arguments)]
pub fn push_specs<F: ParamField>(
    out: &mut Vec<ParamSpec>,
    default: &F,
    name: &str,
    unit: &'static str,
    min: Option<f64>,
    max: Option<f64>,
    class: ParamClass,
    doc: &[&str],
) {
    let doc = doc_line(doc);
    for i in 0..F::LEN {
        let (name, description) = F::component_name(name, &doc, i);
        out.push(ParamSpec {
            name,
            unit,
            default: default.component(i),
            min,
            max,
            description,
            class,
        });
    }
}

/// Defines a parameter struct and its [`Parameters`] implementation from one declaration.
///
/// Every field is `pub name: Type = default`, optionally followed by
/// `=> ("fmu name", "unit", min, max, ParamClass variant)` to make it a parameter of the FMU;
/// its doc comment is the parameter's description. A parameter field is an `f64` or a
/// `nalgebra::Vector3<f64>` ([`ParamField`]). See the module docs for an example.
#[macro_export]
macro_rules! parameters {
    (
        $(#[$meta:meta])*
        pub struct $name:ident {
            $(
                $(#[doc = $doc:literal])*
                pub $field:ident : $ty:ty = $default:expr
                $(=> ($pname:literal, $unit:literal, $min:expr, $max:expr, $class:ident))?
            ),* $(,)?
        }
    ) => {
        $(#[$meta])*
        pub struct $name {
            $(
                $(#[doc = $doc])*
                pub $field: $ty,
            )*
        }

        impl Default for $name {
            fn default() -> Self {
                Self { $($field: $default,)* }
            }
        }

        impl $crate::mechanisms::params::Parameters for $name {
            fn specs() -> Vec<$crate::mechanisms::params::ParamSpec> {
                let d = Self::default();
                let mut out = Vec::new();
                $({
                    let doc: &[&str] = &[$($doc),*];
                    $(
                        $crate::mechanisms::params::push_specs(
                            &mut out,
                            &d.$field,
                            $pname,
                            $unit,
                            $min,
                            $max,
                            $crate::mechanisms::params::ParamClass::$class,
                            doc,
                        );
                    )?
                    let _ = doc;
                })*
                let _ = d;
                out
            }

            fn values(&self) -> Vec<f64> {
                let mut out = Vec::new();
                $($(
                    let _ = $pname;
                    for i in 0..<$ty as $crate::mechanisms::params::ParamField>::LEN {
                        out.push($crate::mechanisms::params::ParamField::component(&self.$field, i));
                    }
                )?)*
                out
            }

            fn with_values(
                mut self,
                values: &[f64],
            ) -> Result<Self, $crate::mechanisms::params::ValueCountError> {
                let expected = 0 $($( + { let _ = $pname; <$ty as $crate::mechanisms::params::ParamField>::LEN })?)*;
                if values.len() != expected {
                    return Err($crate::mechanisms::params::ValueCountError {
                        expected,
                        got: values.len(),
                    });
                }
                let mut it = values.iter().copied();
                $($(
                    let _ = $pname;
                    for i in 0..<$ty as $crate::mechanisms::params::ParamField>::LEN {
                        let x = it.next().unwrap_or(f64::NAN);
                        $crate::mechanisms::params::ParamField::set_component(&mut self.$field, i, x);
                    }
                )?)*
                Ok(self)
            }
        }
    };
}
