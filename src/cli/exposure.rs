//! `fullcar exposure`: the paper's section 3.3 (NHO-09 verdict) and the EU A(8), made honest:
//! the verdict for the class's lower bound, geometric mean and upper bound, over several seeds.

use super::common::{check_duration, stats, DriveArgs};
use super::road_file::{DriveFiles, DriveReport};
use crate::comfort::exposure::{self, DailyExposure, Verdict};
use crate::paper::AREN_M_S2 as PAPER_AREN;
use crate::road::{Bound, RoadClass, RoadSpec};
use crate::sim::{RoadSource, SimConfig, Simulator, SpeedProfile};

use crate::solver::SolverKind;
use serde::Serialize;

/// Arguments of `exposure`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Shared options; road, speed, internal step and seed.
    #[command(flatten)]
    pub opts: DriveArgs,
    /// Simulated (measured) time per run: seconds, or with a unit (`90s`, `10min`); at most one
    /// day.
    #[arg(long, default_value_t = 600.0, allow_hyphen_values = true, value_parser = super::limits::seconds)]
    pub duration: f64,
    /// Daily exposure periods: `4x1h`, or a comma list such as `1h,30min,2.5h,900s`.
    #[arg(long, default_value = "4x1h", allow_hyphen_values = true)]
    pub periods: String,
    /// Number of seeds for the spread (seeds 1..=seeds; --seed is the main run's).
    #[arg(long, default_value_t = 8, allow_hyphen_values = true, value_parser = super::limits::seeds)]
    pub seeds: u64,
    /// Measured road and speed profile (a measured road has no class, seeds or spread).
    #[command(flatten)]
    pub files: DriveFiles,
    /// A duty cycle (TOML): periods with their own duration, road, speed and parameters; the day
    /// from partial exposures. The drive flags are the file's then (`--set`/`--params` apply to
    /// every period, a period's `set` on top).
    #[arg(long, value_name = "FILE.toml", conflicts_with_all = [
        "road", "speed", "step", "seed", "duration", "periods", "seeds", "road_file", "speed_file",
        "compare_paper", "no_spread", "trade_offs"
    ])]
    pub cycle: Option<std::path::PathBuf>,
    /// Compare with the paper's aren (section 3.3) even when the car, road or speed is not the
    /// paper's (shown anyway for the paper's case: Table 1 car, class E, 10 m/s).
    #[arg(long)]
    pub compare_paper: bool,
    /// Only the main run: no spread over seeds and the class band's bounds (3 x --seeds runs).
    #[arg(long, conflicts_with_all = ["seeds", "compare_paper"])]
    pub no_spread: bool,
    /// time-domain: simulate the drives (the default); spectral: the expected values over all
    /// road realisations from the road's spectrum and the car's frequency response, with the
    /// spread one drive of --duration measures (no seeds, step or road files).
    #[arg(long, value_enum, default_value_t = Method::TimeDomain)]
    pub method: Method,
    /// The seat designer's trade-offs on the main run.
    #[command(flatten)]
    pub trade: super::trade_offs::Flags,
}

/// How `exposure` gets the seat's vibration.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Method {
    /// Time-domain drives on seeded road realisations.
    TimeDomain,
    /// The stationary response from the spectra (docs/domain.md section 4b).
    Spectral,
}

/// Parses `4x1h` or `1h,30min,900s` into durations in seconds: each positive, at most
/// [`MAX_PERIODS`](super::limits::MAX_PERIODS) of them, one day in all at most (a daily exposure,
/// the FMU's `exposure.duration` maximum); errors name what was typed.
pub fn parse_periods(s: &str) -> Result<Vec<f64>, String> {
    use super::limits::{self, MAX_EXPOSURE_S, MAX_PERIODS};
    let one = |d: &str| -> Result<f64, String> {
        limits::duration(d, "--periods", MAX_EXPOSURE_S).map_err(|e| {
            if d.trim() == s.trim() {
                e
            } else {
                e.replacen("--periods ", &format!("--periods {s}: "), 1)
            }
        })
    };
    let list = if let Some((n, d)) = s.split_once('x') {
        let n: usize = n
            .trim()
            .parse()
            .ok()
            .filter(|n| (1..=MAX_PERIODS).contains(n))
            .ok_or_else(|| {
                format!(
                    "--periods {s}: '{}' is not a count 1..={MAX_PERIODS} in NxDURATION",
                    n.trim()
                )
            })?;
        vec![one(d)?; n]
    } else {
        let parts: Vec<&str> = s.split(',').collect();
        if parts.len() > MAX_PERIODS {
            return Err(format!(
                "--periods: {} periods, more than the {MAX_PERIODS} allowed",
                parts.len()
            ));
        }
        parts.into_iter().map(one).collect::<Result<Vec<_>, _>>()?
    };
    let total: f64 = list.iter().sum();
    if total > MAX_EXPOSURE_S * (1.0 + 1e-12) {
        return Err(format!(
            "--periods {s}: {} h in all, more than one day ({} h), the longest daily exposure; \
             give at most {} h in all",
            total / 3600.0,
            MAX_EXPOSURE_S / 3600.0,
            MAX_EXPOSURE_S / 3600.0
        ));
    }
    Ok(list)
}

/// Metrics of one simulated run.
#[derive(Debug, Clone, Serialize)]
pub struct RunMetrics {
    /// Road seed (none for a measured road).
    pub seed: Option<u64>,
    /// Gd(n0) used (m³; none for a measured road).
    #[serde(rename = "gd_n0_m3")]
    pub gd_n0: Option<f64>,
    /// Weighted r.m.s. aw (m/s²).
    #[serde(rename = "aw_m_s2")]
    pub aw: f64,
    /// MTVV (m/s²).
    #[serde(rename = "mtvv_m_s2")]
    pub mtvv: f64,
    /// VDV over the run (m/s^1.75).
    #[serde(rename = "vdv_m_s1_75")]
    pub vdv: f64,
    /// Crest factor.
    pub crest_factor: f64,
    /// Whether ISO 2631-1's additional methods are called for.
    pub additional_methods_needed: bool,
    /// The working day on the z axis only, as in the paper: EU A(8) and VDV, NHO-09 aren and
    /// VDVR, with verdicts.
    #[serde(serialize_with = "super::json::daily")]
    pub daily: DailyExposure,
    /// The seat's three axes and the regulations' own rules over them (the main run; null for
    /// --step > 1 ms, too coarse for the x and y meters).
    pub three_axis: Option<super::seat_axes::ThreeAxis>,
    /// The seat designer's trade-offs of the main run (with --trade-offs only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub trade_offs: Option<super::trade_offs::Report>,
}

/// Mean and spread over seeds for one class bound.
#[derive(Debug, Clone, Serialize)]
pub struct Spread {
    /// lower, mean or upper.
    pub bound: &'static str,
    /// Gd(n0) (m³).
    #[serde(rename = "gd_n0_m3")]
    pub gd_n0: f64,
    /// Mean aren over the seeds (m/s²).
    #[serde(rename = "aren_mean_m_s2")]
    pub aren_mean: f64,
    /// Sample standard deviation of aren (m/s²).
    #[serde(rename = "aren_std_m_s2")]
    pub aren_std: f64,
    /// Smallest aren (m/s²).
    #[serde(rename = "aren_min_m_s2")]
    pub aren_min: f64,
    /// Largest aren (m/s²).
    #[serde(rename = "aren_max_m_s2")]
    pub aren_max: f64,
    /// NHO-09 verdict of the mean.
    pub verdict: Verdict,
}

/// The report.
#[derive(Debug, Serialize)]
pub struct Report {
    /// Road, speed and measured time per run (s).
    #[serde(flatten)]
    pub drive: DriveReport,
    /// Exposure periods (s).
    pub periods_s: Vec<f64>,
    /// The main run (class value, `--seed`).
    pub run: RunMetrics,
    /// aren over seeds for the class band's lower bound, geometric mean and upper bound (empty
    /// for a measured road, a Gd(n0) outside A-H or `--no-spread`).
    pub spread: Vec<Spread>,
    /// Seeds per bound of the spread.
    pub seeds: u64,
    /// The comparison with the paper's aren: for the paper's case or with `--compare-paper`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub paper: Option<PaperComparison>,
    /// Tire lift-off of the main run (total tire force below zero).
    pub tire_lift_off: super::lift_off::TireLiftOff,
    /// How the nonlinear elements were integrated (absent for the paper's linear elements,
    /// which the exact state-space solution integrates).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub nonlinear_elements: Option<NonlinearRun>,
}

/// The integration of a car with nonlinear elements: the state-space solution is exact for the
/// linear car only, so `exposure` runs Newmark (average acceleration, Newton iterations on the
/// elements; docs/domain.md section 6) at the drive's step.
#[derive(Debug, Serialize)]
pub struct NonlinearRun {
    /// The sites whose elements are nonlinear ("seat, front suspension").
    pub sites: String,
    /// The solver that ran ("newmark").
    pub solver: &'static str,
    /// Its internal step (s).
    #[serde(rename = "step_s")]
    pub step: f64,
}

impl NonlinearRun {
    /// The run's integration for vehicle `v` at step `step`, `None` for linear elements.
    pub fn of(v: &crate::model::VehicleParams, step: f64) -> Option<Self> {
        (!v.elements.is_linear()).then(|| Self {
            sites: v.elements.nonlinear_sites(),
            solver: crate::study::cycle::drive_solver(v).name(),
            step,
        })
    }

    /// The solver that runs ([`crate::study::cycle::drive_solver`] of a nonlinear car).
    pub fn kind(&self) -> SolverKind {
        SolverKind::newmark_default()
    }

    /// The report's line.
    pub fn line(&self) -> String {
        format!(
            "Nonlinear elements of the {}: integrated by Newmark (average acceleration) with Newton \
             iterations at h = {} s (the exact state-space solution holds for the linear car only)",
            self.sites,
            crate::num::Num(self.step)
        )
    }
}

/// The run beside the paper's section 3.3 result.
#[derive(Debug, Serialize)]
pub struct PaperComparison {
    /// The paper's aren (m/s²).
    #[serde(rename = "aren_m_s2")]
    pub aren: f64,
    /// Gd(n0) (m³) at which the seed-mean aren equals the paper's: the model is linear, so aren
    /// scales exactly with sqrt(Gd(n0)). None for a measured road or nonlinear elements.
    #[serde(rename = "equivalent_gd_n0_m3")]
    pub equivalent_gd_n0: Option<f64>,
    /// The ISO 8608 class whose band holds that Gd(n0).
    pub equivalent_class: Option<char>,
    /// The seat mode's natural frequency of this vehicle (Hz; `modes`).
    #[serde(rename = "seat_resonance_hz")]
    pub seat_resonance: f64,
}

/// One run on `road` with the speed of `--speed` or of `profile`; also gives the mean speed and the
/// tires' lift-off.
fn simulate(
    a: &Args,
    base: &SimConfig,
    road: RoadSource,
    periods: &[f64],
    profile: Option<&SpeedProfile>,
    bar: &super::progress::Progress,
    axes: bool,
) -> Result<(RunMetrics, f64, super::lift_off::TireLiftOff), String> {
    let spec = match &road {
        RoadSource::Builtin(spec) => Some(spec.clone()),
        _ => None,
    };
    let cfg = SimConfig {
        vehicle: base.vehicle,
        solver: NonlinearRun::of(&base.vehicle, a.opts.drive.step)
            .map_or(SolverKind::StateSpace, |n| n.kind()),
        step: a.opts.drive.step,
        road,
        exposure_duration: periods.iter().sum(),
    };
    let mut sim = Simulator::new(cfg).map_err(|e| e.to_string())?;
    let v0 = profile.map_or(a.opts.drive.speed, |p| p.speed(0.0, 0.0));
    sim.set_speed(v0).map_err(|e| e.to_string())?;
    if axes && a.opts.drive.step <= crate::sim::METER_MAX_PERIOD {
        sim.enable_seat_axes().map_err(|e| e.to_string())?;
    }
    if axes && a.trade.trade_offs {
        sim.enable_trade_offs(a.trade.end_stop_gap)
            .map_err(|e| format!("--trade-offs: {e}"))?;
    }
    // The same step and speed for every run of the command: say it once.
    static WARNED: std::sync::Once = std::sync::Once::new();
    if let Some(w) = sim.step_warning() {
        WARNED.call_once(|| eprintln!("warning: {w}"));
    }
    super::progress::advance(&mut sim, a.duration, profile, bar)?;
    let mean_speed = sim.distance() / sim.grid_time();
    let comfort = sim
        .comfort()
        .ok_or("the built-in seat has a comfort meter")?;
    let list: Vec<_> = periods
        .iter()
        .enumerate()
        .map(|(i, &t)| comfort.period(&format!("period {}", i + 1), t))
        .collect();
    let m = comfort.meter();
    let lift_off = super::lift_off::TireLiftOff::of(&sim);
    if sim.grid_steps() == 0 {
        return Err(format!(
            "--duration {}: shorter than one internal step (--step {} s), nothing was simulated",
            a.duration, a.opts.drive.step
        ));
    }
    let daily = exposure::assess(&list);
    crate::finite::daily(&daily, sim.time()).map_err(|e| e.to_string())?;
    let metrics = RunMetrics {
        seed: spec.as_ref().map(|s| s.seed),
        gd_n0: spec.as_ref().map(|s| s.gd_n0),
        aw: m.aw(),
        mtvv: m.mtvv(),
        vdv: m.vdv(),
        crest_factor: m.crest_factor(),
        additional_methods_needed: m.flags().any(),
        three_axis: super::seat_axes::of(&sim, &list),
        trade_offs: sim.trade_offs().as_ref().map(super::trade_offs::Report::of),
        daily,
    };
    Ok((metrics, mean_speed, lift_off))
}

/// Runs `exposure`.
pub fn run(a: &Args) -> Result<(), String> {
    if a.method == Method::Spectral {
        return Err("internal: --method spectral runs exposure_spectral::run".into());
    }
    if let Some(path) = &a.cycle {
        return super::cycle::run_exposure(path, &a.opts.common);
    }
    check_duration(a.duration, a.opts.drive.step)?;
    if a.seeds == 0 {
        return Err("--seeds 0: at least one seed is needed".into());
    }
    let periods = parse_periods(&a.periods)?;
    let base = a.opts.config("exposure", super::params::DRIVE)?;
    // The road as the parameters describe it (Gd(n0), band, coherence, waviness set with --set).
    let RoadSource::Builtin(road) = base.road.clone() else {
        return Err("internal: the drive's road is the built-in one".into());
    };
    a.files.refuse_road_sets(&a.opts.common.set)?;
    let files = a.files.load(
        a.opts.drive.speed,
        a.duration,
        a.opts.drive.step,
        base.vehicle.wheelbase(),
    )?;
    let profile = files.speed.as_ref();
    // The class band the road's Gd(n0) lies in (ISO 8608's bands are geometric).
    let class = super::common::class_of(road.gd_n0);
    // A measured road is one road: no class bounds, no seeds.
    let bounds: &[(Bound, &str)] = match (&files.road, class) {
        (Some(_), _) | (_, None) => &[],
        _ if a.no_spread => &[],
        (None, Some(_)) => &[
            (Bound::Lower, "lower"),
            (Bound::Mean, "mean"),
            (Bound::Upper, "upper"),
        ],
    };
    let runs = 1 + bounds.len() as u64 * a.seeds;
    let bar = super::progress::Progress::new(runs * a.duration.ceil().max(1.0) as u64)
        .quiet(a.opts.common.quiet);
    let main_road = match &files.road {
        Some(m) => RoadSource::Measured(m.clone()),
        None => RoadSource::Builtin(road.clone()),
    };
    let (run, mean_speed, tire_lift_off) =
        simulate(a, &base, main_road, &periods, profile, &bar, true)?;
    let mut spread = Vec::new();
    for &(bound, name) in bounds {
        let gd = class.expect("bounds only for a class band").gd_n0(bound);
        let mut arens = Vec::new();
        for seed in 1..=a.seeds {
            let spec = RoadSpec {
                gd_n0: gd,
                seed,
                ..road.clone()
            };
            let (m, _, _) = simulate(
                a,
                &base,
                RoadSource::Builtin(spec),
                &periods,
                profile,
                &bar,
                false,
            )?;
            arens.push(m.daily.nho09_aren.value);
        }
        let (mean, std, min, max) = stats(&arens);
        spread.push(Spread {
            bound: name,
            gd_n0: gd,
            aren_mean: mean,
            aren_std: std,
            aren_min: min,
            aren_max: max,
            verdict: exposure::NHO09_AREN.verdict(mean),
        });
    }
    bar.finish();
    // The paper's case: its car, the class E value, its speed, no files.
    let paper_case = super::modes::is_paper_vehicle(&base.vehicle)
        && road == RoadSpec::iso8608(RoadClass::E, road.seed)
        && a.opts.drive.speed == crate::paper::DRIVE_SPEED_M_S
        && a.files.road_file.is_none()
        && a.files.speed_file.is_none();
    let paper = (paper_case || a.compare_paper).then(|| {
        // aren scales with sqrt(Gd(n0)) for the linear car only.
        let linear = base.vehicle.elements.is_linear();
        let equivalent = spread
            .iter()
            .find(|s| linear && s.bound == "mean")
            .map(|mean| mean.gd_n0 * (PAPER_AREN / mean.aren_mean).powi(2));
        let modes = crate::model::Modes::compute(&crate::model::Matrices::assemble(&base.vehicle));
        PaperComparison {
            aren: PAPER_AREN,
            equivalent_gd_n0: equivalent,
            equivalent_class: equivalent
                .and_then(super::common::class_of)
                .map(|c| c.letter()),
            seat_resonance: modes.natural_frequencies_hz[super::modes::seat_mode(&modes)],
        }
    });
    let report = Report {
        drive: a.files.report(
            road.gd_n0,
            if profile.is_some() {
                mean_speed
            } else {
                a.opts.drive.speed
            },
            a.duration,
        ),
        periods_s: periods,
        run,
        spread,
        seeds: a.seeds,
        paper,
        tire_lift_off,
        nonlinear_elements: NonlinearRun::of(&base.vehicle, a.opts.drive.step),
    };
    a.opts.common.emit(&report, || print_report(&report))
}

/// The z-only day's lines: EU A(8) and VDV, NHO-09 aren and VDVR against their levels.
pub(super) fn print_daily(d: &DailyExposure) {
    for (name, j) in [
        ("EU A(8)", &d.eu_a8),
        ("EU VDV", &d.eu_vdv),
        ("NHO-09 aren", &d.nho09_aren),
        ("NHO-09 VDVR", &d.nho09_vdvr),
    ] {
        println!(
            "  {:<12} {:>7.3}  (action {}, limit {})  {}",
            name,
            j.value,
            j.limits.action,
            j.limits.limit,
            j.verdict.text()
        );
    }
}

fn print_report(r: &Report) {
    let total_h: f64 = r.periods_s.iter().sum::<f64>() / 3600.0;
    let road = r.drive.road_text(r.run.seed);
    let speed = r.drive.speed_text();
    // The paper is named only where its case is the one run (or its comparison asked for).
    let as_paper = if r.paper.is_some() {
        ", as in the paper"
    } else {
        ""
    };
    println!(
        "Whole-body vibration at the seat, z axis only{as_paper} (ISO 2631-1 Wk, kz = 1): {road}, {speed}, {} s simulated",
        r.drive.duration
    );
    if let Some(n) = &r.nonlinear_elements {
        println!("{}", n.line());
    }
    println!(
        "  aw    = {:.3} m/s2   MTVV = {:.3} m/s2   VDV = {:.2} m/s^1.75   crest factor = {:.2}",
        r.run.aw, r.run.mtvv, r.run.vdv, r.run.crest_factor
    );
    if r.run.additional_methods_needed {
        println!("  ISO 2631-1: the basic method may underestimate; see MTVV and VDV");
    }
    println!("{}", r.tire_lift_off.line());
    println!(
        "Daily exposure, z axis only{as_paper}: {}, {:.2} h in all",
        super::output::count(r.periods_s.len(), "period", "periods"),
        total_h
    );
    print_daily(&r.run.daily);
    match &r.run.three_axis {
        Some(t) => super::seat_axes::print(t),
        None => println!(
            "Three axes: not measured (--step above 1 ms is too coarse for the seat's x and y meters)"
        ),
    }
    if let Some(t) = &r.run.trade_offs {
        t.print();
    }
    if let Some(p) = &r.paper {
        println!(
            "The paper reports aren = {} m/s2 (above the 1.1 m/s2 limit) for one unpublished road realisation,",
            p.aren
        );
        println!("computed with h = {} s.", crate::paper::STEP_S);
    }
    let Some(mean) = r.spread.iter().find(|s| s.bound == "mean") else {
        return;
    };
    let class = r.drive.road.map_or("-".to_string(), |c| c.to_string());
    println!(
        "aren over {} for class {class}'s band (lower bound, class value, upper bound):",
        super::output::count(r.seeds as usize, "seed", "seeds")
    );
    for s in &r.spread {
        if r.seeds > 1 {
            println!(
                "  {:<5} Gd(n0) = {:>9.3e} m3: aren = {:.3} +- {:.3} m/s2 (min {:.3}, max {:.3})  {}",
                s.bound,
                s.gd_n0,
                s.aren_mean,
                s.aren_std,
                s.aren_min,
                s.aren_max,
                s.verdict.text()
            );
        } else {
            println!(
                "  {:<5} Gd(n0) = {:>9.3e} m3: aren = {:.3} m/s2  {}",
                s.bound,
                s.gd_n0,
                s.aren_mean,
                s.verdict.text()
            );
        }
    }
    let Some(p) = &r.paper else {
        return;
    };
    let Some(equivalent) = p.equivalent_gd_n0 else {
        return;
    };
    let gap = p.aren - mean.aren_mean;
    let spread = if r.seeds > 1 {
        let covers = gap.abs() <= 2.0 * mean.aren_std;
        format!(
            "The seed-to-seed spread ({:.1} % of the mean over {} seeds) {} the paper's value. ",
            100.0 * mean.aren_std / mean.aren_mean,
            r.seeds,
            if covers { "covers" } else { "cannot explain" }
        )
    } else {
        "With one seed there is no seed-to-seed spread to judge (--seeds N). ".to_string()
    };
    let nyquist = 0.5 / crate::paper::STEP_S;
    let seat = if p.seat_resonance > nyquist {
        format!(
            "where this seat's resonance at {:.2} Hz lives, cannot be represented at all",
            p.seat_resonance
        )
    } else {
        format!(
            "cannot be represented at all (this seat's resonance at {:.2} Hz lies below it)",
            p.seat_resonance
        )
    };
    println!(
        "{spread}The model is linear, so aren scales with sqrt(Gd(n0)), and aren = {} needs Gd(n0) = {:.3e} m3 (class {}), \
         {:.2} times the class {class} value. A generator with the common amplitude sqrt(Gd dn) instead of \
         sqrt(2 Gd dn) halves Gd (aren x 0.71, the 'lower' row), and at the paper's h = {} s ({:.1} Hz sampling) \
         the Wk band above {:.1} Hz {seat}.",
        p.aren,
        equivalent,
        p.equivalent_class.map_or("-".to_string(), |c| c.to_string()),
        equivalent / mean.gd_n0,
        crate::paper::STEP_S,
        1.0 / crate::paper::STEP_S,
        nyquist,
    );
}
