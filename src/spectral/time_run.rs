//! A time-domain drive of the same car, road and speed as a stationary one, sampled at every
//! internal step, for Welch's estimate ([`super::welch`]) beside the stationary PSD.

use super::output::Output;
use crate::sim::{RoadSource, SimConfig, Simulator};
use crate::solver::SolverKind;

/// Time dropped before recording (s): the start from rest decays with the slowest mode (about
/// 1 Hz, damping ratio above 0.2 for Table 1: e^(−2π·0.2·5) < 2e-3 in amplitude after 5 s).
pub const SETTLE_S: f64 = 5.0;

/// The seat's outputs ([`Output::SEAT`] order) sampled every step h.
#[derive(Clone, Debug, PartialEq)]
pub struct SeatSignals {
    /// 1 / h (Hz).
    pub sample_rate_hz: f64,
    /// One signal per output of [`Output::SEAT`], in that order.
    pub signals: Vec<(Output, Vec<f64>)>,
}

impl SeatSignals {
    /// The samples of `output`, if recorded.
    pub fn get(&self, output: Output) -> Option<&[f64]> {
        self.signals
            .iter()
            .find(|(o, _)| *o == output)
            .map(|(_, v)| v.as_slice())
    }
}

/// The seat's accelerations over `duration_s` after [`SETTLE_S`] of the drive `cfg` (built-in
/// road, its seed) at `speed_m_s`, by the state-space solver (exact for the linear model) at the
/// configuration's step.
pub fn seat_signals(
    cfg: &SimConfig,
    speed_m_s: f64,
    duration_s: f64,
) -> Result<SeatSignals, String> {
    if !matches!(cfg.road, RoadSource::Builtin(_)) {
        return Err("the time-domain comparison needs the built-in ISO 8608 road".into());
    }
    let mut sim = Simulator::new(SimConfig {
        solver: SolverKind::StateSpace,
        ..cfg.clone()
    })
    .map_err(|e| e.to_string())?;
    sim.set_speed(speed_m_s).map_err(|e| e.to_string())?;
    sim.advance(SETTLE_S).map_err(|e| e.to_string())?;
    let h = cfg.step;
    let n = (duration_s / h).round() as usize;
    let mut signals: Vec<(Output, Vec<f64>)> = Output::SEAT
        .iter()
        .map(|&o| (o, Vec::with_capacity(n)))
        .collect();
    for i in 1..=n {
        sim.advance(SETTLE_S + i as f64 * h)
            .map_err(|e| e.to_string())?;
        let o = sim.outputs();
        for (out, v) in signals.iter_mut() {
            v.push(match out {
                Output::SeatZ => o.seat_a,
                Output::SeatX => o.seat_ax,
                Output::SeatY => o.seat_ay,
                Output::Roll => o.roll_acc,
                _ => o.pitch_acc,
            });
        }
    }
    Ok(SeatSignals {
        sample_rate_hz: 1.0 / h,
        signals,
    })
}
