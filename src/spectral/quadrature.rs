//! Globally adaptive Gauss-Kronrod (7, 15) quadrature of a vector of integrands.
//!
//! Each interval is integrated with the 15-point Kronrod rule and the embedded 7-point Gauss rule
//! (the QUADPACK pair QK15; nodes and weights from R. Piessens et al., *QUADPACK*, Springer 1983).
//! |K15 − G7| is the error estimate of an interval: it bounds the error of the 7-point rule, so
//! for the 15-point result, whose error is of much higher order on a smooth interval, it is a
//! conservative bound. The interval with the largest estimate relative to its component's
//! running total is bisected until every component's summed estimate is within the relative
//! tolerance of its total.

/// Positive Kronrod nodes on [-1, 1], the last the centre; the odd ones (1, 3, 5, 7) are the
/// 7-point Gauss nodes.
const XGK: [f64; 8] = [
    0.991_455_371_120_812_6,
    0.949_107_912_342_758_5,
    0.864_864_423_359_769_1,
    0.741_531_185_599_394_4,
    0.586_087_235_467_691_1,
    0.405_845_151_377_397_2,
    0.207_784_955_007_898_5,
    0.0,
];
/// Kronrod weights of `XGK`.
const WGK: [f64; 8] = [
    0.022_935_322_010_529_22,
    0.063_092_092_629_978_55,
    0.104_790_010_322_250_2,
    0.140_653_259_715_525_9,
    0.169_004_726_639_267_9,
    0.190_350_578_064_785_4,
    0.204_432_940_075_298_9,
    0.209_482_141_084_727_8,
];
/// Gauss weights of the nodes XGK[1], XGK[3], XGK[5], XGK[7].
const WG: [f64; 4] = [
    0.129_484_966_168_869_7,
    0.279_705_391_489_276_7,
    0.381_830_050_505_118_9,
    0.417_959_183_673_469_4,
];

/// Integrals and their error estimates.
#[derive(Clone, Debug, PartialEq)]
pub struct Quadrature {
    /// One integral per component.
    pub values: Vec<f64>,
    /// Summed |K15 − G7| per component (absolute).
    pub errors: Vec<f64>,
    /// Integrand evaluations.
    pub evaluations: usize,
    /// Intervals of the final partition.
    pub intervals: usize,
}

impl Quadrature {
    /// Largest error estimate relative to its integral (0 for components that are exactly 0).
    pub fn relative_error(&self) -> f64 {
        self.values
            .iter()
            .zip(&self.errors)
            .map(|(v, e)| if *e == 0.0 { 0.0 } else { e / v.abs() })
            .fold(0.0, f64::max)
    }
}

/// The tolerance was not reached within the interval budget.
#[derive(Clone, Debug, PartialEq)]
pub struct Unconverged {
    /// The partial result.
    pub partial: Quadrature,
    /// The component furthest from the tolerance.
    pub component: usize,
}

struct Interval {
    a: f64,
    b: f64,
    k: Vec<f64>,
    e: Vec<f64>,
}

/// One QK15 step on [a, b]; `f(x, out)` writes the `n` components at x into `out`.
fn qk15(
    a: f64,
    b: f64,
    n: usize,
    f: &mut impl FnMut(f64, &mut [f64]),
    buf: &mut [f64],
) -> Interval {
    let (c, h) = (0.5 * (a + b), 0.5 * (b - a));
    let mut k = vec![0.0; n];
    let mut g = vec![0.0; n];
    for (j, (&x, &w)) in XGK.iter().zip(&WGK).enumerate() {
        let gauss = (j % 2 == 1).then(|| WG[j / 2]);
        let points: &[f64] = if x == 0.0 { &[0.0] } else { &[-x, x] };
        for &t in points {
            f(c + h * t, buf);
            for i in 0..n {
                k[i] += w * buf[i];
                if let Some(wg) = gauss {
                    g[i] += wg * buf[i];
                }
            }
        }
    }
    let e = k.iter().zip(&g).map(|(k, g)| (h * (k - g)).abs()).collect();
    k.iter_mut().for_each(|v| *v *= h);
    Interval { a, b, k, e }
}

/// Integrates the `n` components of `f` over the partition `breaks` (ascending, at least two
/// points), bisecting until each component's error estimate is at most `rel_tol` times its
/// integral or `max_intervals` is reached (then `Err` with the partial result).
pub fn integrate(
    breaks: &[f64],
    n: usize,
    rel_tol: f64,
    max_intervals: usize,
    f: impl FnMut(f64, &mut [f64]),
) -> Result<Quadrature, Unconverged> {
    integrate_to(breaks, &vec![rel_tol; n], max_intervals, f)
}

/// [`integrate`] with a relative tolerance per component (`rel_tols[i]` for component i).
pub fn integrate_to(
    breaks: &[f64],
    rel_tols: &[f64],
    max_intervals: usize,
    mut f: impl FnMut(f64, &mut [f64]),
) -> Result<Quadrature, Unconverged> {
    let n = rel_tols.len();
    let mut buf = vec![0.0; n];
    let mut parts: Vec<Interval> = breaks
        .windows(2)
        .filter(|w| w[1] > w[0])
        .map(|w| qk15(w[0], w[1], n, &mut f, &mut buf))
        .collect();
    let mut evaluations = 15 * parts.len();
    loop {
        let mut values = vec![0.0; n];
        let mut errors = vec![0.0; n];
        for p in &parts {
            for i in 0..n {
                values[i] += p.k[i];
                errors[i] += p.e[i];
            }
        }
        // Per component, the error allowed; the worst ratio decides.
        let allowed: Vec<f64> = values
            .iter()
            .zip(rel_tols)
            .map(|(v, t)| t * v.abs())
            .collect();
        let ratio = |e: &[f64]| {
            e.iter()
                .zip(&allowed)
                .map(|(e, a)| if *e == 0.0 { 0.0 } else { e / a })
                .fold(0.0, f64::max)
        };
        let worst = (0..n)
            .max_by(|&i, &j| {
                let r = |i: usize| {
                    if errors[i] == 0.0 {
                        0.0
                    } else {
                        errors[i] / allowed[i]
                    }
                };
                r(i).total_cmp(&r(j))
            })
            .unwrap_or(0);
        // A non-finite density never converges (and `f64::max` would pass it as 0): stop here.
        let bad = (0..n).find(|&i| !(values[i].is_finite() && errors[i].is_finite()));
        let done = bad.is_none() && ratio(&errors) <= 1.0;
        let result = Quadrature {
            values,
            errors,
            evaluations,
            intervals: parts.len(),
        };
        if done {
            return Ok(result);
        }
        if bad.is_some() || parts.len() >= max_intervals {
            return Err(Unconverged {
                partial: result,
                component: bad.unwrap_or(worst),
            });
        }
        let at = (0..parts.len())
            .max_by(|&i, &j| ratio(&parts[i].e).total_cmp(&ratio(&parts[j].e)))
            .expect("at least one interval");
        let p = parts.swap_remove(at);
        let mid = 0.5 * (p.a + p.b);
        parts.push(qk15(p.a, mid, n, &mut f, &mut buf));
        parts.push(qk15(mid, p.b, n, &mut f, &mut buf));
        evaluations += 30;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rules_are_exact_for_their_polynomial_degrees() {
        // K15 integrates degree 22 exactly, G7 degree 13: on x^22 over [0, 1] only G7 errs.
        let one = integrate(&[0.0, 1.0], 2, 1.0, 1, |x, out| {
            out[0] = x.powi(13);
            out[1] = x.powi(22);
        });
        let q = one.unwrap_or_else(|u| u.partial);
        assert!((q.values[0] - 1.0 / 14.0).abs() < 1e-15);
        assert!((q.values[1] - 1.0 / 23.0).abs() < 1e-15);
        assert!(q.errors[0] < 1e-15, "{:?}", q.errors);
        assert!(q.errors[1] > 1e-6, "{:?}", q.errors);
        let weights: f64 = WGK[7] + 2.0 * WGK[..7].iter().sum::<f64>();
        let gauss: f64 = WG[3] + 2.0 * WG[..3].iter().sum::<f64>();
        assert!((weights - 2.0).abs() < 1e-15 && (gauss - 2.0).abs() < 1e-15);
    }

    #[test]
    fn a_sharp_resonance_is_found_and_its_error_bound_holds() {
        // A Lorentzian of half-width 1e-3 at 0.3: integral over [0, 1] in closed form.
        let (x0, g) = (0.3f64, 1e-3f64);
        let exact = ((1.0 - x0) / g).atan() / g + (x0 / g).atan() / g;
        let q = integrate(&[0.0, 1.0], 1, 1e-8, 500, |x, out| {
            out[0] = 1.0 / ((x - x0).powi(2) + g * g);
        })
        .unwrap();
        let err = (q.values[0] - exact).abs();
        assert!(err <= q.errors[0], "{err} > estimate {}", q.errors[0]);
        assert!(q.errors[0] <= 1e-8 * exact);
    }

    #[test]
    fn a_budget_too_small_is_reported() {
        let r = integrate(&[0.0, 1.0], 1, 1e-12, 3, |x, out| {
            out[0] = 1.0 / ((x - 0.5).powi(2) + 1e-8);
        });
        let u = r.unwrap_err();
        assert_eq!(u.partial.intervals, 3);
        assert_eq!(u.component, 0);
    }
}
