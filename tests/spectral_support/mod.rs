//! Time-domain drives for the stationary method's tests: the library's simulator on seeded roads.

#![allow(dead_code)]

use fullcar::model::VehicleParams;
use fullcar::road::RoadSpec;
use fullcar::sim::{RoadSource, SimConfig, Simulator};
use fullcar::solver::SolverKind;

/// The weighted r.m.s. of the seat's z, x and y (factors applied: 1, 1.4, 1.4) of one drive.
#[derive(Clone, Copy, Debug)]
pub struct Measured {
    pub z: f64,
    pub x: f64,
    pub y: f64,
}

/// One drive of `seconds` on `road` (its seed) at `speed`, state space at h = 1 ms.
pub fn drive(vehicle: VehicleParams, road: &RoadSpec, speed: f64, seconds: f64) -> Measured {
    let mut sim = Simulator::new(SimConfig {
        vehicle,
        solver: SolverKind::StateSpace,
        step: 1e-3,
        road: RoadSource::Builtin(road.clone()),
        exposure_duration: 4.0 * 3600.0,
    })
    .unwrap();
    sim.set_speed(speed).unwrap();
    sim.enable_seat_axes().unwrap();
    sim.advance(seconds).unwrap();
    let m = sim.seat_axes().unwrap();
    Measured {
        z: m.z.aw,
        x: m.x.aw,
        y: m.y.aw,
    }
}

/// Drives on seeds 1..=n, two at a time.
pub fn drives(
    vehicle: VehicleParams,
    road: &RoadSpec,
    speed: f64,
    seconds: f64,
    n: u64,
) -> Vec<Measured> {
    let seeds: Vec<u64> = (1..=n).collect();
    let mut out = Vec::new();
    for pair in seeds.chunks(2) {
        let handles: Vec<_> = pair
            .iter()
            .map(|&seed| {
                let spec = RoadSpec {
                    seed,
                    ..road.clone()
                };
                std::thread::spawn(move || drive(vehicle, &spec, speed, seconds))
            })
            .collect();
        out.extend(handles.into_iter().map(|h| h.join().unwrap()));
    }
    out
}

/// Mean and sample standard deviation.
pub fn mean_std(v: &[f64]) -> (f64, f64) {
    let n = v.len() as f64;
    let mean = v.iter().sum::<f64>() / n;
    let var = v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0);
    (mean, var.sqrt())
}

/// The soft seat of the tests (20 kN/m, 400 N s/m) on the paper's car.
pub fn soft_seat() -> VehicleParams {
    VehicleParams {
        seat_k: 20_000.0,
        seat_c: 400.0,
        ..VehicleParams::default()
    }
}
