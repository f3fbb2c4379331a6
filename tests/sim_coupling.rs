//! Coupling variants: with linear companions exchanging values at every step the coupled
//! systems converge to the monolithic FullCar of paper eq. 6.

use fullcar::companion::{Seat, SeatParams, Tire, TireParams};
use fullcar::model::VehicleParams;
use fullcar::road::{RoadClass, RoadSpec};
use fullcar::sim::{Coupling, Port, RoadSource, SimConfig, Simulator};
use fullcar::snapshot::Snapshot;

const DURATION: f64 = 2.0;
const SPEED: f64 = 20.0;

fn config(h: f64, class: RoadClass) -> SimConfig {
    SimConfig {
        step: h,
        road: RoadSource::Builtin(RoadSpec::iso8608(class, 3)),
        ..SimConfig::default()
    }
}

fn rms(v: &[f64]) -> f64 {
    (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt()
}

/// Monolithic seat acceleration and the four dynamic tire forces, sampled every `big` s.
fn monolithic(h: f64, big: f64, class: RoadClass) -> (Vec<f64>, Vec<[f64; 4]>) {
    let mut sim = Simulator::new(config(h, class)).unwrap();
    sim.set_speed(SPEED).unwrap();
    let n = (DURATION / big).round() as usize;
    let (mut a, mut f) = (Vec::new(), Vec::new());
    for i in 1..=n {
        sim.advance(i as f64 * big).unwrap();
        let o = sim.outputs();
        a.push(o.seat_a);
        f.push(o.tire_force);
    }
    (a, f)
}

/// FullCar with an external seat and the Seat companion, Jacobi exchange every `big` s.
fn with_seat(h: f64, big: f64) -> Vec<f64> {
    let coupling = Coupling {
        seat: Port::External,
        tires: Port::Builtin,
    };
    let mut car = Simulator::new_coupled(config(h, RoadClass::E), coupling).unwrap();
    car.set_speed(SPEED).unwrap();
    let mut seat = Seat::new(SeatParams::default()).unwrap();
    let o = car.outputs();
    seat.set_base(o.seat_mount_z, o.seat_mount_v, o.seat_mount_a)
        .unwrap();
    seat.reset(0.0);
    let n = (DURATION / big).round() as usize;
    let mut a = Vec::new();
    for i in 1..=n {
        let t = i as f64 * big;
        car.set_force_inputs((seat.force(), 0.0), ([0.0; 4], [0.0; 4]))
            .unwrap();
        let o = car.outputs();
        seat.set_base(o.seat_mount_z, o.seat_mount_v, o.seat_mount_a)
            .unwrap();
        car.advance(t).unwrap();
        seat.advance(t).unwrap();
        a.push(seat.acceleration());
    }
    a
}

/// FullCar with external tires and four Tire companions, Jacobi exchange every `big` s.
fn with_tires(
    h: f64,
    big: f64,
    class: RoadClass,
    lift_off: bool,
) -> (Vec<f64>, Vec<[f64; 4]>, Vec<Tire>) {
    let coupling = Coupling {
        seat: Port::Builtin,
        tires: Port::External,
    };
    let mut car = Simulator::new_coupled(config(h, class), coupling).unwrap();
    car.set_speed(SPEED).unwrap();
    let p = VehicleParams::default();
    let f0 = car.static_tire_loads();
    let kc = [
        (p.front_k_tire, p.front_c_tire),
        (p.front_k_tire, p.front_c_tire),
        (p.rear_k_tire, p.rear_c_tire),
        (p.rear_k_tire, p.rear_c_tire),
    ];
    let mut tires: Vec<Tire> = (0..4)
        .map(|w| {
            Tire::new(TireParams {
                k: kc[w].0,
                c: kc[w].1,
                preload: f0[w],
                lift_off,
            })
            .unwrap()
        })
        .collect();
    let n = (DURATION / big).round() as usize;
    let (mut a, mut f) = (Vec::new(), Vec::new());
    for i in 1..=n {
        let t = i as f64 * big;
        let o = car.outputs();
        for (w, tire) in tires.iter_mut().enumerate() {
            tire.set_inputs(o.wheel_z[w], o.wheel_v[w], o.road_z[w], o.road_v[w])
                .unwrap();
        }
        let forces: [f64; 4] = std::array::from_fn(|w| tires[w].force());
        // First-order hold: the force rate k (żr − żw) − c z̈w from the hub and road rates.
        let d = car.output_derivatives();
        let rates: [f64; 4] = std::array::from_fn(|w| {
            if tires[w].in_contact() {
                kc[w].0 * (o.road_v[w] - o.wheel_v[w]) - kc[w].1 * d.wheel_v[w]
            } else {
                0.0
            }
        });
        car.set_force_inputs((0.0, 0.0), (forces, rates)).unwrap();
        car.advance(t).unwrap();
        for tire in tires.iter_mut() {
            tire.advance(t).unwrap();
        }
        let o = car.outputs();
        a.push(o.seat_a);
        // The tire force the companion computes from the new state (dynamic part).
        f.push(std::array::from_fn(|w| {
            let lin =
                kc[w].0 * (o.road_z[w] - o.wheel_z[w]) + kc[w].1 * (o.road_v[w] - o.wheel_v[w]);
            if lift_off {
                lin.max(-f0[w])
            } else {
                lin
            }
        }));
    }
    (a, f, tires)
}

fn rel_err(a: &[f64], b: &[f64]) -> f64 {
    let d: Vec<f64> = a.iter().zip(b).map(|(x, y)| x - y).collect();
    rms(&d) / rms(b)
}

#[test]
fn external_seat_converges_to_the_monolithic_model() {
    let h = 1e-3;
    let (reference, _) = monolithic(h, h, RoadClass::E);
    let e1 = rel_err(&with_seat(h, h), &reference);
    eprintln!("seat coupling error at H = h = 1 ms: {e1:.3e}");
    assert!(e1 < 0.01, "{e1}");
    let h2 = 2.5e-4;
    let (reference2, _) = monolithic(h2, h2, RoadClass::E);
    let e2 = rel_err(&with_seat(h2, h2), &reference2);
    eprintln!("seat coupling error at H = h = 0.25 ms: {e2:.3e}");
    // First-order coupling (values held over a step): 4× smaller step, at least 3× smaller error.
    assert!(e2 < e1 / 3.0, "{e1} -> {e2}");
}

#[test]
fn external_linear_tires_converge_to_the_monolithic_model() {
    let h = 1e-3;
    let (reference, rf) = monolithic(h, h, RoadClass::E);
    let (a, f, tires) = with_tires(h, h, RoadClass::E, false);
    let e1 = rel_err(&a, &reference);
    let fr: Vec<f64> = rf.iter().map(|x| x[0]).collect();
    let ff: Vec<f64> = f.iter().map(|x| x[0]).collect();
    let ef = rel_err(&ff, &fr);
    eprintln!("tire coupling error at H = h = 1 ms: seat a {e1:.3e}, FR force {ef:.3e}");
    assert!(e1 < 0.01 && ef < 0.02, "{e1} {ef}");
    assert!(tires.iter().all(|t| t.lift_off_count() == 0));
}

#[test]
fn coupled_snapshot_restores_bit_exactly() {
    let coupling = Coupling {
        seat: Port::External,
        tires: Port::External,
    };
    let mut a = Simulator::new_coupled(config(1e-3, RoadClass::E), coupling).unwrap();
    // With the force extrapolation the history of the last exchange is part of the state.
    a.set_force_extrapolation(true);
    a.set_force_inputs((5.0, 1.0), ([3000.0; 4], [10.0; 4]))
        .unwrap();
    a.advance(0.1).unwrap();
    a.set_force_inputs((7.0, 0.0), ([3100.0; 4], [0.0; 4]))
        .unwrap();
    let mut snap = Vec::new();
    a.save(&mut snap);
    let mut b = a.clone();
    b.set_force_inputs((1.0, 0.0), ([0.0; 4], [0.0; 4]))
        .unwrap();
    b.advance(0.3).unwrap();
    b.load(&mut snap.as_slice()).unwrap();
    for (k, t) in [0.2, 0.3].iter().enumerate() {
        a.advance(*t).unwrap();
        b.advance(*t).unwrap();
        let f = 3200.0 + 50.0 * k as f64;
        a.set_force_inputs((2.0, 0.0), ([f; 4], [0.0; 4])).unwrap();
        b.set_force_inputs((2.0, 0.0), ([f; 4], [0.0; 4])).unwrap();
    }
    a.advance(0.35).unwrap();
    b.advance(0.35).unwrap();
    assert_eq!(a.outputs(), b.outputs());
    // A monolithic snapshot does not fit a coupled simulator.
    let mono = Simulator::new(config(1e-3, RoadClass::E)).unwrap();
    let mut s = Vec::new();
    mono.save(&mut s);
    assert!(b.load(&mut s.as_slice()).is_err());
}

/// Class G at 20 m/s: the lift-off tire never pulls, wheels leave the road, and until the first
/// lift-off the run is identical to the linear tire's.
#[test]
fn lift_off_tires_on_class_g_never_pull_and_match_linear_while_on_the_ground() {
    let h = 1e-3;
    let (a_lin, f_lin, _) = with_tires(h, h, RoadClass::G, false);
    let (a_nl, f_nl, tires) = with_tires(h, h, RoadClass::G, true);
    let f0 = fullcar::model::static_tire_loads(&VehicleParams::default());
    let episodes: u64 = tires.iter().map(|t| t.lift_off_count()).sum();
    let airborne: f64 = tires.iter().map(|t| t.lift_off_time()).sum();
    eprintln!("class G, 20 m/s, {DURATION} s: {episodes} lift-off episodes, {airborne:.3} s airborne in total");
    assert!(episodes > 0, "class G at 20 m/s lifts wheels");
    for f in &f_nl {
        for w in 0..4 {
            assert!(f[w] + f0[w] >= -1e-9, "pulling tire force {}", f[w] + f0[w]);
        }
    }
    // The linear tire pulls somewhere (else the test proves nothing).
    assert!(f_lin.iter().any(|f| (0..4).any(|w| f[w] + f0[w] < 0.0)));
    let first = f_lin
        .iter()
        .position(|f| (0..4).any(|w| f[w] + f0[w] <= 0.0))
        .unwrap();
    eprintln!("first lift-off at t = {} s", (first + 1) as f64 * h);
    assert!(first > 0);
    assert_eq!(a_lin[..first], a_nl[..first]);
    assert_ne!(a_lin, a_nl);
    // On class D the wheels stay on the ground (the linear model's smallest total tire force is
    // ~1.3 kN of ~10 kN static): the lift-off tire is the linear one, bit for bit.
    let (a_e_lin, _, _) = with_tires(h, h, RoadClass::D, false);
    let (a_e_nl, _, tires_e) = with_tires(h, h, RoadClass::D, true);
    assert!(tires_e.iter().all(|t| t.lift_off_count() == 0));
    assert_eq!(a_e_lin, a_e_nl);
}

/// The central-difference limit reported is the one of the matrices the FMU integrates: without
/// the tire springs (about 13 Hz wheel hop) the wheels only have their suspension, so the limit
/// grows, and a step between the two limits is accepted coupled and refused monolithic.
#[test]
fn cfd_limit_follows_the_coupling() {
    use fullcar::solver::SolverKind;
    let cfd = |h: f64| SimConfig {
        solver: SolverKind::CentralDifference,
        ..config(h, RoadClass::E)
    };
    let tires = Coupling {
        seat: Port::Builtin,
        tires: Port::External,
    };
    let seat = Coupling {
        seat: Port::External,
        tires: Port::Builtin,
    };
    let mono = Simulator::new(cfd(1e-3)).unwrap().cfd_max_step();
    let free = Simulator::new_coupled(cfd(1e-3), tires)
        .unwrap()
        .cfd_max_step();
    let seated = Simulator::new_coupled(cfd(1e-3), seat)
        .unwrap()
        .cfd_max_step();
    assert!(free > 1.5 * mono, "{free} vs {mono}");
    assert!(seated >= mono, "{seated} vs {mono}");
    let between = 0.5 * (mono + free);
    let refused = Simulator::new(cfd(between)).err().expect("above the limit");
    assert!(refused.to_string().contains("stability limit"), "{refused}");
    assert!(Simulator::new_coupled(cfd(between), tires).is_ok());
    assert!(Simulator::new_coupled(cfd(free * 1.001), tires).is_err());
}

/// Tire forces exchanged as values only (no rates, as libcosim and ecos do), every `big` s, held
/// or continued with the slope of the last two exchanges (`Simulator::set_force_extrapolation`).
fn tires_values_only(h: f64, big: f64, extrapolate: bool) -> Vec<f64> {
    let coupling = Coupling {
        seat: Port::Builtin,
        tires: Port::External,
    };
    let mut car = Simulator::new_coupled(config(h, RoadClass::E), coupling).unwrap();
    car.set_force_extrapolation(extrapolate);
    car.set_speed(SPEED).unwrap();
    let p = VehicleParams::default();
    let (k, c) = (
        [p.front_k_tire, p.front_k_tire, p.rear_k_tire, p.rear_k_tire],
        [p.front_c_tire, p.front_c_tire, p.rear_c_tire, p.rear_c_tire],
    );
    let f0 = car.static_tire_loads();
    let n = (DURATION / big).round() as usize;
    let mut a = Vec::new();
    for i in 1..=n {
        let o = car.outputs();
        let f: [f64; 4] = std::array::from_fn(|w| {
            f0[w] + k[w] * (o.road_z[w] - o.wheel_z[w]) + c[w] * (o.road_v[w] - o.wheel_v[w])
        });
        car.set_force_inputs((0.0, 0.0), (f, [0.0; 4])).unwrap();
        car.advance(i as f64 * big).unwrap();
        a.push(car.outputs().seat_a);
    }
    a
}

/// Held forces converge at order 1 and miss 1 % at H = 1 ms; continued with their last slope
/// they converge at order 2 and meet it (for hosts without input derivatives).
#[test]
fn extrapolated_force_inputs_converge_at_second_order() {
    let h = 2.5e-4;
    let steps = [4e-3, 2e-3, 1e-3];
    let mut held = Vec::new();
    let mut extrapolated = Vec::new();
    for big in steps {
        let (reference, _) = monolithic(h, big, RoadClass::E);
        held.push(rel_err(&tires_values_only(h, big, false), &reference));
        extrapolated.push(rel_err(&tires_values_only(h, big, true), &reference));
    }
    let order = |e: &[f64]| (e[1] / e[2]).log2();
    eprintln!(
        "values-only tires, H = 4, 2, 1 ms: held {held:.3?} (order {:.2}), extrapolated {extrapolated:.3?} (order {:.2})",
        order(&held),
        order(&extrapolated)
    );
    assert!(held[2] > 0.01 && order(&held) < 1.3, "{held:?}");
    assert!(extrapolated[2] < 0.01, "{extrapolated:?}");
    assert!(order(&extrapolated) > 1.6, "{extrapolated:?}");
}

/// With force extrapolation, a communication point at which the host sets no force holds the
/// forces at the values set (as an unset input is held), exactly as setting the same values
/// again does, instead of ramping on with the last estimated slope; communication points too
/// close for a finite slope hold the force too.
#[test]
fn extrapolated_forces_hold_when_not_set_and_stay_finite() {
    let coupling = Coupling {
        seat: Port::Builtin,
        tires: Port::External,
    };
    let f0 = {
        let s = Simulator::new_coupled(config(1e-3, RoadClass::E), coupling).unwrap();
        s.static_tire_loads()
    };
    let run = |set_again: bool| {
        let mut car = Simulator::new_coupled(config(1e-3, RoadClass::E), coupling).unwrap();
        car.set_force_extrapolation(true);
        car.set_force_inputs((0.0, 0.0), (f0, [0.0; 4])).unwrap();
        car.advance(0.01).unwrap();
        let f1 = f0.map(|f| f + 500.0);
        car.set_force_inputs((0.0, 0.0), (f1, [0.0; 4])).unwrap();
        car.advance(0.02).unwrap();
        if set_again {
            car.set_force_inputs((0.0, 0.0), (f1, [0.0; 4])).unwrap();
        }
        car.advance(0.5).unwrap();
        car.outputs()
    };
    let (skipped, again) = (run(false), run(true));
    assert_eq!(skipped, again);
    // Held at +500 N: the dynamic tire force reads 500 N, not 500 + 5e4 N/s x 0.48 s.
    assert!((skipped.tire_force[0] - 500.0).abs() < 1e-9, "{skipped:?}");

    // Two points 1e-15 s apart give a slope of 1e18 N/s; over the next 9 ms step (far longer
    // than the interval it was taken over) the force is held instead.
    let mut car = Simulator::new_coupled(config(1e-3, RoadClass::E), coupling).unwrap();
    car.set_force_extrapolation(true);
    car.set_force_inputs((0.0, 0.0), (f0, [0.0; 4])).unwrap();
    car.advance(1e-3).unwrap();
    car.set_force_inputs((0.0, 0.0), (f0, [0.0; 4])).unwrap();
    car.advance(1e-3 + 1e-15).unwrap();
    car.set_force_inputs((0.0, 0.0), (f0.map(|f| f + 1000.0), [0.0; 4]))
        .unwrap();
    car.advance(0.01).unwrap();
    let o = car.outputs();
    assert!((o.tire_force[0] - 1000.0).abs() < 1e-9, "{o:?}");
}
