//! A sparse, rank-revealing least-squares solver of the loop equations whose cost grows about
//! linearly with the size of mechanisms made of repeated, locally connected units (the double
//! hoop).
//!
//! Three ideas make it sparse:
//!
//! 1. **A short cycle basis.** The fundamental loops of a breadth-first spanning tree can be as
//!    long as the mechanism (on a ring, bodies on both sides of a unit hang from different
//!    branches of the tree), which makes the loop matrix dense. This solver uses its own basis of
//!    the same cycle space: Horton's candidate cycles restricted to small balls, shortest first,
//!    each kept when independent over GF(2) (which implies independence over the reals) of those
//!    kept, completed with fundamental loops (on a ring: the one loop around it). Any basis of
//!    the cycle space gives the same solution set and rank (its loop equations are integer
//!    combinations of any other's), so nothing changes but the sparsity.
//! 2. **Loop compression.** Each loop's 6 rows are replaced by an orthonormal basis of their row
//!    space (pivoted Householder QR of the 6 × k block, an orthogonal transformation of those
//!    rows): a planar loop keeps 3 rows.
//! 3. **Row-merge Givens QR (George–Heath) in a banded column order.** Joints are ordered
//!    breadth-first from the drive joint (on a ring this folds the two directions together);
//!    rows, sorted by their first column, are rotated one at a time into the upper triangular R,
//!    stored as dense row segments. A row stops where R has no row yet, so fill stays within
//!    the band and the cost is linear in the number of rows. The loops much longer than the
//!    others (the ring's loop around the ring) are *deferred*: not needed when the local loops
//!    determine every column (the double hoop at regular configurations); otherwise they are
//!    reduced against R (a Schur complement on the dependent columns) and decide those.
//!
//! Column k is dependent when, after every row that starts at or before k has been merged,
//! `|R_kk|` is below [`SPARSE_RANK_TOLERANCE`] times the largest column norm (Heath 1982: the
//! row is then re-merged from column k + 1). The numerical rank is the number of pivots plus the
//! rank of the deferred rows on the dependent columns. The tests compare it with the SVD.

use crate::model::Model;
use crate::screw::Twist;
use std::collections::VecDeque;

/// A column is dependent when its remaining norm is below this fraction of the largest column
/// norm of the (scaled) matrix. At regular configurations of our mechanisms the smallest pivot
/// ratio found is above 1e-4 (see the tests' printed gaps); at a singular one the dropped ones are
/// at rounding level, 1e-13 or below; 1e-9 sits between with margin on both sides.
pub const SPARSE_RANK_TOLERANCE: f64 = 1e-9;

const NONE: usize = usize::MAX;

/// A loop of the solver's cycle basis: joints with their signs, `Σ sign_j q̇_j $_j = 0`.
type SignedLoop = Vec<(usize, f64)>;

/// One step of the recorded orthogonal transformation, replayed on right-hand sides.
#[derive(Clone, Copy, Debug)]
enum Event {
    /// Start a travelling row from compressed row `0`.
    Load(usize),
    /// Rotate R row k with the travelling row: (R, w) ← (c R + s w, −s R + c w).
    Rot(usize, f64, f64),
    /// The travelling row becomes R row k.
    Become(usize),
    /// R row k (dependent column) becomes the travelling row.
    Requeue(usize),
    /// The travelling row is exhausted (its remainder is the residual).
    Drop,
}

/// The sparse factorization workspace (see the module docs).
#[derive(Clone, Debug, Default)]
pub struct SparseQr {
    ncols: usize,
    col_of_joint: Vec<usize>,
    joint_of_col: Vec<usize>,
    loops: Vec<SignedLoop>,
    local: Vec<usize>,
    deferred: Vec<usize>,
    /// Column span [lo, hi) of each local loop.
    span: Vec<(usize, usize)>,
    /// Compressed rows: (local loop index, its Qᵀ for the loop's 6 rows, start, values from lo).
    crow_loop: Vec<usize>,
    crow_q: Vec<[f64; 6]>,
    crow_start: Vec<usize>,
    crow_val: Vec<Vec<f64>>,
    crow_order: Vec<usize>,
    /// R rows: `rrow[k]` holds columns k..rend[k]; `rset[k]` whether R row k exists.
    rrow: Vec<Vec<f64>>,
    rend: Vec<usize>,
    rset: Vec<bool>,
    piv: Vec<bool>,
    events: Vec<Event>,
    work: Vec<f64>,
    rrhs: Vec<f64>,
    crhs: Vec<f64>,
    dep: Vec<usize>,
    xdef: Vec<f64>,
    xrhs: Vec<f64>,
    sol: Vec<f64>,
    block: Vec<f64>,
    /// Smallest accepted pivot and largest dropped column norm, relative to the largest column.
    pub gap: (f64, Option<f64>),
    /// Column of the smallest accepted pivot.
    min_col: usize,
}

/// The result of a factorization.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SparseRank {
    /// Numerical rank of the loop matrix on the solver's columns.
    pub rank: usize,
    /// Columns.
    pub cols: usize,
}

impl SparseQr {
    /// A workspace for `model`'s loop equations; with `include_drive`, the drive joint's column is
    /// one of the unknowns (rank analysis), otherwise it is the right-hand side (rates solve).
    pub fn new(model: &Model, include_drive: bool) -> Self {
        Self::with_deferral(model, include_drive, None)
    }

    /// [`Self::new`] with loops wider than `limit` columns deferred (`None`: four times the
    /// median width plus 16). Small limits force the Schur-complement path (tests).
    fn with_deferral(model: &Model, include_drive: bool, limit: Option<usize>) -> Self {
        let nj = model.njoints();
        let loops = short_cycle_basis(model);
        // Column order: breadth-first over joints (joints sharing a body are neighbours).
        let mut by_body: Vec<Vec<usize>> = vec![Vec::new(); model.nbodies()];
        for (k, j) in model.joints.iter().enumerate() {
            by_body[j.parent.index()].push(k);
            by_body[j.child.index()].push(k);
        }
        let drive = model.drive.index();
        let mut order = Vec::with_capacity(nj);
        let mut seen = vec![false; nj];
        for s in std::iter::once(drive).chain(0..nj) {
            if s >= nj || seen[s] {
                continue;
            }
            seen[s] = true;
            let mut queue = VecDeque::from([s]);
            while let Some(k) = queue.pop_front() {
                order.push(k);
                let j = &model.joints[k];
                for b in [j.parent.index(), j.child.index()] {
                    for &o in &by_body[b] {
                        if !seen[o] {
                            seen[o] = true;
                            queue.push_back(o);
                        }
                    }
                }
            }
        }
        let mut col_of_joint = vec![NONE; nj];
        let mut joint_of_col = Vec::with_capacity(nj);
        for &k in &order {
            if include_drive || k != drive {
                col_of_joint[k] = joint_of_col.len();
                joint_of_col.push(k);
            }
        }
        let ncols = joint_of_col.len();
        let span_of = |lp: &SignedLoop| {
            let cols = lp
                .iter()
                .map(|&(j, _)| col_of_joint[j])
                .filter(|&c| c != NONE);
            let lo = cols.clone().min().unwrap_or(0);
            let hi = cols.max().map_or(0, |h| h + 1);
            (lo, hi.max(lo))
        };
        let mut widths: Vec<usize> = loops
            .iter()
            .map(|lp| {
                let (a, b) = span_of(lp);
                b - a
            })
            .collect();
        widths.sort_unstable();
        let median = widths.get(widths.len() / 2).copied().unwrap_or(0);
        let limit = limit.unwrap_or(4 * median + 16);
        let (mut local, mut deferred, mut span) = (Vec::new(), Vec::new(), Vec::new());
        for (l, lp) in loops.iter().enumerate() {
            let (lo, hi) = span_of(lp);
            if hi - lo > limit {
                deferred.push(l);
            } else {
                local.push(l);
                span.push((lo, hi));
            }
        }
        let nd = deferred.len();
        Self {
            ncols,
            col_of_joint,
            joint_of_col,
            loops,
            local,
            deferred,
            span,
            rrow: vec![Vec::new(); ncols],
            rend: vec![0; ncols],
            rset: vec![false; ncols],
            piv: vec![false; ncols],
            work: vec![0.0; ncols],
            rrhs: vec![0.0; ncols],
            xdef: vec![0.0; 6 * nd * ncols],
            xrhs: vec![0.0; 6 * nd],
            sol: vec![0.0; ncols],
            ..Self::default()
        }
    }

    /// Number of loops of the cycle basis (equals the model's independent loops).
    pub fn nloops(&self) -> usize {
        self.loops.len()
    }

    /// Number of deferred (long) loops.
    pub fn ndeferred(&self) -> usize {
        self.deferred.len()
    }

    /// Columns found dependent by the last factorization (before the deferred rows).
    pub fn ndependent(&self) -> usize {
        self.dep.len()
    }

    /// Compressed rows and the total length of R's stored row segments.
    pub fn storage(&self) -> (usize, usize) {
        (self.crow_start.len(), self.rrow.iter().map(Vec::len).sum())
    }

    /// Total number of joint entries over the cycle basis (its sparsity).
    pub fn nnz_loops(&self) -> usize {
        self.loops.iter().map(Vec::len).sum()
    }

    fn entry(s: &[f64; 6], r: usize, sign: f64, inv_len: f64) -> f64 {
        sign * s[r] * if r < 3 { 1.0 } else { inv_len }
    }

    /// Assembles and compresses the local loops, merges them into R, and, if some columns are
    /// dependent, reduces the deferred rows against R. Returns the numerical rank.
    pub fn factor(&mut self, model: &Model, screws: &[Twist]) -> SparseRank {
        let inv_len = 1.0 / model.length_scale;
        let n = self.ncols;
        // Column norms (for the scale of the tolerance).
        let mut scale2 = 0.0f64;
        {
            let w = &mut self.work;
            w.fill(0.0);
            for lp in &self.loops {
                for &(j, _) in lp {
                    let c = self.col_of_joint[j];
                    if c != NONE {
                        let s = screws[j].as_vector();
                        for r in 0..6 {
                            let x = if r < 3 { s[r] } else { s[r] * inv_len };
                            w[c] += x * x;
                        }
                    }
                }
            }
            for &x in w.iter() {
                scale2 = scale2.max(x);
            }
        }
        let scale = scale2.sqrt();
        let tol = SPARSE_RANK_TOLERANCE * scale;
        // 1. Compress every local loop: Qᵀ B = R_loop with B the loop's 6 × width block.
        self.crow_loop.clear();
        self.crow_q.clear();
        self.crow_start.clear();
        let mut nrows = 0;
        for li in 0..self.local.len() {
            let l = self.local[li];
            let (lo, hi) = self.span[li];
            let width = hi - lo;
            let b = &mut self.block;
            b.clear();
            b.resize(6 * width, 0.0);
            for &(j, sign) in &self.loops[l] {
                let c = self.col_of_joint[j];
                if c == NONE {
                    continue;
                }
                let s: [f64; 6] = (*screws[j].as_vector()).into();
                for r in 0..6 {
                    b[r * width + c - lo] += Self::entry(&s, r, sign, inv_len);
                }
            }
            let mut q = [[0.0f64; 6]; 6];
            for (r, row) in q.iter_mut().enumerate() {
                row[r] = 1.0;
            }
            let rank = compress6(b, width, &mut q, tol);
            for (r, qr) in q.iter().enumerate().take(rank) {
                let first = (0..width)
                    .find(|&c| b[r * width + c] != 0.0)
                    .unwrap_or(width);
                if nrows == self.crow_val.len() {
                    self.crow_val.push(Vec::new());
                }
                let v = &mut self.crow_val[nrows];
                v.clear();
                v.extend_from_slice(&b[r * width..(r + 1) * width]);
                self.crow_loop.push(li);
                self.crow_q.push(*qr);
                self.crow_start
                    .push(lo + first.min(width.saturating_sub(1)));
                nrows += 1;
            }
        }
        self.crow_order.clear();
        self.crow_order.extend(0..nrows);
        {
            let starts = &self.crow_start;
            self.crow_order.sort_by_key(|&r| starts[r]);
        }
        // 2. Row-merge Givens QR with column finalization.
        for k in 0..n {
            self.rrow[k].clear();
            self.rset[k] = false;
            self.piv[k] = false;
            self.rend[k] = k;
        }
        self.events.clear();
        self.dep.clear();
        let mut min_piv = f64::INFINITY;
        let mut max_drop: Option<f64> = None;
        let mut finalized = 0;
        let mut idx = 0;
        while finalized < n || idx < nrows {
            let next_start = if idx < nrows {
                self.crow_start[self.crow_order[idx]]
            } else {
                n
            };
            while finalized < next_start.min(n) {
                let k = finalized;
                let d = if self.rset[k] {
                    self.rrow[k][0].abs()
                } else {
                    0.0
                };
                if self.rset[k] && d > tol {
                    self.piv[k] = true;
                    if d < min_piv {
                        min_piv = d;
                        self.min_col = k;
                    }
                } else {
                    self.dep.push(k);
                    if d > 0.0 {
                        max_drop = Some(max_drop.map_or(d, |m: f64| m.max(d)));
                    }
                    if self.rset[k] {
                        // Re-merge the tail of R row k from column k + 1.
                        let end = self.rend[k];
                        self.work[k..end].copy_from_slice(&self.rrow[k][..end - k]);
                        self.work[k] = 0.0;
                        self.rrow[k].clear();
                        self.rset[k] = false;
                        self.events.push(Event::Requeue(k));
                        self.travel(k + 1, end);
                    }
                }
                finalized += 1;
            }
            if idx < nrows {
                let r = self.crow_order[idx];
                let li = self.crow_loop[r];
                let (lo, hi) = self.span[li];
                self.work[lo..hi].copy_from_slice(&self.crow_val[r]);
                self.events.push(Event::Load(r));
                self.travel(self.crow_start[r], hi);
                idx += 1;
            }
        }
        let mut rank = n - self.dep.len();
        if !self.dep.is_empty() && !self.deferred.is_empty() {
            self.reduce_deferred(model, screws, None);
            let nd = self.dep.len();
            let rows = 6 * self.deferred.len();
            let xd = nalgebra::DMatrix::from_fn(rows, nd, |i, c| self.xdef[i * n + self.dep[c]]);
            let sv = xd.singular_values();
            rank += sv.iter().filter(|&&s| s > tol).count();
            if let Some(big) = sv.iter().filter(|&&s| s <= tol).copied().reduce(f64::max) {
                max_drop = Some(max_drop.map_or(big, |d: f64| d.max(big)));
            }
        }
        self.gap = (
            if scale > 0.0 && min_piv.is_finite() {
                min_piv / scale
            } else {
                0.0
            },
            max_drop.map(|d| d / scale),
        );
        SparseRank { rank, cols: n }
    }

    /// Rotates the travelling row in `work[from..end]` into R until it lands in an empty R row
    /// or is exhausted.
    fn travel(&mut self, from: usize, mut end: usize) {
        let mut k = from;
        while k < end {
            let x = self.work[k];
            if x == 0.0 {
                k += 1;
                continue;
            }
            if !self.rset[k] {
                let row = &mut self.rrow[k];
                row.clear();
                row.extend_from_slice(&self.work[k..end]);
                self.work[k..end].fill(0.0);
                self.rend[k] = end;
                self.rset[k] = true;
                self.events.push(Event::Become(k));
                return;
            }
            let rend = self.rend[k];
            if rend < end {
                self.rrow[k].resize(end - k, 0.0);
                self.rend[k] = end;
            } else if end < rend {
                end = rend;
            }
            let row = &mut self.rrow[k];
            let r = row[0];
            let rho = r.hypot(x);
            let (c, s) = (r / rho, x / rho);
            for (a, w) in row.iter_mut().zip(&mut self.work[k..end]) {
                let (ra, wa) = (*a, *w);
                *a = c * ra + s * wa;
                *w = -s * ra + c * wa;
            }
            self.work[k] = 0.0;
            self.events.push(Event::Rot(k, c, s));
            k += 1;
        }
        self.work[from.min(end)..end].fill(0.0);
        self.events.push(Event::Drop);
    }

    /// Deferred rows minus their projection on R's pivot rows: fills `xdef` (and, with a
    /// right-hand side, `xrhs`, using the transformed `rrhs`).
    fn reduce_deferred(&mut self, model: &Model, screws: &[Twist], rhs_def: Option<&[f64]>) {
        let n = self.ncols;
        let inv_len = 1.0 / model.length_scale;
        self.xdef.fill(0.0);
        for (di, &l) in self.deferred.iter().enumerate() {
            for &(j, sign) in &self.loops[l] {
                let c = self.col_of_joint[j];
                if c == NONE {
                    continue;
                }
                let s: [f64; 6] = (*screws[j].as_vector()).into();
                for r in 0..6 {
                    self.xdef[(6 * di + r) * n + c] += Self::entry(&s, r, sign, inv_len);
                }
            }
        }
        if let Some(b) = rhs_def {
            self.xrhs.copy_from_slice(b);
        }
        let rows = 6 * self.deferred.len();
        for k in 0..n {
            if !self.piv[k] {
                continue;
            }
            let rrow = &self.rrow[k];
            for i in 0..rows {
                let x = &mut self.xdef[i * n..(i + 1) * n];
                let f = x[k] / rrow[0];
                if f == 0.0 {
                    continue;
                }
                for (xc, rc) in x[k..k + rrow.len()].iter_mut().zip(rrow) {
                    *xc -= f * rc;
                }
                if rhs_def.is_some() {
                    self.xrhs[i] -= f * self.rrhs[k];
                }
            }
        }
    }

    /// Solves the loop equations for the joint rates given the right-hand side of every loop of
    /// the basis (`rhs_loop(l, r)` for loop `l`, row `r`, already scaled), after [`Self::factor`].
    /// Writes the unknown joints' values into `out` (by joint) and `drive_value` at the drive.
    /// Fails with (rank, needed) when the columns are not all determined.
    pub fn solve_with(
        &mut self,
        model: &Model,
        screws: &[Twist],
        rhs_loop: &dyn Fn(usize, usize) -> f64,
        out: &mut [f64],
        drive_value: f64,
    ) -> Result<(), (usize, usize)> {
        let n = self.ncols;
        // Compressed right-hand sides: Qᵀ b per loop.
        self.crhs.clear();
        for (r, q) in self.crow_q.iter().enumerate() {
            let l = self.local[self.crow_loop[r]];
            self.crhs
                .push((0..6).map(|i| q[i] * rhs_loop(l, i)).sum::<f64>());
        }
        // Replay the rotations.
        self.rrhs.fill(0.0);
        let mut w = 0.0;
        for ev in &self.events {
            match *ev {
                Event::Load(r) => w = self.crhs[r],
                Event::Rot(k, c, s) => {
                    let rk = self.rrhs[k];
                    self.rrhs[k] = c * rk + s * w;
                    w = -s * rk + c * w;
                }
                Event::Become(k) => self.rrhs[k] = w,
                Event::Requeue(k) => {
                    w = self.rrhs[k];
                    self.rrhs[k] = 0.0;
                }
                Event::Drop => {}
            }
        }
        self.sol.fill(0.0);
        if !self.dep.is_empty() {
            if self.deferred.is_empty() {
                return Err((n - self.dep.len(), n));
            }
            let b: Vec<f64> = self
                .deferred
                .iter()
                .flat_map(|&l| (0..6).map(move |r| (l, r)))
                .map(|(l, r)| rhs_loop(l, r))
                .collect();
            self.reduce_deferred(model, screws, Some(&b));
            let nd = self.dep.len();
            let rows = 6 * self.deferred.len();
            let xd = nalgebra::DMatrix::from_fn(rows, nd, |i, c| self.xdef[i * n + self.dep[c]]);
            let svd = xd.svd(true, true);
            let smax = svd.singular_values.max();
            let tol = SPARSE_RANK_TOLERANCE * smax.max(1.0);
            let full = svd.singular_values.iter().filter(|&&s| s > tol).count();
            if full < nd {
                return Err((n - nd + full, n));
            }
            let rb = nalgebra::DVector::from_column_slice(&self.xrhs);
            let xdsol = svd.solve(&rb, tol).map_err(|_| (n - nd, n))?;
            for (c, &k) in self.dep.iter().enumerate() {
                self.sol[k] = xdsol[c];
            }
        }
        for k in (0..n).rev() {
            if !self.piv[k] {
                continue;
            }
            let rrow = &self.rrow[k];
            let mut s = self.rrhs[k];
            for (c, rc) in rrow.iter().enumerate().skip(1) {
                s -= rc * self.sol[k + c];
            }
            self.sol[k] = s / rrow[0];
        }
        for (c, &j) in self.joint_of_col.iter().enumerate() {
            out[j] = self.sol[c];
        }
        if self.col_of_joint[model.drive.index()] == NONE {
            out[model.drive.index()] = drive_value;
        }
        Ok(())
    }

    /// The joint of the first column the last factorization found dependent, or else of its
    /// smallest pivot; `None` without columns.
    pub fn weakest_joint(&self) -> Option<usize> {
        let col = self.dep.first().copied().unwrap_or(self.min_col);
        self.joint_of_col.get(col).copied()
    }

    /// The loops of the basis (joint, sign).
    pub fn loops(&self) -> &[SignedLoop] {
        &self.loops
    }

    /// Largest absolute entry of the scaled loop equations `A q̇` over the whole basis.
    pub fn residual(&self, model: &Model, screws: &[Twist], rates: &[f64]) -> f64 {
        let inv_len = 1.0 / model.length_scale;
        let mut worst = 0.0f64;
        for lp in &self.loops {
            let mut sum = Twist::zero();
            for &(j, sign) in lp {
                sum += screws[j] * (sign * rates[j]);
            }
            let v = sum.as_vector();
            for r in 0..6 {
                let scale = if r < 3 { 1.0 } else { inv_len };
                worst = worst.max((v[r] * scale).abs());
            }
        }
        worst
    }
}

/// Householder QR with column pivoting of the 6 × `width` row-major block `b`, in place:
/// `b ← Qᵀ b` (rows below the rank are dropped as zero) and `q ← Qᵀ q`. Returns the rank: the
/// number of steps whose remaining column norm exceeds `tol`.
fn compress6(b: &mut [f64], width: usize, q: &mut [[f64; 6]; 6], tol: f64) -> usize {
    let mut used = [false; 64];
    let mut rank = 0;
    for k in 0..6.min(width) {
        // Pivot column: the unused one with the largest remaining norm in rows k..6.
        let mut best = (0.0, NONE);
        for c in 0..width {
            if c < 64 && used[c] {
                continue;
            }
            let nrm: f64 = (k..6).map(|r| b[r * width + c].powi(2)).sum();
            if nrm > best.0 {
                best = (nrm, c);
            }
        }
        let (nrm2, c) = best;
        let norm = nrm2.sqrt();
        if c == NONE || norm <= tol {
            break;
        }
        if c < 64 {
            used[c] = true;
        }
        let x0 = b[k * width + c];
        let alpha = if x0 > 0.0 { -norm } else { norm };
        let mut v = [0.0f64; 6];
        v[k] = x0 - alpha;
        for r in k + 1..6 {
            v[r] = b[r * width + c];
        }
        let vv: f64 = v.iter().map(|x| x * x).sum();
        if vv > 0.0 {
            for cc in 0..width {
                let dot: f64 = (k..6).map(|r| v[r] * b[r * width + cc]).sum();
                let f = 2.0 * dot / vv;
                for r in k..6 {
                    b[r * width + cc] -= f * v[r];
                }
            }
            for cc in 0..6 {
                let dot: f64 = (k..6).map(|r| v[r] * q[r][cc]).sum();
                let f = 2.0 * dot / vv;
                for (qr, vr) in q.iter_mut().zip(&v).skip(k) {
                    qr[cc] -= f * vr;
                }
            }
        }
        for r in k + 1..6 {
            b[r * width + c] = 0.0;
        }
        rank += 1;
    }
    rank
}

/// Cycles up to `2 · CYCLE_RADIUS + 1` joints long are candidates for the short cycle basis.
/// The double hoop's local cycles (3R chord loops, scissors–node loops) have 4 to 6 joints.
const CYCLE_RADIUS: usize = 4;

/// A basis of the cycle space made of short cycles (Horton's candidates, restricted to balls of
/// radius [`CYCLE_RADIUS`]): for every body v and every edge (x, y) off v's breadth-first tree
/// inside the ball, the cycle v → x → y → v; sorted by length and kept greedily when
/// independent over GF(2) of those kept; completed with the model's fundamental loops.
fn short_cycle_basis(model: &Model) -> Vec<SignedLoop> {
    let nb = model.nbodies();
    let nj = model.njoints();
    let need = model.topology.loops.len();
    let mut adj: Vec<Vec<(usize, usize)>> = vec![Vec::new(); nb];
    for (k, j) in model.joints.iter().enumerate() {
        adj[j.parent.index()].push((k, j.child.index()));
        adj[j.child.index()].push((k, j.parent.index()));
    }
    // Candidates.
    let mut cands: Vec<Vec<(usize, usize)>> = Vec::new(); // (joint, from body) steps
    let mut seen_sets: std::collections::HashSet<Vec<usize>> = std::collections::HashSet::new();
    let mut depth = vec![NONE; nb];
    let mut prev: Vec<(usize, usize)> = vec![(NONE, NONE); nb];
    let mut touched: Vec<usize> = Vec::new();
    for v in 0..nb {
        for &t in &touched {
            depth[t] = NONE;
        }
        touched.clear();
        depth[v] = 0;
        touched.push(v);
        let mut queue = VecDeque::from([v]);
        let mut tree_edge = std::collections::HashSet::new();
        while let Some(x) = queue.pop_front() {
            if depth[x] == CYCLE_RADIUS {
                continue;
            }
            for &(k, y) in &adj[x] {
                if depth[y] == NONE {
                    depth[y] = depth[x] + 1;
                    prev[y] = (k, x);
                    tree_edge.insert(k);
                    touched.push(y);
                    queue.push_back(y);
                }
            }
        }
        let path = |mut b: usize| {
            let mut p = Vec::new();
            while b != v {
                let (k, x) = prev[b];
                p.push((k, x, b));
                b = x;
            }
            p
        };
        for &x in &touched {
            for &(k, y) in &adj[x] {
                if k >= nj || tree_edge.contains(&k) || depth[y] == NONE || x > y {
                    continue;
                }
                let (px, py) = (path(x), path(y));
                let jx: Vec<usize> = px.iter().map(|t| t.0).collect();
                if py.iter().any(|t| jx.contains(&t.0)) {
                    continue; // not a simple cycle through v
                }
                // v → … → x (reverse of px), x → y over k, y → … → v (py).
                let mut steps: Vec<(usize, usize)> = px.iter().rev().map(|t| (t.0, t.1)).collect();
                steps.push((k, x));
                steps.extend(py.iter().map(|t| (t.0, t.2)));
                let mut key: Vec<usize> = steps.iter().map(|t| t.0).collect();
                key.sort_unstable();
                if seen_sets.insert(key) {
                    cands.push(steps);
                }
            }
        }
    }
    cands.sort_by_key(Vec::len);
    let words = nj.div_ceil(64);
    let mut basis: Vec<Vec<u64>> = Vec::new();
    let mut pivot_of: Vec<usize> = vec![NONE; nj];
    let mut insert = |joints: &mut dyn Iterator<Item = usize>| -> bool {
        let mut v = vec![0u64; words];
        for j in joints {
            v[j / 64] ^= 1 << (j % 64);
        }
        let mut w0 = 0;
        loop {
            let Some(w) = v[w0..].iter().position(|&x| x != 0).map(|w| w + w0) else {
                return false;
            };
            w0 = w;
            let bit = 64 * w + v[w].trailing_zeros() as usize;
            let i = pivot_of[bit];
            if i == NONE {
                pivot_of[bit] = basis.len();
                basis.push(v);
                return true;
            }
            for (a, b) in v[w..].iter_mut().zip(&basis[i][w..]) {
                *a ^= b;
            }
        }
    };
    let mut out: Vec<SignedLoop> = Vec::with_capacity(need);
    for steps in &cands {
        if out.len() == need {
            break;
        }
        if insert(&mut steps.iter().map(|t| t.0)) {
            // A step from body `from` over joint k adds +q̇_k $_k if `from` is k's parent.
            let mut cycle: SignedLoop = steps
                .iter()
                .map(|&(k, from)| {
                    let sign = if model.joints[k].parent.index() == from {
                        1.0
                    } else {
                        -1.0
                    };
                    (k, sign)
                })
                .collect();
            cycle.sort_by_key(|t| t.0);
            out.push(cycle);
        }
    }
    for lp in &model.topology.loops {
        if out.len() == need {
            break;
        }
        if insert(&mut lp.joints.iter().map(|t| t.0.index())) {
            out.push(lp.joints.iter().map(|&(j, s)| (j.index(), s)).collect());
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::{self, RankMethod, Solver};
    use crate::mechanisms::{double_hoop, sle3};
    use crate::model::{Data, Placement};

    fn screws_at(model: &Model, q: f64) -> Vec<Twist> {
        let mut pl = Placement::default();
        kinematics::place(model, q, &mut pl).unwrap();
        pl.joints
            .iter()
            .map(|j| Twist::revolute(&j.axis, &j.point))
            .collect()
    }

    /// Rates per unit drive rate by the sparse solver with deferral `limit`.
    fn rates(model: &Model, q: f64, limit: Option<usize>) -> Result<Vec<f64>, (usize, usize)> {
        let screws = screws_at(model, q);
        let mut qr = SparseQr::with_deferral(model, false, limit);
        qr.factor(model, &screws);
        let drive = model.drive.index();
        let inv_len = 1.0 / model.length_scale;
        let coef: Vec<f64> = qr
            .loops()
            .iter()
            .map(|lp| lp.iter().find(|t| t.0 == drive).map_or(0.0, |t| t.1))
            .collect();
        let sd = *screws[drive].as_vector();
        let mut out = vec![0.0; model.njoints()];
        qr.solve_with(
            model,
            &screws,
            &|l, r| -coef[l] * sd[r] * if r < 3 { 1.0 } else { inv_len },
            &mut out,
            1.0,
        )?;
        Ok(out)
    }

    /// Deferring loops (down to all of them) exercises the Schur complement on the dependent
    /// columns; rank and rates must not change.
    #[test]
    fn deferred_loops_give_the_same_rank_and_rates() {
        let sle = sle3::build(&sle3::TripleSleParams::default()).unwrap();
        let hoop = double_hoop::build(&double_hoop::DoubleHoopParams {
            sides: 4,
            ..Default::default()
        })
        .unwrap();
        for (model, qs) in [(&sle, [0.5, 1.2]), (&hoop, [0.4, 1.9])] {
            for q in qs {
                let mut dense = Data::with_solver(model, Solver::DenseQr);
                kinematics::update(model, &mut dense, q).unwrap();
                let svd = kinematics::mobility_at_with(model, q, RankMethod::Svd)
                    .unwrap()
                    .rank;
                for limit in [Some(0), Some(12), Some(30), None] {
                    let screws = screws_at(model, q);
                    let mut qr = SparseQr::with_deferral(model, true, limit);
                    assert_eq!(qr.factor(model, &screws).rank, svd, "{limit:?}");
                    let u = rates(model, q, limit).unwrap();
                    for (a, b) in u.iter().zip(&dense.rate_ratios) {
                        assert!(
                            (a - b).abs() <= 1e-9 * (1.0 + b.abs()),
                            "{limit:?}: {a} {b}"
                        );
                    }
                }
            }
        }
        // Singular: the SLE flat, the hoop fully deployed.
        let phi = double_hoop::DoubleHoopParams::default().phi;
        for (model, q, svd_rank) in [(&sle, std::f64::consts::FRAC_PI_2, 11), (&hoop, phi, 92)] {
            for limit in [Some(0), Some(12), None] {
                let screws = screws_at(model, q);
                let mut qr = SparseQr::with_deferral(model, true, limit);
                assert_eq!(qr.factor(model, &screws).rank, svd_rank, "{limit:?}");
                assert!(rates(model, q, limit).is_err());
            }
        }
    }
}
