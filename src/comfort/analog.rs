//! The ISO 2631-1 weightings as continuous-time state space, for hosts that integrate the model
//! with their own variable-step solver (FMI Model Exchange).
//!
//! The digital filter ([`super::WeightingFilter`]) is the bilinear transform of the Annex A
//! sections at a fixed sample rate; a variable-step integrator has no sample rate, so here the
//! same sections ([`Weighting::sections`]) are cascaded as one linear system
//! z' = A z + B a, a_w = C z + D a (two states per section, eight for Wk, six for Wd), exact for
//! any step the host takes.
//!
//! Realisation: each section (b0 + b1 s + b2 s²) / (a0 + a1 s + a2 s²) is written with the monic
//! denominator s² + α1 s + ω0² in controllable form and its two states scaled by ω0² and ω0
//! (z1 = ω0² ∫∫u, z2 = ω0 ∫u through the poles), so that each state has the magnitude of the
//! section's input near ω0 (gain Q at ω0) and one nominal value (1 m/s²) suits all of them.

use super::weighting::AnalogSection;
use super::Weighting;
use nalgebra::{DMatrix, DVector};

/// A weighting as the linear system z' = A z + B a, a_w = C z + D a.
#[derive(Clone, Debug, PartialEq)]
pub struct AnalogWeighting {
    /// State matrix (n × n).
    pub a: DMatrix<f64>,
    /// Input column (n).
    pub b: DVector<f64>,
    /// Output row (n).
    pub c: DVector<f64>,
    /// Direct feedthrough.
    pub d: f64,
}

impl AnalogWeighting {
    /// The cascade of `w`'s Annex A sections.
    pub fn new(w: Weighting) -> Self {
        let sections = w.sections();
        let n = 2 * sections.len();
        let mut a = DMatrix::zeros(n, n);
        let mut b = DVector::zeros(n);
        // The current section's input as cy · z + dy · a (the previous section's output).
        let mut cy = DVector::zeros(n);
        let mut dy = 1.0;
        for (k, s) in sections.iter().enumerate() {
            let (i1, i2) = (2 * k, 2 * k + 1);
            let Realised { a2, b2, c, d } = realise(s);
            // z_k' = A_k z_k + B_k u, u = cy · z + dy a.
            for (r, row) in [i1, i2].into_iter().enumerate() {
                a[(row, i1)] += a2[r][0];
                a[(row, i2)] += a2[r][1];
                for j in 0..n {
                    a[(row, j)] += b2[r] * cy[j];
                }
                b[row] += b2[r] * dy;
            }
            // y_k = C_k z_k + D_k u.
            let mut next = cy.clone() * d;
            next[i1] += c[0];
            next[i2] += c[1];
            cy = next;
            dy *= d;
        }
        Self { a, b, c: cy, d: dy }
    }

    /// Number of states.
    pub fn order(&self) -> usize {
        self.b.len()
    }

    /// z' for state `z` and input `u` (m/s²), written into `dz`.
    pub fn derivative(&self, z: &[f64], u: f64, dz: &mut [f64]) {
        let n = self.order();
        for (i, d) in dz.iter_mut().enumerate().take(n) {
            let mut s = self.b[i] * u;
            for (j, zj) in z.iter().enumerate().take(n) {
                s += self.a[(i, j)] * zj;
            }
            *d = s;
        }
    }

    /// The weighted output C z + D u.
    pub fn output(&self, z: &[f64], u: f64) -> f64 {
        self.d * u + z.iter().zip(self.c.iter()).map(|(z, c)| z * c).sum::<f64>()
    }

    /// Complex response C (jω − A)⁻¹ B + D at `f_hz` (checks the realisation against Annex A).
    pub fn response(&self, f_hz: f64) -> nalgebra::Complex<f64> {
        use nalgebra::Complex;
        let n = self.order();
        let jw = Complex::new(0.0, 2.0 * std::f64::consts::PI * f_hz);
        let m = DMatrix::from_fn(n, n, |i, j| {
            let d = if i == j { jw } else { Complex::new(0.0, 0.0) };
            d - Complex::new(self.a[(i, j)], 0.0)
        });
        let rhs = DVector::from_fn(n, |i, _| Complex::new(self.b[i], 0.0));
        let x = m
            .lu()
            .solve(&rhs)
            .expect("the weighting's poles are off the jω axis");
        x.iter()
            .zip(self.c.iter())
            .map(|(x, c)| x * *c)
            .sum::<Complex<f64>>()
            + Complex::new(self.d, 0.0)
    }
}

struct Realised {
    a2: [[f64; 2]; 2],
    b2: [f64; 2],
    c: [f64; 2],
    d: f64,
}

/// One section in the scaled controllable form of the module docs.
fn realise(s: &AnalogSection) -> Realised {
    let [b0, b1, b2] = s.b.map(|x| x / s.a[2]);
    let [a0, a1, _] = s.a.map(|x| x / s.a[2]);
    let w0 = a0.sqrt();
    // Unscaled: x1' = x2, x2' = −a0 x1 − a1 x2 + u, y = (b0 − b2 a0) x1 + (b1 − b2 a1) x2 + b2 u.
    // Scaled: z1 = w0² x1, z2 = w0 x2.
    Realised {
        a2: [[0.0, w0], [-w0, -a1]],
        b2: [0.0, w0],
        c: [(b0 - b2 * a0) / (w0 * w0), (b1 - b2 * a1) / w0],
        d: b2,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The state space reproduces ISO 2631-1 Annex A's H(jω) (the sections' product) to round-off.
    #[test]
    fn matches_annex_a() {
        for w in [Weighting::Wk, Weighting::Wd] {
            let ss = AnalogWeighting::new(w);
            for f in [0.1, 0.5, 1.0, 2.37, 4.0, 8.0, 12.5, 31.5, 80.0, 200.0] {
                let (a, b) = (ss.response(f), w.analog_response(f));
                assert!(
                    (a - b).norm() <= 1e-9 * b.norm(),
                    "{w:?} at {f} Hz: {a} vs {b}"
                );
            }
        }
    }
}
