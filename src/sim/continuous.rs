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
//!   Nonlinear seat or suspension elements add M⁻¹ R(q, q') to the second block, their
//!   remainder over the linear matrices ([`elements`], docs/domain.md 6b); where their laws
//!   switch are the event indicators ([`ContinuousCar::event_indicators`]).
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
use super::{Car, LiftOff, SimConfig, SimError};
use crate::comfort::analog::AnalogWeighting;
use crate::comfort::{ComfortMetrics, Weighting, RUNNING_RMS_TAU_S};
use crate::model::matrices::{Vec4, Vec8, NDOF};
use crate::model::state_space::{Vec16, NSTATE};
use crate::model::{Dof, Matrices, StateSpaceModel, VehicleParams};
use crate::snapshot::{take, Snapshot, SnapshotError};
use crate::solver::RoadSample;
use std::collections::VecDeque;

pub mod elements;

use elements::{indicators, ContinuousElements};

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
/// First state of the seat's other axes' meters (x, y, roll, pitch, [`AXIS_METER_STATES`]
/// each: the Wd or We filter, then E and D); they stay 0 unless [`ContinuousCar::enable_seat_axes`].
pub const AXES: usize = DOSE + 1;
/// States of one axis meter: Wd and We have three sections (six filter states), then E and D.
pub const AXIS_METER_STATES: usize = 8;
/// Number of seat-axis meters: x, y (Wd, 1.4), roll, pitch (We, 1).
pub const N_AXIS_METERS: usize = 4;
/// Number of continuous states.
pub const N_STATES: usize = AXES + N_AXIS_METERS * AXIS_METER_STATES;

/// Index of the seat's acceleration row in ẋ (the second half of x holds q' − M⁻¹Cr zr).
const SEAT_ACC: usize = NDOF + Dof::Seat as usize;
/// Pitch θ and roll φ in x, and θ'' and φ'' in ẋ (M⁻¹Cr has no body rows: these are q'').
const PITCH: usize = Dof::Pitch as usize;
const ROLL: usize = Dof::Roll as usize;

/// The vehicle, its road and its comfort meter as an ODE; see the [module docs](self).
#[derive(Clone)]
pub struct ContinuousCar {
    /// The road, speed, road inputs, tire constants and lift-off record ([`Car`]).
    car: Car,
    ss: StateSpaceModel,
    mats: Matrices,
    meter: ContinuousMeter,
    /// The seat's x, y, roll and pitch meters (opt-in, [`Self::enable_seat_axes`]).
    axes: Option<Box<AxesMeters>>,
    /// The nonlinear elements' remainder over the matrices (`None`: the paper's linear car).
    elements: Option<Box<ContinuousElements>>,
}

/// The seat-axis meters in continuous time: the inputs a_x = hs θ'' − g θ and
/// a_y = −hs φ'' + g φ relative to the start's static tilt, φ'' and θ'' (`sim::seat_axes`).
#[derive(Clone, Debug)]
struct AxesMeters {
    /// x, y, roll, pitch.
    meters: [ContinuousMeter; N_AXIS_METERS],
    /// (a_x, a_y) at the start, subtracted from every input.
    offset: (f64, f64),
}

impl AxesMeters {
    /// The four meters' inputs from (θ, φ, θ'', φ'') for a seat `hs` above the CG; `offset`
    /// (0 for a direction) the start's tilt.
    fn inputs(hs: f64, angles: [f64; 4], offset: (f64, f64)) -> [f64; N_AXIS_METERS] {
        let (ax, ay) = super::seat_axes::horizontal(hs, angles);
        [ax - offset.0, ay - offset.1, angles[3], angles[2]]
    }
}

/// (θ, φ, θ'', φ'') from the vehicle state `xv` and its rate `dxv`.
fn angles(xv: &Vec16, dxv: &Vec16) -> [f64; 4] {
    [xv[PITCH], xv[ROLL], dxv[NDOF + PITCH], dxv[NDOF + ROLL]]
}

/// The states of axis meter `k`.
pub fn axis_states(k: usize) -> std::ops::Range<usize> {
    AXES + k * AXIS_METER_STATES..AXES + (k + 1) * AXIS_METER_STATES
}

impl ContinuousCar {
    /// The model of `cfg` (its solver and step are the host's business here and are ignored).
    pub fn new(cfg: &SimConfig) -> Result<Self, SimError> {
        let car = Car::new(cfg)?;
        let mats = Matrices::assemble(&cfg.vehicle);
        let ss = StateSpaceModel::new(&mats);
        let elements = ContinuousElements::new(&cfg.vehicle, ss.minv).map(Box::new);
        Ok(Self {
            car,
            ss,
            mats,
            meter: ContinuousMeter::new(cfg.exposure_duration),
            axes: None,
            elements,
        })
    }

    /// Runs the seat's x, y (Wd, 1.4), roll and pitch (We) meters in the [`AXES`] states
    /// (from the next [`Self::start`]; without it their derivatives are 0).
    pub fn enable_seat_axes(&mut self) {
        let t = self.meter.exposure_duration;
        let meter = |a: crate::comfort::MeterAxis| {
            let w = a.weighting.expect("the seat axes are weighted");
            ContinuousMeter::weighted_by(w, a.factor, t)
        };
        let rot = super::seat_axes::ROTATION;
        let meters = [
            meter(crate::comfort::MeterAxis::SEAT_X),
            meter(crate::comfort::MeterAxis::SEAT_Y),
            meter(rot),
            meter(rot),
        ];
        debug_assert!(meters.iter().all(|m| m.states() == AXIS_METER_STATES));
        self.axes = Some(Box::new(AxesMeters {
            meters,
            offset: (0.0, 0.0),
        }));
    }

    /// The car's physics state (road, speed, road inputs, tires, lift-off).
    pub fn car(&self) -> &Car {
        &self.car
    }

    /// Whether the built-in road drives the wheels (else the road inputs).
    pub fn builtin_road(&self) -> bool {
        self.car.builtin_road()
    }

    /// Sets the speed (m/s); see [`Car::check_speed`] for the range.
    pub fn set_speed(&mut self, v: f64) -> Result<(), SimError> {
        self.car.set_speed(v)
    }

    /// Sets the road heights (m) under FR, FL, RR, RL and their rates (m/s; used only by the
    /// outputs that depend on the road rate: tire forces, wheel accelerations, road rates).
    pub fn set_road_inputs(&mut self, z: [f64; 4], zdot: [f64; 4]) -> Result<(), SimError> {
        self.car.set_road_inputs(z, zdot)
    }

    /// The start state at time `t0`: distance 0, static equilibrium K q = Kr zr on the road there
    /// with q' = 0 (as the Co-Simulation solvers start), filter and integrals at zero. Clears
    /// the completed-step records.
    pub fn start(&mut self, t0: f64) -> [f64; N_STATES] {
        self.meter.start(t0);
        self.car.lift_off = LiftOff::default();
        let mut x = [0.0; N_STATES];
        let road = self.road_at(&x);
        let load = self.mats.kr * road.z;
        let mut q = self.mats.k.lu().solve(&load).unwrap_or_else(Vec8::zeros);
        if let Some(e) = self.elements.as_deref() {
            q = e.equilibrium(&self.mats.k, &load, q);
        }
        let xv = self.ss.state_from(&q, &Vec8::zeros(), &road.z);
        x[VEHICLE..VEHICLE + NSTATE].copy_from_slice(xv.as_slice());
        let f = self.total_tire_forces(&x);
        self.car.lift_off.record(f, t0, 0.0);
        let hs = self.car.vehicle.seat_h;
        if let Some(axes) = self.axes.as_mut() {
            let (ax, ay) = super::seat_axes::horizontal(hs, [q[PITCH], q[ROLL], 0.0, 0.0]);
            axes.offset = (ax, ay);
            for m in &mut axes.meters {
                m.start(t0);
            }
        }
        x
    }

    /// Road heights and rates under the wheels in state `x`.
    pub fn road_at(&mut self, x: &[f64]) -> RoadSample {
        self.car.terrain_at(x[DISTANCE]).unwrap_or(RoadSample {
            z: self.car.ext_z,
            zdot: self.car.ext_zdot,
        })
    }

    /// Road slopes dz/ds under the wheels at distance `s` (0 for road inputs).
    fn road_slopes(&mut self, s: f64) -> Vec4 {
        let wb = self.car.vehicle.wheelbase();
        match self.car.road.as_mut() {
            Some(r) => Vec4::from(r.wheels(s, wb, 1.0).1),
            None => Vec4::zeros(),
        }
    }

    fn vehicle_state(x: &[f64]) -> Vec16 {
        Vec16::from_column_slice(&x[VEHICLE..VEHICLE + NSTATE])
    }

    /// ẋ of the vehicle block: eq. 10, plus M⁻¹ R(q, q') in the second block for nonlinear
    /// elements ([`elements`]).
    #[inline]
    fn vehicle_rate(&self, xv: &Vec16, zr: &Vec4) -> Vec16 {
        let mut rate = self.ss.a * xv + self.ss.b * zr;
        if let Some(e) = self.elements.as_deref() {
            let (q, qd) = self.displacement_and_rate(xv, zr);
            let mut acc = rate.fixed_rows_mut::<NDOF>(NDOF);
            acc += e.acceleration(&q, &qd);
        }
        rate
    }

    /// q and q' = x₂ + M⁻¹Cr zr of vehicle state `xv` on road heights `zr`.
    #[inline]
    fn displacement_and_rate(&self, xv: &Vec16, zr: &Vec4) -> (Vec8, Vec8) {
        let q: Vec8 = xv.fixed_rows::<NDOF>(0).into_owned();
        let qd: Vec8 = xv.fixed_rows::<NDOF>(NDOF).into_owned() + self.ss.minv_cr * zr;
        (q, qd)
    }

    /// The elements' event indicators in state `x` ([`elements::indicators`];
    /// constant for the linear car).
    pub fn event_indicators(&mut self, x: &[f64], out: &mut [f64]) {
        let road = self.road_at(x);
        let (q, qd) = self.displacement_and_rate(&Self::vehicle_state(x), &road.z);
        indicators(self.elements.as_deref().map(|e| e.elements()), &q, &qd, out);
    }

    /// ẋ = f(x) with the inputs set, into `dx`.
    pub fn derivatives(&mut self, x: &[f64], dx: &mut [f64]) {
        let road = self.road_at(x);
        let xv = Self::vehicle_state(x);
        let dxv = self.vehicle_rate(&xv, &road.z);
        dx[VEHICLE..VEHICLE + NSTATE].copy_from_slice(dxv.as_slice());
        dx[DISTANCE] = self.car.speed;
        self.meter
            .derivatives(&x[FILTER..], dxv[SEAT_ACC], &mut dx[FILTER..]);
        match self.axes.as_deref() {
            Some(axes) => {
                let u = AxesMeters::inputs(self.car.vehicle.seat_h, angles(&xv, &dxv), axes.offset);
                for (k, m) in axes.meters.iter().enumerate() {
                    let r = axis_states(k);
                    m.derivatives(&x[r.clone()], u[k], &mut dx[r]);
                }
            }
            None => dx[AXES..N_STATES].fill(0.0),
        }
    }

    /// The Jacobian-vector product J v of [`Self::derivatives`] at `x`: `v` a direction in the
    /// states, `dv_speed` in the speed input, `dv_road` in the road inputs (heights). Exact: the
    /// vehicle and filter blocks are linear (A, B of eq. 10; the Wk state space) but for the
    /// elements' remainder, whose tangent −M⁻¹ (S dq + D dq') is added with dq' = dx₂ + M⁻¹Cr dzr;
    /// the road enters through its slope, and E, D through 2 a_w and 4 a_w³.
    pub fn directional(
        &mut self,
        x: &[f64],
        v: &[f64],
        dv_speed: f64,
        dv_road: &Vec4,
        out: &mut [f64],
    ) {
        let road = self.road_at(x);
        let dzr = if self.car.road.is_some() {
            self.road_slopes(x[DISTANCE]) * v[DISTANCE]
        } else {
            *dv_road
        };
        let xv = Self::vehicle_state(x);
        let rate = self.vehicle_rate(&xv, &road.z);
        let a = rate[SEAT_ACC];
        let dir = Self::vehicle_state(v);
        let mut dxv = self.ss.a * dir + self.ss.b * dzr;
        if let Some(e) = self.elements.as_deref() {
            let (q, qd) = self.displacement_and_rate(&xv, &road.z);
            let (dq, dqd) = self.displacement_and_rate(&dir, &dzr);
            let mut acc = dxv.fixed_rows_mut::<NDOF>(NDOF);
            acc += e.tangent(&q, &qd, &dq, &dqd);
        }
        out[VEHICLE..VEHICLE + NSTATE].copy_from_slice(dxv.as_slice());
        out[DISTANCE] = dv_speed;
        self.meter.directional(
            &x[FILTER..],
            a,
            &v[FILTER..],
            dxv[SEAT_ACC],
            &mut out[FILTER..],
        );
        match self.axes.as_deref() {
            Some(axes) => {
                let hs = self.car.vehicle.seat_h;
                let u = AxesMeters::inputs(hs, angles(&xv, &rate), axes.offset);
                let du = AxesMeters::inputs(hs, angles(&dir, &dxv), (0.0, 0.0));
                for (k, m) in axes.meters.iter().enumerate() {
                    let r = axis_states(k);
                    m.directional(&x[r.clone()], u[k], &v[r.clone()], du[k], &mut out[r]);
                }
            }
            None => out[AXES..N_STATES].fill(0.0),
        }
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
        let (q, qd) = self.displacement_and_rate(&xv, &road.z);
        let qdd: Vec8 = dxv.fixed_rows::<NDOF>(NDOF).into_owned() + self.ss.minv_cr * road.zdot;
        (q, qd, qdd, road)
    }

    /// The Wk-weighted seat acceleration in state `x` (m/s²).
    pub fn weighted_acceleration(&mut self, x: &[f64]) -> f64 {
        let road = self.road_at(x);
        let a = self.vehicle_rate(&Self::vehicle_state(x), &road.z)[SEAT_ACC];
        self.meter.weighted(&x[FILTER..], a)
    }

    /// Total tire forces F0 + kt (zr − zw) + ct (żr − żw) (N) in state `x`.
    fn total_tire_forces(&mut self, x: &[f64]) -> [f64; 4] {
        let (q, qd, _, road) = self.kinematics(x);
        let [kt, ct, f0] = self.car.tire_kcf;
        std::array::from_fn(|w| {
            let i = Dof::WheelFr as usize + w;
            f0[w] + kt[w] * (road.z[w] - q[i]) + ct[w] * (road.zdot[w] - qd[i])
        })
    }

    /// Every output at time `t` in state `x` (the sampled ones as of the last completed step).
    pub fn outputs(&mut self, t: f64, x: &[f64]) -> Outputs {
        let (q, qd, qdd, road) = self.kinematics(x);
        let mut out = Outputs::kinematic(&self.car.vehicle, &q, &qd, &qdd, &road.z, &road.zdot);
        let xv = Self::vehicle_state(x);
        let dxv = self.vehicle_rate(&xv, &road.z);
        out.comfort = self.meter.metrics(t, &x[FILTER..], dxv[SEAT_ACC]);
        if let Some(axes) = self.axes.as_deref() {
            let u = AxesMeters::inputs(self.car.vehicle.seat_h, angles(&xv, &dxv), axes.offset);
            let m: [ComfortMetrics; N_AXIS_METERS] =
                std::array::from_fn(|k| axes.meters[k].metrics(t, &x[axis_states(k)], u[k]));
            out.axes = super::seat_axes::SeatAxesMetrics {
                x: m[0],
                y: m[1],
                z: out.comfort,
                aw_roll: m[2].aw,
                aw_pitch: m[3].aw,
                measured: true,
            };
        }
        out
    }

    /// Records a completed integrator step at time `t` in state `x`: the running r.m.s. for
    /// MTVV, the peak |a_w| and the tire lift-off statistics (see the module docs).
    pub fn completed_step(&mut self, t: f64, x: &[f64]) {
        let dt = t - self.meter.last_completed();
        let road = self.road_at(x);
        let xv = Self::vehicle_state(x);
        let dxv = self.vehicle_rate(&xv, &road.z);
        if !self.meter.completed_step(t, &x[FILTER..], dxv[SEAT_ACC]) {
            return;
        }
        let hs = self.car.vehicle.seat_h;
        if let Some(axes) = self.axes.as_deref_mut() {
            let u = AxesMeters::inputs(hs, angles(&xv, &dxv), axes.offset);
            for (k, m) in axes.meters.iter_mut().enumerate() {
                m.completed_step(t, &x[axis_states(k)], u[k]);
            }
        }
        let f = self.total_tire_forces(x);
        self.car.lift_off.record(f, t, dt);
    }

    /// Lift-off statistics over the completed steps.
    pub fn lift_off(&self) -> &LiftOff {
        &self.car.lift_off
    }

    /// The vehicle parameters.
    pub fn vehicle(&self) -> &VehicleParams {
        &self.car.vehicle
    }
}

/// Number of states of a [`ContinuousMeter`]: the Wk filter, then E and D.
pub const METER_STATES: usize = FILTER_ORDER + 2;

/// The ISO 2631-1 meter of a seat acceleration in continuous time, shared by every Model
/// Exchange model with a seat (FullCar's built-in seat, the Seat FMU): its [`METER_STATES`]
/// states are the analogue Wk filter z (z' = A z + B a, [`crate::comfort::analog`]), then
/// E = ∫ a_w² dt and D = ∫ a_w⁴ dt; aw = √(E / T) (ISO 2631-1 eq. 1) and VDV = D^¼ (eq. 5).
/// MTVV (eq. 3) and the peak |a_w| of the crest factor are sampled at completed steps (see the
/// [module docs](self)).
#[derive(Clone, Debug)]
pub struct ContinuousMeter {
    /// The weighting's analogue state space (Wk for the z meter).
    wk: AnalogWeighting,
    /// The axis factor k (ISO 2631-1 7.2.3; 1 for z), applied to a_w so every metric has it.
    factor: f64,
    /// Filter states (the weighting's order); E and D follow them.
    order: usize,
    exposure_duration: f64,
    t0: f64,
    /// (t, E, a_w²) at the completed steps of the last second and one before.
    history: VecDeque<[f64; 3]>,
    max_window_energy: f64,
    peak: f64,
    last_completed: f64,
}

impl ContinuousMeter {
    /// A meter for a daily exposure of `exposure_duration` s (A(8), aren, VDVR).
    pub fn new(exposure_duration: f64) -> Self {
        Self::weighted_by(Weighting::Wk, 1.0, exposure_duration)
    }

    /// A meter of weighting `w` with axis factor `factor` (ISO 2631-1 Table 1: Wd with 1.4 for
    /// the seat's x and y, We with 1 for its rotations); its states are
    /// [`Self::states`] long.
    pub fn weighted_by(w: Weighting, factor: f64, exposure_duration: f64) -> Self {
        let wk = AnalogWeighting::new(w);
        Self {
            order: wk.order(),
            wk,
            factor,
            exposure_duration,
            t0: 0.0,
            history: VecDeque::new(),
            max_window_energy: 0.0,
            peak: 0.0,
            last_completed: 0.0,
        }
    }

    /// Number of states: the filter's, then E and D ([`METER_STATES`] for Wk).
    pub fn states(&self) -> usize {
        self.order + 2
    }

    /// Restarts at `t0` (the states start at zero): clears the completed-step records.
    pub fn start(&mut self, t0: f64) {
        self.t0 = t0;
        self.history.clear();
        self.max_window_energy = 0.0;
        self.peak = 0.0;
        self.last_completed = t0;
        self.history.push_back([t0, 0.0, 0.0]);
    }

    /// The time of the last completed step (the start time before the first).
    pub fn last_completed(&self) -> f64 {
        self.last_completed
    }

    /// The weighted acceleration k (C z + D a) for meter states `z` and acceleration `a`.
    pub fn weighted(&self, z: &[f64], a: f64) -> f64 {
        self.factor * self.wk.output(&z[..self.order], a)
    }

    /// The meter's state derivatives (z', a_w², a_w⁴) into `dz[..self.states()]`.
    pub fn derivatives(&self, z: &[f64], a: f64, dz: &mut [f64]) {
        let n = self.order;
        self.wk.derivative(&z[..n], a, &mut dz[..n]);
        let aw = self.weighted(z, a);
        let aw2 = aw * aw;
        dz[n] = aw2;
        dz[n + 1] = aw2 * aw2;
    }

    /// The Jacobian-vector product of [`Self::derivatives`] at (`z`, `a`) along (`v`, `da`):
    /// linear in the filter, 2 a_w and 4 a_w³ times the change of a_w for E and D.
    pub fn directional(&self, z: &[f64], a: f64, v: &[f64], da: f64, out: &mut [f64]) {
        let n = self.order;
        self.wk.derivative(&v[..n], da, &mut out[..n]);
        let aw = self.weighted(z, a);
        let daw = self.weighted(v, da);
        out[n] = 2.0 * aw * daw;
        out[n + 1] = 4.0 * aw * aw * aw * daw;
    }

    /// Records a completed step at `t` (running r.m.s. for MTVV, peak |a_w|); `false` (nothing
    /// recorded) for a time not after the last completed step.
    pub fn completed_step(&mut self, t: f64, z: &[f64], a: f64) -> bool {
        if t <= self.last_completed {
            return false;
        }
        let aw = self.weighted(z, a);
        let energy = z[self.order];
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
        self.last_completed = t;
        true
    }

    /// The metrics at time `t` for meter states `z` and seat acceleration `a` (MTVV and the
    /// crest factor's peak as of the last completed step; msdv is not measured: 0).
    pub fn metrics(&self, t: f64, z: &[f64], a: f64) -> ComfortMetrics {
        let duration = t - self.t0;
        let energy = z[self.order].max(0.0);
        let aw = if duration > 0.0 {
            (energy / duration).sqrt()
        } else {
            0.0
        };
        let vdv = z[self.order + 1].max(0.0).powf(0.25);
        // The daily values as every meter computes them (kz = 1: the factor is in a_w).
        ComfortMetrics::measured(
            self.weighted(z, a),
            aw,
            (self.max_window_energy / RUNNING_RMS_TAU_S).sqrt(),
            vdv,
            if aw > 0.0 { self.peak / aw } else { 0.0 },
            0.0,
            duration,
            self.exposure_duration,
        )
    }
}

/// Snapshot: t0, last completed time, largest window energy, peak, the record count and the
/// records (t, E, a_w²).
impl Snapshot for ContinuousMeter {
    fn save(&self, out: &mut Vec<f64>) {
        out.extend([
            self.t0,
            self.last_completed,
            self.max_window_energy,
            self.peak,
            self.history.len() as f64,
        ]);
        for r in &self.history {
            out.extend(r);
        }
    }

    /// Untrusted input: finite values, a whole record count within the input, records in time
    /// order between t0 and the last completed time, a non-negative window energy and peak.
    fn load(&mut self, input: &mut &[f64]) -> Result<(), SnapshotError> {
        let mut rest = *input;
        let head = take(&mut rest, 5, "comfort meter")?;
        let bad = |m: String| Err(SnapshotError(format!("comfort meter: {m}")));
        if let Some(x) = head.iter().find(|x| !x.is_finite()) {
            return bad(format!("value {x} is not finite"));
        }
        let n = head[4];
        if !(n.fract() == 0.0 && n >= 1.0 && 3.0 * n <= rest.len() as f64) {
            return bad(format!("record count {n} is invalid"));
        }
        let recs = take(&mut rest, 3 * n as usize, "comfort meter records")?;
        if let Some(x) = recs.iter().find(|x| !x.is_finite()) {
            return bad(format!("record value {x} is not finite"));
        }
        let history: VecDeque<[f64; 3]> =
            recs.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect();
        let (t0, last) = (head[0], head[1]);
        let ordered = history
            .iter()
            .zip(history.iter().skip(1))
            .all(|(a, b)| a[0] < b[0]);
        if !(last >= t0 && ordered && history.back().is_some_and(|r| r[0] == last)) {
            return bad("records out of time order".into());
        }
        if head[2] < 0.0 || head[3] < 0.0 {
            return bad("negative window energy or peak".into());
        }
        self.t0 = t0;
        self.last_completed = last;
        self.max_window_energy = head[2];
        self.peak = head[3];
        self.history = history;
        *input = rest;
        Ok(())
    }
}

/// Snapshot: speed, road inputs (4 heights, 4 rates), the meter's, the lift-off record's, then
/// with the seat axes their start offsets and four meters'; the structure (matrices, road
/// profile, whether the axes run) is rebuilt from the parameters.
impl Snapshot for ContinuousCar {
    fn save(&self, out: &mut Vec<f64>) {
        out.push(self.car.speed);
        out.extend(self.car.ext_z.iter());
        out.extend(self.car.ext_zdot.iter());
        self.meter.save(out);
        out.extend(self.car.lift_off.to_vec());
        if let Some(axes) = self.axes.as_deref() {
            out.extend([axes.offset.0, axes.offset.1]);
            for m in &axes.meters {
                m.save(out);
            }
        }
    }

    fn load(&mut self, input: &mut &[f64]) -> Result<(), SnapshotError> {
        let mut rest = *input;
        let head = take(&mut rest, 9, "continuous car inputs")?;
        let mut next = self.clone();
        next.set_speed(head[0])
            .map_err(|e| SnapshotError(e.to_string()))?;
        next.set_road_inputs(
            [head[1], head[2], head[3], head[4]],
            [head[5], head[6], head[7], head[8]],
        )
        .map_err(|e| SnapshotError(e.to_string()))?;
        next.meter.load(&mut rest)?;
        next.car.lift_off = LiftOff::from_slice(take(&mut rest, 9, "tire lift-off")?)
            .ok_or_else(|| SnapshotError("tire lift-off record is invalid".into()))?;
        if let Some(axes) = next.axes.as_deref_mut() {
            let o = take(&mut rest, 2, "seat axes")?;
            if !(o[0].is_finite() && o[1].is_finite()) {
                return Err(SnapshotError(format!(
                    "seat axes: start offsets {o:?} are not finite"
                )));
            }
            axes.offset = (o[0], o[1]);
            for m in &mut axes.meters {
                m.load(&mut rest)?;
            }
        }
        *self = next;
        *input = rest;
        Ok(())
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
