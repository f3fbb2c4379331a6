//! Wheel lift-off of the linear tires: the library counts the instants the total tire force
//! (static load + eq. 6's dynamic force) is below zero, which the linear model cannot represent.

use fullcar::road::{RoadClass, RoadSpec};
use fullcar::sim::{RoadSource, SimConfig, Simulator};
use fullcar::snapshot::Snapshot;

fn run(class: RoadClass, speed: f64, duration: f64) -> (Simulator, f64, f64) {
    let mut s = Simulator::new(SimConfig {
        road: RoadSource::Builtin(RoadSpec::iso8608(class, 1)),
        ..SimConfig::default()
    })
    .unwrap();
    s.set_speed(speed).unwrap();
    let f0 = s.static_tire_loads();
    let h = s.config().step;
    // Independent bookkeeping from the public outputs at every grid point.
    let (mut min, mut time) = (f64::INFINITY, 0.0);
    let n = (duration / h).round() as u64;
    for k in 1..=n {
        s.advance(k as f64 * h).unwrap();
        let o = s.outputs();
        let totals: Vec<f64> = (0..4).map(|w| f0[w] + o.tire_force[w]).collect();
        min = totals.iter().copied().fold(min, f64::min);
        if totals.iter().any(|&f| f < 0.0) {
            time += h;
        }
    }
    (s, min, time)
}

/// Class H at 30 m/s: the linear tires pull (negative total force), counted, timed and matching
/// the outputs; class E at 10 m/s (the paper's case) never lifts a wheel.
#[test]
fn class_h_at_30_m_s_lifts_wheels_class_e_at_10_does_not() {
    let (h, min, time) = run(RoadClass::H, 30.0, 5.0);
    let l = *h.lift_off();
    assert!(l.events > 0, "{l:?}");
    assert!(
        l.min_force_n < 0.0 && (l.min_force_n - min).abs() <= 1e-9 * min.abs(),
        "{l:?} vs {min}"
    );
    assert!((l.time_s - time).abs() < 1e-9, "{} vs {time}", l.time_s);
    assert!(l.time_s > 0.0 && l.time_s < 5.0);
    let (w, t) = l.first.unwrap();
    // At t = 0 already, when the road rate at the start pulls a tire (c_tire zr' < -F0).
    assert!(w < 4 && (0.0..=5.0).contains(&t), "{w} {t}");
    assert!(h
        .lift_off()
        .warning()
        .unwrap()
        .contains("outside its range"));

    let (e, min_e, _) = run(RoadClass::E, 10.0, 20.0);
    assert_eq!(e.lift_off().events, 0);
    assert_eq!(e.lift_off().time_s, 0.0);
    assert!(e.lift_off().warning().is_none());
    assert!(min_e > 0.0 && (e.lift_off().min_force_n - min_e).abs() < 1e-6);
}

/// The statistics are part of the snapshot and restart with the run.
#[test]
fn lift_off_is_saved_and_restarted() {
    let (mut h, _, _) = run(RoadClass::H, 30.0, 2.0);
    let before = *h.lift_off();
    let mut snap = Vec::new();
    h.save(&mut snap);
    h.advance(3.0).unwrap();
    assert_ne!(*h.lift_off(), before);
    h.load(&mut snap.as_slice()).unwrap();
    assert_eq!(*h.lift_off(), before);
    h.reset_time(0.0);
    let (mut fresh, _, _) = run(RoadClass::H, 30.0, 0.0);
    fresh.reset_time(0.0);
    assert_eq!(h.lift_off(), fresh.lift_off());
    assert_eq!(h.lift_off().time_s, 0.0);
    assert!(h.lift_off().events < before.events);
}
