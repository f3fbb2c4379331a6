//! The live weighted r.m.s. of a simulated seat acceleration (time-domain Wk
//! filter inside the simulator) against an independent frequency-domain weighting of the recorded
//! signal with the analogue |Wk| of ISO 2631-1 Annex A (rustfft, Parseval).

mod comfort_support;

use comfort_support::frequency_domain_aw;
use fullcar::comfort::Weighting;
use fullcar::sim::{SimConfig, Simulator};

#[test]
fn simulated_seat_aw_matches_frequency_domain_weighting() {
    let n = 1 << 17; // 131 s at 1 kHz on the default class E road at 10 m/s
    let fs = 1000.0;
    let mut sim = Simulator::new(SimConfig::default()).unwrap();
    let mut record = Vec::with_capacity(n);
    for k in 1..=n {
        sim.advance(k as f64 / fs).unwrap();
        record.push(sim.kinematics().qdd[0]);
    }
    let live = sim.outputs().comfort.aw;

    let offline = frequency_domain_aw(&record, fs, Weighting::Wk);
    let rel = live / offline - 1.0;
    println!(
        "seat aw: live {live:.5} m/s2, frequency-domain {offline:.5} m/s2, difference {rel:+.3e}"
    );
    assert!(live > 1.0, "class E at 10 m/s shakes the seat: {live}");
    assert!(rel.abs() < 0.01, "live {live} vs offline {offline}");
}
