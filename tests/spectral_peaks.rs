//! The Gaussian estimates of the crest factor and the MTVV (`spectral::daily`) against what
//! seeded time-domain drives of the same car, road and speed measure (the library's ISO 2631-1
//! meter: MTVV the largest 1-s linear running r.m.s., crest factor max |a_w| / aw).

mod spectral_support;

use fullcar::model::VehicleParams;
use fullcar::road::{RoadClass, RoadSpec};
use fullcar::sim::{RoadSource, SimConfig, Simulator};
use fullcar::solver::SolverKind;
use fullcar::spectral::{self, daily, Drive, Output};
use spectral_support::mean_std;

const SEEDS: u64 = 8;
const SECONDS: f64 = 600.0;

/// (MTVV, crest factor) of the seat's z over one drive.
fn measured(vehicle: VehicleParams, road: RoadSpec, speed: f64) -> (f64, f64) {
    let mut sim = Simulator::new(SimConfig {
        vehicle,
        solver: SolverKind::StateSpace,
        step: 1e-3,
        road: RoadSource::Builtin(road),
        exposure_duration: 4.0 * 3600.0,
    })
    .unwrap();
    sim.set_speed(speed).unwrap();
    sim.advance(SECONDS).unwrap();
    let m = sim.comfort().unwrap().metrics();
    (m.mtvv, m.crest_factor)
}

fn case(name: &str, vehicle: VehicleParams, road: RoadSpec, speed: f64) {
    let drive = Drive {
        vehicle,
        road: road.clone(),
        speed_m_s: speed,
    };
    let s = spectral::stationary(&drive, &[Output::SeatZ], spectral::DEFAULT_TOLERANCE).unwrap();
    let w = s.responses[0].weighted.unwrap();
    let crest = daily::gaussian_crest_factor(&w, SECONDS).unwrap();
    let mtvv = daily::gaussian_mtvv(&drive, Output::SeatZ, SECONDS)
        .unwrap()
        .unwrap();
    let runs: Vec<(f64, f64)> = (1..=SEEDS)
        .map(|seed| {
            let spec = RoadSpec {
                seed,
                ..road.clone()
            };
            std::thread::spawn(move || measured(vehicle, spec, speed))
        })
        .collect::<Vec<_>>()
        .into_iter()
        .map(|h| h.join().unwrap())
        .collect();
    let (m_mean, m_std) = mean_std(&runs.iter().map(|r| r.0).collect::<Vec<_>>());
    let (c_mean, c_std) = mean_std(&runs.iter().map(|r| r.1).collect::<Vec<_>>());
    println!(
        "{name}: nu0 {:.3} Hz; MTVV estimate {:.4} (running-ms rel. std {:.3}, {:.1} dof) vs \
         seeds {m_mean:.4} +- {m_std:.4} ({:+.2} %); crest factor estimate {crest:.3} vs seeds \
         {c_mean:.3} +- {c_std:.3} ({:+.2} %)",
        daily::zero_upcrossing_rate_hz(&w),
        mtvv.mtvv,
        mtvv.running_ms_relative_std,
        mtvv.dof,
        100.0 * (mtvv.mtvv / m_mean - 1.0),
        100.0 * (crest / c_mean - 1.0)
    );
    // Stated spread: each estimate within 3 seed standard deviations of the seeds' mean, and
    // within 10 % of it.
    assert!(
        (mtvv.mtvv - m_mean).abs() <= 3.0 * m_std.max(1e-3 * m_mean),
        "{name} MTVV"
    );
    assert!((mtvv.mtvv / m_mean - 1.0).abs() < 0.10, "{name} MTVV");
    assert!((crest - c_mean).abs() <= 3.0 * c_std, "{name} crest factor");
    assert!((crest / c_mean - 1.0).abs() < 0.10, "{name} crest factor");
}

#[test]
fn the_default_car_on_class_e() {
    case(
        "default, class E, 10 m/s",
        VehicleParams::default(),
        RoadSpec::iso8608(RoadClass::E, 1),
        10.0,
    );
}

#[test]
fn a_soft_seat_on_class_d() {
    case(
        "soft seat, class D, 15 m/s",
        spectral_support::soft_seat(),
        RoadSpec::iso8608(RoadClass::D, 1),
        15.0,
    );
}

#[test]
fn davenport_and_rice_on_known_values() {
    // sqrt(2 ln 1000) = 3.7169, + 0.5772 / 3.7169 = 3.8722.
    let p = daily::davenport_peak_factor(1000.0).unwrap();
    assert!((p - 3.8722).abs() < 1e-4, "{p}");
    assert!(daily::davenport_peak_factor(2.0).is_none());
}
