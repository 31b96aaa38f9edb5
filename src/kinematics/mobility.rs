//! Mobility from the rank of the screw constraint matrix.

use super::{KinematicsError, constraint_matrix};
use crate::model::{Data, Model};
use crate::screw::Twist;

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
    })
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
            ),
            None => writeln!(
                f,
                "{what} {:.3e} (smallest kept), none dropped",
                self.sigma_gap.0
            ),
        }
    }
}
