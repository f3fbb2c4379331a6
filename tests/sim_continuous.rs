//! The continuous-time model (the Model Exchange right-hand side) against the Co-Simulation
//! solver, and its Jacobian against finite differences.

mod continuous_support;

use fullcar::sim::continuous::{self, ContinuousCar, N_STATES};
use fullcar::sim::{SimConfig, Simulator};
use fullcar::solver::SolverKind;

fn cfg() -> SimConfig {
    SimConfig {
        solver: SolverKind::StateSpace,
        step: 1e-3,
        ..SimConfig::default()
    }
}

/// Classical Runge-Kutta 4 of the continuous model over one step `h`.
fn rk4(car: &mut ContinuousCar, x: &mut [f64; N_STATES], h: f64) {
    let mut k = [[0.0; N_STATES]; 4];
    let mut y = *x;
    car.derivatives(&y, &mut k[0]);
    for (j, c) in [(1, 0.5), (2, 0.5), (3, 1.0)] {
        for i in 0..N_STATES {
            y[i] = x[i] + c * h * k[j - 1][i];
        }
        car.derivatives(&y, &mut k[j]);
    }
    for i in 0..N_STATES {
        x[i] += h / 6.0 * (k[0][i] + 2.0 * k[1][i] + 2.0 * k[2][i] + k[3][i]);
    }
}

fn rms(v: &[f64]) -> f64 {
    (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt()
}

/// The paper's case (class E, 10 m/s, Table 1): the continuous model integrated finely (RK4 at
/// 0.1 ms) follows the exact first-order-hold state-space solver at h = 1 ms (paper eq. 10) to
/// well within 0.1 % of the seat acceleration's r.m.s. over 5 s, and its analogue-Wk comfort aw to
/// 0.5 % of the digital meter's (the digital Wk at 1 kHz is within 2 % of Annex A).
#[test]
fn follows_the_state_space_solver() {
    let mut sim = Simulator::new(cfg()).unwrap();
    let mut car = ContinuousCar::new(&cfg()).unwrap();
    let mut x = car.start(0.0);
    let (mut diff, mut cs) = (Vec::new(), Vec::new());
    for n in 1..=5000 {
        for _ in 0..10 {
            rk4(&mut car, &mut x, 1e-4);
        }
        let t = n as f64 * 1e-3;
        car.completed_step(t, &x);
        sim.advance(t).unwrap();
        let (a, b) = (car.outputs(t, &x).seat_a, sim.outputs().seat_a);
        diff.push(a - b);
        cs.push(b);
    }
    let rel = rms(&diff) / rms(&cs);
    assert!(rel < 1e-3, "seat.a differs by {rel:e} of its r.m.s.");
    let (me, co) = (car.outputs(5.0, &x), sim.outputs());
    let d_aw = (me.comfort.aw - co.comfort.aw).abs() / co.comfort.aw;
    assert!(
        d_aw < 5e-3,
        "aw {} vs {} ({d_aw:e})",
        me.comfort.aw,
        co.comfort.aw
    );
    let d_vdv = (me.comfort.vdv - co.comfort.vdv).abs() / co.comfort.vdv;
    assert!(d_vdv < 5e-3, "vdv {} vs {}", me.comfort.vdv, co.comfort.vdv);
    let d_mtvv = (me.comfort.mtvv - co.comfort.mtvv).abs() / co.comfort.mtvv;
    assert!(
        d_mtvv < 5e-3,
        "mtvv {} vs {}",
        me.comfort.mtvv,
        co.comfort.mtvv
    );
    eprintln!(
        "seat.a rel diff {rel:e}; aw {} vs {}; vdv {} vs {}; mtvv {} vs {}",
        me.comfort.aw,
        co.comfort.aw,
        me.comfort.vdv,
        co.comfort.vdv,
        me.comfort.mtvv,
        co.comfort.mtvv
    );
}

/// J v from [`ContinuousCar::directional`] equals central differences of the right-hand side
/// to 1e-6 relative, for every state direction and the inputs, on the built-in road and on road
/// inputs.
#[test]
fn directional_derivatives_match_finite_differences() {
    for builtin in [true, false] {
        let mut c = cfg();
        if !builtin {
            c.road = fullcar::sim::RoadSource::External;
        }
        let mut car = ContinuousCar::new(&c).unwrap();
        car.set_road_inputs([0.01, -0.02, 0.005, 0.0], [0.0; 4])
            .unwrap();
        let mut x = car.start(0.0);
        for _ in 0..2000 {
            rk4(&mut car, &mut x, 5e-4);
        }
        let what = format!("builtin {builtin}");
        continuous_support::assert_directional_matches_differences(
            &mut car,
            &x,
            [0.01, -0.02, 0.005, 0.0],
            &what,
        );
        let _ = continuous::DISTANCE;
    }
}
