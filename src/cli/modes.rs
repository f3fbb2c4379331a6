//! `fullcar modes`: natural frequencies and mode shapes beside the paper's Table 2, plus the damped
//! modes of the state matrix.

use super::common::Common;
use crate::model::matrices::DOF_NAMES;
use crate::model::{damped_modes, Matrices, Modes, NDOF};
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

/// Runs `modes`.
pub fn run(a: &Args) -> Result<(), String> {
    let p = a.common.vehicle("modes")?;
    let mats = Matrices::assemble(&p);
    let modes = Modes::compute(&mats);
    let damped = damped_modes(&mats);
    let paper = table2_shape_at_dof;

    if a.common.json {
        let shapes: Vec<Vec<f64>> = (0..NDOF)
            .map(|j| modes.shapes.column(j).iter().copied().collect())
            .collect();
        let paper_shapes: Vec<Vec<f64>> = (0..NDOF)
            .map(|j| (0..NDOF).map(|i| paper(j, i)).collect())
            .collect();
        let out = json!({
            "lf_m": p.lf,
            "dof_names": DOF_NAMES,
            "natural_frequencies_hz": modes.natural_frequencies_hz,
            "mode_shapes": shapes,
            "mode_shapes_layout": MODE_SHAPES_LAYOUT,
            "damped_modes": damped.iter().map(|d| json!({
                "natural_frequency_hz": d.natural_frequency_hz,
                "damped_frequency_hz": d.damped_frequency_hz,
                "damping_ratio": d.damping_ratio,
            })).collect::<Vec<_>>(),
            "paper": {
                "natural_frequencies_hz": TABLE2_FREQUENCIES_HZ,
                "mode_shapes": paper_shapes,
                "mode_shapes_layout": MODE_SHAPES_LAYOUT,
                "note": "Table 2 as printed, rows reordered to dof_names (paper z7/z8 = our RL/RR)",
                "misprints": TABLE2_MISPRINTS.iter().map(|m| json!({
                    "mode": m.mode + 1, "dof": DOF_NAMES[m.dof()], "printed": m.printed,
                    "likely": m.likely, "reason": m.reason,
                })).collect::<Vec<_>>(),
            },
        });
        return super::json::emit(&out);
    }

    println!("Natural frequencies (Hz), lf = {} m; paper Table 2", p.lf);
    println!(
        "{:>5} {:>10} {:>10} {:>10}",
        "mode", "computed", "paper", "deviation"
    );
    let pairs = modes
        .natural_frequencies_hz
        .iter()
        .zip(&TABLE2_FREQUENCIES_HZ);
    for (j, (f, fp)) in pairs.enumerate() {
        println!("{:>5} {f:>10.4} {fp:>10.4} {:>+10.4}", j + 1, f - fp);
    }
    if (p.lf - 1.50).abs() > 1e-12 {
        println!(
            "note: Table 2 was computed with lf = 1.50 m; --set geometry.lf=1.5 reproduces it"
        );
    }
    println!();
    println!("Mode shapes, magnitudes |computed| / |paper| (unit length; signs are convention,");
    println!("the paper's roll is positive right side up;");
    println!("paper rows z7/z8 shown as our RL/RR; * = Table 2 misprint, see below)");
    print!("{:>9}", "dof");
    for j in 0..NDOF {
        print!(" {:>15}", format!("mode {}", j + 1));
    }
    println!();
    for (i, name) in DOF_NAMES.iter().enumerate() {
        print!("{name:>9}");
        for j in 0..NDOF {
            let star = if TABLE2_MISPRINTS.iter().any(|m| m.mode == j && m.dof() == i) {
                "*"
            } else {
                " "
            };
            let cell = format!(
                "{:.4}/{:.4}{star}",
                modes.shapes[(i, j)].abs(),
                paper(j, i).abs()
            );
            print!(" {cell:>15}");
        }
        println!();
    }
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
