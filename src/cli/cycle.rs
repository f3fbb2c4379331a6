//! Duty cycles: a working day made of periods, each with its own road, speed and parameters
//! (`fullcar exposure --cycle FILE.toml`), and the one drive that `exposure --cycle` and `sweep`
//! both run.
//!
//! Daily values from partial exposures (Directive 2002/44/EC Annex A; ISO 2631-1 6.3.2; NHO-09,
//! docs/domain.md section 4): A(8) = aren = sqrt(Σ aw_i² T_i / 8 h), daily VDV = VDVR =
//! (Σ VDV_i,exp⁴)^(1/4) with VDV_i,exp = VDV_i,meas (T_i / T_i,meas)^(1/4); the library's
//! [`exposure::assess`] computes them.
//!
//! The file (TOML):
//!
//! ```toml
//! name = "tractor day"   # optional
//! step = 0.001           # internal step h (s), optional
//! measure = "600s"       # simulated time per period, optional (default: the period's duration)
//!
//! [[period]]
//! name = "field"         # optional
//! duration = "2h"        # exposure time T_i: seconds, or "2h", "30min", "900s"
//! road = "E"             # ISO 8608 class; or gd_n0 = 1e-3 (m3); or road_file = "survey.csv"
//! seed = 1               # optional, default: the period's position (1, 2, ...)
//! speed = 3.0            # m/s
//! set = { "seat.k" = 90000 }   # optional FMU parameters, as `--set` takes them
//! ```

use super::common::{Common, Drive};
use super::progress::Progress;
use super::road_file::DriveFiles;
use crate::comfort::exposure::{self, DailyExposure, Share};
use crate::road::RoadClass;
use crate::sim::{RoadSource, SimConfig, Simulator};
pub use crate::study::cycle::{Cycle, CyclePeriod, DriveSpec};
use crate::study::{DayMetrics, DriveMetrics};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// A duration in a file: seconds as a number, or text as `--periods` takes it (`2h`, `30min`).
#[derive(Clone, Debug, Deserialize)]
#[serde(untagged)]
pub enum Seconds {
    /// Seconds.
    Number(f64),
    /// `2h`, `30min`, `900s`.
    Text(String),
}

impl Seconds {
    /// The duration in seconds, finite, > 0 and at most `max` s; `key` names it in the error.
    pub fn seconds(&self, key: &str, max: f64) -> Result<f64, String> {
        let key = format!("{key} =");
        match self {
            Seconds::Number(x) => {
                super::limits::in_range_duration(*x, &key, &crate::num::Num(*x).to_string(), max)
            }
            Seconds::Text(t) => super::limits::duration(t, &key, max),
        }
    }

    /// An optional duration in seconds (see [`Seconds::seconds`]).
    pub fn optional(s: &Option<Self>, key: &str, max: f64) -> Result<Option<f64>, String> {
        s.as_ref().map(|s| s.seconds(key, max)).transpose()
    }
}

/// A speed in a file: m/s as a number, or text with a unit (`36 km/h`, `10 m/s`, `20 mph`).
#[derive(Clone, Debug, Deserialize)]
#[serde(untagged)]
pub enum Speed {
    /// m/s.
    Number(f64),
    /// With a unit.
    Text(String),
}

impl Speed {
    /// The speed in m/s (range checked where the drive is built); `key` names it in the error.
    pub fn m_s(&self, key: &str) -> Result<f64, String> {
        match self {
            Speed::Number(x) => Ok(*x),
            Speed::Text(t) => super::limits::quantity(t, super::limits::Kind::Speed)
                .map_err(|e| format!("{key} = {e}")),
        }
    }
}

/// A TOML value as the text `--set NAME=VALUE` takes.
pub fn value_text(name: &str, v: &toml::Value) -> Result<String, String> {
    match v {
        toml::Value::Integer(i) => Ok(i.to_string()),
        toml::Value::Float(x) => Ok(x.to_string()),
        toml::Value::Boolean(b) => Ok(b.to_string()),
        toml::Value::String(s) => Ok(s.clone()),
        other => Err(format!(
            "{name} = {}: a parameter value is a number, true/false or a string",
            other.type_str()
        )),
    }
}

/// What one drive measured at the seat, and on which road.
#[derive(Clone, Debug, PartialEq)]
pub struct DriveResult {
    /// The seat's metrics and the lift-off events.
    pub metrics: DriveMetrics,
    /// Gd(n0) of the built-in road (m³), None for a measured road.
    pub gd_n0: Option<f64>,
    /// The seat's x and y, when measured ([`run_drive_axes`]).
    pub axes: Option<super::cycle_axes::AxisPeriods>,
    /// The seat designer's trade-offs, when measured ([`run_drive_meters`]).
    pub trade: Option<crate::sim::trade_offs::TradeOffs>,
}

/// Runs one drive; `base` holds the command's `--params` and `--set`.
pub fn run_drive(base: &Common, spec: &DriveSpec, bar: &Progress) -> Result<DriveResult, String> {
    run_drive_axes(base, spec, bar, false)
}

/// [`run_drive`], with `axes` also measuring the seat's x and y where the step allows (h <= 1 ms;
/// four more meters per step).
pub fn run_drive_axes(
    base: &Common,
    spec: &DriveSpec,
    bar: &Progress,
    axes: bool,
) -> Result<DriveResult, String> {
    run_drive_meters(base, spec, bar, axes, None)
}

/// [`run_drive_axes`], with `trade_gap` (the end-stop gap, m) also measuring the seat
/// designer's trade-offs from the start of the drive (`sim::trade_offs`).
pub fn run_drive_meters(
    base: &Common,
    spec: &DriveSpec,
    bar: &Progress,
    axes: bool,
    trade_gap: Option<f64>,
) -> Result<DriveResult, String> {
    let cfg = drive_config(base, spec)?;
    let gd_n0 = match &cfg.road {
        RoadSource::Builtin(s) => Some(s.gd_n0),
        _ => None,
    };
    let mut sim = Simulator::new(cfg).map_err(|e| e.to_string())?;
    sim.set_speed(spec.speed).map_err(|e| e.to_string())?;
    if axes && spec.step <= crate::sim::METER_MAX_PERIOD {
        sim.enable_seat_axes().map_err(|e| e.to_string())?;
    }
    if let Some(gap) = trade_gap {
        sim.enable_trade_offs(gap)
            .map_err(|e| format!("trade_offs = true: {e}"))?;
    }
    static WARNED: std::sync::Once = std::sync::Once::new();
    if let Some(w) = sim.step_warning() {
        WARNED.call_once(|| eprintln!("warning: {w}"));
    }
    super::progress::advance(&mut sim, spec.measure_s, None, bar)?;
    if sim.grid_steps() == 0 {
        return Err(format!(
            "measure = {} s is shorter than one internal step (step = {} s): nothing was simulated",
            spec.measure_s, spec.step
        ));
    }
    Ok(DriveResult {
        metrics: DriveMetrics::of(&sim).ok_or("the built-in seat has a comfort meter")?,
        gd_n0,
        axes: super::cycle_axes::AxisPeriods::of(&sim),
        trade: sim.trade_offs(),
    })
}

/// The simulator configuration of a drive, every parameter checked (the FMU's checks and
/// messages), without simulating: the step, speed and measured road too.
pub fn drive_config(base: &Common, spec: &DriveSpec) -> Result<SimConfig, String> {
    if !(spec.speed.is_finite() && spec.speed.abs() <= crate::sim::MAX_SPEED) {
        return Err(format!(
            "speed = {}: must be finite with |speed| <= {} m/s",
            spec.speed,
            crate::sim::MAX_SPEED
        ));
    }
    super::common::check_duration_named(spec.measure_s, spec.step, "duration =", "step =")?;
    let mut common = base.clone();
    common.set.extend(spec.sets.iter().cloned());
    if let Some(gd) = spec.gd_n0 {
        common.set.push(format!("road.Gd_n0={gd}"));
    }
    let drive = Drive {
        road: spec.class.letter().to_string(),
        speed: spec.speed,
        step: spec.step,
        seed: spec.seed,
    };
    let base_cfg = drive.config(&common, "exposure", super::params::DRIVE)?;
    let road = match &spec.road_file {
        Some(path) => {
            let files = DriveFiles {
                road_file: Some(path.clone()),
                speed_file: None,
            };
            let loaded = files.load(
                spec.speed,
                spec.measure_s,
                spec.step,
                base_cfg.vehicle.wheelbase(),
            )?;
            RoadSource::Measured(loaded.road.ok_or("internal: road file not loaded")?)
        }
        None => base_cfg.road.clone(),
    };
    Ok(SimConfig {
        solver: crate::study::cycle::drive_solver(&base_cfg.vehicle),
        road,
        ..base_cfg
    })
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct CycleFile {
    name: Option<String>,
    step: Option<Seconds>,
    measure: Option<Seconds>,
    period: Vec<PeriodFile>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct PeriodFile {
    name: Option<String>,
    duration: Seconds,
    road: Option<String>,
    gd_n0: Option<f64>,
    road_file: Option<PathBuf>,
    seed: Option<u64>,
    speed: Speed,
    measure: Option<Seconds>,
    set: Option<toml::Table>,
}

/// Reads a TOML file into `T`, errors naming the file (and the line and column, from the parser).
pub fn read_toml<T: serde::de::DeserializeOwned>(path: &Path) -> Result<T, String> {
    let text = super::limits::read_text(path, "", super::limits::MAX_TOML_BYTES)
        .map_err(|e| e.trim_start().to_string())?;
    toml::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))
}

/// Reads and checks a duty-cycle file; `measure` (s) replaces every period's simulated time
/// when given (a sweep's `measure`). Road files are relative to the cycle file.
pub fn load(path: &Path, measure: Option<f64>) -> Result<Cycle, String> {
    let f: CycleFile = read_toml(path)?;
    let at = |m: String| format!("{}: {m}", path.display());
    if f.period.is_empty() {
        return Err(at(
            "no [[period]]: a duty cycle needs at least one period".into()
        ));
    }
    use super::limits::{check_steps, MAX_DURATION_S, MAX_EXPOSURE_S, MAX_PERIODS};
    if f.period.len() > MAX_PERIODS {
        return Err(at(format!(
            "{} periods, more than the {MAX_PERIODS} a duty cycle may have",
            f.period.len()
        )));
    }
    let step = Seconds::optional(&f.step, "step", crate::solver::MAX_STEP)
        .map_err(at)?
        .unwrap_or(1e-3);
    let cycle_measure = Seconds::optional(&f.measure, "measure", MAX_DURATION_S).map_err(at)?;
    let dir = path.parent().unwrap_or(Path::new(""));
    let mut periods = Vec::new();
    let mut day = 0.0;
    for (i, p) in f.period.iter().enumerate() {
        let name = p.name.clone().unwrap_or(format!("period {}", i + 1));
        let pat = |m: String| at(format!("period '{name}': {m}"));
        let duration_s = p
            .duration
            .seconds("duration", MAX_EXPOSURE_S)
            .map_err(pat)?;
        day += duration_s;
        if day > MAX_EXPOSURE_S * (1.0 + 1e-12) {
            return Err(pat(format!(
                "the periods up to this one last {} h, more than one day ({} h), the longest \
                     daily exposure",
                day / 3600.0,
                MAX_EXPOSURE_S / 3600.0
            )));
        }
        let speed = p.speed.m_s("speed").map_err(pat)?;
        let class = match (&p.road, p.gd_n0, &p.road_file) {
            (Some(r), None, None) => RoadClass::from_letter(r)
                .ok_or_else(|| pat(format!("road = '{r}': expected a class letter A-H")))?,
            (None, _, None) | (None, None, Some(_)) => RoadClass::E,
            _ => {
                return Err(pat(
                    "give one of road (an ISO 8608 class), gd_n0 or road_file".into(),
                ))
            }
        };
        let (measure_s, from) = match (measure, &p.measure, cycle_measure) {
            (Some(m), _, _) => (m, "the sweep's measure"),
            (None, Some(m), _) => (
                m.seconds("measure", MAX_DURATION_S).map_err(pat)?,
                "measure",
            ),
            (None, None, Some(m)) => (m, "the cycle's measure"),
            (None, None, None) => (duration_s, "duration"),
        };
        if measure_s > duration_s * (1.0 + 1e-12) {
            return Err(pat(format!(
                "{from} = {} s is longer than the period's duration = {} s: a period is \
                     measured for at most its own exposure time",
                crate::num::Num(measure_s),
                crate::num::Num(duration_s)
            )));
        }
        check_steps(
            measure_s,
            step,
            &format!("{from} = {} s", crate::num::Num(measure_s)),
            "step =",
        )
        .map_err(pat)?;
        let mut sets = Vec::new();
        for (k, v) in p.set.iter().flatten() {
            sets.push(format!("{k}={}", value_text(k, v).map_err(pat)?));
        }
        periods.push(CyclePeriod {
            name,
            duration_s,
            drive: DriveSpec {
                class,
                gd_n0: p.gd_n0,
                seed: p.seed.unwrap_or(i as u64 + 1),
                road_file: p.road_file.as_ref().map(|r| dir.join(r)),
                speed,
                step,
                measure_s,
                sets,
            },
        });
    }
    let name = f.name.unwrap_or_else(|| {
        path.file_stem()
            .map_or("cycle".into(), |s| s.to_string_lossy().into_owned())
    });
    Ok(Cycle {
        name,
        file: path.to_path_buf(),
        periods,
    })
}

/// A duty cycle's result: every period's drive and the day.
#[derive(Clone, Debug)]
pub struct CycleResult {
    /// Per period.
    pub drives: Vec<DriveResult>,
    /// The day ([`study::day::cycle`]; its daily values list the periods with their exposure
    /// times).
    pub day: DayMetrics,
    /// Each period's share of the day's energy and dose.
    pub shares: Vec<Share>,
}

/// Simulates every period of `cycle` (in order) and assesses the day.
pub fn evaluate(cycle: &Cycle, base: &Common, bar: &Progress) -> Result<CycleResult, String> {
    evaluate_axes(cycle, base, bar, false)
}

/// [`evaluate`], with `axes` also measuring every period's x and y ([`run_drive_axes`]).
pub fn evaluate_axes(
    cycle: &Cycle,
    base: &Common,
    bar: &Progress,
    axes: bool,
) -> Result<CycleResult, String> {
    let mut drives = Vec::new();
    for p in &cycle.periods {
        let d = run_drive_axes(base, &p.drive, bar, axes)
            .map_err(|e| format!("{}: period '{}': {e}", cycle.file.display(), p.name))?;
        drives.push(d);
    }
    let metrics: Vec<DriveMetrics> = drives.iter().map(|d| d.metrics).collect();
    let (day, shares) = cycle
        .day(&metrics)
        .map_err(|e| format!("{}: {e}", cycle.file.display()))?;
    Ok(CycleResult {
        drives,
        day,
        shares,
    })
}

/// One period in the report.
#[derive(Debug, Serialize)]
pub struct PeriodReport {
    /// Name.
    pub name: String,
    /// Exposure time (s).
    pub duration_s: f64,
    /// Simulated time (s).
    pub measured_s: f64,
    /// Class letter (None for a measured road).
    pub road: Option<char>,
    /// Gd(n0) (m³; None for a measured road).
    pub gd_n0_m3: Option<f64>,
    /// Seed (None for a measured road).
    pub seed: Option<u64>,
    /// Measured road file.
    pub road_file: Option<String>,
    /// Speed (m/s).
    pub speed_m_s: f64,
    /// FMU parameters set for this period (`NAME=VALUE`).
    pub set: Vec<String>,
    /// aw (m/s²).
    pub aw_m_s2: f64,
    /// MTVV (m/s²).
    pub mtvv_m_s2: f64,
    /// VDV over the measured time (m/s^1.75).
    pub vdv_m_s1_75: f64,
    /// VDV extrapolated to the exposure time (m/s^1.75).
    pub vdv_exposure_m_s1_75: f64,
    /// Crest factor.
    pub crest_factor: f64,
    /// Tire lift-off events.
    pub lift_off_events: u64,
    /// Share of the A(8)/aren energy.
    pub energy_share: f64,
    /// Share of the VDV dose.
    pub dose_share: f64,
}

/// Time (s) to reach the action and the limit value with the day's mix of periods.
#[derive(Debug, Serialize)]
pub struct Times {
    /// To the action value (None: no vibration).
    pub action_s: Option<f64>,
    /// To the limit value.
    pub limit_s: Option<f64>,
}

/// The four daily values' times.
#[derive(Debug, Serialize)]
pub struct TimeTo {
    /// EU A(8).
    pub eu_a8: Times,
    /// EU daily VDV.
    pub eu_vdv: Times,
    /// NHO-09 aren.
    pub nho09_aren: Times,
    /// NHO-09 VDVR.
    pub nho09_vdvr: Times,
}

/// Which period dominates each route.
#[derive(Debug, Serialize)]
pub struct Dominant {
    /// The largest share of A(8)/aren energy.
    pub energy: String,
    /// The largest share of the VDV dose.
    pub dose: String,
}

/// `exposure --cycle` report.
#[derive(Debug, Serialize)]
pub struct CycleReport {
    /// Cycle name.
    pub cycle: String,
    /// Cycle file.
    pub file: String,
    /// Periods.
    pub periods: Vec<PeriodReport>,
    /// Total exposure time (s).
    pub exposure_s: f64,
    /// The day under both regulations.
    #[serde(serialize_with = "super::json::daily")]
    pub daily: DailyExposure,
    /// The dominating period.
    pub dominant: Dominant,
    /// Time to reach the action and limit values with the same mix.
    pub time_to: TimeTo,
    /// The day on the seat's three axes (null for a step above 1 ms, too coarse for the x and y
    /// meters); `daily` above is the z axis only.
    pub three_axis: Option<super::cycle_axes::CycleAxes>,
}

fn times(value: f64, day_s: f64, l: exposure::Limits, rms: bool) -> Times {
    let f = if rms {
        exposure::time_to_rms_level
    } else {
        exposure::time_to_dose_level
    };
    Times {
        action_s: f(value, day_s, l.action),
        limit_s: f(value, day_s, l.limit),
    }
}

/// The report of `cycle`'s result.
pub fn report(cycle: &Cycle, r: &CycleResult) -> CycleReport {
    let periods: Vec<PeriodReport> = cycle
        .periods
        .iter()
        .zip(&r.drives)
        .zip(r.day.daily.periods.iter().zip(&r.shares))
        .map(|((p, d), (q, s))| {
            let measured = p.drive.road_file.is_none();
            PeriodReport {
                name: p.name.clone(),
                duration_s: p.duration_s,
                measured_s: d.metrics.measured_s,
                road: measured.then_some(p.drive.class.letter()),
                gd_n0_m3: d.gd_n0,
                seed: measured.then_some(p.drive.seed),
                road_file: p.drive.road_file.as_ref().map(|f| f.display().to_string()),
                speed_m_s: p.drive.speed,
                set: p.drive.sets.clone(),
                aw_m_s2: d.metrics.aw,
                mtvv_m_s2: d.metrics.mtvv,
                vdv_m_s1_75: d.metrics.vdv,
                vdv_exposure_m_s1_75: q.vdv_exposure(),
                crest_factor: d.metrics.crest_factor,
                lift_off_events: d.metrics.lift_off_events,
                energy_share: s.energy,
                dose_share: s.dose,
            }
        })
        .collect();
    let top = |f: fn(&Share) -> f64| {
        let (i, _) = r
            .shares
            .iter()
            .enumerate()
            .fold((0, f64::NEG_INFINITY), |b, (i, s)| {
                if f(s) > b.1 {
                    (i, f(s))
                } else {
                    b
                }
            });
        cycle.periods[i].name.clone()
    };
    let day = r.day.daily.exposure_s;
    let d = &r.day.daily;
    CycleReport {
        cycle: cycle.name.clone(),
        file: cycle.file.display().to_string(),
        periods,
        exposure_s: day,
        daily: d.clone(),
        dominant: Dominant {
            energy: top(|s| s.energy),
            dose: top(|s| s.dose),
        },
        time_to: TimeTo {
            eu_a8: times(d.eu_a8.value, day, d.eu_a8.limits, true),
            eu_vdv: times(d.eu_vdv.value, day, d.eu_vdv.limits, false),
            nho09_aren: times(d.nho09_aren.value, day, d.nho09_aren.limits, true),
            nho09_vdvr: times(d.nho09_vdvr.value, day, d.nho09_vdvr.limits, false),
        },
        three_axis: super::cycle_axes::day(
            &d.periods,
            &r.drives.iter().map(|d| d.axes.clone()).collect::<Vec<_>>(),
        ),
    }
}

fn hours(t: Option<f64>) -> String {
    t.map_or("never".into(), super::output::duration_words)
}

/// Runs `exposure --cycle FILE`.
pub fn run_exposure(path: &Path, common: &Common) -> Result<(), String> {
    let cycle = load(path, None)?;
    let bar = Progress::new(cycle.measured_s().ceil().max(1.0) as u64 + cycle.periods.len() as u64)
        .quiet(common.quiet);
    let r = evaluate_axes(&cycle, common, &bar, true)?;
    bar.finish();
    let rep = report(&cycle, &r);
    common.emit(&rep, || print_cycle(&rep))
}

fn print_cycle(r: &CycleReport) {
    println!(
        "Duty cycle '{}' ({}): {}, {:.2} h of exposure",
        r.cycle,
        r.file,
        super::output::count(r.periods.len(), "period", "periods"),
        r.exposure_s / 3600.0
    );
    for p in &r.periods {
        let road = match (&p.road_file, p.road) {
            (Some(f), _) => format!("road file {f}"),
            (None, _) => {
                let gd = p.gd_n0_m3.unwrap_or(f64::NAN);
                let words = super::common::road_words(gd);
                let seed = p.seed.unwrap_or(0);
                if words.starts_with("class") {
                    format!("{words} Gd(n0) = {gd:.3e} m3 seed {seed}")
                } else {
                    format!("{words} seed {seed}")
                }
            }
        };
        println!(
            "  {:<14} {:>6.2} h  {road}, {} m/s{}: aw = {:.3} m/s2, VDV = {:.2} m/s^1.75 ({:.0} s simulated); \
             {:.1} % of the A(8)/aren energy, {:.1} % of the VDV dose",
            p.name,
            p.duration_s / 3600.0,
            p.speed_m_s,
            if p.set.is_empty() {
                String::new()
            } else {
                format!(" [{}]", p.set.join(", "))
            },
            p.aw_m_s2,
            p.vdv_m_s1_75,
            p.measured_s,
            100.0 * p.energy_share,
            100.0 * p.dose_share,
        );
    }
    let d = &r.daily;
    for (name, j, t) in [
        ("EU A(8)", &d.eu_a8, &r.time_to.eu_a8),
        ("EU VDV", &d.eu_vdv, &r.time_to.eu_vdv),
        ("NHO-09 aren", &d.nho09_aren, &r.time_to.nho09_aren),
        ("NHO-09 VDVR", &d.nho09_vdvr, &r.time_to.nho09_vdvr),
    ] {
        println!(
            "  {:<12} {:>7.3}  (action {}, limit {})  {}; action reached after {}, limit after {}",
            name,
            j.value,
            j.limits.action,
            j.limits.limit,
            j.verdict.text(),
            hours(t.action_s),
            hours(t.limit_s)
        );
    }
    println!(
        "  dominant period: '{}' for A(8)/aren, '{}' for the VDV dose",
        r.dominant.energy, r.dominant.dose
    );
    match &r.three_axis {
        Some(t) => super::cycle_axes::print(t),
        None => println!(
            "Three axes: not measured (a step above 1 ms is too coarse for the seat's x and y meters)"
        ),
    }
}
