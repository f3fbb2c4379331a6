//! Newmark and central differences with the nonlinear elements (docs/domain.md section 6).
//!
//! The matrices hold the elements' linearisation; the rest of their force is the generalised force
//! r(q, q') of [`CarElements::remainder`], added to eq. 6's right-hand side:
//! M q'' + C q' + K q = Kr zr + Cr zr' + f + r(q, q').
//!
//! * **Newmark** (eq. 9, the configured β, γ): q_{n+1} = x solves the equilibrium at t_{n+1}
//!   with q''_{n+1} = a0 (x − q_n) − a2 q'_n − a3 q''_n and q'_{n+1} = a1 (x − q_n) − a4 q'_n −
//!   a5 q''_n (the constants of `newmark.rs`), by Newton's method on
//!   R(x) = M q'' + C q' + K x − Kr zr − Cr zr' − f − r(x, q'(x)) with the exact Jacobian
//!   K + a0 M + a1 C + ∂(−r)/∂q + a1 ∂(−r)/∂q'.
//! * **Central differences** (eq. 8): the stiffness part of r at q_n (explicit, as eq. 8 treats
//!   K) and its damping part at the central velocity (q_{n+1} − q_{n−1}) / 2h (as eq. 8 treats
//!   C): (M/h² + C/2h) x = F_n + f_n + r(q_n, (x − q_{n−1}) / 2h) − (K − 2M/h²) q_n −
//!   (M/h² − C/2h) q_{n−1}, solved by Newton's method with the Jacobian M/h² + C/2h +
//!   ∂(−r)/∂q' / 2h. The kinematics at t_{n+1} are those of `central_difference.rs` (backward
//!   difference velocity, q'' from eq. 6 with r).
//!
//! Newton stops when ‖δx‖∞ <= [`NEWTON_TOL`] (1 + ‖x‖∞) (m or rad: an absolute picometre on the
//! millimetre-to-decimetre motions of a car, relative for larger ones); after [`MAX_NEWTON`]
//! iterations the step fails and the solver keeps the failure ([`Nonlinear::failure`]) and takes
//! no further step: the simulator returns it as an error naming the time and the element.
//! The elements' laws are piecewise linear, so Newton ends exactly once the active pieces no
//! longer change (two or three iterations at a contact, one plus the check elsewhere). A stop
//! with contact damping makes the force jump at a closing contact, where Newmark's residual may
//! have no zero; the step then ends on the contact ([`Nonlinear::on_contact`]).

use super::{
    validate_step, Integrator, Kinematics, Load, RoadSample, SolverError, SolverKind, TireRows,
};
use crate::model::elements::CarElements;
use crate::model::matrices::{Mat8, Matrices, Vec8};
use crate::snapshot::{take, Snapshot, SnapshotError};

/// Newton's tolerance on ‖δx‖∞ (m or rad), relative to 1 + ‖x‖∞.
pub const NEWTON_TOL: f64 = 1e-12;
/// Newton iterations per step before the step fails.
pub const MAX_NEWTON: usize = 30;

/// The elements' names in [`CarElements`] order, for messages.
pub const ELEMENT_NAMES: [&str; 5] = [
    "seat",
    "front right suspension",
    "front left suspension",
    "rear right suspension",
    "rear left suspension",
];

/// A step whose Newton iterations did not converge.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Failure {
    /// Steps asked for after the failing one (taken as no-ops): the failure lies that many
    /// steps before the current grid point.
    pub later: u64,
    /// The element whose elongation moved most in the last iteration ([`ELEMENT_NAMES`]).
    pub element: usize,
    /// ‖δx‖∞ of the last iteration (m or rad).
    pub last_correction: f64,
}

/// The two methods and their constants.
#[derive(Clone, Copy, Debug)]
enum Method {
    /// Newmark's constants a0..a5 (`newmark.rs`).
    Newmark { beta: f64, gamma: f64, a: [f64; 6] },
    /// Central differences with q_{n−1}.
    Central { q_prev: Vec8 },
}

/// Newmark or central differences with the nonlinear elements (module docs).
#[derive(Clone, Debug)]
pub struct Nonlinear {
    mats: Matrices,
    minv: Vec8,
    elements: CarElements,
    h: f64,
    method: Method,
    kin: Kinematics,
    road: RoadSample,
    /// The generalised forces at the current time.
    force: Vec8,
    failure: Option<Failure>,
}

impl Nonlinear {
    /// The integrator `kind` for the linearised matrices `mats` and the `elements`, step `h`
    /// and Newmark's β, γ validated as the linear solvers do (the caller refuses the state
    /// space, treated as central differences here, and checks central differences' limit).
    pub fn new(
        kind: SolverKind,
        mats: &Matrices,
        elements: CarElements,
        h: f64,
    ) -> Result<Self, SolverError> {
        validate_step(h)?;
        let method = match kind {
            SolverKind::Newmark { beta, gamma } => {
                super::newmark::validate(beta, gamma)?;
                Method::Newmark {
                    beta,
                    gamma,
                    a: [
                        1.0 / (beta * h * h),
                        gamma / (beta * h),
                        1.0 / (beta * h),
                        0.5 / beta - 1.0,
                        gamma / beta - 1.0,
                        0.5 * h * (gamma / beta - 2.0),
                    ],
                }
            }
            _ => Method::Central {
                q_prev: Vec8::zeros(),
            },
        };
        Ok(Self {
            mats: mats.clone(),
            minv: mats.mass_diagonal().map(|m| 1.0 / m),
            elements,
            h,
            method,
            kin: Kinematics::default(),
            road: RoadSample::default(),
            force: Vec8::zeros(),
            failure: None,
        })
    }

    /// The configured method.
    pub fn kind(&self) -> SolverKind {
        match self.method {
            Method::Newmark { beta, gamma, .. } => SolverKind::Newmark { beta, gamma },
            Method::Central { .. } => SolverKind::CentralDifference,
        }
    }

    /// The step that failed since the last reset, if one did.
    pub fn failure(&self) -> Option<Failure> {
        self.failure
    }

    /// The elements integrated.
    pub fn elements(&self) -> &CarElements {
        &self.elements
    }

    /// Eq. 6's residual at the current time with the elements: M q'' + C q' + K q − Kr zr − Cr
    /// zr' − f − r(q, q') (N or N m); Newmark's steps end with it at round-off.
    pub fn residual(&self) -> Vec8 {
        let Kinematics { q, qd, qdd } = self.kin;
        self.mats.m * qdd + self.mats.c * qd + self.mats.k * q
            - self.external(&self.road, &self.force)
            - self.elements.remainder(&q, &qd).force
    }

    /// The static equilibrium K q = Kr zr + f + r(q, 0) on `road` with forces `f`, from the
    /// linear one `q`, by Newton's method with the Jacobian K + ∂(−r)/∂q; `q` unchanged if it
    /// does not converge (the first step then fails by name).
    pub fn static_equilibrium(&self, q: &Vec8, road: &RoadSample, f: &Vec8) -> Vec8 {
        let rhs = self.mats.kr * road.z + f;
        let mut x = *q;
        for _ in 0..MAX_NEWTON {
            let r = self.elements.remainder(&x, &Vec8::zeros());
            let res = self.mats.k * x - rhs - r.force;
            let Some(dx) = (self.mats.k + r.stiffness).lu().solve(&res) else {
                break;
            };
            x -= dx;
            if converged(&dx, &x) {
                return x;
            }
        }
        *q
    }

    /// Kr zr + Cr zr' + f.
    fn external(&self, road: &RoadSample, f: &Vec8) -> Vec8 {
        self.mats.kr * road.z + self.mats.cr * road.zdot + f
    }

    /// q'' from eq. 6 with the elements at (q, q').
    fn acceleration(&self, q: &Vec8, qd: &Vec8, road: &RoadSample, f: &Vec8) -> Vec8 {
        let rhs = self.external(road, f) - self.mats.c * qd - self.mats.k * q
            + self.elements.remainder(q, qd).force;
        rhs.component_mul(&self.minv)
    }

    /// The element whose elongation `dx` changes most (for a failure's message).
    fn most_moved(&self, dx: &Vec8) -> usize {
        let moved = |e: usize| self.elements.rows[e].dot(dx).abs();
        (0..ELEMENT_NAMES.len())
            .max_by(|&a, &b| moved(a).total_cmp(&moved(b)))
            .unwrap_or(0)
    }

    /// Newton's iterations from `x` on the residual and Jacobian `eval(x)` gives; the
    /// converged x, or the failure with the last iterate.
    fn newton(
        &self,
        mut x: Vec8,
        eval: impl Fn(&Vec8) -> (Vec8, Mat8),
    ) -> Result<Vec8, (Failure, Vec8)> {
        let mut dx = Vec8::zeros();
        for _ in 0..MAX_NEWTON {
            let (res, jac) = eval(&x);
            match jac.lu().solve(&res) {
                Some(d) if d.iter().all(|v| v.is_finite()) => dx = d,
                _ => break,
            }
            x -= dx;
            if converged(&dx, &x) {
                return Ok(x);
            }
        }
        let f = Failure {
            later: 0,
            element: self.most_moved(&dx),
            last_correction: dx.amax(),
        };
        Err((f, x))
    }

    /// Newmark's step when Newton alternates across a stop's contact whose damping makes the
    /// force jump there (by c |s'| when closing), so that the residual has no zero: the step
    /// ends on the contact, s = ∓g, with the stop's force λ the unknown of one more equation,
    /// R_out(x) ± λ d = 0 (R_out the residual with the stop open, evaluated 1e-15 m outside
    /// it), solved by Newton on (x, λ); accepted when 0 <= λ <= the jump, the force the
    /// contact can carry at that instant (the set-valued contact force of a discontinuous law,
    /// A. F. Filippov, Differential Equations with Discontinuous Righthand Sides, Kluwer 1988,
    /// section 2.4). `None` when the element has no stop or λ falls outside.
    pub(crate) fn on_contact(
        &self,
        e: usize,
        x: Vec8,
        eval: &impl Fn(&Vec8) -> (Vec8, Mat8),
        rate: &impl Fn(&Vec8) -> Vec8,
    ) -> Option<Vec8> {
        let d = self.elements.rows[e];
        let dd = d.dot(&d);
        let s = d.dot(&x);
        let [bump, rebound] = self.elements.laws[e].stops();
        // The stop nearer to s: bump (sign −1, s = −g) or rebound (+1, s = +g).
        let (sign, stop) = match (bump.is_active(), rebound.is_active()) {
            (true, true) if (s + bump.gap).abs() <= (s - rebound.gap).abs() => (-1.0, bump),
            (true, false) => (-1.0, bump),
            (_, true) => (1.0, rebound),
            (false, false) => return None,
        };
        if dd == 0.0 {
            return None;
        }
        let target = sign * stop.gap;
        let mut x = x + d * ((target - s) / dd);
        let mut lambda = 0.0;
        for _ in 0..MAX_NEWTON {
            let (r, j) = eval(&(x - d * (sign * 1e-15 / dd)));
            let mut a = nalgebra::SMatrix::<f64, 9, 9>::zeros();
            a.fixed_view_mut::<8, 8>(0, 0).copy_from(&j);
            let mut rhs = nalgebra::SVector::<f64, 9>::zeros();
            for i in 0..8 {
                a[(i, 8)] = sign * d[i];
                a[(8, i)] = d[i];
                rhs[i] = r[i] + sign * lambda * d[i];
            }
            rhs[8] = d.dot(&x) - target;
            let y = a.lu().solve(&rhs)?;
            let dx = Vec8::from_fn(|i, _| y[i]);
            x -= dx;
            lambda -= y[8];
            if converged(&dx, &x) {
                let jump = (sign * stop.c * d.dot(&rate(&x))).max(0.0);
                let slack = 1e-9 * (1.0 + jump);
                return (lambda >= -slack && lambda <= jump + slack).then_some(x);
            }
        }
        None
    }

    /// One Newmark step to the load at t_{n+1} (module docs).
    fn step_newmark(
        &self,
        a: [f64; 6],
        gamma: f64,
        road: &RoadSample,
        f: &Vec8,
    ) -> Result<Kinematics, Failure> {
        let Kinematics { q, qd, qdd } = self.kin;
        let m = &self.mats;
        let rhs = self.external(road, f);
        let base_a = -(qd * a[2]) - qdd * a[3];
        let base_v = -(qd * a[4]) - qdd * a[5];
        let linear_jac = m.k + m.m * a[0] + m.c * a[1];
        // Predictor: the Taylor step with the current acceleration.
        let x0 = q + qd * self.h + qdd * (0.5 * self.h * self.h);
        let rate = |x: &Vec8| (x - q) * a[1] + base_v;
        let eval = |x: &Vec8| {
            let qdd1 = (x - q) * a[0] + base_a;
            let qd1 = rate(x);
            let r = self.elements.remainder(x, &qd1);
            let res = m.m * qdd1 + m.c * qd1 + m.k * x - rhs - r.force;
            (res, linear_jac + r.stiffness + r.damping * a[1])
        };
        let x = match self.newton(x0, eval) {
            Ok(x) => x,
            Err((f, last)) => self.on_contact(f.element, last, &eval, &rate).ok_or(f)?,
        };
        let qdd1 = (x - q) * a[0] + base_a;
        let qd1 = qd + (qdd * (1.0 - gamma) + qdd1 * gamma) * self.h;
        Ok(Kinematics {
            q: x,
            qd: qd1,
            qdd: qdd1,
        })
    }

    /// One central-difference step (eq. 8 with the elements, module docs); also gives q_n.
    fn step_central(
        &self,
        q_prev: Vec8,
        road: &RoadSample,
        f: &Vec8,
    ) -> Result<Kinematics, Failure> {
        let (m, h, q) = (&self.mats, self.h, self.kin.q);
        let m_h2 = m.m / (h * h);
        let c_2h = m.c / (2.0 * h);
        let lhs = m_h2 + c_2h;
        // F_n + f_n − (K − 2M/h²) q_n − (M/h² − C/2h) q_{n−1}.
        let rhs = self.external(&self.road, &self.force)
            - (m.k - m_h2 * 2.0) * q
            - (m_h2 - c_2h) * q_prev;
        let x0 = q * 2.0 - q_prev;
        let x = self
            .newton(x0, |x| {
                let r = self.elements.remainder(&q, &((x - q_prev) / (2.0 * h)));
                (lhs * x - rhs - r.force, lhs + r.damping / (2.0 * h))
            })
            .map_err(|(f, _)| f)?;
        let qd1 = (x * 3.0 - q * 4.0 + q_prev) * (0.5 / h);
        Ok(Kinematics {
            q: x,
            qd: qd1,
            qdd: self.acceleration(&x, &qd1, road, f),
        })
    }
}

/// ‖δx‖∞ <= [`NEWTON_TOL`] (1 + ‖x‖∞).
fn converged(dx: &Vec8, x: &Vec8) -> bool {
    dx.amax() <= NEWTON_TOL * (1.0 + x.amax())
}

impl Integrator for Nonlinear {
    #[inline(never)]
    fn reset(&mut self, q: &Vec8, qd: &Vec8, load: &Load) {
        let f = load.force.copied().unwrap_or_else(Vec8::zeros);
        let qdd = self.acceleration(q, qd, load.road, &f);
        if let Method::Central { q_prev } = &mut self.method {
            // The Taylor start of `central_difference.rs`.
            *q_prev = q - qd * self.h + qdd * (0.5 * self.h * self.h);
        }
        self.kin = Kinematics {
            q: *q,
            qd: *qd,
            qdd,
        };
        self.road = *load.road;
        self.force = f;
        self.failure = None;
    }

    // Out of line: the linear solvers' inlined steps stay as they were (tests/loop_budget.rs).
    #[inline(never)]
    fn step(&mut self, load: &Load) {
        if let Some(f) = self.failure.as_mut() {
            f.later += 1;
            return;
        }
        let f = load.force.copied().unwrap_or_else(Vec8::zeros);
        let next = match self.method {
            Method::Newmark { a, gamma, .. } => self.step_newmark(a, gamma, load.road, &f),
            Method::Central { q_prev } => self.step_central(q_prev, load.road, &f),
        };
        match next {
            Ok(k) => {
                if let Method::Central { q_prev } = &mut self.method {
                    *q_prev = self.kin.q;
                }
                self.kin = k;
                self.road = *load.road;
                self.force = f;
            }
            Err(e) => self.failure = Some(e),
        }
    }

    fn kinematics(&self) -> &Kinematics {
        &self.kin
    }

    fn step_size(&self) -> f64 {
        self.h
    }
}

/// No modal form: the simulator computes the tire forces from the kinematics.
impl TireRows for Nonlinear {}

/// Snapshot: q, q', q'', the road, the forces, q_{n−1} (central differences; zeros for
/// Newmark) and the failure (1, its later steps, element and correction; or zeros).
impl Snapshot for Nonlinear {
    fn save(&self, out: &mut Vec<f64>) {
        super::save_kinematics_road(&self.kin, &self.road, out);
        out.extend_from_slice(self.force.as_slice());
        let q_prev = match self.method {
            Method::Central { q_prev } => q_prev,
            Method::Newmark { .. } => Vec8::zeros(),
        };
        out.extend_from_slice(q_prev.as_slice());
        let f = self.failure.map_or([0.0; 4], |f| {
            [1.0, f.later as f64, f.element as f64, f.last_correction]
        });
        out.extend_from_slice(&f);
    }

    fn load(&mut self, input: &mut &[f64]) -> Result<(), SnapshotError> {
        let (kin, road, tail) = super::load_solver_snapshot(input, |_, rest| {
            take(rest, 20, "nonlinear solver state").map(<[f64]>::to_vec)
        })?;
        let bad = |what: &str, v: f64| SnapshotError(format!("nonlinear solver {what} = {v}"));
        let whole = |v: f64| v >= 0.0 && v.fract() == 0.0 && v < 2f64.powi(53);
        let elements = ELEMENT_NAMES.len() as f64;
        let flag = whole(tail[16]) && tail[16] <= 1.0;
        if !(flag && whole(tail[17]) && whole(tail[18]) && tail[18] < elements) {
            return Err(bad("failure", tail[16]));
        }
        self.kin = kin;
        self.road = road;
        self.force = Vec8::from_column_slice(&tail[0..8]);
        if let Method::Central { q_prev } = &mut self.method {
            *q_prev = Vec8::from_column_slice(&tail[8..16]);
        }
        self.failure = (tail[16] == 1.0).then(|| Failure {
            later: tail[17] as u64,
            element: tail[18] as usize,
            last_correction: tail[19],
        });
        Ok(())
    }
}
