//! Central differences (paper eqs. 7-8).
//!
//! Eq. 8, (M/h² + C/2h) q_{n+1} = F_n − (K − 2M/h²) q_n − (M/h² − C/2h) q_{n−1} with
//! F_n = Kr zr_n + Cr zr'_n, is stored as q_{n+1} = P1 q_n + P2 q_{n−1} + Pz zr_n + Pzd zr'_n, the
//! inverse folded in once. The recursion starts from the initial conditions through the Taylor
//! value q_{−1} = q0 − h q'0 + h²/2 q''0 (q''0 from eq. 6), which makes the first step consistent
//! with eq. 7 at t0.
//!
//! # Velocity and acceleration at the current time
//!
//! Eq. 7's central velocity (q_{n+1} − q_{n−1})/2h belongs to t_n, one step behind the displacement
//! just computed. Reporting it as the velocity at t_{n+1} would be only first-order consistent (a
//! lag of h), so [`Integrator::kinematics`] instead gives the second-order backward difference
//! q'_{n+1} = (3 q_{n+1} − 4 q_n + q_{n−1}) / 2h, which is at t_{n+1} with O(h²) error like the
//! method itself, and q''_{n+1} from eq. 6 with that velocity and the road at t_{n+1}. (At t0 the
//! kinematics are the initial conditions.) The recursion itself uses displacements only, so this
//! choice does not affect the trajectory q.

use super::kernel::{stack, Map};
use super::stability::cfd_max_step;
use super::{
    load_kinematics_road, save_kinematics_road, validate_step, Integrator, Kinematics, RoadSample,
    SolverError,
};
use crate::model::matrices::{Mat8, Mat8x4, Matrices, Vec8, NDOF, NWHEEL};
use crate::model::state_space::acceleration;
use crate::snapshot::{take, Snapshot, SnapshotError};
use nalgebra::SMatrix;

/// Central-difference integrator of eq. 8.
#[derive(Clone, Debug)]
pub struct CentralDifference {
    mats: Matrices,
    h: f64,
    /// [P1 P2 Pz Pzd], applied to [q_n; q_{n−1}; zr_n; zr'_n].
    advance: Map<NDOF, 24>,
    /// [−M⁻¹K −M⁻¹C M⁻¹Kr M⁻¹Cr] (eq. 6), applied to [q; q'; zr; zr'].
    accel: Map<NDOF, 24>,
    /// q_{n−1}.
    q_prev: Vec8,
    kin: Kinematics,
    road: RoadSample,
}

impl CentralDifference {
    /// Precomputes eq. 8's maps; refuses a step above the stability limit [`cfd_max_step`].
    pub fn new(mats: &Matrices, h: f64) -> Result<Self, SolverError> {
        validate_step(h)?;
        let limit = cfd_max_step(mats);
        if h > limit {
            let undamped = 2.0 / crate::model::Modes::compute(mats).omega_max();
            return Err(SolverError::new(format!(
                "solver.step = {h} s exceeds the central difference stability limit {limit:.6} s \
                 for this vehicle (spectral radius of the eq. 8 recursion with damping; undamped \
                 2/omega_max = {undamped:.6} s); allowed: 0 < solver.step <= {limit:.6} s"
            )));
        }
        let m_h2 = mats.m / (h * h);
        let c_2h = mats.c / (2.0 * h);
        let lhs_inv = (m_h2 + c_2h).try_inverse().ok_or_else(|| {
            SolverError::new(format!(
                "solver.step = {h} s makes M/h^2 + C/2h singular (eq. 8)"
            ))
        })?;
        let minv = Mat8::from_diagonal(&mats.mass_diagonal().map(|m| 1.0 / m));
        Ok(Self {
            mats: mats.clone(),
            h,
            advance: Map::from_matrix(&blocks(
                &(lhs_inv * (m_h2 * 2.0 - mats.k)),
                &(-(lhs_inv * (m_h2 - c_2h))),
                &(lhs_inv * mats.kr),
                &(lhs_inv * mats.cr),
            )),
            accel: Map::from_matrix(&blocks(
                &(-(minv * mats.k)),
                &(-(minv * mats.c)),
                &(minv * mats.kr),
                &(minv * mats.cr),
            )),
            q_prev: Vec8::zeros(),
            kin: Kinematics::default(),
            road: RoadSample::default(),
        })
    }
}

/// [a b c d] for two 8×8 and two 8×4 blocks.
fn blocks(a: &Mat8, b: &Mat8, c: &Mat8x4, d: &Mat8x4) -> SMatrix<f64, NDOF, 24> {
    let mut m = SMatrix::<f64, NDOF, 24>::zeros();
    m.fixed_view_mut::<NDOF, NDOF>(0, 0).copy_from(a);
    m.fixed_view_mut::<NDOF, NDOF>(0, NDOF).copy_from(b);
    m.fixed_view_mut::<NDOF, NWHEEL>(0, 2 * NDOF).copy_from(c);
    m.fixed_view_mut::<NDOF, NWHEEL>(0, 2 * NDOF + NWHEEL)
        .copy_from(d);
    m
}

impl Integrator for CentralDifference {
    fn reset(&mut self, q: &Vec8, qd: &Vec8, road: &RoadSample) {
        let qdd = acceleration(&self.mats, q, qd, &road.z, &road.zdot);
        let h = self.h;
        self.q_prev = q - qd * h + qdd * (0.5 * h * h);
        self.kin = Kinematics {
            q: *q,
            qd: *qd,
            qdd,
        };
        self.road = *road;
    }

    #[inline]
    fn step(&mut self, road_next: &RoadSample) {
        let q = self.kin.q;
        let u: [f64; 24] = stack(&[
            q.as_slice(),
            self.q_prev.as_slice(),
            self.road.z.as_slice(),
            self.road.zdot.as_slice(),
        ]);
        let q1 = Vec8::from(self.advance.apply(&u));
        let qd1 = (q1 * 3.0 - q * 4.0 + self.q_prev) * (0.5 / self.h);
        let v: [f64; 24] = stack(&[
            q1.as_slice(),
            qd1.as_slice(),
            road_next.z.as_slice(),
            road_next.zdot.as_slice(),
        ]);
        let qdd1 = Vec8::from(self.accel.apply(&v));
        self.q_prev = q;
        self.kin = Kinematics {
            q: q1,
            qd: qd1,
            qdd: qdd1,
        };
        self.road = *road_next;
    }

    fn kinematics(&self) -> &Kinematics {
        &self.kin
    }

    fn step_size(&self) -> f64 {
        self.h
    }
}

/// Snapshot: q, q', q'', the stored road, then q_{n−1} (40 values).
impl Snapshot for CentralDifference {
    fn save(&self, out: &mut Vec<f64>) {
        save_kinematics_road(&self.kin, &self.road, out);
        out.extend_from_slice(self.q_prev.as_slice());
    }

    fn load(&mut self, input: &mut &[f64]) -> Result<(), SnapshotError> {
        let mut rest = *input;
        let (kin, road) = load_kinematics_road(&mut rest)?;
        let q_prev = Vec8::from_column_slice(take(&mut rest, 8, "central difference q_prev")?);
        self.kin = kin;
        self.road = road;
        self.q_prev = q_prev;
        *input = rest;
        Ok(())
    }
}
