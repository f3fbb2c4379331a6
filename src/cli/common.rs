//! Options shared by every subcommand (`--set NAME=VALUE`, `--json`) and by the ones that drive
//! the car over a road (`--road`, `--speed`, `--step`, `--seed`).

use crate::model::VehicleParams;
use crate::road::RoadClass;
use clap::Args as ClapArgs;

/// The drive of `simulate`, `exposure` and `export-system`: road, speed, internal step, seed.
#[derive(Debug, Clone, ClapArgs)]
pub struct Drive {
    /// ISO 8608 road class A-H.
    #[arg(long, default_value = "E")]
    pub road: String,
    /// Vehicle speed (m/s); 0 is a standing car, negative drives backwards along the road.
    #[arg(long, default_value_t = 10.0, allow_hyphen_values = true)]
    pub speed: f64,
    /// Internal step h (s), the FMU's solver.step. The paper used 0.08825 s.
    #[arg(long, default_value_t = 1e-3, allow_hyphen_values = true)]
    pub step: f64,
    /// Road seed (the same seed gives the same road), 0 to 2147483647.
    #[arg(long, default_value_t = 1, allow_hyphen_values = true, value_parser = super::limits::seed)]
    pub seed: u64,
}

impl Drive {
    /// The road class `--road` names.
    pub fn class(&self) -> Result<RoadClass, String> {
        RoadClass::from_letter(&self.road)
            .ok_or_else(|| format!("--road {}: expected a class letter A-H", self.road))
    }

    /// The simulator configuration of this drive for `command`, which takes the FMU parameters in
    /// `uses` (see [`super::params`]); the step, class and seed are this drive's flags.
    pub fn config(
        &self,
        common: &Common,
        command: &str,
        uses: &[super::params::Uses],
    ) -> Result<crate::sim::SimConfig, String> {
        super::params::check_step(self.step)?;
        let class = self.class()?;
        let flags = [
            ("solver.step", self.step, "--step"),
            ("road.class", class.index() as f64, "--road"),
            ("road.seed", self.seed as f64, "--seed"),
        ];
        let cfg = super::params::Parameters::resolve(
            common.params.as_deref(),
            &common.set,
            command,
            uses,
            &flags,
        )?
        .config(class, self.seed, self.step)?;
        // The road as a whole (e.g. n_min < n_max) once, before any solver is built with it.
        if let crate::sim::RoadSource::Builtin(spec) = &cfg.road {
            spec.validate().map_err(|e| e.to_string())?;
        }
        Ok(cfg)
    }
}

/// The options of the commands that drive the car over a road (`simulate`, `exposure`,
/// `export-system`): the shared ones, then the drive, in this order on every command's `--help`.
#[derive(Debug, Clone, ClapArgs)]
pub struct DriveArgs {
    /// Vehicle overrides and output format.
    #[command(flatten)]
    pub common: Common,
    /// Road, speed, internal step and seed.
    #[command(flatten)]
    pub drive: Drive,
}

impl DriveArgs {
    /// The simulator configuration of the drive for `command` with these overrides (see
    /// [`Drive::config`]).
    pub fn config(
        &self,
        command: &str,
        uses: &[super::params::Uses],
    ) -> Result<crate::sim::SimConfig, String> {
        self.drive.config(&self.common, command, uses)
    }
}

/// Mean, sample standard deviation (0 for one value), min and max of `x`.
pub fn stats(x: &[f64]) -> (f64, f64, f64, f64) {
    let n = x.len() as f64;
    let mean = x.iter().sum::<f64>() / n;
    let var = if x.len() > 1 {
        x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0)
    } else {
        0.0
    };
    let min = x.iter().copied().fold(f64::INFINITY, f64::min);
    let max = x.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    (mean, var.sqrt(), min, max)
}

/// Checks a `--duration` (s): finite, positive, at most one day
/// ([`MAX_DURATION_S`](super::limits::MAX_DURATION_S)), and from one to
/// [`MAX_STEPS_PER_RUN`](super::limits::MAX_STEPS_PER_RUN) internal steps of `step` (s).
pub fn check_duration(duration: f64, step: f64) -> Result<(), String> {
    check_duration_named(duration, step, "--duration", "--step")
}

/// [`check_duration`] for a duration and a step named `what` and `step_what` (a file's keys).
pub fn check_duration_named(
    duration: f64,
    step: f64,
    what: &str,
    step_what: &str,
) -> Result<(), String> {
    let text = crate::num::Num(duration).to_string();
    super::limits::in_range_duration(duration, what, &text, super::limits::MAX_DURATION_S)?;
    if step.is_finite() && step > 0.0 {
        super::limits::check_steps(duration, step, &format!("{what} {text}"), step_what)?;
    }
    Ok(())
}

/// Vehicle overrides and output format.
#[derive(Debug, Clone, ClapArgs)]
pub struct Common {
    /// Override an FMU parameter, e.g. `--set geometry.lf=1.5` (repeatable; the FMU's names,
    /// ranges and checks; `fullcar params` lists them); an element curve's points as one list,
    /// e.g. `--set front.damper_v=-1,0,1`.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Read parameters from an SSP parameter set (.ssv, e.g. from `fullcar params --out`);
    /// `--set` overrides it.
    #[arg(long = "params", value_name = "FILE")]
    pub params: Option<std::path::PathBuf>,
    /// Print a machine-readable JSON result on stdout instead of the text report.
    #[arg(long)]
    pub json: bool,
    /// No progress bar on stderr (it is drawn only on a terminal, for runs over a second);
    /// `modes` prints only its frequency table.
    #[arg(long, short)]
    pub quiet: bool,
}

impl Common {
    /// Prints `report` as JSON with `--json`, else runs the text report.
    pub fn emit<T: serde::Serialize>(&self, report: &T, text: impl FnOnce()) -> Result<(), String> {
        if self.json {
            super::json::emit(report)?;
        } else {
            text();
        }
        Ok(())
    }

    /// The vehicle for `command`, which takes only the vehicle parameters: Table 1 with the
    /// `--params` file and every `--set` applied; the first bad one is the error.
    pub fn vehicle(&self, command: &str) -> Result<VehicleParams, String> {
        super::params::Parameters::resolve(
            self.params.as_deref(),
            &self.set,
            command,
            super::params::VEHICLE,
            &[],
        )
        .map(|p| p.vehicle())
    }

    /// These options with only the `--set` entries a command taking `uses` accepts (for the
    /// sections of `paper`).
    pub fn only(&self, uses: &[super::params::Uses]) -> Self {
        let mut c = self.clone();
        c.set.retain(|s| super::params::takes(uses, s));
        c
    }
}

/// The ISO 8608 class whose band [mean / 2, 2 mean) holds `gd_n0` (m³): the classes are geometric
/// bands, each a factor 4 above the last ([`RoadClass::gd_n0`]); None outside A-H.
pub fn class_of(gd_n0: f64) -> Option<RoadClass> {
    use crate::road::Bound;
    RoadClass::ALL
        .into_iter()
        .find(|c| gd_n0 >= c.gd_n0(Bound::Lower) && gd_n0 < c.gd_n0(Bound::Upper))
}

/// The built-in road in words: "class E" for a class value, else its Gd(n0) and the class band
/// that holds it ("Gd(n0) = 6.170e-4 m3 (class D band)").
pub fn road_words(gd_n0: f64) -> String {
    let band = class_of(gd_n0);
    match band {
        Some(c) if (gd_n0 / c.gd_n0(crate::road::Bound::Mean) - 1.0).abs() < 1e-12 => {
            format!("class {c}")
        }
        Some(c) => format!("Gd(n0) = {gd_n0:.3e} m3 (class {c} band)"),
        None => format!("Gd(n0) = {gd_n0:.3e} m3 (outside classes A-H)"),
    }
}
