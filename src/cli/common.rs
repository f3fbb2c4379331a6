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
    #[arg(long, default_value_t = 10.0, allow_negative_numbers = true)]
    pub speed: f64,
    /// Internal step h (s). The paper used 0.08825 s.
    #[arg(long, default_value_t = 1e-3)]
    pub step: f64,
    /// Road seed (the same seed gives the same road).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
}

impl Drive {
    /// The road class `--road` names.
    pub fn class(&self) -> Result<RoadClass, String> {
        RoadClass::from_letter(&self.road)
            .ok_or_else(|| format!("--road {}: expected a class letter A-H", self.road))
    }
}

/// Checks a `--duration` (s): finite and positive.
pub fn check_duration(duration: f64) -> Result<(), String> {
    if duration.is_finite() && duration > 0.0 {
        Ok(())
    } else {
        Err(format!("--duration {duration}: must be finite and > 0 s"))
    }
}

/// Vehicle overrides and output format.
#[derive(Debug, Clone, ClapArgs)]
pub struct Common {
    /// Override a parameter, e.g. `--set geometry.lf=1.5` (repeatable; same names as the FMU).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Print a machine-readable JSON result on stdout instead of the text report.
    #[arg(long)]
    pub json: bool,
}

impl Common {
    /// Prints `report` as JSON with `--json`, else runs the text report.
    pub fn emit<T: serde::Serialize>(&self, report: &T, text: impl FnOnce()) -> Result<(), String> {
        if self.json {
            let json = serde_json::to_string_pretty(report).map_err(|e| e.to_string())?;
            println!("{json}");
        } else {
            text();
        }
        Ok(())
    }

    /// Table 1 defaults with every `--set` applied; the first bad one is the error.
    pub fn vehicle(&self) -> Result<VehicleParams, String> {
        let mut p = VehicleParams::default();
        for (name, value) in self.overrides()? {
            if p.get(&name).is_some() {
                p.set(&name, value).map_err(|e| e.to_string())?;
            } else {
                return Err(crate::model::ParamError::Unknown(name).to_string());
            }
        }
        Ok(p)
    }

    /// The `--set` pairs, parsed.
    pub fn overrides(&self) -> Result<Vec<(String, f64)>, String> {
        self.set.iter().map(|s| parse_assignment(s)).collect()
    }
}

/// Parses `NAME=VALUE` with a numeric value.
pub fn parse_assignment(s: &str) -> Result<(String, f64), String> {
    let (name, value) = s
        .split_once('=')
        .ok_or_else(|| format!("--set expects NAME=VALUE, got '{s}'"))?;
    let v: f64 = value
        .trim()
        .parse()
        .map_err(|_| format!("--set {name}: '{value}' is not a number"))?;
    Ok((name.trim().to_string(), v))
}
