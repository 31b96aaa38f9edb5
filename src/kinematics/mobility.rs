//! Mobility from the rank of the screw constraint matrix, and, where the DOF is not 1 at a
//! regular configuration, why ([`Explanation`]): the free motions as joint rates (a basis of
//! the matrix's null space) or the motion the constraints block (the right singular vector of
//! the smallest singular value).

use super::{KinematicsError, constraint_matrix};
use crate::model::{Data, Model};
use crate::screw::Twist;
use nalgebra::DMatrix;

/// Singular values below `RANK_TOLERANCE · max(rows, cols) · σ_max` count as zero: the numpy /
/// LAPACK convention, i.e. the size of the rounding error of the matrix entries (ε ≈ 2.2e-16
/// relative) amplified by its dimension, times a factor 16 of margin. At regular configurations
/// the smallest non-zero singular value of our (scaled) matrices is many orders above it.
pub const RANK_TOLERANCE: f64 = 16.0 * f64::EPSILON;

/// The mobility analysis of a mechanism at one configuration (paper 2, Eqs. 19–35).
#[derive(Clone, Debug, PartialEq)]
pub struct MobilityReport {
    /// Mechanism name.
    pub name: String,
    /// Drive angle (rad) of the configuration analysed.
    pub q: f64,
    /// Bodies, the fixed one included.
    pub bodies: usize,
    /// Joints (of any kind).
    pub joints: usize,
    /// Independent loops (`joints − bodies + 1`).
    pub loops: usize,
    /// Rows of the constraint matrix (6 per loop).
    pub rows: usize,
    /// Numerical rank of the constraint matrix.
    pub rank: usize,
    /// Instantaneous mobility `coordinates − rank` (one coordinate per revolute joint).
    pub dof: usize,
    /// Redundant (over-) constraints `rows − rank`.
    pub redundant: usize,
    /// The Grübler–Kutzbach count `6(n − g − 1) + g`.
    pub gruebler_kutzbach: i64,
    /// Smallest singular value counted as non-zero, and the largest counted as zero (if any),
    /// relative to the largest.
    pub sigma_gap: (f64, Option<f64>),
    /// Whether this configuration is singular: its rank is below that of nearby configurations.
    pub singular: bool,
    /// The mobility at a regular configuration near this one (equals `dof` when not singular).
    pub regular_dof: usize,
    /// The drive angle of that regular configuration.
    pub regular_q: f64,
    /// How the rank was computed (never `Auto`).
    pub method: RankMethod,
    /// Why the DOF is not 1, at a regular configuration analysed by SVD; `None` otherwise.
    pub explanation: Option<Explanation>,
}

/// A joint-rate vector: `(joint name, rate)` for every joint whose rate is not zero (below
/// [`RATE_ZERO`] times the largest it is), in joint order, scaled so that the largest rate is
/// +1 (the rates are relative: any multiple is the same motion).
pub type JointRates = Vec<(String, f64)>;

/// Components of a unit joint-rate vector below this share of its largest are reported as zero.
/// They are the rounding of an exact zero: singular vectors are accurate to about
/// ε · σ_max / gap (Wedin's theorem), ≈ 1e-13 at the gaps of regular configurations (≥ 1e-3);
/// a genuine rate a billion times smaller than the largest is no visible motion either.
pub const RATE_ZERO: f64 = 1e-9;

/// Why a mechanism has DOF ≠ 1 at a regular configuration, in joint rates.
#[derive(Clone, Debug, PartialEq)]
pub enum Explanation {
    /// DOF > 1: a basis of the free motions (the null space of the constraint matrix), one
    /// vector per degree of freedom, in reduced echelon form: each has rate 1 at a joint of its
    /// own (before scaling) where the others have 0, so independent sub-mechanisms (a hinge on a
    /// tip body, a second loop's motion) come out as separate vectors.
    FreeMotions(Vec<JointRates>),
    /// DOF 0: the motion the constraints block the least, the right singular vector of the
    /// smallest singular value `sigma` (relative to the largest). The joints with a rate in it
    /// are those whose axes lock the mechanism: a small `sigma` means that moving them
    /// violates the loop closure only slightly (an axis a little off where a mobile mechanism
    /// would have it).
    Locked {
        /// The smallest singular value over the largest.
        sigma: f64,
        /// The blocked motion.
        motion: JointRates,
    },
}

/// How the rank of the constraint matrix is computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum RankMethod {
    /// SVD for matrices with at most [`AUTO_SVD_MAX_JOINTS`] columns, sparse QR otherwise.
    #[default]
    Auto,
    /// Singular values of the dense fundamental-loop matrix (the reference; `O(rows · cols²)`).
    Svd,
    /// The rank-revealing sparse QR of [`super::sparse`] on a short cycle basis (same row space).
    SparseQr,
}

/// Up to this many joints [`RankMethod::Auto`] uses the SVD (N = 12 double hoop: 324).
pub const AUTO_SVD_MAX_JOINTS: usize = 400;

/// Rank, mobility and redundancy at drive angle `q` alone (no singularity check), with the
/// rank method chosen by size ([`RankMethod::Auto`]). Fails only where a model placed by loop
/// closure cannot be placed ([`super::place`]).
pub fn mobility_at(model: &Model, q: f64) -> Result<MobilityReport, KinematicsError> {
    mobility_at_with(model, q, RankMethod::Auto)
}

/// [`mobility_at`] with an explicit rank method. For the sparse QR, `sigma_gap` holds the
/// smallest accepted pivot and the largest dropped column norm relative to the largest column
/// norm (estimates of the same gap).
pub fn mobility_at_with(
    model: &Model,
    q: f64,
    method: RankMethod,
) -> Result<MobilityReport, KinematicsError> {
    // One column per joint coordinate (SPEC §6); the sparse QR's columns are joints, so a
    // model with multi-coordinate joints takes the SVD.
    let screws: Vec<Twist> = super::screws_at(model, q)?;
    let cols = model.ncoords();
    let rows = 6 * model.topology.loops.len();
    let method = match method {
        RankMethod::Auto if cols <= AUTO_SVD_MAX_JOINTS => RankMethod::Svd,
        _ if !model.one_coordinate_joints() => RankMethod::Svd,
        RankMethod::Auto => RankMethod::SparseQr,
        m => m,
    };
    let (rank, gap) = if method == RankMethod::Svd {
        let a = constraint_matrix(model, &screws, true);
        let sv = if rows == 0 || cols == 0 {
            nalgebra::DVector::zeros(0)
        } else {
            a.singular_values()
        };
        let mut s: Vec<f64> = sv.iter().copied().collect();
        s.sort_by(|x, y| y.total_cmp(x));
        let smax = s.first().copied().unwrap_or(0.0);
        let tol = RANK_TOLERANCE * rows.max(cols) as f64 * smax;
        let rank = s.iter().filter(|&&x| x > tol).count();
        let gap = (
            if rank > 0 { s[rank - 1] / smax } else { 0.0 },
            s.get(rank).map(|x| x / smax),
        );
        (rank, gap)
    } else {
        let mut qr = super::sparse::SparseQr::new(model, true);
        let r = qr.factor(model, &screws);
        (r.rank, qr.gap)
    };
    let loops = model.topology.loops.len();
    let dof = cols - rank;
    Ok(MobilityReport {
        name: model.name.clone(),
        q,
        bodies: model.nbodies(),
        joints: model.njoints(),
        loops,
        rows,
        rank,
        dof,
        redundant: rows - rank,
        gruebler_kutzbach: model.gruebler_kutzbach(),
        sigma_gap: gap,
        singular: false,
        regular_dof: dof,
        regular_q: q,
        method,
        explanation: None,
    })
}

/// The [`Explanation`] of a DOF ≠ 1 at `q` from the SVD of the (scaled) constraint matrix,
/// padded with zero rows to be at least square so that the SVD gives the whole null space.
fn explain(model: &Model, q: f64, dof: usize) -> Result<Option<Explanation>, KinematicsError> {
    let cols = model.ncoords();
    let rows = 6 * model.topology.loops.len();
    if dof == 1 || cols == 0 {
        return Ok(None);
    }
    let screws: Vec<Twist> = super::screws_at(model, q)?;
    let a = constraint_matrix(model, &screws, true);
    let mut padded = DMatrix::zeros(rows.max(cols), cols);
    padded.rows_mut(0, rows).copy_from(&a);
    let svd = padded.svd(false, true);
    let Some(v_t) = svd.v_t else {
        return Ok(None);
    };
    // Rows of Vᵀ by increasing singular value.
    let mut order: Vec<usize> = (0..svd.singular_values.len()).collect();
    order.sort_by(|&i, &j| svd.singular_values[i].total_cmp(&svd.singular_values[j]));
    let smax = order
        .last()
        .map_or(0.0, |&i| svd.singular_values[i])
        .max(f64::MIN_POSITIVE);
    let names = |v: &[f64]| -> JointRates { joint_rates(model, v) };
    if dof == 0 {
        let Some(&k) = order.first() else {
            return Ok(None);
        };
        let v: Vec<f64> = v_t.row(k).iter().copied().collect();
        return Ok(Some(Explanation::Locked {
            sigma: svd.singular_values[k] / smax,
            motion: names(&v),
        }));
    }
    // A basis of the null space, then its reduced row echelon form with complete pivoting.
    let mut basis: Vec<Vec<f64>> = order
        .iter()
        .take(dof)
        .map(|&k| v_t.row(k).iter().copied().collect())
        .collect();
    let mut pivots: Vec<usize> = Vec::new();
    for i in 0..basis.len() {
        let mut best = (i, 0, 0.0_f64);
        for (r, row) in basis.iter().enumerate().skip(i) {
            for (c, x) in row.iter().enumerate() {
                if !pivots.contains(&c) && x.abs() > best.2 {
                    best = (r, c, x.abs());
                }
            }
        }
        let (r, c, _) = best;
        basis.swap(i, r);
        pivots.push(c);
        let p = basis[i][c];
        if p == 0.0 {
            continue;
        }
        for x in basis[i].iter_mut() {
            *x /= p;
        }
        let pivot_row = basis[i].clone();
        for (r, row) in basis.iter_mut().enumerate() {
            if r != i {
                let f = row[c];
                for (x, y) in row.iter_mut().zip(&pivot_row) {
                    *x -= f * y;
                }
            }
        }
    }
    Ok(Some(Explanation::FreeMotions(
        basis.iter().map(|v| names(v)).collect(),
    )))
}

/// `v` as named joint rates, scaled so that its largest-magnitude rate is +1, without the
/// rates below [`RATE_ZERO`] of it.
fn joint_rates(model: &Model, v: &[f64]) -> JointRates {
    let big = v
        .iter()
        .copied()
        .fold(0.0_f64, |m, x| if x.abs() > m.abs() { x } else { m });
    if big == 0.0 {
        return Vec::new();
    }
    v.iter()
        .enumerate()
        .filter(|(_, x)| (*x / big).abs() >= RATE_ZERO)
        .map(|(c, x)| (model.coord_name(c), x / big))
        .collect()
}

/// `name rate, name rate, …` with four significant digits.
fn render_rates(v: &JointRates) -> String {
    let parts: Vec<String> = v.iter().map(|(n, x)| format!("{n} {x:.4}")).collect();
    parts.join(", ")
}

/// The mobility report at `q`, flagged singular when a nearby configuration (a step of
/// 1e-3 of the drive range into its interior) has a higher rank; the report then carries the
/// nearby configuration's mobility as `regular_dof`. Fails only where a model placed by loop
/// closure cannot be placed at `q` (a nearby configuration that cannot be placed is skipped).
pub fn mobility(model: &Model, data: &Data, q: f64) -> Result<MobilityReport, KinematicsError> {
    mobility_with(model, data, q, RankMethod::Auto)
}

/// [`mobility`] with an explicit rank method.
pub fn mobility_with(
    model: &Model,
    _data: &Data,
    q: f64,
    method: RankMethod,
) -> Result<MobilityReport, KinematicsError> {
    let mut report = mobility_at_with(model, q, method)?;
    let range = &model.drive_range;
    let delta = 1e-3 * (range.max - range.min);
    let mut best: Option<MobilityReport> = None;
    for probe in [q - delta, q + delta] {
        if probe > range.min
            && probe < range.max
            && let Ok(r) = mobility_at_with(model, probe, method)
            && best.as_ref().is_none_or(|b| r.rank > b.rank)
        {
            best = Some(r);
        }
    }
    if let Some(b) = best
        && b.rank > report.rank
    {
        report.singular = true;
        report.regular_dof = b.dof;
        report.regular_q = b.q;
    }
    if !report.singular && report.method == RankMethod::Svd {
        report.explanation = explain(model, q, report.dof)?;
    }
    Ok(report)
}

impl std::fmt::Display for MobilityReport {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        writeln!(f, "mechanism:              {}", self.name)?;
        writeln!(f, "drive angle:            {:.9} rad", self.q)?;
        writeln!(f, "bodies:                 {}", self.bodies)?;
        writeln!(f, "joints:                 {}", self.joints)?;
        writeln!(f, "independent loops:      {}", self.loops)?;
        writeln!(f, "constraint rows:        {}", self.rows)?;
        writeln!(f, "rank:                   {}", self.rank)?;
        if self.singular {
            writeln!(
                f,
                "DOF:                    {} (SINGULAR configuration: instantaneous mobility {}; the mechanism's DOF, at {:.9} rad nearby, is {})",
                self.regular_dof, self.dof, self.regular_q, self.regular_dof
            )?;
        } else {
            writeln!(f, "DOF:                    {}", self.dof)?;
        }
        writeln!(f, "redundant constraints:  {}", self.redundant)?;
        writeln!(f, "Grübler–Kutzbach:       {}", self.gruebler_kutzbach)?;
        let what = match self.method {
            RankMethod::SparseQr => "pivot gap (sparse QR):",
            _ => "singular-value gap:    ",
        };
        match self.sigma_gap.1 {
            Some(z) => writeln!(
                f,
                "{what} {:.3e} (smallest kept) / {:.3e} (largest dropped)",
                self.sigma_gap.0, z
            )?,
            None => writeln!(
                f,
                "{what} {:.3e} (smallest kept), none dropped",
                self.sigma_gap.0
            )?,
        }
        writeln!(f, "rank threshold:         {}", self.threshold_text())?;
        match &self.explanation {
            Some(Explanation::FreeMotions(m)) => {
                for (k, v) in m.iter().enumerate() {
                    let label = format!("free motion {}:", k + 1);
                    writeln!(f, "{label:<24}joint rates {}", render_rates(v))?;
                }
                Ok(())
            }
            Some(Explanation::Locked { sigma, motion }) => writeln!(
                f,
                "locked by:              joint rates {} (the motion the loops block the \
                 least: its singular value is {sigma:.3e} of the largest; these joints' axes \
                 lock the mechanism)",
                render_rates(motion)
            ),
            None => Ok(()),
        }
    }
}

impl MobilityReport {
    /// The rank threshold and what the gap means, as the report says it.
    fn threshold_text(&self) -> String {
        match self.method {
            RankMethod::SparseQr => format!(
                "{:.0e} of the largest column norm (Heath 1982); pivots above it count. A wide \
                 gap around it: a clear rank; a smallest kept pivot near it: a configuration \
                 near a singular one",
                super::sparse::SPARSE_RANK_TOLERANCE
            ),
            _ => format!(
                "{:.3e} of the largest singular value (16 ε · max(rows, cols): the rounding \
                 of the matrix entries); values above it count. A wide gap around it: a clear \
                 rank; a smallest kept value near it: a configuration near a singular one",
                RANK_TOLERANCE * self.rows.max(self.joints) as f64
            ),
        }
    }
}
