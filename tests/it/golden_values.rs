//! SPEC's check values (two independent implementations agreeing to 9 digits).

use screwfmu::{dynamics, kinematics, mechanisms::sle3, model::Data};

/// SPEC gives 10 significant digits; 1e-9 relative is what they support.
const SPEC_DIGITS: f64 = 1e-9;

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1e-300)
}

#[test]
fn sle3_check_values_at_one_second() {
    let model = sle3::build(&sle3::TripleSleParams::default()).unwrap();
    let mut data = Data::new(&model);
    let (q, qd, qdd) = sle3::default_scenario(1.0);
    kinematics::update(&model, &mut data, q).unwrap();
    let t = dynamics::inverse_dynamics(&model, &data, qd, qdd);
    let k = dynamics::kinetic_energy(&model, &data, qd);
    assert!(close(q, 0.5596976941, SPEC_DIGITS), "beta {q}");
    assert!(close(t, -22.90293045, SPEC_DIGITS), "torque {t}");
    assert!(close(k, 8.225255781, SPEC_DIGITS), "kinetic {k}");
    let eom = dynamics::eom_terms(&model, &data);
    assert!(close(eom.torque(qd, qdd), t, 1e-12));
    let rep = kinematics::mobility(&model, &data, q).unwrap();
    assert_eq!(
        (
            rep.bodies,
            rep.joints,
            rep.loops,
            rep.rank,
            rep.dof,
            rep.gruebler_kutzbach
        ),
        (12, 15, 4, 14, 1, -9)
    );
}
