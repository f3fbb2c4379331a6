//! One digital second-order section: bilinear design with prewarping, transposed direct form II.

use super::weighting::AnalogSection;
use nalgebra::Complex;
use std::f64::consts::PI;

/// H(z) = (b0 + b1 z^-1 + b2 z^-2) / (1 + a1 z^-1 + a2 z^-2), run in transposed direct form II
/// (two state values, good round-off behaviour for the low-frequency poles of Hh).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Biquad {
    b: [f64; 3],
    a: [f64; 2],
    s: [f64; 2],
}

impl Biquad {
    /// Bilinear transform s = c (1 - z^-1) / (1 + z^-1) with c = w0 / tan(w0 / (2 fs)), so the
    /// digital response equals the analogue one exactly at the section's characteristic frequency
    /// w0 (prewarping); the plain transform (c = 2 fs) compresses the band edge towards Nyquist.
    pub fn bilinear(sec: &AnalogSection, fs: f64) -> Self {
        let w0 = 2.0 * PI * sec.warp_hz;
        let c = w0 / (w0 / (2.0 * fs)).tan();
        let c2 = c * c;
        // Substituting s and multiplying by (1 + z^-1)^2 gives, per power of z^-1:
        let map = |p: &[f64; 3]| {
            [
                p[0] + p[1] * c + p[2] * c2,
                2.0 * (p[0] - p[2] * c2),
                p[0] - p[1] * c + p[2] * c2,
            ]
        };
        let nb = map(&sec.b);
        let na = map(&sec.a);
        Biquad {
            b: [nb[0] / na[0], nb[1] / na[0], nb[2] / na[0]],
            a: [na[1] / na[0], na[2] / na[0]],
            s: [0.0; 2],
        }
    }

    /// H(z) = 1: y = 1 x + 0, for padding a cascade to a fixed length.
    pub fn pass_through() -> Self {
        Biquad {
            b: [1.0, 0.0, 0.0],
            a: [0.0, 0.0],
            s: [0.0; 2],
        }
    }

    /// One sample through the section.
    #[inline(always)]
    pub fn process(&mut self, x: f64) -> f64 {
        let y = self.b[0] * x + self.s[0];
        self.s[0] = self.b[1] * x - self.a[0] * y + self.s[1];
        self.s[1] = self.b[2] * x - self.a[1] * y;
        y
    }

    /// H(e^{j 2 pi f / fs}) evaluated from the coefficients.
    pub fn response(&self, f_hz: f64, fs: f64) -> Complex<f64> {
        let z1 = Complex::from_polar(1.0, -2.0 * PI * f_hz / fs); // z^-1
        let num = Complex::new(self.b[0], 0.0) + z1 * self.b[1] + z1 * z1 * self.b[2];
        let den = Complex::new(1.0, 0.0) + z1 * self.a[0] + z1 * z1 * self.a[1];
        num / den
    }

    /// The two state values (for snapshots).
    pub fn state(&self) -> [f64; 2] {
        self.s
    }

    /// Sets the two state values.
    pub fn set_state(&mut self, s: [f64; 2]) {
        self.s = s;
    }
}
