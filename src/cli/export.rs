//! `fullcar export-system`: hands the 16-state system and the road to an outside solver.
//!
//! scripts/compare_lsim.py times scipy.signal.lsim on exactly what `fullcar simulate --solver
//! state-space` integrates: A and B of x' = A x + B zr (state of [`crate::model::state_space`]),
//! the initial state, and the road heights under FR, FL, RR, RL at every grid point, plus the
//! crate's own seat displacement for a sample-by-sample comparison.
//!
//! system.json is a complete LTI system for scipy.signal or python-control: the state, input and
//! output names and units in their order, and C and D of displacement, suspension-deflection and
//! velocity outputs y = C x + D zr (q = x₁, q' = x₂ + M⁻¹Cr zr, paper eq. 10). Accelerations are
//! not of that form (q'' needs zr'); in the frequency domain they are -ω² times the displacement.

use super::common::{check_duration, DriveArgs};
use crate::model::matrices::{body_point, wheel_positions};
use crate::model::state_space::StateSpaceModel;
use crate::model::NDOF;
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
    #[arg(long, default_value_t = 60.0, allow_hyphen_values = true, value_parser = super::limits::seconds)]
    pub duration: f64,
    /// Directory for system.json, road.f64 ((steps + 1) x 4 little-endian f64, rows FR FL RR RL)
    /// and seat_z.f64 (steps + 1 little-endian f64).
    #[arg(long)]
    pub out: PathBuf,
}

/// The state x of paper eq. 10 in order, with units: q, then q' - M⁻¹Cr zr (only the wheels'
/// velocities are shifted; the names are the FMU's Model Exchange states).
pub const STATES: [(&str, &str); 16] = [
    ("state.seat.z", "m"),
    ("state.body.z", "m"),
    ("state.body.pitch", "rad"),
    ("state.body.roll", "rad"),
    ("state.wheel_fr.z", "m"),
    ("state.wheel_fl.z", "m"),
    ("state.wheel_rr.z", "m"),
    ("state.wheel_rl.z", "m"),
    ("state.seat.v", "m/s"),
    ("state.body.v", "m/s"),
    ("state.body.pitch_rate", "rad/s"),
    ("state.body.roll_rate", "rad/s"),
    ("state.wheel_fr.v_shifted", "m/s"),
    ("state.wheel_fl.v_shifted", "m/s"),
    ("state.wheel_rr.v_shifted", "m/s"),
    ("state.wheel_rl.v_shifted", "m/s"),
];

/// The inputs zr in order (road heights under FR, FL, RR, RL).
const INPUTS: [(&str, &str); 4] = [
    ("road.z_fr", "m"),
    ("road.z_fl", "m"),
    ("road.z_rr", "m"),
    ("road.z_rl", "m"),
];

/// The outputs: the 8 coordinates q, the 4 suspension deflections (body point minus wheel, as
/// the FMU's), the 8 velocities q' (names as the FMU's outputs).
const OUTPUTS: [(&str, &str); 20] = [
    ("seat.z", "m"),
    ("body.z", "m"),
    ("body.pitch", "rad"),
    ("body.roll", "rad"),
    ("wheel_fr.z", "m"),
    ("wheel_fl.z", "m"),
    ("wheel_rr.z", "m"),
    ("wheel_rl.z", "m"),
    ("suspension_fr.deflection", "m"),
    ("suspension_fl.deflection", "m"),
    ("suspension_rr.deflection", "m"),
    ("suspension_rl.deflection", "m"),
    ("seat.v", "m/s"),
    ("body.v", "m/s"),
    ("body.pitch_rate", "rad/s"),
    ("body.roll_rate", "rad/s"),
    ("wheel_fr.v_z", "m/s"),
    ("wheel_fl.v_z", "m/s"),
    ("wheel_rr.v_z", "m/s"),
    ("wheel_rl.v_z", "m/s"),
];

/// A name with its unit (system.json's `states`, `inputs`, `outputs`).
#[derive(serde::Serialize)]
struct Named {
    name: &'static str,
    unit: &'static str,
}

fn named(list: &[(&'static str, &'static str)]) -> Vec<Named> {
    list.iter()
        .map(|&(name, unit)| Named { name, unit })
        .collect()
}

/// The matrices and run description written to system.json.
#[derive(serde::Serialize)]
struct System {
    /// What the file is.
    description: &'static str,
    /// The states x in the order of A's rows and columns.
    states: Vec<Named>,
    /// The inputs zr in the order of B's and D's columns.
    inputs: Vec<Named>,
    /// The outputs y = C x + D zr in the order of C's and D's rows.
    outputs: Vec<Named>,
    /// A (16 x 16), by rows.
    a: Vec<Vec<f64>>,
    /// B (16 x 4), by rows.
    b: Vec<Vec<f64>>,
    /// C (20 x 16), by rows.
    c: Vec<Vec<f64>>,
    /// D (20 x 4), by rows.
    d: Vec<Vec<f64>>,
    /// State at t = 0 (static equilibrium on the road).
    x0: Vec<f64>,
    /// Step h (s).
    #[serde(rename = "step_s")]
    step: f64,
    /// Number of steps; the binary files hold steps + 1 rows (t = 0 .. steps h).
    steps: u64,
    /// ISO 8608 band of the road's Gd(n0), speed and seed, for the record.
    road: char,
    #[serde(rename = "gd_n0_m3")]
    gd_n0: f64,
    #[serde(rename = "speed_m_s")]
    speed: f64,
    seed: u64,
    /// The rear axle meets the road wheelbase / speed later than the front (s).
    #[serde(rename = "rear_delay_s")]
    rear_delay: f64,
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
    // The road the run used (a `--set road.Gd_n0` included), named by its ISO 8608 band.
    let gd_n0 = match &cfg.road {
        crate::sim::RoadSource::Builtin(spec) => spec.gd_n0,
        _ => class.gd_n0(crate::road::Bound::Mean),
    };
    let band = super::common::class_of(gd_n0).unwrap_or(class).letter();
    let vehicle = cfg.vehicle;
    if !vehicle.elements.is_linear() {
        return Err(format!(
            "export-system writes the linear system x' = A x + B zr, and the elements of the {} \
             are nonlinear: the matrices would be their linearisation about the static \
             equilibrium and the seat response not the model's; `fullcar simulate` runs the \
             nonlinear car",
            vehicle.elements.nonlinear_sites()
        ));
    }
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
    let (c, d) = outputs(&ss, &vehicle);
    let system = System {
        description: "x' = A x + B zr, y = C x + D zr (paper eq. 10); SI units as named",
        states: named(&STATES),
        inputs: named(&INPUTS),
        outputs: named(&OUTPUTS),
        a: rows(&|i, j| ss.a[(i, j)], 16),
        b: rows(&|i, j| ss.b[(i, j)], 4),
        c,
        d,
        x0: x0.iter().copied().collect(),
        step: a.opts.drive.step,
        steps,
        road: band,
        gd_n0,
        speed: a.opts.drive.speed,
        seed: a.opts.drive.seed,
        rear_delay: vehicle.wheelbase() / a.opts.drive.speed,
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
            "road": band,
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

/// C and D of [`OUTPUTS`]: q = x₁; deflection = body point · q minus the wheel; q' = x₂ + M⁻¹Cr zr.
fn outputs(
    ss: &StateSpaceModel,
    p: &crate::model::VehicleParams,
) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
    let mut c = vec![vec![0.0; 2 * NDOF]; OUTPUTS.len()];
    let mut d = vec![vec![0.0; 4]; OUTPUTS.len()];
    for i in 0..NDOF {
        c[i][i] = 1.0;
        c[12 + i][NDOF + i] = 1.0;
        for (w, dw) in d[12 + i].iter_mut().enumerate() {
            *dw = ss.minv_cr[(i, w)];
        }
    }
    for (w, (x, y)) in wheel_positions(p).into_iter().enumerate() {
        let b = body_point(x, y);
        for (ci, bi) in c[NDOF + w].iter_mut().zip(b.iter()) {
            *ci = *bi;
        }
        c[NDOF + w][crate::model::Dof::WheelFr as usize + w] -= 1.0;
    }
    (c, d)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The state names are the FMU's first 16 Model Exchange states, with their units.
    #[test]
    fn states_are_the_fmu_model_exchange_states() {
        let table: Vec<(&str, &str)> = crate::fmi::fullcar_table::FULLCAR_VARIABLES
            .iter()
            .filter(|v| v.name.starts_with("state."))
            .map(|v| (v.name, v.unit))
            .take(16)
            .collect();
        assert_eq!(table, STATES.to_vec());
    }
}
