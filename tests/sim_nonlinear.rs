//! The nonlinear elements (docs/domain.md section 6) integrated by Newmark and central
//! differences: second-order convergence, Newton's residual, the static force of a tabulated
//! spring, snapshots, generalised forces, and the refusals.

use fullcar::model::elements::{CarElements, Stop};
use fullcar::model::{Matrices, Vec4, Vec8, VehicleParams};
use fullcar::road::{RoadClass, RoadSpec};
use fullcar::sim::{Coupling, Port, RoadSource, SimConfig, Simulator};
use fullcar::snapshot::Snapshot;
use fullcar::solver::{cfd_max_step, Integrator, Load, Nonlinear, RoadSample, SolverKind};

/// A car with every kind of element: a front damper three times stiffer in rebound with a bump
/// stop 5 mm from the static position (no contact damping: the force is continuous), a rear
/// tabulated progressive spring (Table 1's k2 near the static position, three times it beyond
/// 1 cm of extension) and a seat rebound stop.
fn nonlinear_car() -> VehicleParams {
    let mut p = VehicleParams::default();
    p.elements.front.rebound_ratio = 3.0;
    p.elements.front.bump_stop = Stop {
        gap: 0.005,
        k: 2e5,
        c: 0.0,
    };
    let k = p.rear_k_susp;
    let r = &mut p.elements.rear;
    r.spring_points = 4.0;
    r.spring_x[..4].copy_from_slice(&[-0.1, 0.0, 0.01, 0.1]);
    r.spring_f[..4].copy_from_slice(&[-0.1 * k, 0.0, 0.01 * k, 0.01 * k + 0.09 * 3.0 * k]);
    p.elements.seat.rebound_stop = Stop {
        gap: 0.01,
        k: 5e4,
        c: 0.0,
    };
    p.validate().unwrap();
    p
}

/// A bumpy two-sine road (3 cm at 1.3 Hz and 1 cm at 7 Hz, a phase per wheel) at time t.
fn sine_road(t: f64) -> RoadSample {
    let w = |f: f64| 2.0 * std::f64::consts::PI * f;
    let z = |i: usize| {
        let p = 0.7 * i as f64;
        0.03 * (w(1.3) * t + p).sin() + 0.01 * (w(7.0) * t + 2.0 * p).sin()
    };
    let zd = |i: usize| {
        let p = 0.7 * i as f64;
        0.03 * w(1.3) * (w(1.3) * t + p).cos() + 0.01 * w(7.0) * (w(7.0) * t + 2.0 * p).cos()
    };
    RoadSample {
        z: Vec4::from_fn(|i, _| z(i)),
        zdot: Vec4::from_fn(|i, _| zd(i)),
    }
}

/// q at every `every` s up to 2 s, integrated by `kind` at step `h` on the sine road.
fn trajectory(kind: SolverKind, h: f64, every: f64) -> Vec<Vec8> {
    let p = nonlinear_car();
    let mats = Matrices::assemble(&p);
    let mut s = Nonlinear::new(kind, &mats, CarElements::new(&p), h).unwrap();
    s.reset(&Vec8::zeros(), &Vec8::zeros(), &Load::road(&sine_road(0.0)));
    let (n, stride) = ((2.0 / h).round() as usize, (every / h).round() as usize);
    let mut out = Vec::new();
    for i in 1..=n {
        s.step(&Load::road(&sine_road(i as f64 * h)));
        assert!(s.failure().is_none(), "{kind:?} h = {h}: {:?}", s.failure());
        if i % stride == 0 {
            out.push(s.kinematics().q);
        }
    }
    out
}

fn max_error(a: &[Vec8], b: &[Vec8]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).amax())
        .fold(0.0, f64::max)
}

/// Both methods are second order with the elements (the remainder's force is continuous and
/// piecewise linear): the error at h, h/2, h/4 against h/64 falls by 4 per halving.
#[test]
fn newmark_and_central_differences_converge_at_second_order() {
    let p = nonlinear_car();
    // The stops engage and the rebound damper switches on this road (checked on the reference).
    let elements = CarElements::new(&p);
    for kind in [SolverKind::newmark_default(), SolverKind::CentralDifference] {
        let h = 2e-3;
        let every = 4e-3;
        let reference = trajectory(kind, h / 64.0, every);
        let bump = reference
            .iter()
            .map(|q| elements.rows[1].dot(q))
            .fold(f64::INFINITY, f64::min);
        assert!(bump < -0.005, "the front bump stop never engages: {bump}");
        let errors: Vec<f64> = [h, h / 2.0, h / 4.0]
            .iter()
            .map(|&hk| max_error(&trajectory(kind, hk, every), &reference))
            .collect();
        let orders: Vec<f64> = errors.windows(2).map(|e| (e[0] / e[1]).log2()).collect();
        eprintln!(
            "{}: errors {errors:?}, observed orders {orders:?}",
            kind.name()
        );
        for o in orders {
            assert!((1.8..=2.2).contains(&o), "{}: order {o}", kind.name());
        }
    }
}

/// Newmark's Newton ends on eq. 6's equilibrium at t_{n+1}: the residual with the elements is
/// at round-off of the inertial forces, in contact and out of it.
#[test]
fn newtons_residual_is_zero_at_each_converged_step() {
    let p = nonlinear_car();
    let mats = Matrices::assemble(&p);
    let h = 1e-3;
    let elements = CarElements::new(&p);
    let mut s = Nonlinear::new(SolverKind::newmark_default(), &mats, elements.clone(), h).unwrap();
    s.reset(&Vec8::zeros(), &Vec8::zeros(), &Load::road(&sine_road(0.0)));
    let (mut worst, mut contact) = (0.0f64, 0);
    for i in 1..=2000 {
        s.step(&Load::road(&sine_road(i as f64 * h)));
        let k = s.kinematics();
        let inertia = (mats.m * k.qdd).amax().max(1.0);
        worst = worst.max(s.residual().amax() / inertia);
        if elements.rows[1].dot(&k.q) < -0.005 {
            contact += 1;
        }
    }
    eprintln!("largest residual / inertial force: {worst:.3e}; {contact} steps in contact");
    assert!(contact > 10, "{contact}");
    assert!(worst < 1e-9, "{worst}");
}

/// A standing car on a warped road (3 cm higher under FR and RL, which no rigid motion of the
/// body follows): the static equilibrium holds the tabulated front spring where its curve gives
/// the tire's load, the car stays at rest, and the force differs from the linear car's.
#[test]
fn a_tabulated_spring_carries_the_static_load_its_curve_gives() {
    let mut p = VehicleParams::default();
    let k = p.front_k_susp;
    let f = &mut p.elements.front;
    f.spring_points = 3.0;
    // Three times Table 1's k2 in compression, Table 1's k2 in extension.
    f.spring_x[..3].copy_from_slice(&[-0.2, 0.0, 0.2]);
    f.spring_f[..3].copy_from_slice(&[-0.6 * k, 0.0, 0.2 * k]);
    let run = |p: VehicleParams| {
        let mut sim = Simulator::new(SimConfig {
            vehicle: p,
            road: RoadSource::External,
            ..SimConfig::default()
        })
        .unwrap();
        sim.set_road_inputs([0.03, 0.0, 0.0, 0.03], [0.0; 4])
            .unwrap();
        sim.reset_time(0.0);
        let q0 = sim.kinematics().q;
        sim.advance(1.0).unwrap();
        (sim, q0)
    };
    let (sim, q0) = run(p);
    let k1 = sim.kinematics();
    assert!((k1.q - q0).amax() < 1e-12, "moved {}", (k1.q - q0).amax());
    assert!(k1.qd.amax() < 1e-9, "{}", k1.qd.amax());
    let e = CarElements::new(&p);
    let s = e.rows[1].dot(&k1.q);
    assert!(s < 0.0, "the front spring is compressed: {s}");
    // The FR wheel at rest: its dynamic tire force balances the spring's push, 3 k2 |s|.
    let f0 = sim.static_tire_loads();
    let tire = sim.total_tire_forces()[0] - f0[0];
    assert!(
        (tire - 3.0 * k * -s).abs() < 1e-6 * tire,
        "{tire} vs {}",
        3.0 * k * -s
    );
    let (linear, _) = run(VehicleParams::default());
    let linear_tire = linear.total_tire_forces()[0] - f0[0];
    assert!(
        (tire - linear_tire).abs() > 0.05 * tire,
        "{tire} {linear_tire}"
    );
}

fn drive(vehicle: VehicleParams, solver: SolverKind) -> Simulator {
    let mut sim = Simulator::new(SimConfig {
        vehicle,
        solver,
        road: RoadSource::Builtin(RoadSpec::iso8608(RoadClass::E, 2)),
        ..SimConfig::default()
    })
    .unwrap();
    sim.set_speed(15.0).unwrap();
    sim
}

/// A snapshot of a nonlinear run restores one that continues bit for bit (Newmark and central
/// differences' q_{n−1}).
#[test]
fn snapshots_of_a_nonlinear_run_continue_bit_for_bit() {
    for kind in [SolverKind::newmark_default(), SolverKind::CentralDifference] {
        let mut a = drive(nonlinear_car(), kind);
        a.advance(1.0).unwrap();
        let mut snap = Vec::new();
        a.save(&mut snap);
        let mut b = drive(nonlinear_car(), kind);
        b.advance(0.3).unwrap();
        b.load(&mut snap.as_slice()).unwrap();
        a.advance(2.0).unwrap();
        b.advance(2.0).unwrap();
        assert_eq!(a.outputs(), b.outputs(), "{}", kind.name());
        assert_eq!(a.kinematics(), b.kinematics());
    }
}

/// The elements change the ride (the stops and the rebound damper act), and the Simulator
/// reports central differences' limit of the stiffest configuration.
#[test]
fn the_elements_act_and_the_step_limit_is_the_stiffest() {
    let mut lin = drive(VehicleParams::default(), SolverKind::newmark_default());
    let mut non = drive(nonlinear_car(), SolverKind::newmark_default());
    lin.advance(5.0).unwrap();
    non.advance(5.0).unwrap();
    let (a, b) = (
        lin.comfort().unwrap().meter().aw(),
        non.comfort().unwrap().meter().aw(),
    );
    eprintln!("aw linear {a:.4}, nonlinear {b:.4} m/s2");
    assert!((a - b).abs() > 0.01 * a, "{a} {b}");
    let p = nonlinear_car();
    let stiff = cfd_max_step(&Matrices::assemble(&fullcar::sim::stiffest_car(&p)));
    assert_eq!(non.cfd_max_step(), stiff);
    assert!(stiff < lin.cfd_max_step(), "{stiff} {}", lin.cfd_max_step());
    let too_coarse = Simulator::new(SimConfig {
        vehicle: p,
        solver: SolverKind::CentralDifference,
        step: 1.01 * stiff,
        ..SimConfig::default()
    });
    let e = too_coarse.err().unwrap().to_string();
    assert!(
        e.contains("stability limit") && e.contains("stiffest"),
        "{e}"
    );
    let ss = Simulator::new(SimConfig {
        vehicle: p,
        solver: SolverKind::StateSpace,
        ..SimConfig::default()
    });
    let e = ss.err().unwrap().to_string();
    assert!(
        e.contains("state space")
            && e.contains("seat, front suspension, rear suspension")
            && e.contains("Newmark"),
        "{e}"
    );
}

/// Generalised forces with the elements: external linear tires fed every step from the car's
/// wheels follow the monolithic nonlinear car (first-order coupling error, as for the linear
/// car).
#[test]
fn external_tires_with_nonlinear_suspensions_follow_the_monolithic_car() {
    let p = nonlinear_car();
    let h = 1e-3;
    let mut mono = drive(p, SolverKind::newmark_default());
    let mut car = Simulator::new_coupled(
        SimConfig {
            vehicle: p,
            road: RoadSource::Builtin(RoadSpec::iso8608(RoadClass::E, 2)),
            ..SimConfig::default()
        },
        Coupling {
            seat: Port::Builtin,
            tires: Port::External,
        },
    )
    .unwrap();
    car.set_speed(15.0).unwrap();
    let kc = [
        (p.front_k_tire, p.front_c_tire),
        (p.front_k_tire, p.front_c_tire),
        (p.rear_k_tire, p.rear_c_tire),
        (p.rear_k_tire, p.rear_c_tire),
    ];
    let f0 = car.static_tire_loads();
    let (mut dev, mut peak) = (0.0f64, 0.0f64);
    for i in 1..=3000 {
        let o = car.outputs();
        let forces: [f64; 4] = std::array::from_fn(|w| {
            f0[w] + kc[w].0 * (o.road_z[w] - o.wheel_z[w]) + kc[w].1 * (o.road_v[w] - o.wheel_v[w])
        });
        car.set_force_inputs((0.0, 0.0), (forces, [0.0; 4]))
            .unwrap();
        let t = i as f64 * h;
        car.advance(t).unwrap();
        mono.advance(t).unwrap();
        let (a, b) = (car.outputs().seat_a, mono.outputs().seat_a);
        dev = dev.max((a - b).abs());
        peak = peak.max(b.abs());
    }
    eprintln!("seat a: largest deviation {dev:.3e} of peak {peak:.3e}");
    assert!(peak > 1.0 && dev < 0.05 * peak, "{dev} {peak}");
}

/// Stops with contact damping: the force jumps by c |s'| at a closing contact, where Newmark's
/// residual has no zero; its step then ends on the contact with the stop's force between 0 and
/// the jump, and the drive follows central differences (whose contact force is continuous in
/// the step) to a fraction of a percent over 20 s of class E road.
#[test]
fn damped_stops_run_with_newmark_and_agree_with_central_differences() {
    let mut p = VehicleParams::default();
    p.elements.front.bump_stop = Stop {
        gap: 0.002,
        k: 1e6,
        c: 5e4,
    };
    p.elements.rear.rebound_stop = Stop {
        gap: 0.005,
        k: 1e6,
        c: 2e4,
    };
    let mut nm = drive(p, SolverKind::newmark_default());
    let mut cd = drive(p, SolverKind::CentralDifference);
    nm.advance(20.0).unwrap();
    cd.advance(20.0).unwrap();
    let aw = |s: &Simulator| s.comfort().unwrap().meter().aw();
    let (a, b) = (aw(&nm), aw(&cd));
    let mut lin = drive(VehicleParams::default(), SolverKind::newmark_default());
    lin.advance(20.0).unwrap();
    eprintln!(
        "aw: Newmark {a:.5}, central differences {b:.5}, linear car {:.5} m/s2",
        aw(&lin)
    );
    assert!((a - b).abs() < 2e-3 * b, "{a} {b}");
    assert!(
        (a - aw(&lin)).abs() > 0.05 * a,
        "the stops act: {a} {}",
        aw(&lin)
    );
}
