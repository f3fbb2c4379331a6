//! Issue 4 point 4: the live weighted r.m.s. of a simulated seat acceleration (time-domain Wk
//! filter inside the simulator) against an independent frequency-domain weighting of the recorded
//! signal with the analogue |Wk| of ISO 2631-1 Annex A (rustfft, Parseval).

use fullcar::comfort::Weighting;
use fullcar::sim::{SimConfig, Simulator};
use rustfft::{num_complex::Complex, FftPlanner};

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
    let live = sim.outputs().comfort_aw;

    let mut spec: Vec<Complex<f64>> = record.iter().map(|&v| Complex::new(v, 0.0)).collect();
    FftPlanner::new().plan_fft_forward(n).process(&mut spec);
    let energy: f64 = spec
        .iter()
        .enumerate()
        .map(|(k, c)| {
            let f = k.min(n - k) as f64 * fs / n as f64;
            c.norm_sqr() * Weighting::Wk.analog_gain(f).powi(2)
        })
        .sum();
    let offline = (energy / (n as f64 * n as f64)).sqrt();
    let rel = live / offline - 1.0;
    println!(
        "seat aw: live {live:.5} m/s2, frequency-domain {offline:.5} m/s2, difference {rel:+.3e}"
    );
    assert!(live > 1.0, "class E at 10 m/s shakes the seat: {live}");
    assert!(rel.abs() < 0.01, "live {live} vs offline {offline}");
}
