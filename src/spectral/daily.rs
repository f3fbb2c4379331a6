//! The working day from the stationary values, by the library's own exposure rules
//! ([`crate::comfort::exposure`], [`crate::comfort::three_axis`]).
//!
//! Each exposure period of T_i seconds is one period of the stationary drive: arep = k aw, and
//! its VDV is the Gaussian **estimate** VDV⁴ = ∫ a_w⁴ dt = E[a_w⁴] T_i = 3 σ⁴ T_i (the fourth
//! moment of a zero-mean Gaussian is 3 σ⁴), taken as measured over the period itself so that the
//! extrapolation of ISO 2631-1 6.3.2 leaves it unchanged. A real drive is not exactly Gaussian
//! (the tires, the seat's end stops): the VDV values are labelled estimates.
//!
//! The crest factor and the MTVV are Gaussian estimates too: the crest factor from the weighted
//! PSD's moments m0 and m2 by Rice's crossing rate and Davenport's largest peak
//! ([`gaussian_crest_factor`]), the MTVV from the distribution of the 1-s running mean square
//! ([`gaussian_mtvv`]).

use super::output::Output;
use super::response::{Drive, Stationary, Weighted};
use super::spread::Spread;
use super::SpectralError;
use crate::comfort::exposure::{self, DailyExposure, Period, EIGHT_HOURS_S};
use crate::comfort::three_axis::{self, AxisDay, ThreeAxisDaily};
use std::f64::consts::PI;

/// The Gaussian VDV estimate (3 σ⁴ T)^(1/4) of a weighted r.m.s. σ over `duration_s`.
pub fn gaussian_vdv(sigma: f64, duration_s: f64) -> f64 {
    3f64.powf(0.25) * sigma * duration_s.powf(0.25)
}

/// The day on the z axis alone (as the paper) and on three axes.
#[derive(Clone, Debug, PartialEq)]
pub struct SpectralDay {
    /// z only: EU A(8) and VDV, NHO-09 aren and VDVR, with verdicts (VDVs are estimates).
    pub z: DailyExposure,
    /// x, y, z by the Directive's highest axis and NHO-09's resultant (VDVs are estimates).
    pub three_axis: ThreeAxisDaily,
}

/// One exposure period of a day whose periods may be different drives: its name, the
/// stationary values of its drive (the seat's z, x and y, [`Output::SEAT`]) and its exposure
/// time T_i (s).
#[derive(Clone, Copy, Debug)]
pub struct StationaryPeriod<'a> {
    /// Named in the day's periods.
    pub name: &'a str,
    /// The drive's stationary values.
    pub stationary: &'a Stationary,
    /// Exposure time T_i (s).
    pub exposure_s: f64,
}

/// One axis's exposure period of `p`.
fn period(p: &StationaryPeriod, output: Output) -> Result<Period, SpectralError> {
    let w = p
        .stationary
        .get(output)
        .and_then(|r| r.weighted)
        .ok_or_else(|| SpectralError::Output(format!("{} was not computed", output.name())))?;
    let (k, t) = (w.axis.factor, p.exposure_s);
    Ok(Period {
        name: p.name.to_string(),
        aw: k * w.rms,
        vdv: k * gaussian_vdv(w.rms, t),
        measured_s: t,
        exposure_s: t,
    })
}

/// The day made of `periods_s` (each > 0 s, one day in all at most) of the stationary drive `s`,
/// which must hold the seat's z, x and y ([`Output::SEAT`]).
pub fn day(s: &Stationary, periods_s: &[f64]) -> Result<SpectralDay, SpectralError> {
    let names: Vec<String> = (1..=periods_s.len())
        .map(|i| format!("period {i}"))
        .collect();
    let periods: Vec<StationaryPeriod> = names
        .iter()
        .zip(periods_s)
        .map(|(name, &t)| StationaryPeriod {
            name,
            stationary: s,
            exposure_s: t,
        })
        .collect();
    day_of(&periods)
}

/// The day of `periods`, each from its own stationary drive (each T_i > 0 s, one day in all at
/// most), by the partial-exposure rules of [`exposure::assess`] and [`three_axis::assess`].
pub fn day_of(periods: &[StationaryPeriod]) -> Result<SpectralDay, SpectralError> {
    let times: Vec<f64> = periods.iter().map(|p| p.exposure_s).collect();
    let total: f64 = times.iter().sum();
    if times.is_empty()
        || times.iter().any(|t| !(t.is_finite() && *t > 0.0))
        || total > super::spread::MAX_DURATION_S
    {
        return Err(SpectralError::Periods(times));
    }
    let axis = |o: Output| -> Result<Vec<Period>, SpectralError> {
        periods.iter().map(|p| period(p, o)).collect()
    };
    let z = axis(Output::SeatZ)?;
    let axes = AxisDay {
        x: axis(Output::SeatX)?,
        y: axis(Output::SeatY)?,
        z: z.clone(),
    };
    Ok(SpectralDay {
        z: exposure::assess(&z),
        three_axis: three_axis::assess(&axes),
    })
}

/// Euler's constant γ of Davenport's expected largest peak.
const EULER_GAMMA: f64 = 0.577_215_664_901_532_9;
/// Integration time τ of the running r.m.s. whose maximum is the MTVV (s), ISO 2631-1 6.3.1.
pub const MTVV_TAU_S: f64 = crate::comfort::RUNNING_RMS_TAU_S;

/// Davenport's expected largest of `n` peaks of a Gaussian process in standard deviations,
/// sqrt(2 ln n) + γ / sqrt(2 ln n) (A. G. Davenport, "Note on the distribution of the largest
/// value of a random function with application to gust loading", Proc. ICE 28, 187-196, 1964);
/// `None` for n <= e, where the asymptotic formula means nothing.
pub fn davenport_peak_factor(n: f64) -> Option<f64> {
    (n.is_finite() && n > std::f64::consts::E).then(|| {
        let s = (2.0 * n.ln()).sqrt();
        s + EULER_GAMMA / s
    })
}

/// Rice's zero up-crossing rate ν0 = sqrt(m2 / m0) (Hz) of the weighted signal `w`.
pub fn zero_upcrossing_rate_hz(w: &Weighted) -> f64 {
    (w.second_moment / w.mean_square).sqrt()
}

/// The Gaussian **estimate** of the crest factor max |a_w| / a_w over `duration_s`: Davenport's
/// peak factor for the 2 ν0 T crossings of ±u (the largest |a_w| is the largest excursion of
/// either sign); `None` when 2 ν0 T <= e.
pub fn gaussian_crest_factor(w: &Weighted, duration_s: f64) -> Option<f64> {
    davenport_peak_factor(2.0 * zero_upcrossing_rate_hz(w) * duration_s)
}

/// The Gaussian MTVV estimate of one weighted output and what it rests on.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct MtvvEstimate {
    /// The estimate (unit, axis factor not applied).
    pub mtvv: f64,
    /// Standard deviation of the 1-s running mean square over its mean, exact for the window.
    pub running_ms_relative_std: f64,
    /// Degrees of freedom 2 σ⁴ / Var(y) of its scaled chi-square.
    pub dof: f64,
    /// Independent windows T / τ taken for the maximum.
    pub windows: f64,
}

/// The Gaussian **estimate** of the MTVV of `output` over `duration_s` (ISO 2631-1 6.3.1: the
/// largest linear running r.m.s. over τ = 1 s), docs/domain.md section 4b:
///
/// the running mean square y = (1/τ) ∫ a_w² dt of a Gaussian a_w with autocorrelation R has mean
/// σ² and Var(y) = (4/τ) ∫_0^τ (1 − r/τ) R(r)² dr (exact for the window; Bendat and Piersol's
/// (1/τ) ∫ S_w² df is its limit for long τ); y is taken as the scaled chi-square σ² χ²_ν / ν
/// with those two moments (ν = 2 σ⁴ / Var y), its maximum over the drive as that of
/// N = T / τ independent windows, Davenport's deviate z_N = sqrt(2 ln N) + γ / sqrt(2 ln N) in
/// the Wilson-Hilferty cube-root normal law of y, and MTVV = sqrt(y_max). R comes from the
/// weighted PSD on a grid of 0.005 Hz (at most [`MAX_GRID`] points) by R(r) = ∫ S_w cos 2πfr df.
pub fn gaussian_mtvv(
    drive: &Drive,
    output: Output,
    duration_s: f64,
) -> Result<Option<MtvvEstimate>, SpectralError> {
    if !(duration_s.is_finite() && duration_s > 0.0 && duration_s <= super::spread::MAX_DURATION_S)
    {
        return Err(SpectralError::Duration {
            value: duration_s,
            min: 0.0,
        });
    }
    let windows = duration_s / MTVV_TAU_S;
    let Some(z) = davenport_peak_factor(windows) else {
        return Ok(None);
    };
    let input = super::road_input::WheelInput::new(
        drive.road.clone(),
        drive.speed_m_s,
        drive.vehicle.wheelbase(),
    );
    let (f1, f2) = input.band_hz();
    let n = (((f2 - f1) / GRID_HZ).ceil() as usize).clamp(2, MAX_GRID);
    let df = (f2 - f1) / n as f64;
    let freqs: Vec<f64> = (0..=n).map(|i| f1 + i as f64 * df).collect();
    let sw: Vec<f64> = super::psd_curve(drive, output, &freqs)?
        .into_iter()
        .map(|p| p.1)
        .collect();
    // Trapezoid weights in f.
    let weight = |i: usize| if i == 0 || i == n { 0.5 * df } else { df };
    let r_of = |r: f64| -> f64 {
        sw.iter()
            .enumerate()
            .map(|(i, s)| weight(i) * s * (2.0 * PI * freqs[i] * r).cos())
            .sum()
    };
    let ms = r_of(0.0);
    if ms.is_nan() || ms <= 0.0 {
        return Err(SpectralError::NoVibration);
    }
    // Simpson over r in [0, τ].
    let m = LAG_STEPS;
    let h = MTVV_TAU_S / m as f64;
    let var: f64 = (0..=m)
        .map(|k| {
            let r = k as f64 * h;
            let c = if k == 0 || k == m {
                1.0
            } else if k % 2 == 1 {
                4.0
            } else {
                2.0
            };
            c * (1.0 - r / MTVV_TAU_S) * r_of(r).powi(2)
        })
        .sum::<f64>()
        * h
        / 3.0
        * 4.0
        / MTVV_TAU_S;
    let dof = 2.0 * ms * ms / var;
    let c = 2.0 / (9.0 * dof);
    let y_max = ms * (1.0 - c + z * c.sqrt()).max(0.0).powi(3);
    Ok(Some(MtvvEstimate {
        mtvv: y_max.sqrt(),
        running_ms_relative_std: var.sqrt() / ms,
        dof,
        windows,
    }))
}

/// Frequency spacing of the PSD grid of [`gaussian_mtvv`] (Hz): well below the 1 Hz over which
/// R(r) for r <= τ changes, and the half-power width of a mode with damping 0.1 at 1 Hz.
const GRID_HZ: f64 = 0.005;
/// Most grid points (a band to 1000 Hz at 100 m/s would need more; the spacing then grows).
pub const MAX_GRID: usize = 200_000;
/// Simpson intervals over the lags [0, τ].
const LAG_STEPS: usize = 200;

/// The spread over road realisations of the day's z-only A(8), which is also NHO-09's aren
/// (kz = 1), when each period i is measured by one drive of its own and stands for T_i:
///
/// A(8)² = Σ w_i ms_i with w_i = k_i² T_i / 8 h (Directive 2002/44/EC Annex A),
///
/// ms_i the mean square period i's drive measures ([`Spread`]). Different periods drive
/// independent roads, so the mean and the variance add: M = Σ w_i σ_i², V = Σ w_i² Var(ms_i).
/// A(8)² is taken as the scaled chi-square with these two moments, ν = 2 M² / V degrees of
/// freedom (F. E. Satterthwaite, Biometrics Bulletin 2, 110-114, 1946), whose quantiles follow
/// as for one drive ([`super::spread::rms_quantile`]). One period gives back ν = 2 B_e T.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DaySpread {
    /// Expected A(8)² = M (m²/s⁴).
    pub mean_square: f64,
    /// Standard deviation of A(8)², sqrt(V) (m²/s⁴).
    pub mean_square_std: f64,
    /// Degrees of freedom 2 M² / V.
    pub dof: f64,
}

/// The probabilities that one realisation of the day exceeds the regulations' z-only values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Exceedances {
    /// P(A(8) > EU action value 0.5 m/s²).
    pub eu_a8_action: f64,
    /// P(A(8) > EU limit value 1.15 m/s²).
    pub eu_a8_limit: f64,
    /// P(aren > NHO-09 action value 0.5 m/s²).
    pub nho09_aren_action: f64,
    /// P(aren > NHO-09 limit value 1.1 m/s²).
    pub nho09_aren_limit: f64,
}

impl DaySpread {
    /// From each period's spread (of the drive that measures it) and its exposure time T_i (s).
    pub fn of(periods: &[(Spread, f64)]) -> Self {
        let (mut m, mut v) = (0.0, 0.0);
        for (sp, t) in periods {
            let w = sp.factor * sp.factor * t / EIGHT_HOURS_S;
            m += w * sp.mean_square;
            v += (w * sp.mean_square_std).powi(2);
        }
        DaySpread {
            mean_square: m,
            mean_square_std: v.sqrt(),
            dof: 2.0 * m * m / v,
        }
    }

    /// The expected day's value sqrt(M) (m/s²).
    pub fn expected(&self) -> f64 {
        self.mean_square.sqrt()
    }

    /// The A(8) that a fraction `p` (0 < p < 1) of days stays at or below (m/s²).
    pub fn quantile(&self, p: f64) -> f64 {
        super::spread::rms_quantile(self.mean_square, self.dof, p)
    }

    /// Probability that one day's A(8) exceeds `level` (m/s²).
    pub fn exceedance(&self, level: f64) -> f64 {
        super::spread::rms_exceedance(self.mean_square, self.dof, level)
    }

    /// The probabilities of exceeding the action and limit values.
    pub fn exceedances(&self) -> Exceedances {
        Exceedances {
            eu_a8_action: self.exceedance(exposure::EU_A8.action),
            eu_a8_limit: self.exceedance(exposure::EU_A8.limit),
            nho09_aren_action: self.exceedance(exposure::NHO09_AREN.action),
            nho09_aren_limit: self.exceedance(exposure::NHO09_AREN.limit),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::comfort::MeterAxis;

    fn spread(ms: f64, bandwidth: f64, t: f64) -> Spread {
        Spread::of(
            &super::super::Weighted {
                axis: MeterAxis::SEAT_Z,
                mean_square: ms,
                rms: ms.sqrt(),
                psd_square_integral: ms * ms / bandwidth,
                // The spread does not use the second moment.
                second_moment: f64::NAN,
            },
            t,
        )
        .unwrap()
    }

    #[test]
    fn one_period_is_the_drive_scaled_to_eight_hours() {
        let sp = spread(1.0, 5.0, 60.0);
        let d = DaySpread::of(&[(sp, 4.0 * 3600.0)]);
        assert!((d.dof - sp.dof).abs() < 1e-9 * sp.dof);
        assert!((d.expected() - 0.5f64.sqrt()).abs() < 1e-15);
        // A(8) = aw sqrt(T / 8 h): the day's quantile is the drive's scaled.
        let q = sp.aw_quantile(0.95) * 0.5f64.sqrt();
        assert!((d.quantile(0.95) - q).abs() < 1e-12);
    }

    #[test]
    fn two_periods_add_means_and_variances() {
        // By hand: w = T / 8 h = 0.25 and 0.5; σ² = 4, 1; Var(ms) = σ⁴ / (B T) = 16 / 600, 1 / 300.
        let d = DaySpread::of(&[
            (spread(4.0, 10.0, 60.0), 7200.0),
            (spread(1.0, 5.0, 60.0), 14_400.0),
        ]);
        let m = 0.25 * 4.0 + 0.5 * 1.0;
        let v: f64 = 0.0625 * 16.0 / 600.0 + 0.25 / 300.0;
        assert!((d.mean_square - m).abs() < 1e-15);
        assert!((d.mean_square_std - v.sqrt()).abs() < 1e-15);
        assert!((d.dof - 2.0 * m * m / v).abs() < 1e-9);
    }
}
