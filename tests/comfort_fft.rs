//! Independent cross-check of the time-domain Wk filter: weight a random broadband signal in the
//! frequency domain with the analogue |Wk| (rustfft) and compare the weighted r.m.s.

mod comfort_support;

use comfort_support::frequency_domain_aw;
use fullcar::comfort::{VibrationMeter, Weighting, WeightingFilter};
use rand_chacha::rand_core::{Rng, SeedableRng};
use rand_chacha::ChaCha20Rng;
use rustfft::{num_complex::Complex, FftPlanner};

/// Uniform in (0, 1].
fn uniform(rng: &mut ChaCha20Rng) -> f64 {
    ((rng.next_u64() >> 11) as f64 + 1.0) / (1u64 << 53) as f64
}

/// One period (n samples at fs) of a random signal with Gaussian spectral lines in 0.5-80 Hz.
/// The band is where ISO 2631-1 defines the weighting; outside it the digital and analogue
/// responses are not meant to agree.
fn band_limited_noise(n: usize, fs: f64, seed: u64) -> Vec<f64> {
    let mut rng = ChaCha20Rng::seed_from_u64(seed);
    let mut spec = vec![Complex::new(0.0, 0.0); n];
    for k in 1..n / 2 {
        let f = k as f64 * fs / n as f64;
        if (0.5..=80.0).contains(&f) {
            // Box-Muller: a complex Gaussian line, mirrored so the signal is real.
            let r = (-2.0 * uniform(&mut rng).ln()).sqrt();
            let phi = 2.0 * std::f64::consts::PI * uniform(&mut rng);
            spec[k] = Complex::from_polar(r, phi);
            spec[n - k] = spec[k].conj();
        }
    }
    FftPlanner::new().plan_fft_inverse(n).process(&mut spec);
    spec.iter().map(|c| c.re / n as f64).collect()
}

#[test]
fn time_domain_aw_matches_frequency_domain_weighting() {
    let (fs, n) = (1000.0, 1 << 15); // 32.8 s period, 0.03 Hz line spacing
    for seed in [1, 2, 3] {
        let x = band_limited_noise(n, fs, seed);

        // Frequency domain: |X_k|^2 |Wk(f_k)|^2 summed (Parseval), with the analogue gain.
        let aw_freq = frequency_domain_aw(&x, fs, Weighting::Wk);

        // Time domain: the signal is periodic, so one period settles the filter (the 0.4 Hz
        // poles decay in a few seconds) and the second is in steady state.
        let mut filt = WeightingFilter::new(Weighting::Wk, fs).unwrap();
        x.iter().for_each(|&v| {
            filt.process(v);
        });
        let mut meter = VibrationMeter::new(1.0 / fs);
        x.iter().for_each(|&v| meter.push(filt.process(v)));

        let rel = meter.aw() / aw_freq - 1.0;
        assert!(
            rel.abs() < 0.01,
            "seed {seed}: time {} vs frequency {aw_freq}",
            meter.aw()
        );
        assert!(aw_freq > 0.0);
    }
}
