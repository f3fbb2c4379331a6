//! aw, running r.m.s., MTVV, VDV, peak, crest factor and the basic-method flags against closed forms.

use fullcar::comfort::{AxisMeter, MeterAxis, VibrationMeter, Weighting, WeightingFilter};
use fullcar::snapshot::Snapshot;
use std::f64::consts::{PI, SQRT_2};

const FS: f64 = 1000.0;

fn cosine(a: f64, f: f64, n: usize) -> f64 {
    a * (2.0 * PI * f * n as f64 / FS).cos()
}

#[test]
fn weighted_4hz_sine_gives_a_over_sqrt2_times_wk() {
    // The brief's oracle: aw of A sin(2 pi 4 t) = A / sqrt2 |Wk(4 Hz)| within 0.5 %.
    let a = 2.0;
    let mut seat = AxisMeter::new(MeterAxis::SEAT_Z, FS, 4.0 * 3600.0).unwrap();
    for n in 0..(10.0 * FS) as usize {
        seat.push(cosine(a, 4.0, n)); // let the 0.4 Hz high pass settle
    }
    seat.reset_meter();
    for n in 0..(20.0 * FS) as usize {
        seat.push(cosine(a, 4.0, n));
    }
    let expect = a / SQRT_2 * Weighting::Wk.analog_gain(4.0);
    let aw = seat.meter().aw();
    assert!(
        (aw / expect - 1.0).abs() < 0.005,
        "aw {aw}, expected {expect}"
    );
    assert!((seat.meter().duration() - 20.0).abs() < 1e-9);
}

#[test]
fn vdv_and_crest_factor_of_a_sine_match_closed_forms() {
    // VDV of A sin over whole periods: A (3T/8)^(1/4); crest factor sqrt2; running r.m.s. over a
    // whole number of periods (4 Hz in 1 s) equals aw once the window is full.
    let (a, t) = (1.5, 30.0);
    let mut m = VibrationMeter::new(1.0 / FS);
    for n in 0..(t * FS) as usize {
        m.push(cosine(a, 4.0, n));
    }
    let vdv = a * (3.0 * t / 8.0).powf(0.25);
    assert!(
        (m.vdv() / vdv - 1.0).abs() < 1e-9,
        "VDV {} vs {vdv}",
        m.vdv()
    );
    assert!((m.crest_factor() - SQRT_2).abs() < 1e-9);
    assert!((m.aw() - a / SQRT_2).abs() < 1e-9);
    assert!((m.running_rms() - a / SQRT_2).abs() < 1e-9);
    assert!((m.mtvv() - a / SQRT_2).abs() < 1e-9);
    assert_eq!(m.peak(), a);
    assert!(!m.flags().any(), "{:?}", m.flags());
}

#[test]
fn vdv_of_a_weighted_sine_matches_closed_form() {
    let (a, f, t) = (1.0, 8.0, 16.0);
    let mut filt = WeightingFilter::new(Weighting::Wk, FS).unwrap();
    for n in 0..(10.0 * FS) as usize {
        filt.process(cosine(a, f, n));
    }
    let mut m = VibrationMeter::new(1.0 / FS);
    for n in 0..(t * FS) as usize {
        m.push(filt.process(cosine(a, f, n)));
    }
    let amp = a * filt.digital_gain(f);
    let vdv = amp * (3.0 * t / 8.0).powf(0.25);
    assert!(
        (m.vdv() / vdv - 1.0).abs() < 1e-3,
        "VDV {} vs {vdv}",
        m.vdv()
    );
    // The weighted samples miss the exact crest by at most a phase of pi f / FS.
    let crest_min = SQRT_2 * (PI * f / FS).cos();
    assert!(m.crest_factor() <= SQRT_2 * 1.001 && m.crest_factor() >= crest_min * 0.999);
}

#[test]
fn running_rms_is_a_linear_one_second_window() {
    // A 2 s burst of constant 3 m/s2 in silence: the linear window ramps over exactly 1 s, holds 3,
    // then falls to 0 exactly 1 s after the burst (an exponential average would never reach 0).
    let mut m = VibrationMeter::new(1.0 / FS);
    for _ in 0..500 {
        m.push(3.0);
    }
    assert!((m.running_rms() - 3.0 * 0.5f64.sqrt()).abs() < 1e-12);
    for _ in 500..2000 {
        m.push(3.0);
    }
    assert!((m.running_rms() - 3.0).abs() < 1e-12);
    for _ in 0..999 {
        m.push(0.0);
    }
    assert!(m.running_rms() > 0.0);
    m.push(0.0);
    assert!(m.running_rms() < 1e-6, "{}", m.running_rms());
    assert!((m.mtvv() - 3.0).abs() < 1e-12);
}

#[test]
fn shocks_raise_the_basic_method_flags() {
    // 1 s of a 4 Hz sine inside 100 s of silence: MTVV = A/sqrt2, aw = A/sqrt2 /10 -> ratio 10.
    let a = 1.0;
    let mut m = VibrationMeter::new(1.0 / FS);
    for n in 0..(100.0 * FS) as usize {
        let x = if (50_000..51_000).contains(&n) {
            cosine(a, 4.0, n)
        } else {
            0.0
        };
        m.push(x);
    }
    assert!((m.mtvv() / m.aw() - 10.0).abs() < 1e-6);
    // VDV / (aw T^(1/4)) with VDV = A (3/8 s)^(1/4), aw = A / (10 sqrt2), T = 100 s.
    let ratio = m.vdv() / (m.aw() * m.duration().powf(0.25));
    let expect = a * (3.0f64 / 8.0).powf(0.25) / (a / SQRT_2 / 10.0 * 100f64.powf(0.25));
    assert!((ratio / expect - 1.0).abs() < 1e-9, "{ratio} vs {expect}");
    let flags = m.flags();
    assert!(
        flags.mtvv_ratio && flags.vdv_ratio && flags.crest_factor,
        "{flags:?}"
    );

    // A single spike of 20 in unit white-ish noise: crest factor > 9 only.
    let mut m = VibrationMeter::new(1.0 / FS);
    for n in 0..20_000 {
        m.push(if n == 10_000 {
            20.0
        } else if n % 2 == 0 {
            1.0
        } else {
            -1.0
        });
    }
    let flags = m.flags();
    assert!(
        m.crest_factor() > 9.0 && flags.crest_factor,
        "{}",
        m.crest_factor()
    );
    assert!(!flags.mtvv_ratio && !flags.vdv_ratio, "{flags:?}");
}

#[test]
fn empty_meter_reports_zero() {
    let m = VibrationMeter::new(0.001);
    assert_eq!(
        (m.aw(), m.vdv(), m.mtvv(), m.crest_factor()),
        (0.0, 0.0, 0.0, 0.0)
    );
    assert!(!m.flags().any());
}

/// A deterministic irregular input: a 5 Hz tone plus a 47 Hz tone sampled at scrambled phases.
fn drive(seat: &mut AxisMeter, from: usize, to: usize) -> Vec<f64> {
    (from..to)
        .map(|n| seat.push(cosine(1.0, 5.0, n) + 0.3 * cosine(1.0, 47.0, n * n % 1009)))
        .collect()
}

#[test]
fn snapshot_round_trip_is_bit_exact() {
    let mut seat = AxisMeter::new(MeterAxis::SEAT_Z, FS, 4.0 * 3600.0).unwrap();
    drive(&mut seat, 0, 1700); // mid-window, ring position not at 0
    let mut saved = Vec::new();
    seat.save(&mut saved);
    let mut ref_seat = seat.clone();
    let reference = drive(&mut ref_seat, 1700, 4000);

    // Restore into a fresh object that has seen other data.
    let mut other = AxisMeter::new(MeterAxis::SEAT_Z, FS, 4.0 * 3600.0).unwrap();
    drive(&mut other, 0, 333);
    let mut input = saved.as_slice();
    other.load(&mut input).unwrap();
    assert!(input.is_empty());
    let replay = drive(&mut other, 1700, 4000);
    assert_eq!(reference, replay);
    let m = (ref_seat.meter(), other.meter());
    assert_eq!(m.0.aw().to_bits(), m.1.aw().to_bits());
    assert_eq!(m.0.vdv().to_bits(), m.1.vdv().to_bits());
    assert_eq!(m.0.mtvv().to_bits(), m.1.mtvv().to_bits());
    assert_eq!(m.0.running_rms().to_bits(), m.1.running_rms().to_bits());
    assert_eq!(m.0.peak().to_bits(), m.1.peak().to_bits());
    let mut again = Vec::new();
    other.save(&mut again);
    let mut ref_again = Vec::new();
    ref_seat.save(&mut ref_again);
    assert_eq!(again, ref_again);
}

#[test]
fn snapshot_rejects_mismatches_and_leaves_state_unchanged() {
    let mut seat = AxisMeter::new(MeterAxis::SEAT_Z, FS, 4.0 * 3600.0).unwrap();
    drive(&mut seat, 0, 1234);
    let mut before = Vec::new();
    seat.save(&mut before);

    let mut other_rate = Vec::new();
    AxisMeter::new(MeterAxis::SEAT_Z, 2000.0, 4.0 * 3600.0)
        .unwrap()
        .save(&mut other_rate);
    assert!(seat.load(&mut other_rate.as_slice()).is_err());
    let short = &before[..before.len() - 1];
    assert!(seat.load(&mut &short[..]).is_err());
    let mut bad = before.clone();
    bad[8 + 5] = 1e9; // ring position out of range (after the 8 filter states)
    assert!(seat.load(&mut bad.as_slice()).is_err());

    let mut after = Vec::new();
    seat.save(&mut after);
    assert_eq!(before, after);
}
