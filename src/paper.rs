//! The published figures of Mondin et al. (CILAMCE 2024) that the CLI prints beside its own
//! results and the tests compare against, stated once (the paper is in docs/domain.md section 1).
//!
//! Table 2 is given as printed, in the paper's row order z1..z8; [`ROW_OF_DOF`] maps our
//! coordinates onto those rows (the paper's rear-wheel labels are mirrored), and the four
//! misprinted entries are listed in [`TABLE2_MISPRINTS`] by the paper's row.

use crate::model::NDOF;

/// Table 2's natural frequencies as printed (Hz), computed by the paper with lf = 1.50 m
/// ([`crate::model::VehicleParams::paper_table2`]), not Table 1's printed 1.55 m.
pub const TABLE2_FREQUENCIES_HZ: [f64; NDOF] = [
    1.2152, 1.9389, 2.7872, 5.2157, 12.0804, 12.0860, 13.1248, 13.1757,
];

/// Table 2's mode shapes as printed, `[mode][paper row z1..z8]` (unit-length columns).
pub const TABLE2_SHAPES: [[f64; NDOF]; NDOF] = [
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

/// For each of our DoFs (seat, body, pitch, roll, FR, FL, RR, RL), its Table 2 row: the paper's
/// z7 / z8 are our RL / RR.
pub const ROW_OF_DOF: [usize; NDOF] = [0, 1, 2, 3, 4, 5, 7, 6];

/// A misprinted Table 2 entry.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Misprint {
    /// Mode, 0-based.
    pub mode: usize,
    /// The paper's row (z1..z8 as 0..7).
    pub row: usize,
    /// The value printed.
    pub printed: f64,
    /// The likely value: signs included, every printed column is ours times ±1 once the paper's
    /// roll is read as positive right side up, so the corrections follow from our shapes.
    pub likely: f64,
    /// What went wrong in print.
    pub reason: &'static str,
}

impl Misprint {
    /// Our DoF index of the misprinted row.
    pub fn dof(&self) -> usize {
        ROW_OF_DOF
            .iter()
            .position(|&r| r == self.row)
            .expect("ROW_OF_DOF is a permutation")
    }
}

/// The four misprints of Table 2. Each breaks its column's unit length (4-decimal rounding keeps
/// it within 1e-3 of 1) and its correction restores it.
pub const TABLE2_MISPRINTS: [Misprint; 4] = [
    Misprint {
        mode: 0,
        row: 3,
        printed: -0.109,
        likely: -0.0109,
        reason: "lost digit",
    },
    Misprint {
        mode: 1,
        row: 1,
        printed: -0.565,
        likely: -0.0565,
        reason: "lost digit",
    },
    Misprint {
        mode: 3,
        row: 7,
        printed: -0.229,
        likely: -0.0229,
        reason: "lost digit",
    },
    Misprint {
        mode: 7,
        row: 5,
        printed: 0.7013,
        likely: 0.7103,
        reason: "transposed digits (0.7013 gives the column norm 0.9937)",
    },
];

/// The misprint at (`mode`, paper `row`), if any.
pub fn table2_misprint(mode: usize, row: usize) -> Option<&'static Misprint> {
    TABLE2_MISPRINTS
        .iter()
        .find(|m| m.mode == mode && m.row == row)
}

/// Table 2's entry for `mode` at our DoF `dof`, as printed.
pub fn table2_shape_at_dof(mode: usize, dof: usize) -> f64 {
    TABLE2_SHAPES[mode][ROW_OF_DOF[dof]]
}

/// Table 2's entry at (`mode`, paper `row`) with the misprints corrected.
pub fn table2_corrected(mode: usize, row: usize) -> f64 {
    table2_misprint(mode, row).map_or(TABLE2_SHAPES[mode][row], |m| m.likely)
}

/// The internal step of the paper's Figure 2 and exposure runs (s, section 3.2).
pub const STEP_S: f64 = 0.08825;

/// The speed of the paper's drive (m/s): class E road at 10 m/s (section 2.1).
pub const DRIVE_SPEED_M_S: f64 = 10.0;

/// The paper's exposure verdict (section 3.3): aren = 1.3 m/s² for four periods of about 1 h.
pub const AREN_M_S2: f64 = 1.3;

#[cfg(test)]
mod tests {
    use super::*;

    /// The misprints by our DoF: mode 1 roll, mode 2 body, mode 4 RR (the paper's z8), mode 8 FL.
    #[test]
    fn misprints_map_to_our_dofs() {
        let dofs = TABLE2_MISPRINTS.map(|m| (m.mode, m.dof()));
        assert_eq!(dofs, [(0, 3), (1, 1), (3, 6), (7, 5)]);
        for m in &TABLE2_MISPRINTS {
            assert_eq!(TABLE2_SHAPES[m.mode][m.row], m.printed);
            assert_eq!(table2_shape_at_dof(m.mode, m.dof()), m.printed);
            assert_eq!(table2_corrected(m.mode, m.row), m.likely);
        }
    }
}
