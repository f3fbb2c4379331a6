//! The simulator: road, integrator and comfort evaluation stepped together.
//!
//! This is what the FMU, the CLI and the benchmarks drive. It holds no FMI types.
//!
//! # Time
//!
//! The state lives on a fixed internal grid t_n = t0 + n h (integer counter, no drift). A call to
//! [`Simulator::advance`] takes every grid step up to the requested time; when that time falls
//! between two grid points the outputs are a second-order Taylor extrapolation from the last grid
//! point (error O(h³ q''') for the displacement). The trajectory therefore does not depend on how a
//! host splits its communication steps, and the comfort filters always see a uniform sample rate.
//!
//! # Road
//!
//! With the built-in road the front axle travels x = x_base + v (n − n_base) h (v < 0: backwards);
//! the speed is held between calls to [`Simulator::set_speed`]. External road heights are
//! extrapolated linearly from the values and time derivatives set at the last communication point;
//! a height set without a derivative is a staircase that every solver sees smoothed over 2h
//! (value and rate consistent, so the tire damping acts on its jumps; see `road_at`).
//!
//! # Comfort
//!
//! The seat's ISO 2631-1 meter samples at h / k <= 1 ms, between grid points from the solver's
//! own interpolant (`meter.rs`); [`Simulator::step_warning`] says when h is too coarse for the
//! solver to resolve the vehicle's modes or the road.

mod car;
mod compare;
pub mod continuous;
mod coupling;
mod drive;
pub mod lift_off;
mod limits;
mod meter;
mod nonlinear;
mod outputs;
mod resolution;
pub mod seat_axes;
mod snapshot;
mod states;
mod stats;
pub mod trade_offs;

/// The vehicle statics live in [`crate::model::statics`]; re-exported for the callers that reach
/// them through the simulator (the FMI layer and the SSP writer).
pub use crate::model::static_tire_loads;
pub use car::Car;
pub use compare::{SolverComparison, SolverResult};
pub use continuous::ContinuousCar;
pub use coupling::{Coupling, Port};
pub use drive::{SpeedAxis, SpeedProfile};
pub use lift_off::LiftOff;
pub use limits::MAX_STEPS_PER_CALL;
pub use meter::{meter_period, meter_substeps, SampledMeter, METER_MAX_PERIOD};
pub use nonlinear::stiffest_car;
pub use outputs::Outputs;
pub use resolution::{resolution_warning, MAX_ROAD_FRACTION, MAX_STEPS_FRACTION};
pub use stats::{Comparison, Running, Signal};

use crate::comfort::{AxisMeter, MeterAxis};
use crate::model::{Dof, Matrices, Modes, Vec4, Vec8, VehicleParams};
use crate::road::{MeasuredRoad, RoadClass, RoadSpec};
use crate::solver::{
    cfd_max_step, Integrator, Load, Probes, RoadSample, Solver, SolverKind, TireRows,
};
use std::fmt;

/// Where the road under the wheels comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum RoadSource {
    /// Heights set from outside (FMU inputs road.z_fr … road.z_rl).
    External,
    /// The built-in two-track ISO 8608 road.
    Builtin(RoadSpec),
    /// A measured two-track profile (see [`MeasuredRoad`] for its placement and interpolation).
    Measured(std::sync::Arc<MeasuredRoad>),
}

/// Everything fixed for one run.
#[derive(Debug, Clone, PartialEq)]
pub struct SimConfig {
    /// Vehicle parameters.
    pub vehicle: VehicleParams,
    /// Integration method.
    pub solver: SolverKind,
    /// Internal step h (s).
    pub step: f64,
    /// Road source.
    pub road: RoadSource,
    /// Daily exposure duration (s) that the A(8), aren and VDVR outputs assume.
    pub exposure_duration: f64,
}

impl Default for SimConfig {
    /// Table 1, Newmark average acceleration, h = 1 ms, class E road with seed 1, and the paper's
    /// four exposure periods of one hour.
    fn default() -> Self {
        Self {
            vehicle: VehicleParams::default(),
            solver: SolverKind::newmark_default(),
            step: 1e-3,
            road: RoadSource::Builtin(RoadSpec::iso8608(RoadClass::E, 1)),
            exposure_duration: 4.0 * 3600.0,
        }
    }
}

/// A rejected configuration or input: names the variable, the value and what is allowed. The
/// typed causes keep their structure (the parameter, the value, the range) up to the CLI and FMI
/// boundaries, which print it.
#[derive(Debug, Clone, PartialEq)]
pub enum SimError {
    /// A vehicle parameter outside its range ([`VehicleParams::validate`]).
    Parameter(crate::model::ParamError),
    /// A solver setting the solver refuses (its step, Newmark's β with γ).
    Solver(crate::solver::SolverError),
    /// A road the road model refuses (its spectrum and band).
    Road(crate::road::RoadError),
    /// Another input or setting; the message names it, its value and what is allowed.
    Invalid(String),
}

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Parameter(e) => e.fmt(f),
            Self::Solver(e) => e.fmt(f),
            Self::Road(e) => e.fmt(f),
            Self::Invalid(m) => f.write_str(m),
        }
    }
}

impl std::error::Error for SimError {}

/// The typed cause as a [`SimError`] (for `map_err`).
fn err(e: impl Into<SimError>) -> SimError {
    e.into()
}

impl From<crate::model::ParamError> for SimError {
    fn from(e: crate::model::ParamError) -> Self {
        Self::Parameter(e)
    }
}

impl From<crate::solver::SolverError> for SimError {
    fn from(e: crate::solver::SolverError) -> Self {
        Self::Solver(e)
    }
}

impl From<crate::road::RoadError> for SimError {
    fn from(e: crate::road::RoadError) -> Self {
        Self::Road(e)
    }
}

/// Largest accepted |speed| (m/s): 1000 km/h, far past any road vehicle; beyond it the road rate
/// and the distance travelled per step lose their meaning.
pub const MAX_SPEED: f64 = 277.0;

/// Pitch and roll: the DOFs the seat's x and y follow from ([`seat_axes`]).
const ANGLES: [usize; 2] = [Dof::Pitch as usize, Dof::Roll as usize];

/// Index of the seat's q'' in [q; q'; q''] (the meter's input).
const SEAT_ACCELERATION: usize = 2 * crate::model::matrices::NDOF + Dof::Seat as usize;

/// `steps` internal steps of `sim` ([`Simulator::grid_step`]): the loop every run goes through,
/// compiled for baseline x86-64 and with AVX, chosen once at run time (same arithmetic, see
/// Cargo.toml).
#[multiversion::multiversion(targets("x86_64+avx"))]
fn grid_steps(sim: &mut Simulator, steps: u64) {
    for _ in 0..steps {
        sim.grid_step();
    }
}

/// Relative tolerance for deciding that a requested time lies on the internal grid.
const GRID_TOL: f64 = 1e-9;

/// One vehicle on one road, stepped in time.
#[derive(Clone)]
pub struct Simulator {
    cfg: SimConfig,
    mats: Matrices,
    natural_frequencies: [f64; 8],
    cfd_max_step: f64,
    solver: Solver,
    /// The road, speed, road inputs, tire constants and lift-off record ([`Car`]).
    car: Car,
    /// Seat comfort evaluation at its own sample rate (`meter`); `None` with an external seat.
    comfort: Option<SampledMeter>,
    /// The kinematics of a standing car (static equilibrium, q' = q'' = 0), see [`Self::at_rest`].
    rest: crate::solver::Kinematics,
    state: Dynamic,
    /// Seat and/or tires external; `None` for the monolithic model.
    coupled: Option<Box<coupling::Coupled>>,
    /// The seat's x, y and rotational meters (opt-in, [`Self::enable_seat_axes`]).
    axes: Option<Box<seat_axes::SeatAxesMeter>>,
    /// The seat designer's trade-offs (opt-in, [`Self::enable_trade_offs`]).
    trade: Option<Box<trade_offs::TradeOffMeter>>,
    /// Whether any opt-in meter runs (`axes` or `trade`): the internal step tests this one flag.
    extra: bool,
}

/// The dynamic state besides the solver's and the comfort meter's (saved by snapshots).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Dynamic {
    /// Start time t0 of the internal grid.
    t0: f64,
    /// Internal steps taken since t0.
    n: u64,
    /// Time of the last communication point (may lie between grid points).
    t_comm: f64,
    /// Front-axle distance at step `n_base`.
    x_base: f64,
    /// Step at which the speed last changed.
    n_base: u64,
    /// Time at which the road inputs ([`Car`]) were set.
    ext_t: f64,
    /// External road heights as set (extrapolated to the current grid point, before smoothing).
    ext_raw: Vec4,
    /// Road under the wheels at the current grid point.
    road: RoadSample,
    /// Wk-weighted seat acceleration at the current grid point.
    a_w: f64,
}

impl Simulator {
    /// Validates the configuration and builds the run, at rest in static equilibrium on the road at
    /// t = 0 (x = 0) with the default speed of 10 m/s.
    pub fn new(cfg: SimConfig) -> Result<Self, SimError> {
        Self::new_coupled(cfg, Coupling::default())
    }

    /// Like [`Simulator::new`], with the seat and/or the tires replaced by external models whose
    /// forces are set with [`Simulator::set_force_inputs`] (see the `coupling` module docs for the
    /// design: 8×8 matrices with the elements removed, forces as extra load terms).
    pub fn new_coupled(cfg: SimConfig, coupling: Coupling) -> Result<Self, SimError> {
        let car = Car::new(&cfg)?;
        let exposure = crate::model::params::EXPOSURE_DURATION;
        if !exposure.contains(cfg.exposure_duration) {
            return Err(SimError::Invalid(format!(
                "exposure.duration = {} s is invalid: must be {} s",
                crate::num::Num(cfg.exposure_duration),
                exposure.describe()
            )));
        }
        let mats = Matrices::assemble(&cfg.vehicle);
        let modes = Modes::compute(&mats);
        // The stability limit of the matrices actually integrated: with external tires or seat the
        // removed springs no longer bound the step (the companions' own limits are theirs).
        // Nonlinear elements: Newmark or central differences with Newton (`nonlinear.rs`).
        let elements = nonlinear::in_use(&cfg.vehicle, coupling);
        let (solver, coupled, cfd_limit) = if coupling.is_builtin() {
            match elements {
                Some(e) => {
                    let (s, limit) = nonlinear::solver(&cfg, coupling, &mats, e)?;
                    (s, None, limit)
                }
                None => {
                    let limit = cfd_max_step(&mats);
                    (
                        Solver::new(cfg.solver, &mats, cfg.step).map_err(err)?,
                        None,
                        limit,
                    )
                }
            }
        } else {
            let cm = coupling::coupled_matrices(&cfg.vehicle, coupling);
            let c = coupling::Coupled {
                coupling,
                mount: coupling::mount_row(&cfg.vehicle),
                f_static: Vec4::from(static_tire_loads(&cfg.vehicle)),
                forces: coupling::ForceInputs::default(),
                extrapolate: false,
            };
            let (solver, limit) = match elements {
                Some(e) => nonlinear::solver(&cfg, coupling, &cm, e)?,
                None => (
                    Solver::with_forces(cfg.solver, &cm, cfg.step).map_err(err)?,
                    cfd_max_step(&cm),
                ),
            };
            (solver, Some(Box::new(c)), limit)
        };
        // The meter runs at >= 1 kHz whatever h is (meter.rs); exact sub-steps for the
        // state-space form driven by the road, the Hermite interpolant otherwise.
        let comfort = match coupling.seat {
            Port::Builtin => Some(
                SampledMeter::new(
                    &mats,
                    cfg.step,
                    cfg.solver.info().exact && coupling.is_builtin(),
                    MeterAxis::SEAT_Z,
                    Dof::Seat,
                    cfg.exposure_duration,
                )
                .map_err(SimError::Invalid)?,
            ),
            Port::External => None,
        };
        let mut sim = Self {
            natural_frequencies: modes.natural_frequencies_hz,
            cfd_max_step: cfd_limit,
            mats,
            solver,
            car,
            comfort,
            rest: crate::solver::Kinematics::default(),
            state: Dynamic {
                t0: 0.0,
                n: 0,
                t_comm: 0.0,
                x_base: 0.0,
                n_base: 0,
                ext_t: 0.0,
                ext_raw: Vec4::zeros(),
                road: RoadSample::default(),
                a_w: 0.0,
            },
            cfg,
            coupled,
            axes: None,
            trade: None,
            extra: false,
        };
        if sim.coupled.is_none() {
            let [kt, ct, _] = sim.car.tire_kcf;
            sim.solver.set_tires(kt, ct);
        }
        sim.restart(0.0);
        Ok(sim)
    }

    /// The configuration the run was built from.
    pub fn config(&self) -> &SimConfig {
        &self.cfg
    }

    /// The car's physics state (road, speed, road inputs, tires, lift-off).
    pub fn car(&self) -> &Car {
        &self.car
    }

    /// The assembled matrices of eq. 6.
    pub fn matrices(&self) -> &Matrices {
        &self.mats
    }

    /// Time of the last communication point (s).
    pub fn time(&self) -> f64 {
        self.state.t_comm
    }

    /// Time of the current internal grid point (s).
    pub fn grid_time(&self) -> f64 {
        self.state.t0 + self.state.n as f64 * self.cfg.step
    }

    /// Front-axle distance travelled at the current grid point (m).
    pub fn distance(&self) -> f64 {
        self.distance_at(self.state.n)
    }

    /// Restarts the run at time `t0`: x = 0, static equilibrium on the road there, comfort metrics
    /// cleared. The speed and external inputs set so far are kept.
    pub fn reset_time(&mut self, t0: f64) {
        self.restart(t0);
    }

    fn restart(&mut self, t0: f64) {
        let s = &mut self.state;
        s.t0 = t0;
        s.n = 0;
        s.t_comm = t0;
        s.x_base = 0.0;
        s.n_base = 0;
        s.ext_t = t0;
        self.state.ext_raw = self.external_heights(0);
        let road = self.road_at(0);
        // Static equilibrium K q = Kr zr: no start-up transient from a road that is not flat at x = 0.
        let q = self
            .mats
            .k
            .lu()
            .solve(&(self.mats.kr * road.z))
            .unwrap_or_else(Vec8::zeros);
        match self.coupled.as_mut() {
            None => {
                let q = nonlinear::equilibrium(&self.solver, q, &road, &Vec8::zeros());
                self.solver.reset(&q, &Vec8::zeros(), &Load::road(&road))
            }
            Some(c) => {
                c.forces.t = t0;
                c.forces.forget_history();
                // The road's equilibrium, as the linear car's (the forces set act from t0 on).
                let mut q = nonlinear::equilibrium(&self.solver, q, &road, &Vec8::zeros());
                if c.coupling.seat == Port::External {
                    // The seat spring is unstretched in static equilibrium and the seat DoF,
                    // decoupled, starts at rest.
                    q[Dof::Seat as usize] = 0.0;
                }
                let f = c.generalised_forces(t0);
                self.solver
                    .reset(&q, &Vec8::zeros(), &Load::with_force(&road, &f));
            }
        }
        if let Some(c) = self.comfort.as_mut() {
            c.comfort_mut().reset();
        }
        self.state.road = road;
        self.state.a_w = 0.0;
        self.rest = crate::solver::Kinematics {
            q: self.solver.kinematics().q,
            ..Default::default()
        };
        let q0 = self.kinematics().q;
        if let Some(m) = self.axes.as_mut() {
            m.reset(&q0);
        }
        if let Some(m) = self.trade.as_mut() {
            m.reset();
        }
        self.car.lift_off = LiftOff::default();
        let f = self.total_tire_forces();
        self.car.lift_off.record(f, t0, 0.0);
    }

    /// Whether the car stands: built-in road, speed 0 since the start, monolithic model. Then
    /// nothing excites it, and it stays exactly in the static equilibrium it started in (q' = q''
    /// = 0, comfort metrics 0; the solvers are not stepped, so no round-off accumulates).
    pub fn at_rest(&self) -> bool {
        let s = &self.state;
        self.car.speed == 0.0 && s.n_base == 0 && self.car.road.is_some() && self.coupled.is_none()
    }

    /// Sets the vehicle speed (m/s) from the current grid point on. Negative speeds drive the car
    /// backwards along the road (the front axle's distance x decreases; the rear wheels meet the
    /// road first); the speed may change sign during a run.
    pub fn set_speed(&mut self, v: f64) -> Result<(), SimError> {
        Car::check_speed(v)?;
        if v != self.car.speed {
            self.state.x_base = self.distance_at(self.state.n);
            self.state.n_base = self.state.n;
            self.car.speed = v;
            // Set before the first step: the run starts in equilibrium with this speed's road rate.
            let s = &self.state;
            if s.n == 0 && s.t_comm == s.t0 && self.car.road.is_some() {
                self.restart(s.t0);
            }
        }
        Ok(())
    }

    /// The vehicle speed (m/s).
    pub fn speed(&self) -> f64 {
        self.car.speed
    }

    /// Sets the external road heights (m) under FR, FL, RR, RL at the current communication time, with
    /// their time derivatives (m/s; zeros hold the heights). Used only with [`RoadSource::External`].
    pub fn set_road_inputs(&mut self, z: [f64; 4], zdot: [f64; 4]) -> Result<(), SimError> {
        self.car.set_road_inputs(z, zdot)?;
        self.state.ext_t = self.state.t_comm;
        Ok(())
    }

    /// Integrates from [`Self::time`] to `t_end` (s). On error nothing changes.
    pub fn advance(&mut self, t_end: f64) -> Result<(), SimError> {
        let t = self.state.t_comm;
        let n_end = stats::checked_grid_end(self, t_end)?;
        if let Some(c) = self.coupled.as_mut() {
            // No force set at this communication point: with estimated rates the forces are held
            // (an unset input holds its value) instead of ramping on with an old slope.
            if c.extrapolate && c.forces.t < t {
                c.forces.hold_unset(t);
            }
            if c.extrapolate {
                c.forces.limit_horizon(t_end - t);
            }
        }
        // A failed Newton step of the nonlinear elements leaves the run as it was.
        let before = self.solver.nonlinear().map(|_| self.clone());
        // Grid steps n+1 .. n_end with t0 + n_end h <= t_end (within tolerance).
        grid_steps(self, n_end.saturating_sub(self.state.n));
        if let Err(e) = self.step_failure() {
            if let Some(b) = before {
                *self = b;
            }
            return Err(e);
        }
        self.state.t_comm = t_end;
        Ok(())
    }

    /// One internal step of size h.
    #[inline(always)]
    fn grid_step(&mut self) {
        const SEAT: Probes<1> = Probes::new([SEAT_ACCELERATION]);
        if self.extra {
            return self.grid_step_extra();
        }
        let _ = self.grid_step_core(&SEAT, 0);
    }

    /// [`Self::grid_step`] with the opt-in meters (three axes, trade-offs).
    #[inline(always)]
    fn grid_step_extra(&mut self) {
        const SEAT: Probes<1> = Probes::new([SEAT_ACCELERATION]);
        if self.axes.is_some() {
            self.grid_step_axes();
        } else {
            let _ = self.grid_step_core(&SEAT, 0);
        }
        if self.trade.is_some() {
            self.push_trade_offs();
        }
    }

    /// The trade-off meter's sample at the new grid point (off the default path).
    #[inline(never)]
    fn push_trade_offs(&mut self) {
        let f = self.total_tire_forces();
        let f0 = self.car.tire_kcf[2];
        let k = *self.kinematics();
        if let Some(m) = self.trade.as_mut() {
            m.push(&k, std::array::from_fn(|w| f[w] - f0[w]));
        }
    }

    /// Starts measuring the seat designer's trade-offs ([`trade_offs`]) from now on, with the
    /// seat's end-stop gap `gap` (m, ±); refused for h > 1 ms (one sample per grid point) or a gap
    /// outside [`trade_offs::END_STOP_GAP`]. Opt-in: a meter and the kinematics per step.
    pub fn enable_trade_offs(&mut self, gap: f64) -> Result<(), SimError> {
        if self.coupling().seat == Port::External {
            return Err(SimError::Invalid(
                "the seat's trade-offs need the built-in seat (coupling.seat is external)".into(),
            ));
        }
        let m = trade_offs::TradeOffMeter::new(
            &self.cfg.vehicle,
            self.cfg.step,
            gap,
            self.cfg.exposure_duration,
        )
        .map_err(SimError::Invalid)?;
        self.trade = Some(Box::new(m));
        self.extra = true;
        Ok(())
    }

    /// The trade-offs measured since [`Self::enable_trade_offs`]; `None` if not enabled or
    /// before the first step.
    pub fn trade_offs(&self) -> Option<trade_offs::TradeOffs> {
        self.trade.as_ref()?.result()
    }

    /// [`Self::grid_step`] with the seat's three-axis meters: their pitch and roll rows come
    /// from the same pass over the solver's state as the seat's q'' (each equal to the
    /// kinematics' element bit for bit).
    #[inline(always)]
    fn grid_step_axes(&mut self) {
        const AXES: Probes<5> = Probes::new([
            SEAT_ACCELERATION,
            ANGLES[0],
            ANGLES[1],
            16 + ANGLES[0],
            16 + ANGLES[1],
        ]);
        match self.grid_step_core(&AXES, 0) {
            Some([_, pitch, roll, pitch_dd, roll_dd]) => {
                self.push_angles([pitch, roll, pitch_dd, roll_dd])
            }
            None => self.push_seat_axes(),
        }
    }

    /// One internal step that also returns elements `idx` of [q; q'; q''] at the new grid point,
    /// where `idx[seat]` is the seat's q'' ([`SEAT_ACCELERATION`]): on the default path (monolithic
    /// model, modal solver, meter at every grid point, moving car) the seat's q'' for the meter,
    /// the tire forces for the lift-off check and the caller's signals come from one pass over
    /// the solver's state ([`TireRows::outputs_and_tire_forces`], the same values bit for bit
    /// as asking for each). `None` off that path: the step is taken and the caller asks for the
    /// values itself.
    #[inline(always)]
    pub(super) fn grid_step_with<const K: usize>(
        &mut self,
        plan: &Probes<K>,
        seat: usize,
    ) -> Option<[f64; K]> {
        let out = self.grid_step_core(plan, seat);
        if self.extra {
            if self.axes.is_some() {
                self.push_seat_axes();
            }
            if self.trade.is_some() {
                self.push_trade_offs();
            }
        }
        out
    }

    /// The seat's x, y and rotational meters at the new grid point (off the default path).
    #[inline(never)]
    fn push_seat_axes(&mut self) {
        // The meters read pitch and roll and their accelerations only: four rows of the modal
        // form (each equal to the kinematics' element bit for bit), not all 24.
        let idx = [ANGLES[0], ANGLES[1], 16 + ANGLES[0], 16 + ANGLES[1]];
        let v = match &self.coupled {
            None if !self.at_rest() => self.solver.kinematic_set(idx),
            _ => idx.map(|i| self.kinematics().element(i)),
        };
        self.push_angles(v);
    }

    /// The three-axis meters' sample from pitch, roll and their accelerations.
    #[inline]
    fn push_angles(&mut self, v: [f64; 4]) {
        if let Some(m) = self.axes.as_mut() {
            m.push_angles(v);
        }
    }

    /// Starts measuring the seat's x and y (Wd, 1.4) and its roll and pitch (We) from now on,
    /// relative to the tilt now (`seat_axes`); refused for h > 1 ms (one sample per grid point).
    /// Four more meters per internal step: opt-in (docs/performance.md).
    pub fn enable_seat_axes(&mut self) -> Result<(), SimError> {
        let q = self.kinematics().q;
        let m = seat_axes::SeatAxesMeter::new(
            &self.cfg.vehicle,
            self.cfg.step,
            self.cfg.exposure_duration,
            &q,
        )
        .map_err(SimError::Invalid)?;
        self.axes = Some(Box::new(m));
        self.extra = true;
        Ok(())
    }

    /// The seat's three-axis metrics (z from the seat meter), if [`Self::enable_seat_axes`] was
    /// called and the seat is built in.
    pub fn seat_axes(&self) -> Option<seat_axes::SeatAxesMetrics> {
        let z = self.comfort()?.metrics();
        Some(self.axes.as_ref()?.metrics(z))
    }

    /// The seat's x and y meters as periods (see [`seat_axes::SeatAxesMeter::periods`]).
    pub fn seat_axes_meter(&self) -> Option<&seat_axes::SeatAxesMeter> {
        self.axes.as_deref()
    }

    #[inline(always)]
    fn grid_step_core<const K: usize>(
        &mut self,
        plan: &Probes<K>,
        seat: usize,
    ) -> Option<[f64; K]> {
        debug_assert_eq!(plan.idx[seat], SEAT_ACCELERATION);
        if self.coupled.is_some() {
            self.coupled_step();
            return None;
        }
        let substeps = self.comfort.as_ref().is_some_and(|c| c.substeps() > 1);
        if substeps || self.car.speed == 0.0 {
            self.special_step();
            return None;
        }
        let n_next = self.state.n + 1;
        let road = self.road_at(n_next);
        self.solver.step(&Load::road(&road));
        self.state.n = n_next;
        self.state.road = road;
        if self.car.road.is_none() {
            self.state.ext_raw = self.external_heights(n_next);
        }
        match self.solver.probe_values(plan) {
            Some((out, f)) => {
                if let Some(c) = self.comfort.as_mut() {
                    self.state.a_w = c.push(out[seat]);
                }
                let f0 = &self.car.tire_kcf[2];
                let total = [f0[0] + f[0], f0[1] + f[1], f0[2] + f[2], f0[3] + f[3]];
                let t = self.grid_time();
                self.car.lift_off.record(total, t, self.cfg.step);
                Some(out)
            }
            None => {
                if let Some(c) = self.comfort.as_mut() {
                    self.state.a_w = c.push(self.solver.dof_acceleration(Dof::Seat as usize));
                }
                self.record_lift_off();
                None
            }
        }
    }

    /// A grid step off the default path, kept out of line so that the per-step loop stays as
    /// small as before: the standing car, or a meter sampling between grid points (h > 1 ms).
    #[inline(never)]
    fn special_step(&mut self) {
        if self.at_rest() {
            return self.rest_step();
        }
        let n_next = self.state.n + 1;
        let road = self.road_at(n_next);
        match self.comfort.as_mut() {
            Some(c) if c.substeps() > 1 => {
                let k0 = *self.solver.kinematics();
                self.solver.step(&Load::road(&road));
                self.state.a_w =
                    c.push_step(&k0, self.solver.kinematics(), &self.state.road, &road);
            }
            comfort => {
                self.solver.step(&Load::road(&road));
                if let Some(c) = comfort {
                    self.state.a_w = c.push(self.solver.dof_acceleration(Dof::Seat as usize));
                }
            }
        }
        self.state.n = n_next;
        self.state.road = road;
        if self.car.road.is_none() {
            self.state.ext_raw = self.external_heights(n_next);
        }
        self.record_lift_off();
    }

    /// A grid step of the standing car: nothing moves, the meter records zeros.
    fn rest_step(&mut self) {
        self.state.n += 1;
        if let Some(c) = self.comfort.as_mut() {
            for _ in 0..c.substeps() {
                self.state.a_w = c.push(0.0);
            }
        }
        self.record_lift_off();
    }

    /// Total tire forces F0 + dynamic force (N, FR, FL, RR, RL) at the current grid point: the
    /// built-in linear tires', or the external ones set.
    pub fn total_tire_forces(&self) -> [f64; 4] {
        let [kt, ct, f0] = &self.car.tire_kcf;
        if let Some(f) = self.applied_tire_forces(self.grid_time()) {
            return std::array::from_fn(|w| f0[w] + f[w]);
        }
        let road = &self.state.road;
        // The check runs at every internal step: the modal forms give the four forces as four
        // dot products ([`TireRows::tire_forces`]); otherwise the wheels' q and q' alone.
        if self.coupled.is_none() && !self.at_rest() {
            if let Some(f) = self.solver.tire_forces() {
                return std::array::from_fn(|w| f0[w] + f[w]);
            }
        }
        let w0 = Dof::WheelFr as usize;
        let v = match self.coupled.as_ref() {
            Some(_) => {
                let k = self.solver.kinematics();
                std::array::from_fn(|i| k.element(w0 + i % 4 + 8 * (i / 4)))
            }
            None if self.at_rest() => {
                std::array::from_fn(|i| self.rest.element(w0 + i % 4 + 8 * (i / 4)))
            }
            None => self.solver.kinematic_set([
                w0,
                w0 + 1,
                w0 + 2,
                w0 + 3,
                8 + w0,
                9 + w0,
                10 + w0,
                11 + w0,
            ]),
        };
        std::array::from_fn(|w| {
            f0[w] + kt[w] * (road.z[w] - v[w]) + ct[w] * (road.zdot[w] - v[4 + w])
        })
    }

    fn record_lift_off(&mut self) {
        let f = self.total_tire_forces();
        let t = self.grid_time();
        self.car.lift_off.record(f, t, self.cfg.step);
    }

    /// Lift-off statistics of the tires since the start (total force below zero).
    pub fn lift_off(&self) -> &LiftOff {
        &self.car.lift_off
    }

    /// One internal step of a coupled run: the solver on the road and the external ports'
    /// generalised forces.
    fn coupled_step(&mut self) {
        let n_next = self.state.n + 1;
        let t = self.state.t0 + n_next as f64 * self.cfg.step;
        let road = self.road_at(n_next);
        let Some(c) = self.coupled.as_ref() else {
            return;
        };
        let k0 = *self.solver.kinematics();
        let f = c.generalised_forces(t);
        self.solver.step(&Load::with_force(&road, &f));
        let k = self.solver.kinematics();
        if let Some(cm) = self.comfort.as_mut() {
            self.state.a_w = if cm.substeps() > 1 {
                cm.push_step(&k0, k, &self.state.road, &road)
            } else {
                cm.push(k.qdd[Dof::Seat as usize])
            };
        }
        self.state.n = n_next;
        self.state.road = road;
        if self.car.road.is_none() {
            self.state.ext_raw = self.external_heights(n_next);
        }
        self.record_lift_off();
    }

    /// Which subsystems are external.
    pub fn coupling(&self) -> Coupling {
        self.coupled
            .as_ref()
            .map_or(Coupling::default(), |c| c.coupling)
    }

    /// Sets the external forces at the current communication time, with their time derivatives
    /// (zeros hold them): the seat force on the body at the mount point (N, positive up) and the
    /// total tire forces on the wheels FR, FL, RR, RL (N, positive up, i.e. in compression; the
    /// static loads of [`static_tire_loads`] are subtracted). Values for built-in ports are ignored.
    pub fn set_force_inputs(
        &mut self,
        seat: (f64, f64),
        tires: ([f64; 4], [f64; 4]),
    ) -> Result<(), SimError> {
        let all = [seat.0, seat.1].into_iter().chain(tires.0).chain(tires.1);
        if let Some(bad) = all.into_iter().find(|x| !x.is_finite()) {
            return Err(SimError::Invalid(format!(
                "external force input {bad} is invalid: forces and their rates must be finite"
            )));
        }
        let t = self.state.t_comm;
        if let Some(c) = self.coupled.as_mut() {
            c.forces
                .update(t, seat, (Vec4::from(tires.0), Vec4::from(tires.1)));
            if c.extrapolate {
                c.forces.estimate_rates();
            }
        }
        Ok(())
    }

    /// With `on`, force rates the host does not give (zero) are estimated from the forces set at
    /// the last two communication points, a first-order hold for hosts that pass values only
    /// (libcosim, ecos): the coupling error of a held force is O(H), of the estimate O(H²).
    /// Off (the default) they are held. No effect without external ports.
    pub fn set_force_extrapolation(&mut self, on: bool) {
        if let Some(c) = self.coupled.as_mut() {
            c.extrapolate = on;
        }
    }

    /// The static tire loads (N) the external tire forces are measured against.
    pub fn static_tire_loads(&self) -> [f64; 4] {
        static_tire_loads(&self.cfg.vehicle)
    }

    /// The dynamic tire forces (external force minus static load, N) applied at the current grid
    /// point when the tires are external.
    pub(crate) fn applied_tire_forces(&self, t: f64) -> Option<Vec4> {
        let c = self.coupled.as_ref()?;
        (c.coupling.tires == Port::External).then(|| c.forces.tire_forces(t, &c.f_static).0)
    }

    /// Rates of the external tire forces (their input derivatives), with external tires.
    pub(crate) fn applied_tire_force_rates(&self) -> Option<Vec4> {
        let c = self.coupled.as_ref()?;
        (c.coupling.tires == Port::External).then_some(c.forces.tires_rate)
    }

    fn distance_at(&self, n: u64) -> f64 {
        let s = &self.state;
        s.x_base + self.car.speed * (n - s.n_base) as f64 * self.cfg.step
    }

    /// Road under the four wheels at grid step `n`.
    #[inline(always)]
    fn road_at(&mut self, n: u64) -> RoadSample {
        let s = &self.state;
        let v = self.car.speed;
        match self.car.road.as_mut() {
            Some(road) => {
                let x = s.x_base + v * (n - s.n_base) as f64 * self.cfg.step;
                let (z, zdot) = road.wheels(x, self.cfg.vehicle.wheelbase(), v);
                RoadSample {
                    z: Vec4::from(z),
                    zdot: Vec4::from(zdot),
                }
            }
            None => {
                // A height with a rate is used as given. A held height (no rate) is a staircase
                // S(t); every solver sees it smoothed by two box filters of one step h (a 2h
                // triangle), whose value and rate at t_n are exactly (S_{n-1} + S_n) / 2 and
                // (S_n - S_{n-1}) / h: consistent with each other (both delayed by h), so the tire
                // damping acts on each jump of S as the impulse c_t dz it is, in all three solvers
                // (README-fmu.md, "Road inputs").
                let raw = self.external_heights(n);
                let (prev, h) = (s.ext_raw, self.cfg.step);
                let mut road = RoadSample {
                    z: raw,
                    zdot: self.car.ext_zdot,
                };
                for i in 0..4 {
                    if self.car.ext_zdot[i] == 0.0 {
                        road.z[i] = 0.5 * (prev[i] + raw[i]);
                        road.zdot[i] = (raw[i] - prev[i]) / h;
                    }
                }
                road
            }
        }
    }

    /// The external road heights set, extrapolated with their rates to grid step `n`.
    fn external_heights(&self, n: u64) -> Vec4 {
        let s = &self.state;
        let t = s.t0 + n as f64 * self.cfg.step;
        self.car.ext_z + self.car.ext_zdot * (t - s.ext_t)
    }

    /// Whether every value [`Self::outputs`] is computed from (the solver's state, the road
    /// under the wheels, the meters' accumulators) is finite and, as sums of squares are,
    /// below 1.3e154 in magnitude: then every output is finite. One pass over the state, no
    /// outputs built: the FMU's divergence check after each step.
    pub fn is_finite(&self) -> bool {
        let kin = match &self.coupled {
            None if self.at_rest() => self.rest.norm2(),
            _ => self.solver.state_norm2(),
        };
        let (road, a_w) = (&self.state.road, self.state.a_w);
        (kin + road.z.norm_squared() + road.zdot.norm_squared() + a_w * a_w).is_finite()
            && self.comfort.as_ref().is_none_or(SampledMeter::is_finite)
            && self.axes.as_ref().is_none_or(|a| a.is_finite())
            && self.trade.as_ref().is_none_or(|t| t.is_finite())
    }

    /// Outputs at the last communication point.
    pub fn outputs(&self) -> Outputs {
        let r = self.state.t_comm - self.grid_time();
        Outputs::evaluate(self, r.max(0.0))
    }

    /// Time derivatives of the outputs where the model knows them (displacements → velocities,
    /// velocities → accelerations, road heights → road rates), NaN where it does not.
    pub fn output_derivatives(&mut self) -> Outputs {
        let road_acc = self.road_acceleration();
        Outputs::derivatives(self, road_acc)
    }

    /// Vertical road accelerations under FR, FL, RR, RL at the current grid point (m/s²): the
    /// built-in road's v² d²z/dx² (speed constant over a step); 0 for external road inputs, which
    /// are linear between communication points.
    pub fn road_acceleration(&mut self) -> Vec4 {
        let x = self.distance_at(self.state.n);
        let (wb, v) = (self.cfg.vehicle.wheelbase(), self.car.speed);
        self.car.road.as_mut().map_or(Vec4::zeros(), |r| {
            Vec4::from(r.wheel_accelerations(x, wb, v))
        })
    }

    /// Why the internal step is too coarse for this run (see [`resolution_warning`]: the solver's
    /// resolution of the fastest mode, the road's sampling at the current speed), or `None`.
    pub fn step_warning(&self) -> Option<String> {
        let f_max = self.natural_frequencies.iter().copied().fold(0.0, f64::max);
        let road_f = match &self.cfg.road {
            RoadSource::Builtin(spec) => spec.n_max * self.car.speed.abs(),
            // A measured profile holds nothing above the Nyquist wavenumber of its mean spacing.
            RoadSource::Measured(m) => {
                let (x0, x1) = m.span();
                0.5 * (m.len() - 1) as f64 / (x1 - x0) * self.car.speed.abs()
            }
            RoadSource::External => 0.0,
        };
        resolution_warning(self.cfg.solver, self.cfg.step, f_max, road_f)
    }

    /// Undamped natural frequencies (Hz) of the configured vehicle.
    pub fn natural_frequencies(&self) -> [f64; 8] {
        self.natural_frequencies
    }

    /// Central-difference stability limit (s) of the equations integrated (the configured vehicle,
    /// without the elements an external seat or external tires replace); with nonlinear elements,
    /// the limit of their stiffest configuration (`nonlinear.rs`, docs/domain.md section 6).
    pub fn cfd_max_step(&self) -> f64 {
        self.cfd_max_step
    }

    /// The comfort evaluation of the seat acceleration so far, at the meter's own rate (h / k <=
    /// 1 ms, see [`SampledMeter`]); `None` with an external seat.
    pub fn comfort(&self) -> Option<&AxisMeter> {
        self.comfort.as_ref().map(SampledMeter::comfort)
    }

    /// The seat meter (its sample rate and between-step evaluation); `None` with an external seat.
    pub fn seat_meter(&self) -> Option<&SampledMeter> {
        self.comfort.as_ref()
    }

    /// Internal steps taken since the start.
    pub fn grid_steps(&self) -> u64 {
        self.state.n
    }

    /// Current kinematics at the grid point.
    pub fn kinematics(&self) -> &crate::solver::Kinematics {
        match &self.coupled {
            None if self.at_rest() => &self.rest,
            _ => self.solver.kinematics(),
        }
    }

    /// The road sample at the current grid point.
    pub fn road_sample(&self) -> &RoadSample {
        &self.state.road
    }

    /// Current Wk-weighted seat acceleration (m/s²).
    pub fn weighted_seat_acceleration(&self) -> f64 {
        self.state.a_w
    }
}
