//! Driving a simulator along a speed profile and within a measured road.
//!
//! The simulator holds its speed between calls to [`Simulator::set_speed`]; a [`SpeedProfile`]
//! (speed against time or against the distance travelled, linear between its samples) is applied
//! at every internal grid point: over the step from t_n to t_n + h the speed is the profile's at
//! t_n (or at the distance reached at t_n) and the road rates are slope × that speed. With h = 1 ms
//! this resolves any profile a vehicle can drive (a 1 m/s change takes hundreds of steps).
//! A drive on a [`crate::road::MeasuredRoad`] stops with an error when an axle would leave the
//! samples (the front axle past the last, or the rear axle back before the first), instead of
//! continuing on held end heights.

use super::{SimError, Simulator};
use crate::road::{MeasuredError, Terrain};

/// What the first column of a speed profile is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SpeedAxis {
    /// Time since the start (s).
    Time,
    /// Front-axle distance travelled since the start (m).
    Distance,
}

/// Speed (m/s) against time or distance, linear between samples, end values held outside.
#[derive(Debug, Clone, PartialEq)]
pub struct SpeedProfile {
    axis: SpeedAxis,
    at: Vec<f64>,
    speed: Vec<f64>,
}

impl SpeedProfile {
    /// From samples `(time or distance, speed)`: at least two, abscissae finite and strictly
    /// increasing, speeds finite and >= 0 m/s. Errors name the sample and column (0 abscissa,
    /// 1 speed).
    pub fn new(axis: SpeedAxis, samples: &[(f64, f64)]) -> Result<Self, MeasuredError> {
        let bad = |index, column, message: String| MeasuredError {
            index,
            column,
            message,
        };
        let what = match axis {
            SpeedAxis::Time => "time",
            SpeedAxis::Distance => "distance",
        };
        if samples.len() < 2 {
            return Err(bad(
                samples.len(),
                0,
                format!(
                    "a speed profile needs at least two samples, {} given",
                    samples.len()
                ),
            ));
        }
        for (i, &(a, v)) in samples.iter().enumerate() {
            if !a.is_finite() {
                return Err(bad(i, 0, format!("{what} {a} is not finite")));
            }
            if i > 0 && a <= samples[i - 1].0 {
                return Err(bad(
                    i,
                    0,
                    format!(
                        "{what} {a} does not increase (previous sample: {})",
                        samples[i - 1].0
                    ),
                ));
            }
            if !(v.is_finite() && v >= 0.0) {
                return Err(bad(
                    i,
                    1,
                    format!("speed {v} is invalid: must be finite and >= 0 m/s"),
                ));
            }
        }
        Ok(Self {
            axis,
            at: samples.iter().map(|s| s.0).collect(),
            speed: samples.iter().map(|s| s.1).collect(),
        })
    }

    /// The abscissa.
    pub fn axis(&self) -> SpeedAxis {
        self.axis
    }

    /// Speed (m/s) at time `t` (s) having travelled `x` (m).
    pub fn speed(&self, t: f64, x: f64) -> f64 {
        let a = match self.axis {
            SpeedAxis::Time => t,
            SpeedAxis::Distance => x,
        };
        let n = self.at.len();
        if a.is_nan() || a <= self.at[0] {
            return self.speed[0];
        }
        if a >= self.at[n - 1] {
            return self.speed[n - 1];
        }
        let i = self.at.partition_point(|&p| p <= a) - 1;
        let w = (a - self.at[i]) / (self.at[i + 1] - self.at[i]);
        self.speed[i] + w * (self.speed[i + 1] - self.speed[i])
    }

    /// Front-axle distance (m) after `duration` (s) on the grid of step `h` (s), by the
    /// simulator's own recurrence (speed of each step taken at its start).
    pub fn distance_after(&self, duration: f64, h: f64) -> f64 {
        let steps = (duration / h).round() as u64;
        let mut x = 0.0;
        for n in 0..steps {
            x += self.speed(n as f64 * h, x) * h;
        }
        x
    }
}

impl Simulator {
    /// Largest front-axle distance (m) the road covers: finite for a measured road only.
    pub fn road_limit(&self) -> Option<f64> {
        match &self.car.road {
            Some(Terrain::Measured(m)) => Some(m.front_axle_limit(self.cfg.vehicle.wheelbase())),
            _ => None,
        }
    }

    /// One internal step driven by `profile` (speed set at the current grid point), refused
    /// when it would leave a measured road.
    pub(super) fn driven_step(&mut self, profile: Option<&SpeedProfile>) -> Result<(), SimError> {
        if let Some(p) = profile {
            self.set_speed(p.speed(self.grid_time(), self.distance()))?;
        }
        if let Some(limit) = self.road_limit() {
            let next = self.distance() + self.car.speed * self.cfg.step;
            if next < 0.0 {
                return Err(SimError::Invalid(format!(
                    "the measured road starts at the rear axle's first position: at t = {} s the \
                     front axle would be at {next:.3} m from the start",
                    self.grid_time() + self.cfg.step
                )));
            }
            if next > limit + 1e-9 * limit.abs().max(1.0) {
                return Err(SimError::Invalid(format!(
                    "the measured road ends: at t = {} s the front axle would reach {next:.3} m, \
                     beyond the last sample ({limit:.3} m from the start with the rear axle on the first sample)",
                    self.grid_time() + self.cfg.step
                )));
            }
        }
        self.grid_step();
        self.step_failure()
    }

    /// Like [`Simulator::advance`], with the speed from `profile` at every internal grid point and
    /// the end of a measured road checked at every step (an error stops the drive where it is).
    pub fn advance_driven(
        &mut self,
        t_end: f64,
        profile: Option<&SpeedProfile>,
    ) -> Result<(), SimError> {
        if profile.is_none() && self.road_limit().is_none() {
            return self.advance(t_end);
        }
        let n_end = super::stats::checked_grid_end(self, t_end)?;
        while self.state.n < n_end {
            self.driven_step(profile)?;
        }
        self.state.t_comm = t_end;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::MeasuredRoad;
    use crate::sim::{RoadSource, SimConfig};
    use std::sync::Arc;

    #[test]
    fn speed_is_linear_between_samples_and_held_outside() {
        let p = SpeedProfile::new(SpeedAxis::Time, &[(1.0, 0.0), (3.0, 10.0)]).unwrap();
        assert_eq!(p.speed(0.0, 0.0), 0.0);
        assert_eq!(p.speed(2.5, 0.0), 7.5);
        assert_eq!(p.speed(9.0, 0.0), 10.0);
        let d = SpeedProfile::new(SpeedAxis::Distance, &[(0.0, 5.0), (10.0, 15.0)]).unwrap();
        assert_eq!(d.speed(100.0, 5.0), 10.0);
        let e = SpeedProfile::new(SpeedAxis::Time, &[(0.0, 1.0), (1.0, -1.0)]).unwrap_err();
        assert_eq!((e.index, e.column), (1, 1));
        let e = SpeedProfile::new(SpeedAxis::Time, &[(0.0, 1.0), (0.0, 1.0)]).unwrap_err();
        assert_eq!((e.index, e.column), (1, 0));
    }

    /// A ramp from 0 to 10 m/s over 2 s: the distance is the integral of the speed (10 m), the
    /// simulator's distance follows the same recurrence as `distance_after`.
    #[test]
    fn a_time_profile_drives_the_simulator() {
        let p = SpeedProfile::new(SpeedAxis::Time, &[(0.0, 0.0), (2.0, 10.0)]).unwrap();
        let mut sim = Simulator::new(SimConfig::default()).unwrap();
        sim.advance_driven(2.0, Some(&p)).unwrap();
        assert_eq!(sim.grid_steps(), 2000);
        assert!((sim.distance() - 10.0).abs() < 0.01, "{}", sim.distance());
        assert_eq!(sim.distance(), p.distance_after(2.0, 1e-3));
        assert!((sim.speed() - 10.0).abs() < 0.01);
    }

    /// On a measured road the drive stops with an error naming the road's end instead of running
    /// on held heights; a flat road leaves the car at rest, a step in the right track rolls it.
    #[test]
    fn a_measured_road_is_driven_and_its_end_refused() {
        let wb = crate::model::VehicleParams::default().wheelbase();
        let bump: Vec<(f64, f64, f64)> = (0..=200)
            .map(|i| {
                let x = i as f64 * 0.5;
                let r = if (40.0..42.0).contains(&x) { 0.05 } else { 0.0 };
                (x, 0.0, r)
            })
            .collect();
        let road = Arc::new(MeasuredRoad::new(&bump).unwrap());
        let mut sim = Simulator::new(SimConfig {
            road: RoadSource::Measured(road.clone()),
            ..SimConfig::default()
        })
        .unwrap();
        assert_eq!(sim.road_limit(), Some(100.0 - wb));
        // 10 m/s for 5 s: the front right wheel crosses the bump at x = 40 - wb m (t = 3.7 s).
        sim.advance_driven(3.5, None).unwrap();
        assert!(sim.kinematics().q[3].abs() < 1e-12, "roll before the bump");
        sim.advance_driven(5.0, None).unwrap();
        assert!(
            sim.kinematics().q[3].abs() > 1e-4,
            "no roll over a one-track bump"
        );
        let e = sim.advance_driven(20.0, None).unwrap_err();
        assert!(e.to_string().contains("measured road ends"), "{e}");
        assert!(sim.distance() <= 100.0 - wb);
    }
}
