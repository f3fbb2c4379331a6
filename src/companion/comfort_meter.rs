//! A stand-alone ISO 2631-1 meter for accelerations set from outside (the Comfort FMU): any seat
//! model from any tool gets the verdict FullCar gives for its own seat.
//!
//! Between two settings each acceleration is a(t) = a_n + ȧ_n (t − t_n): the value set at t_n and,
//! if given, its rate (first-order hold); without a rate it is held. The meter samples that signal
//! at its own fixed instants t0 + k / fs, k = 0, 1, ..., each in the interval [t_n, t_n+1) of the
//! setting that covers it, so a value set at a sample instant is used exactly there and the metrics
//! after a step to t_n+1 cover the samples before t_n+1. This file is that sampling; the meters are
//! [`crate::comfort::AxisMeter`]s.
//!
//! Three translational inputs: the main one (z in a seat, with the configured weighting and
//! factor) and the seat's fore-and-aft x and lateral y, always Wd with k = 1.4 (ISO 2631-1 Table 1,
//! 7.2.3, health, seated). The three axes' rules (the Directive's highest axis, NHO-09's resultant)
//! are those of [`SeatAxesMetrics`], fed with the three meters.

use crate::comfort::{AxisMeter, ComfortMetrics, MeterAxis};
use crate::num::Num;
use crate::sim::seat_axes::SeatAxesMetrics;
use crate::snapshot::{take, Snapshot, SnapshotError};

/// The axes' input names, in the order of [`AccelerationMeter::set_inputs`] (main, x, y).
pub const INPUT_NAMES: [&str; 3] = ["acceleration", "acceleration_x", "acceleration_y"];

/// The meters with their sample grid and the current inputs.
#[derive(Debug, Clone)]
pub struct AccelerationMeter {
    /// The main axis (z), then x and y.
    meters: [AxisMeter; 3],
    t0: f64,
    /// Samples taken (the next is at t0 + k dt).
    k: u64,
    t: f64,
    /// Each axis's acceleration and its rate (main, x, y).
    input: [[f64; 2]; 3],
    /// The time the inputs were set.
    input_t: f64,
}

impl AccelerationMeter {
    /// A meter of `axis` (its weighting, `None`: unweighted, and factor) for the main input, Wd
    /// with 1.4 for x and y, at `sample_rate_hz` with a daily exposure of `exposure_s` s.
    pub fn new(axis: MeterAxis, sample_rate_hz: f64, exposure_s: f64) -> Result<Self, String> {
        let meter =
            |axis| AxisMeter::new(axis, sample_rate_hz, exposure_s).map_err(|e| e.to_string());
        Ok(Self {
            meters: [
                meter(axis)?,
                meter(MeterAxis::SEAT_X)?,
                meter(MeterAxis::SEAT_Y)?,
            ],
            t0: 0.0,
            k: 0,
            t: 0.0,
            input: [[0.0; 2]; 3],
            input_t: 0.0,
        })
    }

    /// Restarts at `t0` (no samples yet; the inputs set so far are kept, now valid from t0).
    pub fn reset(&mut self, t0: f64) {
        for m in &mut self.meters {
            m.reset();
        }
        self.t0 = t0;
        self.t = t0;
        self.k = 0;
        self.input_t = t0;
    }

    /// Sets the main acceleration (m/s²) and its rate (m/s³; 0 holds it) at the current time,
    /// x and y unchanged.
    pub fn set_input(&mut self, a: f64, rate: f64) -> Result<(), String> {
        let [_, x, y] = self.input;
        self.set_inputs([[a, rate], x, y])
    }

    /// Sets the three accelerations (m/s²) and rates (m/s³) at the current time: main, x, y.
    pub fn set_inputs(&mut self, input: [[f64; 2]; 3]) -> Result<(), String> {
        for (name, [a, rate]) in INPUT_NAMES.iter().zip(input) {
            if !(a.is_finite() && rate.is_finite()) {
                return Err(format!(
                    "{name} = {a} (rate {rate}) is invalid: must be finite"
                ));
            }
        }
        self.input = input;
        self.input_t = self.t;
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
        let dt = self.dt();
        self.check_advance(t_end)?;
        // On a copy, so that metrics out of range leave the meter as it was before the call.
        let mut next = self.clone();
        let (input, ts) = (next.input, next.input_t);
        loop {
            let s = next.t0 + next.k as f64 * dt;
            // Within 1e-9 of a sample, t_end counts as that sample's time (host rounding): the
            // sample then belongs to the next interval, whose input is set at it.
            if s >= t_end - 1e-9 * dt {
                break;
            }
            for (m, [a, rate]) in next.meters.iter_mut().zip(input) {
                m.push(a + rate * (s - ts));
            }
            next.k += 1;
        }
        next.t = t_end;
        for (name, m) in INPUT_NAMES.iter().zip(&next.meters) {
            if let Some(bad) = m.metrics().first_non_finite() {
                return Err(format!(
                    "{bad} of {name} is not finite at t = {} s: the acceleration input is out of \
                     any physical range",
                    Num(t_end)
                ));
            }
        }
        *self = next;
        Ok(())
    }

    fn dt(&self) -> f64 {
        self.meters[0].dt()
    }

    /// Whether an advance to `t_end` stays within the per-call bound on meter samples (checked
    /// before anything changes).
    pub fn check_advance(&self, t_end: f64) -> Result<(), String> {
        let dt = self.dt();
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
        ((t_end - self.t) / self.dt()).ceil().max(0.0)
    }

    /// Current time (s).
    pub fn time(&self) -> f64 {
        self.t
    }

    /// The main axis's metrics so far.
    pub fn comfort(&self) -> ComfortMetrics {
        self.meters[0].metrics()
    }

    /// The three axes so far (x, y: Wd with 1.4; z: the main axis) and their rules; no
    /// rotational axes (the comfort total then has translations only).
    pub fn axes(&self) -> SeatAxesMetrics {
        SeatAxesMetrics {
            x: self.meters[1].metrics(),
            y: self.meters[2].metrics(),
            z: self.meters[0].metrics(),
            aw_roll: 0.0,
            aw_pitch: 0.0,
            measured: true,
        }
    }
}

/// Snapshot: t0, k, t, the input time, the inputs (3 x 2), then each meter's.
impl Snapshot for AccelerationMeter {
    fn save(&self, out: &mut Vec<f64>) {
        out.extend([self.t0, self.k as f64, self.t, self.input_t]);
        out.extend(self.input.iter().flatten());
        for m in &self.meters {
            m.save_weighted(out);
            m.save(out);
        }
    }

    fn load(&mut self, input: &mut &[f64]) -> Result<(), SnapshotError> {
        let v = take(input, 10, "comfort meter")?;
        if !(v.iter().all(|x| x.is_finite()) && v[1] >= 0.0 && v[1].fract() == 0.0) {
            return Err(SnapshotError("comfort meter state is invalid".into()));
        }
        // What a live meter keeps true: its samples are exactly those of [t0, t) on its grid, and
        // the inputs were set within the run.
        let (t0, k, t, ts) = (v[0], v[1], v[2], v[3]);
        let dt = self.dt();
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
        copy.t0 = t0;
        copy.k = k as u64;
        copy.t = t;
        copy.input_t = ts;
        copy.input = [[v[4], v[5]], [v[6], v[7]], [v[8], v[9]]];
        for m in &mut copy.meters {
            m.load_weighted(input)?;
            m.load(input)?;
        }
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
