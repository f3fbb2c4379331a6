//! `fullcar modes`: natural frequencies and mode shapes, each mode named from its shape, plus the
//! damped modes of the state matrix; beside the paper's Table 2 only for the paper's car.

use super::common::Common;
use crate::model::matrices::DOF_NAMES;
use crate::model::{damped_modes, Matrices, Modes, VehicleParams, NDOF};
use crate::paper::{table2_shape_at_dof, TABLE2_FREQUENCIES_HZ, TABLE2_MISPRINTS};
use serde_json::json;

/// Arguments of `modes`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    /// Shared options.
    pub common: Common,
}

/// How the JSON's `mode_shapes` are laid out (the JSON says it too, so no reader has to guess).
pub const MODE_SHAPES_LAYOUT: &str =
    "rows are modes: mode_shapes[j][i] is mode j + 1 at coordinate dof_names[i] (unit length)";

/// Whether `p` is the paper's car: Table 1 as printed (lf = 1.55 m) or as Table 2 was computed
/// (lf = 1.50 m). Only then are the paper's figures a comparison for the results.
pub fn is_paper_vehicle(p: &VehicleParams) -> bool {
    *p == VehicleParams::default() || *p == VehicleParams::paper_table2()
}

/// The seat mode: the one with the largest seat deflection relative to the body, |φ_seat − φ_body|
/// (in the bounce mode the seat rides with the body; in the seat mode it moves against it).
pub fn seat_mode(modes: &Modes) -> usize {
    let rel = |j: usize| (modes.shapes[(0, j)] - modes.shapes[(1, j)]).abs();
    (0..NDOF)
        .max_by(|&a, &b| rel(a).total_cmp(&rel(b)))
        .expect("NDOF > 0")
}

/// Names each mode from its shape (coordinates as in [`DOF_NAMES`]): the seat mode (see
/// [`seat_mode`]); otherwise the largest of body bounce, pitch, roll and the front and rear wheel
/// pairs (a pair's length sqrt(φ_l² + φ_r²)); a wheel pair's mode is in phase when both wheels
/// move the same way, out of phase (axle tramp) when they move against each other.
pub fn mode_names(modes: &Modes) -> [String; NDOF] {
    let seat = seat_mode(modes);
    std::array::from_fn(|j| {
        if j == seat {
            return "seat".to_string();
        }
        let s = |i: usize| modes.shapes[(i, j)];
        let pair = |a: usize, b: usize| s(a).hypot(s(b));
        let parts = [
            (s(1).abs(), "bounce"),
            (s(2).abs(), "pitch"),
            (s(3).abs(), "roll"),
            (pair(4, 5), "front"),
            (pair(6, 7), "rear"),
        ];
        let (_, what) = parts
            .iter()
            .copied()
            .max_by(|a, b| a.0.total_cmp(&b.0))
            .expect("five parts");
        let (a, b) = match what {
            "front" => (4, 5),
            "rear" => (6, 7),
            body => return body.to_string(),
        };
        let phase = if s(a) * s(b) >= 0.0 {
            "in phase"
        } else {
            "out of phase"
        };
        format!("wheel hop {what}, {phase}")
    })
}

/// The paper's mode `j` at our coordinate `i` with the column's sign matched to ours (a mode
/// shape's sign is a convention; the paper's roll row keeps its own).
fn paper_matched(modes: &Modes, j: usize, i: usize) -> f64 {
    let dot: f64 = (0..NDOF)
        .map(|k| modes.shapes[(k, j)] * table2_shape_at_dof(j, k))
        .sum();
    dot.signum() * table2_shape_at_dof(j, i)
}

/// Runs `modes`.
pub fn run(a: &Args) -> Result<(), String> {
    let p = a.common.vehicle("modes")?;
    let mats = Matrices::assemble(&p);
    let modes = Modes::compute(&mats);
    let damped = damped_modes(&mats);
    let names = mode_names(&modes);
    let paper_car = is_paper_vehicle(&p);

    if a.common.json {
        let shapes: Vec<Vec<f64>> = (0..NDOF)
            .map(|j| modes.shapes.column(j).iter().copied().collect())
            .collect();
        let mut out = json!({
            "lf_m": p.lf,
            "dof_names": DOF_NAMES,
            "mode_names": names,
            "natural_frequencies_hz": modes.natural_frequencies_hz,
            "mode_shapes": shapes,
            "mode_shapes_layout": MODE_SHAPES_LAYOUT,
            "damped_modes": damped.iter().map(|d| json!({
                "natural_frequency_hz": d.natural_frequency_hz,
                "damped_frequency_hz": d.damped_frequency_hz,
                "damping_ratio": d.damping_ratio,
            })).collect::<Vec<_>>(),
        });
        if paper_car {
            let paper_shapes: Vec<Vec<f64>> = (0..NDOF)
                .map(|j| (0..NDOF).map(|i| table2_shape_at_dof(j, i)).collect())
                .collect();
            out["paper"] = json!({
                "natural_frequencies_hz": TABLE2_FREQUENCIES_HZ,
                "mode_shapes": paper_shapes,
                "mode_shapes_layout": MODE_SHAPES_LAYOUT,
                "note": "Table 2 as printed, rows reordered to dof_names (paper z7/z8 = our RL/RR)",
                "misprints": TABLE2_MISPRINTS.iter().map(|m| json!({
                    "mode": m.mode + 1, "dof": DOF_NAMES[m.dof()], "printed": m.printed,
                    "likely": m.likely, "reason": m.reason,
                })).collect::<Vec<_>>(),
            });
        }
        super::linearised::add_json(&p, &mut out);
        return super::json::emit(&out);
    }

    super::linearised::print(&p);
    if paper_car {
        println!("Natural frequencies (Hz), lf = {} m; paper Table 2", p.lf);
        println!(
            "{:>5} {:<29} {:>10} {:>10} {:>10}",
            "mode", "shape", "computed", "paper", "deviation"
        );
        let pairs = modes
            .natural_frequencies_hz
            .iter()
            .zip(&TABLE2_FREQUENCIES_HZ);
        for (j, (f, fp)) in pairs.enumerate() {
            println!(
                "{:>5} {:<29} {f:>10.4} {fp:>10.4} {:>+10.4}",
                j + 1,
                names[j],
                f - fp
            );
        }
        if (p.lf - 1.50).abs() > 1e-12 {
            println!(
                "note: Table 2 was computed with lf = 1.50 m; --set geometry.lf=1.5 reproduces it"
            );
        }
    } else {
        println!(
            "Natural frequencies (Hz) of this vehicle (lf = {} m; not the paper's car, so no Table 2 comparison)",
            p.lf
        );
        println!("{:>5} {:<29} {:>10}", "mode", "shape", "f (Hz)");
        for (j, f) in modes.natural_frequencies_hz.iter().enumerate() {
            println!("{:>5} {:<29} {f:>10.4}", j + 1, names[j]);
        }
    }
    if a.common.quiet {
        // --quiet: the frequencies only (no shapes, no damped modes).
        return Ok(());
    }
    println!();
    if paper_car {
        println!("Mode shapes, computed / paper (unit length; a mode's sign is a convention: the paper's");
        println!("column is shown with its sign matched to ours, its roll row is positive right side up;");
        println!("paper rows z7/z8 shown as our RL/RR; * = Table 2 misprint, see below)");
    } else {
        println!("Mode shapes (unit length, signed; the largest entry of each mode is positive;");
        println!("pitch and roll in rad, the others in m)");
    }
    let width = if paper_car { 17 } else { 9 };
    print!("{:>9}", "dof");
    for j in 0..NDOF {
        print!(" {:>width$}", format!("mode {}", j + 1));
    }
    println!();
    for (i, name) in DOF_NAMES.iter().enumerate() {
        print!("{name:>9}");
        for j in 0..NDOF {
            let cell = if paper_car {
                let star = if TABLE2_MISPRINTS.iter().any(|m| m.mode == j && m.dof() == i) {
                    "*"
                } else {
                    " "
                };
                format!(
                    "{:+.4}/{:+.4}{star}",
                    modes.shapes[(i, j)],
                    paper_matched(&modes, j, i)
                )
            } else {
                format!("{:+.4}", modes.shapes[(i, j)])
            };
            print!(" {cell:>width$}");
        }
        println!();
    }
    if paper_car {
        for m in &TABLE2_MISPRINTS {
            println!(
                "  * mode {} {}: printed {}, likely {} ({})",
                m.mode + 1,
                DOF_NAMES[m.dof()],
                m.printed,
                m.likely,
                m.reason
            );
        }
    }
    println!();
    println!("Damped modes (eigenvalues of the state matrix)");
    println!(
        "{:>5} {:>12} {:>12} {:>9}",
        "mode", "f_n (Hz)", "f_d (Hz)", "zeta"
    );
    for (j, d) in damped.iter().enumerate() {
        println!(
            "{:>5} {:>12.4} {:>12.4} {:>9.4}",
            j + 1,
            d.natural_frequency_hz,
            d.damped_frequency_hz,
            d.damping_ratio
        );
    }
    Ok(())
}
