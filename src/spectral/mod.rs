//! The stationary (spectral) method: the expected response of the linear car to an ISO 8608 road
//! without a time-domain run (docs/domain.md section 4b).
//!
//! The model is linear and the road a stationary Gaussian process with a known two-track
//! spectrum, so the PSD of any output is H^H S_road H ([`response`]), its mean square an integral
//! over frequency, the ISO 2631-1 aw the integral of the weighted PSD, the day's A(8), aren and
//! VDVR follow by the library's exposure rules ([`daily`]), and the spread of what one finite
//! drive measures follows from the integral of the squared PSD ([`spread`]). Assumptions: linear
//! (no tire lift-off, no end stops), stationary Gaussian road, constant speed.

pub mod bands;
pub mod daily;
pub mod octave;
mod output;
pub mod quadrature;
pub mod response;
mod road_input;
mod seat_day;
pub mod spread;
pub mod time_run;
pub mod welch;

pub use output::Output;
pub use response::{
    psd, psd_curve, stationary, Drive, Response, Stationary, Weighted, DEFAULT_TOLERANCE, MIN_SPEED,
};
pub use road_input::WheelInput;
pub use seat_day::{seat_day, SeatDay};
pub use spread::Spread;

use crate::model::ParamError;
use crate::road::RoadError;

/// An input the stationary method refuses, or an integral it could not finish.
#[derive(Clone, Debug, PartialEq)]
pub enum SpectralError {
    /// A vehicle parameter out of its range.
    Vehicle(ParamError),
    /// A road spectrum value out of its range.
    Road(RoadError),
    /// The speed (m/s).
    Speed(f64),
    /// The relative tolerance.
    Tolerance(f64),
    /// A frequency for a PSD value (Hz).
    Frequency(f64),
    /// An output that cannot be computed, with the reason.
    Output(String),
    /// A drive duration (s) outside (min, one day].
    Duration {
        /// The duration given.
        value: f64,
        /// The shortest accepted (0: any positive duration).
        min: f64,
    },
    /// Exposure periods (s) that do not make a day.
    Periods(Vec<f64>),
    /// The modes could not be computed (no converged eigenvalues).
    Modes,
    /// A mode in the band with (almost) no damping: the response there is unbounded.
    Undamped {
        /// Damped natural frequency (Hz).
        frequency_hz: f64,
        /// Its damping ratio.
        damping_ratio: f64,
    },
    /// No vibration at all (a spread of nothing).
    NoVibration,
    /// The tolerance was not reached within the interval budget.
    Unconverged {
        /// The output furthest from the tolerance.
        output: String,
        /// Its relative error estimate when the budget ran out.
        relative_error: f64,
        /// The tolerance asked for.
        tolerance: f64,
        /// Intervals used.
        intervals: usize,
    },
}

impl std::fmt::Display for SpectralError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        use crate::num::Num;
        match self {
            SpectralError::Vehicle(e) => write!(f, "{e}"),
            SpectralError::Road(e) => write!(f, "{e}"),
            SpectralError::Speed(v) => write!(
                f,
                "speed = {} is invalid: |speed| must be in [{lo}, {m}] m/s (the stationary \
                 method needs a moving car; negative drives backwards)",
                Num(*v),
                lo = response::MIN_SPEED,
                m = crate::sim::MAX_SPEED
            ),
            SpectralError::Tolerance(t) => write!(
                f,
                "tolerance = {} is invalid: must be in [{:e}, {:e}] (relative)",
                Num(*t),
                response::MIN_TOLERANCE,
                response::MAX_TOLERANCE
            ),
            SpectralError::Frequency(x) => write!(
                f,
                "frequency = {} is invalid: must be finite and > 0 Hz",
                Num(*x)
            ),
            SpectralError::Output(why) => write!(f, "{why}"),
            SpectralError::Duration { value, min } if *min > 0.0 => write!(
                f,
                "duration = {} s is invalid: the spread's large-T formula needs \
                 >= {} s here (bandwidth x duration >= {}), at most {} s",
                Num(*value),
                Num((min * 1000.0).ceil() / 1000.0),
                spread::MIN_BANDWIDTH_TIME,
                spread::MAX_DURATION_S
            ),
            SpectralError::Duration { value, .. } => write!(
                f,
                "duration = {} s is invalid: must be finite, > 0 and <= {} s",
                Num(*value),
                spread::MAX_DURATION_S
            ),
            SpectralError::Periods(p) => write!(
                f,
                "exposure periods {p:?} s are invalid: at least one, each finite and > 0, at \
                 most {} s in all",
                spread::MAX_DURATION_S
            ),
            SpectralError::Modes => write!(
                f,
                "the vehicle's modes did not converge: no stationary response for these parameters"
            ),
            SpectralError::Undamped {
                frequency_hz,
                damping_ratio,
            } => write!(
                f,
                "the mode at {frequency_hz:.4} Hz has damping ratio {damping_ratio:.3e}, below \
                 {:e}: inside the road's band its response is (nearly) unbounded; give the \
                 suspension, seat or tires damping",
                response::MIN_DAMPING_RATIO
            ),
            SpectralError::NoVibration => write!(f, "no vibration: the weighted mean square is 0"),
            SpectralError::Unconverged {
                output,
                relative_error,
                tolerance,
                intervals,
            } => write!(
                f,
                "the integral of {output} did not reach the relative tolerance {tolerance:e} \
                 ({relative_error:e} after {intervals} intervals)"
            ),
        }
    }
}

impl std::error::Error for SpectralError {}
