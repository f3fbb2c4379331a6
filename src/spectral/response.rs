//! The stationary response: the PSD of each output and its integrals.
//!
//! For an output with transfer row h = [h_FR, h_FL, h_RR, h_RL] (per metre of road under each
//! wheel) the two tracks' inputs are combined with the rear delay first, h_R = h_FR + h_RR e^{−iωτ},
//! h_L = h_FL + h_RL e^{−iωτ}; with track PSD G and cross-spectrum a G
//! ([`super::WheelInput`]) the output's one-sided PSD is
//!
//! S(f) = G(f) (|h_R|² + |h_L|² + 2 a Re(h_R conj(h_L))),
//!
//! its mean square ∫ S df, its ISO 2631-1 weighted mean square ∫ |W(f)|² S df with W the
//! Annex A response of the output's weighting ([`crate::comfort::Weighting::analog_response`],
//! band limits included), ∫ (|W|² S)² df for the spread of finite drives ([`super::spread`]) and
//! the second moment ∫ f² |W|² S df for the Gaussian peak estimates ([`super::daily`]).
//! The integrals run over the road's band in ln f, adaptively ([`super::quadrature`]), from a
//! partition that has a point at each damped mode, three intervals per decade, and intervals no
//! wider than |v| / L, one period of the wheelbase's ripple in f; the bisection does the rest.
//! Each evaluation solves the receptance once for all outputs.

use super::output::Output;
use super::quadrature::{self, Quadrature};
use super::road_input::WheelInput;
use super::SpectralError;
use crate::comfort::MeterAxis;
use crate::model::frf::receptance;
use crate::model::{damped_modes, Matrices, VehicleParams};
use crate::road::RoadSpec;
use nalgebra::Complex;
use std::f64::consts::PI;

/// Default relative tolerance of the integrals: the error estimate (a bound, see
/// [`super::quadrature`]) is kept at or below it.
pub const DEFAULT_TOLERANCE: f64 = 1e-5;
/// Accepted tolerances: [`MIN_TOLERANCE`, `MAX_TOLERANCE`].
pub const MIN_TOLERANCE: f64 = 1e-12;
/// Loosest accepted tolerance.
pub const MAX_TOLERANCE: f64 = 1e-2;
/// Interval budget of one evaluation (at least four per starting interval).
pub(super) const MAX_INTERVALS: usize = 4000;
/// Smallest damping ratio of a mode inside the band: below it the response peak is too narrow
/// for the interval budget (and at 0 unbounded).
pub const MIN_DAMPING_RATIO: f64 = 1e-4;
/// Integrals per output: ∫ S, ∫ S², ∫ |W|² S, ∫ (|W|² S)², ∫ f² |W|² S.
pub(super) const COMPONENTS: usize = 5;
/// Relative tolerance of the second moment m2 (the last component), looser than the others':
/// the peak estimates take it through sqrt(ln(sqrt(m2 / m0) T)), so 1e-3 in m2 moves the crest
/// factor by about 1e-5 of itself ([`super::daily`]), and a tighter m2 would double the
/// evaluations (its f² weight favours the wheelbase's notches at high f).
pub const SECOND_MOMENT_TOLERANCE: f64 = 1e-3;
/// Intervals per decade of the starting partition.
const PER_DECADE: f64 = 3.0;

/// A drive at constant speed on an ISO 8608 road.
#[derive(Clone, Debug, PartialEq)]
pub struct Drive {
    /// The car (paper Table 1 by default).
    pub vehicle: VehicleParams,
    /// The road's spectrum (its seed plays no part).
    pub road: RoadSpec,
    /// Speed (m/s), nonzero; negative drives backwards.
    pub speed_m_s: f64,
}

/// The weighted part of a seat output's response.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Weighted {
    /// Weighting and axis factor (ISO 2631-1 Table 1, 7.2.3).
    pub axis: MeterAxis,
    /// Weighted mean square ∫ |W|² S df, axis factor not applied.
    pub mean_square: f64,
    /// Weighted r.m.s. aw = sqrt(mean square), axis factor not applied.
    pub rms: f64,
    /// ∫ (|W|² S)² df, for the variance of a finite drive's mean square.
    pub psd_square_integral: f64,
    /// Second spectral moment m2 = ∫ f² |W|² S df (Hz² unit²), for the zero up-crossing rate
    /// sqrt(m2 / m0) ([`super::daily`]); to [`SECOND_MOMENT_TOLERANCE`] at the loosest, and not
    /// in the response's `relative_error`.
    pub second_moment: f64,
}

/// The stationary response of one output.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Response {
    /// Which output.
    pub output: Output,
    /// Mean square ∫ S df (unit²).
    pub mean_square: f64,
    /// r.m.s. (unit).
    pub rms: f64,
    /// ∫ S² df, for the variance of a finite drive's mean square.
    pub psd_square_integral: f64,
    /// The ISO 2631-1 weighted values of a seat output.
    pub weighted: Option<Weighted>,
    /// Largest relative error estimate of this output's integrals.
    pub relative_error: f64,
}

/// The stationary responses of a drive.
#[derive(Clone, Debug, PartialEq)]
pub struct Stationary {
    /// The drive.
    pub drive: Drive,
    /// The band integrated (Hz).
    pub band_hz: (f64, f64),
    /// One per output asked for, in order.
    pub responses: Vec<Response>,
    /// Largest relative error estimate of all integrals.
    pub relative_error: f64,
    /// Frequencies evaluated.
    pub evaluations: usize,
    /// Intervals of the final partition.
    pub intervals: usize,
}

impl Stationary {
    /// The response of `output`, if it was asked for.
    pub fn get(&self, output: Output) -> Option<&Response> {
        self.responses.iter().find(|r| r.output == output)
    }
}

/// Everything fixed for one drive.
pub(super) struct Evaluator {
    vehicle: VehicleParams,
    mats: Matrices,
    pub(super) input: WheelInput,
    outputs: Vec<Output>,
}

impl Evaluator {
    /// The components at `f_hz`: per output its PSD S, S², |W|² S, (|W|² S)² and f² |W|² S (the
    /// last three 0 without a weighting).
    pub(super) fn densities(&self, f_hz: f64, out: &mut [f64]) {
        let g = self.input.psd(f_hz);
        let a = self.input.cross_ratio(f_hz);
        let w = 2.0 * PI * f_hz;
        let r = receptance(&self.mats, f_hz);
        let delay = Complex::from_polar(1.0, -w * self.input.rear_delay_s());
        for (o, c) in self.outputs.iter().zip(out.chunks_exact_mut(COMPONENTS)) {
            let h = o.row(&self.vehicle, &r, w);
            let (right, left) = (h[0] + h[2] * delay, h[1] + h[3] * delay);
            let s = g * (right.norm_sqr() + left.norm_sqr() + 2.0 * a * (right * left.conj()).re);
            c[0] = s;
            c[1] = s * s;
            let sw = o
                .axis()
                .and_then(|x| x.weighting)
                .map_or(0.0, |wt| wt.analog_response(f_hz).norm_sqr() * s);
            c[2] = sw;
            c[3] = sw * sw;
            c[4] = f_hz * f_hz * sw;
        }
    }

    /// The starting partition in ln f.
    pub(super) fn partition(&self) -> Result<Vec<f64>, SpectralError> {
        let (f1, f2) = self.input.band_hz();
        let mut f = vec![f1, f2];
        let modes = damped_modes(&self.mats);
        if modes.is_empty() {
            return Err(SpectralError::Modes);
        }
        for m in &modes {
            let fd = m.damped_frequency_hz;
            if fd > f1 && fd < f2 && m.damping_ratio < MIN_DAMPING_RATIO {
                return Err(SpectralError::Undamped {
                    frequency_hz: fd,
                    damping_ratio: m.damping_ratio,
                });
            }
            f.push(fd);
        }
        let decades = (f2 / f1).log10();
        let n = (decades * PER_DECADE).ceil().max(1.0) as usize;
        f.extend((1..n).map(|i| f1 * (f2 / f1).powf(i as f64 / n as f64)));
        f.retain(|x| *x >= f1 && *x <= f2);
        f.sort_by(f64::total_cmp);
        f.dedup();
        // No interval wider than one ripple of the wheelbase, |v| / L.
        let ripple = 1.0 / self.input.rear_delay_s().abs();
        let mut out = vec![f[0]];
        for w in f.windows(2) {
            let k = ((w[1] - w[0]) / ripple).ceil().max(1.0) as usize;
            out.extend((1..=k).map(|i| w[0] + (w[1] - w[0]) * i as f64 / k as f64));
        }
        Ok(out.into_iter().map(f64::ln).collect())
    }
}

/// Slowest |speed| (m/s): the road's band and the wheelbase's ripple scale with it, and below
/// about 1e-300 m/s they underflow to 0 (an endless partition); 1 cm/s keeps both far from it.
pub const MIN_SPEED: f64 = 0.01;

/// Checks the drive; the error names the first bad input, its value and its range.
pub(super) fn check(drive: &Drive, outputs: &[Output], rel_tol: f64) -> Result<(), SpectralError> {
    drive.vehicle.validate().map_err(SpectralError::Vehicle)?;
    if !drive.vehicle.elements.is_linear() {
        // A response function exists for the linear car only (docs/domain.md section 6).
        return Err(SpectralError::Output(format!(
            "the stationary method holds for the linear car only, and the elements of the {} are \
             nonlinear: drive it in the time domain (exposure --method time-domain runs Newmark \
             with the elements)",
            drive.vehicle.elements.nonlinear_sites()
        )));
    }
    drive.road.validate().map_err(SpectralError::Road)?;
    let v = drive.speed_m_s;
    if !(v.is_finite() && v.abs() >= MIN_SPEED && v.abs() <= crate::sim::MAX_SPEED) {
        return Err(SpectralError::Speed(v));
    }
    if !(MIN_TOLERANCE..=MAX_TOLERANCE).contains(&rel_tol) {
        return Err(SpectralError::Tolerance(rel_tol));
    }
    if outputs.is_empty() {
        return Err(SpectralError::Output("no output asked for".into()));
    }
    if let Some(why) = outputs.iter().find_map(|o| o.check()) {
        return Err(SpectralError::Output(why));
    }
    Ok(())
}

pub(super) fn evaluator(drive: &Drive, outputs: &[Output]) -> Evaluator {
    Evaluator {
        vehicle: drive.vehicle,
        mats: Matrices::assemble(&drive.vehicle),
        input: WheelInput::new(
            drive.road.clone(),
            drive.speed_m_s,
            drive.vehicle.wheelbase(),
        ),
        outputs: outputs.to_vec(),
    }
}

/// The stationary response of `outputs` on `drive`, each integral to the relative tolerance
/// `rel_tol` ([`DEFAULT_TOLERANCE`] is the usual choice).
pub fn stationary(
    drive: &Drive,
    outputs: &[Output],
    rel_tol: f64,
) -> Result<Stationary, SpectralError> {
    check(drive, outputs, rel_tol)?;
    let ev = evaluator(drive, outputs);
    let breaks = ev.partition()?;
    let n = COMPONENTS * outputs.len();
    // A long wheelbase on a wide band starts with many ripple intervals: room to refine them all.
    let budget = MAX_INTERVALS.max(4 * breaks.len());
    // Each output's m2 to at most SECOND_MOMENT_TOLERANCE, the rest to rel_tol.
    let tolerances: Vec<f64> = (0..n)
        .map(|i| {
            if i % COMPONENTS == COMPONENTS - 1 {
                rel_tol.max(SECOND_MOMENT_TOLERANCE)
            } else {
                rel_tol
            }
        })
        .collect();
    let q = quadrature::integrate_to(&breaks, &tolerances, budget, |x, out| {
        let f = x.exp();
        ev.densities(f, out);
        out.iter_mut().for_each(|v| *v *= f);
    })
    .map_err(|u| {
        let output = outputs[u.component / COMPONENTS].name();
        if !u.partial.values[u.component].is_finite() || !u.partial.errors[u.component].is_finite()
        {
            return SpectralError::Output(format!(
                "{output}: the response density is not finite in the band {:.3e}..{:.3e} Hz (a \
                 vehicle or road value far out of any physical range)",
                breaks[0].exp(),
                breaks[breaks.len() - 1].exp()
            ));
        }
        SpectralError::Unconverged {
            output,
            relative_error: u.partial.relative_error(),
            tolerance: rel_tol,
            intervals: u.partial.intervals,
        }
    })?;
    Ok(collect(drive, &ev, outputs, &q))
}

fn collect(drive: &Drive, ev: &Evaluator, outputs: &[Output], q: &Quadrature) -> Stationary {
    let rel = |i: usize| {
        if q.errors[i] == 0.0 {
            0.0
        } else {
            q.errors[i] / q.values[i].abs()
        }
    };
    let responses = outputs
        .iter()
        .enumerate()
        .map(|(i, &output)| {
            let c = COMPONENTS * i;
            let ms = q.values[c];
            let weighted = output.axis().map(|axis| Weighted {
                axis,
                mean_square: q.values[c + 2],
                rms: q.values[c + 2].max(0.0).sqrt(),
                psd_square_integral: q.values[c + 3],
                second_moment: q.values[c + 4],
            });
            Response {
                output,
                mean_square: ms,
                rms: ms.max(0.0).sqrt(),
                psd_square_integral: q.values[c + 1],
                weighted,
                // m2 has its own, looser tolerance: the figure is that of the other integrals.
                relative_error: (c..c + COMPONENTS - 1).map(rel).fold(0.0, f64::max),
            }
        })
        .collect::<Vec<Response>>();
    let relative_error = responses
        .iter()
        .map(|r| r.relative_error)
        .fold(0.0, f64::max);
    Stationary {
        drive: drive.clone(),
        band_hz: ev.input.band_hz(),
        responses,
        relative_error,
        evaluations: q.evaluations,
        intervals: q.intervals,
    }
}

/// The one-sided PSD of `output` at `f_hz` and its ISO 2631-1 weighted PSD (0 for an output
/// without a weighting), in unit²/Hz; 0 outside the road's band.
pub fn psd(drive: &Drive, output: Output, f_hz: f64) -> Result<(f64, f64), SpectralError> {
    psd_curve(drive, output, &[f_hz]).map(|v| v[0])
}

/// [`psd`] at each of `freqs_hz` (each finite and > 0), the car's matrices and modes built once.
pub fn psd_curve(
    drive: &Drive,
    output: Output,
    freqs_hz: &[f64],
) -> Result<Vec<(f64, f64)>, SpectralError> {
    check(drive, &[output], DEFAULT_TOLERANCE)?;
    if let Some(f) = freqs_hz.iter().find(|f| !(f.is_finite() && **f > 0.0)) {
        return Err(SpectralError::Frequency(*f));
    }
    let ev = evaluator(drive, &[output]);
    // The same refusal of an undamped mode as the integral's.
    ev.partition()?;
    let mut out = [0.0; COMPONENTS];
    Ok(freqs_hz
        .iter()
        .map(|&f| {
            ev.densities(f, &mut out);
            (out[0], out[2])
        })
        .collect())
}
