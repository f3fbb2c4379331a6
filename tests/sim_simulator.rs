//! The simulator: grid time keeping, snapshots, external road, the three solvers on the ISO road,
//! and live comfort against an offline evaluation.

use fullcar::comfort::{AxisMeter, MeterAxis, VibrationMeter, Weighting, WeightingFilter};
use fullcar::model::VehicleParams;
use fullcar::road::{RoadClass, RoadSpec};
use fullcar::sim::{RoadSource, SimConfig, Simulator};
use fullcar::snapshot::Snapshot;
use fullcar::solver::SolverKind;

fn sim(solver: SolverKind) -> Simulator {
    Simulator::new(SimConfig {
        solver,
        ..SimConfig::default()
    })
    .unwrap()
}

fn state_bits(s: &Simulator) -> Vec<u64> {
    let mut v = Vec::new();
    s.save(&mut v);
    v.iter().map(|x| x.to_bits()).collect()
}

#[test]
fn trajectory_does_not_depend_on_how_communication_steps_split_time() {
    let mut one = sim(SolverKind::newmark_default());
    one.advance(2.0).unwrap();
    let mut many = sim(SolverKind::newmark_default());
    let mut t = 0.0;
    // Irregular host steps, accumulated with t += H as hosts do (with rounding drift).
    for (i, h) in [0.01, 0.0037, 0.02, 0.0105].iter().cycle().enumerate() {
        if t + h > 2.0 || i > 100_000 {
            break;
        }
        t += h;
        many.advance(t).unwrap();
    }
    many.advance(2.0).unwrap();
    assert_eq!(one.grid_steps(), 2000);
    assert_eq!(many.grid_steps(), 2000);
    assert_eq!(one.kinematics(), many.kinematics());
    assert_eq!(one.outputs(), many.outputs());
}

#[test]
fn off_grid_outputs_extrapolate_between_grid_points() {
    let mut a = sim(SolverKind::StateSpace);
    a.advance(1.0005).unwrap();
    let mid = a.outputs();
    let mut b = sim(SolverKind::StateSpace);
    b.advance(1.0).unwrap();
    let before = b.outputs();
    b.advance(1.001).unwrap();
    let after = b.outputs();
    // The extrapolated displacement lies between the neighbouring grid values (to O(h^3)).
    let lo = before.seat_z.min(after.seat_z) - 1e-9;
    let hi = before.seat_z.max(after.seat_z) + 1e-9;
    assert!(
        mid.seat_z > lo && mid.seat_z < hi,
        "{lo} {} {hi}",
        mid.seat_z
    );
    assert_eq!(a.time(), 1.0005);
}

#[test]
fn snapshot_rollback_is_bit_exact_for_every_solver() {
    for kind in [
        SolverKind::newmark_default(),
        SolverKind::CentralDifference,
        SolverKind::StateSpace,
    ] {
        let mut s = sim(kind);
        s.advance(1.0).unwrap();
        let mut snap = Vec::new();
        s.save(&mut snap);
        s.advance(2.5).unwrap();
        let first = state_bits(&s);
        let first_out = s.outputs();
        s.load(&mut snap.as_slice()).unwrap();
        assert_eq!(s.time(), 1.0);
        s.advance(2.5).unwrap();
        assert_eq!(state_bits(&s), first, "{}", kind.name());
        assert_eq!(s.outputs(), first_out);

        // Loaded into a fresh instance of the same configuration: the same continuation.
        let mut other = sim(kind);
        other.load(&mut snap.as_slice()).unwrap();
        other.advance(2.5).unwrap();
        assert_eq!(state_bits(&other), first);
    }
}

#[test]
fn snapshot_of_another_configuration_is_refused_and_changes_nothing() {
    let mut s = sim(SolverKind::newmark_default());
    s.advance(0.5).unwrap();
    let mut snap = Vec::new();
    s.save(&mut snap);
    let p = VehicleParams::paper_table2();
    let mut other = Simulator::new(SimConfig {
        vehicle: p,
        ..SimConfig::default()
    })
    .unwrap();
    other.advance(0.1).unwrap();
    let before = state_bits(&other);
    assert!(other.load(&mut snap.as_slice()).is_err());
    assert!(other.load(&mut &snap[..snap.len() - 3]).is_err());
    assert_eq!(state_bits(&other), before);
}

#[test]
fn starts_in_static_equilibrium_on_the_road() {
    let mut s = sim(SolverKind::StateSpace);
    let o = s.outputs();
    assert!(
        o.road_z.iter().any(|z| z.abs() > 1e-3),
        "road not flat at x = 0"
    );
    assert!(o.seat_a.abs() < 1e-9 && o.body_a.abs() < 1e-9);
    let rate = s.output_derivatives().road_z;
    let ct = VehicleParams::default().front_c_tire;
    // At rest on a twisted road the tire springs carry a static warp load, but no net force.
    let net: f64 = (0..4).map(|w| o.tire_force[w] - ct * rate[w]).sum();
    assert!(net.abs() < 1e-6, "{:?}", o.tire_force);
}

#[test]
fn advance_refuses_going_back_in_time_and_keeps_state() {
    let mut s = sim(SolverKind::newmark_default());
    s.advance(1.0).unwrap();
    let before = state_bits(&s);
    assert!(s.advance(0.5).is_err());
    assert!(s.advance(f64::NAN).is_err());
    assert!(s.set_speed(-300.0).is_err() && s.set_speed(f64::NAN).is_err());
    assert!(s
        .set_road_inputs([f64::NAN, 0.0, 0.0, 0.0], [0.0; 4])
        .is_err());
    assert_eq!(state_bits(&s), before);
}

/// A sine road given as external inputs at each step equals the same road applied inside.
#[test]
fn external_road_with_derivatives_follows_an_analytic_sine() {
    let cfg = SimConfig {
        solver: SolverKind::StateSpace,
        road: RoadSource::External,
        ..SimConfig::default()
    };
    let (amp, f) = (0.01, 2.0);
    let w = 2.0 * std::f64::consts::PI * f;
    let road = |t: f64| ([amp * (w * t).sin(); 4], [amp * w * (w * t).cos(); 4]);
    // Reference: inputs refreshed every internal step (1 ms).
    let mut fine = Simulator::new(cfg.clone()).unwrap();
    // Host: inputs and derivatives every 10 ms.
    let mut host = Simulator::new(cfg).unwrap();
    let (mut sum_sq, mut max_err, mut n) = (0.0, 0.0f64, 0);
    for k in 1..=1000 {
        let t = k as f64 * 1e-3;
        let (z, zd) = road(t - 1e-3);
        fine.set_road_inputs(z, zd).unwrap();
        fine.advance(t).unwrap();
        if k % 10 == 1 {
            let (z, zd) = road(t - 1e-3);
            host.set_road_inputs(z, zd).unwrap();
        }
        if k % 10 == 0 {
            host.advance(t).unwrap();
            let (a, b) = (fine.outputs().seat_a, host.outputs().seat_a);
            sum_sq += a * a;
            max_err = max_err.max((a - b).abs());
            n += 1;
        }
    }
    let rms = (sum_sq / n as f64).sqrt();
    assert!(rms > 0.1, "the road excites the seat: rms {rms}");
    assert!(max_err < 0.01 * rms, "max error {max_err} vs rms {rms}");
}

/// The three solvers on 60 s of class E road at 10 m/s, h = 1 ms, agree within
/// 1 % of the r.m.s. in seat and body acceleration.
#[test]
fn three_solvers_agree_on_the_iso_road() {
    let mut sims: Vec<Simulator> = [
        SolverKind::newmark_default(),
        SolverKind::CentralDifference,
        SolverKind::StateSpace,
    ]
    .into_iter()
    .map(sim)
    .collect();
    let (mut sum_sq, mut max_dev) = ([0.0; 2], [[0.0f64; 2]; 2]);
    for k in 1..=60_000 {
        let t = k as f64 * 1e-3;
        let mut acc = [[0.0; 2]; 3];
        for (i, s) in sims.iter_mut().enumerate() {
            s.advance(t).unwrap();
            let q = s.kinematics().qdd;
            acc[i] = [q[0], q[1]];
        }
        for j in 0..2 {
            sum_sq[j] += acc[2][j] * acc[2][j];
            for i in 0..2 {
                max_dev[i][j] = max_dev[i][j].max((acc[i][j] - acc[2][j]).abs());
            }
        }
    }
    for j in 0..2 {
        let rms = (sum_sq[j] / 60_000.0).sqrt();
        for (i, name) in ["newmark", "cfd"].iter().enumerate() {
            let rel = max_dev[i][j] / rms;
            println!(
                "{name} vs state space, {}: max |diff| / rms = {rel:.3e}",
                ["seat_a", "body_a"][j]
            );
            assert!(rel < 0.01, "{name}: {rel}");
        }
    }
}

/// The live comfort outputs equal an offline evaluation of the recorded seat acceleration.
#[test]
fn live_comfort_equals_offline_evaluation() {
    let mut s = Simulator::new(SimConfig {
        road: RoadSource::Builtin(RoadSpec::iso8608(RoadClass::D, 7)),
        ..SimConfig::default()
    })
    .unwrap();
    let mut filter = WeightingFilter::new(Weighting::Wk, 1000.0).unwrap();
    let mut meter = VibrationMeter::new(1e-3);
    for k in 1..=20_000 {
        s.advance(k as f64 * 1e-3).unwrap();
        meter.push(filter.process(s.kinematics().qdd[0]));
    }
    let o = s.outputs();
    assert_eq!(o.comfort.aw, meter.aw());
    assert_eq!(o.comfort.vdv, meter.vdv());
    assert_eq!(o.comfort.mtvv, meter.mtvv());
    assert!(o.comfort.aw > 0.1);
    // A(8) for the default 4 h exposure: aw sqrt(4/8).
    assert!((o.comfort.a8 - o.comfort.aw * 0.5f64.sqrt()).abs() < 1e-12);
    assert!((o.comfort.aren - o.comfort.a8).abs() < 1e-12);
    let _ = AxisMeter::new(MeterAxis::SEAT_Z, 1000.0, 4.0 * 3600.0).unwrap();
}

/// At the paper's h = 0.08825 s the meter still samples the seat at >= 1 kHz (89 samples per
/// step, from the solver's between-step interpolant), and the step is flagged as too coarse.
#[test]
fn coarse_paper_step_keeps_a_1_khz_meter_and_warns() {
    let s = Simulator::new(SimConfig {
        step: 0.08825,
        ..SimConfig::default()
    })
    .unwrap();
    let m = s.seat_meter().unwrap();
    assert_eq!(m.substeps(), 89);
    assert!(m.comfort().meter().dt() <= 1e-3);
    let w = s.step_warning().unwrap();
    assert!(w.contains("solver.step = 0.08825"), "{w}");
    let fine = Simulator::new(SimConfig::default()).unwrap();
    assert!(fine.step_warning().is_none());
    assert!(Simulator::new(SimConfig {
        step: 0.08825,
        solver: SolverKind::CentralDifference,
        ..SimConfig::default()
    })
    .is_err());
}

/// Extreme but accepted parameters (one at a time at 1e-300 and 1e300) give a simulator or an
/// error for every solver, and return: the eigen-decompositions are bounded (a badly scaled
/// one-step map once kept nalgebra's unbounded Schur iteration going inside an FMU call).
#[test]
fn extreme_parameters_build_or_fail_but_return() {
    use fullcar::model::PARAMETERS;
    let mut built = 0;
    for p in PARAMETERS {
        for x in [1e-300, 1e300] {
            let mut vehicle = VehicleParams::default();
            if vehicle.set(p.name, x).is_err() {
                continue;
            }
            for solver in [
                SolverKind::Newmark {
                    beta: 0.25,
                    gamma: 0.5,
                },
                SolverKind::CentralDifference,
                SolverKind::StateSpace,
            ] {
                let cfg = SimConfig {
                    vehicle,
                    solver,
                    ..SimConfig::default()
                };
                if let Ok(mut s) = Simulator::new(cfg) {
                    s.advance(0.01).ok();
                    built += 1;
                }
            }
        }
    }
    assert!(built > 0);
}

/// The state-space meter's between-step samples are exact: on a road that is linear between
/// communication points 5 ms apart, h = 5 ms (four exact sub-steps per step) and h = 1 ms (every
/// sample a grid point) give the same seat signal to the meter, so the same aw, MTVV and VDV to
/// round-off. (Before, h = 5 ms had no comfort at all: a 200 Hz Wk filter is refused.)
#[test]
fn state_space_meter_between_steps_is_exact_for_its_input_hold() {
    let run = |h: f64| {
        let mut s = Simulator::new(SimConfig {
            solver: SolverKind::StateSpace,
            step: h,
            road: RoadSource::External,
            ..SimConfig::default()
        })
        .unwrap();
        let big_h = 5e-3;
        let w = |f: f64| 2.0 * std::f64::consts::PI * f;
        let z = |t: f64| {
            [
                0.01 * (w(1.3) * t).sin(),
                0.008 * (w(4.1) * t).sin(),
                0.005 * (w(7.7) * t).sin(),
                0.003 * (w(11.0) * t).sin(),
            ]
        };
        for k in 0..2000 {
            let t = k as f64 * big_h;
            let (z0, z1) = (z(t), z(t + big_h));
            let rate = std::array::from_fn(|i| (z1[i] - z0[i]) / big_h);
            s.set_road_inputs(z0, rate).unwrap();
            s.advance(t + big_h).unwrap();
        }
        assert_eq!(s.seat_meter().unwrap().comfort().meter().dt(), 1e-3);
        let m = s.comfort().unwrap().meter();
        [m.aw(), m.mtvv(), m.vdv()]
    };
    let (fine, coarse) = (run(1e-3), run(5e-3));
    assert!(fine[0] > 0.1, "{fine:?}");
    for (a, b) in fine.iter().zip(&coarse) {
        assert!((a / b - 1.0).abs() < 1e-9, "{fine:?} vs {coarse:?}");
    }
}

/// Speed 0 from the start: the car stands exactly still (outputs bit for bit constant, q'' = 0),
/// comfort 0, also across a snapshot; driving off later starts from that equilibrium.
#[test]
fn a_standing_car_stays_exactly_in_equilibrium() {
    for solver in [
        SolverKind::newmark_default(),
        SolverKind::CentralDifference,
        SolverKind::StateSpace,
    ] {
        let mut s = sim(solver);
        s.set_speed(0.0).unwrap();
        assert!(s.at_rest());
        let start = s.outputs();
        s.advance(1.0).unwrap();
        let mut snap = Vec::new();
        s.save(&mut snap);
        let mut t = sim(solver);
        t.load(&mut snap.as_slice()).unwrap();
        t.advance(2.0).unwrap();
        let o = t.outputs();
        assert_eq!(o.seat_z.to_bits(), start.seat_z.to_bits());
        assert_eq!(o.wheel_z, start.wheel_z);
        assert_eq!((o.seat_a, o.body_a, o.seat_v), (0.0, 0.0, 0.0));
        assert_eq!(
            (o.comfort.aw, o.comfort.vdv, o.comfort.a_w),
            (0.0, 0.0, 0.0)
        );
        t.set_speed(10.0).unwrap();
        assert!(!t.at_rest());
        t.advance(3.0).unwrap();
        assert!(t.outputs().comfort.aw > 0.1);
    }
}
