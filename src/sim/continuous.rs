//! The model in continuous time, for a host that integrates it with its own solver (FMI Model
//! Exchange): the right-hand side ẋ = f(t, x, u), its exact Jacobian, the outputs and the
//! nominal state magnitudes. No FMI types.
//!
//! # States ([`N_STATES`])
//!
//! - 0..16: the vehicle in the state-space form of paper eq. 10 (`model::state_space`),
//!   x = [q; q' − M⁻¹Cr zr], ẋ = A x + B zr. The road enters through its height alone, so the
//!   tire damping needs no road rate in the states: any road the host gives is integrated
//!   exactly as given.
//! - 16: the front axle's travelled distance s, ṡ = speed. The built-in road is evaluated at s
//!   (front wheels) and s − wheelbase (rear wheels), where it is a smooth function of the state
//!   (a Catmull-Rom cubic between the profile's grid points) with slope dz/ds.
//! - 17..25: the ISO 2631-1 Wk filter of the seat acceleration as analogue state space
//!   ([`crate::comfort::analog`]), so the weighted acceleration a_w is exact at every instant.
//! - 25, 26: E = ∫ a_w² dt and D = ∫ a_w⁴ dt, so aw = √(E / T) (ISO 2631-1 eq. 1) and
//!   VDV = D^¼ (eq. 5) are as exact as the host's integration.
//!
//! # What is sampled at completed integrator steps
//!
//! MTVV (the largest 1 s running r.m.s., ISO 2631-1 eq. 3), the peak |a_w| of the crest factor and
//! the tire lift-off statistics are maxima, minima and crossings over time, which no state of an
//! ODE can carry. They are evaluated at each completed step ([`ContinuousCar::completed_step`]):
//! the running r.m.s. there is √((E(t) − E(t − 1 s)) / 1 s) with E(t − 1 s) from a cubic Hermite
//! interpolation of the recorded (t, E, a_w²) (exact to O(Δt⁴) in the step Δt), so MTVV is the
//! maximum of the exact running r.m.s. over the completed-step times; the peak |a_w| and the
//! lift-off count and time are those of the completed-step samples.
//!
//! # Road rate
//!
//! The states never need zr'. The outputs that do (tire forces, wheel and road velocities,
//! wheel accelerations) take it from the built-in road (slope × speed) or, for road inputs, from
//! the rates the host gives with them ([`ContinuousCar::set_road_inputs`]; 0 if it gives none).

use super::outputs::Outputs;
use super::{LiftOff, RoadSource, SimConfig, SimError};
use crate::comfort::analog::AnalogWeighting;
use crate::comfort::exposure::{self, Period};
use crate::comfort::{Weighting, RUNNING_RMS_TAU_S};
use crate::model::matrices::{corner_constants, Vec4, Vec8, NDOF};
use crate::model::state_space::{Vec16, NSTATE};
use crate::model::{Dof, Matrices, StateSpaceModel, VehicleParams};
use crate::road::{Road, Terrain};
use crate::solver::RoadSample;
use std::collections::VecDeque;

/// First state of the vehicle (x of paper eq. 10, 16 states).
pub const VEHICLE: usize = 0;
/// The travelled distance of the front axle (m).
pub const DISTANCE: usize = NSTATE;
/// First state of the Wk filter.
pub const FILTER: usize = DISTANCE + 1;
/// Number of Wk filter states (four second-order sections).
pub const FILTER_ORDER: usize = 8;
/// E = ∫ a_w² dt (m²/s³).
pub const ENERGY: usize = FILTER + FILTER_ORDER;
/// D = ∫ a_w⁴ dt (m⁴/s⁷).
pub const DOSE: usize = ENERGY + 1;
/// Number of continuous states.
pub const N_STATES: usize = DOSE + 1;

/// Index of the seat's acceleration row in ẋ (the second half of x holds q' − M⁻¹Cr zr).
const SEAT_ACC: usize = NDOF + Dof::Seat as usize;

/// The vehicle, its road and its comfort meter as an ODE; see the [module docs](self).
#[derive(Clone)]
pub struct ContinuousCar {
    vehicle: VehicleParams,
    ss: StateSpaceModel,
    mats: Matrices,
    road: Option<Terrain>,
    wk: AnalogWeighting,
    exposure_duration: f64,
    speed: f64,
    ext_z: Vec4,
    ext_zdot: Vec4,
    t0: f64,
    /// (t, E, a_w²) at the completed steps of the last second and one before.
    history: VecDeque<[f64; 3]>,
    max_window_energy: f64,
    peak: f64,
    lift_off: LiftOff,
    last_completed: f64,
    /// Static tire loads (N), for the total tire force of the lift-off check.
    f_static: [f64; 4],
}

impl ContinuousCar {
    /// The model of `cfg` (its solver and step are the host's business here and are ignored).
    pub fn new(cfg: &SimConfig) -> Result<Self, SimError> {
        cfg.vehicle
            .validate()
            .map_err(|e| SimError(e.to_string()))?;
        let mats = Matrices::assemble(&cfg.vehicle);
        let road = match &cfg.road {
            RoadSource::External => None,
            RoadSource::Builtin(spec) => Some(Terrain::Synthetic(
                Road::new(spec.clone()).map_err(|e| SimError(e.to_string()))?,
            )),
            RoadSource::Measured(m) => Some(Terrain::Measured(m.clone())),
        };
        Ok(Self {
            vehicle: cfg.vehicle,
            ss: StateSpaceModel::new(&mats),
            mats,
            road,
            wk: AnalogWeighting::new(Weighting::Wk),
            exposure_duration: cfg.exposure_duration,
            speed: 10.0,
            ext_z: Vec4::zeros(),
            ext_zdot: Vec4::zeros(),
            t0: 0.0,
            history: VecDeque::new(),
            max_window_energy: 0.0,
            peak: 0.0,
            lift_off: LiftOff::default(),
            last_completed: 0.0,
            f_static: super::static_tire_loads(&cfg.vehicle),
        })
    }

    /// Whether the built-in road drives the wheels (else the road inputs).
    pub fn builtin_road(&self) -> bool {
        self.road.is_some()
    }

    /// Sets the speed (m/s); see [`super::Simulator::set_speed`] for the range.
    pub fn set_speed(&mut self, v: f64) -> Result<(), SimError> {
        if !(v.is_finite() && v.abs() <= super::MAX_SPEED) {
            return Err(SimError(format!(
                "speed = {v} is invalid: must be finite and in [-{m}, {m}] m/s",
                m = super::MAX_SPEED
            )));
        }
        self.speed = v;
        Ok(())
    }

    /// Sets the road heights (m) under FR, FL, RR, RL and their rates (m/s; used only by the
    /// outputs that depend on the road rate: tire forces, wheel accelerations, road rates).
    pub fn set_road_inputs(&mut self, z: [f64; 4], zdot: [f64; 4]) -> Result<(), SimError> {
        if let Some(bad) = z.iter().chain(&zdot).find(|x| !x.is_finite()) {
            return Err(SimError(format!(
                "road input {bad} is invalid: heights and rates must be finite"
            )));
        }
        self.ext_z = Vec4::from(z);
        self.ext_zdot = Vec4::from(zdot);
        Ok(())
    }

    /// The start state at time `t0`: distance 0, static equilibrium K q = Kr zr on the road there
    /// with q' = 0 (as the Co-Simulation solvers start), filter and integrals at zero. Clears
    /// the completed-step records.
    pub fn start(&mut self, t0: f64) -> [f64; N_STATES] {
        self.t0 = t0;
        self.history.clear();
        self.max_window_energy = 0.0;
        self.peak = 0.0;
        self.lift_off = LiftOff::default();
        self.last_completed = t0;
        let mut x = [0.0; N_STATES];
        let road = self.road_at(&x);
        let q = self
            .mats
            .k
            .lu()
            .solve(&(self.mats.kr * road.z))
            .unwrap_or_else(Vec8::zeros);
        let xv = self.ss.state_from(&q, &Vec8::zeros(), &road.z);
        x[VEHICLE..VEHICLE + NSTATE].copy_from_slice(xv.as_slice());
        self.history.push_back([t0, 0.0, 0.0]);
        let f = self.total_tire_forces(&x);
        self.lift_off.record(f, t0, 0.0);
        x
    }

    /// Road heights and rates under the wheels in state `x`.
    pub fn road_at(&mut self, x: &[f64]) -> RoadSample {
        let wb = self.vehicle.wheelbase();
        match self.road.as_mut() {
            Some(r) => {
                let (z, zdot) = r.wheels(x[DISTANCE], wb, self.speed);
                RoadSample {
                    z: Vec4::from(z),
                    zdot: Vec4::from(zdot),
                }
            }
            None => RoadSample {
                z: self.ext_z,
                zdot: self.ext_zdot,
            },
        }
    }

    /// Road slopes dz/ds under the wheels at distance `s` (0 for road inputs).
    fn road_slopes(&mut self, s: f64) -> Vec4 {
        let wb = self.vehicle.wheelbase();
        match self.road.as_mut() {
            Some(r) => Vec4::from(r.wheels(s, wb, 1.0).1),
            None => Vec4::zeros(),
        }
    }

    fn vehicle_state(x: &[f64]) -> Vec16 {
        Vec16::from_column_slice(&x[VEHICLE..VEHICLE + NSTATE])
    }

    /// ẋ of the vehicle block and the seat acceleration.
    fn vehicle_rate(&self, xv: &Vec16, zr: &Vec4) -> Vec16 {
        self.ss.a * xv + self.ss.b * zr
    }

    /// ẋ = f(x) with the inputs set, into `dx`.
    pub fn derivatives(&mut self, x: &[f64], dx: &mut [f64]) {
        let road = self.road_at(x);
        let xv = Self::vehicle_state(x);
        let dxv = self.vehicle_rate(&xv, &road.z);
        dx[VEHICLE..VEHICLE + NSTATE].copy_from_slice(dxv.as_slice());
        dx[DISTANCE] = self.speed;
        let a = dxv[SEAT_ACC];
        let z = &x[FILTER..FILTER + FILTER_ORDER];
        self.wk
            .derivative(z, a, &mut dx[FILTER..FILTER + FILTER_ORDER]);
        let aw = self.wk.output(z, a);
        let aw2 = aw * aw;
        dx[ENERGY] = aw2;
        dx[DOSE] = aw2 * aw2;
    }

    /// The Jacobian-vector product J v of [`Self::derivatives`] at `x`: `v` a direction in the
    /// states, `dv_speed` in the speed input, `dv_road` in the road inputs (heights). Exact: the
    /// vehicle and filter blocks are linear (A, B of eq. 10; the Wk state space), the road enters
    /// through its slope, and E, D through 2 a_w and 4 a_w³.
    pub fn directional(
        &mut self,
        x: &[f64],
        v: &[f64],
        dv_speed: f64,
        dv_road: &Vec4,
        out: &mut [f64],
    ) {
        let road = self.road_at(x);
        let dzr = if self.road.is_some() {
            self.road_slopes(x[DISTANCE]) * v[DISTANCE]
        } else {
            *dv_road
        };
        let xv = Self::vehicle_state(x);
        let a = self.vehicle_rate(&xv, &road.z)[SEAT_ACC];
        let dxv = self.vehicle_rate(&Self::vehicle_state(v), &dzr);
        out[VEHICLE..VEHICLE + NSTATE].copy_from_slice(dxv.as_slice());
        out[DISTANCE] = dv_speed;
        let da = dxv[SEAT_ACC];
        let (z, dz) = (
            &x[FILTER..FILTER + FILTER_ORDER],
            &v[FILTER..FILTER + FILTER_ORDER],
        );
        self.wk
            .derivative(dz, da, &mut out[FILTER..FILTER + FILTER_ORDER]);
        let aw = self.wk.output(z, a);
        let daw = self.wk.output(dz, da);
        out[ENERGY] = 2.0 * aw * daw;
        out[DOSE] = 4.0 * aw * aw * aw * daw;
    }

    /// Typical magnitudes of the states (FMI nominals; hosts scale their absolute tolerance by
    /// them): 1 cm / 0.01 rad for the displacements, 0.1 m/s (rad/s) for the velocity states,
    /// 100 m for the distance, 1 m/s² for the filter states (see `comfort::analog`), 1 for the
    /// integrals.
    pub fn nominals() -> [f64; N_STATES] {
        let mut n = [1.0; N_STATES];
        n[VEHICLE..VEHICLE + NDOF].fill(0.01);
        n[VEHICLE + NDOF..VEHICLE + NSTATE].fill(0.1);
        n[DISTANCE] = 100.0;
        n
    }

    /// (q, q', q'') and the road in state `x`.
    fn kinematics(&mut self, x: &[f64]) -> (Vec8, Vec8, Vec8, RoadSample) {
        let road = self.road_at(x);
        let xv = Self::vehicle_state(x);
        let dxv = self.vehicle_rate(&xv, &road.z);
        let q: Vec8 = xv.fixed_rows::<NDOF>(0).into_owned();
        let qd: Vec8 = xv.fixed_rows::<NDOF>(NDOF).into_owned() + self.ss.minv_cr * road.z;
        let qdd: Vec8 = dxv.fixed_rows::<NDOF>(NDOF).into_owned() + self.ss.minv_cr * road.zdot;
        (q, qd, qdd, road)
    }

    /// The Wk-weighted seat acceleration in state `x` (m/s²).
    pub fn weighted_acceleration(&mut self, x: &[f64]) -> f64 {
        let road = self.road_at(x);
        let a = self.vehicle_rate(&Self::vehicle_state(x), &road.z)[SEAT_ACC];
        self.wk.output(&x[FILTER..FILTER + FILTER_ORDER], a)
    }

    /// Total tire forces F0 + kt (zr − zw) + ct (żr − żw) (N) in state `x`.
    fn total_tire_forces(&mut self, x: &[f64]) -> [f64; 4] {
        let (q, qd, _, road) = self.kinematics(x);
        let (_, _, kt, ct) = corner_constants(&self.vehicle);
        std::array::from_fn(|w| {
            let i = Dof::WheelFr as usize + w;
            self.f_static[w] + kt[w] * (road.z[w] - q[i]) + ct[w] * (road.zdot[w] - qd[i])
        })
    }

    /// Every output at time `t` in state `x` (the sampled ones as of the last completed step).
    pub fn outputs(&mut self, t: f64, x: &[f64]) -> Outputs {
        let (q, qd, qdd, road) = self.kinematics(x);
        let mut out = Outputs::kinematic(&self.vehicle, &q, &qd, &qdd, &road.z, &road.zdot);
        let duration = t - self.t0;
        let aw_now = self.weighted_acceleration(x);
        let energy = x[ENERGY].max(0.0);
        let aw = if duration > 0.0 {
            (energy / duration).sqrt()
        } else {
            0.0
        };
        let vdv = x[DOSE].max(0.0).powf(0.25);
        out.comfort_a_w = aw_now;
        out.comfort_aw = aw;
        out.comfort_vdv = vdv;
        out.comfort_mtvv = (self.max_window_energy / RUNNING_RMS_TAU_S).sqrt();
        out.comfort_crest_factor = if aw > 0.0 { self.peak / aw } else { 0.0 };
        let t_exp = self.exposure_duration;
        out.comfort_a8 = exposure::a8(aw, t_exp);
        if duration > 0.0 {
            let period = [Period {
                name: "run".into(),
                aw: exposure::K_Z * aw,
                vdv: exposure::K_Z * vdv,
                measured_s: duration,
                exposure_s: t_exp,
            }];
            out.comfort_aren = exposure::aren(&period);
            out.comfort_vdvr = exposure::vdvr(&period);
        }
        out
    }

    /// Records a completed integrator step at time `t` in state `x`: the running r.m.s. for
    /// MTVV, the peak |a_w| and the tire lift-off statistics (see the module docs).
    pub fn completed_step(&mut self, t: f64, x: &[f64]) {
        if t <= self.last_completed {
            return;
        }
        let aw = self.weighted_acceleration(x);
        let energy = x[ENERGY];
        self.history.push_back([t, energy, aw * aw]);
        let t_back = t - RUNNING_RMS_TAU_S;
        // Keep one record at or before t − τ for the interpolation.
        while self.history.len() > 2 && self.history[1][0] <= t_back {
            self.history.pop_front();
        }
        let e_back = if t_back <= self.t0 {
            0.0
        } else {
            hermite(&self.history, t_back)
        };
        let w = energy - e_back;
        if w > self.max_window_energy {
            self.max_window_energy = w;
        }
        if aw.abs() > self.peak {
            self.peak = aw.abs();
        }
        let f = self.total_tire_forces(x);
        self.lift_off.record(f, t, t - self.last_completed);
        self.last_completed = t;
    }

    /// Lift-off statistics over the completed steps.
    pub fn lift_off(&self) -> &LiftOff {
        &self.lift_off
    }

    /// The vehicle parameters.
    pub fn vehicle(&self) -> &VehicleParams {
        &self.vehicle
    }
}

/// E at `t` by cubic Hermite interpolation between the records around it (value E, slope a_w²).
fn hermite(h: &VecDeque<[f64; 3]>, t: f64) -> f64 {
    if h.len() < 2 {
        return h.front().map_or(0.0, |r| r[1]);
    }
    let k = (1..h.len()).find(|&k| h[k][0] >= t).unwrap_or(h.len() - 1);
    let ([t0, e0, d0], [t1, e1, d1]) = (h[k - 1], h[k]);
    let dt = t1 - t0;
    if dt <= 0.0 {
        return e1;
    }
    let s = ((t - t0) / dt).clamp(0.0, 1.0);
    let (s2, s3) = (s * s, s * s * s);
    (2.0 * s3 - 3.0 * s2 + 1.0) * e0
        + (s3 - 2.0 * s2 + s) * dt * d0
        + (-2.0 * s3 + 3.0 * s2) * e1
        + (s3 - s2) * dt * d1
}
