//! The mechanism seen from its base (SPEC §4): mass properties, momenta, interface wrench and
//! the loads of a moving base.

use nalgebra::{DVector, Vector3};
use screwfmu::dynamics::base::{BaseMotion, base_wrench, inverse_dynamics_moving, mass_properties};
use screwfmu::dynamics::{self, body_wrench};
use screwfmu::graph::BodyId;
use screwfmu::kinematics;
use screwfmu::mechanisms::sle3::{self, TripleSleParams};
use screwfmu::model::{Data, Model};

/// Richardson central differences (step 1e-3): see `sle3_kinematics::FD_TOL`.
const FD_TOL: f64 = 1e-9;

fn richardson<F: Fn(f64) -> DVector<f64>>(f: F, x: f64) -> DVector<f64> {
    let h = 1e-3;
    let d = |h: f64| (f(x + h) - f(x - h)) / (2.0 * h);
    (d(h / 2.0) * 4.0 - d(h)) / 3.0
}

fn at(m: &Model, q: f64) -> Data {
    let mut d = Data::new(m);
    kinematics::update(m, &mut d, q).unwrap();
    d
}

fn close(a: &DVector<f64>, b: &DVector<f64>, tol: f64) -> bool {
    (a - b).amax() <= tol * (1.0 + b.amax())
}

#[test]
fn mass_properties_match_the_sum_of_spatial_inertias() {
    let m = sle3::build(&TripleSleParams::default()).unwrap();
    for q in [0.2, 0.7, 1.3] {
        let d = at(&m, q);
        let mp = mass_properties(&m, &d, 0.9);
        let mut total = nalgebra::Matrix6::zeros();
        let mut momentum = nalgebra::Vector6::zeros();
        for b in 1..m.nbodies() {
            total += d.inertias[b].matrix();
            momentum += d.inertias[b].matrix() * (d.jacobians[b].as_vector() * 0.9);
        }
        let mass = total[(3, 3)];
        // [[I_O, m[c]], [−m[c], m E]]: the off-diagonal block holds the first moment.
        let first = Vector3::new(total[(2, 4)], total[(0, 5)], total[(1, 3)]);
        assert!((mp.mass - mass).abs() < 1e-14);
        assert!(
            (mp.mass - (5.0 * 0.025 + 6.0 * 0.5)).abs() < 1e-14,
            "hub 0 is the base"
        );
        assert!((mp.com * mass - first).norm() < 1e-13);
        assert!((mp.inertia - total.fixed_view::<3, 3>(0, 0)).norm() < 1e-12);
        assert!((mp.angular_momentum - momentum.fixed_rows::<3>(0)).norm() < 1e-12);
        assert!((mp.momentum - momentum.fixed_rows::<3>(3)).norm() < 1e-12);
    }
}

#[test]
fn mass_property_rates_match_finite_differences() {
    let m = sle3::build(&TripleSleParams::default()).unwrap();
    let props = |q: f64| {
        let d = at(&m, q);
        let mp = mass_properties(&m, &d, 1.0);
        DVector::from_iterator(12, mp.com.iter().chain(mp.inertia.iter()).copied())
    };
    for q in [0.2, 0.7, 1.3] {
        let d = at(&m, q);
        let mp = mass_properties(&m, &d, 1.0);
        let rates = DVector::from_iterator(
            12,
            mp.com_rate.iter().chain(mp.inertia_rate.iter()).copied(),
        );
        let fd = richardson(props, q);
        assert!(close(&rates, &fd, FD_TOL), "at β = {q}: {rates} vs {fd}");
    }
}

#[test]
fn fixed_base_wrench_is_gravity_minus_the_rate_of_momentum() {
    // SPEC §4: base.force = mass·g − dp/dt, base.torque = Σ r × m g − dL/dt.
    let m = sle3::build(&TripleSleParams::default()).unwrap();
    let momenta = |t: f64| {
        let (q, qd, _) = sle3::default_scenario(t);
        let mp = mass_properties(&m, &at(&m, q), qd);
        DVector::from_iterator(
            6,
            mp.angular_momentum
                .iter()
                .chain(mp.momentum.iter())
                .copied(),
        )
    };
    for k in 1..20 {
        let t = k as f64 * 0.1;
        let (q, qd, qdd) = sle3::default_scenario(t);
        let d = at(&m, q);
        let w = base_wrench(&m, &d, qd, qdd, &BaseMotion::default());
        let mp = mass_properties(&m, &d, qd);
        let rate = richardson(momenta, t);
        let g = m.gravity;
        let force = g * mp.mass - rate.fixed_rows::<3>(3);
        let torque = (mp.com * mp.mass).cross(&g) - rate.fixed_rows::<3>(0);
        let expected = DVector::from_iterator(6, torque.iter().chain(force.iter()).copied());
        let got = DVector::from_iterator(6, w.as_vector().iter().copied());
        assert!(
            close(&got, &expected, FD_TOL * 10.0),
            "t = {t}: {got} vs {expected}"
        );
    }
}

#[test]
fn zero_base_motion_gives_the_fixed_base_results() {
    let m = sle3::build(&TripleSleParams::default()).unwrap();
    let d = at(&m, 0.8);
    let zero = BaseMotion::default();
    assert_eq!(
        inverse_dynamics_moving(&m, &d, 0.4, -0.3, &zero).to_bits(),
        dynamics::inverse_dynamics(&m, &d, 0.4, -0.3).to_bits()
    );
    let mut sum = screwfmu::screw::Wrench::zero();
    for b in 1..m.nbodies() {
        sum += body_wrench(&m, &d, BodyId(b as u32), 0.4, -0.3);
    }
    // The base wrench sums `c × f + I_c α + ω × I_c ω` per body rather than the spatial
    // Newton–Euler form: equal to rounding of the ~50 N·m terms.
    let w = base_wrench(&m, &d, 0.4, -0.3, &zero);
    assert!((w.as_vector() + sum.as_vector()).amax() <= 1e-13 * sum.as_vector().amax());
}

#[test]
fn base_acceleration_acts_like_a_change_of_gravity() {
    let p = TripleSleParams::default();
    let m = sle3::build(&p).unwrap();
    let a = Vector3::new(0.3, -1.1, 2.5);
    let shifted = sle3::build(&TripleSleParams { g: p.g - a, ..p }).unwrap();
    let base = BaseMotion {
        accel: a,
        ..Default::default()
    };
    for q in [0.3, 0.9] {
        let (d, ds) = (at(&m, q), at(&shifted, q));
        let t = inverse_dynamics_moving(&m, &d, 0.7, 0.2, &base);
        let ts = dynamics::inverse_dynamics(&shifted, &ds, 0.7, 0.2);
        assert!((t - ts).abs() <= 1e-12 * (1.0 + ts.abs()), "{t} vs {ts}");
        let w = base_wrench(&m, &d, 0.7, 0.2, &base);
        let ws = base_wrench(&shifted, &ds, 0.7, 0.2, &BaseMotion::default());
        assert!((w.as_vector() - ws.as_vector()).amax() <= 1e-12 * (1.0 + ws.as_vector().amax()));
    }
}

#[test]
fn power_balance_on_a_rotating_base() {
    // Base spinning about its fixed origin with ω_B(t) = ω0 + α t, no gravity: the drive's power
    // plus the power of the base's wrench on the mechanism is the rate of the inertial kinetic
    // energy: T q̇ − τ_base·ω_B = dK_abs/dt.
    let m = sle3::build(&TripleSleParams {
        g: Vector3::zeros(),
        ..Default::default()
    })
    .unwrap();
    let (w0, alpha) = (Vector3::new(0.2, -0.1, 0.5), Vector3::new(0.05, 0.3, -0.2));
    let kinetic = |t: f64| {
        let (q, qd, _) = sle3::default_scenario(t);
        let d = at(&m, q);
        let wb = w0 + alpha * t;
        let mut k = 0.0;
        for b in 1..m.nbodies() {
            let id = BodyId(b as u32);
            let si = &d.inertias[b];
            let v = wb.cross(&si.com.coords) + kinematics::com_velocity(&d, id, qd);
            let w = wb + kinematics::body_twist(&d, id, qd).angular();
            k += 0.5 * si.mass * v.norm_squared() + 0.5 * w.dot(&(si.inertia_c * w));
        }
        DVector::from_element(1, k)
    };
    for k in 1..20 {
        let t = k as f64 * 0.1;
        let (q, qd, qdd) = sle3::default_scenario(t);
        let d = at(&m, q);
        let base = BaseMotion {
            omega: w0 + alpha * t,
            alpha,
            accel: Vector3::zeros(),
        };
        let torque = inverse_dynamics_moving(&m, &d, qd, qdd, &base);
        let w = base_wrench(&m, &d, qd, qdd, &base);
        let power = torque * qd - w.moment().dot(&base.omega);
        let rate = richardson(kinetic, t)[0];
        assert!(
            (power - rate).abs() <= FD_TOL * 10.0 * (1.0 + rate.abs()),
            "t = {t}: {power} vs {rate}"
        );
    }
}
