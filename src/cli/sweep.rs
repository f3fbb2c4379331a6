//! `fullcar sweep FILE.toml --out DIR`: many drives or duty cycles over axes of road, speed, seed,
//! FMU parameters and duty cycles, on every core; one row per run in `DIR/results.csv`, summaries
//! over seeds, plots.
//!
//! The file (TOML):
//!
//! ```toml
//! duration = 60        # simulated seconds of a plain run (no cycle); default 60
//! exposure = "8h"      # daily exposure of a plain run (A(8), aren, VDVR); default 8 h
//! step = 0.001         # internal step h (s) of a plain run; default 1 ms
//! measure = "300s"     # optional: simulated time of every cycle period (else the cycle's own)
//! seeds = 4            # seeds 1..=4, or a list [1, 5, 9]; default 1
//! mode = "factorial"   # every combination of [axes]; or "list": the [[run]] tables
//! three_axis = true    # optional: also the seat's x and y, columns at the end (step <= 1 ms)
//! trade_offs = true    # optional: the seat's trade-offs (SEAT value, travel, working space,
//!                      # tire load), columns after those (plain runs, step <= 1 ms)
//! end_stop_gap = 0.05  # optional with trade_offs: the seat's end-stop gap (m, +-; 0.001..0.5)
//!
//! [axes]               # each a list; any other key is an FMU parameter (as `--set` takes it)
//! road = ["D", "E"]    # ISO 8608 classes
//! gd_n0 = [1e-4]       # or Gd(n0) (m3)
//! speed = [5, 10]      # m/s
//! cycle = ["day.toml"] # duty cycles (relative to this file); then no road, gd_n0, speed
//! "seat.k" = [80000, 98935]
//! ```
//!
//! Run order (the same in the Python package): factorial runs vary `cycle`, `road`, `gd_n0`,
//! `speed`, then the parameters by name (byte order), the last fastest, and the seed innermost;
//! list runs in the file's order, each over the seeds. `run` numbers them from 0. A cycle's
//! period i (1-based) of P drives seed (s − 1) P + i for the run's seed s.
//!
//! Determinism: a run's numbers depend on its inputs only (each run is one simulator on one
//! thread), rows are written as they finish and the file is sorted by `run` at the end, so the
//! table is the same bytes whatever the number of threads. Resuming: complete rows already in
//! `results.csv` are kept (checked against the file's runs), a torn last line is dropped, and
//! only the missing runs are simulated.

use super::common::{stats, Common};
use super::cycle::{self, DriveSpec, Seconds};
use super::plot::{Panel, Series};
use super::progress::Progress;
use crate::comfort::exposure;
use crate::road::{Bound, RoadClass};
use crate::study::sweep::{self, Condition, RunDrives};
use crate::study::{DayMetrics, FmuDrive};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::io::Write;
use std::path::{Path, PathBuf};

/// The sweep file's keys, for `sweep --help` (the module documentation says the same).
const FILE_HELP: &str = "\
The sweep file (TOML):

  duration = 60        # simulated seconds of a plain run (no cycle); default 60
  exposure = \"8h\"      # daily exposure of a plain run (A(8), aren, VDVR); default 8 h
  step = 0.001         # internal step h (s) of a plain run; default 1 ms
  measure = \"300s\"     # optional: simulated time of every cycle period (else the cycle's own)
  seeds = 4            # seeds 1..=4, or a list [1, 5, 9]; default 1
  mode = \"factorial\"   # every combination of [axes]; or \"list\": the [[run]] tables
  three_axis = true    # optional: also the seat's x and y, columns at the end (step <= 1 ms)
  trade_offs = true    # optional: the seat's trade-offs (SEAT value, travel, working space,
                       # tire load), columns after those (plain runs, step <= 1 ms)
  end_stop_gap = 0.05  # optional with trade_offs: the seat's end-stop gap (m, +-; 0.001..0.5)

  [axes]               # each a list; any other key is an FMU parameter (as --set takes it)
  road = [\"D\", \"E\"]    # ISO 8608 classes
  gd_n0 = [1e-4]       # or Gd(n0) (m3)
  speed = [5, 10]      # m/s
  cycle = [\"day.toml\"] # duty cycles (relative to this file); then no road, gd_n0, speed
  \"seat.k\" = [80000, 98935]

  [[run]]              # with mode = \"list\": one table per condition, the same keys as
  road = \"E\"           # [axes] but single values
  speed = 10

Durations take a unit (\"90s\", \"10min\", \"1.5h\"). Examples: examples/sweeps/*.toml.
With --method spectral: no seeds, seed axis or step (refused); summary.csv gives expected values
and percentiles over roads.";

/// Arguments of `sweep`.
#[derive(Debug, clap::Args)]
#[command(after_long_help = FILE_HELP)]
pub struct Args {
    /// The sweep file (TOML).
    pub file: PathBuf,
    /// Output directory: results.csv, summary.csv, design.csv and the figures.
    #[arg(long, required_unless_present_any = ["plan", "combine"])]
    pub out: Option<PathBuf>,
    /// Print the runs as JSON instead of simulating (header, each run's results.csv inputs and
    /// its drives with the FullCar FMU start values), for a host that runs the FMU itself.
    #[arg(long, conflicts_with_all = ["out", "combine"])]
    pub plan: bool,
    /// Read the FMU's metrics of each run's drives (JSON, `-` for stdin: a list of {"run": i,
    /// "drives": [{"aw", "mtvv", "vdv", "crest_factor": the numbers as text, "lift_off_count"}]})
    /// and print those runs' results.csv lines, combined as the sweep combines them.
    #[arg(long, value_name = "FILE", conflicts_with = "out")]
    pub combine: Option<PathBuf>,
    /// Overwrite files in --out that fullcar did not write there (its manifest `.fullcar-files`
    /// lists those it did; any other is refused without --force).
    #[arg(long)]
    pub force: bool,
    /// Worker threads, 1 to 1024 (default: every core).
    #[arg(long, allow_hyphen_values = true, value_parser = super::limits::threads)]
    pub threads: Option<usize>,
    /// FMU parameters for every run (`--params FILE.ssv`, `--set NAME=VALUE`; the sweep's own
    /// axes and a cycle's `set` on top), `--json`, `--quiet`.
    #[command(flatten)]
    pub common: Common,
    /// time-domain: simulate every run (the default); spectral: every condition's expected
    /// values and percentiles over all road realisations by the stationary method (no seeds,
    /// no results.csv; `sweep_spectral`).
    #[arg(long, value_enum, default_value_t = super::exposure::Method::TimeDomain)]
    pub method: super::exposure::Method,
}

#[derive(Debug, Deserialize)]
#[serde(untagged)]
enum Seeds {
    Count(u64),
    List(Vec<u64>),
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct SweepFile {
    duration: Option<Seconds>,
    exposure: Option<Seconds>,
    step: Option<Seconds>,
    measure: Option<Seconds>,
    seeds: Option<Seeds>,
    mode: Option<String>,
    axes: Option<toml::Table>,
    run: Option<Vec<toml::Table>>,
    three_axis: Option<bool>,
    trade_offs: Option<bool>,
    end_stop_gap: Option<f64>,
}

/// The runs of a sweep file ([`sweep::Plan`]), with the file's columns and its JSON; the flag
/// says whether the seat's three axes are measured (`three_axis = true`, [`sweep_axes`]), the
/// gap the seat designer's trade-offs' end stops (`trade_offs = true`, [`sweep_trade_offs`]).
///
/// [`sweep_trade_offs`]: super::sweep_trade_offs
pub(super) struct Plan(sweep::Plan, bool, Option<f64>);

impl std::ops::Deref for Plan {
    type Target = sweep::Plan;

    fn deref(&self) -> &sweep::Plan {
        &self.0
    }
}

fn number(key: &str, v: &toml::Value) -> Result<f64, String> {
    match v {
        toml::Value::Integer(i) => Ok(*i as f64),
        toml::Value::Float(x) => Ok(*x),
        other => Err(format!("{key}: {} is not a number", other.type_str())),
    }
}

/// Applies one `key = value` to a condition.
fn assign(c: &mut Condition, key: &str, v: &toml::Value) -> Result<(), String> {
    match key {
        "road" => {
            let s = v
                .as_str()
                .ok_or(format!("road: a class letter A-H, got a {}", v.type_str()))?;
            c.road = Some(
                RoadClass::from_letter(s)
                    .ok_or(format!("road = '{s}': expected a class letter A-H"))?,
            );
        }
        "gd_n0" => c.gd_n0 = Some(number(key, v)?),
        "speed" => {
            c.speed = Some(match v {
                toml::Value::String(t) => super::limits::quantity(t, super::limits::Kind::Speed)
                    .map_err(|e| format!("speed = {e}"))?,
                v => number(key, v)?,
            })
        }
        "cycle" => {
            c.cycle = Some(
                v.as_str()
                    .ok_or(format!("cycle: a file name, got a {}", v.type_str()))?
                    .to_string(),
            )
        }
        name => {
            c.params
                .insert(name.to_string(), cycle::value_text(name, v)?);
        }
    }
    Ok(())
}

impl Plan {
    pub(super) fn load(path: &Path) -> Result<Self, String> {
        let f: SweepFile = cycle::read_toml(path).map_err(|e| {
            // A duty cycle given where a sweep file belongs: say so, and how to sweep over it.
            let text = std::fs::read_to_string(path).unwrap_or_default();
            match text.parse::<toml::Table>() {
                Ok(t) if t.contains_key("period") => format!(
                    "{}: this is a duty-cycle file ([[period]] tables), not a sweep file: run it \
                     with `fullcar exposure --cycle {0}`, or sweep over it with `[axes] cycle = \
                     [\"{0}\"]` in a sweep file",
                    path.display()
                ),
                _ => e,
            }
        })?;
        let at = |m: String| format!("{}: {m}", path.display());
        use super::limits::{MAX_DURATION_S, MAX_EXPOSURE_S, MAX_SEED, MAX_SEEDS, MAX_SWEEP_RUNS};
        let secs =
            |s: &Option<Seconds>, key: &str, max: f64| Seconds::optional(s, key, max).map_err(at);
        let duration = secs(&f.duration, "duration", MAX_DURATION_S)?.unwrap_or(60.0);
        let exposure =
            secs(&f.exposure, "exposure", MAX_EXPOSURE_S)?.unwrap_or(exposure::EIGHT_HOURS_S);
        let measure = secs(&f.measure, "measure", MAX_DURATION_S)?;
        let step = secs(&f.step, "step", crate::solver::MAX_STEP)?.unwrap_or(1e-3);
        let seeds: Vec<u64> = match f.seeds {
            None => vec![1],
            Some(Seeds::Count(0)) => return Err(at("seeds = 0: at least one seed".into())),
            Some(Seeds::Count(n)) if n > MAX_SEEDS => {
                return Err(at(format!(
                    "seeds = {n}: more than the {MAX_SEEDS} seeds a sweep may have"
                )))
            }
            Some(Seeds::Count(n)) => (1..=n).collect(),
            Some(Seeds::List(l)) if l.is_empty() => {
                return Err(at("seeds = []: at least one seed".into()))
            }
            Some(Seeds::List(l)) if l.len() as u64 > MAX_SEEDS => {
                return Err(at(format!(
                    "seeds: {} seeds, more than the {MAX_SEEDS} a sweep may have",
                    l.len()
                )))
            }
            Some(Seeds::List(l)) => {
                if let Some(s) = l.iter().find(|&&s| s > MAX_SEED) {
                    return Err(at(format!("seeds: {s} is not in [0, {MAX_SEED}]")));
                }
                l
            }
        };
        // The number of runs from the axes' lengths, before any condition is built.
        let per_seed: Option<u64> = match (&f.axes, &f.run) {
            (Some(axes), None) => axes.values().try_fold(1u64, |n, v| {
                n.checked_mul(v.as_array().map_or(1, |a| a.len() as u64))
            }),
            (None, Some(runs)) => Some(runs.len() as u64),
            _ => Some(1),
        };
        let total = per_seed.and_then(|n| n.checked_mul(seeds.len() as u64));
        if total.is_none_or(|n| n > MAX_SWEEP_RUNS) {
            return Err(at(format!(
                "{} runs ({} per seed x {} seeds), more than the {MAX_SWEEP_RUNS} a sweep may \
                 have: split it into several sweeps or shorten its axes",
                total.map_or("over 1.8e19".to_string(), |n| n.to_string()),
                per_seed.map_or("over 1.8e19".to_string(), |n| n.to_string()),
                seeds.len()
            )));
        }
        super::common::check_duration_named(duration, step, "duration =", "step =").map_err(at)?;
        let mut conditions = Vec::new();
        match f.mode.as_deref().unwrap_or("factorial") {
            "factorial" => {
                if f.run.is_some() {
                    return Err(at("[[run]] tables need mode = \"list\"".into()));
                }
                let axes = f.axes.unwrap_or_default();
                let keys = sweep::axis_order(axes.keys().map(String::as_str));
                let values = keys.iter().map(|&k| {
                    let values = axes[k]
                        .as_array()
                        .ok_or_else(|| at(format!("axes.{k}: a list of values")))?;
                    if values.is_empty() {
                        return Err(at(format!("axes.{k}: an empty list gives no runs")));
                    }
                    Ok((k, values.as_slice()))
                });
                conditions = sweep::factorial(values, |c, k, v| {
                    assign(c, k, v).map_err(|e| at(format!("axes.{e}")))
                })?;
            }
            "list" => {
                if f.axes.is_some() {
                    return Err(at("[axes] need mode = \"factorial\"".into()));
                }
                let runs = f.run.unwrap_or_default();
                if runs.is_empty() {
                    return Err(at("mode = \"list\" needs [[run]] tables".into()));
                }
                for (i, r) in runs.iter().enumerate() {
                    let mut c = Condition::default();
                    for (k, v) in r {
                        assign(&mut c, k, v).map_err(|e| at(format!("run {}: {e}", i + 1)))?;
                    }
                    conditions.push(c);
                }
            }
            m => return Err(at(format!("mode = '{m}': \"factorial\" or \"list\""))),
        }
        let dir = path.parent().unwrap_or(Path::new(""));
        let mut cycles = BTreeMap::new();
        for c in &conditions {
            if let Some(name) = &c.cycle {
                if c.road.is_some() || c.gd_n0.is_some() || c.speed.is_some() {
                    return Err(at(format!(
                        "cycle '{name}' sets its own roads and speeds: no road, gd_n0 or speed with it"
                    )));
                }
                if !cycles.contains_key(name) {
                    cycles.insert(name.clone(), cycle::load(&dir.join(name), measure)?);
                }
            } else if c.road.is_some() && c.gd_n0.is_some() {
                return Err(at(
                    "give road (a class) or gd_n0 for a run, not both".to_string()
                ));
            }
        }
        let plan = sweep::Plan::new((duration, exposure, step), conditions, &seeds, cycles);
        // A key that is neither a sweep key nor an FMU parameter is a typo in this file.
        if let Some(p) = plan.params.iter().find(|p| !super::params::exists(p)) {
            let keys = ["road", "gd_n0", "speed", "cycle"];
            let hint = match keys.iter().find(|k| p.to_ascii_lowercase().starts_with(*k)) {
                Some(k) => format!("; did you mean '{k}'?"),
                None => super::params::did_you_mean(p),
            };
            return Err(at(format!(
                "sweep key '{p}' is neither road, gd_n0, speed, cycle nor an FMU parameter{hint} \
                 (`fullcar params` lists the parameters; `fullcar sweep --help` the keys)"
            )));
        }
        let three_axis = f.three_axis.unwrap_or(false);
        if three_axis {
            let steps = std::iter::once(plan.step).chain(
                plan.cycles
                    .values()
                    .flat_map(|c| c.periods.iter().map(|p| p.drive.step)),
            );
            if let Some(h) = steps
                .into_iter()
                .find(|&h| h > crate::sim::METER_MAX_PERIOD * (1.0 + 1e-9))
            {
                return Err(at(format!(
                    "three_axis = true: step = {h} s is too coarse for the seat's x and y meters \
                     (one sample per internal step): give step <= {} s",
                    crate::sim::METER_MAX_PERIOD
                )));
            }
        }
        let trade = super::sweep_trade_offs::gap(
            f.trade_offs,
            f.end_stop_gap,
            !plan.cycles.is_empty(),
            plan.step,
        )
        .map_err(at)?;
        Ok(Plan(plan, three_axis, trade))
    }

    pub(super) fn header(&self) -> Vec<String> {
        let mut h: Vec<String> = ["run", "cycle", "road", "gd_n0_m3", "speed_m_s", "seed"]
            .map(String::from)
            .to_vec();
        h.extend(self.params.iter().cloned());
        h.extend(
            [
                "step_s",
                "duration_s",
                "exposure_s",
                "aw_m_s2",
                "mtvv_m_s2",
                "vdv_m_s1_75",
                "crest_factor",
                "a8_m_s2",
                "aren_m_s2",
                "vdvr_m_s1_75",
                "lift_off_count",
            ]
            .map(String::from),
        );
        if self.1 {
            h.extend(super::sweep_axes::COLUMNS.map(String::from));
        }
        if self.2.is_some() {
            h.extend(super::sweep_trade_offs::columns_header());
        }
        h
    }

    /// The defining columns of run `i` (everything up to the metrics).
    pub(super) fn inputs(&self, i: usize) -> Vec<String> {
        let (ci, seed) = self.runs[i];
        let c = &self.conditions[ci];
        let mut v = vec![i.to_string()];
        match &c.cycle {
            Some(name) => {
                let cy = &self.cycles[name];
                v.extend([name.clone(), String::new(), String::new(), String::new()]);
                v.push(seed.to_string());
                v.extend(
                    self.params
                        .iter()
                        .map(|p| c.params.get(p).cloned().unwrap_or_default()),
                );
                v.push(csv(cy.periods[0].drive.step));
                v.push(csv(cy.measured_s()));
                v.push(csv(cy.exposure_s()));
            }
            None => {
                let class = c.road.unwrap_or(crate::study::sweep::DEFAULT_CLASS);
                let gd = c.gd_n0.unwrap_or(class.gd_n0(Bound::Mean));
                v.extend([
                    String::new(),
                    class.letter().to_string(),
                    csv(gd),
                    csv(c.speed.unwrap_or(crate::study::sweep::DEFAULT_SPEED)),
                    seed.to_string(),
                ]);
                v.extend(
                    self.params
                        .iter()
                        .map(|p| c.params.get(p).cloned().unwrap_or_default()),
                );
                v.push(csv(self.step));
                v.push(csv(self.duration));
                v.push(csv(self.exposure));
            }
        }
        v
    }

    /// Checks every run's inputs (parameters, speeds, roads) before anything is simulated or
    /// written; the first bad one is the error, naming the run.
    fn check(&self, base: &Common) -> Result<(), String> {
        let mut seen = vec![false; self.conditions.len()];
        for i in 0..self.runs.len() {
            let ci = self.runs[i].0;
            if std::mem::replace(&mut seen[ci], true) {
                continue;
            }
            let specs = match self.drives(i) {
                RunDrives::Cycle(cy) => cy.periods.into_iter().map(|p| p.drive).collect(),
                RunDrives::Single(spec) => vec![spec],
            };
            for s in &specs {
                cycle::drive_config(base, s).map_err(|e| format!("run {i}: {e}"))?;
            }
        }
        Ok(())
    }

    /// Simulates run `i`: its metrics columns.
    fn simulate(&self, i: usize, base: &Common) -> Result<Vec<String>, String> {
        let bar = Progress::new(0).quiet(true);
        let (m, axes, trade) = match self.drives(i) {
            RunDrives::Cycle(cy) => {
                let r = cycle::evaluate_axes(&cy, base, &bar, self.1)?;
                (r.day, r.drives.into_iter().map(|d| d.axes).collect(), None)
            }
            RunDrives::Single(spec) => {
                let d = cycle::run_drive_meters(base, &spec, &bar, self.1, self.2)?;
                let day = self.day(i, &[d.metrics]).map_err(|e| e.to_string())?;
                (day, vec![d.axes], d.trade)
            }
        };
        let mut v = columns(&m)?;
        if self.1 {
            let xy = super::sweep_axes::cli_xy(&axes)?;
            v.extend(super::sweep_axes::columns(&m.daily.periods, &xy)?);
        }
        if self.2.is_some() {
            v.extend(super::sweep_trade_offs::columns(trade.as_ref())?);
        }
        Ok(v)
    }

    /// The plan as JSON: the header, and per run its results.csv inputs and its drives, each
    /// with its exposure time and the FullCar FMU start values that simulate it (the state-space
    /// solver and the built-in road, as `sweep` runs it; the drive's `set` entries last).
    fn plan_json(&self) -> serde_json::Value {
        use serde_json::json;
        let drive = |name: &str, exposure_s: f64, d: &DriveSpec| {
            let mut starts = d.fmu_starts();
            if self.1 {
                starts.push(("seat.axes".into(), "1".into()));
            }
            json!({
                "name": name,
                "exposure_s": exposure_s,
                "step": d.step,
                "measure_s": d.measure_s,
                "road_file": d.road_file.as_ref().map(|f| f.display().to_string()),
                "starts": starts,
            })
        };
        let runs: Vec<serde_json::Value> = (0..self.runs.len())
            .map(|i| {
                let drives: Vec<serde_json::Value> = match self.drives(i) {
                    RunDrives::Cycle(cy) => cy
                        .periods
                        .iter()
                        .map(|p| drive(&p.name, p.duration_s, &p.drive))
                        .collect(),
                    RunDrives::Single(spec) => vec![drive("run", self.exposure, &spec)],
                };
                json!({"run": i, "inputs": self.inputs(i), "drives": drives})
            })
            .collect();
        json!({"header": self.header(), "runs": runs})
    }
}

/// The metric columns of a day, each number checked first (no row from a number that is not one).
fn columns(m: &DayMetrics) -> Result<Vec<String>, String> {
    crate::finite::check(
        [
            ("aw", m.aw),
            ("MTVV", m.mtvv),
            ("VDV", m.vdv),
            ("crest factor", m.crest_factor),
        ],
        m.daily.exposure_s,
    )
    .and_then(|()| crate::finite::daily(&m.daily, m.daily.exposure_s))
    .map_err(|e| e.to_string())?;
    Ok(vec![
        csv(m.aw),
        csv(m.mtvv),
        csv(m.vdv),
        csv(m.crest_factor),
        csv(m.daily.eu_a8.value),
        csv(m.daily.nho09_aren.value),
        csv(m.daily.nho09_vdvr.value),
        m.lift_off.to_string(),
    ])
}

/// One run's FMU metrics for `--combine`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct CombineRun {
    run: usize,
    drives: Vec<FmuDrive>,
}

/// `sweep --combine FILE`: the results.csv line of every run given, in the order given.
fn combine(plan: &Plan, file: &Path) -> Result<(), String> {
    let limit = super::limits::MAX_COMBINE_BYTES;
    let text = if file == Path::new("-") {
        // Bounded like every file input: the read stops at limit + 1 bytes.
        use std::io::Read;
        let mut bytes = Vec::new();
        std::io::stdin()
            .take(limit + 1)
            .read_to_end(&mut bytes)
            .map_err(|e| format!("--combine -: stdin: {e}"))?;
        if bytes.len() as u64 > limit {
            return Err(format!(
                "--combine -: more than the {limit} bytes the metrics may have"
            ));
        }
        String::from_utf8(bytes).map_err(|e| format!("--combine -: not UTF-8 text: {e}"))?
    } else {
        super::limits::read_text(file, "--combine", limit)?
    };
    let runs: Vec<CombineRun> = serde_json::from_str(&text).map_err(|e| {
        format!(
            "--combine {}: {e}; expected a JSON list of runs, each {{\"run\": N, \"drives\": \
             [{{\"aw\": m/s2, \"mtvv\": m/s2, \"vdv\": m/s1.75, \"crest_factor\": x, \
             \"lift_off_count\": n}}, ...]}} with one drive per period of the run (1 without a \
             cycle), as the FullCar FMU's comfort.* and tire.lift_off_count outputs give them",
            file.display()
        )
    })?;
    if plan.2.is_some() {
        return Err(
            "--combine: the sweep has trade_offs = true, whose columns the FMU's \
                    metrics do not carry yet: run it with `fullcar sweep` (the trade-offs come \
                    from the command line's own drives)"
                .into(),
        );
    }
    let mut out = String::new();
    for r in &runs {
        if r.run >= plan.runs.len() {
            return Err(format!(
                "--combine: run {} is not in the sweep ({} runs)",
                r.run,
                plan.runs.len()
            ));
        }
        let mut v = plan.inputs(r.run);
        let day = plan
            .combine(r.run, &r.drives)
            .map_err(|e| format!("run {}: {e}", r.run))?;
        v.extend(columns(&day).map_err(|e| format!("run {}: {e}", r.run))?);
        if plan.1 {
            let xy = r
                .drives
                .iter()
                .enumerate()
                .map(|(k, d)| {
                    d.axes.as_ref().map(super::sweep_axes::Xy::of_fmu).ok_or_else(|| {
                        format!(
                            "run {}: drive {k}: the sweep has three_axis = true: give the \
                             drive's \"axes\": {{\"aw_x\", \"vdv_x\", \"aw_y\", \"vdv_y\"}} (the FMU's \
                             comfort_x.aw, comfort_x.vdv, comfort_y.aw, comfort_y.vdv with \
                             seat.axes = 1)",
                            r.run
                        )
                    })
                })
                .collect::<Result<Vec<_>, _>>()?;
            v.extend(
                super::sweep_axes::columns(&day.daily.periods, &xy)
                    .map_err(|e| format!("run {}: {e}", r.run))?,
            );
        }
        out.push_str(&v.join(","));
        out.push('\n');
    }
    super::stdout::write_all(&out)
}

/// Largest results.csv a sweep resumes from: 1 GiB (10^5 runs take 30 MB).
const MAX_RESULTS_BYTES: u64 = 1 << 30;

/// The check written with a row into `results.csv.check`: FNV-1a (64 bit) of the row's text. It
/// tells a row edited by hand or torn by a crash from the one the sweep wrote (it is no
/// signature: whoever edits both files on purpose can forge it).
fn row_check(line: &str) -> String {
    super::out_dir::fnv(line.as_bytes())
}

/// The checks of `results.csv.check` by run (missing or malformed lines give no check).
fn read_checks(path: &Path) -> Result<BTreeMap<usize, String>, String> {
    if !path.exists() {
        return Ok(BTreeMap::new());
    }
    let text = super::limits::read_text(path, "--out", MAX_RESULTS_BYTES)?;
    Ok(text
        .lines()
        .filter_map(|l| {
            let (i, c) = l.split_once(',')?;
            Some((i.parse().ok()?, c.to_string()))
        })
        .collect())
}

/// A number of the CSV files: the shortest text that reads back exactly, in exponent form where
/// the plain one would be long ("3.4e-15", not "0.0000000000000034").
fn csv(x: f64) -> String {
    super::output::csv_number(x)
}

/// Rewrites verified rows of an earlier version's files in today's number format (same values:
/// the text reads back exactly), so that a condition's rows group together in summary.csv
/// whichever version wrote them. Returns how many rows changed.
fn normalize(rows: &mut BTreeMap<usize, String>, plan: &Plan, header: &[String]) -> usize {
    let n_inputs = n_inputs(header);
    let lift_c = column(header, "lift_off_count");
    let mut changed = 0;
    for (i, line) in rows.iter_mut() {
        let mut fields = plan.inputs(*i);
        for (k, f) in line.split(',').enumerate().skip(n_inputs) {
            fields.push(match (k != lift_c, f.parse::<f64>()) {
                (true, Ok(x)) => csv(x),
                _ => f.to_string(),
            });
        }
        let text = fields.join(",");
        if text != *line {
            *line = text;
            changed += 1;
        }
    }
    changed
}

/// Keeps of `rows` only those whose check in `checks` matches; the others are simulated again
/// (and said so on stderr). Returns how many were dropped.
fn verify(
    rows: &mut BTreeMap<usize, String>,
    checks: &BTreeMap<usize, String>,
    path: &Path,
) -> usize {
    let bad: Vec<usize> = rows
        .iter()
        .filter(|(i, line)| checks.get(i) != Some(&row_check(line)))
        .map(|(i, _)| *i)
        .collect();
    for i in &bad {
        rows.remove(i);
    }
    if !bad.is_empty() {
        let list: Vec<String> = bad.iter().take(10).map(|i| i.to_string()).collect();
        eprintln!(
            "warning: {}: {} row(s) do not match the check written with them (edited, or written \
             by another tool): run(s) {}{} are simulated again",
            path.display(),
            bad.len(),
            list.join(", "),
            if bad.len() > 10 { ", ..." } else { "" }
        );
    }
    bad.len()
}

/// Writes `text` to `path` through a temporary file and a rename (never half a file).
fn replace_file(path: &Path, text: &str) -> Result<(), String> {
    let mut tmp = path.as_os_str().to_owned();
    tmp.push(".tmp");
    let tmp = PathBuf::from(tmp);
    std::fs::write(&tmp, text).map_err(|e| format!("{}: {e}", tmp.display()))?;
    std::fs::rename(&tmp, path).map_err(|e| format!("{}: {e}", path.display()))
}

/// The table and its checks in run order.
fn write_table(
    path: &Path,
    check_path: &Path,
    header: &[String],
    rows: &BTreeMap<usize, String>,
) -> Result<(), String> {
    let mut text = header.join(",") + "\n";
    let mut checks = String::new();
    for (i, line) in rows {
        text.push_str(line);
        text.push('\n');
        checks.push_str(&format!("{i},{}\n", row_check(line)));
    }
    replace_file(check_path, &checks)?;
    replace_file(path, &text)
}

/// Two fields are the same input: the same text, or the same number.
fn same(a: &str, b: &str) -> bool {
    a == b || matches!((a.parse::<f64>(), b.parse::<f64>()), (Ok(x), Ok(y)) if x == y)
}

/// The complete rows of an earlier run of the same sweep in `path`, by run number; a torn last
/// line (a killed sweep) is cut off the file.
fn resume(path: &Path, plan: &Plan, header: &[String]) -> Result<BTreeMap<usize, String>, String> {
    let mut rows = BTreeMap::new();
    if !path.exists() {
        return Ok(rows);
    }
    let text = super::limits::read_text(path, "--out", MAX_RESULTS_BYTES)?;
    let at = |m: String| format!("{}: {m}", path.display());
    let complete = match text.rfind('\n') {
        Some(i) => &text[..=i],
        None => "",
    };
    if complete.len() < text.len() {
        let f = std::fs::OpenOptions::new()
            .write(true)
            .open(path)
            .map_err(|e| at(e.to_string()))?;
        f.set_len(complete.len() as u64)
            .map_err(|e| at(e.to_string()))?;
    }
    let mut lines = complete.lines();
    match lines.next() {
        None => return Ok(rows),
        Some(h) if h == header.join(",") => {}
        Some(_) => {
            return Err(at(
                "holds the results of another sweep (its columns differ): use another --out or remove it"
                    .into(),
            ))
        }
    }
    let n_inputs = n_inputs(header);
    for (k, line) in lines.enumerate() {
        let fields: Vec<&str> = line.split(',').collect();
        let bad = |m: &str| at(format!("line {}: {m}", k + 2));
        if fields.len() != header.len() {
            return Err(bad("wrong number of columns"));
        }
        let i: usize = fields[0].parse().map_err(|_| bad("run is not a number"))?;
        if i >= plan.runs.len() {
            return Err(bad("run number beyond this sweep's runs"));
        }
        let want = plan.inputs(i);
        if !want
            .iter()
            .zip(&fields[..n_inputs])
            .all(|(a, b)| same(a, b))
        {
            return Err(bad(
                "its inputs differ from this sweep file's run of that number: use another --out",
            ));
        }
        if rows.insert(i, line.to_string()).is_some() {
            return Err(bad("run given twice"));
        }
    }
    Ok(rows)
}

/// Every file `sweep` may write into `--out` (claimed before any run, see [`super::out_dir`]).
const OUT_FILES: [&str; 10] = [
    "results.csv",
    "results.csv.tmp",
    "results.csv.check",
    "results.csv.check.tmp",
    "summary.csv",
    "design.csv",
    "aren_vs_speed.svg",
    "aren_vs_speed.png",
    "seat_design_map.svg",
    "seat_design_map.png",
];

/// The `sweep --json` document.
#[derive(Serialize)]
struct Report {
    file: String,
    out: String,
    runs: usize,
    resumed: usize,
    threads: usize,
    /// Runs whose tires lifted off (total tire force below zero): their results are not a real
    /// car's.
    lift_off_runs: usize,
    files: Vec<String>,
}

/// Checks the command's `--params` and `--set` once, before any thread starts.
pub(super) fn check_base(common: &Common) -> Result<(), String> {
    super::params::Parameters::resolve(
        common.params.as_deref(),
        &common.set,
        "exposure",
        super::params::DRIVE,
        &[],
    )
    .map(|_| ())
}

/// Runs `sweep`.
pub fn run(a: &Args) -> Result<(), String> {
    if a.method == super::exposure::Method::Spectral {
        return Err("internal: --method spectral runs sweep_spectral::run".into());
    }
    let plan = Plan::load(&a.file)?;
    if a.plan {
        return super::json::emit(&plan.plan_json());
    }
    if let Some(f) = &a.combine {
        return combine(&plan, f);
    }
    let out = a.out.as_ref().ok_or("--out is required")?;
    check_base(&a.common)?;
    plan.check(&a.common)?;
    super::out_dir::claim(
        out,
        &OUT_FILES,
        &["results.csv", "results.csv.check"],
        "sweep",
        a.force,
    )?;
    let path = out.join("results.csv");
    let header = plan.header();
    let check_path = out.join("results.csv.check");
    let mut done = resume(&path, &plan, &header)?;
    let dropped = verify(&mut done, &read_checks(&check_path)?, &path);
    if normalize(&mut done, &plan, &header) + dropped > 0 {
        // The file holds only verified rows, in today's number format, before any new one is
        // appended.
        write_table(&path, &check_path, &header, &done)?;
    }
    let resumed = done.len();
    let mut checks = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(&check_path)
        .map_err(|e| format!("{}: {e}", check_path.display()))?;
    let mut file = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(&path)
        .map_err(|e| format!("{}: {e}", path.display()))?;
    if std::fs::metadata(&path).map(|m| m.len()).unwrap_or(0) == 0 {
        writeln!(file, "{}", header.join(",")).map_err(|e| e.to_string())?;
    }
    let todo: Vec<usize> = (0..plan.runs.len())
        .filter(|i| !done.contains_key(i))
        .collect();
    let threads = a
        .threads
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
        .max(1)
        .min(todo.len().max(1));
    let bar = Progress::new(plan.runs.len() as u64).quiet(a.common.quiet);
    bar.message(format!("{} runs ", plan.runs.len()));
    bar.set(resumed as u64);
    let next = std::sync::atomic::AtomicUsize::new(0);
    let stop = std::sync::atomic::AtomicBool::new(false);
    let (tx, rx) = std::sync::mpsc::channel::<Result<(usize, String), String>>();
    let mut first_error = None;
    std::thread::scope(|s| {
        for _ in 0..threads {
            let tx = tx.clone();
            let (plan, todo, next, stop, common) = (&plan, &todo, &next, &stop, &a.common);
            s.spawn(move || loop {
                use std::sync::atomic::Ordering::SeqCst;
                if stop.load(SeqCst) {
                    break;
                }
                let k = next.fetch_add(1, SeqCst);
                let Some(&i) = todo.get(k) else { break };
                let row = plan.simulate(i, common).map(|m| {
                    let mut v = plan.inputs(i);
                    v.extend(m);
                    (i, v.join(","))
                });
                let failed = row.is_err();
                if tx.send(row.map_err(|e| format!("run {i}: {e}"))).is_err() || failed {
                    stop.store(true, SeqCst);
                    break;
                }
            });
        }
        drop(tx);
        for r in rx {
            match r {
                Ok((i, line)) => {
                    // One write per complete line, flushed: a kill leaves whole rows and at most
                    // one torn line, which the next run drops.
                    let ok = file
                        .write_all(format!("{line}\n").as_bytes())
                        .and_then(|()| file.flush())
                        .and_then(|()| {
                            writeln!(checks, "{i},{}", row_check(&line))
                                .and_then(|()| checks.flush())
                        });
                    if let Err(e) = ok {
                        first_error.get_or_insert(format!("{}: {e}", path.display()));
                        stop.store(true, std::sync::atomic::Ordering::SeqCst);
                    }
                    done.insert(i, line);
                    bar.inc_set();
                }
                Err(e) => {
                    first_error.get_or_insert(e);
                    stop.store(true, std::sync::atomic::Ordering::SeqCst);
                }
            }
        }
    });
    bar.finish();
    if super::interrupt::requested() {
        return Err(format!(
            "interrupted (Ctrl-C): {} of {} runs are in {}; the same command resumes the sweep",
            done.len(),
            plan.runs.len(),
            path.display()
        ));
    }
    if let Some(e) = first_error {
        return Err(e);
    }
    // The table in run order, whatever order the threads finished in.
    write_table(&path, &check_path, &header, &done)?;
    let mut files = vec![path.display().to_string()];
    files.extend(summaries(&header, &done, out)?);
    super::out_dir::record(out, &OUT_FILES)?;
    let lift_c = column(&header, "lift_off_count");
    let lift_off_runs = done
        .values()
        .filter(|l| l.split(',').nth(lift_c).is_some_and(|v| v != "0"))
        .count();
    let report = Report {
        file: a.file.display().to_string(),
        out: out.display().to_string(),
        runs: plan.runs.len(),
        resumed,
        threads,
        lift_off_runs,
        files,
    };
    a.common.emit(&report, || {
        println!(
            "sweep {}: {} ({} from an earlier run of it), {}",
            report.file,
            super::output::count(report.runs, "run", "runs"),
            report.resumed,
            super::output::count(report.threads, "thread", "threads")
        );
        if report.lift_off_runs > 0 {
            println!(
                "warning: tire lift-off in {} of {}: the linear tire pulled a wheel down, so \
                 those results are not a real car's (results.csv lift_off_count, summary.csv \
                 lift_off_runs, rings in aren_vs_speed)",
                report.lift_off_runs,
                super::output::count(report.runs, "run", "runs")
            );
        } else {
            println!("tire lift-off: none in any run");
        }
        for f in &report.files {
            println!("wrote {f}");
        }
    })
}

/// Position of column `name` in `header` (the sweep's own header has it).
fn column(header: &[String], name: &str) -> usize {
    header.iter().position(|h| h == name).expect("column")
}

/// The defining columns' count: every column before the metrics, which start at aw.
fn n_inputs(header: &[String]) -> usize {
    column(header, "aw_m_s2")
}

fn fraction(x: &[f64], level: f64) -> f64 {
    x.iter().filter(|&&v| v > level).count() as f64 / x.len() as f64
}

/// summary.csv (per condition over seeds), design.csv and the figures; returns the files written.
fn summaries(
    header: &[String],
    rows: &BTreeMap<usize, String>,
    out: &Path,
) -> Result<Vec<String>, String> {
    let col = |name: &str| header.iter().position(|h| h == name).expect("column");
    let (aren_c, vdvr_c, aw_c) = (col("aren_m_s2"), col("vdvr_m_s1_75"), col("aw_m_s2"));
    let lift_c = col("lift_off_count");
    let table: Vec<Vec<String>> = rows
        .values()
        .map(|l| l.split(',').map(String::from).collect())
        .collect();
    let num = |r: &Vec<String>, c: usize| r[c].parse::<f64>().unwrap_or(f64::NAN);
    // Conditions: every input column but run and seed, in run order.
    let seed_c = col("seed");
    let n_inputs = n_inputs(header);
    let key_cols: Vec<usize> = (1..n_inputs).filter(|&c| c != seed_c).collect();
    // Linear in the rows (a sweep may have 10^5): each key's group found by a hash map.
    let mut groups: Vec<(Vec<String>, Vec<usize>)> = Vec::new();
    let mut index: std::collections::HashMap<Vec<String>, usize> = Default::default();
    for (ri, r) in table.iter().enumerate() {
        let key: Vec<String> = key_cols.iter().map(|&c| r[c].clone()).collect();
        match index.get(&key) {
            Some(&g) => groups[g].1.push(ri),
            None => {
                index.insert(key.clone(), groups.len());
                groups.push((key, vec![ri]));
            }
        }
    }
    let aren_l = exposure::NHO09_AREN;
    let vdvr_l = exposure::NHO09_VDVR;
    let mut s = key_cols
        .iter()
        .map(|&c| header[c].clone())
        .collect::<Vec<_>>()
        .join(",");
    s.push_str(",seeds,aw_mean_m_s2,aren_mean_m_s2,aren_std_m_s2,aren_min_m_s2,aren_max_m_s2,aren_above_action,aren_above_limit,vdvr_mean_m_s1_75,vdvr_above_action,vdvr_above_limit,lift_off_runs,lift_off_events");
    // The three axes (three_axis = true), after the z-only columns.
    let axes_c = header
        .iter()
        .position(|h| h == "eu_a8_axes_m_s2")
        .map(|eu| (eu, col("eu_a8_axis"), col("aren_resultant_m_s2")));
    if axes_c.is_some() {
        s.push_str(super::sweep_axes::SUMMARY);
    }
    // The trade-offs (trade_offs = true), after the three axes.
    let trade = header.iter().any(|h| h == "seat_value_pct");
    if trade {
        s.push_str(super::sweep_trade_offs::SUMMARY);
    }
    s.push('\n');
    for (key, members) in &groups {
        let aren: Vec<f64> = members.iter().map(|&r| num(&table[r], aren_c)).collect();
        let vdvr: Vec<f64> = members.iter().map(|&r| num(&table[r], vdvr_c)).collect();
        let aw: Vec<f64> = members.iter().map(|&r| num(&table[r], aw_c)).collect();
        let (m, sd, lo, hi) = stats(&aren);
        let lifts: Vec<u64> = members
            .iter()
            .map(|&r| table[r][lift_c].parse().unwrap_or(0))
            .collect();
        s.push_str(&format!(
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
            key.join(","),
            members.len(),
            csv(stats(&aw).0),
            csv(m),
            csv(sd),
            csv(lo),
            csv(hi),
            csv(fraction(&aren, aren_l.action)),
            csv(fraction(&aren, aren_l.limit)),
            csv(stats(&vdvr).0),
            csv(fraction(&vdvr, vdvr_l.action)),
            csv(fraction(&vdvr, vdvr_l.limit)),
            lifts.iter().filter(|&&n| n > 0).count(),
            lifts.iter().sum::<u64>(),
        ));
        if let Some((eu_c, axis_c, res_c)) = axes_c {
            let eu: Vec<f64> = members.iter().map(|&r| num(&table[r], eu_c)).collect();
            let res: Vec<f64> = members.iter().map(|&r| num(&table[r], res_c)).collect();
            let axes: Vec<&str> = members.iter().map(|&r| table[r][axis_c].as_str()).collect();
            s.insert_str(
                s.len() - 1,
                &format!(
                    ",{},{},{},{},{}",
                    csv(stats(&eu).0),
                    csv(fraction(&eu, exposure::EU_A8.limit)),
                    super::sweep_axes::most(&axes),
                    csv(stats(&res).0),
                    csv(fraction(&res, aren_l.limit)),
                ),
            );
        }
        if trade {
            let runs: Vec<&Vec<String>> = members.iter().map(|&r| &table[r]).collect();
            s.insert_str(
                s.len() - 1,
                &super::sweep_trade_offs::summary(header, &runs),
            );
        }
    }
    let mut files = Vec::new();
    let summary = out.join("summary.csv");
    std::fs::write(&summary, s).map_err(|e| format!("{}: {e}", summary.display()))?;
    files.push(summary.display().to_string());

    // aren against speed per road, with the seeds' band (mean ± one standard deviation).
    let (road_c, gd_c, speed_c) = (col("road"), col("gd_n0_m3"), col("speed_m_s"));
    let plain: Vec<&Vec<String>> = table
        .iter()
        .filter(|r| r[col("cycle")].is_empty())
        .collect();
    let mut speeds: Vec<f64> = plain.iter().map(|r| num(r, speed_c)).collect();
    speeds.sort_by(f64::total_cmp);
    speeds.dedup();
    if speeds.len() >= 2 {
        let mut roads: Vec<(String, String)> = Vec::new();
        for r in &plain {
            let k = (r[road_c].clone(), r[gd_c].clone());
            if !roads.contains(&k) {
                roads.push(k);
            }
        }
        let mut bands = Vec::new();
        let mut lines = Vec::new();
        let mut lifted = Vec::new();
        for (k, (road, gd)) in roads.iter().enumerate() {
            let mut mean = Vec::new();
            let mut lo = Vec::new();
            let mut hi = Vec::new();
            for &v in &speeds {
                let here: Vec<&&Vec<String>> = plain
                    .iter()
                    .filter(|r| r[road_c] == *road && r[gd_c] == *gd && num(r, speed_c) == v)
                    .collect();
                let x: Vec<f64> = here.iter().map(|r| num(r, aren_c)).collect();
                if x.is_empty() {
                    continue;
                }
                let (m, sd, _, _) = stats(&x);
                mean.push((v, m));
                lo.push((v, m - sd));
                hi.push((v, m + sd));
                if here.iter().any(|r| r[lift_c] != "0") {
                    lifted.push((v, m));
                }
            }
            let color = super::plot::palette(k);
            let name = format!("{road} ({:.2e} m3)", gd.parse::<f64>().unwrap_or(f64::NAN));
            let band = format!("{name} mean +- 1 sd over seeds");
            bands.push(Series::band(band, &lo, &hi).with_color(color));
            lines.push(Series::solid(format!("{name} mean"), mean).with_color(color));
        }
        let mut series = bands;
        series.extend(lines);
        if !lifted.is_empty() {
            series.push(
                Series::markers("tire lift-off in a run", lifted)
                    .with_color(plotters::style::RGBColor(0, 0, 0)),
            );
        }
        let (v0, v1) = (speeds[0], speeds[speeds.len() - 1]);
        let level = |y: f64| vec![(v0, y), (v1, y)];
        series.push(
            Series::solid("NHO-09 limit 1.1 m/s2", level(aren_l.limit))
                .with_color(super::plot::LIMIT_COLOR),
        );
        series.push(
            Series::dashed(
                format!("EU limit (ELV) {} m/s2", exposure::EU_A8.limit),
                level(exposure::EU_A8.limit),
            )
            .with_color(super::plot::LIMIT_COLOR),
        );
        series.push(
            Series::solid(
                format!("action value {} m/s2 (EU, NHO-09)", aren_l.action),
                level(aren_l.action),
            )
            .with_color(super::plot::ACTION_COLOR),
        );
        figure(
            out.join("aren_vs_speed.svg"),
            "NHO-09 aren against speed (over seeds and the other axes)",
            ("speed (m/s)", "aren (m/s2)"),
            series,
            (900, 520),
            &mut files,
        )?;
    }

    // The seat design map: over seat.k x seat.c, the 95th percentile of aren over everything
    // else (occupants' masses, roads' seeds), with the 1.1 m/s2 limit.
    if let (Some(kc), Some(cc)) = (
        header.iter().position(|h| h == "seat.k"),
        header.iter().position(|h| h == "seat.c"),
    ) {
        let mut ks: Vec<f64> = table.iter().map(|r| num(r, kc)).collect();
        let mut cs: Vec<f64> = table.iter().map(|r| num(r, cc)).collect();
        for v in [&mut ks, &mut cs] {
            v.sort_by(f64::total_cmp);
            v.dedup();
        }
        let mut d =
            String::from("seat.k,seat.c,runs,aren_mean_m_s2,aren_p95_m_s2,aren_above_limit\n");
        let mut grid = vec![vec![f64::NAN; cs.len()]; ks.len()];
        for (i, &k) in ks.iter().enumerate() {
            for (j, &c) in cs.iter().enumerate() {
                let x: Vec<f64> = table
                    .iter()
                    .filter(|r| num(r, kc) == k && num(r, cc) == c)
                    .map(|r| num(r, aren_c))
                    .collect();
                if x.is_empty() {
                    continue;
                }
                grid[i][j] = sweep::p95(&x);
                d.push_str(&format!(
                    "{},{},{},{},{},{}\n",
                    csv(k),
                    csv(c),
                    x.len(),
                    csv(stats(&x).0),
                    csv(grid[i][j]),
                    csv(fraction(&x, aren_l.limit))
                ));
            }
        }
        let design = out.join("design.csv");
        std::fs::write(&design, d).map_err(|e| format!("{}: {e}", design.display()))?;
        files.push(design.display().to_string());
        if ks.len() >= 2 && cs.len() >= 2 && !ks.iter().any(|k| k.is_nan()) {
            let finite: Vec<f64> = grid
                .iter()
                .flatten()
                .copied()
                .filter(|v| v.is_finite())
                .collect();
            let (_, _, lo, hi) = stats(&finite);
            // Drawn in kN/m (round tick labels); the contour levels in increasing order, the
            // limit's among them, so the legend reads in order.
            let kn = |pts: Vec<(f64, f64)>| -> Vec<(f64, f64)> {
                pts.into_iter().map(|(k, c)| (k / 1000.0, c)).collect()
            };
            let mut contours: Vec<(f64, Series)> = levels(lo, hi)
                .into_iter()
                .filter(|l| (l - aren_l.limit).abs() > 1e-9)
                .map(|l| {
                    let pts = kn(contour(&ks, &cs, &grid, l));
                    (l, Series::dashed(format!("p95 aren = {l} m/s2"), pts))
                })
                .collect();
            contours.push((
                aren_l.limit,
                Series::solid(
                    format!("p95 aren = {} m/s2 (NHO-09 limit)", aren_l.limit),
                    kn(contour(&ks, &cs, &grid, aren_l.limit)),
                )
                .with_color(super::plot::LIMIT_COLOR),
            ));
            contours.sort_by(|a, b| a.0.total_cmp(&b.0));
            let mut series: Vec<Series> = contours.into_iter().map(|(_, s)| s).collect();
            // Every grid point, marked by its side of the limit: the acceptable region at a
            // glance, and where the contours are interpolated from.
            let mut within = Vec::new();
            let mut above = Vec::new();
            for (i, &k) in ks.iter().enumerate() {
                for (j, &c) in cs.iter().enumerate() {
                    match grid[i][j] {
                        p if p <= aren_l.limit => within.push((k / 1000.0, c)),
                        p if p.is_finite() => above.push((k / 1000.0, c)),
                        _ => {}
                    }
                }
            }
            if let Some((lower, upper)) = acceptable_band(&ks, &cs, &grid, aren_l.limit) {
                series.insert(
                    0,
                    Series::band("acceptable side", &lower, &upper)
                        .with_color(plotters::style::RGBColor(0, 150, 0)),
                );
            }
            if !within.is_empty() {
                series.push(
                    Series::markers("grid point: p95 aren within the limit", within)
                        .with_color(plotters::style::RGBColor(0, 150, 0)),
                );
            }
            if !above.is_empty() {
                series.push(
                    Series::markers("grid point: p95 aren above the limit", above)
                        .with_color(super::plot::LIMIT_COLOR),
                );
            }
            // The seat's travel constraint (trade_offs = true): where the 95th percentile of the
            // travel peak reaches the end stops at +-gap, beside the comfort contours.
            if let (Some(peak_c), Some(gap_c)) = (
                header.iter().position(|h| h == "seat_travel_peak_m"),
                header.iter().position(|h| h == "end_stop_gap_m"),
            ) {
                series.extend(super::sweep_trade_offs::map_constraint(
                    &table,
                    (kc, cc, peak_c, gap_c),
                    &ks,
                    &cs,
                    |xs, ys, v, l| kn(contour(xs, ys, v, l)),
                ));
            }
            figure(
                out.join("seat_design_map.svg"),
                "Seat design map: 95th percentile of aren over the other axes and seeds",
                ("seat.k (kN/m)", "seat.c (N.s/m)"),
                series,
                (900, 600),
                &mut files,
            )?;
        }
    }
    Ok(files)
}

/// (seat.k in kN/m, seat.c) points of a figure.
type Points = Vec<(f64, f64)>;

/// The shaded acceptable side of the design map, in kN/m: for each seat.k column whose grid points
/// within `limit` form one run of seat.c values, the band from its lowest to its highest c. `None`
/// when the acceptable points do not form one region of whole runs (holes, or columns without
/// any between columns with some): the markers still show every point then, and a band would
/// cover points above the limit.
fn acceptable_band(
    ks: &[f64],
    cs: &[f64],
    grid: &[Vec<f64>],
    limit: f64,
) -> Option<(Points, Points)> {
    let mut columns = Vec::new();
    for (i, &k) in ks.iter().enumerate() {
        let ok: Vec<usize> = (0..cs.len()).filter(|&j| grid[i][j] <= limit).collect();
        match (ok.first(), ok.last()) {
            (Some(&a), Some(&b)) if b - a + 1 == ok.len() => columns.push(Some((i, k, a, b))),
            (Some(_), Some(_)) => return None,
            _ => columns.push(None),
        }
    }
    let used: Vec<(usize, f64, usize, usize)> = columns.iter().flatten().copied().collect();
    let (first, last) = (used.first()?.0, used.last()?.0);
    if last - first + 1 != used.len() {
        return None;
    }
    let lower = used
        .iter()
        .map(|&(_, k, a, _)| (k / 1000.0, cs[a]))
        .collect();
    let upper = used
        .iter()
        .map(|&(_, k, _, b)| (k / 1000.0, cs[b]))
        .collect();
    Some((lower, upper))
}

#[cfg(test)]
mod design_band_tests {
    use super::acceptable_band;

    #[test]
    fn the_band_covers_only_grid_points_within_the_limit() {
        let ks = [10e3, 20e3, 30e3];
        let cs = [500.0, 1000.0, 1500.0];
        // Column 0: c 1000-1500 within; column 1: all; column 2: none.
        let grid = vec![
            vec![2.0, 0.5, 0.4],
            vec![0.9, 0.8, 0.7],
            vec![2.0, 2.0, 2.0],
        ];
        let (lo, hi) = acceptable_band(&ks, &cs, &grid, 1.0).unwrap();
        assert_eq!(lo, vec![(10.0, 1000.0), (20.0, 500.0)]);
        assert_eq!(hi, vec![(10.0, 1500.0), (20.0, 1500.0)]);
        // A hole in a column (within, above, within): no band rather than one over the hole.
        let holed = vec![
            vec![0.5, 2.0, 0.5],
            vec![0.9, 0.8, 0.7],
            vec![2.0, 2.0, 2.0],
        ];
        assert!(acceptable_band(&ks, &cs, &holed, 1.0).is_none());
        // Nothing within: no band.
        assert!(
            acceptable_band(&ks, &cs, &[vec![2.0; 3], vec![2.0; 3], vec![2.0; 3]], 1.0).is_none()
        );
    }
}

/// Draws one panel with linear axes into `svg` at `size` pixels (the PNG goes beside it) and lists
/// both files in `files`.
fn figure(
    svg: PathBuf,
    title: &str,
    (x_label, y_label): (&str, &str),
    series: Vec<Series>,
    size: (u32, u32),
    files: &mut Vec<String>,
) -> Result<(), String> {
    let panel = Panel {
        title: title.into(),
        x_label: x_label.into(),
        y_label: y_label.into(),
        log_x: false,
        series,
    };
    super::plot::write_svg(&svg, &[panel], size)?;
    files.push(svg.display().to_string());
    files.push(svg.with_extension("png").display().to_string());
    Ok(())
}

/// Up to six round contour levels inside (lo, hi).
fn levels(lo: f64, hi: f64) -> Vec<f64> {
    if hi.partial_cmp(&lo) != Some(std::cmp::Ordering::Greater) {
        return Vec::new();
    }
    let raw = (hi - lo) / 6.0;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * mag);
    // Multiples k step strictly inside (lo, hi), rounded so labels read 0.9, not 0.8999999.
    let mut out = Vec::new();
    let mut k = (lo / step).floor() + 1.0;
    while k * step < hi {
        out.push((k * step * 1e9).round() / 1e9);
        k += 1.0;
    }
    out
}

/// The level-`l` contour of `v` over the grid `xs` x `ys` (marching squares, linear along the
/// cell edges); segments separated by NaN points (a break in the drawn line).
fn contour(xs: &[f64], ys: &[f64], v: &[Vec<f64>], l: f64) -> Vec<(f64, f64)> {
    let mut pts = Vec::new();
    let cut = |(x0, y0, a): (f64, f64, f64), (x1, y1, b): (f64, f64, f64)| {
        let t = (l - a) / (b - a);
        (x0 + t * (x1 - x0), y0 + t * (y1 - y0))
    };
    for i in 0..xs.len().saturating_sub(1) {
        for j in 0..ys.len().saturating_sub(1) {
            let c = [
                (xs[i], ys[j], v[i][j]),
                (xs[i + 1], ys[j], v[i + 1][j]),
                (xs[i + 1], ys[j + 1], v[i + 1][j + 1]),
                (xs[i], ys[j + 1], v[i][j + 1]),
            ];
            if c.iter().any(|p| !p.2.is_finite()) {
                continue;
            }
            // Crossings on the four edges, in order round the cell.
            let mut cross = Vec::new();
            for e in 0..4 {
                let (p, q) = (c[e], c[(e + 1) % 4]);
                if (p.2 >= l) != (q.2 >= l) {
                    cross.push(cut(p, q));
                }
            }
            for pair in cross.chunks(2) {
                if let [a, b] = pair {
                    pts.extend([*a, *b, (f64::NAN, f64::NAN)]);
                }
            }
        }
    }
    pts
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_contour_crosses_where_the_linear_field_has_the_level() {
        // v = x + y on [0, 2]²: the level 1.5 is the line x + y = 1.5.
        let xs = [0.0, 1.0, 2.0];
        let ys = [0.0, 1.0, 2.0];
        let v: Vec<Vec<f64>> = xs
            .iter()
            .map(|x| ys.iter().map(|y| x + y).collect())
            .collect();
        let pts = contour(&xs, &ys, &v, 1.5);
        let finite: Vec<_> = pts.iter().filter(|p| p.0.is_finite()).collect();
        assert!(!finite.is_empty());
        for (x, y) in finite {
            assert!((x + y - 1.5).abs() < 1e-12, "{x} {y}");
        }
    }

    /// A property loop with a seeded generator (no extra crate): random factorial sweep files
    /// plan exactly the product of their axes' lengths times the seeds, and a product above the
    /// limit is refused from the lengths alone (the loop's files name up to ~10^7 runs).
    #[test]
    fn the_planner_counts_runs_from_the_axes_and_refuses_too_many_before_building() {
        use super::super::limits::MAX_SWEEP_RUNS;
        use rand_chacha::rand_core::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(2631);
        let mut below = |n: usize| (rng.next_u64() % n as u64) as usize;
        let p = std::env::temp_dir().join(format!("fullcar-plan-{}.toml", std::process::id()));
        let (mut planned, mut refused) = (0, 0);
        for _ in 0..300 {
            let mut text = String::from("duration = \"1s\"\n");
            let seeds = 1 + below(3);
            text.push_str(&format!("seeds = {seeds}\n[axes]\n"));
            let mut product = seeds as u64;
            let axes = [
                ("speed", 1.0, 20.0),
                ("seat.k", 2.0e4, 9.0e4),
                ("seat.c", 300.0, 900.0),
            ];
            for (key, lo, hi) in axes.iter().take(1 + below(3)) {
                let long = below(4) == 0;
                let n = 1 + below(if long { 400 } else { 6 });
                let vals: Vec<String> = (0..n)
                    .map(|i| format!("{}", lo + (hi - lo) * i as f64 / n as f64))
                    .collect();
                text.push_str(&format!("\"{key}\" = [{}]\n", vals.join(", ")));
                product *= n as u64;
            }
            if below(2) == 0 {
                let n = 1 + below(5);
                text.push_str(&format!("road = [{}]\n", vec!["\"E\""; n].join(", ")));
                product *= n as u64;
            }
            std::fs::write(&p, &text).unwrap();
            match Plan::load(&p) {
                Ok(plan) => {
                    assert_eq!(plan.runs.len() as u64, product, "{text}");
                    assert!(product <= MAX_SWEEP_RUNS, "{text}");
                    planned += 1;
                }
                Err(e) => {
                    assert!(product > MAX_SWEEP_RUNS, "{e}\n{text}");
                    assert!(e.contains(&format!("{product} runs")), "{e}");
                    refused += 1;
                }
            }
        }
        std::fs::remove_file(p).ok();
        assert!(
            planned > 0 && refused > 0,
            "{planned} planned, {refused} refused"
        );
    }

    #[test]
    fn the_95th_percentile_is_the_nearest_rank() {
        let x: Vec<f64> = (1..=20).map(f64::from).collect();
        assert_eq!(sweep::p95(&x), 19.0);
        assert_eq!(sweep::p95(&[3.0]), 3.0);
        assert_eq!(levels(0.8, 1.4), vec![0.9, 1.0, 1.1, 1.2, 1.3]);
    }
}
