//! The built-in mechanisms as mechanism files (what `screwfmu describe` writes): the model
//! placed at its default scenario's start, written as an [`Assembly`] with names the file format
//! accepts and the closest rest-to-rest cycloid to its default scenario.

use super::{FileError, MechanismFile, Scenario};
use crate::kinematics;
use crate::mechanisms::assembly::Assembly;
use crate::mechanisms::double_hoop::{self as dh, DoubleHoopParams, Part};
use crate::mechanisms::sle3::{self, TripleSleParams};
use crate::model::{Data, Model};
use nalgebra::Vector3;

/// A built-in mechanism as a file, and the comment lines that say what it is.
#[derive(Clone, Debug, PartialEq)]
pub struct Described {
    /// The mechanism file.
    pub file: MechanismFile,
    /// Comment lines for [`MechanismFile::to_toml_with_notes`].
    pub notes: Vec<String>,
}

impl Described {
    /// The file's text, as `screwfmu describe` writes it.
    pub fn to_toml(&self) -> String {
        self.file.to_toml_with_notes(&self.notes)
    }
}

/// Why a built-in could not be described.
fn engine(e: impl std::fmt::Display) -> FileError {
    FileError::Build {
        at: super::Location::file(super::IN_CODE),
        message: e.to_string(),
    }
}

/// The triple-SLE unit (SPEC §1) with parameters `p`, assembled at β = 0.1 (its default
/// scenario's start), range (0, π/2), named `TripleSLE_file`. Its scenario is the cycloid from
/// β(0) = 0.1 to β(2) = 1.1 − cos 2 in 2 s: SPEC §1's `ω_A = sin t` runs between the same
/// angles in the same time but ends at speed sin 2 ≠ 0, which no rest-to-rest motion can.
pub fn sle3(p: &TripleSleParams) -> Result<Described, FileError> {
    let model = sle3::build(p).map_err(engine)?;
    // NOTE: SPEC's β(0) = 0.1 (the scenario's 1.1 − cos 0 rounds to 0.1 + 1 ulp).
    let q0 = 0.1;
    let (q1, _, _) = sle3::default_scenario(sle3::DEFAULT_STOP_TIME);
    let mut a = assembled(&model, q0, 0.0, std::f64::consts::FRAC_PI_2)?;
    a.name = "TripleSLE_file".into();
    let notes = vec![
        format!(
            "The triple-SLE unit of paper 1 (SPEC §1), written by `screwfmu describe sle3`, with \
             the parameters l = {}, l1 = {}, b = {}, h = {}, m_link = {}, m_hub = {}, \
             g = ({}, {}, {}).",
            p.l, p.l1, p.b, p.h, p.m_link, p.m_hub, p.g.x, p.g.y, p.g.z
        ),
        "Hubs 0-5 (hub 0 fixed) and links 6-11; joints named as in the paper; the drive is A \
         (its angle is β)."
            .into(),
        "Scenario: SPEC §1's ω_A = sin t (β from 0.1 to 1.1 − cos 2 in 2 s) ends at speed sin 2, \
         which no rest-to-rest motion can; this cycloid runs between the same angles in the same \
         2 s."
            .into(),
    ];
    let scenario = Scenario {
        to: q1,
        duration: sle3::DEFAULT_STOP_TIME,
    };
    Ok(Described {
        file: MechanismFile::new(a, Some(scenario), toml::Table::new())?,
        notes,
    })
}

/// The double hoop (SPEC §2) with parameters `p` (any N), or one of paper 2's sub-assemblies,
/// assembled at θ = 10° (its default scenario's start), range (0, φ), named
/// `DoubleHoop<N>_file` (`DoubleHoop<N>_one_sector_file`, `DoubleHoop<N>_two_sectors_file`).
/// Joint names `CSa0|IB0` become `CSa0_IB0`. Its scenario is SPEC §2's, which is a cycloid:
/// 10° → 118° in 120 s.
pub fn double_hoop(p: &DoubleHoopParams, part: Part) -> Result<Described, FileError> {
    // NOTE: refuse a hoop too large for a file before building it (18 bodies per sector).
    if part == Part::Hoop && p.sides.saturating_mul(18) > super::MAX_BODIES {
        return Err(FileError::Count {
            at: super::Location::file(super::IN_CODE),
            what: "bodies",
            count: p.sides.saturating_mul(18),
            limit: super::MAX_BODIES,
            least: 2,
        });
    }
    let model = dh::build_part(p, part).map_err(engine)?;
    let mut a = assembled(&model, dh::SCENARIO_THETA0, 0.0, p.phi)?;
    a.name = match part {
        Part::Hoop => format!("DoubleHoop{}_file", p.sides),
        Part::OneSector => format!("DoubleHoop{}_one_sector_file", p.sides),
        Part::TwoSectors => format!("DoubleHoop{}_two_sectors_file", p.sides),
    };
    for j in &mut a.joints {
        j.name = j.name.replace('|', "_");
    }
    let what = match part {
        Part::Hoop => format!(
            "The double-hoop truss of paper 2 (SPEC §2) with N = {} sides",
            p.sides
        ),
        Part::OneSector => format!(
            "One side of each hoop of the double-hoop truss (paper 2, SPEC §2, N = {}) with the connected scissors at both ends",
            p.sides
        ),
        Part::TwoSectors => format!(
            "Two sides of each hoop of the double-hoop truss (paper 2, SPEC §2, N = {}) with three connected scissors",
            p.sides
        ),
    };
    let notes = vec![
        format!(
            "{what}, written by `screwfmu describe hoop`, with L = {}, n = {}, phi = {} rad, \
             lambda = {} kg/m, inner node {} kg, outer node {} kg, g = ({}, {}, {}).",
            p.big_l, p.node_n, p.phi, p.lambda, p.m_inner_node, p.m_outer_node, p.g.x, p.g.y, p.g.z
        ),
        "Sector j has bodies 18j..18j+17 and joints 27j..27j+26 in the built-in's order (joint \
         names with '|' have '_' instead). The fixed body is OB0 (paper 2's node B), the drive \
         CH0 (its joint 1; its angle is θ)."
            .into(),
        "The range ends at φ, the fully deployed singular position (the built-in admits φ at \
         rest). Scenario: SPEC §2's default, 10° → 118° in 120 s, is a rest-to-rest cycloid \
         already."
            .into(),
    ];
    let scenario = Scenario {
        to: dh::SCENARIO_THETA1,
        duration: dh::DEFAULT_STOP_TIME,
    };
    Ok(Described {
        file: MechanismFile::new(a, Some(scenario), toml::Table::new())?,
        notes,
    })
}

/// Values below this many ulps of their scale (the inertia's largest element, the length scale,
/// 1 for an axis) are the rounding noise of the placement (`R I Rᵀ`, `cos 90°`) and are written
/// as 0, so that a file shows the zeros a reader expects.
const NOISE_ULPS: f64 = 4.0;

/// `model` placed at `q` as an assembly with range `(min, max)`, rounding noise and `-0.0`
/// written as `0.0`.
fn assembled(model: &Model, q: f64, min: f64, max: f64) -> Result<Assembly, FileError> {
    let mut data = Data::new(model);
    kinematics::update(model, &mut data, q).map_err(engine)?;
    let mut a = Assembly::from_model(model, &data, min, max);
    let clean = |scale: f64| {
        move |x: &mut f64| {
            if x.abs() <= NOISE_ULPS * f64::EPSILON * scale {
                *x = 0.0;
            }
        }
    };
    let length = a.length_scale();
    a.gravity.iter_mut().for_each(clean(0.0));
    for b in &mut a.bodies {
        b.com.coords.iter_mut().for_each(clean(length));
        let scale = b.inertia.amax();
        b.inertia.iter_mut().for_each(clean(scale));
    }
    for j in &mut a.joints {
        j.point.coords.iter_mut().for_each(clean(length));
        let mut v: Vector3<f64> = j.axis.into_inner();
        v.iter_mut().for_each(clean(1.0));
        j.axis = nalgebra::Unit::new_unchecked(v);
    }
    Ok(a)
}
