//! The least-squares solution of the (overconstrained but consistent) loop equations.
//!
//! The reduced constraint matrix `A_r` (the drive's column removed, linear rows divided by the
//! model's length scale) is factored once per configuration by Householder QR with column
//! pivoting, in a preallocated workspace; its rank must be `coordinates − 1` for the rates to
//! be unique (one column per joint coordinate, SPEC §6). Both right-hand sides (velocity and acceleration) reuse the factorization.

use crate::model::Model;
use crate::screw::Twist;

/// Relative size of a pivot of R below which the reduced constraint matrix counts as
/// rank deficient. The matrix entries are exact to a few ulps (≈ 1e-16 relative), and at regular
/// configurations of our mechanisms the smallest pivot is above 1e-4 of the largest, while at a
/// singular one it is at rounding level; 1e-10 sits between the two with margin on both sides.
pub const PIVOT_TOLERANCE: f64 = 1e-10;

/// The reduced matrix is rank deficient: the configuration is singular.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("rank {rank} of {needed} needed")]
pub struct SolveError {
    /// Numerical rank found.
    pub rank: usize,
    /// Rank needed (joints − 1).
    pub needed: usize,
}

/// Preallocated storage of the QR factorization and right-hand side.
#[derive(Clone, Debug, Default)]
pub struct Workspace {
    rows: usize,
    cols: usize,
    /// Column-major `rows × cols`: `A_r`, then R above the diagonal and Householder vectors below.
    a: Vec<f64>,
    /// Householder scalars.
    tau: Vec<f64>,
    /// Diagonal of R.
    rdiag: Vec<f64>,
    /// Column permutation: factored column k is unknown `perm[k]`.
    perm: Vec<usize>,
    /// Unknown k is joint coordinate `unknown_joint[k]` (all coordinates but the drive's).
    unknown_joint: Vec<usize>,
    /// Right-hand side, length `rows`.
    rhs: Vec<f64>,
    /// Scratch for column norms.
    norms: Vec<f64>,
    /// After a failed factorization, the factored column found dependent; after a successful
    /// one, the column of the smallest pivot.
    weak: usize,
}

impl Workspace {
    /// A workspace sized for `model`.
    pub fn new(model: &Model) -> Self {
        let rows = 6 * model.topology.loops.len();
        let cols = model.ncoords().saturating_sub(1);
        let drive = model.drive_coord();
        Self {
            rows,
            cols,
            a: vec![0.0; rows * cols],
            tau: vec![0.0; cols],
            rdiag: vec![0.0; cols],
            perm: (0..cols).collect(),
            unknown_joint: (0..model.ncoords()).filter(|&j| j != drive).collect(),
            rhs: vec![0.0; rows],
            norms: vec![0.0; cols],
            weak: 0,
        }
    }

    fn column_of_joint(&self, model: &Model, j: usize) -> Option<usize> {
        let d = model.drive_coord();
        match j.cmp(&d) {
            std::cmp::Ordering::Less => Some(j),
            std::cmp::Ordering::Equal => None,
            std::cmp::Ordering::Greater => Some(j - 1),
        }
    }

    /// Assembles `A_r` from the joint twists and factors it.
    pub fn factor(&mut self, model: &Model, screws: &[Twist]) -> Result<(), SolveError> {
        let (m, n) = (self.rows, self.cols);
        let inv_len = 1.0 / model.length_scale;
        self.a.fill(0.0);
        for (l, lp) in model.topology.loops.iter().enumerate() {
            for &(jc, sign) in &lp.coords {
                if let Some(c) = self.column_of_joint(model, jc) {
                    let s = screws[jc].as_vector();
                    let col = &mut self.a[c * m + 6 * l..c * m + 6 * l + 6];
                    for r in 0..6 {
                        let scale = if r < 3 { 1.0 } else { inv_len };
                        col[r] = sign * s[r] * scale;
                    }
                }
            }
        }
        for (k, p) in self.perm.iter_mut().enumerate() {
            *p = k;
        }
        if m == 0 {
            // No loops (an open chain): nothing to factor; with unknowns, the rates are not
            // determined by any constraint.
            return if n == 0 {
                Ok(())
            } else {
                Err(SolveError { rank: 0, needed: n })
            };
        }
        // NOTE: the loops below run over column slices rather than indexing `a[c * m + r]`, and
        // the reflector is applied to four columns at a time, each column's sums still taken in
        // ascending row order: the same arithmetic in the same order as the plain algorithm (so
        // bit-identical results), but four independent dependency chains instead of one, and no
        // bounds checks. The squared norms of the remaining columns (the pivoting criterion) are
        // accumulated in the same pass as the update, over the rows the next step uses.
        for (c, col) in self.a.chunks_exact(m).enumerate() {
            self.norms[c] = col.iter().map(|x| x * x).sum::<f64>();
        }
        let mut first_pivot = 0.0f64;
        for k in 0..n {
            // Pivot: the remaining column of largest norm (norms over rows k.., exact sums).
            let mut p = k;
            for c in k + 1..n {
                if self.norms[c] > self.norms[p] {
                    p = c;
                }
            }
            if p != k {
                let (left, right) = self.a.split_at_mut(p * m);
                left[k * m..(k + 1) * m].swap_with_slice(&mut right[..m]);
                self.perm.swap(k, p);
                self.norms.swap(k, p);
            }
            let norm = self.norms[k].sqrt();
            if k == 0 {
                first_pivot = norm;
            }
            if norm.is_nan() || norm <= PIVOT_TOLERANCE * first_pivot || norm == 0.0 {
                self.weak = k;
                return Err(SolveError { rank: k, needed: n });
            }
            // Householder reflector H = I − τ v vᵀ with v[k] = 1, mapping column k to (α, 0, …).
            let (done, rest) = self.a.split_at_mut((k + 1) * m);
            let colk = &mut done[k * m..];
            let x0 = colk[k];
            let alpha = if x0 > 0.0 { -norm } else { norm };
            let v0 = x0 - alpha;
            for x in &mut colk[k + 1..] {
                *x /= v0;
            }
            let tau = -v0 / alpha;
            self.tau[k] = tau;
            self.rdiag[k] = alpha;
            colk[k] = alpha;
            reflect_columns(&colk[k + 1..], tau, k, m, rest, &mut self.norms[k + 1..n]);
        }
        self.weak = (0..n)
            .min_by(|&a, &b| self.rdiag[a].abs().total_cmp(&self.rdiag[b].abs()))
            .unwrap_or(0);
        Ok(())
    }

    /// The smallest pivot of R relative to the largest after a successful [`Self::factor`]: an
    /// estimate of the reciprocal condition number of `A_r` (1 without unknowns).
    pub fn condition(&self) -> f64 {
        let first = self.rdiag.first().map_or(0.0, |x| x.abs());
        match self.rdiag.get(self.weak) {
            Some(w) if first > 0.0 => w.abs() / first,
            _ => 1.0,
        }
    }

    /// The joint of the column the last factorization found dependent (after a failure) or of
    /// its smallest pivot (after a success); `None` without unknowns.
    pub fn weakest_joint(&self) -> Option<usize> {
        self.perm.get(self.weak).map(|&c| self.unknown_joint[c])
    }

    /// Right-hand side of loop-closure corrections: `per_loop[l]` (a twist `[ω; v]` about the
    /// origin) for fundamental loop `l`, linear rows divided by the length scale.
    pub fn rhs_loops(&mut self, model: &Model, per_loop: &[[f64; 6]]) {
        let inv_len = 1.0 / model.length_scale;
        for (rhs, x) in self.rhs.chunks_exact_mut(6).zip(per_loop) {
            for (r, (y, v)) in rhs.iter_mut().zip(x).enumerate() {
                *y = v * if r < 3 { 1.0 } else { inv_len };
            }
        }
    }

    /// Right-hand side of the velocity equations per unit drive rate: `−A_drive`.
    pub fn rhs_drive_column(&mut self, model: &Model, screws: &[Twist]) {
        self.rhs.fill(0.0);
        let inv_len = 1.0 / model.length_scale;
        let d = model.drive_coord();
        for (l, lp) in model.topology.loops.iter().enumerate() {
            for &(jc, sign) in &lp.coords {
                if jc == d {
                    let s = screws[jc].as_vector();
                    for r in 0..6 {
                        let scale = if r < 3 { 1.0 } else { inv_len };
                        self.rhs[6 * l + r] = -sign * s[r] * scale;
                    }
                }
            }
        }
    }

    /// Right-hand side of the acceleration equations per unit drive rate squared:
    /// `−(β_child − β_parent − u_cut [J_parent, $_cut])` for each loop's cut joint.
    pub fn rhs_bias(
        &mut self,
        model: &Model,
        screws: &[Twist],
        rates: &[f64],
        jacobians: &[Twist],
        beta: &[Twist],
    ) {
        let inv_len = 1.0 / model.length_scale;
        for (l, lp) in model.topology.loops.iter().enumerate() {
            let joint = &model.joints[lp.cut.index()];
            let (pa, ch) = (joint.parent.index(), joint.child.index());
            let bracket = if joint.kind.coordinates() == 1 {
                let c = model.topology.offsets[lp.cut.index()];
                jacobians[pa].cross(&screws[c]) * rates[c]
            } else {
                super::joint_bracket(model, lp.cut.index(), screws, rates, jacobians)
            };
            let b = beta[ch] - beta[pa] - bracket;
            let bv = b.as_vector();
            for r in 0..6 {
                let scale = if r < 3 { 1.0 } else { inv_len };
                self.rhs[6 * l + r] = -bv[r] * scale;
            }
        }
    }

    /// Solves `A_r x = rhs` with the factorization; writes `x` into `out` (per joint) and
    /// `drive_value` at the drive joint.
    pub fn solve_into(&mut self, model: &Model, out: &mut [f64], drive_value: f64) {
        let (m, n) = (self.rows, self.cols);
        if m == 0 {
            // No loops: `factor` succeeded only without unknowns.
            out[model.drive_coord()] = drive_value;
            return;
        }
        // y = Qᵀ rhs.
        for (k, col) in self.a.chunks_exact(m).take(n).enumerate() {
            let (head, tail) = self.rhs.split_at_mut(k + 1);
            let v = &col[k + 1..];
            let mut dot = head[k];
            for (x, y) in v.iter().zip(tail.iter()) {
                dot += x * y;
            }
            dot *= self.tau[k];
            head[k] -= dot;
            for (y, x) in tail.iter_mut().zip(v) {
                *y -= dot * x;
            }
        }
        // Back substitution R z = y (z in permuted order, stored in rhs[0..n]).
        for k in (0..n).rev() {
            let (head, solved) = self.rhs[..n].split_at_mut(k + 1);
            // Row k of R, columns k + 1.. (column-major storage).
            let row = self.a[k..].iter().step_by(m).skip(k + 1);
            let mut s = head[k];
            for (a, z) in row.zip(solved.iter()) {
                s -= a * z;
            }
            head[k] = s / self.rdiag[k];
        }
        for k in 0..n {
            out[self.unknown_joint[self.perm[k]]] = self.rhs[k];
        }
        out[model.drive_coord()] = drive_value;
    }

    /// Largest absolute entry of the scaled loop equations `A q̇` for the per-joint rates `rates`.
    pub fn residual(&self, model: &Model, screws: &[Twist], rates: &[f64]) -> f64 {
        loop_residual(model, screws, rates)
    }
}

/// The largest residual of the loop velocity equations `Σ sign_j u_j $_j = 0` at `rates` (linear
/// rows divided by the length scale).
pub(crate) fn loop_residual(model: &Model, screws: &[Twist], rates: &[f64]) -> f64 {
    let inv_len = 1.0 / model.length_scale;
    let mut worst = 0.0f64;
    for lp in &model.topology.loops {
        let mut sum = Twist::zero();
        for &(jc, sign) in &lp.coords {
            sum += screws[jc] * (sign * rates[jc]);
        }
        let v = sum.as_vector();
        for r in 0..6 {
            let scale = if r < 3 { 1.0 } else { inv_len };
            worst = worst.max((v[r] * scale).abs());
        }
    }
    worst
}

/// Applies the reflector `I − τ v vᵀ` (with `v = (1, v_tail)` starting at row `k`) to every
/// column of `rest` (column-major, `m` rows each), and stores in `norms` the squared norm of
/// each updated column over rows `k + 1..` (the next pivot step's criterion).
fn reflect_columns(
    v_tail: &[f64],
    tau: f64,
    k: usize,
    m: usize,
    rest: &mut [f64],
    norms: &mut [f64],
) {
    let mut blocks = rest.chunks_exact_mut(4 * m);
    let mut norm_blocks = norms.chunks_exact_mut(4);
    for (block, nb) in blocks.by_ref().zip(norm_blocks.by_ref()) {
        let (c0, r) = block.split_at_mut(m);
        let (c1, r) = r.split_at_mut(m);
        let (c2, c3) = r.split_at_mut(m);
        let (h0, t0) = c0.split_at_mut(k + 1);
        let (h1, t1) = c1.split_at_mut(k + 1);
        let (h2, t2) = c2.split_at_mut(k + 1);
        let (h3, t3) = c3.split_at_mut(k + 1);
        let mut d = [h0[k], h1[k], h2[k], h3[k]];
        for ((((x, y0), y1), y2), y3) in v_tail.iter().zip(&*t0).zip(&*t1).zip(&*t2).zip(&*t3) {
            d[0] += x * y0;
            d[1] += x * y1;
            d[2] += x * y2;
            d[3] += x * y3;
        }
        for dk in &mut d {
            *dk *= tau;
        }
        h0[k] -= d[0];
        h1[k] -= d[1];
        h2[k] -= d[2];
        h3[k] -= d[3];
        let mut s = [0.0f64; 4];
        for ((((x, y0), y1), y2), y3) in v_tail
            .iter()
            .zip(t0.iter_mut())
            .zip(t1.iter_mut())
            .zip(t2.iter_mut())
            .zip(t3.iter_mut())
        {
            *y0 -= d[0] * x;
            *y1 -= d[1] * x;
            *y2 -= d[2] * x;
            *y3 -= d[3] * x;
            s[0] += *y0 * *y0;
            s[1] += *y1 * *y1;
            s[2] += *y2 * *y2;
            s[3] += *y3 * *y3;
        }
        nb.copy_from_slice(&s);
    }
    for (col, nk) in blocks
        .into_remainder()
        .chunks_exact_mut(m)
        .zip(norm_blocks.into_remainder())
    {
        let (head, tail) = col.split_at_mut(k + 1);
        let mut dot = head[k];
        for (x, y) in v_tail.iter().zip(tail.iter()) {
            dot += x * y;
        }
        dot *= tau;
        head[k] -= dot;
        let mut s = 0.0f64;
        for (y, x) in tail.iter_mut().zip(v_tail) {
            *y -= dot * x;
            s += *y * *y;
        }
        *nk = s;
    }
}
