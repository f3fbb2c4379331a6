//! First-order (state-space) form of paper eq. 6, paper eq. 10.
//!
//! The road enters eq. 6 through both zr and zr'. To keep the input a pure displacement (so that a
//! piecewise-linear road is represented exactly, and no derivative of the input is needed) the
//! state is x = [q; q' − M⁻¹Cr zr]. Then
//!
//! x' = A x + B zr,   A = [0 I; −M⁻¹K −M⁻¹C],   B = [M⁻¹Cr; M⁻¹Kr − M⁻¹C M⁻¹Cr],
//!
//! and q = x₁, q' = x₂ + M⁻¹Cr zr.

use super::matrices::{Mat8, Mat8x4, Matrices, Vec4, Vec8, NDOF, NWHEEL};
use nalgebra::{SMatrix, SVector};

/// Number of states.
pub const NSTATE: usize = 2 * NDOF;
/// 16×16 state matrix.
pub type Mat16 = SMatrix<f64, NSTATE, NSTATE>;
/// 16×4 input matrix.
pub type Mat16x4 = SMatrix<f64, NSTATE, NWHEEL>;
/// State vector.
pub type Vec16 = SVector<f64, NSTATE>;

/// A and B of the state-space form, plus the pieces needed to recover q' and q''.
#[derive(Debug, Clone)]
pub struct StateSpaceModel {
    /// State matrix.
    pub a: Mat16,
    /// Input matrix (road displacement only).
    pub b: Mat16x4,
    /// M⁻¹ Cr: the velocity feed-through, q' = x₂ + M⁻¹Cr zr.
    pub minv_cr: Mat8x4,
    /// M⁻¹ (diagonal, stored as a vector).
    pub minv: Vec8,
}

impl StateSpaceModel {
    /// Builds A and B from the assembled matrices.
    pub fn new(mats: &Matrices) -> Self {
        let minv = mats.mass_diagonal().map(|m| 1.0 / m);
        let minv_m = Mat8::from_diagonal(&minv);
        let minv_k = minv_m * mats.k;
        let minv_c = minv_m * mats.c;
        let minv_cr = minv_m * mats.cr;
        let minv_kr = minv_m * mats.kr;

        let mut a = Mat16::zeros();
        a.fixed_view_mut::<NDOF, NDOF>(0, NDOF)
            .copy_from(&Mat8::identity());
        a.fixed_view_mut::<NDOF, NDOF>(NDOF, 0)
            .copy_from(&(-minv_k));
        a.fixed_view_mut::<NDOF, NDOF>(NDOF, NDOF)
            .copy_from(&(-minv_c));

        let mut b = Mat16x4::zeros();
        b.fixed_view_mut::<NDOF, NWHEEL>(0, 0).copy_from(&minv_cr);
        b.fixed_view_mut::<NDOF, NWHEEL>(NDOF, 0)
            .copy_from(&(minv_kr - minv_c * minv_cr));
        Self {
            a,
            b,
            minv_cr,
            minv,
        }
    }

    /// State for displacement q, velocity qd and road height zr.
    pub fn state_from(&self, q: &Vec8, qd: &Vec8, zr: &Vec4) -> Vec16 {
        let mut x = Vec16::zeros();
        x.fixed_rows_mut::<NDOF>(0).copy_from(q);
        x.fixed_rows_mut::<NDOF>(NDOF)
            .copy_from(&(qd - self.minv_cr * zr));
        x
    }
}

/// Acceleration from eq. 6: q'' = M⁻¹ (Kr zr + Cr zr' − C q' − K q).
pub fn acceleration(mats: &Matrices, q: &Vec8, qd: &Vec8, zr: &Vec4, zr_dot: &Vec4) -> Vec8 {
    let rhs = mats.kr * zr + mats.cr * zr_dot - mats.c * qd - mats.k * q;
    rhs.component_div(&mats.mass_diagonal())
}
