//! What one finite drive measures: the spread of aw over road realisations.
//!
//! A drive of duration T measures the mean square ms_T = (1/T) ∫_0^T a_w² dt of one realisation.
//! For a stationary Gaussian a_w with one-sided PSD S_w and T much longer than its correlation
//! time (1 / B_e below), E[ms_T] = ∫ S_w df = σ² and
//!
//! Var(ms_T) = (1/T) ∫_0^∞ S_w(f)² df
//!
//! (J. S. Bendat, A. G. Piersol, *Random Data*, 4th ed., Wiley 2010, section 8.2.2; the same as
//! (2/T) ∫ P² df over both signs of f with the two-sided PSD P = S_w / 2). Written with the
//! statistical bandwidth B_e = (∫ S_w df)² / ∫ S_w² df it is σ⁴ / (B_e T), Bendat and Piersol's
//! normalised error 1 / sqrt(B_e T). The distribution of ms_T is taken as the scaled chi-square
//! with the same two moments, σ² χ²_ν / ν with ν = 2 B_e T degrees of freedom, and its quantiles
//! by the Wilson-Hilferty cube-root normal approximation (E. B. Wilson, M. M. Hilferty, PNAS 17,
//! 684-688, 1931): (ms_T / σ²)^(1/3) is normal with mean 1 − c and variance c, c = 2 / (9 ν).
//! aw = sqrt(ms_T) follows.
//!
//! The large-T formula is refused below B_e T = [`MIN_BANDWIDTH_TIME`].

use super::response::{Response, Weighted};
use super::SpectralError;

/// Smallest accepted B_e T (20 degrees of freedom): the large-T variance holds there to a few
/// per cent of itself, and the cube-root normal law is accurate for ν ≥ 20.
pub const MIN_BANDWIDTH_TIME: f64 = 10.0;
/// Longest drive accepted (s): one day, the longest daily exposure.
pub const MAX_DURATION_S: f64 = 86_400.0;

/// The distribution of aw measured over one drive of a given duration.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Spread {
    /// Drive duration T (s).
    pub duration_s: f64,
    /// Expected mean square σ² (unit²), the stationary value.
    pub mean_square: f64,
    /// Standard deviation of ms_T (unit²), sqrt(∫ S_w² df / T).
    pub mean_square_std: f64,
    /// Statistical bandwidth B_e = (∫ S_w df)² / ∫ S_w² df (Hz).
    pub bandwidth_hz: f64,
    /// Degrees of freedom ν = 2 B_e T.
    pub dof: f64,
    /// Axis factor k applied to every aw below.
    pub factor: f64,
}

impl Spread {
    /// The spread of a drive of `duration_s` seconds for the weighted output `w` (factor applied).
    pub fn of(w: &Weighted, duration_s: f64) -> Result<Self, SpectralError> {
        Self::new(
            w.mean_square,
            w.psd_square_integral,
            w.axis.factor,
            duration_s,
        )
    }

    /// The spread of the unweighted r.m.s. of `r` over a drive of `duration_s` seconds.
    pub fn unweighted(r: &Response, duration_s: f64) -> Result<Self, SpectralError> {
        Self::new(r.mean_square, r.psd_square_integral, 1.0, duration_s)
    }

    /// From σ² = ∫ S df and ∫ S² df of a process, its factor k and the duration.
    fn new(ms: f64, psd_square: f64, factor: f64, duration_s: f64) -> Result<Self, SpectralError> {
        if !(duration_s.is_finite() && duration_s > 0.0 && duration_s <= MAX_DURATION_S) {
            return Err(SpectralError::Duration {
                value: duration_s,
                min: 0.0,
            });
        }
        if !(ms > 0.0 && psd_square > 0.0) {
            return Err(SpectralError::NoVibration);
        }
        let bandwidth = ms * ms / psd_square;
        if bandwidth * duration_s < MIN_BANDWIDTH_TIME {
            return Err(SpectralError::Duration {
                value: duration_s,
                min: MIN_BANDWIDTH_TIME / bandwidth,
            });
        }
        Ok(Spread {
            duration_s,
            mean_square: ms,
            mean_square_std: (psd_square / duration_s).sqrt(),
            bandwidth_hz: bandwidth,
            dof: 2.0 * bandwidth * duration_s,
            factor,
        })
    }

    /// k sqrt(σ²): the stationary aw, factor applied.
    pub fn expected_aw(&self) -> f64 {
        self.factor * self.mean_square.sqrt()
    }

    /// Standard deviation of the measured aw (factor applied), to first order
    /// k σ_ms / (2 σ).
    pub fn aw_std(&self) -> f64 {
        self.factor * self.mean_square_std / (2.0 * self.mean_square.sqrt())
    }

    /// The aw (factor applied) that a fraction `p` of drives stays at or below (0 < p < 1).
    pub fn aw_quantile(&self, p: f64) -> f64 {
        self.factor * rms_quantile(self.mean_square, self.dof, p)
    }

    /// Probability that one drive measures aw (factor applied) above `level`.
    pub fn exceedance(&self, level: f64) -> f64 {
        rms_exceedance(self.mean_square, self.dof, level / self.factor)
    }
}

/// The r.m.s. sqrt(ms) that a fraction `p` (0 < p < 1) of realisations stays at or below, when
/// the mean square ms is σ² χ²_ν / ν with mean `mean_square` = σ² and `dof` = ν (Wilson-Hilferty).
pub fn rms_quantile(mean_square: f64, dof: f64, p: f64) -> f64 {
    let c = 2.0 / (9.0 * dof);
    let cube = (1.0 - c + normal_quantile(p) * c.sqrt()).max(0.0);
    (mean_square * cube.powi(3)).sqrt()
}

/// Probability that the r.m.s. of [`rms_quantile`]'s law exceeds `level`.
pub fn rms_exceedance(mean_square: f64, dof: f64, level: f64) -> f64 {
    if level <= 0.0 {
        return 1.0;
    }
    let ratio = level * level / mean_square;
    let c = 2.0 / (9.0 * dof);
    1.0 - normal_cdf((ratio.cbrt() - (1.0 - c)) / c.sqrt())
}

/// Standard normal distribution function Φ(x) = erfc(−x / √2) / 2.
pub fn normal_cdf(x: f64) -> f64 {
    0.5 * erfc(-x / std::f64::consts::SQRT_2)
}

/// erfc by the Chebyshev fit of W. H. Press et al., *Numerical Recipes*, 2nd ed., section 6.2
/// (`erfcc`): relative error below 1.2e-7 everywhere.
fn erfc(x: f64) -> f64 {
    let z = x.abs();
    let t = 1.0 / (1.0 + 0.5 * z);
    let poly = -z * z - 1.265_512_23
        + t * (1.000_023_68
            + t * (0.374_091_96
                + t * (0.096_784_18
                    + t * (-0.186_288_06
                        + t * (0.278_868_07
                            + t * (-1.135_203_98
                                + t * (1.488_515_87 + t * (-0.822_152_23 + t * 0.170_872_77))))))));
    let r = t * poly.exp();
    if x >= 0.0 {
        r
    } else {
        2.0 - r
    }
}

/// Standard normal quantile Φ⁻¹(p), 0 < p < 1, by P. J. Acklam's rational approximation
/// (relative error below 1.15e-9), ±∞ at the ends.
pub fn normal_quantile(p: f64) -> f64 {
    const A: [f64; 6] = [
        -3.969_683_028_665_376e1,
        2.209_460_984_245_205e2,
        -2.759_285_104_469_687e2,
        1.383_577_518_672_69e2,
        -3.066_479_806_614_716e1,
        2.506_628_277_459_239,
    ];
    const B: [f64; 5] = [
        -5.447_609_879_822_406e1,
        1.615_858_368_580_409e2,
        -1.556_989_798_598_866e2,
        6.680_131_188_771_972e1,
        -1.328_068_155_288_572e1,
    ];
    const C: [f64; 6] = [
        -7.784_894_002_430_293e-3,
        -3.223_964_580_411_365e-1,
        -2.400_758_277_161_838,
        -2.549_732_539_343_734,
        4.374_664_141_464_968,
        2.938_163_982_698_783,
    ];
    const D: [f64; 4] = [
        7.784_695_709_041_462e-3,
        3.224_671_290_700_398e-1,
        2.445_134_137_142_996,
        3.754_408_661_907_416,
    ];
    if p <= 0.0 {
        return f64::NEG_INFINITY;
    }
    if p >= 1.0 {
        return f64::INFINITY;
    }
    let low = 0.024_25;
    let tail = |q: f64| {
        (((((C[0] * q + C[1]) * q + C[2]) * q + C[3]) * q + C[4]) * q + C[5])
            / ((((D[0] * q + D[1]) * q + D[2]) * q + D[3]) * q + 1.0)
    };
    if p < low {
        tail((-2.0 * p.ln()).sqrt())
    } else if p > 1.0 - low {
        -tail((-2.0 * (1.0 - p).ln()).sqrt())
    } else {
        let q = p - 0.5;
        let r = q * q;
        (((((A[0] * r + A[1]) * r + A[2]) * r + A[3]) * r + A[4]) * r + A[5]) * q
            / (((((B[0] * r + B[1]) * r + B[2]) * r + B[3]) * r + B[4]) * r + 1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::comfort::MeterAxis;

    #[test]
    fn normal_tables() {
        // Abramowitz and Stegun Table 26.1: Φ(1.96) = 0.9750021, Φ(1) = 0.8413447.
        assert!((normal_cdf(1.96) - 0.975_002_1).abs() < 2e-7);
        assert!((normal_cdf(-1.0) - (1.0 - 0.841_344_7)).abs() < 2e-7);
        assert!((normal_quantile(0.975) - 1.959_964).abs() < 1e-6);
        assert!((normal_quantile(0.01) + 2.326_348).abs() < 1e-6);
        for p in [0.001, 0.2, 0.5, 0.95] {
            assert!((normal_cdf(normal_quantile(p)) - p).abs() < 3e-7, "{p}");
        }
    }

    fn white(ms: f64, bandwidth: f64) -> Weighted {
        // Band-limited white noise: S = ms / B over B, ∫ S² = ms² / B.
        Weighted {
            axis: MeterAxis::SEAT_Z,
            mean_square: ms,
            rms: ms.sqrt(),
            psd_square_integral: ms * ms / bandwidth,
            second_moment: ms * bandwidth * bandwidth / 3.0,
        }
    }

    #[test]
    fn white_noise_has_the_textbook_error_and_quantiles_that_invert() {
        let s = Spread::of(&white(4.0, 10.0), 600.0).unwrap();
        // Bendat and Piersol: ε[ms] = 1 / sqrt(B T).
        assert!((s.mean_square_std / 4.0 - 1.0 / 6000f64.sqrt()).abs() < 1e-12);
        assert_eq!(s.dof, 12_000.0);
        for p in [0.05, 0.5, 0.95] {
            let a = s.aw_quantile(p);
            assert!((s.exceedance(a) - (1.0 - p)).abs() < 1e-6, "{p}");
        }
        // Many degrees of freedom: aw is nearly normal with the first-order spread.
        let z95 = (s.aw_quantile(0.95) - s.expected_aw()) / s.aw_std();
        assert!((z95 - 1.645).abs() < 0.01, "{z95}");
    }

    #[test]
    fn a_drive_too_short_for_the_formula_is_refused() {
        let e = Spread::of(&white(1.0, 2.0), 4.0).unwrap_err();
        assert!(e.to_string().contains("duration = 4"), "{e}");
        assert!(e.to_string().contains(">= 5 s"), "{e}");
    }
}
