//! Coupling variants: the seat and/or the four tires replaced by external models.
//!
//! # Design
//!
//! The matrices stay 8×8 so every solver is reused unchanged:
//!
//! * **External seat.** The seat spring-damper (k1, c1) is removed from K and C; the seat DoF keeps
//!   its mass m1 and a spring k1 and damper c1 *to ground*, so it is decoupled and, never excited,
//!   stays exactly at rest (its outputs are 0 and the comfort metrics are unavailable). The force
//!   the external seat exerts on the body enters at the mount point (ls, bs) through the generalised
//!   load e_s F with e_s = [`body_point`]`(ls, bs)` (the virtual work of F on the mount point).
//! * **External tires.** The four tire spring-dampers are removed from K and C; each wheel DoF
//!   takes the external tire force instead. Gravity is not in eq. 6 (q is measured from static
//!   equilibrium), so the force applied is the external (total) force minus the static wheel load
//!   of [`crate::model::static_tire_loads`]; a companion tire that reports F0 + k (zr − zw) + c (żr − żw) with F0
//!   that static load therefore reproduces the built-in tire exactly.
//!
//! Both enter the solver as generalised forces of its [`crate::solver::Load`] (solvers built by
//! [`crate::solver::Solver::with_forces`]), f = e_s F_seat + Σ_w u_w (F_w − F_static,w) with u_w the unit vector
//! of wheel w, each mapped over a step as the solver maps the road's Kr zr + Cr zr' terms; the
//! road keeps its own columns (zero with external tires, which take the road themselves). One
//! solver carries the whole car, so the seat's force and the tires' forces share no columns and
//! a further force element adds its own term to f.

use super::SimError;
use crate::model::matrices::{body_point, corner_constants, Mat8x4};
use crate::model::{Dof, Matrices, Vec4, Vec8, VehicleParams};

/// Whether a subsystem is the built-in one or comes from outside through a port.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Port {
    /// Part of the monolithic model (paper eq. 6).
    #[default]
    Builtin,
    /// Replaced by an external model; the simulator exposes the port kinematics and takes forces.
    External,
}

impl Port {
    /// FMU code: 0 built-in, 1 external.
    pub fn code(self) -> i64 {
        match self {
            Self::Builtin => 0,
            Self::External => 1,
        }
    }

    /// Inverse of [`Port::code`]; `name` is the variable named in the error.
    pub fn from_code(code: i64, name: &str) -> Result<Self, SimError> {
        match code {
            0 => Ok(Self::Builtin),
            1 => Ok(Self::External),
            _ => Err(SimError::Invalid(format!(
                "{name} = {code} is invalid: must be 0 (built-in) or 1 (external)"
            ))),
        }
    }
}

/// Which subsystems are external.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Coupling {
    /// The driver's seat with its occupant (DoF 1, k1, c1).
    pub seat: Port,
    /// The four tires (k6..k9, c6..c9).
    pub tires: Port,
}

impl Coupling {
    /// The monolithic model of the paper.
    pub fn is_builtin(&self) -> bool {
        self.seat == Port::Builtin && self.tires == Port::Builtin
    }
}

/// The matrices of the coupled variant: see the module docs.
pub(super) fn coupled_matrices(p: &VehicleParams, c: Coupling) -> Matrices {
    // The seat's k1, c1 removed are the linearised ones the matrices hold.
    let p = &p.linearized();
    let mut m = Matrices::assemble(p);
    let s = Dof::Seat as usize;
    let e_s = body_point(p.seat_x, p.seat_y);
    if c.seat == Port::External {
        // Remove k1 (e eᵀ) with e = unit(seat) − e_s, then tie the seat DoF to ground.
        let mut e = -e_s;
        e[s] = 1.0;
        let ee = e * e.transpose();
        m.k -= ee * p.seat_k;
        m.c -= ee * p.seat_c;
        m.k[(s, s)] = p.seat_k;
        m.c[(s, s)] = p.seat_c;
    }
    if c.tires == Port::External {
        let (_, _, kt, ct) = corner_constants(p);
        for w in 0..4 {
            let i = Dof::WheelFr as usize + w;
            m.k[(i, i)] -= kt[w];
            m.c[(i, i)] -= ct[w];
        }
        m.kr = Mat8x4::zeros();
        m.cr = Mat8x4::zeros();
    }
    m
}

/// Longest step, in units of the interval a force rate was estimated over, that the estimate
/// is used for ([`ForceInputs::limit_horizon`]); a host with a fixed or slowly varying
/// communication step is far inside it.
pub(super) const MAX_EXTRAPOLATION_RATIO: f64 = 4.0;

/// External forces set at a communication point, extrapolated linearly with their rates.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(super) struct ForceInputs {
    /// Seat force on the body at the mount point, positive up (N).
    pub seat: f64,
    /// Its time derivative (N/s).
    pub seat_rate: f64,
    /// Total tire forces on the wheels FR, FL, RR, RL, positive up (compression) (N).
    pub tires: Vec4,
    /// Their time derivatives (N/s).
    pub tires_rate: Vec4,
    /// Time at which they were set (s).
    pub t: f64,
    /// Seat force, tire forces and time at the communication point before (for
    /// [`ForceInputs::estimate_rates`]); `None` until two have been seen.
    pub prev: Option<(f64, Vec4, f64)>,
    /// Which rates (seat, FR, FL, RR, RL) were estimated rather than given.
    pub estimated: [bool; 5],
}

impl ForceInputs {
    /// The seat force at time `t`, extrapolated from the one set.
    pub fn seat_force(&self, t: f64) -> f64 {
        self.seat + self.seat_rate * (t - self.t)
    }

    /// The dynamic part F − F_static of the external tire forces at time `t`, and its rate: the
    /// total force F extrapolated from the one set. A total force set at or above zero (the
    /// partner in contact, or airborne at 0) is not extrapolated below zero: a tire cannot start
    /// to pull within a step, and a slope estimated before the partner lost contact would pull
    /// the wheel down while the partner applies nothing. The extrapolation stops at 0 there
    /// (rate 0) until the next communication point; a negative force the partner sets itself (a
    /// linear tire) is used as given.
    #[inline]
    pub fn tire_forces(&self, t: f64, f_static: &Vec4) -> (Vec4, Vec4) {
        let dt = t - self.t;
        let mut total = self.tires + self.tires_rate * dt;
        let mut rate = self.tires_rate;
        for w in 0..4 {
            if total[w] < 0.0 && self.tires[w] >= 0.0 {
                total[w] = 0.0;
                rate[w] = 0.0;
            }
        }
        (total - f_static, rate)
    }

    /// The forces set at time `t` (with the host's rates), keeping the values of the previous
    /// communication point when `t` is a new one (setting again at the same time is idempotent).
    pub fn update(&mut self, t: f64, seat: (f64, f64), tires: (Vec4, Vec4)) {
        if t > self.t {
            self.prev = Some((self.seat, self.tires, self.t));
        }
        self.seat = seat.0;
        self.seat_rate = seat.1;
        self.tires = tires.0;
        self.tires_rate = tires.1;
        self.t = t;
        self.estimated = [false; 5];
    }

    /// Rates the host did not give (zero), estimated from the last two communication points:
    /// F' ≈ (F_n − F_{n−1}) / (t_n − t_{n−1}), a first-order hold that continues the last
    /// exchange's slope (the coupling error of a held force is O(H), of this one O(H²)). An
    /// estimate that is not finite (communication points too close) leaves the force held.
    pub fn estimate_rates(&mut self) {
        let Some((seat, tires, t)) = self.prev else {
            return;
        };
        let dt = self.t - t;
        if dt <= 0.0 {
            return;
        }
        let estimate = |rate: &mut f64, now: f64, before: f64| {
            let r = (now - before) / dt;
            let use_it = *rate == 0.0 && r.is_finite();
            if use_it {
                *rate = r;
            }
            use_it
        };
        self.estimated[0] = estimate(&mut self.seat_rate, self.seat, seat);
        for w in 0..4 {
            self.estimated[w + 1] = estimate(&mut self.tires_rate[w], self.tires[w], tires[w]);
        }
    }

    /// A communication point `t` at which the host set no force: estimated rates stop (the
    /// forces are held at the values set, as an unset input is), rates the host gave go on.
    pub fn hold_unset(&mut self, t: f64) {
        if t <= self.t {
            return;
        }
        let dt = t - self.t;
        let step = |estimated: bool, value: &mut f64, rate: &mut f64| {
            if estimated {
                *rate = 0.0;
            } else {
                *value += *rate * dt;
            }
        };
        step(self.estimated[0], &mut self.seat, &mut self.seat_rate);
        for w in 0..4 {
            step(
                self.estimated[w + 1],
                &mut self.tires[w],
                &mut self.tires_rate[w],
            );
        }
        self.t = t;
        self.estimated = [false; 5];
        self.prev = Some((self.seat, self.tires, t));
    }

    /// Estimated rates are dropped (the forces held) for a step longer than
    /// [`MAX_EXTRAPOLATION_RATIO`] times the interval they were estimated over: a slope taken
    /// over a much shorter interval says little about a longer one, and a tiny interval (two
    /// communication points almost together) would give an enormous slope.
    pub fn limit_horizon(&mut self, horizon: f64) {
        let Some((_, _, t_prev)) = self.prev else {
            return;
        };
        if horizon <= MAX_EXTRAPOLATION_RATIO * (self.t - t_prev) {
            return;
        }
        self.forget_history_rates();
    }

    fn forget_history_rates(&mut self) {
        if self.estimated[0] {
            self.seat_rate = 0.0;
        }
        for w in 0..4 {
            if self.estimated[w + 1] {
                self.tires_rate[w] = 0.0;
            }
        }
        self.estimated = [false; 5];
    }

    /// Back to the forces as set, with the rates the host gave (a restart forgets the history).
    pub fn forget_history(&mut self) {
        self.prev = None;
        self.forget_history_rates();
    }

    /// Flat values for snapshots (23).
    pub fn to_vec(self) -> Vec<f64> {
        let mut v = vec![self.seat, self.seat_rate];
        v.extend(self.tires.iter());
        v.extend(self.tires_rate.iter());
        v.push(self.t);
        let (seat, tires, t) = self.prev.unwrap_or_default();
        v.push(f64::from(u8::from(self.prev.is_some())));
        v.push(seat);
        v.extend(tires.iter());
        v.push(t);
        v.extend(self.estimated.map(|e| f64::from(u8::from(e))));
        v
    }

    /// Inverse of [`Self::to_vec`].
    pub fn from_slice(v: &[f64]) -> Self {
        Self {
            seat: v[0],
            seat_rate: v[1],
            tires: Vec4::from_column_slice(&v[2..6]),
            tires_rate: Vec4::from_column_slice(&v[6..10]),
            t: v[10],
            prev: (v[11] != 0.0).then(|| (v[12], Vec4::from_column_slice(&v[13..17]), v[17])),
            estimated: std::array::from_fn(|k| v[18 + k] != 0.0),
        }
    }
}

/// Mount-point row e_s: z_mount = e_s · q.
pub(super) fn mount_row(p: &VehicleParams) -> Vec8 {
    body_point(p.seat_x, p.seat_y)
}

/// State of a coupled run besides the solver (which lives in the simulator).
#[derive(Clone)]
pub(super) struct Coupled {
    pub coupling: Coupling,
    /// Mount-point row e_s: the seat force's generalised force per newton.
    pub mount: Vec8,
    /// Static tire loads subtracted from external tire forces.
    pub f_static: Vec4,
    /// The forces set at the last communication point.
    pub forces: ForceInputs,
    /// Whether rates the host does not give are estimated ([`ForceInputs::estimate_rates`]).
    pub extrapolate: bool,
}

impl Coupled {
    /// The generalised forces of the external ports at time `t`: e_s F_seat on the body and
    /// F_w − F_static,w on wheel w.
    pub fn generalised_forces(&self, t: f64) -> Vec8 {
        let mut f = Vec8::zeros();
        if self.coupling.tires == Port::External {
            let (tires, _) = self.forces.tire_forces(t, &self.f_static);
            for w in 0..4 {
                f[Dof::WheelFr as usize + w] = tires[w];
            }
        }
        if self.coupling.seat == Port::External {
            f += self.mount * self.forces.seat_force(t);
        }
        f
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An extrapolated total force stops at zero instead of pulling: set 100 N after 300 N (rate
    /// −200 N per step), it reaches 0 after half a step and stays there; a force set below zero
    /// is extrapolated as given.
    #[test]
    fn extrapolated_tire_force_never_crosses_zero_into_a_pull() {
        let f0 = Vec4::new(1000.0, 1000.0, 1000.0, 1000.0);
        let mut f = ForceInputs::default();
        f.update(0.0, (0.0, 0.0), (Vec4::repeat(300.0), Vec4::zeros()));
        f.update(
            1.0,
            (0.0, 0.0),
            (Vec4::new(100.0, 100.0, -50.0, 0.0), Vec4::zeros()),
        );
        f.estimate_rates();
        let total = |t: f64| f.tire_forces(t, &f0).0 + f0;
        assert!((total(1.25)[0] - 50.0).abs() < 1e-9);
        assert_eq!(total(1.75)[0], 0.0);
        assert_eq!(f.tire_forces(1.75, &f0).1[0], 0.0);
        // Set at −50 N with rate −350 N/s: a pulling linear tire, extrapolated as given.
        assert!((total(1.5)[2] - (-50.0 - 175.0)).abs() < 1e-9);
        // Airborne at 0 N with a falling slope: held at 0.
        assert_eq!(total(1.5)[3], 0.0);
    }

    #[test]
    fn external_seat_decouples_the_seat_dof() {
        let p = VehicleParams::default();
        let c = Coupling {
            seat: Port::External,
            tires: Port::Builtin,
        };
        let m = coupled_matrices(&p, c);
        for j in 1..8 {
            assert!(m.k[(0, j)].abs() < 1e-9 && m.k[(j, 0)].abs() < 1e-9);
            assert!(m.c[(0, j)].abs() < 1e-9 && m.c[(j, 0)].abs() < 1e-9);
        }
        // Adding the seat element back (force k1 (z1 − e_s q)) restores the monolithic K.
        let full = Matrices::assemble(&p);
        let mut e = -mount_row(&p);
        e[0] = 1.0;
        let mut k = m.k + e * e.transpose() * p.seat_k;
        k[(0, 0)] -= p.seat_k;
        assert!((k - full.k).abs().max() < 1e-6);
    }
}
