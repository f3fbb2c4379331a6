//! Welch's estimate of a long time-domain drive against the stationary PSD of the same car, road
//! and speed: at each frequency of a band the stationary value lies inside the estimate's own
//! chi-square confidence interval, as often as the interval's level says.

use fullcar::model::VehicleParams;
use fullcar::road::{RoadClass, RoadSpec};
use fullcar::sim::{RoadSource, SimConfig};
use fullcar::spectral::{self, time_run, welch, Drive, Output};

const SECONDS: f64 = 1200.0;
const SEGMENT_S: f64 = 20.0;
const CONFIDENCE: f64 = 0.95;

#[test]
fn welch_of_a_long_drive_brackets_the_stationary_psd() {
    let road = RoadSpec::iso8608(RoadClass::E, 3);
    let vehicle = VehicleParams::default();
    let cfg = SimConfig {
        vehicle,
        step: 1e-3,
        road: RoadSource::Builtin(road.clone()),
        ..SimConfig::default()
    };
    let rec = time_run::seat_signals(&cfg, 10.0, SECONDS).unwrap();
    let drive = Drive {
        vehicle,
        road,
        speed_m_s: 10.0,
    };
    for o in [Output::SeatZ, Output::SeatX] {
        let x = rec.get(o).unwrap();
        let n = (SEGMENT_S * rec.sample_rate_hz) as usize;
        let w = welch::welch(x, rec.sample_rate_hz, n).unwrap();
        let (lo, hi) = w.interval(CONFIDENCE);
        let (mut inside, mut total) = (0usize, 0usize);
        let mut ratio_sum = 0.0;
        for (f, p) in w.frequencies_hz.iter().zip(&w.psd) {
            if !(0.5..=20.0).contains(f) {
                continue;
            }
            let s = spectral::psd(&drive, o, *f).unwrap().0;
            total += 1;
            ratio_sum += p / s;
            if s >= lo * p && s <= hi * p {
                inside += 1;
            }
        }
        let share = inside as f64 / total as f64;
        println!(
            "{o:?}: {inside} of {total} frequencies 0.5..20 Hz inside the {} % interval \
             ({lo:.3} .. {hi:.3} of the estimate, {:.0} dof), mean ratio Welch / spectral {:.4}",
            100.0 * CONFIDENCE,
            w.dof,
            ratio_sum / total as f64
        );
        // 95 % expected; the estimates at neighbouring frequencies are correlated (the Hann
        // window's main lobe), so the share scatters more than a binomial one: 90 % at least.
        assert!(share >= 0.90, "{o:?}: only {share:.3} inside");
        // And no bias: the mean ratio of ~390 estimates with ~2/sqrt(dof) spread each.
        assert!(
            (ratio_sum / total as f64 - 1.0).abs() < 0.03,
            "{o:?}: mean ratio {}",
            ratio_sum / total as f64
        );
    }
}
