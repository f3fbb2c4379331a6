//! `fullcar simulate`: the paper's Figure 2 — the three integrators on the same road.

use super::common::{check_duration, Common, Drive};
use crate::road::RoadSpec;
use crate::sim::{RoadSource, SimConfig, Simulator};
use crate::solver::SolverKind;
use serde::Serialize;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Arguments of `simulate`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Shared options.
    #[command(flatten)]
    pub common: Common,
    /// Road, speed, internal step and seed.
    #[command(flatten)]
    pub drive: Drive,
    /// Integrator: newmark, cfd, state-space or all.
    #[arg(long, default_value = "all")]
    pub solver: String,
    /// Simulated time (s).
    #[arg(long, default_value_t = 60.0)]
    pub duration: f64,
    /// Directory for simulate.csv and simulate.svg; nothing is written without it.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Time between CSV rows (s); default: every step.
    #[arg(long)]
    pub output_interval: Option<f64>,
}

/// Signals compared between methods, in this order.
const SIGNALS: [&str; 4] = ["seat_z", "body_z", "seat_a", "body_a"];

/// One method's result.
#[derive(Debug, Serialize)]
pub struct MethodResult {
    /// Method name.
    pub solver: String,
    /// Why the method did not run, if it did not.
    pub refused: Option<String>,
    /// R.m.s. of seat_z (m), body_z (m), seat_a, body_a (m/s²).
    pub rms: Option<[f64; 4]>,
    /// Largest |difference| from the reference method per signal.
    pub max_abs_deviation: Option<[f64; 4]>,
    /// That deviation relative to the reference's r.m.s.
    pub relative_deviation: Option<[f64; 4]>,
}

/// The whole report.
#[derive(Debug, Serialize)]
pub struct Report {
    /// Road class letter.
    pub road: char,
    /// Speed (m/s).
    pub speed: f64,
    /// Duration (s).
    pub duration: f64,
    /// Step (s).
    pub step: f64,
    /// Seed.
    pub seed: u64,
    /// Names of the compared signals.
    pub signals: [&'static str; 4],
    /// Reference for the deviations (the exact state-space solution when it ran).
    pub reference: Option<String>,
    /// Per method.
    pub methods: Vec<MethodResult>,
    /// Largest relative deviation of any method from the reference over the four signals.
    pub largest_relative_deviation: Option<f64>,
    /// Central-difference stability limit for this vehicle (s).
    pub cfd_max_step: f64,
    /// Internal steps per method.
    pub steps: u64,
    /// Wall time of the integration loop (s).
    pub elapsed_s: f64,
    /// Tire lift-off of each method that ran (total tire force below zero).
    pub tire_lift_off: Vec<super::lift_off::TireLiftOff>,
}

fn parse_solvers(s: &str) -> Result<Vec<SolverKind>, String> {
    let all = [
        SolverKind::newmark_default(),
        SolverKind::CentralDifference,
        SolverKind::StateSpace,
    ];
    match s {
        "all" => Ok(all.to_vec()),
        _ => all
            .iter()
            .find(|k| k.name() == s)
            .map(|k| vec![*k])
            .ok_or_else(|| format!("--solver {s}: expected newmark, cfd, state-space or all")),
    }
}

/// Runs `simulate`.
pub fn run(a: &Args) -> Result<(), String> {
    let vehicle = a.common.vehicle()?;
    let class = a.drive.class()?;
    check_duration(a.duration)?;
    let kinds = parse_solvers(&a.solver)?;
    let interval = a.output_interval.unwrap_or(a.drive.step);
    if !(interval.is_finite() && interval > 0.0) {
        return Err(format!(
            "--output-interval {interval}: must be finite and > 0 s"
        ));
    }
    let base = SimConfig {
        vehicle,
        step: a.drive.step,
        road: RoadSource::Builtin(RoadSpec::iso8608(class, a.drive.seed)),
        ..SimConfig::default()
    };

    let mut sims = Vec::new();
    let mut methods = Vec::new();
    for kind in &kinds {
        let cfg = SimConfig {
            solver: *kind,
            ..base.clone()
        };
        match Simulator::new(cfg) {
            Ok(mut sim) => {
                sim.set_speed(a.drive.speed).map_err(|e| e.to_string())?;
                sims.push(sim);
                methods.push(MethodResult {
                    solver: kind.name().to_string(),
                    refused: None,
                    rms: None,
                    max_abs_deviation: None,
                    relative_deviation: None,
                });
            }
            Err(e) => methods.push(MethodResult {
                solver: kind.name().to_string(),
                refused: Some(e.to_string()),
                rms: None,
                max_abs_deviation: None,
                relative_deviation: None,
            }),
        }
    }
    let cfd_max_step = crate::solver::cfd_max_step(&crate::model::Matrices::assemble(&vehicle));
    if sims.is_empty() {
        return Err(methods
            .iter()
            .filter_map(|m| m.refused.clone())
            .collect::<Vec<_>>()
            .join("; "));
    }
    let running: Vec<usize> = (0..methods.len())
        .filter(|&i| methods[i].refused.is_none())
        .collect();
    // Reference: the state-space solution (exact for the piecewise-linear road) when it ran.
    let reference = sims
        .iter()
        .position(|s| s.config().solver == SolverKind::StateSpace)
        .unwrap_or(0);

    let n_out = (a.duration / interval).round() as u64;
    let every_step = (interval - a.drive.step).abs() < 1e-12 * a.drive.step;
    let mut sumsq = vec![[0.0f64; 4]; sims.len()];
    let mut maxdev = vec![[0.0f64; 4]; sims.len()];
    let mut rows: Vec<Vec<[f64; 4]>> = vec![Vec::new(); sims.len()];
    let mut times = Vec::new();
    let bar = super::progress::Progress::new(n_out);
    let start = Instant::now();
    for k in 1..=n_out {
        let t = if every_step {
            k as f64 * a.drive.step
        } else {
            k as f64 * interval
        };
        let mut values = [[0.0f64; 4]; 8];
        for (i, sim) in sims.iter_mut().enumerate() {
            sim.advance(t).map_err(|e| e.to_string())?;
            // On the grid the outputs are the kinematics themselves; no need for the full Outputs.
            let k = sim.kinematics();
            values[i] = [k.q[0], k.q[1], k.qdd[0], k.qdd[1]];
            for s in 0..4 {
                sumsq[i][s] += values[i][s] * values[i][s];
            }
        }
        for i in 0..sims.len() {
            for s in 0..4 {
                maxdev[i][s] = maxdev[i][s].max((values[i][s] - values[reference][s]).abs());
            }
        }
        if a.out.is_some() {
            times.push(sims[0].grid_time());
            for i in 0..sims.len() {
                rows[i].push(values[i]);
            }
        }
        bar.tick(k);
    }
    bar.finish();
    let elapsed_s = start.elapsed().as_secs_f64();

    let rms: Vec<[f64; 4]> = sumsq
        .iter()
        .map(|s| s.map(|v| (v / n_out.max(1) as f64).sqrt()))
        .collect();
    let mut largest: Option<f64> = None;
    for (j, &mi) in running.iter().enumerate() {
        let m = &mut methods[mi];
        m.rms = Some(rms[j]);
        if sims.len() > 1 && j != reference {
            let rel = [0, 1, 2, 3].map(|s| maxdev[j][s] / rms[reference][s].max(f64::MIN_POSITIVE));
            largest = Some(rel.iter().copied().fold(largest.unwrap_or(0.0), f64::max));
            m.max_abs_deviation = Some(maxdev[j]);
            m.relative_deviation = Some(rel);
        }
    }
    let report = Report {
        road: class.letter(),
        speed: a.drive.speed,
        duration: a.duration,
        step: a.drive.step,
        seed: a.drive.seed,
        signals: SIGNALS,
        reference: (sims.len() > 1).then(|| sims[reference].config().solver.name().to_string()),
        methods,
        largest_relative_deviation: largest,
        cfd_max_step,
        steps: sims[0].grid_steps(),
        elapsed_s,
        tire_lift_off: sims.iter().map(super::lift_off::TireLiftOff::of).collect(),
    };
    if let Some(dir) = &a.out {
        write_outputs(dir, &report, &times, &rows, &running)?;
    }
    a.common.emit(&report, || print_report(&report))
}

fn print_report(r: &Report) {
    println!(
        "Class {} road, {} m/s, {} s, h = {} s, seed {} (central-difference limit {:.5} s)",
        r.road, r.speed, r.duration, r.step, r.seed, r.cfd_max_step
    );
    println!(
        "{:<12} {:>12} {:>12} {:>12} {:>12}",
        "method", "seat_z rms", "body_z rms", "seat_a rms", "body_a rms"
    );
    for m in &r.methods {
        match (&m.refused, &m.rms) {
            (Some(why), _) => println!("{:<12} refused: {why}", m.solver),
            (None, Some(rms)) => println!(
                "{:<12} {:>10.4e} m {:>10.4e} m {:>8.4} m/s2 {:>8.4} m/s2",
                m.solver, rms[0], rms[1], rms[2], rms[3]
            ),
            _ => {}
        }
    }
    if let Some(reference) = &r.reference {
        println!("largest deviation from {reference} (max |difference| / reference r.m.s.):");
        for m in &r.methods {
            if let Some(rel) = m.relative_deviation {
                println!(
                    "  {:<10} seat_z {:.3e}  body_z {:.3e}  seat_a {:.3e}  body_a {:.3e}",
                    m.solver, rel[0], rel[1], rel[2], rel[3]
                );
            }
        }
        if let Some(l) = r.largest_relative_deviation {
            println!("  largest: {:.3} %", 100.0 * l);
        }
    }
    if r.step > r.cfd_max_step {
        println!(
            "note: h = {} s is above the central-difference stability limit {:.5} s and cannot resolve \
             the 5-13 Hz modes (Nyquist {:.2} Hz); the Newmark result differs from the exact \
             state-space solution by the deviation shown.",
            r.step,
            r.cfd_max_step,
            0.5 / r.step
        );
    }
    println!("{} steps per method in {:.3} s", r.steps, r.elapsed_s);
    for l in &r.tire_lift_off {
        println!("{}", l.line());
    }
}

fn write_outputs(
    dir: &Path,
    report: &Report,
    times: &[f64],
    rows: &[Vec<[f64; 4]>],
    running: &[usize],
) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let names: Vec<&str> = running
        .iter()
        .map(|&i| report.methods[i].solver.as_str())
        .collect();
    let path = dir.join("simulate.csv");
    let file = std::fs::File::create(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut w = std::io::BufWriter::new(file);
    let mut header = vec!["time".to_string()];
    for n in &names {
        for s in SIGNALS {
            header.push(format!("{n}.{s}"));
        }
    }
    let io = |e: std::io::Error| format!("{}: {e}", path.display());
    writeln!(w, "{}", header.join(",")).map_err(io)?;
    for (k, t) in times.iter().enumerate() {
        write!(w, "{t}").map_err(io)?;
        for r in rows {
            for v in r[k] {
                write!(w, ",{v}").map_err(io)?;
            }
        }
        writeln!(w).map_err(io)?;
    }
    w.flush().map_err(io)?;
    super::figure2::plot(&dir.join("simulate.svg"), report, &names, times, rows)
}
