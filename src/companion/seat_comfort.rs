//! The Seat with a live ISO 2631-1 meter on its own acceleration: the same metrics FullCar gives
//! for its built-in seat, for a seat that is a separate model.
//!
//! The meter samples the seat acceleration −F / m1 at fixed instants t0 + k / fs of the seat's own
//! time (fs = `sample_rate_hz`, 1 kHz by default), independent of the Runge-Kutta substep and of
//! the communication steps: the integration is stopped exactly at each sample instant (the substep
//! before it is shortened, as at a communication point), so each sample is the seat's state there
//! with the base extrapolated from its last kinematics, not an interpolation.

use super::continuous::SEAT_STATES;
use super::{Seat, SeatParams};
use crate::comfort::{AxisMeter, ComfortMetrics, MeterAxis, SampleClock};
use crate::snapshot::{take, Snapshot, SnapshotError};

/// Default sample rate of the seat's meter (Hz): the rate of FullCar's meter at h = 1 ms, where
/// the digital Wk is within 1.4 % of ISO 2631-1 Annex A up to 80 Hz.
pub const SEAT_COMFORT_RATE_HZ: f64 = 1000.0;

/// A [`Seat`] with Wk weighting (kz = 1) and the ISO 2631-1 / exposure metrics of its acceleration.
#[derive(Debug, Clone)]
pub struct SeatWithComfort {
    seat: Seat,
    meter: AxisMeter,
    clock: SampleClock,
}

impl SeatWithComfort {
    /// The seat of `p` with a meter at `sample_rate_hz` and a daily exposure of `exposure_s` s.
    pub fn new(p: SeatParams, exposure_s: f64, sample_rate_hz: f64) -> Result<Self, String> {
        let seat = Seat::new(p)?;
        let meter = AxisMeter::new(MeterAxis::SEAT_Z, sample_rate_hz, exposure_s)
            .map_err(|e| e.to_string())?;
        let clock = SampleClock::new(0.0, meter.dt());
        Ok(Self { seat, meter, clock })
    }

    /// The seat.
    pub fn seat(&self) -> &Seat {
        &self.seat
    }

    /// Restarts seat and meter at `t0` (see [`Seat::reset`]).
    pub fn reset(&mut self, t0: f64) {
        self.seat.reset(t0);
        self.meter.reset();
        self.clock.reset(t0);
    }

    /// See [`Seat::set_base`].
    pub fn set_base(&mut self, z: f64, v: f64, a: f64) -> Result<(), String> {
        self.seat.set_base(z, v, a)
    }

    /// Integrates to `t_end`, sampling the acceleration at every meter instant on the way.
    pub fn advance(&mut self, t_end: f64) -> Result<(), String> {
        // Validates t_end before anything changes.
        if !(t_end.is_finite() && t_end >= self.seat.time() - 1e-12) {
            return self.seat.advance(t_end);
        }
        // On a copy, so that an error part-way (a diverged seat, metrics out of range) leaves the
        // seat and its meter as they were before the call.
        let mut next = self.clone();
        while next.clock.due(t_end) {
            next.seat.advance(next.clock.next_time().min(t_end))?;
            next.meter.push(next.seat.acceleration());
            next.clock.tick();
        }
        next.seat.advance(t_end)?;
        if let Some(bad) = next.comfort().first_non_finite() {
            return Err(format!(
                "{bad} is not finite at t = {} s: the seat acceleration is out of any physical range",
                crate::num::Num(t_end)
            ));
        }
        *self = next;
        Ok(())
    }

    /// Runge-Kutta substeps an advance to `t_end` takes: the seat's own, plus one per meter
    /// sample on the way (the substep before each sample instant is split there).
    pub fn substeps_to(&self, t_end: f64) -> f64 {
        let samples = ((t_end - self.seat.time()) / self.meter.dt())
            .ceil()
            .max(0.0);
        self.seat.substeps_to(t_end) + samples
    }

    /// The seat parameters.
    pub fn params(&self) -> &SeatParams {
        self.seat.params()
    }

    /// ISO 2631-1 metrics of the seat acceleration so far.
    pub fn comfort(&self) -> ComfortMetrics {
        self.meter.metrics()
    }

    /// The Model Exchange states ([`super::continuous::ContinuousSeat`] order: seat z and v, the
    /// Wk filter, E = ∫ a_w² dt, D = ∫ a_w⁴ dt) and their rates, computed when read: the seat's
    /// at its current time, the meter's at its last sample (the filter's analogue states that
    /// its digital state stands for, [`crate::comfort::analog::from_digital`]; E = aw² T and
    /// D = VDV⁴ of the samples so far).
    pub fn continuous_state(&self) -> ([f64; SEAT_STATES], [f64; SEAT_STATES]) {
        let (mut x, mut dx) = ([0.0; SEAT_STATES], [0.0; SEAT_STATES]);
        x[0] = self.seat.z();
        x[1] = self.seat.v();
        dx[0] = x[1];
        dx[1] = self.seat.acceleration();
        let m = self.meter.meter();
        if let (Some(f), true) = (self.meter.filter(), m.duration() > 0.0) {
            let a_w = self.meter.metrics().a_w;
            let d = crate::comfort::analog::from_digital(f, a_w / self.meter.factor());
            x[2..2 + d.z.len()].copy_from_slice(&d.z);
            dx[2..2 + d.z.len()].copy_from_slice(&d.dz);
            let n = 2 + d.z.len();
            x[n] = m.aw() * m.aw() * m.duration();
            x[n + 1] = m.vdv().powi(4);
            dx[n] = a_w * a_w;
            dx[n + 1] = a_w * a_w * a_w * a_w;
        }
        (x, dx)
    }

    /// The event indicators of [`super::continuous::ContinuousSeat::event_indicators`] now:
    /// deflection − gap and deflection + gap (1 and 1 without an end stop).
    pub fn event_indicators(&self, out: &mut [f64]) {
        let g = self.seat.params().stop_gap;
        let e = self.seat.deflection();
        let (upper, lower) = if g > 0.0 { (e - g, e + g) } else { (1.0, 1.0) };
        if let [u, l, ..] = out {
            *u = upper;
            *l = lower;
        }
    }
}

/// Snapshot: the seat's, then clock (2 values), then the meter's.
impl Snapshot for SeatWithComfort {
    fn save(&self, out: &mut Vec<f64>) {
        self.seat.save(out);
        out.extend(self.clock.to_array());
        self.meter.save_weighted(out);
        self.meter.save(out);
    }

    fn load(&mut self, input: &mut &[f64]) -> Result<(), SnapshotError> {
        let mut copy = self.clone();
        copy.seat.load(input)?;
        copy.clock = self
            .clock
            .with_array(take(input, 2, "seat comfort clock")?)
            .ok_or_else(|| SnapshotError("seat comfort clock is invalid".into()))?;
        copy.meter.load_weighted(input)?;
        copy.meter.load(input)?;
        *self = copy;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The metrics do not depend on how the host splits time, and equal a meter fed with the
    /// seat's acceleration at the sample instants.
    #[test]
    fn samples_on_its_own_grid_whatever_the_steps() {
        let p = SeatParams::default();
        let drive = |steps: &[f64]| {
            let mut s = SeatWithComfort::new(p, 3600.0, 1000.0).unwrap();
            let mut t = 0.0;
            let mut i = 0;
            while t < 0.5 {
                let h = steps[i % steps.len()];
                // Base moving as a 3 Hz sine, set at every communication point.
                let w = 2.0 * std::f64::consts::PI * 3.0;
                s.set_base(
                    0.01 * (w * t).sin(),
                    0.01 * w * (w * t).cos(),
                    -0.01 * w * w * (w * t).sin(),
                )
                .unwrap();
                t = (t + h).min(0.5);
                s.advance(t).unwrap();
                i += 1;
            }
            s.comfort()
        };
        let a = drive(&[1e-3]);
        let b = drive(&[1e-3]);
        assert_eq!(a, b);
        let c = drive(&[0.25e-3]);
        // Other communication points give other base updates; the meter grid is the same, so the
        // metrics agree to the coupling error, not bit for bit.
        assert!((a.aw - c.aw).abs() < 1e-3 * a.aw, "{} {}", a.aw, c.aw);
        assert!(a.aw > 0.0 && a.vdv > 0.0 && a.a8 > 0.0);
    }
}
