//! Sweep plans: conditions (a duty cycle, or a road and a speed, with parameters) over seeds, the
//! runs they make in order, each run's drives (the seed rule) and its day from what the drives
//! measured. The command line reads the sweep file into [`Condition`]s and prints the rows; the
//! Python package runs the drives of `fullcar sweep --plan` in FMUs and hands their metrics to
//! `fullcar sweep --combine`, which assesses them here, so both give the same rows bit for bit.
//!
//! Run order: factorial conditions vary their axes in [`axis_order`], the last fastest; the seed
//! is innermost. A cycle's period i (1-based) of P drives seed (s − 1) P + i for the run's seed s
//! ([`Cycle::with_seed`]).

use super::cycle::{single_day, Cycle, DriveSpec};
use super::day::{DayMetrics, DriveMetrics, FmuDrive};
use crate::finite::NonFinite;
use crate::road::RoadClass;
use std::collections::BTreeMap;
use std::fmt;
use std::path::PathBuf;

/// The road class of a plain run that names none.
pub const DEFAULT_CLASS: RoadClass = RoadClass::E;

/// The speed (m/s) of a plain run that names none.
pub const DEFAULT_SPEED: f64 = 10.0;

/// The axes a sweep sets itself; any other axis is a parameter of the parameter set.
pub const SWEEP_KEYS: [&str; 4] = ["cycle", "road", "gd_n0", "speed"];

/// One condition: a run without its seed.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Condition {
    /// A duty cycle (its file name, a key of [`Plan::cycles`]); then no road, gd_n0 or speed.
    pub cycle: Option<String>,
    /// ISO 8608 class ([`DEFAULT_CLASS`] when none is given).
    pub road: Option<RoadClass>,
    /// Gd(n0) (m³) instead of the class's mean.
    pub gd_n0: Option<f64>,
    /// Speed (m/s; [`DEFAULT_SPEED`] when none is given).
    pub speed: Option<f64>,
    /// Parameters by name, their values as the file gives them.
    pub params: BTreeMap<String, String>,
}

/// The drives of one run.
#[derive(Clone, Debug, PartialEq)]
pub enum RunDrives {
    /// A duty cycle with the run's seeds and parameters.
    Cycle(Cycle),
    /// One drive standing for the plan's exposure.
    Single(DriveSpec),
}

/// A plan's refusal of a run's metrics.
#[derive(Clone, Debug, PartialEq)]
pub enum SweepError {
    /// Metrics of `given` drives for a run of `expected`.
    DriveCount {
        /// Drives given.
        given: usize,
        /// Drives of the run.
        expected: usize,
    },
    /// A daily value is not finite; `file` is the duty cycle's.
    NonFinite {
        /// The duty cycle's file (none for a single drive).
        file: Option<PathBuf>,
        /// The value.
        error: NonFinite,
    },
}

impl fmt::Display for SweepError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::DriveCount { given, expected } => {
                write!(f, "{given} drives given, the run has {expected}")
            }
            Self::NonFinite {
                file: Some(file),
                error,
            } => write!(f, "{}: {error}", file.display()),
            Self::NonFinite { file: None, error } => error.fmt(f),
        }
    }
}

impl std::error::Error for SweepError {}

/// The nearest-rank 95th percentile: the smallest value at or above 95 % of the sample (the
/// design table's "over the masses and seeds"); `x` must not be empty.
pub fn p95(x: &[f64]) -> f64 {
    let mut s = x.to_vec();
    s.sort_by(f64::total_cmp);
    let rank = (0.95 * s.len() as f64).ceil() as usize;
    s[rank.clamp(1, s.len()) - 1]
}

/// The order in which a factorial sweep varies its axes `keys`: the [`SWEEP_KEYS`] present, then
/// the parameters by name (byte order); the last varies fastest.
pub fn axis_order<'a>(keys: impl IntoIterator<Item = &'a str>) -> Vec<&'a str> {
    let keys: Vec<&str> = keys.into_iter().collect();
    let mut order: Vec<&str> = SWEEP_KEYS
        .iter()
        .copied()
        .filter(|k| keys.contains(k))
        .collect();
    let mut params: Vec<&str> = keys
        .into_iter()
        .filter(|k| !SWEEP_KEYS.contains(k))
        .collect();
    params.sort();
    order.extend(params);
    order
}

/// Every combination of the axes' values, the last axis fastest, each condition made from the
/// default one by `assign`. The axes come in order, each read when its turn comes (so a file's
/// first bad axis is the error).
pub fn factorial<'a, V: 'a, E>(
    axes: impl IntoIterator<Item = Result<(&'a str, &'a [V]), E>>,
    mut assign: impl FnMut(&mut Condition, &str, &V) -> Result<(), E>,
) -> Result<Vec<Condition>, E> {
    let mut conditions = vec![Condition::default()];
    for axis in axes {
        let (key, values) = axis?;
        let mut next = Vec::with_capacity(conditions.len() * values.len());
        for c in &conditions {
            for v in values {
                let mut c = c.clone();
                assign(&mut c, key, v)?;
                next.push(c);
            }
        }
        conditions = next;
    }
    Ok(conditions)
}

/// The runs of a sweep, in order.
#[derive(Clone, Debug, PartialEq)]
pub struct Plan {
    /// Simulated seconds of a plain run.
    pub duration: f64,
    /// Daily exposure (s) of a plain run.
    pub exposure: f64,
    /// Internal step h (s) of a plain run.
    pub step: f64,
    /// (condition, seed) per run.
    pub runs: Vec<(usize, u64)>,
    /// The conditions, in order.
    pub conditions: Vec<Condition>,
    /// The parameters any condition sets (sorted): the parameter columns.
    pub params: Vec<String>,
    /// The duty cycles by the name the conditions give them.
    pub cycles: BTreeMap<String, Cycle>,
}

impl Plan {
    /// The plan of `conditions`, each over every seed of `seeds` (the seed innermost).
    pub fn new(
        (duration, exposure, step): (f64, f64, f64),
        conditions: Vec<Condition>,
        seeds: &[u64],
        cycles: BTreeMap<String, Cycle>,
    ) -> Self {
        let mut params: Vec<String> = Vec::new();
        for c in &conditions {
            for p in c.params.keys() {
                if !params.contains(p) {
                    params.push(p.clone());
                }
            }
        }
        params.sort();
        let runs = (0..conditions.len())
            .flat_map(|c| seeds.iter().map(move |&s| (c, s)))
            .collect();
        Plan {
            duration,
            exposure,
            step,
            runs,
            conditions,
            params,
            cycles,
        }
    }

    /// The drives of run `i`: its cycle with the run's seed and parameters (a cycle's own
    /// parameters first), or one drive.
    pub fn drives(&self, i: usize) -> RunDrives {
        let (ci, seed) = self.runs[i];
        let c = &self.conditions[ci];
        let sets: Vec<String> = c.params.iter().map(|(k, v)| format!("{k}={v}")).collect();
        match &c.cycle {
            Some(name) => {
                let mut cy = self.cycles[name].with_seed(seed);
                for p in &mut cy.periods {
                    p.drive.sets.extend(sets.iter().cloned());
                }
                RunDrives::Cycle(cy)
            }
            None => RunDrives::Single(DriveSpec {
                class: c.road.unwrap_or(DEFAULT_CLASS),
                gd_n0: c.gd_n0,
                seed,
                road_file: None,
                speed: c.speed.unwrap_or(DEFAULT_SPEED),
                step: self.step,
                measure_s: self.duration,
                sets,
            }),
        }
    }

    /// Run `i`'s day from what its drives measured (`drives`, in order).
    pub fn day(&self, i: usize, drives: &[DriveMetrics]) -> Result<DayMetrics, SweepError> {
        match self.drives(i) {
            RunDrives::Cycle(cy) => {
                if drives.len() != cy.periods.len() {
                    return Err(SweepError::DriveCount {
                        given: drives.len(),
                        expected: cy.periods.len(),
                    });
                }
                cy.day(drives)
                    .map(|(day, _)| day)
                    .map_err(|error| SweepError::NonFinite {
                        file: Some(cy.file.clone()),
                        error,
                    })
            }
            RunDrives::Single(_) => {
                let [d] = drives else {
                    return Err(SweepError::DriveCount {
                        given: drives.len(),
                        expected: 1,
                    });
                };
                single_day(d, self.exposure)
                    .map_err(|error| SweepError::NonFinite { file: None, error })
            }
        }
    }

    /// Run `i`'s day from the FMU metrics of its drives (a host ran them): each drive's measured
    /// time is the FMU meter's ([`DriveMetrics::from_fmu`]), then as [`Self::day`].
    pub fn combine(&self, i: usize, fmu: &[FmuDrive]) -> Result<DayMetrics, SweepError> {
        let specs: Vec<DriveSpec> = match self.drives(i) {
            RunDrives::Cycle(cy) => cy.periods.into_iter().map(|p| p.drive).collect(),
            RunDrives::Single(spec) => vec![spec],
        };
        if fmu.len() != specs.len() {
            return Err(SweepError::DriveCount {
                given: fmu.len(),
                expected: specs.len(),
            });
        }
        let drives: Vec<DriveMetrics> = specs
            .iter()
            .zip(fmu)
            .map(|(d, f)| DriveMetrics::from_fmu(f, d.step, d.measure_s))
            .collect();
        self.day(i, &drives)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::study::cycle::CyclePeriod;

    fn condition(speed: f64) -> Condition {
        Condition {
            speed: Some(speed),
            ..Condition::default()
        }
    }

    #[test]
    fn the_axes_vary_in_their_order_with_the_last_fastest() {
        assert_eq!(
            axis_order(["seat.k", "speed", "b", "cycle", "road"]),
            ["cycle", "road", "speed", "b", "seat.k"]
        );
        let speeds = [5.0, 10.0];
        let ks = [1.0, 2.0, 3.0];
        let axes: [Result<(&str, &[f64]), String>; 2] = [Ok(("speed", &speeds)), Ok(("k", &ks))];
        let cs = factorial(axes, |c, k, v| {
            match k {
                "speed" => c.speed = Some(*v),
                _ => {
                    c.params.insert(k.into(), v.to_string());
                }
            }
            Ok(())
        })
        .unwrap();
        let got: Vec<(f64, &str)> = cs
            .iter()
            .map(|c| (c.speed.unwrap(), c.params["k"].as_str()))
            .collect();
        assert_eq!(
            got,
            [
                (5.0, "1"),
                (5.0, "2"),
                (5.0, "3"),
                (10.0, "1"),
                (10.0, "2"),
                (10.0, "3")
            ]
        );
        let bad: [Result<(&str, &[f64]), String>; 2] = [Err("first".into()), Err("second".into())];
        assert_eq!(factorial(bad, |_, _, _| Ok(())), Err("first".into()));
    }

    #[test]
    fn runs_take_the_seed_innermost_and_cycles_the_seed_rule() {
        let period = |name: &str| CyclePeriod {
            name: name.into(),
            duration_s: 3600.0,
            drive: DriveSpec {
                class: RoadClass::D,
                gd_n0: None,
                seed: 0,
                road_file: None,
                speed: 20.0,
                step: 1e-3,
                measure_s: 30.0,
                sets: vec!["seat.k=1".into()],
            },
        };
        let cycle = Cycle {
            name: "day".into(),
            file: "day.toml".into(),
            periods: vec![period("a"), period("b")],
        };
        let mut with_cycle = Condition {
            cycle: Some("day.toml".into()),
            ..Condition::default()
        };
        with_cycle.params.insert("seat.c".into(), "500".into());
        let plan = Plan::new(
            (60.0, 28800.0, 1e-3),
            vec![condition(5.0), with_cycle],
            &[1, 3],
            BTreeMap::from([("day.toml".to_string(), cycle)]),
        );
        assert_eq!(plan.runs, [(0, 1), (0, 3), (1, 1), (1, 3)]);
        assert_eq!(plan.params, ["seat.c"]);
        let RunDrives::Single(d) = plan.drives(1) else {
            panic!("a plain run is one drive")
        };
        assert_eq!(
            (d.class, d.seed, d.speed, d.measure_s),
            (DEFAULT_CLASS, 3, 5.0, 60.0)
        );
        let RunDrives::Cycle(cy) = plan.drives(3) else {
            panic!("a cycle run is its cycle")
        };
        let seeds: Vec<u64> = cy.periods.iter().map(|p| p.drive.seed).collect();
        assert_eq!(seeds, [5, 6]);
        assert_eq!(cy.periods[0].drive.sets, ["seat.k=1", "seat.c=500"]);
        let m = DriveMetrics {
            aw: 0.5,
            mtvv: 1.0,
            vdv: 2.0,
            crest_factor: 3.0,
            measured_s: 30.0,
            lift_off_events: 0,
        };
        assert_eq!(
            plan.day(3, &[m]),
            Err(SweepError::DriveCount {
                given: 1,
                expected: 2
            })
        );
        assert_eq!(
            plan.day(3, &[m, m]).unwrap(),
            cy.day(&[m, m]).unwrap().0,
            "the cycle's own day"
        );
        assert_eq!(plan.day(0, &[m]).unwrap(), single_day(&m, 28800.0).unwrap());
    }
}
