//! The spacecraft bus: free rotation invariants, the response to a load, bad input.

use nalgebra::{Matrix3, Vector3};
use screwfmu::bus::{Bus, BusLoad, BusParams, BusState};

#[test]
fn torque_free_rotation_conserves_angular_momentum_and_energy() {
    let bus = Bus::new(BusParams::default()).unwrap();
    let mut s = BusState {
        omega: Vector3::new(0.3, -0.5, 0.2),
        ..Default::default()
    };
    let h0 = bus.angular_momentum(&s);
    let k = |s: &BusState| 0.5 * s.omega.dot(&(bus.params.inertia * s.omega));
    let k0 = k(&s);
    for _ in 0..100 {
        bus.step(&mut s, &BusLoad::default(), 0.1).unwrap();
    }
    // RK4 at 1 ms substeps: local error ~ (ω h)⁵ ≈ 1e-17; 1e-11 leaves rounding room.
    assert!((bus.angular_momentum(&s) - h0).norm() <= 1e-11 * h0.norm());
    assert!((k(&s) - k0).abs() <= 1e-11 * k0);
    assert!((s.t - 10.0).abs() < 1e-12);
}

#[test]
fn a_load_at_the_attachment_point_moves_and_turns_the_bus() {
    let bus = Bus::new(BusParams {
        inertia: Matrix3::from_diagonal(&Vector3::new(10.0, 20.0, 30.0)),
        mass: 100.0,
        attach: Vector3::new(0.0, 0.0, 1.0),
    })
    .unwrap();
    let load = BusLoad {
        force: Vector3::new(2.0, 0.0, 0.0),
        torque: Vector3::zeros(),
    };
    let s0 = BusState::default();
    // At rest: α = I⁻¹ (attach × F) = (0, 2/20, 0); a_O = F/m + α × attach.
    let alpha = bus.alpha(&s0.omega, &load);
    assert!((alpha - Vector3::new(0.0, 0.1, 0.0)).norm() < 1e-15);
    let a = bus.attach_accel(&s0, &load);
    assert!((a - Vector3::new(0.02 + 0.1, 0.0, 0.0)).norm() < 1e-15);
    let mut s = s0;
    bus.step(&mut s, &load, 0.5).unwrap();
    // Linear momentum grows at F (the force turns with the body only to second order here).
    assert!((s.velocity.x * 100.0 - 1.0).abs() < 2e-3);
    assert!(s.omega.y > 0.0499 && s.omega.y < 0.0501);
}

#[test]
fn invalid_parameters_and_inputs_are_errors() {
    assert!(
        Bus::new(BusParams {
            mass: 0.0,
            ..Default::default()
        })
        .is_err()
    );
    assert!(
        Bus::new(BusParams {
            inertia: Matrix3::from_diagonal(&Vector3::new(1.0, -1.0, 1.0)),
            ..Default::default()
        })
        .is_err()
    );
    let bus = Bus::new(BusParams::default()).unwrap();
    let mut s = BusState::default();
    assert!(bus.step(&mut s, &BusLoad::default(), 0.0).is_err());
    assert!(bus.step(&mut s, &BusLoad::default(), f64::NAN).is_err());
    assert!(bus.step(&mut s, &BusLoad::default(), 1e300).is_err());
    let bad = BusLoad {
        force: Vector3::new(f64::INFINITY, 0.0, 0.0),
        ..Default::default()
    };
    assert!(bus.step(&mut s, &bad, 0.1).is_err());
    assert_eq!(s, BusState::default());
}

// ---------------------------------------------------------------------------------------
// A rigid load integrated with the bus (`LoadInertia`, the state-effector coupling).

use nalgebra::Matrix6;
use screwfmu::bus::{BusError, LoadInertia};

/// Rounding of one 6×6 Cholesky solve against the single body's 3×3 inverse: both are
/// backward stable, so they agree to ~κ ε with κ the condition number of the combined
/// spatial inertia (4.5 for the bodies below, printed), i.e. ~1e-15 (measured ≤ 8.4e-16);
/// 1e-14 relative leaves a factor of ten for the sums that build the right-hand sides.
const ROUNDING_TOL: f64 = 1e-14;

/// A bus with products of inertia and an off-axis attachment point.
fn general_bus() -> Bus {
    Bus::new(BusParams {
        mass: 750.0,
        inertia: Matrix3::new(700.0, 15.0, 6.0, 15.0, 950.0, -9.0, 6.0, -9.0, 620.0),
        attach: Vector3::new(0.2, -0.1, 1.1),
    })
    .unwrap()
}

/// `m (|c|² E − c cᵀ)`: the parallel-axis term.
fn shift(m: f64, c: &Vector3<f64>) -> Matrix3<f64> {
    (Matrix3::identity() * c.norm_squared() - c * c.transpose()) * m
}

/// A rigid load of 300 kg, centre of mass (0.4, 0.3, 2.5) from the attachment point, an
/// inertia about its centre of mass with products; `I_L` about the attachment point.
fn rigid_load() -> LoadInertia {
    let (m, c) = (300.0, Vector3::new(0.4, 0.3, 2.5));
    let i_c = Matrix3::new(400.0, -20.0, 10.0, -20.0, 350.0, 30.0, 10.0, 30.0, 500.0);
    LoadInertia {
        mass: m,
        com: c,
        inertia: i_c + shift(m, &c),
    }
}

/// The bus and the load as one rigid bus: mass, centre of mass, inertia about it, and the
/// attachment point relative to the combined centre of mass (derived independently of the
/// bus's 6×6 equations: parallel axes through the combined centre of mass).
fn combined(bus: &Bus, l: &LoadInertia) -> Bus {
    let p = &bus.params;
    let m = p.mass + l.mass;
    let r = -p.attach;
    let c = (r * p.mass + l.com * l.mass) / m;
    // Each part's inertia about its own centre of mass, moved to the combined one.
    let i_lc = l.inertia - shift(l.mass, &l.com);
    let i = p.inertia + shift(p.mass, &(r - c)) + i_lc + shift(l.mass, &(l.com - c));
    Bus::new(BusParams {
        mass: m,
        inertia: i,
        attach: -c,
    })
    .unwrap()
}

/// The wrench a rigid load exerts on the bus at zero acceleration of the bus (its bias
/// wrench; at α = 0, a_O = 0 the load's centre of mass accelerates at ω × (ω × c_L) and its
/// angular momentum about O, I_L ω, changes at ω × I_L ω in I).
fn bias(l: &LoadInertia, w: &Vector3<f64>) -> BusLoad {
    BusLoad {
        force: -(w.cross(&w.cross(&l.com)) * l.mass),
        torque: -w.cross(&(l.inertia * w)),
    }
}

fn rel(a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
    (a - b).norm() / b.norm()
}

#[test]
fn a_rigid_load_moves_with_the_bus_like_one_body_with_the_combined_mass_properties() {
    let bus = general_bus();
    let l = rigid_load();
    let one = combined(&bus, &l);
    let p = &bus.params;
    let r = -p.attach;
    let m_o = {
        let i_o = p.inertia + shift(p.mass, &r);
        let mc = (r * p.mass).cross_matrix();
        let mut x = Matrix6::zeros();
        x.fixed_view_mut::<3, 3>(0, 0).copy_from(&i_o);
        x.fixed_view_mut::<3, 3>(0, 3).copy_from(&mc);
        x.fixed_view_mut::<3, 3>(3, 0).copy_from(&(-mc));
        x.fixed_view_mut::<3, 3>(3, 3)
            .copy_from(&Matrix3::from_diagonal_element(p.mass));
        x + l.spatial_inertia()
    };
    let sv = m_o.singular_values();
    println!(
        "condition number of bus + load about O: {:.1}",
        sv.max() / sv.min()
    );
    let ext = BusLoad {
        force: Vector3::new(10.0, -20.0, 5.0),
        torque: Vector3::new(1.0, 2.0, -3.0),
    };
    // At rest the load's bias wrench is zero: the external wrench alone. Then tumbling, with
    // the bias wrench of the rigid load at that ω added.
    for w in [
        Vector3::zeros(),
        Vector3::new(0.2, -0.1, 0.3),
        Vector3::new(-1.5, 0.7, 2.0),
    ] {
        let b = bias(&l, &w);
        let load = BusLoad {
            force: ext.force + b.force,
            torque: ext.torque + b.torque,
        };
        let (alpha, a_o) = bus.accelerations_with(&w, &load, &l).unwrap();
        let s = BusState {
            omega: w,
            ..Default::default()
        };
        let (alpha1, a_o1) = (one.alpha(&w, &ext), one.attach_accel(&s, &ext));
        let (ea, eo) = (rel(&alpha, &alpha1), rel(&a_o, &a_o1));
        println!("ω = {w:?}: α rel. error {ea:.1e}, a_O rel. error {eo:.1e}");
        assert!(
            ea <= ROUNDING_TOL && eo <= ROUNDING_TOL,
            "{alpha} {alpha1} {a_o} {a_o1}"
        );
        // Not vacuous: the load changes the answer (the bus alone is far off).
        assert!(rel(&bus.alpha(&w, &load), &alpha1) > 0.1);
        // The outputs report the same α and a_O.
        let o = bus.outputs_with(&s, &load, &l).unwrap();
        assert_eq!((o.alpha, o.accel), (alpha, a_o));
    }
}

#[test]
fn a_zero_load_is_the_plain_bus_bit_for_bit() {
    let bus = general_bus();
    let load = BusLoad {
        force: Vector3::new(10.0, -20.0, 5.0),
        torque: Vector3::new(1.0, 2.0, -3.0),
    };
    let zero = LoadInertia::default();
    let s0 = BusState {
        omega: Vector3::new(0.2, -0.1, 0.3),
        ..Default::default()
    };
    let (mut a, mut b) = (s0, s0);
    for _ in 0..50 {
        bus.step(&mut a, &load, 0.0137).unwrap();
        bus.step_with(&mut b, &load, &zero, 0.0137).unwrap();
    }
    assert_eq!(a, b);
    assert_eq!(
        bus.outputs(&a, &load),
        bus.outputs_with(&a, &load, &zero).unwrap()
    );
    assert_eq!(
        bus.accelerations_with(&a.omega, &load, &zero).unwrap(),
        (bus.alpha(&a.omega, &load), bus.attach_accel(&a, &load))
    );
    // A load is not zero: it changes the motion.
    let mut c = s0;
    for _ in 0..50 {
        bus.step_with(&mut c, &load, &rigid_load(), 0.0137).unwrap();
    }
    assert!((c.omega - a.omega).norm() > 1e-3);
}

#[test]
fn a_tumbling_bus_with_the_loads_bias_wrench_fed_per_step_converges_at_first_order() {
    // The bias wrench held over each communication step h (as a master feeds it) against
    // the one rigid body: the error at T is O(h) (the held bias lags ω by up to h).
    let bus = general_bus();
    let l = rigid_load();
    let one = combined(&bus, &l);
    let w0 = Vector3::new(0.2, -0.1, 0.3);
    let ext = BusLoad {
        force: Vector3::new(10.0, -20.0, 5.0),
        torque: Vector3::new(1.0, 2.0, -3.0),
    };
    let t_end = 2.0;
    let mut reference = BusState {
        omega: w0,
        ..Default::default()
    };
    one.step(&mut reference, &ext, t_end).unwrap();
    let mut errors = Vec::new();
    for n in [50, 100, 200, 400] {
        let h = t_end / n as f64;
        let mut s = BusState {
            omega: w0,
            ..Default::default()
        };
        for _ in 0..n {
            let b = bias(&l, &s.omega);
            let load = BusLoad {
                force: ext.force + b.force,
                torque: ext.torque + b.torque,
            };
            bus.step_with(&mut s, &load, &l, h).unwrap();
        }
        let e = (s.omega - reference.omega).norm() / reference.omega.norm();
        let ea = s.attitude.angle_to(&reference.attitude);
        println!("h = {h:.4} s: |Δω|/|ω| = {e:.3e}, attitude error {ea:.3e} rad");
        errors.push((e, ea));
    }
    for k in 1..errors.len() {
        for (prev, now) in [
            (errors[k - 1].0, errors[k].0),
            (errors[k - 1].1, errors[k].1),
        ] {
            // First order: halving h halves the error (ratio 2, within ±15 % for the O(h²)
            // remainder at these steps).
            let ratio = prev / now;
            assert!((1.7..=2.3).contains(&ratio), "ratio {ratio}: {errors:?}");
        }
    }
    // And it is small: ω(T) to 1e-3 at h = 5 ms.
    assert!(errors[3].0 < 1e-3, "{errors:?}");
}

#[test]
fn bad_load_mass_properties_are_errors_and_change_nothing() {
    let bus = general_bus();
    let good = rigid_load();
    let mut s = BusState {
        omega: Vector3::new(0.2, -0.1, 0.3),
        ..Default::default()
    };
    let s0 = s;
    let load = BusLoad::default();
    let mut nan_com = good;
    nan_com.com.y = f64::NAN;
    let mut inf_i = good;
    inf_i.inertia.m22 = f64::INFINITY;
    let mut asym = good;
    asym.inertia.m12 += 1.0;
    // A negative inertia larger than the bus's: not positive definite.
    let mut not_pd = good;
    not_pd.inertia.m11 = -5000.0;
    // Negative mass.
    let neg = LoadInertia { mass: -1.0, ..good };
    // Cancels the bus's inertia exactly about x: singular (not positive definite).
    let p = &bus.params;
    let i_o = p.inertia + shift(p.mass, &(-p.attach));
    let singular = LoadInertia {
        mass: 0.0,
        com: Vector3::zeros(),
        inertia: Matrix3::from_diagonal(&Vector3::new(-i_o.m11, 0.0, 0.0))
            + Matrix3::new(
                0.0, -i_o.m12, -i_o.m13, -i_o.m12, 0.0, 0.0, -i_o.m13, 0.0, 0.0,
            ),
    };
    for (what, l, msg) in [
        ("NaN centre of mass", nan_com, "finite"),
        ("infinite inertia", inf_i, "finite"),
        ("asymmetric inertia", asym, "symmetric"),
        ("not positive definite", not_pd, "not positive definite"),
        ("negative mass", neg, ">= 0"),
        ("singular", singular, "not positive definite"),
    ] {
        let e = bus.step_with(&mut s, &load, &l, 0.01).unwrap_err();
        assert!(matches!(e, BusError::LoadInertia(_)), "{what}: {e:?}");
        assert!(e.to_string().contains(msg), "{what}: {e}");
        assert_eq!(s, s0, "{what}");
        assert!(bus.outputs_with(&s, &load, &l).is_err(), "{what}");
        assert!(
            bus.accelerations_with(&s.omega, &load, &l).is_err(),
            "{what}"
        );
    }
    bus.step_with(&mut s, &load, &good, 0.01).unwrap();
    assert_ne!(s, s0);
}
