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
use super::SpectralError;
use crate::comfort::exposure::{self, DailyExposure, Period};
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

/// The periods of one axis for the day `periods_s`.
fn periods(
    s: &Stationary,
    output: Output,
    periods_s: &[f64],
) -> Result<Vec<Period>, SpectralError> {
    let w = s
        .get(output)
        .and_then(|r| r.weighted)
        .ok_or_else(|| SpectralError::Output(format!("{} was not computed", output.name())))?;
    let k = w.axis.factor;
    Ok(periods_s
        .iter()
        .enumerate()
        .map(|(i, &t)| Period {
            name: format!("period {}", i + 1),
            aw: k * w.rms,
            vdv: k * gaussian_vdv(w.rms, t),
            measured_s: t,
            exposure_s: t,
        })
        .collect())
}

/// The day made of `periods_s` (each > 0 s, one day in all at most) of the stationary drive `s`,
/// which must hold the seat's z, x and y ([`Output::SEAT`]).
pub fn day(s: &Stationary, periods_s: &[f64]) -> Result<SpectralDay, SpectralError> {
    let total: f64 = periods_s.iter().sum();
    if periods_s.is_empty()
        || periods_s.iter().any(|t| !(t.is_finite() && *t > 0.0))
        || total > super::spread::MAX_DURATION_S
    {
        return Err(SpectralError::Periods(periods_s.to_vec()));
    }
    let z = periods(s, Output::SeatZ, periods_s)?;
    let axes = AxisDay {
        x: periods(s, Output::SeatX, periods_s)?,
        y: periods(s, Output::SeatY, periods_s)?,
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
