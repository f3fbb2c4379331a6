//! Paper Table 2 (natural frequencies and mode shapes) against our modal analysis.
//!
//! Findings pinned here (Mondin et al., CILAMCE 2024, Table 2; docs/domain.md section 1):
//! * Table 2 was computed with lf = 1.50 m, not Table 1's printed 1.55 m.
//! * The paper's rows z7, z8 are our RL, RR (our q order is FR, FL, RR, RL): the paper's rear wheel
//!   labels are mirrored. Shown by the row-mapping test below.
//! * Four printed entries are misprints, each named in `fullcar::paper::TABLE2_MISPRINTS` with its
//!   reason (the table, the row mapping and the misprints are stated once, in `fullcar::paper`).
//! * Signs: each printed column is ours times ±1, once the paper's roll is read as positive
//!   right side up (ours: left side up). So even the signs of the corrections are determined.

use fullcar::model::{damped_modes, Matrices, Modes, VehicleParams, NDOF};

use fullcar::paper::{
    table2_corrected as corrected, table2_misprint, ROW_OF_DOF as PAPER_ROW,
    TABLE2_FREQUENCIES_HZ as PAPER_F, TABLE2_MISPRINTS as MISPRINTS, TABLE2_SHAPES as PAPER_SHAPES,
};

fn column_norm(mode: usize, fix: bool) -> f64 {
    (0..NDOF)
        .map(|r| {
            if fix {
                corrected(mode, r)
            } else {
                PAPER_SHAPES[mode][r]
            }
        })
        .map(|v| v * v)
        .sum::<f64>()
        .sqrt()
}

#[test]
fn table2_frequencies_are_reproduced_with_lf_1_50() {
    let modes = Modes::compute(&Matrices::assemble(&VehicleParams::paper_table2()));
    for (j, (&f, &fp)) in modes
        .natural_frequencies_hz
        .iter()
        .zip(&PAPER_F)
        .enumerate()
    {
        // Table 2 prints 4 decimals (truncated): 1e-4 is the printing resolution, tighter than
        // the 1e-3 Hz asked of us.
        assert!((f - fp).abs() < 1e-4, "f{}: {f} vs Table 2 {fp}", j + 1);
    }
}

#[test]
fn table1_as_printed_gives_pitch_mode_1_971_hz() {
    // docs/domain.md section 1: lf = 1.55 m moves f2 to 1.971 Hz, 0.032 Hz off Table 2.
    let f = Modes::compute(&Matrices::assemble(&VehicleParams::default())).natural_frequencies_hz;
    assert!((f[1] - 1.971).abs() < 5e-4, "f2 = {}", f[1]);
    assert!((f[1] - PAPER_F[1]).abs() > 0.03);
    // Regression pin of the other lf = 1.55 m frequencies (computed by this assembly when the
    // erratum was found; listed in the task brief): the wheel hops and roll barely move.
    let pinned = [
        1.21250, 1.97087, 2.78726, 5.21581, 12.08044, 12.08602, 13.12726, 13.17570,
    ];
    for (j, (&fc, &fw)) in f.iter().zip(&pinned).enumerate() {
        assert!((fc - fw).abs() < 1e-5, "f{}: {fc} vs {fw}", j + 1);
    }
}

#[test]
fn table2_mode_shape_magnitudes_match_with_rows_z7_z8_swapped() {
    let modes = Modes::compute(&Matrices::assemble(&VehicleParams::paper_table2()));
    let mut worst = (0.0f64, 0, 0);
    for (mode, printed_column) in PAPER_SHAPES.iter().enumerate() {
        for (dof, &row) in PAPER_ROW.iter().enumerate() {
            let ours = modes.shapes[(dof, mode)].abs();
            let misprint = table2_misprint(mode, row);
            let paper = printed_column[row].abs();
            if misprint.is_none() && (ours - paper).abs() > worst.0 {
                worst = ((ours - paper).abs(), mode + 1, row + 1);
            }
            match misprint {
                // The printed value is off by well over the tolerance; the corrected one matches.
                Some(m) => {
                    let (printed, fixed, why) = (m.printed, m.likely, m.reason);
                    assert!(
                        (ours - printed.abs()).abs() > 5e-3,
                        "{why}: printed matches?"
                    );
                    assert!(
                        (ours - fixed.abs()).abs() < 2e-3,
                        "{why}: {ours} vs {fixed}"
                    );
                }
                None => assert!(
                    (ours - paper).abs() < 2e-3,
                    "mode {} dof {dof} (paper z{}): {ours} vs {paper}",
                    mode + 1,
                    row + 1
                ),
            }
        }
    }
    println!(
        "largest mode-shape magnitude deviation from Table 2: {:.2e} (mode {}, paper row z{})",
        worst.0, worst.1, worst.2
    );
}

#[test]
fn table2_signs_match_up_to_a_column_sign_with_roll_reversed() {
    // Stronger than magnitudes: paper column j = s_j · D · (ours, rows mapped), D = diag(1, 1, 1,
    // -1, 1, 1, 1, 1) (the paper's roll is positive right side up), misprints corrected.
    let modes = Modes::compute(&Matrices::assemble(&VehicleParams::paper_table2()));
    let convention = [1.0, 1.0, 1.0, -1.0, 1.0, 1.0, 1.0, 1.0];
    for mode in 0..NDOF {
        // Column sign from the largest entry.
        let col = modes.shapes.column(mode);
        let big = col.iamax();
        let s = (corrected(mode, PAPER_ROW[big]) / (convention[big] * col[big])).signum();
        for (dof, &row) in PAPER_ROW.iter().enumerate() {
            let ours = s * convention[dof] * col[dof];
            let paper = corrected(mode, row);
            assert!(
                (ours - paper).abs() < 2e-3,
                "mode {} dof {dof}: {ours} vs Table 2 {paper}",
                mode + 1
            );
        }
    }
}

#[test]
fn identity_row_mapping_does_not_match_table2() {
    // With z7 = RR, z8 = RL the rear-wheel rows miss by more than the 2e-3 tolerance in every
    // mode whose two rear entries differ (modes 1, 2, 3, 5, 6; mode 4 is left out because its z8 is
    // a misprint, modes 7 and 8 because their rear entries are equal in magnitude), which is why
    // PAPER_ROW swaps them.
    let modes = Modes::compute(&Matrices::assemble(&VehicleParams::paper_table2()));
    for mode in [0, 1, 2, 4, 5] {
        let miss = (6..8)
            .map(|dof| (modes.shapes[(dof, mode)].abs() - PAPER_SHAPES[mode][dof].abs()).abs())
            .fold(0.0, f64::max);
        assert!(
            miss > 2e-3,
            "mode {}: identity mapping misses by only {miss}",
            mode + 1
        );
    }
}

#[test]
fn misprint_corrections_restore_unit_length_columns() {
    // Table 2's columns are unit-length eigenvectors (MATLAB eig); 4-decimal rounding keeps the
    // norm within 1e-3 of 1. Each misprint breaks that and its correction restores it.
    for mode in 0..NDOF {
        let fixed = column_norm(mode, true);
        assert!(
            (fixed - 1.0).abs() < 1e-3,
            "mode {}: corrected norm {fixed}",
            mode + 1
        );
    }
    for m in &MISPRINTS {
        let (mode, why) = (m.mode, m.reason);
        let printed = column_norm(mode, false);
        assert!(
            (printed - 1.0).abs() > 5e-3,
            "{why}: printed norm {printed}"
        );
    }
    assert!((column_norm(7, false) - 0.9937).abs() < 5e-5);
}

#[test]
fn damped_modes_are_underdamped_and_near_the_undamped_ones() {
    let p = VehicleParams::paper_table2();
    let mats = Matrices::assemble(&p);
    let undamped = Modes::compute(&mats).natural_frequencies_hz;
    let damped = damped_modes(&mats);
    assert_eq!(
        damped.len(),
        NDOF,
        "every mode oscillates (no overdamped pair)"
    );
    for (j, d) in damped.iter().enumerate() {
        assert!(
            d.damping_ratio > 0.0 && d.damping_ratio < 1.0,
            "mode {}: {d:?}",
            j + 1
        );
        let fd = d.natural_frequency_hz * (1.0 - d.damping_ratio.powi(2)).sqrt();
        assert!((fd - d.damped_frequency_hz).abs() < 1e-9 * fd);
    }
    // Sprung modes are lightly damped (ζ < 0.25): their frequencies stay within 5 % of Table 2's.
    for j in 0..4 {
        assert!(damped[j].damping_ratio < 0.25, "mode {}", j + 1);
        let rel = (damped[j].natural_frequency_hz - undamped[j]).abs() / undamped[j];
        assert!(rel < 0.05, "mode {}: {rel}", j + 1);
    }
    // Wheel hops: close to a single corner's ζ = (cs + ct) / (2 sqrt((ks + kt) mw)), within 20 %
    // (the body adds some coupling). Rear pair first (12.08 Hz), then front (13.1 Hz).
    let corner =
        |ks: f64, cs: f64, kt: f64, ct: f64| (cs + ct) / (2.0 * ((ks + kt) * p.wheel_m).sqrt());
    let rear = corner(p.rear_k_susp, p.rear_c_susp, p.rear_k_tire, p.rear_c_tire);
    let front = corner(
        p.front_k_susp,
        p.front_c_susp,
        p.front_k_tire,
        p.front_c_tire,
    );
    for (j, want) in [(4, rear), (5, rear), (6, front), (7, front)] {
        let z = damped[j].damping_ratio;
        assert!(
            (z - want).abs() < 0.2 * want,
            "mode {}: ζ {z} vs corner {want}",
            j + 1
        );
    }
}
