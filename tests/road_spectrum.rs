//! Statistical checks of generated roads against ISO 8608 and paper eqs. 2, 3 and 5: Welch PSD per
//! octave band, left/right coherence, variance. One 10 km realisation, sampled off-grid (0.04 m,
//! starting at negative x) so the interpolation is part of what is checked.

use fullcar::road::psd::{welch, Spectra};
use fullcar::road::{CoherenceModel, Road, RoadClass, RoadSpec};

const LENGTH: f64 = 10_000.0;
const DX: f64 = 0.04;
const X0: f64 = -321.123;
/// Welch segment: 2^14 samples = 655 m, 7 lines in the lowest octave (0.011-0.022 cycles/m).
const SEG: usize = 1 << 14;

fn profile(spec: &RoadSpec) -> (Vec<f64>, Vec<f64>) {
    let mut road = Road::new(spec.clone()).unwrap();
    let count = (LENGTH / DX) as usize;
    (0..count)
        .map(|i| road.sample_both(X0 + i as f64 * DX).0)
        .map(|z| (z[0], z[1]))
        .unzip()
}

/// The 8 octave bands of the default band 0.011-2.83 cycles/m (2.83 / 0.011 = 2^8.0).
fn octaves(spec: &RoadSpec) -> Vec<(f64, f64)> {
    let r = (spec.n_max / spec.n_min).powf(1.0 / 8.0);
    (0..8)
        .map(|j| (spec.n_min * r.powi(j), spec.n_min * r.powi(j + 1)))
        .collect()
}

fn estimate(spec: &RoadSpec) -> Spectra {
    let (right, left) = profile(spec);
    welch(&right, &left, DX, SEG)
}

/// Estimated power in [a, b]: each Welch line counts with the part of its bin
/// [n - dn/2, n + dn/2] inside [a, b].
fn band_estimate(s: &Spectra, g: &[f64], a: f64, b: f64) -> f64 {
    (0..s.n.len())
        .map(|k| {
            let overlap = (s.n[k] + 0.5 * s.dn).min(b) - (s.n[k] - 0.5 * s.dn).max(a);
            g[k] * overlap.max(0.0)
        })
        .sum()
}

/// ISO 8608 Gd over each octave: the Welch estimate of each track's power in the octave is within
/// +-15 % of the integral of Gd over it. The outer octaves also take the estimator's leakage
/// beyond the band edges (where the true PSD is zero), so the Hann window's main lobe does not
/// count against the road.
#[test]
fn psd_follows_iso8608_in_every_octave() {
    let spec = RoadSpec::iso8608(RoadClass::E, 2024);
    let s = estimate(&spec);
    let bands = octaves(&spec);
    for (j, &(a, b)) in bands.iter().enumerate() {
        let model = spec.band_power(a, b);
        let lo = if j == 0 { 0.0 } else { a };
        let hi = if j == bands.len() - 1 { 2.0 * b } else { b };
        let right = band_estimate(&s, &s.gxx, lo, hi);
        let left = band_estimate(&s, &s.gyy, lo, hi);
        for (name, est) in [("right", right), ("left", left)] {
            let ratio = est / model;
            println!("{a:.4}-{b:.4} {name}: {ratio:.3}");
            assert!(
                (ratio - 1.0).abs() <= 0.15,
                "{name} track, octave {a:.4}-{b:.4} cycles/m: estimate / Gd = {ratio:.3}"
            );
        }
    }
}

/// Paper eq. 2: coherence |Gxy| / sqrt(Gxx Gyy) per octave within 0.1 of gamma (weighted by Gd
/// over the octave's lines, which is what the band-summed estimate measures).
#[test]
fn coherence_follows_paper_eq2() {
    let spec = RoadSpec::iso8608(RoadClass::E, 7);
    let s = estimate(&spec);
    for (a, b) in octaves(&spec) {
        let gxy: rustfft::num_complex::Complex<f64> = s.band(a, b).map(|k| s.gxy[k]).sum();
        let gxx: f64 = s.band(a, b).map(|k| s.gxx[k]).sum();
        let gyy: f64 = s.band(a, b).map(|k| s.gyy[k]).sum();
        let coh = gxy.norm() / (gxx * gyy).sqrt();
        let weight: f64 = s.band(a, b).map(|k| spec.psd(s.n[k])).sum();
        let gamma: f64 = s
            .band(a, b)
            .map(|k| spec.coherence(s.n[k]) * spec.psd(s.n[k]))
            .sum::<f64>()
            / weight;
        println!("{a:.4}-{b:.4}: coherence {coh:.3}, gamma {gamma:.3}");
        assert!(
            (coh - gamma).abs() <= 0.1,
            "octave {a:.4}-{b:.4}: coherence {coh:.3}, gamma {gamma:.3}"
        );
    }
    // The tracks must be strongly coupled at long waves and nearly free at short ones (a design
    // that inverts eq. 2 would fail here even if the octave check were loosened).
    assert!(spec.coherence(0.011) > 0.99 && spec.coherence(2.83) < 0.01);
}

/// Variance = integral of Gd over the band (one-sided PSD, A_k = sqrt(2 Gd dn)) within 5 %.
#[test]
fn variance_is_integral_of_gd() {
    let spec = RoadSpec::iso8608(RoadClass::E, 99);
    let expected = spec.variance();
    let (right, left) = profile(&spec);
    for (name, z) in [("right", right), ("left", left)] {
        let mean = z.iter().sum::<f64>() / z.len() as f64;
        let var = z.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / z.len() as f64;
        println!("{name}: variance {var:.4e}, integral {expected:.4e}");
        assert!(
            (var / expected - 1.0).abs() <= 0.05,
            "{name} track: variance {var:.4e} m^2, integral of Gd {expected:.4e} m^2"
        );
    }
}

/// Measured magnitude coherence |Gxy| / sqrt(Gxx Gyy) per octave, and the Gd-weighted model value
/// `model(n)` over the octave's lines.
fn octave_coherence(spec: &RoadSpec, model: impl Fn(f64) -> f64) -> Vec<(f64, f64, f64)> {
    let s = estimate(spec);
    octaves(spec)
        .into_iter()
        .map(|(a, b)| {
            let gxy: rustfft::num_complex::Complex<f64> = s.band(a, b).map(|k| s.gxy[k]).sum();
            let gxx: f64 = s.band(a, b).map(|k| s.gxx[k]).sum();
            let gyy: f64 = s.band(a, b).map(|k| s.gyy[k]).sum();
            let weight: f64 = s.band(a, b).map(|k| spec.psd(s.n[k])).sum();
            let want: f64 = s
                .band(a, b)
                .map(|k| model(s.n[k]) * spec.psd(s.n[k]))
                .sum::<f64>()
                / weight;
            (a, gxy.norm() / (gxx * gyy).sqrt(), want)
        })
        .collect()
}

/// `road.coherence_model = 1`: gamma of eq. 2 read as the squared coherence, so the measured
/// magnitude coherence is sqrt(gamma) (within 0.1 per octave) and not gamma: around the cut-off
/// nl = 0.2 cycles/m the two readings differ by more than 0.2, which the estimate resolves.
#[test]
fn squared_coherence_model_gives_sqrt_gamma() {
    let spec = RoadSpec {
        coherence_model: CoherenceModel::Squared,
        ..RoadSpec::iso8608(RoadClass::E, 7)
    };
    let mut separated = 0;
    for (a, coh, want) in octave_coherence(&spec, |n| spec.coherence(n).sqrt()) {
        let ordinary = octave_coherence_point(&spec, a);
        println!("{a:.4}: coherence {coh:.3}, sqrt(gamma) {want:.3}, gamma {ordinary:.3}");
        assert!(
            (coh - want).abs() <= 0.1,
            "octave from {a:.4}: {coh:.3} vs {want:.3}"
        );
        if want - ordinary > 0.2 {
            separated += 1;
            assert!(
                (coh - ordinary).abs() > 0.1,
                "octave from {a:.4}: reads as gamma"
            );
        }
    }
    assert!(
        separated >= 2,
        "the two models must differ somewhere in the band"
    );
    // Per line the right track keeps Gd: a^2 + b^2 = 1 for both models.
    for model in [CoherenceModel::Ordinary, CoherenceModel::Squared] {
        let spec = RoadSpec {
            coherence_model: model,
            ..RoadSpec::iso8608(RoadClass::E, 7)
        };
        for n in [0.011, 0.1, 0.2, 1.0, 2.83] {
            let (a, b) = spec.track_mixing(n);
            assert!((a * a + b * b - 1.0).abs() < 1e-12);
        }
    }
}

/// gamma at the geometric centre of the octave starting at `a` (for the printout and the check
/// that the two models are apart there).
fn octave_coherence_point(spec: &RoadSpec, a: f64) -> f64 {
    let r = (spec.n_max / spec.n_min).powf(1.0 / 8.0);
    spec.coherence(a * r.sqrt())
}

#[test]
fn coherence_model_codes_round_trip_and_bad_codes_name_the_variable() {
    for m in [CoherenceModel::Ordinary, CoherenceModel::Squared] {
        assert_eq!(CoherenceModel::from_code(m.code()), Ok(m));
    }
    assert_eq!(CoherenceModel::default(), CoherenceModel::Ordinary);
    let e = CoherenceModel::from_code(2).unwrap_err().to_string();
    assert!(e.contains("road.coherence_model = 2"), "{e}");
}
