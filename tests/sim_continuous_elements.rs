//! The continuous-time model (Model Exchange's right-hand side) with nonlinear seat and
//! suspension elements: its Jacobian against finite differences, the static equilibrium it
//! starts from, and its event indicators (docs/domain.md 6b).

mod continuous_support;

use fullcar::model::elements::{Stop, SWITCH_SLOTS, UNUSED_SWITCH};
use fullcar::sim::continuous::elements::N_ELEMENT_INDICATORS;
use fullcar::sim::continuous::{ContinuousCar, DISTANCE, N_STATES, VEHICLE};
use fullcar::sim::{RoadSource, SimConfig};

/// An asymmetric front damper (3:1), front and rear bump stops close to the static position and
/// a progressive seat spring (stiffer in compression), on road inputs.
fn nonlinear(road: RoadSource) -> SimConfig {
    let mut c = SimConfig {
        road,
        ..SimConfig::default()
    };
    let e = &mut c.vehicle.elements;
    e.front.rebound_ratio = 3.0;
    e.front.bump_stop = Stop {
        gap: 0.004,
        k: 2e5,
        c: 1500.0,
    };
    e.rear.bump_stop = Stop {
        gap: 0.002,
        k: 1e5,
        c: 0.0,
    };
    e.seat.spring_points = 3.0;
    e.seat.spring_x[..3].copy_from_slice(&[-0.05, 0.0, 0.05]);
    e.seat.spring_f[..3].copy_from_slice(&[-1500.0, 0.0, 500.0]);
    c.vehicle.validate().unwrap();
    c
}

const ROAD: [f64; 4] = [0.01, -0.02, 0.005, 0.0];
const WARP: [f64; 4] = [0.06, -0.06, -0.06, 0.06];

/// A state inside one piece of every law: body 2 cm down and closing at 0.1 m/s (both bump
/// stops pushing, the front damper in bump), the seat 1 cm above its static elongation, 3 m down
/// the road, between the profile's grid points (where its curvature jumps).
fn state(car: &mut ContinuousCar) -> [f64; N_STATES] {
    let mut x = car.start(0.0);
    x[DISTANCE] = 3.0123;
    x[VEHICLE] -= 0.01;
    x[VEHICLE + 1] -= 0.02;
    x[VEHICLE + 2] += 0.003;
    x[VEHICLE + 3] -= 0.002;
    x[VEHICLE + 8 + 1] -= 0.1;
    x[VEHICLE + 8 + 2] += 0.01;
    x
}

/// J v from [`ContinuousCar::directional`] equals central differences of the right-hand side to
/// 1e-6 relative for every state direction, the speed and the road inputs, with the elements'
/// tangents: at a state with both bump stops engaged, the front damper in bump and the seat
/// spring on its compression segment (every indicator at least 1 mm or 1 cm/s from zero, far
/// beyond the difference step).
#[test]
fn directional_derivatives_match_finite_differences_with_elements() {
    for road in [RoadSource::External, SimConfig::default().road] {
        let builtin = !matches!(road, RoadSource::External);
        let cfg = nonlinear(road);
        let mut car = ContinuousCar::new(&cfg).unwrap();
        car.set_road_inputs(ROAD, [0.0; 4]).unwrap();
        let x = state(&mut car);
        let mut z = [0.0; N_ELEMENT_INDICATORS];
        car.event_indicators(&x, &mut z);
        assert!(z.iter().all(|v| v.abs() > 1e-3), "{z:?}");
        let engaged = |e: usize| z[e * SWITCH_SLOTS] > 0.0;
        assert!((1..5).all(engaged), "every bump stop engaged: {z:?}");
        // The remainder is there: the elements change the body's acceleration.
        let linear = SimConfig {
            vehicle: cfg.vehicle.linearized(),
            ..cfg.clone()
        };
        let mut lin = ContinuousCar::new(&linear).unwrap();
        lin.set_road_inputs(ROAD, [0.0; 4]).unwrap();
        let (mut d, mut dl) = ([0.0; N_STATES], [0.0; N_STATES]);
        car.derivatives(&x, &mut d);
        lin.derivatives(&x, &mut dl);
        assert!(
            (d[VEHICLE + 9] - dl[VEHICLE + 9]).abs() > 1.0,
            "{} vs {}",
            d[9],
            dl[9]
        );

        let what = format!("builtin {builtin}");
        continuous_support::assert_directional_matches_differences(&mut car, &x, ROAD, &what);
    }
}

/// The start is the static equilibrium of the nonlinear car: on road inputs that warp the car
/// (FR and RL 6 cm up, FL and RR 6 cm down: no rigid motion follows them, so the suspensions
/// deflect and the FR and RL bump stops close), every velocity state's rate is zero to
/// round-off, and the stops hold load (the linear equilibrium would not be at rest).
#[test]
fn the_start_is_the_nonlinear_static_equilibrium() {
    let cfg = nonlinear(RoadSource::External);
    let mut car = ContinuousCar::new(&cfg).unwrap();
    car.set_road_inputs(WARP, [0.0; 4]).unwrap();
    let x = car.start(0.0);
    let mut d = [0.0; N_STATES];
    car.derivatives(&x, &mut d);
    for k in 8..16 {
        assert!(
            d[VEHICLE + k].abs() < 1e-9,
            "der(x{k}) = {}",
            d[VEHICLE + k]
        );
    }
    let mut z = [0.0; N_ELEMENT_INDICATORS];
    car.event_indicators(&x, &mut z);
    assert!(
        z[SWITCH_SLOTS] > 0.0 && z[4 * SWITCH_SLOTS] > 0.0,
        "FR, RL stops: {z:?}"
    );
    let mut lin = ContinuousCar::new(&SimConfig {
        vehicle: cfg.vehicle.linearized(),
        ..cfg.clone()
    })
    .unwrap();
    lin.set_road_inputs(WARP, [0.0; 4]).unwrap();
    let xl = lin.start(0.0);
    car.derivatives(&xl, &mut d);
    assert!(
        d[VEHICLE + 9].abs() > 0.1,
        "the linear start is not at rest: {}",
        d[9]
    );
}

/// The paper's linear car: every indicator is the constant [`UNUSED_SWITCH`], whatever the state.
#[test]
fn the_linear_car_has_constant_indicators() {
    let mut car = ContinuousCar::new(&SimConfig::default()).unwrap();
    let mut x = car.start(0.0);
    x[VEHICLE + 1] = -0.3;
    x[VEHICLE + 9] = 2.0;
    let mut z = [0.0; N_ELEMENT_INDICATORS];
    car.event_indicators(&x, &mut z);
    assert!(z.iter().all(|&v| v == UNUSED_SWITCH), "{z:?}");
}
