//! `fullcar export-system`: hands the 16-state system and the road to an outside solver.
//!
//! scripts/compare_lsim.py times scipy.signal.lsim on exactly what `fullcar simulate --solver
//! state-space` integrates: A and B of x' = A x + B zr (state of [`crate::model::state_space`]),
//! the initial state, and the road heights under FR, FL, RR, RL at every grid point, plus the
//! crate's own seat displacement for a sample-by-sample comparison.

use super::common::{check_duration, DriveArgs};
use crate::model::state_space::StateSpaceModel;
use crate::sim::{SimConfig, Simulator};
use crate::solver::SolverKind;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::PathBuf;

/// Arguments of `export-system` (road and timing as for `simulate`; `--json` prints the files
/// written and the run as JSON).
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Shared options; road, speed, internal step and seed.
    #[command(flatten)]
    pub opts: DriveArgs,
    /// Simulated time: seconds, or with a unit (`90s`, `10min`, `1.5h`); at most one day.
    #[arg(long, default_value_t = 60.0, allow_negative_numbers = true, value_parser = super::limits::seconds)]
    pub duration: f64,
    /// Directory for system.json, road.f64 ((steps + 1) x 4 little-endian f64, rows FR FL RR RL)
    /// and seat_z.f64 (steps + 1 little-endian f64).
    #[arg(long)]
    pub out: PathBuf,
}

/// The matrices and run description written to system.json.
#[derive(serde::Serialize)]
struct System {
    /// A (16 x 16), by rows.
    a: Vec<Vec<f64>>,
    /// B (16 x 4), by rows.
    b: Vec<Vec<f64>>,
    /// State at t = 0 (static equilibrium on the road).
    x0: Vec<f64>,
    /// Step h (s).
    #[serde(rename = "step_s")]
    step: f64,
    /// Number of steps; the binary files hold steps + 1 rows (t = 0 .. steps h).
    steps: u64,
    /// Road class, speed and seed, for the record.
    road: char,
    #[serde(rename = "speed_m_s")]
    speed: f64,
    seed: u64,
}

fn f64_writer(path: PathBuf) -> Result<BufWriter<File>, String> {
    File::create(&path)
        .map(BufWriter::new)
        .map_err(|e| format!("{}: {e}", path.display()))
}

/// Runs `export-system`.
pub fn run(a: &Args) -> Result<(), String> {
    let class = a.opts.drive.class()?;
    check_duration(a.duration, a.opts.drive.step)?;
    let cfg = SimConfig {
        solver: SolverKind::StateSpace,
        ..a.opts.config("export-system", super::params::DRIVE)?
    };
    let mut sim = Simulator::new(cfg).map_err(|e| e.to_string())?;
    sim.set_speed(a.opts.drive.speed)
        .map_err(|e| e.to_string())?;
    let ss = StateSpaceModel::new(sim.matrices());
    let k0 = *sim.kinematics();
    let x0 = ss.state_from(&k0.q, &k0.qd, &sim.road_sample().z);
    let steps = (a.duration / a.opts.drive.step).round() as u64;
    std::fs::create_dir_all(&a.out).map_err(|e| format!("{}: {e}", a.out.display()))?;

    let mut road = f64_writer(a.out.join("road.f64"))?;
    let mut seat = f64_writer(a.out.join("seat_z.f64"))?;
    let io = |e: std::io::Error| e.to_string();
    for n in 0..=steps {
        if n > 0 {
            sim.advance(n as f64 * a.opts.drive.step)
                .map_err(|e| e.to_string())?;
        }
        for z in sim.road_sample().z.iter() {
            road.write_all(&z.to_le_bytes()).map_err(io)?;
        }
        seat.write_all(&sim.kinematics().q[0].to_le_bytes())
            .map_err(io)?;
    }
    road.flush().map_err(io)?;
    seat.flush().map_err(io)?;

    let rows = |m: &dyn Fn(usize, usize) -> f64, c: usize| -> Vec<Vec<f64>> {
        (0..16).map(|i| (0..c).map(|j| m(i, j)).collect()).collect()
    };
    let system = System {
        a: rows(&|i, j| ss.a[(i, j)], 16),
        b: rows(&|i, j| ss.b[(i, j)], 4),
        x0: x0.iter().copied().collect(),
        step: a.opts.drive.step,
        steps,
        road: class.letter(),
        speed: a.opts.drive.speed,
        seed: a.opts.drive.seed,
    };
    let json = serde_json::to_string_pretty(&system).map_err(|e| e.to_string())?;
    std::fs::write(a.out.join("system.json"), json)
        .map_err(|e| format!("{}: {e}", a.out.display()))?;
    if a.opts.common.json {
        let files: Vec<_> = ["system.json", "road.f64", "seat_z.f64"]
            .iter()
            .map(|f| a.out.join(f))
            .collect();
        return super::json::emit(&serde_json::json!({
            "files": files,
            "steps": steps,
            "step_s": a.opts.drive.step,
            "speed_m_s": a.opts.drive.speed,
            "road": class.letter(),
            "seed": a.opts.drive.seed,
        }));
    }
    println!(
        "wrote system.json, road.f64 and seat_z.f64 ({} steps) to {}",
        steps,
        a.out.display()
    );
    Ok(())
}
