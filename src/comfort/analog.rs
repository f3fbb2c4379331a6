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
//!
//! # The digital filter's state as this realisation's state ([`from_digital`])
//!
//! The bilinear transform s = c (1 − z⁻¹)/(1 + z⁻¹) of a section is exactly the trapezoidal rule
//! with step T = 2 / c applied to any state-space realisation of it: from
//! z_{n+1} = z_n + (T/2) (f_n + f_{n+1}), f = A z + B u, the z-transform gives (z − 1) Z =
//! (T/2) (z + 1) (A Z + B U), i.e. Z = (sI − A)⁻¹ B U with s = (2/T)(z − 1)/(z + 1). With
//! prewarping each section has its own c = ω_p / tan(ω_p / 2 f_s), so its own T. Hence the
//! two-value state of each digital section (transposed direct form II) corresponds one to one to
//! the state z_n of this module's realisation integrated by the trapezoidal rule: with h = T/2,
//! M = I − hA, P = I + hA and F = M⁻¹P, the standard-form state w_{n+1} = F z_n + M⁻¹ h B u_n is
//! the section's state after sample n through the similarity s = [C; C (F − tr F · I)] w (its
//! next output without input is C w, the one after C F w, and a1 = −tr F), and
//! z_n = P⁻¹ (M w_{n+1} − h B u_n). The section input u_n follows from its output, which is
//! linear in it (y = C z + D u), backwards from the filter's last output. The states so found
//! are those of the analogue filter at the last sample instant to the accuracy of the trapezoidal
//! rule at the meter rate (the test below measures it against the exact analogue response).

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

/// This realisation's state z at the last sample of a digital filter, its derivative
/// ż = A z + B u there, and the filter input u of that sample ([`from_digital`]).
#[derive(Clone, Debug, PartialEq)]
pub struct DigitalState {
    /// The states, in [`AnalogWeighting`]'s order (two per section).
    pub z: Vec<f64>,
    /// Their time derivatives.
    pub dz: Vec<f64>,
    /// The input of the last sample (m/s²).
    pub input: f64,
}

type M2 = [[f64; 2]; 2];

fn mul(a: &M2, b: &M2) -> M2 {
    std::array::from_fn(|i| std::array::from_fn(|j| a[i][0] * b[0][j] + a[i][1] * b[1][j]))
}

fn apply(a: &M2, x: [f64; 2]) -> [f64; 2] {
    [
        a[0][0] * x[0] + a[0][1] * x[1],
        a[1][0] * x[0] + a[1][1] * x[1],
    ]
}

fn inverse(a: &M2) -> M2 {
    let det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    [
        [a[1][1] / det, -a[0][1] / det],
        [-a[1][0] / det, a[0][0] / det],
    ]
}

/// The analogue state the digital `filter` stands for after its last sample, whose output was
/// `output` (see the [module docs](self)); no state is kept, so a caller pays only when it reads.
pub fn from_digital(filter: &crate::comfort::WeightingFilter, output: f64) -> DigitalState {
    let fs = filter.sample_rate_hz();
    let sections = filter.weighting().sections();
    let states: Vec<[f64; 2]> = filter.section_states().collect();
    let n = 2 * sections.len();
    let (mut z, mut dz) = (vec![0.0; n], vec![0.0; n]);
    let mut y = output;
    for (k, (sec, s)) in sections.iter().zip(&states).enumerate().rev() {
        let r = realise(sec);
        let wp = 2.0 * std::f64::consts::PI * sec.warp_hz;
        let h = (wp / (2.0 * fs)).tan() / wp;
        let m = [
            [1.0 - h * r.a2[0][0], -h * r.a2[0][1]],
            [-h * r.a2[1][0], 1.0 - h * r.a2[1][1]],
        ];
        let p = [
            [1.0 + h * r.a2[0][0], h * r.a2[0][1]],
            [h * r.a2[1][0], 1.0 + h * r.a2[1][1]],
        ];
        // G = F − I = M⁻¹ 2hA, formed directly: F itself is I + O(h) and the similarity
        // [C; C (F − tr F · I)] would be nearly singular in that form. With [1 0; 1 1]
        // [C; C G] = [C; C F] and s1 + tr F · s0 = (C F) w: w = [C; C G]⁻¹ (s0, s1 + s0 + tr G s0).
        let a2h = [
            [2.0 * h * r.a2[0][0], 2.0 * h * r.a2[0][1]],
            [2.0 * h * r.a2[1][0], 2.0 * h * r.a2[1][1]],
        ];
        let g = mul(&inverse(&m), &a2h);
        let tr = g[0][0] + g[1][1];
        let c = r.c;
        let cg = [
            c[0] * g[0][0] + c[1] * g[1][0],
            c[0] * g[0][1] + c[1] * g[1][1],
        ];
        let w = apply(&inverse(&[c, cg]), [s[0], s[1] + s[0] + tr * s[0]]);
        let pinv = inverse(&p);
        // z = P⁻¹ (M w − h B u) = zw + zu u; y = C z + D u.
        let zw = apply(&pinv, apply(&m, w));
        let zu = apply(&pinv, [-h * r.b2[0], -h * r.b2[1]]);
        let gain = r.d + c[0] * zu[0] + c[1] * zu[1];
        let u = (y - c[0] * zw[0] - c[1] * zw[1]) / gain;
        let zk = [zw[0] + zu[0] * u, zw[1] + zu[1] * u];
        let dzk = apply(&r.a2, zk);
        z[2 * k] = zk[0];
        z[2 * k + 1] = zk[1];
        dz[2 * k] = dzk[0] + r.b2[0] * u;
        dz[2 * k + 1] = dzk[1] + r.b2[1] * u;
        y = u;
    }
    DigitalState { z, dz, input: y }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::comfort::WeightingFilter;

    /// A test signal: three sines (2, 5.3 and 31 Hz) and a step.
    fn signal(t: f64) -> f64 {
        use std::f64::consts::TAU;
        (TAU * 2.0 * t).sin()
            + 0.5 * (TAU * 5.3 * t).cos()
            + 0.2 * (TAU * 31.0 * t).sin()
            + if t > 0.3 { 0.7 } else { 0.0 }
    }

    /// The states found from the digital filter reproduce its input and output to round-off and
    /// follow the trapezoidal rule section by section (each with its own prewarped step).
    #[test]
    fn digital_state_is_the_trapezoidal_analogue_state() {
        for fs in [500.0, 1000.0, 5000.0] {
            let mut f = WeightingFilter::new(Weighting::Wk, fs).unwrap();
            let ss = AnalogWeighting::new(Weighting::Wk);
            let sections = Weighting::Wk.sections();
            let mut prev: Option<DigitalState> = None;
            for i in 0..(fs as usize) {
                let x = signal(i as f64 / fs);
                let y = f.process(x);
                let d = from_digital(&f, y);
                assert!(
                    (d.input - x).abs() <= 1e-9 * (1.0 + x.abs()),
                    "{fs} Hz: {} vs {x}",
                    d.input
                );
                let out = ss.output(&d.z, d.input);
                assert!(
                    (out - y).abs() <= 1e-9 * (1.0 + y.abs()),
                    "{fs} Hz: a_w {out} vs {y}"
                );
                let mut dz = vec![0.0; ss.order()];
                ss.derivative(&d.z, d.input, &mut dz);
                for (a, b) in dz.iter().zip(&d.dz) {
                    assert!(
                        (a - b).abs() <= 1e-9 * (1.0 + a.abs()),
                        "{fs} Hz: dz {a} vs {b}"
                    );
                }
                if let Some(p) = prev {
                    for (k, sec) in sections.iter().enumerate() {
                        let wp = 2.0 * std::f64::consts::PI * sec.warp_hz;
                        let h = (wp / (2.0 * fs)).tan() / wp;
                        for j in [2 * k, 2 * k + 1] {
                            let lhs = d.z[j] - p.z[j];
                            let rhs = h * (p.dz[j] + d.dz[j]);
                            let scale = 1e-9 * (1.0 + d.z[j].abs() + p.z[j].abs());
                            assert!(
                                (lhs - rhs).abs() <= scale,
                                "{fs} Hz, state {j}: {lhs} vs {rhs}"
                            );
                        }
                    }
                }
                prev = Some(d);
            }
        }
    }

    /// Against the exact analogue steady state of a sine (the states of the Model Exchange
    /// filter), the states found from the 1 kHz filter differ by the prewarped trapezoidal
    /// rule's error, relative to the largest state: measured 0.093 % at 1 Hz, 0.41 % at 5 Hz,
    /// 2.3 % at 20 Hz, 2.0 % at 50 Hz (mostly the 100 Hz band limit's states, whose prewarping
    /// at 100 Hz compresses low frequencies by 3.3 %; the output a_w keeps the filter's own gain
    /// error, `comfort::filter`).
    #[test]
    fn digital_state_is_close_to_the_analogue_state() {
        use nalgebra::{Complex, DMatrix, DVector};
        let ss = AnalogWeighting::new(Weighting::Wk);
        let n = ss.order();
        for (f_hz, tol) in [(1.0, 1.2e-3), (5.0, 5e-3), (20.0, 2.5e-2), (50.0, 2.5e-2)] {
            let fs = 1000.0;
            let mut f = WeightingFilter::new(Weighting::Wk, fs).unwrap();
            let w = 2.0 * std::f64::consts::PI * f_hz;
            let steps = (20.0 * fs) as usize;
            let mut y = 0.0;
            for i in 0..=steps {
                y = f.process((w * i as f64 / fs).sin());
            }
            let t = steps as f64 / fs;
            let d = from_digital(&f, y);
            // z(t) = Im[(jw − A)⁻¹ B e^{jwt}] for the input sin(wt).
            let m = DMatrix::from_fn(n, n, |i, j| {
                let jw = if i == j {
                    Complex::new(0.0, w)
                } else {
                    Complex::new(0.0, 0.0)
                };
                jw - Complex::new(ss.a[(i, j)], 0.0)
            });
            let b = DVector::from_fn(n, |i, _| Complex::new(ss.b[i], 0.0));
            let x = m.lu().solve(&b).unwrap() * Complex::from_polar(1.0, w * t);
            let exact: Vec<f64> = x.iter().map(|c| c.im).collect();
            let scale = exact.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            let err = exact
                .iter()
                .zip(&d.z)
                .fold(0.0f64, |a, (e, z)| a.max((e - z).abs()));
            assert!(err <= tol * scale, "{f_hz} Hz: error {err} of {scale}");
        }
    }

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
