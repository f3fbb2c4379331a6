//! Welch's estimate of a one-sided PSD from a sampled signal (P. D. Welch, IEEE Trans. Audio
//! Electroacoust. AU-15, 70-73, 1967), to set a time-domain run beside the stationary PSD.
//!
//! The signal is cut into K segments of N samples that overlap by N/2; each loses its mean, is
//! multiplied by the periodic Hann window w_n = (1 − cos(2πn/N)) / 2 and transformed (rustfft);
//! the estimate is the mean of the periodograms 2 |X_k|² / (f_s Σ w_n²) at f_k = k f_s / N (the
//! factor 1 at 0 and f_s / 2), so a white noise of variance σ² gives σ² / (f_s / 2).
//!
//! Its spread: ν P̂(f) / S(f) is close to χ² with ν = 2K / (1 + 2 (1 − 1/K) ρ) degrees of
//! freedom, ρ = (Σ w_n w_{n+N/2})² / (Σ w_n²)² the correlation of adjacent segments' estimates
//! (the sum over the N/2 overlapping samples; (1/6)² = 1/36 for the Hann window at 50 %, F. J.
//! Harris's overlap correlation of 16.7 %, Proc. IEEE 66, 51-83, 1978, Table 1); D. B. Percival, A. T. Walden, *Spectral Analysis for Physical
//! Applications*, Cambridge 1993, section 6.17. It holds away from 0 and f_s / 2, for a Gaussian
//! signal whose PSD varies little over the window's resolution 2 f_s / N.

use super::spread::normal_quantile;
use rustfft::num_complex::Complex;
use rustfft::FftPlanner;
use std::f64::consts::PI;

/// Fewest samples per segment.
pub const MIN_SEGMENT: usize = 16;

/// A Welch PSD estimate.
#[derive(Clone, Debug, PartialEq)]
pub struct Welch {
    /// Sampling frequency f_s (Hz).
    pub sample_rate_hz: f64,
    /// Samples per segment N.
    pub segment_len: usize,
    /// Segments averaged K.
    pub segments: usize,
    /// f_k = k f_s / N, k = 0 ..= N/2 (Hz).
    pub frequencies_hz: Vec<f64>,
    /// One-sided PSD estimate at each frequency (unit²/Hz).
    pub psd: Vec<f64>,
    /// Equivalent degrees of freedom ν of an estimate between 0 and f_s / 2.
    pub dof: f64,
}

/// The chi-square quantile χ²_ν(p) by the Wilson-Hilferty cube-root normal approximation (as in
/// [`super::spread`]): ν (1 − c + z_p √c)³, c = 2 / (9 ν).
pub fn chi_square_quantile(dof: f64, p: f64) -> f64 {
    let c = 2.0 / (9.0 * dof);
    dof * (1.0 - c + normal_quantile(p) * c.sqrt()).max(0.0).powi(3)
}

impl Welch {
    /// The factors (lo, hi) by which the estimate is multiplied to give the two-sided
    /// `confidence` interval (0 < confidence < 1) of the true PSD: ν / χ²_ν((1 + c) / 2) and
    /// ν / χ²_ν((1 − c) / 2).
    pub fn interval(&self, confidence: f64) -> (f64, f64) {
        let tail = (1.0 - confidence) / 2.0;
        (
            self.dof / chi_square_quantile(self.dof, 1.0 - tail),
            self.dof / chi_square_quantile(self.dof, tail),
        )
    }
}

/// Welch's estimate of the PSD of `x` sampled at `sample_rate_hz` with segments of
/// `segment_len` samples (at least [`MIN_SEGMENT`], even, at most the signal's length); the
/// error names the value and its range.
pub fn welch(x: &[f64], sample_rate_hz: f64, segment_len: usize) -> Result<Welch, String> {
    let n = segment_len;
    if !(sample_rate_hz.is_finite() && sample_rate_hz > 0.0) {
        return Err(format!(
            "sample rate = {sample_rate_hz} Hz is invalid: must be finite and > 0"
        ));
    }
    if n < MIN_SEGMENT || !n.is_multiple_of(2) || n > x.len() {
        return Err(format!(
            "segment = {n} samples is invalid: must be even and in [{MIN_SEGMENT}, {}] (the \
             signal's length)",
            x.len()
        ));
    }
    if let Some(i) = x.iter().position(|v| !v.is_finite()) {
        return Err(format!("sample {i} = {} is not finite", x[i]));
    }
    let w: Vec<f64> = (0..n)
        .map(|i| 0.5 * (1.0 - (2.0 * PI * i as f64 / n as f64).cos()))
        .collect();
    let power: f64 = w.iter().map(|v| v * v).sum();
    let half = n / 2;
    let overlap: f64 = (0..half).map(|i| w[i] * w[i + half]).sum();
    let rho = (overlap / power).powi(2);
    let fft = FftPlanner::new().plan_fft_forward(n);
    let segments = (x.len() - n) / half + 1;
    let mut acc = vec![0.0; half + 1];
    let mut buf = vec![Complex::new(0.0, 0.0); n];
    for s in 0..segments {
        let seg = &x[s * half..s * half + n];
        let mean = seg.iter().sum::<f64>() / n as f64;
        for ((b, v), wi) in buf.iter_mut().zip(seg).zip(&w) {
            *b = Complex::new((v - mean) * wi, 0.0);
        }
        fft.process(&mut buf);
        for (a, b) in acc.iter_mut().zip(&buf) {
            *a += b.norm_sqr();
        }
    }
    let scale = 1.0 / (sample_rate_hz * power * segments as f64);
    let psd = acc
        .iter()
        .enumerate()
        .map(|(k, a)| {
            let one_sided = if k == 0 || k == half { 1.0 } else { 2.0 };
            one_sided * a * scale
        })
        .collect();
    let k = segments as f64;
    Ok(Welch {
        sample_rate_hz,
        segment_len: n,
        segments,
        frequencies_hz: (0..=half)
            .map(|k| k as f64 * sample_rate_hz / n as f64)
            .collect(),
        psd,
        dof: 2.0 * k / (1.0 + 2.0 * (1.0 - 1.0 / k) * rho),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sine_keeps_its_mean_square_and_white_noise_its_level() {
        // A sine of amplitude 2 on a bin: mean square 2, all in the bins around it.
        let fs = 100.0;
        let x: Vec<f64> = (0..4096)
            .map(|i| 2.0 * (2.0 * PI * 12.5 * i as f64 / fs).sin())
            .collect();
        let e = welch(&x, fs, 256).unwrap();
        let df = fs / 256.0;
        let ms: f64 = e.psd.iter().sum::<f64>() * df;
        assert!((ms - 2.0).abs() < 1e-9 * 2.0 + 2.0 * 1e-3, "{ms}");
        assert_eq!(e.segments, 31);
        // Hann at 50 %: rho = (1/6)^2.
        let k = 31.0;
        assert!((e.dof - 2.0 * k / (1.0 + 2.0 * (1.0 - 1.0 / k) / 36.0)).abs() < 1e-9);
        // A pseudo-random white sequence of variance 1/12 (uniform): level (1/12) / (fs / 2).
        let mut s = 12345u64;
        let noise: Vec<f64> = (0..1 << 16)
            .map(|_| {
                s = s
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
            })
            .collect();
        let e = welch(&noise, fs, 512).unwrap();
        let inner = &e.psd[1..e.psd.len() - 1];
        let mean = inner.iter().sum::<f64>() / inner.len() as f64;
        assert!((mean / (1.0 / 12.0 / 50.0) - 1.0).abs() < 0.02, "{mean}");
    }

    #[test]
    fn bad_segments_are_refused() {
        let x = vec![0.0; 100];
        assert!(welch(&x, 10.0, 8).unwrap_err().contains("[16, 100]"));
        assert!(welch(&x, 10.0, 102).is_err());
        assert!(welch(&x, 10.0, 31).is_err());
        assert!(welch(&x, 0.0, 32).is_err());
        assert!(welch(&[f64::NAN; 64], 10.0, 32).is_err());
    }

    #[test]
    fn chi_square_quantiles() {
        // Abramowitz and Stegun Table 26.8: χ²_10(0.95) = 18.307, χ²_10(0.05) = 3.940.
        assert!((chi_square_quantile(10.0, 0.95) - 18.307).abs() < 0.05);
        assert!((chi_square_quantile(10.0, 0.05) - 3.940).abs() < 0.05);
    }
}
