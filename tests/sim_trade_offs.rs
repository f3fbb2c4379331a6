//! The seat designer's trade-offs (docs/domain.md section 4c) on a sine road, both tracks alike,
//! where each follows from the frequency response by hand: a response of amplitude a at one
//! frequency has r.m.s. a / √2 and peak a, spends 1 − (2/π) asin(g/a) of its time beyond ±g,
//! and two Wk-weighted responses at one frequency have the ratio of their amplitudes (Wk's gain
//! cancels), so the SEAT value is 100 |X_s| / |e_s · X|.

use fullcar::model::frf::{self, Excitation};
use fullcar::model::matrices::{body_point, corner_constants, wheel_positions};
use fullcar::model::{static_tire_loads, Dof, Matrices, VehicleParams};
use fullcar::road::MeasuredRoad;
use fullcar::sim::{RoadSource, SimConfig, Simulator};
use fullcar::solver::SolverKind;
use nalgebra::Complex;
use std::f64::consts::PI;
use std::sync::Arc;

const SPEED: f64 = 10.0;
const WAVELENGTH: f64 = 5.0;
const AMPLITUDE: f64 = 0.05;
/// Seconds driven before the measurement starts (the start-up transient decays).
const WARM_UP: f64 = 30.0;
/// Seconds measured: 120 periods of the 2 Hz input.
const MEASURED: f64 = 60.0;

/// A sine road of `WAVELENGTH` and `AMPLITUDE`, both tracks alike, sampled every 5 mm (linear
/// between samples: height error (k dx)²/8 ≈ 5e-6 of the amplitude).
fn sine_road(length: f64) -> MeasuredRoad {
    let dx = 0.005;
    let n = (length / dx).ceil() as usize + 1;
    let s: Vec<_> = (0..n)
        .map(|i| {
            let x = i as f64 * dx;
            let z = AMPLITUDE * (2.0 * PI * x / WAVELENGTH).sin();
            (x, z, z)
        })
        .collect();
    MeasuredRoad::new(&s).unwrap()
}

fn run(p: VehicleParams, gap: impl Fn(f64) -> f64) -> (fullcar::sim::trade_offs::TradeOffs, f64) {
    let length = SPEED * (WARM_UP + MEASURED) + p.wheelbase() + 1.0;
    let mut sim = Simulator::new(SimConfig {
        vehicle: p,
        solver: SolverKind::StateSpace,
        road: RoadSource::Measured(Arc::new(sine_road(length))),
        ..SimConfig::default()
    })
    .unwrap();
    sim.set_speed(SPEED).unwrap();
    sim.advance(WARM_UP).unwrap();
    let travel = travel_amplitude(&p);
    sim.enable_trade_offs(gap(travel)).unwrap();
    sim.advance(WARM_UP + MEASURED).unwrap();
    (sim.trade_offs().unwrap(), travel)
}

/// Displacement phasors of every DoF per metre of road at the input's frequency.
fn response(p: &VehicleParams) -> (frf::CVec8, f64) {
    let f = SPEED / WAVELENGTH;
    let delay = frf::rear_delay(p.wheelbase(), SPEED);
    let (x, _) = frf::response(&Matrices::assemble(p), Excitation::BothTracks, delay, f);
    (x, f)
}

fn travel_amplitude(p: &VehicleParams) -> f64 {
    let (x, _) = response(p);
    let mount = body_point(p.seat_x, p.seat_y).map(|e| Complex::new(e, 0.0));
    AMPLITUDE * (x[Dof::Seat as usize] - mount.dot(&x)).norm()
}

fn close(what: &str, got: f64, want: f64, rel: f64) {
    assert!(
        (got - want).abs() <= rel * want.abs(),
        "{what}: {got} against {want} (relative {:.2e}, allowed {rel:.0e})",
        (got - want) / want
    );
}

/// Relative tolerance of the r.m.s. and peak values: the 2 Hz input at 1 kHz is resolved to
/// (ωh)²/8 ≈ 2e-5, the road's 5 mm samples to 5e-6, and the Wk filters start at the enable
/// (diluted by the 60 s average). Measured: 1.3e-5 to 2.4e-5, the rear tires' load 1.9e-4 (their
/// damper sees the road rate held over each step).
const REL: f64 = 5e-4;

#[test]
fn sine_road_trade_offs_follow_the_frequency_response() {
    let p = VehicleParams::default();
    let (t, travel) = run(p, |a| 0.5 * a);
    let (x, f) = response(&p);
    let w = 2.0 * PI * f;
    let rms = AMPLITUDE / 2f64.sqrt();
    // SEAT: seat surface over the floor at the mount, the same Wk gain on both.
    let mount = body_point(p.seat_x, p.seat_y).map(|e| Complex::new(e, 0.0));
    close(
        "SEAT value (%)",
        t.seat_pct.unwrap(),
        100.0 * x[Dof::Seat as usize].norm() / mount.dot(&x).norm(),
        REL,
    );
    close(
        "seat travel r.m.s.",
        t.travel_rms,
        travel / 2f64.sqrt(),
        REL,
    );
    close("seat travel peak", t.travel_peak, travel, REL);
    // Beyond half the amplitude: 1 − (2/π) asin(1/2) = 2/3 of the time. 500 samples per period
    // at the same phases every period, each of the four crossings off by at most one sample.
    let share = 1.0 - 2.0 / PI * 0.5f64.asin();
    assert!(
        (t.beyond_gap - share).abs() <= 4.0 / 500.0,
        "share beyond the gap {} against {share}",
        t.beyond_gap
    );
    close("end-stop gap", t.end_stop_gap, 0.5 * travel, 1e-15);
    let (_, _, kt, ct) = corner_constants(&p);
    let f0 = static_tire_loads(&p);
    let u = Excitation::BothTracks.input(frf::rear_delay(p.wheelbase(), SPEED), f);
    for (c, &(bx, by)) in wheel_positions(&p).iter().enumerate() {
        let wheel = x[Dof::WheelFr as usize + c];
        let e = body_point(bx, by).map(|e| Complex::new(e, 0.0));
        let d = (e.dot(&x) - wheel).norm();
        close("deflection r.m.s.", t.deflection_rms[c], d * rms, REL);
        close("deflection peak", t.deflection_peak[c], d * AMPLITUDE, REL);
        let force = (Complex::new(kt[c], w * ct[c]) * (u[c] - wheel)).norm();
        close(
            "tire load r.m.s.",
            t.tire_load_rms[c],
            force * rms / f0[c],
            REL,
        );
    }
    assert_eq!(t.samples, (MEASURED * 1000.0).round() as u64);
}

/// The end-stop gap is bounded, and refused by name with its range.
#[test]
fn end_stop_gap_outside_its_range_is_refused() {
    let mut sim = Simulator::new(SimConfig::default()).unwrap();
    for g in [0.0, 1e-4, 0.6, f64::NAN, -0.05] {
        let e = sim.enable_trade_offs(g).unwrap_err().to_string();
        assert!(
            e.contains("end-stop gap") && e.contains("0.5"),
            "gap {g}: {e}"
        );
    }
    assert!(sim.trade_offs().is_none());
    sim.enable_trade_offs(0.05).unwrap();
    assert!(sim.trade_offs().is_none(), "no sample yet: no figures");
}
