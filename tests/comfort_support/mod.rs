//! The independent oracle for the Wk filter: weighting in the frequency domain.

use fullcar::comfort::Weighting;
use rustfft::{num_complex::Complex, FftPlanner};

/// Weighted r.m.s. of `x` (sampled at `fs`, taken as one period) with the analogue |W(f)| of
/// ISO 2631-1 Annex A applied line by line to its FFT (Parseval).
pub fn frequency_domain_aw(x: &[f64], fs: f64, w: Weighting) -> f64 {
    let n = x.len();
    let mut spec: Vec<Complex<f64>> = x.iter().map(|&v| Complex::new(v, 0.0)).collect();
    FftPlanner::new().plan_fft_forward(n).process(&mut spec);
    let energy: f64 = spec
        .iter()
        .enumerate()
        .map(|(k, c)| {
            let f = k.min(n - k) as f64 * fs / n as f64;
            c.norm_sqr() * w.analog_gain(f).powi(2)
        })
        .sum();
    (energy / (n as f64 * n as f64)).sqrt()
}
