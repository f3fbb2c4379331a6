//! A stand-alone ISO 2631-1 meter for an acceleration signal set from outside (the Comfort FMU):
//! any seat model from any tool gets the verdict FullCar gives for its own seat.
//!
//! Between two settings the acceleration is a(t) = a_n + ȧ_n (t − t_n): the value set at t_n and,
//! if given, its rate (first-order hold); without a rate it is held. The meter samples that signal
//! at its own fixed instants t0 + k / fs, k = 0, 1, ..., each in the interval [t_n, t_n+1) of the
//! setting that covers it, so a value set at a sample instant is used exactly there and the metrics
//! after a step to t_n+1 cover the samples before t_n+1. This file is that sampling; the meter is
//! [`crate::comfort::AxisMeter`].

use crate::comfort::{AxisMeter, ComfortMetrics, MeterAxis};
use crate::num::Num;
use crate::snapshot::{take, Snapshot, SnapshotError};

/// The meter with its sample grid and the current input.
#[derive(Debug, Clone)]
pub struct AccelerationMeter {
    meter: AxisMeter,
    t0: f64,
    /// Samples taken (the next is at t0 + k dt).
    k: u64,
    t: f64,
    /// Acceleration, its rate, and the time they were set.
    input: [f64; 3],
}

impl AccelerationMeter {
    /// A meter of `axis` (its weighting, `None`: unweighted, and factor) at `sample_rate_hz` with a
    /// daily exposure of `exposure_s` s.
    pub fn new(axis: MeterAxis, sample_rate_hz: f64, exposure_s: f64) -> Result<Self, String> {
        Ok(Self {
            meter: AxisMeter::new(axis, sample_rate_hz, exposure_s).map_err(|e| e.to_string())?,
            t0: 0.0,
            k: 0,
            t: 0.0,
            input: [0.0; 3],
        })
    }

    /// Restarts at `t0` (no samples yet; the input set so far is kept, now valid from t0).
    pub fn reset(&mut self, t0: f64) {
        self.meter.reset();
        self.t0 = t0;
        self.t = t0;
        self.k = 0;
        self.input[2] = t0;
    }

    /// Sets the acceleration (m/s²) and its rate (m/s³; 0 holds it) at the current time.
    pub fn set_input(&mut self, a: f64, rate: f64) -> Result<(), String> {
        if !(a.is_finite() && rate.is_finite()) {
            return Err(format!(
                "acceleration = {a} (rate {rate}) is invalid: must be finite"
            ));
        }
        self.input = [a, rate, self.t];
        Ok(())
    }

    /// Takes every sample before `t_end`.
    pub fn advance(&mut self, t_end: f64) -> Result<(), String> {
        if !(t_end.is_finite() && t_end >= self.t - 1e-12) {
            return Err(format!(
                "cannot advance the meter to t = {t_end} s from {} s",
                self.t
            ));
        }
        let dt = self.meter.dt();
        self.check_advance(t_end)?;
        // On a copy, so that metrics out of range leave the meter as it was before the call.
        let mut next = self.clone();
        let [a, rate, ts] = next.input;
        loop {
            let s = next.t0 + next.k as f64 * dt;
            // Within 1e-9 of a sample, t_end counts as that sample's time (host rounding): the
            // sample then belongs to the next interval, whose input is set at it.
            if s >= t_end - 1e-9 * dt {
                break;
            }
            next.meter.push(a + rate * (s - ts));
            next.k += 1;
        }
        next.t = t_end;
        if let Some(bad) = next.comfort().first_non_finite() {
            return Err(format!(
                "{bad} is not finite at t = {} s: the acceleration input is out of any physical range",
                Num(t_end)
            ));
        }
        *self = next;
        Ok(())
    }

    /// Whether an advance to `t_end` stays within the per-call bound on meter samples (checked
    /// before anything changes).
    pub fn check_advance(&self, t_end: f64) -> Result<(), String> {
        let dt = self.meter.dt();
        let samples = self.samples_to(t_end);
        if samples > crate::sim::MAX_STEPS_PER_CALL {
            return Err(format!(
                "a step to t = {} s takes {} meter samples of {} s, more than the {} one call may \
                 take: use a shorter communication step",
                Num(t_end),
                Num(samples),
                Num(dt),
                Num(crate::sim::MAX_STEPS_PER_CALL)
            ));
        }
        Ok(())
    }

    /// Meter samples an advance to `t_end` takes (0 when `t_end` is not later than now).
    pub fn samples_to(&self, t_end: f64) -> f64 {
        ((t_end - self.t) / self.meter.dt()).ceil().max(0.0)
    }

    /// Current time (s).
    pub fn time(&self) -> f64 {
        self.t
    }

    /// The metrics so far.
    pub fn comfort(&self) -> ComfortMetrics {
        self.meter.metrics()
    }
}

/// Snapshot: t0, k, t, input (3), then the meter's.
impl Snapshot for AccelerationMeter {
    fn save(&self, out: &mut Vec<f64>) {
        out.extend([self.t0, self.k as f64, self.t]);
        out.extend(self.input);
        self.meter.save_weighted(out);
        self.meter.save(out);
    }

    fn load(&mut self, input: &mut &[f64]) -> Result<(), SnapshotError> {
        let v = take(input, 6, "comfort meter")?;
        if !(v.iter().all(|x| x.is_finite()) && v[1] >= 0.0 && v[1].fract() == 0.0) {
            return Err(SnapshotError("comfort meter state is invalid".into()));
        }
        // What a live meter keeps true: its samples are exactly those of [t0, t) on its grid, and
        // the input was set within the run.
        let (t0, k, t, ts) = (v[0], v[1], v[2], v[5]);
        let dt = self.meter.dt();
        let tol = 1e-9 * dt + 4.0 * f64::EPSILON * t0.abs().max(t.abs());
        let next = t0 + k * dt;
        let last = t0 + (k - 1.0) * dt;
        if !(t0 <= t + tol
            && next >= t - 1e-9 * dt - tol
            && (k == 0.0 || last < t + tol)
            && ts >= t0 - tol
            && ts <= t + tol)
        {
            return Err(SnapshotError(format!(
                "comfort meter: start {} s, {} samples of {} s, time {} s and input time {} s are \
                 inconsistent",
                Num(t0),
                Num(k),
                Num(dt),
                Num(t),
                Num(ts)
            )));
        }
        let mut copy = self.clone();
        copy.t0 = v[0];
        copy.k = v[1] as u64;
        copy.t = v[2];
        copy.input = [v[3], v[4], v[5]];
        copy.meter.load_weighted(input)?;
        copy.meter.load(input)?;
        *self = copy;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Held inputs at the sample instants give exactly the meter fed with those values, whatever
    /// the communication steps; a rate interpolates between them.
    #[test]
    fn samples_the_held_or_ramped_input_on_its_grid() {
        let signal = |t: f64| (2.0 * std::f64::consts::PI * 5.0 * t).sin();
        let mut direct = AxisMeter::new(MeterAxis::SEAT_Z, 1000.0, 3600.0).unwrap();
        for k in 0..1000 {
            direct.push(signal(k as f64 * 1e-3));
        }
        let mut m = AccelerationMeter::new(MeterAxis::SEAT_Z, 1000.0, 3600.0).unwrap();
        m.reset(0.0);
        for n in 0..1000 {
            let t = n as f64 * 1e-3;
            m.set_input(signal(t), 0.0).unwrap();
            m.advance(t + 1e-3).unwrap();
        }
        assert_eq!(m.comfort(), direct.metrics());
        // 4 ms steps with the exact rate: the linear interpolation of a 5 Hz sine between 4 ms
        // points is within (w H)^2 / 8 = 0.2 % of it.
        let mut r = AccelerationMeter::new(MeterAxis::SEAT_Z, 1000.0, 3600.0).unwrap();
        r.reset(0.0);
        let w = 2.0 * std::f64::consts::PI * 5.0;
        for n in 0..250 {
            let t = n as f64 * 4e-3;
            r.set_input(signal(t), w * (w * t).cos()).unwrap();
            r.advance(t + 4e-3).unwrap();
        }
        let (a, b) = (r.comfort().aw, direct.metrics().aw);
        assert!((a - b).abs() < 2e-3 * b, "{a} {b}");
    }
}
