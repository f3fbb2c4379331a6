//! `fullcar modes`: natural frequencies and mode shapes beside the paper's Table 2, plus the damped
//! modes of the state matrix.

use super::common::Common;
use crate::model::matrices::DOF_NAMES;
use crate::model::{damped_modes, Matrices, Modes, NDOF};
use serde_json::json;

/// Arguments of `modes`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    /// Shared options.
    pub common: Common,
}

/// Table 2's natural frequencies as printed (Hz).
pub const PAPER_FREQUENCIES_HZ: [f64; NDOF] = [
    1.2152, 1.9389, 2.7872, 5.2157, 12.0804, 12.0860, 13.1248, 13.1757,
];

/// Table 2's mode shapes as printed, `[mode][row]`, rows in the paper's order z1..z8.
///
/// The paper's rows z7, z8 are our RL, RR (see [`PAPER_ROW_OF_DOF`]); four entries are misprints
/// (see [`PAPER_MISPRINTS`]).
pub const PAPER_SHAPES: [[f64; NDOF]; NDOF] = [
    [
        0.6793, 0.6456, 0.0512, -0.109, 0.1835, 0.1909, 0.1588, 0.1541,
    ],
    [
        -0.2696, -0.565, 0.7004, 0.0167, -0.3636, -0.3752, 0.2794, 0.2868,
    ],
    [
        0.5222, -0.0188, 0.0065, -0.7319, -0.2699, 0.2505, 0.1654, -0.1680,
    ],
    [
        -0.9915, 0.0299, -0.0066, -0.1025, -0.0259, 0.0568, 0.0315, -0.229,
    ],
    [
        0.0005, -0.0038, -0.0062, -0.0002, 0.0118, 0.0126, 0.6987, 0.7152,
    ],
    [
        -0.0020, 0.0001, 0.0001, -0.0185, -0.0431, 0.0432, -0.7139, 0.6974,
    ],
    [
        -0.0013, 0.0058, -0.0076, 0.0001, -0.7115, -0.7024, 0.0104, 0.0102,
    ],
    [
        0.0029, -0.0001, 0.0001, 0.0329, -0.7013, 0.7013, 0.0363, -0.0363,
    ],
];

/// For each of our DoFs (q order), the paper's Table 2 row: the paper's z7/z8 are our RL/RR.
pub const PAPER_ROW_OF_DOF: [usize; NDOF] = [0, 1, 2, 3, 4, 5, 7, 6];

/// Table 2 entries that are misprints: (mode, our DoF index, printed value, likely value, reason).
///
/// The likely values, signs included, follow from our shapes: every printed column is ours times
/// ±1 once the paper's roll is read as positive right side up.
pub const PAPER_MISPRINTS: [(usize, usize, f64, f64, &str); 4] = [
    (0, 3, -0.109, -0.0109, "lost digit"),
    (1, 1, -0.565, -0.0565, "lost digit"),
    (3, 6, -0.229, -0.0229, "lost digit"),
    (
        7,
        5,
        0.7013,
        0.7103,
        "transposed digits (0.7013 gives the column norm 0.9937)",
    ),
];

/// How the JSON's `mode_shapes` are laid out (the JSON says it too, so no reader has to guess).
pub const MODE_SHAPES_LAYOUT: &str =
    "rows are modes: mode_shapes[j][i] is mode j + 1 at coordinate dof_names[i] (unit length)";

/// Runs `modes`.
pub fn run(a: &Args) -> Result<(), String> {
    let p = a.common.vehicle("modes")?;
    let mats = Matrices::assemble(&p);
    let modes = Modes::compute(&mats);
    let damped = damped_modes(&mats);
    let paper = |mode: usize, dof: usize| PAPER_SHAPES[mode][PAPER_ROW_OF_DOF[dof]];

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
                "natural_frequencies_hz": PAPER_FREQUENCIES_HZ,
                "mode_shapes": paper_shapes,
                "mode_shapes_layout": MODE_SHAPES_LAYOUT,
                "note": "Table 2 as printed, rows reordered to dof_names (paper z7/z8 = our RL/RR)",
                "misprints": PAPER_MISPRINTS.iter().map(|(m, d, printed, likely, why)| json!({
                    "mode": m + 1, "dof": DOF_NAMES[*d], "printed": printed,
                    "likely": likely, "reason": why,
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
        .zip(&PAPER_FREQUENCIES_HZ);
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
            let star = if PAPER_MISPRINTS.iter().any(|m| m.0 == j && m.1 == i) {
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
    for (m, d, printed, likely, why) in PAPER_MISPRINTS {
        println!(
            "  * mode {} {}: printed {printed}, likely {likely} ({why})",
            m + 1,
            DOF_NAMES[d]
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
