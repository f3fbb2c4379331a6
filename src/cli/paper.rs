//! `fullcar paper`: the whole paper on the built-in defaults, one section after another —
//! Table 2 (as printed and with the erratum lf = 1.50 m), Figure 3, Figure 2 at h = 1 ms and at the
//! paper's h = 0.08825 s, and the section 3.3 exposure verdict.

use super::common::{Common, Drive, DriveArgs};
use super::{exposure, frf, modes, simulate};
use std::path::PathBuf;

/// Arguments of `paper`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Shared options (applied to every section).
    #[command(flatten)]
    pub common: Common,
    /// Directory for the figures and CSV files.
    #[arg(long, default_value = "out/paper")]
    pub out: PathBuf,
    /// Road seed.
    #[arg(long, default_value_t = 1, allow_hyphen_values = true, value_parser = super::limits::seed)]
    pub seed: u64,
}

/// The sections in order: (JSON member, heading). With `--json` the command prints one object with
/// one member per section (each section's own `--json` document), else the text reports under
/// the headings.
struct Sections {
    json: bool,
    docs: serde_json::Map<String, serde_json::Value>,
}

impl Sections {
    fn run(
        &mut self,
        key: &str,
        title: &str,
        f: impl FnOnce() -> Result<(), String>,
    ) -> Result<(), String> {
        if self.json {
            let doc = super::json::capture_one(f)?;
            self.docs.insert(key.to_string(), doc);
            Ok(())
        } else {
            println!("\n=== {title} ===\n");
            f()
        }
    }
}

/// `paper` runs the paper's own solvers, steps, road class and exposure periods; only the seed has
/// a flag here. A parameter another command sets with its own flag is refused with the command that
/// does take it, whether it comes from `--set` or from the `--params` file.
fn refuse_fixed(common: &Common) -> Result<(), String> {
    let mut names: Vec<(String, String)> = Vec::new();
    for s in &common.set {
        if let Some((n, _)) = s.split_once('=') {
            names.push((n.trim().to_string(), "--set".into()));
        }
    }
    if let Some(file) = &common.params {
        for (n, text) in super::params::read_ssv(file)? {
            if !super::params::is_start_value(&n, &text) {
                names.push((n, file.display().to_string()));
            }
        }
    }
    for (name, origin) in names {
        match super::params::own_flag(&name) {
            Some("--seed") => {
                return Err(format!(
                    "{origin}: {name}: set it with `paper --seed` (the command's own option)"
                ))
            }
            Some(flag) => {
                return Err(format!(
                    "{origin}: {name}: `paper` uses the paper's own value (all three solvers, \
                     h = 1 ms and 0.08825 s, class E, four periods of 1 h); `fullcar simulate` or \
                     `fullcar exposure` take {flag} to choose it"
                ))
            }
            None => {}
        }
    }
    Ok(())
}

/// Runs every section; the first error stops the run.
pub fn run(a: &Args) -> Result<(), String> {
    use super::params::{Uses, DRIVE, SIMULATE, VEHICLE};
    // Each section gets the --set entries it takes (and the whole --params file, of which each
    // command applies its part); --json goes to every section.
    let common = |uses: &[Uses], extra: &[&str]| {
        let mut c = a.common.only(uses);
        c.set.extend(extra.iter().map(|s| s.to_string()));
        c
    };
    refuse_fixed(&a.common)?;
    let mut s = Sections {
        json: a.common.json,
        docs: serde_json::Map::new(),
    };
    // Say which vehicle the first Table 2 is for: Table 1 as printed only when nothing was set.
    let vehicle = a.common.only(VEHICLE).vehicle("paper")?;
    let table1 = vehicle == crate::model::VehicleParams::default();
    let title = if table1 {
        "Table 2: natural frequencies and mode shapes, Table 1 as printed (lf = 1.55 m)".to_string()
    } else {
        format!(
            "Table 2: natural frequencies and mode shapes, the vehicle as set (lf = {} m)",
            vehicle.lf
        )
    };
    s.run("table2", &title, || {
        modes::run(&modes::Args {
            common: common(VEHICLE, &[]),
        })
    })?;
    if (vehicle.lf - 1.5).abs() > 1e-12 {
        let title = if table1 {
            "Table 2 with lf = 1.50 m (the value the paper's Table 2 was computed with)"
        } else {
            "Table 2 with lf = 1.50 m (the value the paper's Table 2 was computed with), the other parameters as set"
        };
        s.run("table2_lf_1_50", title, || {
            modes::run(&modes::Args {
                common: common(VEHICLE, &["geometry.lf=1.5"]),
            })
        })?;
    }
    s.run(
        "figure3",
        "Figure 3: seat transmissibility at 10 m/s",
        || {
            frf::run(&frf::Args {
                common: common(VEHICLE, &[]),
                speed: 10.0,
                fmin: 0.1,
                fmax: 30.0,
                points: 600,
                out: Some(a.out.join("figure3")),
                channels: None,
            })
        },
    )?;
    // The paper's drive: class E at 10 m/s.
    let drive = |step: f64| Drive {
        road: "E".into(),
        speed: crate::paper::DRIVE_SPEED_M_S,
        step,
        seed: a.seed,
    };
    let sim = |step: f64, duration: f64, dir: &str| simulate::Args {
        opts: DriveArgs {
            common: common(SIMULATE, &[]),
            drive: drive(step),
        },
        solver: "all".into(),
        duration,
        out: Some(a.out.join(dir)),
        force: false,
        output_interval: Some(if step < 0.01 { 0.01 } else { step }),
        outputs: None,
        files: Default::default(),
    };
    s.run(
        "figure2",
        "Figure 2: the three integrators, class E road, 10 m/s, h = 1 ms",
        || simulate::run(&sim(1e-3, 20.0, "figure2")),
    )?;
    s.run(
        "figure2_paper_step",
        "Figure 2 at the paper's step h = 0.08825 s",
        || simulate::run(&sim(crate::paper::STEP_S, 20.0, "figure2_paper_step")),
    )?;
    s.run(
        "exposure",
        "Section 3.3: whole-body vibration exposure (four periods of 1 h)",
        || {
            exposure::run(&exposure::Args {
                opts: DriveArgs {
                    common: common(DRIVE, &[]),
                    drive: drive(1e-3),
                },
                duration: 600.0,
                periods: "4x1h".into(),
                seeds: 8,
                files: Default::default(),
                cycle: None,
                compare_paper: true,
                no_spread: false,
                method: exposure::Method::TimeDomain,
                trade: Default::default(),
            })
        },
    )?;
    s.run(
        "coherence_models",
        "Left/right coherence: gamma(n) of eq. 2 read as ordinary (default) or squared coherence",
        || coherence_models(&common(VEHICLE, &[]), a.seed),
    )?;
    if s.json {
        s.docs.insert(
            "out_dir".into(),
            serde_json::json!(a.out.display().to_string()),
        );
        return super::json::emit(&serde_json::Value::Object(s.docs));
    }
    println!("\nFigures and CSV files are in {}", a.out.display());
    Ok(())
}

/// aw on the paper's drive (class E, 10 m/s, 600 s, exact state space) for each reading of the
/// coherence (`road.coherence_model`), a modelling assumption the paper leaves open.
#[derive(Debug, serde::Serialize)]
struct CoherenceModels {
    /// aw (m/s²) with gamma as the ordinary coherence (cross-spectrum gamma Gd; the default).
    ordinary_aw_m_s2: f64,
    /// aw (m/s²) with gamma as the squared coherence (right = sqrt(gamma) left + ...).
    squared_aw_m_s2: f64,
}

fn coherence_models(common: &Common, seed: u64) -> Result<(), String> {
    use crate::road::{CoherenceModel, RoadClass, RoadSpec};
    use crate::sim::{RoadSource, SimConfig, Simulator};
    let aw = |model: CoherenceModel| -> Result<f64, String> {
        let vehicle = common.vehicle("paper")?;
        let cfg = SimConfig {
            vehicle,
            solver: crate::study::cycle::drive_solver(&vehicle),
            road: RoadSource::Builtin(RoadSpec {
                coherence_model: model,
                ..RoadSpec::iso8608(RoadClass::E, seed)
            }),
            ..SimConfig::default()
        };
        let mut sim = Simulator::new(cfg).map_err(|e| e.to_string())?;
        sim.advance(600.0).map_err(|e| e.to_string())?;
        Ok(sim.comfort().map_or(f64::NAN, |c| c.meter().aw()))
    };
    let r = CoherenceModels {
        ordinary_aw_m_s2: aw(CoherenceModel::Ordinary)?,
        squared_aw_m_s2: aw(CoherenceModel::Squared)?,
    };
    common.emit(&r, || {
        println!(
            "class E, 10 m/s, 600 s: aw = {:.3} m/s2 (road.coherence_model = 0, ordinary, the \
             default) vs {:.3} m/s2 (1, squared: tracks more alike, less roll)",
            r.ordinary_aw_m_s2, r.squared_aw_m_s2
        )
    })
}
