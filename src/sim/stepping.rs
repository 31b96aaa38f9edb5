//! The motion-driven step rule (driveMode = 0): how `fmi2DoStep(tc, h)` carries the commanded
//! motion from the inputs at `tc` to `tc + h`, where the outputs are evaluated.
//!
//! The motion over a step is the Taylor polynomial of the inputs,
//! `q(τ) = q₀ + q̇₀ τ + q̈₀ τ²/2 + j τ³/6 + s τ⁴/24`, with `q₀, q̇₀, q̈₀` = `angle_in`,
//! `speed_in`, `accel_in` and the jerk `j` and snap `s`:
//!
//! - given by the host through `fmi2SetRealInputDerivatives` (order 1 and 2 of `accel_in`, or
//!   the same derivatives of `speed_in` or `angle_in` at orders 2, 3 and 3, 4) for the next
//!   step: then the step is exact for polynomial inputs of degree ≤ 4;
//! - else the jerk is estimated from the previous step's inputs ([`estimate_jerk`]), `s = 0`:
//!   the acceleration at `tc + h` is then right to `O(h²)` (`h² q⁽⁴⁾`), not `O(h)` as with the
//!   acceleration held;
//! - else (the first step, after `fmi2Reset`, or after a jump in the inputs) `j = s = 0`.

/// Largest relative disagreement between the jerk from the change of `accel_in` and from the
/// change of `speed_in` over the last step for which the inputs count as one smooth motion:
/// for a smooth motion the two differ by `h q⁽⁴⁾/6` (so at this ratio the step is still six
/// times shorter than the jerk's own time scale), while a jump of the acceleration makes the
/// first `Δa/h` and leaves the second.
pub const JUMP_RATIO: f64 = 0.5;

/// The jerk at `t` (rad/s³) from the motion inputs `(q, q̇, q̈)` at `t` and those of the previous
/// step `prev = (t_p, q_p, q̇_p, q̈_p)`, or `None` when there is none (no previous step, time not
/// increasing) or the inputs jumped.
///
/// With `j_a = (q̈ − q̈_p)/h` and `j_v = 2 (q̇ − q̇_p − q̈_p h)/h²` (the jerk over the step from the
/// acceleration and from the rate), the estimate is `4 j_a − 3 j_v`, the jerk at `t` of the
/// quartic through both rates and accelerations (exact for inputs of degree ≤ 4, error `O(h²)`
/// otherwise). A jump: `|j_a − j_v| > JUMP_RATIO · max(|j_a|, |j_v|)`.
pub fn estimate_jerk(prev: Option<[f64; 4]>, t: f64, qd: f64, qdd: f64) -> Option<f64> {
    let [tp, _, qd_p, qdd_p] = prev?;
    let h = t - tp;
    if !(h > 0.0 && h.is_finite()) {
        return None;
    }
    let j_a = (qdd - qdd_p) / h;
    let j_v = 2.0 * (qd - qd_p - qdd_p * h) / (h * h);
    let jerk = 4.0 * j_a - 3.0 * j_v;
    ((j_a - j_v).abs() <= JUMP_RATIO * j_a.abs().max(j_v.abs()) && jerk.is_finite()).then_some(jerk)
}

/// The motion `(q, q̇, q̈)` at `τ` (s) after the inputs `(q₀, q̇₀, q̈₀)` under jerk `j` and snap `s`.
pub fn carry(q0: f64, qd0: f64, qdd0: f64, jerk: f64, snap: f64, tau: f64) -> (f64, f64, f64) {
    let t = tau;
    let q = q0 + t * (qd0 + t * (qdd0 / 2.0 + t * (jerk / 6.0 + t * snap / 24.0)));
    let qd = qd0 + t * (qdd0 + t * (jerk / 2.0 + t * snap / 6.0));
    let qdd = qdd0 + t * (jerk + t * snap / 2.0);
    (q, qd, qdd)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_estimate_is_exact_for_quartic_inputs_and_refuses_a_jump() {
        // q = t⁴/24 + t³/6: q̈ = t²/2 + t, q⃛ = t + 1.
        let m = |t: f64| (t * t * t / 6.0 + t * t / 2.0, t * t / 2.0 + t);
        let (tp, t) = (0.3, 0.31);
        let (v_p, a_p) = m(tp);
        let (v, a) = m(t);
        let j = estimate_jerk(Some([tp, 0.0, v_p, a_p]), t, v, a).unwrap();
        assert!((j - (t + 1.0)).abs() < 1e-9, "{j}");
        assert_eq!(
            estimate_jerk(Some([tp, 0.0, v_p, a_p]), t, v, a + 1.0),
            None
        );
        assert_eq!(estimate_jerk(None, t, v, a), None);
        assert_eq!(estimate_jerk(Some([t, 0.0, v_p, a_p]), t, v, a), None);
    }

    #[test]
    fn carrying_is_the_taylor_polynomial() {
        let (q, qd, qdd) = carry(1.0, 2.0, 3.0, 4.0, 5.0, 0.5);
        let t: f64 = 0.5;
        let want =
            1.0 + 2.0 * t + 3.0 * t * t / 2.0 + 4.0 * t.powi(3) / 6.0 + 5.0 * t.powi(4) / 24.0;
        assert!((q - want).abs() < 1e-15, "{q} vs {want}");
        assert!((qd - (2.0 + 3.0 * t + 2.0 * t * t + 5.0 * t.powi(3) / 6.0)).abs() < 1e-15);
        assert!((qdd - (3.0 + 4.0 * t + 2.5 * t * t)).abs() < 1e-15);
    }
}
