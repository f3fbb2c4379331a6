//! Equations of motion M q'' + C q' + K q = Kr zr + Cr zr' (paper eq. 6), assembled from the
//! parameters element by element rather than typed in.
//!
//! # Conventions (used everywhere in the crate)
//!
//! Frame ISO 8855: x forward, y to the left, z up, origin at the body's centre of gravity.
//! Generalised coordinates `q` (see [`Dof`]): seat z, body z, pitch θ, roll φ, wheel z FR, FL, RR, RL;
//! displacements from static equilibrium, metres and radians.
//! Pitch θ is a rotation about +y (positive = nose down); roll φ about +x (positive = left side up).
//! A body point at (x, y) therefore moves vertically by z_body − x θ + y φ (small angles).
//! Road inputs `zr` are ordered like the wheels: FR, FL, RR, RL.

use super::params::VehicleParams;
use nalgebra::{SMatrix, SVector};

/// Number of degrees of freedom.
pub const NDOF: usize = 8;
/// Number of road inputs (one per wheel).
pub const NWHEEL: usize = 4;

/// 8×8 matrix (M, C, K).
pub type Mat8 = SMatrix<f64, NDOF, NDOF>;
/// 8×4 input matrix (Kr, Cr).
pub type Mat8x4 = SMatrix<f64, NDOF, NWHEEL>;
/// Vector of the 8 generalised coordinates.
pub type Vec8 = SVector<f64, NDOF>;
/// Vector of the 4 road inputs.
pub type Vec4 = SVector<f64, NWHEEL>;

/// Index of each generalised coordinate in `q`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(usize)]
pub enum Dof {
    /// Seat vertical displacement z1.
    Seat = 0,
    /// Body vertical displacement at the CG z2.
    Body = 1,
    /// Body pitch θ (z3), positive nose down.
    Pitch = 2,
    /// Body roll φ (z4), positive left side up.
    Roll = 3,
    /// Front-right wheel z5.
    WheelFr = 4,
    /// Front-left wheel z6.
    WheelFl = 5,
    /// Rear-right wheel z7.
    WheelRr = 6,
    /// Rear-left wheel z8.
    WheelRl = 7,
}

/// Short names of the DoFs in `q` order, for tables and CSV headers.
pub const DOF_NAMES: [&str; NDOF] = [
    "seat", "body", "pitch", "roll", "wheel_fr", "wheel_fl", "wheel_rr", "wheel_rl",
];
/// Wheel names in road-input order.
pub const WHEEL_NAMES: [&str; NWHEEL] = ["fr", "fl", "rr", "rl"];

/// The matrices of paper eq. 6.
#[derive(Debug, Clone, PartialEq)]
pub struct Matrices {
    /// Mass matrix (diagonal).
    pub m: Mat8,
    /// Damping matrix.
    pub c: Mat8,
    /// Stiffness matrix.
    pub k: Mat8,
    /// Road-displacement input matrix (tire stiffness).
    pub kr: Mat8x4,
    /// Road-velocity input matrix (tire damping).
    pub cr: Mat8x4,
}

/// Unit row mapping `q` to the vertical displacement of the body point (x, y).
pub fn body_point(x: f64, y: f64) -> Vec8 {
    let mut e = Vec8::zeros();
    e[Dof::Body as usize] = 1.0;
    e[Dof::Pitch as usize] = -x;
    e[Dof::Roll as usize] = y;
    e
}

/// Body attachment point (x, y) of each wheel's suspension, FR, FL, RR, RL.
pub fn wheel_positions(p: &VehicleParams) -> [(f64, f64); NWHEEL] {
    [(p.lf, -p.br), (p.lf, p.bl), (-p.lr, -p.br), (-p.lr, p.bl)]
}

impl Matrices {
    /// Assembles M, C, K, Kr, Cr from the parameters.
    ///
    /// Each spring-damper with elongation e·q (minus the road for tires) adds k e eᵀ to K and
    /// c e eᵀ to C: the seat (seat minus its body mount point), four suspensions (body point
    /// minus wheel) and four tires (wheel minus road).
    pub fn assemble(p: &VehicleParams) -> Self {
        // Nonlinear elements enter through their linearisation (the solvers add the rest).
        let p = &p.linearized();
        let mut m = Mat8::zeros();
        m[(0, 0)] = p.seat_m;
        m[(1, 1)] = p.body_m;
        m[(2, 2)] = p.body_i_pitch;
        m[(3, 3)] = p.body_i_roll;
        for w in 0..NWHEEL {
            m[(4 + w, 4 + w)] = p.wheel_m;
        }

        let mut k = Mat8::zeros();
        let mut c = Mat8::zeros();
        let mut add = |e: &Vec8, stiffness: f64, damping: f64| {
            k += e * e.transpose() * stiffness;
            c += e * e.transpose() * damping;
        };

        // Seat: z1 − (body point under the seat).
        let seat = unit(Dof::Seat as usize) - body_point(p.seat_x, p.seat_y);
        add(&seat, p.seat_k, p.seat_c);

        let (ks, cs, kt, ct) = corner_constants(p);
        for (w, &(x, y)) in wheel_positions(p).iter().enumerate() {
            let susp = body_point(x, y) - unit(4 + w);
            add(&susp, ks[w], cs[w]);
            add(&unit(4 + w), kt[w], ct[w]);
        }

        let mut kr = Mat8x4::zeros();
        let mut cr = Mat8x4::zeros();
        for w in 0..NWHEEL {
            kr[(4 + w, w)] = kt[w];
            cr[(4 + w, w)] = ct[w];
        }
        Self { m, c, k, kr, cr }
    }

    /// Diagonal of M (the mass matrix is diagonal in these coordinates).
    pub fn mass_diagonal(&self) -> Vec8 {
        self.m.diagonal()
    }
}

/// Per-corner suspension stiffness, suspension damping, tire stiffness, tire damping (FR, FL, RR, RL).
pub fn corner_constants(p: &VehicleParams) -> ([f64; 4], [f64; 4], [f64; 4], [f64; 4]) {
    (
        [p.front_k_susp, p.front_k_susp, p.rear_k_susp, p.rear_k_susp],
        [p.front_c_susp, p.front_c_susp, p.rear_c_susp, p.rear_c_susp],
        [p.front_k_tire, p.front_k_tire, p.rear_k_tire, p.rear_k_tire],
        [p.front_c_tire, p.front_c_tire, p.rear_c_tire, p.rear_c_tire],
    )
}

fn unit(i: usize) -> Vec8 {
    let mut e = Vec8::zeros();
    e[i] = 1.0;
    e
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matrices_are_symmetric_and_static_equilibrium_follows_the_road() {
        let mats = Matrices::assemble(&VehicleParams::default());
        assert!((mats.k - mats.k.transpose()).abs().max() < 1e-9);
        assert!((mats.c - mats.c.transpose()).abs().max() < 1e-9);
        // A uniform road lift of 1 m lifts every vertical DoF by 1 m with no rotation.
        let q = mats.k.lu().solve(&(mats.kr * Vec4::repeat(1.0))).unwrap();
        for (i, name) in DOF_NAMES.iter().enumerate() {
            let want = if i == 2 || i == 3 { 0.0 } else { 1.0 };
            assert!((q[i] - want).abs() < 1e-9, "{name}: {}", q[i]);
        }
    }

    #[test]
    fn front_right_road_lift_pitches_nose_up_and_rolls_right_up() {
        let mats = Matrices::assemble(&VehicleParams::default());
        let q = mats
            .k
            .lu()
            .solve(&(mats.kr * Vec4::new(0.01, 0.0, 0.0, 0.0)))
            .unwrap();
        assert!(q[Dof::Pitch as usize] < 0.0, "nose up is negative pitch");
        assert!(
            q[Dof::Roll as usize] < 0.0,
            "right side up is negative roll"
        );
    }
}
