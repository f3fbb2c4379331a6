//! Welch estimate of auto- and cross-spectra, to check generated profiles against Gd and gamma.

use rustfft::num_complex::Complex;
use rustfft::FftPlanner;

/// One-sided spectra of two equally sampled signals on the frequency grid `n`.
#[derive(Clone, Debug)]
pub struct Spectra {
    /// Frequencies k / (seg dx), k = 1 .. seg/2 - 1 (DC and Nyquist left out).
    pub n: Vec<f64>,
    /// Frequency resolution 1 / (seg dx).
    pub dn: f64,
    /// One-sided PSD of x (units^2 per unit frequency).
    pub gxx: Vec<f64>,
    /// One-sided PSD of y.
    pub gyy: Vec<f64>,
    /// One-sided cross-spectral density conj(X) Y.
    pub gxy: Vec<Complex<f64>>,
}

impl Spectra {
    /// Indices of the lines with a <= n < b.
    pub fn band(&self, a: f64, b: f64) -> impl Iterator<Item = usize> + '_ {
        (0..self.n.len()).filter(move |&k| self.n[k] >= a && self.n[k] < b)
    }
}

/// Welch's method: Hann-windowed segments of `seg` samples (a power of two is fastest), 50 %
/// overlap, mean removed per segment, scaled so that sum(G) dn is the variance. `x` and `y` have
/// the same length >= `seg`, sampled every `dx`.
pub fn welch(x: &[f64], y: &[f64], dx: f64, seg: usize) -> Spectra {
    assert!(x.len() == y.len() && x.len() >= seg && seg >= 4);
    let fft = FftPlanner::new().plan_fft_forward(seg);
    let window: Vec<f64> = (0..seg)
        .map(|j| {
            let s = (std::f64::consts::PI * j as f64 / seg as f64).sin();
            s * s
        })
        .collect();
    let w2: f64 = window.iter().map(|w| w * w).sum();
    let half = seg / 2;
    let mut gxx = vec![0.0; half - 1];
    let mut gyy = vec![0.0; half - 1];
    let mut gxy = vec![Complex::default(); half - 1];
    let mut buf = vec![Complex::default(); seg];
    let mut count = 0usize;
    let mut start = 0;
    while start + seg <= x.len() {
        let (xs, ys) = (&x[start..start + seg], &y[start..start + seg]);
        let mx = xs.iter().sum::<f64>() / seg as f64;
        let my = ys.iter().sum::<f64>() / seg as f64;
        // Two real transforms in one: X from the real part, Y from the imaginary part.
        for j in 0..seg {
            buf[j] = Complex::new(xs[j] - mx, ys[j] - my) * window[j];
        }
        fft.process(&mut buf);
        for k in 1..half {
            let (a, b) = (buf[k], buf[seg - k].conj());
            let fx = (a + b) * 0.5;
            let fy = (a - b) * Complex::new(0.0, -0.5);
            gxx[k - 1] += fx.norm_sqr();
            gyy[k - 1] += fy.norm_sqr();
            gxy[k - 1] += fx.conj() * fy;
        }
        count += 1;
        start += half;
    }
    let scale = 2.0 * dx / (w2 * count as f64);
    gxx.iter_mut()
        .chain(gyy.iter_mut())
        .for_each(|g| *g *= scale);
    gxy.iter_mut().for_each(|g| *g *= scale);
    let dn = 1.0 / (seg as f64 * dx);
    Spectra {
        n: (1..half).map(|k| k as f64 * dn).collect(),
        dn,
        gxx,
        gyy,
        gxy,
    }
}
