//! Drives and duty cycles: a working day made of periods, each a drive with its own road, speed
//! and parameters, and the day they give ([`super::day`]). Read from files by the command line
//! (`exposure --cycle`, `sweep`), which simulates each drive; the seed rule and the day's
//! assessment live here so every route (the CLI, `sweep --combine` for the Dask runner) applies
//! them alike.

use super::day::{self, DayMetrics, DriveMetrics};
use crate::comfort::exposure::Share;
use crate::finite::NonFinite;
use crate::road::RoadClass;
use std::path::PathBuf;

/// The solver a drive runs (`exposure`, a duty cycle's period, a sweep run): the exact
/// state-space solution for the linear car, Newmark (average acceleration, Newton iterations on
/// the elements; docs/domain.md section 6) where an element is nonlinear, since the state-space
/// solution holds for the linear car only.
pub fn drive_solver(v: &crate::model::VehicleParams) -> crate::solver::SolverKind {
    if v.elements.is_linear() {
        crate::solver::SolverKind::StateSpace
    } else {
        crate::solver::SolverKind::newmark_default()
    }
}

/// One drive: a road, a speed and parameters, simulated for `measure_s` with the solver of
/// [`drive_solver`] (the one of `exposure`).
#[derive(Clone, Debug, PartialEq)]
pub struct DriveSpec {
    /// ISO 8608 class (its geometric mean unless `gd_n0` is given).
    pub class: RoadClass,
    /// Gd(n0) (m³) instead of the class's mean, set as the parameter `road.Gd_n0`.
    pub gd_n0: Option<f64>,
    /// Road seed.
    pub seed: u64,
    /// A measured road instead of the built-in one.
    pub road_file: Option<PathBuf>,
    /// Speed (m/s).
    pub speed: f64,
    /// Internal step h (s).
    pub step: f64,
    /// Simulated (measured) time (s).
    pub measure_s: f64,
    /// Parameters `NAME=VALUE` as the file gives them (checked against
    /// [`super::PARAMETERS`] when the drive is configured), applied after the command's own.
    pub sets: Vec<String>,
}

impl DriveSpec {
    /// The FullCar FMU start values that simulate this drive as `sweep` does (the solver of
    /// [`drive_solver`] for the vehicle its `sets` give, the built-in road), as (name, value
    /// text) pairs, its `sets` last: what a host running the FMU sets (`sweep --plan`).
    pub fn fmu_starts(&self) -> Vec<(String, String)> {
        let mut vehicle = super::ParameterSet::default();
        for (k, v) in self.sets.iter().filter_map(|s| s.split_once('=')) {
            // Checked where the drive is configured; an unreadable value leaves the default.
            if let Ok(x) = v.trim().parse() {
                let _ = vehicle.set(k.trim(), x);
            }
        }
        let mut starts: Vec<(String, String)> = vec![
            (
                "solver".into(),
                drive_solver(&vehicle.vehicle()).code().to_string(),
            ),
            ("solver.step".into(), self.step.to_string()),
            ("road.source".into(), "1".into()),
            ("road.class".into(), self.class.index().to_string()),
            ("road.Gd_n0".into(), self.gd_n0.unwrap_or(0.0).to_string()),
            ("road.seed".into(), self.seed.to_string()),
            ("speed".into(), self.speed.to_string()),
        ];
        starts.extend(self.sets.iter().filter_map(|s| {
            s.split_once('=')
                .map(|(k, v)| (k.trim().to_string(), v.trim().to_string()))
        }));
        starts
    }
}

/// One period of a duty cycle.
#[derive(Clone, Debug, PartialEq)]
pub struct CyclePeriod {
    /// Its name (`period N` unless the file names it).
    pub name: String,
    /// Exposure time T_i (s).
    pub duration_s: f64,
    /// What is simulated for it.
    pub drive: DriveSpec,
}

/// A duty cycle.
#[derive(Clone, Debug, PartialEq)]
pub struct Cycle {
    /// Its name (the file's stem unless the file names it).
    pub name: String,
    /// The file it was read from (named in messages).
    pub file: PathBuf,
    /// The periods, in the file's order.
    pub periods: Vec<CyclePeriod>,
}

impl Cycle {
    /// The cycle with the roads of a sweep's seed `s`: period i (1-based) of P gets seed
    /// (s − 1) P + i, so the periods of one run and the runs of different seeds all drive
    /// different road realisations, and a one-period cycle drives seed s itself.
    pub fn with_seed(&self, s: u64) -> Self {
        let p = self.periods.len() as u64;
        let mut c = self.clone();
        for (i, q) in c.periods.iter_mut().enumerate() {
            q.drive.seed = (s.saturating_sub(1)) * p + i as u64 + 1;
        }
        c
    }

    /// Simulated seconds in all.
    pub fn measured_s(&self) -> f64 {
        self.periods.iter().map(|p| p.drive.measure_s).sum()
    }

    /// Exposure seconds in all (the day).
    pub fn exposure_s(&self) -> f64 {
        self.periods.iter().map(|p| p.duration_s).sum()
    }

    /// The day from what each period's drive measured (`drives`, in period order;
    /// [`day::cycle`]) and each period's share of it; `Err` when a daily value is not finite.
    pub fn day(&self, drives: &[DriveMetrics]) -> Result<(DayMetrics, Vec<Share>), NonFinite> {
        let periods: Vec<_> = self
            .periods
            .iter()
            .zip(drives)
            .map(|(p, d)| (p.name.clone(), *d, p.duration_s))
            .collect();
        let (day, shares) = day::cycle(&periods);
        crate::finite::daily(&day.daily, self.measured_s())?;
        Ok((day, shares))
    }
}

/// The day of one drive `d` standing for `exposure_s` s ([`day::single`]); `Err` when a daily
/// value is not finite.
pub fn single_day(d: &DriveMetrics, exposure_s: f64) -> Result<DayMetrics, NonFinite> {
    let day = day::single(d, exposure_s);
    crate::finite::daily(&day.daily, d.measured_s)?;
    Ok(day)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn period(name: &str, duration_s: f64, measure_s: f64) -> CyclePeriod {
        CyclePeriod {
            name: name.into(),
            duration_s,
            drive: DriveSpec {
                class: RoadClass::E,
                gd_n0: None,
                seed: 0,
                road_file: None,
                speed: 10.0,
                step: 1e-3,
                measure_s,
                sets: Vec::new(),
            },
        }
    }

    #[test]
    fn the_seeds_of_a_sweep_never_repeat_a_road() {
        let c = Cycle {
            name: "day".into(),
            file: "day.toml".into(),
            periods: vec![period("a", 3600.0, 60.0), period("b", 7200.0, 30.0)],
        };
        let seeds = |s| -> Vec<u64> {
            c.with_seed(s)
                .periods
                .iter()
                .map(|p| p.drive.seed)
                .collect()
        };
        assert_eq!(seeds(1), [1, 2]);
        assert_eq!(seeds(2), [3, 4]);
        assert_eq!(seeds(3), [5, 6]);
        assert_eq!(c.measured_s(), 90.0);
        assert_eq!(c.exposure_s(), 10800.0);
    }
}
