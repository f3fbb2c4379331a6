//! ISO 8608 class table, spec validation, reproducibility, purity and wheel sampling of the road.

use fullcar::road::{Bound, Road, RoadClass, RoadSpec, Track};

fn road(seed: u64) -> Road {
    Road::new(RoadSpec::iso8608(RoadClass::E, seed)).unwrap()
}

/// ISO 8608 Table (Gd(n0) at n0 = 0.1 cycles/m, 1e-6 m^3): E = 2048 / 4096 / 8192, A mean 16,
/// H mean 262144; A's lower and H's upper limits are mean / 2 and mean * 2 by convention.
#[test]
fn class_table_matches_iso8608() {
    let means = [
        16.0, 64.0, 256.0, 1024.0, 4096.0, 16384.0, 65536.0, 262144.0,
    ];
    for (class, mean) in RoadClass::ALL.iter().zip(means) {
        assert_eq!(class.gd_n0(Bound::Mean), mean * 1e-6, "{class}");
        let (lo, hi) = (class.gd_n0(Bound::Lower), class.gd_n0(Bound::Upper));
        assert!(((lo * hi).sqrt() / (mean * 1e-6) - 1.0).abs() < 1e-12);
    }
    assert_eq!(RoadClass::E.gd_n0(Bound::Lower), 2048e-6);
    assert_eq!(RoadClass::E.gd_n0(Bound::Upper), 8192e-6);
    assert_eq!(RoadClass::A.gd_n0(Bound::Lower), 8e-6);
    assert_eq!(RoadClass::H.gd_n0(Bound::Upper), 524288e-6);
    // Adjacent classes share a limit.
    for w in RoadClass::ALL.windows(2) {
        assert_eq!(w[0].gd_n0(Bound::Upper), w[1].gd_n0(Bound::Lower));
    }
}

#[test]
fn class_index_and_letter_round_trip() {
    for (k, class) in RoadClass::ALL.iter().enumerate() {
        assert_eq!(class.index(), k as i64 + 1);
        assert_eq!(RoadClass::from_index(class.index()), Some(*class));
        let letter = class.letter();
        assert_eq!(RoadClass::from_letter(&letter.to_string()), Some(*class));
        let lower = letter.to_ascii_lowercase().to_string();
        assert_eq!(RoadClass::from_letter(&lower), Some(*class));
    }
    assert_eq!(RoadClass::from_index(5), Some(RoadClass::E));
    for bad in [0, 9, -1, i64::MIN, i64::MAX] {
        assert_eq!(RoadClass::from_index(bad), None, "{bad}");
    }
    for bad in ["", "I", "EE", "1", "é"] {
        assert_eq!(RoadClass::from_letter(bad), None, "{bad:?}");
    }
}

#[test]
fn iso_spec_has_paper_defaults() {
    let spec = RoadSpec::iso8608(RoadClass::E, 3);
    assert_eq!(spec.gd_n0, 4096e-6);
    assert_eq!((spec.waviness, spec.n_min, spec.n_max), (2.0, 0.011, 2.83));
    assert_eq!(spec.coherence_cutoff, 0.2);
    assert!(spec.validate().is_ok());
    // Gd(n0) at n0, (n/n0)^-2 elsewhere, zero outside the band.
    assert_eq!(spec.psd(0.1), 4096e-6);
    assert!((spec.psd(0.2) / spec.psd(0.1) - 0.25).abs() < 1e-12);
    assert_eq!(spec.psd(0.01), 0.0);
    assert_eq!(spec.psd(3.0), 0.0);
    // Paper eq. 2: gamma(nl) = 1/2.
    assert!((spec.coherence(0.2) - 0.5).abs() < 1e-15);
    // Closed-form integral of Gd(n0) n0^2 n^-2 over the band.
    let var = 4096e-6 * 0.01 * (1.0 / 0.011 - 1.0 / 2.83);
    assert!((spec.variance() / var - 1.0).abs() < 1e-12);
}

/// Each bad field is rejected with its FMU variable name, the value and the allowed range.
#[test]
fn bad_specs_are_rejected_by_fmu_name() {
    let base = RoadSpec::iso8608(RoadClass::E, 1);
    type Edit = fn(&mut RoadSpec);
    let cases: [(Edit, &str, &str, &str); 9] = [
        (|s| s.gd_n0 = 0.0, "road.Gd_n0", "= 0 ", "> 0"),
        (|s| s.gd_n0 = f64::NAN, "road.Gd_n0", "NaN", "finite"),
        (|s| s.waviness = 7.0, "road.waviness", "= 7 ", "[0.5, 5]"),
        (|s| s.n_min = -1.0, "road.n_min", "= -1 ", "< road.n_max"),
        (|s| s.n_min = 3.0, "road.n_min", "= 3 ", "< road.n_max"),
        (
            |s| s.n_min = 1e-4,
            "road.n_min",
            "= 0.0001 ",
            "road.n_max / 4096",
        ),
        (|s| s.n_max = f64::INFINITY, "road.n_max", "inf", "<= 100"),
        (
            |s| s.coherence_cutoff = -0.2,
            "road.coherence_cutoff",
            "-0.2",
            "[0, 100]",
        ),
        (
            |s| s.coherence_cutoff = f64::NAN,
            "road.coherence_cutoff",
            "NaN",
            "finite",
        ),
    ];
    for (edit, field, value, range) in cases {
        let mut spec = base.clone();
        edit(&mut spec);
        let err = Road::new(spec.clone()).err().expect(field);
        assert_eq!(err.field(), field);
        let msg = err.to_string();
        assert!(msg.starts_with(field), "{msg}");
        assert!(msg.contains(value) && msg.contains(range), "{msg}");
        assert_eq!(spec.validate().unwrap_err().to_string(), msg);
    }
}

#[test]
fn same_seed_regenerates_bit_identical_profiles() {
    let xs: Vec<f64> = (0..2000).map(|i| -50.0 + i as f64 * 1.37).collect();
    let (mut a, mut b, mut c) = (road(11), road(11), road(12));
    let mut differs = false;
    for &x in &xs {
        let (za, zb) = (a.sample_both(x), b.sample_both(x));
        assert_eq!(format!("{za:?}"), format!("{zb:?}"));
        assert_eq!(za.0[0].to_bits(), zb.0[0].to_bits());
        assert_eq!(za.1[1].to_bits(), zb.1[1].to_bits());
        differs |= c.sample_both(x).0[0] != za.0[0];
    }
    assert!(differs, "seeds 11 and 12 gave the same road");
}

/// `sample` is a pure function of (spec, x): random jumps over many blocks (forcing cache
/// evictions, backwards and negative x) give the same bits as a monotonic drive, and clones agree.
#[test]
fn sampling_is_independent_of_access_order() {
    let mut forward = road(5);
    let xs: Vec<f64> = (0..40).map(|i| -900.0 + i as f64 * 181.3).collect();
    let expected: Vec<(f64, f64)> = xs.iter().map(|&x| forward.sample(Track::Left, x)).collect();
    let mut jumpy = road(5);
    let mut order: Vec<usize> = (0..xs.len()).collect();
    // A fixed permutation (multiplicative step coprime to the length) jumps over ~10 blocks, more
    // than the cache holds, landing in crossfades and block interiors alike.
    order.sort_by_key(|&i| (i * 17) % xs.len());
    for &i in &order {
        let got = jumpy.sample(Track::Left, xs[i]);
        assert_eq!(got.0.to_bits(), expected[i].0.to_bits(), "x = {}", xs[i]);
        assert_eq!(got.1.to_bits(), expected[i].1.to_bits(), "x = {}", xs[i]);
        if i % 4 == 0 {
            let _ = jumpy.sample(Track::Right, -xs[i]);
        }
    }
    let mut clone = jumpy.clone();
    for (i, &x) in xs.iter().enumerate().rev() {
        assert_eq!(
            clone.sample(Track::Left, x).0.to_bits(),
            expected[i].0.to_bits()
        );
    }
}

/// Heights are continuous and the slope is their derivative everywhere, across block joins too.
#[test]
fn profile_is_smooth_and_slope_is_derivative() {
    let mut r = road(8);
    let (l, h) = (r.block_length(), 1e-4);
    let sd = r.spec().variance().sqrt();
    for x in [-l, -0.3, 0.0, 17.123, l - 1e-9, l, 2.0 * l + 0.01, 5.5 * l] {
        for track in [Track::Right, Track::Left] {
            let (z, s) = r.sample(track, x);
            let (zp, zm) = (r.sample(track, x + h).0, r.sample(track, x - h).0);
            assert!((zp - z).abs() < 1e-3 * sd && (z - zm).abs() < 1e-3 * sd);
            // Central difference vs analytic slope of the cubic, relative to the slope scale.
            let fd = (zp - zm) / (2.0 * h);
            assert!(
                (fd - s).abs() < 1e-3 * (s.abs() + sd),
                "x = {x}: {fd} vs {s}"
            );
        }
    }
}

/// No repetition: the profile one segment (the FFT period) or one block later is unrelated.
#[test]
fn profile_does_not_repeat() {
    let mut r = road(21);
    let (dx, l) = (r.dx(), r.block_length());
    let n = (l / dx) as usize;
    let z = |r: &mut Road, x0: f64| -> Vec<f64> {
        (0..n)
            .map(|i| r.sample(Track::Right, x0 + i as f64 * dx).0)
            .collect()
    };
    let base = z(&mut r, 0.0);
    for shift in [l, 1.25 * l, 7.0 * l, -3.0 * l] {
        let other = z(&mut r, shift);
        let dot: f64 = base.iter().zip(&other).map(|(a, b)| a * b).sum();
        let norm = (base.iter().map(|a| a * a).sum::<f64>()
            * other.iter().map(|b| b * b).sum::<f64>())
        .sqrt();
        assert!(
            (dot / norm).abs() < 0.3,
            "shift {shift} m: correlation {}",
            dot / norm
        );
    }
}

#[test]
fn wheels_sample_rears_at_x_minus_wheelbase() {
    let mut r = road(4);
    let mut check = road(4);
    let (wheelbase, speed) = (2.65, 12.5);
    for x in [0.0, 1.0, 800.0, 1e5] {
        let (z, rate) = r.wheels(x, wheelbase, speed);
        let fr = check.sample(Track::Right, x);
        let fl = check.sample(Track::Left, x);
        let rr = check.sample(Track::Right, x - wheelbase);
        let rl = check.sample(Track::Left, x - wheelbase);
        assert_eq!(z, [fr.0, fl.0, rr.0, rl.0]);
        assert_eq!(
            rate,
            [fr.1 * speed, fl.1 * speed, rr.1 * speed, rl.1 * speed]
        );
    }
    assert!(r.sample(Track::Right, f64::NAN).0.is_nan());
}

/// Memory is bounded by the cache, not by the distance driven.
#[test]
fn memory_is_bounded() {
    let mut r = road(9);
    let before = r.memory_bytes();
    println!("memory_bytes = {before}, lines = {}", r.line_count());
    let step = r.block_length() / 3.0;
    for i in 0..30 {
        let _ = r.wheels(i as f64 * step, 2.65, 10.0);
    }
    assert_eq!(r.memory_bytes(), before);
    assert!(before < 4 << 20, "{before} bytes");
}

/// The FMU moves a Road between threads and clones it for state rollback.
#[test]
fn road_is_send_and_clone() {
    fn check<T: Send + Clone>() {}
    check::<Road>();
}

/// The band integral has a separate closed form at w = 1: Gd(n0) n0 ln(n_max / n_min).
#[test]
fn variance_closed_form_at_waviness_one() {
    let spec = RoadSpec {
        waviness: 1.0,
        ..RoadSpec::iso8608(RoadClass::C, 0)
    };
    let expected = 256e-6 * 0.1 * (2.83f64 / 0.011).ln();
    assert!((spec.variance() / expected - 1.0).abs() < 1e-12);
    // And it matches a fine midpoint sum of psd(n).
    let k = 200_000;
    let dn = (spec.n_max - spec.n_min) / k as f64;
    let sum: f64 = (0..k)
        .map(|i| spec.psd(spec.n_min + (i as f64 + 0.5) * dn) * dn)
        .sum();
    assert!((sum / expected - 1.0).abs() < 1e-4);
}

/// The road's curvature (for the FMU's road-acceleration output derivative) is the derivative of
/// its slope: central differences of `sample_both` inside grid intervals agree to 1e-6 of the
/// r.m.s. curvature, and the wheel accelerations are v² times it, rear at x − wheelbase.
#[test]
fn curvature_is_the_derivative_of_the_slope() {
    let mut r = road(7);
    let dx = r.dx();
    let mut worst: f64 = 0.0;
    let mut sum2 = 0.0;
    let n = 2000;
    for i in 0..n {
        // Mid-interval points, well away from the samples where the curvature jumps.
        let x = (i as f64 * 7.0 + 0.5) * dx;
        let d = 1e-4 * dx;
        let c = r.curvature_both(x);
        let (_, s_hi) = r.sample_both(x + d);
        let (_, s_lo) = r.sample_both(x - d);
        for k in 0..2 {
            let fd = (s_hi[k] - s_lo[k]) / (2.0 * d);
            worst = worst.max((fd - c[k]).abs());
            sum2 += c[k] * c[k];
        }
    }
    let rms = (sum2 / (2.0 * n as f64)).sqrt();
    assert!(
        rms > 0.0 && worst < 1e-6 * rms,
        "worst {worst} vs r.m.s. {rms}"
    );
    let (x, wb, v) = (123.4, 3.53, 12.5);
    let a = r.wheel_accelerations(x, wb, v);
    let (cf, cr) = (r.curvature_both(x), r.curvature_both(x - wb));
    let want = [cf[0], cf[1], cr[0], cr[1]].map(|c| c * v * v);
    for w in 0..4 {
        assert!(
            (a[w] - want[w]).abs() <= 1e-14 * want[w].abs(),
            "{a:?} vs {want:?}"
        );
    }
    assert!(r.curvature_both(f64::NAN)[0].is_nan());
}
