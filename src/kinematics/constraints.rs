//! The screw constraint matrix of the independent loops.

use crate::model::Model;
use crate::screw::Twist;
use nalgebra::DMatrix;

/// The `6L × C` screw constraint matrix: block row `l` holds `sign_j $_c` in column `c` for every
/// coordinate `c` of every joint `j` of loop `l` (paper 2, Eqs. 14–18; one column per joint
/// coordinate, SPEC §6: for revolute joints alone, one per joint). With `scale_linear`, the linear rows are divided by
/// the model's length scale (this changes no rank and no solution, only the conditioning).
pub fn constraint_matrix(model: &Model, screws: &[Twist], scale_linear: bool) -> DMatrix<f64> {
    let loops = &model.topology.loops;
    let mut a = DMatrix::zeros(6 * loops.len(), model.ncoords());
    let inv_len = if scale_linear {
        1.0 / model.length_scale
    } else {
        1.0
    };
    for (l, lp) in loops.iter().enumerate() {
        for &(jc, sign) in &lp.coords {
            let s = screws[jc].as_vector();
            for r in 0..6 {
                let scale = if r < 3 { 1.0 } else { inv_len };
                a[(6 * l + r, jc)] = sign * s[r] * scale;
            }
        }
    }
    a
}
