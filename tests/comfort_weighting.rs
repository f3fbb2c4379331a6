//! Wk / Wd: analogue definition against ISO 2631-1 Table 3, digital filter against the analogue.

use fullcar::comfort::{Weighting, WeightingFilter, MIN_SAMPLE_RATE_HZ};

/// Preferred (nominal) 1/3-octave centres 0.5-80 Hz, at which ISO 2631-1 Table 3 is tabulated.
const CENTRES: [f64; 23] = [
    0.5, 0.63, 0.8, 1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0, 10.0, 12.5, 16.0, 20.0,
    25.0, 31.5, 40.0, 50.0, 63.0, 80.0,
];

/// ISO 2631-1:1997 Table 3, Wk factors x 1000 at `CENTRES`. The printed 3-digit factors agree with
/// the Annex A formula within one unit of the last digit, not half a unit (1.25 Hz: formula 0.48455,
/// Table 3 484), so the table tests allow 1e-3; the 4-decimal values of docs/domain.md section 3 are held to 0.5e-4.
const TABLE3_TOL: f64 = 1e-3;
const WK_TABLE3: [f64; 23] = [
    418.0, 459.0, 477.0, 482.0, 484.0, 494.0, 531.0, 631.0, 804.0, 967.0, 1039.0, 1054.0, 1036.0,
    988.0, 902.0, 768.0, 636.0, 513.0, 405.0, 314.0, 246.0, 186.0, 132.0,
];

#[test]
fn wk_analog_matches_domain_table_to_four_decimals() {
    // docs/domain.md section 3: |Wk| to 4 decimals at ten centres.
    let table = [
        (0.5, 0.4182),
        (1.0, 0.4825),
        (2.0, 0.5314),
        (4.0, 0.9672),
        (5.0, 1.0388),
        (6.3, 1.0544),
        (8.0, 1.0364),
        (16.0, 0.7687),
        (31.5, 0.4048),
        (80.0, 0.1324),
    ];
    for (f, g) in table {
        let got = Weighting::Wk.analog_gain(f);
        assert!((got - g).abs() <= 0.5e-4, "Wk({f} Hz) = {got}, table {g}");
    }
}

#[test]
fn wk_analog_matches_iso_table3_to_three_decimals() {
    for (f, g) in CENTRES.iter().zip(WK_TABLE3) {
        let got = Weighting::Wk.analog_gain(*f);
        assert!(
            (got - g / 1000.0).abs() <= TABLE3_TOL,
            "Wk({f} Hz) = {got}, Table 3 {g}e-3"
        );
    }
}

#[test]
fn wd_analog_matches_iso_table3_to_three_decimals() {
    // ISO 2631-1:1997 Table 3, Wd column (x 1000) at selected centres; docs/domain.md lists Wk only.
    let table = [
        (0.5, 853.0),
        (1.0, 1011.0),
        (2.0, 890.0),
        (4.0, 512.0),
        (8.0, 253.0),
        (16.0, 125.0),
        (31.5, 63.2),
        (63.0, 29.5),
        (80.0, 21.1),
    ];
    for (f, g) in table {
        let got = Weighting::Wd.analog_gain(f);
        assert!(
            (got - g / 1000.0).abs() <= TABLE3_TOL,
            "Wd({f} Hz) = {got}, Table 3 {g}e-3"
        );
    }
}

#[test]
fn analog_asymptotes_follow_the_band_limits() {
    // Hh and Hl are second-order Butterworth: -12 dB/octave outside 0.4-100 Hz; doubling the
    // frequency far above 100 Hz divides the gain by 4 (Hl) times 2 (Ht's 1/f slope) = 8 for Wk.
    for w in [Weighting::Wk, Weighting::Wd] {
        let lo = w.analog_gain(0.01) / w.analog_gain(0.02);
        let hi = w.analog_gain(4000.0) / w.analog_gain(8000.0);
        assert!(
            (lo - 0.25).abs() < 0.01,
            "{w:?} low-frequency slope ratio {lo}"
        );
        assert!(
            (hi - 8.0).abs() < 0.1,
            "{w:?} high-frequency slope ratio {hi}"
        );
    }
}

fn worst_digital_error(w: Weighting, fs: f64) -> (f64, f64) {
    let filt = WeightingFilter::new(w, fs).unwrap();
    CENTRES
        .iter()
        .map(|&f| (f, filt.digital_gain(f) / w.analog_gain(f) - 1.0))
        .fold(
            (0.0, 0.0),
            |acc, e| if e.1.abs() > acc.1.abs() { e } else { acc },
        )
}

#[test]
fn digital_gain_within_two_percent_from_1khz() {
    for w in [Weighting::Wk, Weighting::Wd] {
        for fs in [1000.0, 2000.0, 5000.0, 1.0e5] {
            let (f, e) = worst_digital_error(w, fs);
            assert!(
                e.abs() < 0.02,
                "{w:?} at {fs} Hz: {:.3} % at {f} Hz",
                100.0 * e
            );
        }
    }
}

#[test]
fn prewarping_beats_the_plain_bilinear_error_at_80_hz() {
    // docs/domain.md section 3: the plain bilinear transform is 3.4 % low at 80 Hz at 1 kHz, 0.8 % at 2 kHz.
    for (fs, plain) in [(1000.0, 0.034), (2000.0, 0.008)] {
        let filt = WeightingFilter::new(Weighting::Wk, fs).unwrap();
        let e = (filt.digital_gain(80.0) / Weighting::Wk.analog_gain(80.0) - 1.0).abs();
        assert!(
            e < 0.5 * plain,
            "at {fs} Hz the 80 Hz error is {e}, plain {plain}"
        );
    }
}

#[test]
fn documented_low_rate_errors_hold() {
    // The table in src/comfort/filter.rs (worst error, always at 80 Hz), held to 5 % of its value.
    let table = [
        (250.0, -0.264, -0.267),
        (500.0, -0.057, -0.058),
        (1000.0, -0.0140, -0.0142),
        (2000.0, -0.0035, -0.0035),
        (5000.0, -0.00056, -0.00057),
    ];
    for (fs, wk, wd) in table {
        for (w, doc) in [(Weighting::Wk, wk), (Weighting::Wd, wd)] {
            let (f, e) = worst_digital_error(w, fs);
            assert_eq!(f, 80.0, "{w:?}: worst centre at {fs} Hz");
            assert!(
                (e - doc).abs() < 0.05 * doc.abs(),
                "{w:?} at {fs} Hz: {e}, documented {doc}"
            );
        }
    }
}

#[test]
fn digital_gain_is_measured_by_the_filter_itself() {
    // Steady-state amplitude of a processed sine equals digital_gain: the coefficients and the
    // difference equation agree.
    for (fs, f) in [
        (1000.0, 0.8),
        (1000.0, 4.0),
        (1000.0, 31.5),
        (1000.0, 80.0),
        (1e5, 4.0),
    ] {
        let mut filt = WeightingFilter::new(Weighting::Wk, fs).unwrap();
        let n_settle = (20.0 * fs) as usize; // 0.4 Hz poles decay within a few seconds
        let n_meas = (10.0 * fs) as usize;
        let mut sum_sq = 0.0;
        for n in 0..n_settle + n_meas {
            let x = (2.0 * std::f64::consts::PI * f * n as f64 / fs).sin();
            let y = filt.process(x);
            if n >= n_settle {
                sum_sq += y * y;
            }
        }
        let gain = (2.0 * sum_sq / n_meas as f64).sqrt();
        let expect = filt.digital_gain(f);
        assert!(
            (gain / expect - 1.0).abs() < 1e-3,
            "{f} Hz: {gain} vs {expect}"
        );
    }
}

#[test]
fn refuses_rates_that_cannot_represent_the_band() {
    for fs in [
        0.0,
        -1000.0,
        100.0,
        MIN_SAMPLE_RATE_HZ,
        f64::NAN,
        f64::INFINITY,
        2.0e6,
    ] {
        let err = WeightingFilter::new(Weighting::Wk, fs)
            .unwrap_err()
            .to_string();
        assert!(err.contains(&format!("{fs} Hz")), "{err}");
        assert!(err.contains("200 Hz"), "{err}");
    }
    assert!(WeightingFilter::new(Weighting::Wk, 250.0).is_ok());
}

#[test]
fn reset_restores_the_initial_response() {
    let mut a = WeightingFilter::new(Weighting::Wd, 1000.0).unwrap();
    let first: Vec<f64> = (0..50).map(|n| a.process((n as f64).cos())).collect();
    a.reset();
    let again: Vec<f64> = (0..50).map(|n| a.process((n as f64).cos())).collect();
    assert_eq!(first, again);
}
