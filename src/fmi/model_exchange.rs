//! One instance under FMI 2.0 Model Exchange, for every model with a continuous-time form: the
//! host integrates the model's states with its own solver. The same variable table and values
//! as the Co-Simulation instance; no physics here.
//!
//! [`ModelExchange<M>`] is the FMI part, the same for every model (state machine, value lookup, the
//! state vector, time, FMU states); [`MeModel`] is what differs (FullCar: [`FullCarMe`] on
//! [`crate::sim::continuous`]; Seat and Tire: `super::companions`). States are the table's
//! `state.*` Local variables at `M::STATE_FIRST` + i, their derivatives `der(state.*)` at
//! `M::DERIVATIVE_FIRST` + i; event indicators, if the model has any, are
//! `MeCapabilities::number_of_event_indicators` functions of the states and inputs whose sign
//! changes where the right-hand side has a kink (the Seat's end stop, the Tire's lift-off), so
//! that the host's integrator stops there instead of stepping over it.

use super::fmu_state;
use super::fullcar::{config, coupling, Calculated, FullCar, ME_COUPLING, ME_TRADE_OFFS};
use super::fullcar_table::{fullcar_output, Signal};
use super::host::Host;
use super::instance::{Driver, EventUpdate};
use super::model::{FmuModel, Ignored, Value, Values, Warnings};
use super::schema::{Capabilities, Causality, MeCapabilities, ModelInfo, VarType, Variable};
use super::state::State;
use super::{vr, FULLCAR_INFO};
use crate::model::matrices::Vec4;
use crate::num::Num;
use crate::sim::continuous::{ContinuousCar, N_STATES};
use crate::snapshot::{take, Snapshot};
use std::any::Any;

/// A model in the continuous-time form Model Exchange integrates: ẋ = f(x, u) with outputs
/// y = g(t, x, u), event indicators, and what is sampled at completed integrator steps. The
/// inputs u are the table's values ([`MeModel::apply`]); the states x are the instance's.
pub trait MeModel: Clone + Send + Snapshot + 'static {
    /// What [`MeModel::calculated`] computes from the parameters alone (FullCar's calculated
    /// parameters), cached by the instance until a parameter changes.
    type Calculated: Clone + Send;
    /// Value reference of state 0 (`state.*`).
    const STATE_FIRST: u32;
    /// Value reference of the derivative of state 0 (`der(state.*)`).
    const DERIVATIVE_FIRST: u32;
    /// Number of continuous states.
    const N_STATES: usize;
    /// Value reference of state `i` (the states may lie in more than one range).
    fn state_vr(i: usize) -> u32 {
        Self::STATE_FIRST + i as u32
    }
    /// Value reference of the derivative of state `i`.
    fn derivative_vr(i: usize) -> u32 {
        Self::DERIVATIVE_FIRST + i as u32
    }
    /// The interface (its `model_exchange` is `Some`).
    fn info() -> &'static ModelInfo;
    /// The model from the parameter values, or why they do not form one under Model Exchange.
    fn build(values: &Values) -> Result<Self, String>;
    /// Takes the inputs from `values` (checked when set; a failure is a model inconsistency).
    fn apply(&mut self, values: &Values) -> Result<(), String>;
    /// The start state at `t0` (clears what completed steps recorded).
    fn start(&mut self, t0: f64) -> Vec<f64>;
    /// ẋ at state `x` with the inputs applied.
    fn derivatives(&mut self, x: &[f64], dx: &mut [f64]);
    /// The event indicators at state `x` (`number_of_event_indicators` of them).
    fn event_indicators(&mut self, x: &[f64], out: &mut [f64]) {
        let _ = (x, out);
    }
    /// Output `vr` of type `ty` at time `t`, state `x` (None: not an output of the model).
    fn output(&mut self, ty: VarType, vr: u32, t: f64, x: &[f64]) -> Option<Value>;
    /// Records a completed integrator step (sampled statistics); queues a warning if it has one.
    fn completed_step(&mut self, t: f64, x: &[f64], warnings: &mut Warnings);
    /// Records an event at time `t` (the host located a sign change of an indicator).
    fn event(&mut self, t: f64, x: &[f64]) {
        let _ = (t, x);
    }
    /// Typical state magnitudes (FMI nominals).
    fn nominals(&self) -> Vec<f64>;
    /// The parameter-only quantities (calculated parameters).
    fn calculated(values: &Values) -> Result<Self::Calculated, String>;
    /// Calculated parameter `vr` of `c`.
    fn calculated_value(c: &Self::Calculated, vr: u32) -> Option<f64>;
    /// J v of the derivatives along the states `v` and the inputs `inputs` (value reference,
    /// direction), if the model provides directional derivatives.
    fn directional(
        &mut self,
        x: &[f64],
        v: &[f64],
        inputs: &[(u32, f64)],
        out: &mut [f64],
    ) -> Result<(), String> {
        let _ = (x, v, inputs, out);
        Err(format!(
            "{} provides no directional derivatives under Model Exchange",
            Self::info().model_name
        ))
    }
    /// Value checks beyond the table's ranges (as the Co-Simulation model's).
    fn check(var: &Variable, value: &Value) -> Result<(), String>;
    /// Why setting `var` to `value` has no effect under Model Exchange (a warning when a signal
    /// the host feeds is dropped, a note for a parameter of the Co-Simulation only), or `None`.
    fn input_ignored(values: &Values, var: &Variable, value: &Value) -> Option<Ignored>;
}

/// Model Exchange of model `M`, one of the two ways of driving an
/// [`Instance`](super::instance::Instance) (fmuType fmi2ModelExchange): the host integrates the
/// states this driver holds.
#[derive(Clone)]
pub struct ModelExchange<M: MeModel> {
    model: Option<M>,
    /// The parameter-only quantities, built when first read.
    calculated: Option<M::Calculated>,
    x: Vec<f64>,
    time: f64,
}

/// Format tag of a serialized Model Exchange FMU state (the Co-Simulation one is
/// `fmu_state`'s): the last byte is the layout version.
const ME_MAGIC: &[u8; 8] = b"FMI2MES1";

/// What an FMU state of a Model Exchange instance holds (the whole instance but its logger).
struct Saved<M: MeModel> {
    host: Host,
    driver: ModelExchange<M>,
}

impl<M: MeModel> ModelExchange<M> {
    /// The driver of a fresh instance (no model yet).
    pub(super) fn new() -> Self {
        Self {
            model: None,
            calculated: None,
            x: vec![0.0; M::N_STATES],
            time: 0.0,
        }
    }

    fn me() -> MeCapabilities {
        M::info()
            .model_exchange
            .expect("a Model Exchange model declares <ModelExchange>")
    }

    /// The model from the parameters set so far, started at the start time with the inputs set
    /// so far (before initialization ends every read rebuilds from the current values).
    fn model(&mut self, host: &mut Host) -> Result<&mut M, String> {
        if self.model.is_none() {
            let mut m = M::build(&host.values)?;
            m.apply(&host.values)?;
            self.x = m.start(host.start_time);
            self.time = host.start_time;
            self.model = Some(m);
            host.inputs_dirty = false;
        }
        if host.inputs_dirty {
            let initialized = host.initialized();
            let m = self.model.as_mut().expect("built above");
            m.apply(&host.values)?;
            if !initialized {
                // Initialization: the start state is the equilibrium on the inputs set so far.
                self.x = m.start(host.start_time);
            }
            host.inputs_dirty = false;
        }
        Ok(self.model.as_mut().expect("built above"))
    }

    fn derivatives(&mut self, host: &mut Host) -> Result<Vec<f64>, String> {
        let x = std::mem::take(&mut self.x);
        let mut dx = vec![0.0; M::N_STATES];
        let r = self.model(host).map(|m| m.derivatives(&x, &mut dx));
        self.x = x;
        r?;
        if let Some(i) = dx.iter().position(|d| !d.is_finite()) {
            return Err(format!(
                "der({}) = {} at t = {} s is not finite (states diverged or out of range)",
                state_name::<M>(i),
                Num(dx[i]),
                Num(self.time)
            ));
        }
        Ok(dx)
    }

    /// Runs `f` on the model with the time and the states.
    fn with_model<T>(
        &mut self,
        host: &mut Host,
        f: impl FnOnce(&mut M, f64, &[f64]) -> T,
    ) -> Result<T, String> {
        let x = std::mem::take(&mut self.x);
        let t = self.time;
        let r = self.model(host).map(|m| f(m, t, &x));
        self.x = x;
        r
    }

    /// The name of Real variable `r`, for messages about a value reference that does not fit.
    fn real_name(host: &Host, r: u32) -> &'static str {
        let values = &host.values;
        values
            .position(VarType::Real, r)
            .map_or("an unknown value reference", |i| values.variable(i).name)
    }

    /// The index of a state value reference in the state vector.
    fn state_index(&self, r: u32) -> Option<usize> {
        (0..M::N_STATES).find(|&i| M::state_vr(i) == r)
    }

    /// The index of a derivative value reference in the state vector.
    fn derivative_index(&self, r: u32) -> Option<usize> {
        (0..M::N_STATES).find(|&i| M::derivative_vr(i) == r)
    }
}

/// The name of state `i` of `M` (from the variable table).
fn state_name<M: MeModel>(i: usize) -> &'static str {
    M::info()
        .variables
        .iter()
        .find(|v| v.ty == VarType::Real && v.vr == M::state_vr(i))
        .map_or("?", |v| v.name)
}

/// The state-vector length a host passed (`nx`, FMI 3.0's `nContinuousStates`; the boundary
/// names the function).
fn check_len<M: MeModel>(n: usize) -> Result<(), String> {
    if n == M::N_STATES {
        Ok(())
    } else {
        Err(format!(
            "nx = {n}, but {} has {} continuous states",
            M::info().model_name,
            M::N_STATES
        ))
    }
}

/// FullCar in continuous time ([`ContinuousCar`]) with the built-in seat and tires.
#[derive(Clone)]
pub struct FullCarMe {
    car: ContinuousCar,
    /// Whether the first lift-off of the linear tire was reported.
    warned_lift_off: bool,
}

impl Snapshot for FullCarMe {
    fn save(&self, out: &mut Vec<f64>) {
        self.car.save(out);
        out.push(f64::from(u8::from(self.warned_lift_off)));
    }

    fn load(&mut self, input: &mut &[f64]) -> Result<(), crate::snapshot::SnapshotError> {
        let mut next = self.clone();
        next.car.load(input)?;
        let w = crate::snapshot::take(input, 1, "lift-off warning flag")?[0];
        next.warned_lift_off = match w {
            0.0 => false,
            1.0 => true,
            _ => {
                return Err(crate::snapshot::SnapshotError(format!(
                    "lift-off warning flag {} is not 0 or 1",
                    Num(w)
                )))
            }
        };
        *self = next;
        Ok(())
    }
}

impl MeModel for FullCarMe {
    type Calculated = Calculated;
    const STATE_FIRST: u32 = vr::STATE_FIRST;
    const DERIVATIVE_FIRST: u32 = vr::DERIVATIVE_FIRST;
    const N_STATES: usize = N_STATES;

    fn state_vr(i: usize) -> u32 {
        vr::state(i)
    }

    fn derivative_vr(i: usize) -> u32 {
        vr::derivative(i)
    }

    fn info() -> &'static ModelInfo {
        &FULLCAR_INFO
    }

    fn build(values: &Values) -> Result<Self, String> {
        let c = coupling(values)?;
        if !c.is_builtin() {
            return Err(ME_COUPLING.into());
        }
        if values.integer(vr::TRADE_OFFS) == 1 {
            return Err(ME_TRADE_OFFS.into());
        }
        let mut car = ContinuousCar::new(&config(values)?).map_err(|e| e.to_string())?;
        if values.integer(vr::SEAT_AXES) == 1 {
            car.enable_seat_axes();
        }
        Ok(Self {
            car,
            warned_lift_off: false,
        })
    }

    fn apply(&mut self, values: &Values) -> Result<(), String> {
        let car = &mut self.car;
        car.set_speed(values.real(vr::SPEED))
            .map_err(|e| e.to_string())?;
        if !car.builtin_road() {
            let z = std::array::from_fn(|i| values.real(vr::ROAD_Z_FIRST + i as u32));
            let v = std::array::from_fn(|i| values.real(vr::ROAD_V_FIRST + i as u32));
            car.set_road_inputs(z, v).map_err(|e| e.to_string())?;
        }
        Ok(())
    }

    fn start(&mut self, t0: f64) -> Vec<f64> {
        self.car.start(t0).to_vec()
    }

    fn derivatives(&mut self, x: &[f64], dx: &mut [f64]) {
        self.car.derivatives(x, dx);
    }

    /// The nonlinear elements' switching functions (`super::fullcar_events`; 1 where unused).
    fn event_indicators(&mut self, x: &[f64], out: &mut [f64]) {
        self.car.event_indicators(x, out);
    }

    fn output(&mut self, ty: VarType, r: u32, t: f64, x: &[f64]) -> Option<Value> {
        // The run statistics the Co-Simulation reads from its simulator come from the
        // completed integrator steps here (the same LiftOff).
        let car = &mut self.car;
        Some(match fullcar_output(ty, r)?.read {
            Signal::Count(f) => Value::Integer(f(car.lift_off())),
            Signal::Run(f, _) => Value::Real(f(car.lift_off())),
            Signal::Field(f) => Value::Real(f(&car.outputs(t, x))),
            // Not measured under Model Exchange (seat.trade_offs = 1 is refused): 0, valid 0.
            Signal::Trade(_) => Value::Real(0.0),
        })
    }

    fn completed_step(&mut self, t: f64, x: &[f64], warnings: &mut Warnings) {
        self.car.completed_step(t, x);
        // The first lift-off of a linear tire, said once per instance.
        if !self.warned_lift_off {
            if let Some(w) = self.car.lift_off().warning() {
                self.warned_lift_off = true;
                warnings.push(w);
            }
        }
    }

    fn nominals(&self) -> Vec<f64> {
        ContinuousCar::nominals().to_vec()
    }

    fn calculated(values: &Values) -> Result<Calculated, String> {
        Calculated::of_parameters(values)
    }

    fn calculated_value(c: &Calculated, r: u32) -> Option<f64> {
        c.real(r)
    }

    /// Exact directional derivatives of the state derivatives with respect to states, `speed`
    /// and the road inputs `road.z_*`, from the matrices of paper eq. 10, the Wk state space and
    /// the road's slope ([`ContinuousCar::directional`]).
    fn directional(
        &mut self,
        x: &[f64],
        v: &[f64],
        inputs: &[(u32, f64)],
        out: &mut [f64],
    ) -> Result<(), String> {
        let (mut d_speed, mut d_road) = (0.0, Vec4::zeros());
        let road_z = vr::ROAD_Z;
        for &(r, dv) in inputs {
            match r {
                r if r == vr::SPEED => d_speed += dv,
                r if road_z.contains(&r) => d_road[(r - vr::ROAD_Z_FIRST) as usize] += dv,
                r => {
                    let name = FULLCAR_INFO
                        .variables
                        .iter()
                        .find(|v| v.ty == VarType::Real && v.vr == r)
                        .map_or("an unknown value reference", |v| v.name);
                    return Err(format!(
                        "known {r} ({name}) is not a known of the derivatives: use the states \
                         (value references {}..{} and {}..{}), speed or road.z_*",
                        vr::STATES.start,
                        vr::STATES.end - 1,
                        vr::AXIS_STATES.start,
                        vr::AXIS_STATES.end - 1
                    ));
                }
            }
        }
        self.car.directional(x, v, d_speed, &d_road, out);
        Ok(())
    }

    fn check(var: &Variable, value: &Value) -> Result<(), String> {
        <FullCar as FmuModel>::check(var, value)
    }

    /// Why setting `var` has no effect (a road height or rate under the built-in road), or
    /// `None`; the road rates road.v_* are Model Exchange's own inputs.
    fn input_ignored(values: &Values, var: &Variable, v: &Value) -> Option<Ignored> {
        let nonzero = matches!(v, Value::Real(x) if *x != 0.0);
        if vr::ROAD_V.contains(&var.vr) {
            return (nonzero && values.integer(vr::ROAD_SOURCE) != 0).then(|| {
                Ignored::Warning(format!(
                    "{} = {v} is ignored: road.source = 1, the built-in road drives the wheels \
                     (warned once per instance)",
                    var.name
                ))
            });
        }
        FullCar::input_ignored(values, var, v).map(Ignored::Warning)
    }
}

impl<M: MeModel> Driver for ModelExchange<M> {
    fn read_real(&mut self, host: &mut Host, r: u32) -> Result<f64, String> {
        let i = host.position(VarType::Real, r)?;
        let var = host.values.variable(i);
        let value = match var.causality {
            Causality::Parameter | Causality::Input => match host.values.at(i) {
                Value::Real(x) => return Ok(*x),
                _ => unreachable!("Real variables hold Reals"),
            },
            Causality::CalculatedParameter => {
                if self.calculated.is_none() {
                    self.calculated = Some(M::calculated(&host.values)?);
                }
                self.calculated
                    .as_ref()
                    .and_then(|c| M::calculated_value(c, r))
            }
            Causality::Local if self.state_index(r).is_some() => {
                self.model(host)?;
                self.state_index(r).map(|k| self.x[k])
            }
            Causality::Local if self.derivative_index(r).is_some() => {
                let k = self.derivative_index(r).expect("checked");
                Some(self.derivatives(host)?[k])
            }
            Causality::Local => None,
            Causality::Independent => Some(self.time),
            Causality::Output => self
                .with_model(host, |m, t, x| m.output(VarType::Real, r, t, x))?
                .and_then(|v| match v {
                    Value::Real(x) => Some(x),
                    _ => None,
                }),
        };
        let x = value.ok_or_else(|| format!("{} is not provided by the model", var.name))?;
        if !x.is_finite() {
            return Err(format!(
                "{} = {} at t = {} s is not finite (states diverged or out of range)",
                var.name,
                Num(x),
                Num(self.time)
            ));
        }
        Ok(x)
    }

    fn read(&mut self, host: &mut Host, ty: VarType, r: u32) -> Result<Value, String> {
        match ty {
            VarType::Real => self.read_real(host, r).map(Value::Real),
            _ => {
                let i = host.position(ty, r)?;
                let var = host.values.variable(i);
                match var.causality {
                    Causality::Output => self
                        .with_model(host, |m, t, x| m.output(ty, r, t, x))?
                        .ok_or_else(|| format!("{} is not provided by the model", var.name)),
                    Causality::Local | Causality::CalculatedParameter => {
                        Err(format!("{} is not provided by the model", var.name))
                    }
                    _ => Ok(host.values.at(i).clone()),
                }
            }
        }
    }

    /// `<ModelExchange>`'s flags.
    fn capabilities(&self, _info: &'static ModelInfo) -> Capabilities {
        let me = Self::me();
        Capabilities {
            can_get_and_set_fmu_state: me.can_get_and_set_fmu_state,
            can_serialize_fmu_state: me.can_serialize_fmu_state,
            provides_directional_derivative: me.provides_directional_derivative,
            can_interpolate_inputs: false,
            ..M::info().capabilities
        }
    }

    fn setup_experiment(
        &mut self,
        host: &mut Host,
        start: f64,
        stop: Option<f64>,
    ) -> Result<(), String> {
        host.setup_experiment(start, stop)?;
        self.time = start;
        self.model = None;
        Ok(())
    }

    fn exit_initialization_mode(&mut self, host: &mut Host) -> Result<(), String> {
        host.inputs_dirty = true;
        self.model(host)?;
        let m = self.model.as_mut().expect("built");
        self.x = m.start(host.start_time);
        self.time = host.start_time;
        // The calculated parameters are fixed from here: those of the values at this point.
        if self.calculated.is_none() {
            self.calculated = M::calculated(&host.values).ok();
        }
        host.state = State::EventMode;
        host.log.debug("logSolver", || {
            format!("Model Exchange initialized at t = {}", host.start_time)
        });
        Ok(())
    }

    fn reset(&mut self) {
        *self = Self::new();
    }

    fn set(
        &mut self,
        host: &mut Host,
        ty: VarType,
        vrs: &[u32],
        values: Vec<Value>,
    ) -> Result<(), String> {
        let (model, calculated) = (&mut self.model, &mut self.calculated);
        let initialized = host.initialized();
        host.set(ty, vrs, values, M::check, M::input_ignored, |values, i| {
            match values.variable(i).causality {
                // The models built from the old parameters no longer fit.
                Causality::Parameter => {
                    *model = None;
                    *calculated = None;
                }
                // Calculated parameters may follow an input (FullCar's expected.* the speed)
                // until initialization ends.
                Causality::Input if !initialized => *calculated = None,
                _ => {}
            }
        })
    }

    fn set_real_input_derivatives(
        &mut self,
        _host: &mut Host,
        _vrs: &[u32],
        _orders: &[i32],
        _values: &[f64],
    ) -> Result<(), String> {
        Err(
            "fmi2SetRealInputDerivatives is a Co-Simulation function; under Model Exchange the \
             host sets the inputs at every time it evaluates"
                .into(),
        )
    }

    fn get_real_output_derivatives(
        &mut self,
        _host: &mut Host,
        _vrs: &[u32],
        _orders: &[i32],
        _out: &mut [f64],
    ) -> Result<(), String> {
        Err("fmi2GetRealOutputDerivatives is a Co-Simulation function".into())
    }

    fn do_step(&mut self, _host: &mut Host, _t: f64, _h: f64) -> Result<(), String> {
        Err("fmi2DoStep is a Co-Simulation function".into())
    }

    fn last_successful_time(&self) -> f64 {
        self.time
    }

    fn save(&self, host: &Host) -> Box<dyn Any + Send> {
        Box::new(Saved {
            host: host.clone(),
            driver: self.clone(),
        })
    }

    fn restore(&mut self, host: &mut Host, saved: &(dyn Any + Send)) -> Result<(), String> {
        let s = saved
            .downcast_ref::<Saved<M>>()
            .ok_or("the FMU state belongs to another model or interface")?;
        let log = host.log.clone();
        *host = s.host.clone();
        host.log = log;
        *self = s.driver.clone();
        Ok(())
    }

    /// The byte form (see [`ME_MAGIC`]): FMI state, time, start and stop time, flags, the
    /// table's values, the states, the model's dynamic snapshot.
    fn serialize(&self, saved: &(dyn Any + Send)) -> Result<Vec<u8>, String> {
        let s = saved
            .downcast_ref::<Saved<M>>()
            .ok_or("the FMU state belongs to another model or interface")?;
        let (i, h) = (&s.driver, &s.host);
        let b = |x: bool| f64::from(u8::from(x));
        let mut f = vec![
            f64::from(h.state.code()),
            i.time,
            h.start_time,
            h.stop_time.unwrap_or(0.0),
            b(h.stop_time.is_some()),
            b(h.inputs_dirty),
            b(h.warned_ignored_input),
            b(i.model.is_some()),
        ];
        fmu_state::push_values(&h.values, &mut f);
        f.extend_from_slice(&i.x);
        if let Some(m) = &i.model {
            m.save(&mut f);
        }
        Ok(fmu_state::frame(ME_MAGIC, M::info(), &f))
    }

    /// Parses [`Self::serialize`]'s byte form: untrusted input, so every value passes the checks
    /// of the function that would have set it (fmi2SetXXX, fmi2SetContinuousStates) and the
    /// model's structure is rebuilt from the stored parameters before its dynamic state loads.
    fn deserialize(&self, host: &Host, bytes: &[u8]) -> Result<Box<dyn Any + Send>, String> {
        let bad = |m: &str| format!("serialized FMU state rejected: {m}");
        if bytes.len() >= 8 && bytes[..4] == *b"FMI2" && bytes[..8] != *ME_MAGIC {
            return Err(bad(
                "it is a Co-Simulation FMU state; this instance is of fmuType fmi2ModelExchange",
            ));
        }
        let f = fmu_state::unframe(ME_MAGIC, M::info(), bytes, bad)?;
        let mut input: &[f64] = &f;
        let e = |e: crate::snapshot::SnapshotError| bad(&e.to_string());
        let head = take(&mut input, 8, "header").map_err(e)?;
        let flag = |x: f64, what: &str| match x {
            0.0 => Ok(false),
            1.0 => Ok(true),
            _ => Err(bad(&format!("{what} = {} is not a flag", Num(x)))),
        };
        let state = Some(head[0])
            .filter(|c| c.fract() == 0.0 && (0.0..=f64::from(u16::MAX)).contains(c))
            .and_then(|c| State::from_code(c as u32))
            .filter(|s| {
                matches!(
                    s,
                    State::Instantiated
                        | State::InitializationMode
                        | State::EventMode
                        | State::ContinuousTimeMode
                        | State::Terminated
                )
            })
            .ok_or_else(|| {
                bad(&format!(
                    "FMI state code {} is not a Model Exchange state this FMU can be in",
                    Num(head[0])
                ))
            })?;
        if let Some(x) = head[1..4].iter().find(|x| !x.is_finite()) {
            return Err(bad(&format!("a time ({}) is not finite", Num(*x))));
        }
        let (time, start_time) = (head[1], head[2]);
        let stop_time = flag(head[4], "stop flag")?.then_some(head[3]);
        if stop_time.is_some_and(|s| s < start_time) {
            return Err(bad("the stop time is before the start time"));
        }
        let inputs_dirty = flag(head[5], "inputs flag")?;
        let warned = flag(head[6], "warning flag")?;
        let has_model = flag(head[7], "model flag")?;
        let initialized = matches!(
            state,
            State::EventMode | State::ContinuousTimeMode | State::Terminated
        );
        if initialized && !has_model {
            return Err(bad(&format!("state {state:?} without a model")));
        }
        let values = fmu_state::take_values(M::info(), &mut input, M::check, bad)?;
        let x = take(&mut input, M::N_STATES, "continuous states").map_err(e)?;
        if let Some(k) = x.iter().position(|v| !v.is_finite()) {
            return Err(bad(&format!(
                "{} = {} is not finite",
                state_name::<M>(k),
                Num(x[k])
            )));
        }
        let model = if has_model {
            let mut m = M::build(&values).map_err(|m| bad(&m))?;
            m.apply(&values).map_err(|m| bad(&m))?;
            m.load(&mut input).map_err(e)?;
            Some(m)
        } else {
            None
        };
        if !input.is_empty() {
            return Err(bad(&format!("{} values left over", input.len())));
        }
        let host = Host {
            log: host.log.clone(),
            state,
            values,
            start_time,
            stop_time,
            inputs_dirty,
            resources: host.resources.clone(),
            warned_ignored_input: warned,
            warnings: Warnings::default(),
        };
        Ok(Box::new(Saved::<M> {
            host,
            driver: Self {
                model,
                calculated: None,
                x: x.to_vec(),
                time,
            },
        }))
    }

    fn enter_event_mode(&mut self, host: &mut Host) -> Result<(), String> {
        host.state = State::EventMode;
        Ok(())
    }

    /// The event iteration: the model records the event (e.g. the Tire's lift-off count); no
    /// discrete state changes the states or the equations, so nothing is iterated.
    fn new_discrete_states(&mut self, host: &mut Host) -> Result<EventUpdate, String> {
        if host.initialized() {
            self.with_model(host, |m, t, x| m.event(t, x))?;
        }
        Ok(EventUpdate::default())
    }

    fn enter_continuous_time_mode(&mut self, host: &mut Host) -> Result<(), String> {
        host.state = State::ContinuousTimeMode;
        Ok(())
    }

    fn completed_integrator_step(&mut self, host: &mut Host) -> Result<(), String> {
        let mut warnings = Warnings::default();
        self.with_model(host, |m, t, x| m.completed_step(t, x, &mut warnings))?;
        for w in warnings.take() {
            host.warnings.push(w);
        }
        Ok(())
    }

    fn set_time(&mut self, _host: &mut Host, t: f64) -> Result<(), String> {
        if !t.is_finite() {
            return Err(format!("time = {} is not finite", Num(t)));
        }
        // No check against stopTime: variable-step integrators evaluate past their output times
        // (and the model is defined beyond them).
        self.time = t;
        Ok(())
    }

    fn set_continuous_states(&mut self, _host: &mut Host, x: &[f64]) -> Result<(), String> {
        check_len::<M>(x.len())?;
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            return Err(format!(
                "{} = {} is invalid: states must be finite",
                state_name::<M>(i),
                Num(x[i])
            ));
        }
        self.x.copy_from_slice(x);
        Ok(())
    }

    fn get_event_indicators(&mut self, host: &mut Host, out: &mut [f64]) -> Result<(), String> {
        let n = Self::me().number_of_event_indicators() as usize;
        if out.len() != n {
            return Err(format!(
                "ni = {}, but {} has {n} event indicators (numberOfEventIndicators = {n})",
                out.len(),
                M::info().model_name
            ));
        }
        if n > 0 {
            self.with_model(host, |m, _, x| m.event_indicators(x, out))?;
        }
        if let Some(i) = out.iter().position(|v| !v.is_finite()) {
            return Err(format!(
                "event indicator {i} = {} at t = {} s is not finite (states diverged or out of \
                 range)",
                Num(out[i]),
                Num(self.time)
            ));
        }
        Ok(())
    }

    fn get_continuous_states(&mut self, host: &mut Host, out: &mut [f64]) -> Result<(), String> {
        check_len::<M>(out.len())?;
        self.model(host)?;
        out.copy_from_slice(&self.x);
        Ok(())
    }

    fn get_derivatives(&mut self, host: &mut Host, out: &mut [f64]) -> Result<(), String> {
        check_len::<M>(out.len())?;
        out.copy_from_slice(&self.derivatives(host)?);
        Ok(())
    }

    fn number_of_continuous_states(&mut self, _host: &mut Host) -> Result<usize, String> {
        Ok(M::N_STATES)
    }

    fn number_of_event_indicators(&mut self, _host: &mut Host) -> Result<usize, String> {
        Ok(Self::me().number_of_event_indicators() as usize)
    }

    fn get_nominals_of_continuous_states(
        &mut self,
        host: &mut Host,
        out: &mut [f64],
    ) -> Result<(), String> {
        check_len::<M>(out.len())?;
        out.copy_from_slice(&self.model(host)?.nominals());
        Ok(())
    }

    /// Directional derivatives of the state derivatives (unknowns: `der(...)`) with respect to
    /// states and the inputs the model accepts (knowns), from [`MeModel::directional`].
    fn directional_derivative(
        &mut self,
        host: &mut Host,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        out: &mut [f64],
    ) -> Result<(), String> {
        let mut v = vec![0.0; M::N_STATES];
        let mut inputs = Vec::new();
        for (&r, &dv) in knowns.iter().zip(dv_known) {
            if !dv.is_finite() {
                return Err(format!("dvKnown = {} is not finite", Num(dv)));
            }
            match self.state_index(r) {
                Some(i) => v[i] += dv,
                None => inputs.push((r, dv)),
            }
        }
        for &r in unknowns {
            if self.derivative_index(r).is_none() {
                let name = Self::real_name(host, r);
                return Err(format!(
                    "unknown {r} ({name}) is not provided: directional derivatives are given for \
                     the state derivatives der(state.*) (value reference {} for der({}), ...)",
                    M::derivative_vr(0),
                    state_name::<M>(0)
                ));
            }
        }
        let mut jv = vec![0.0; M::N_STATES];
        self.with_model(host, |m, _, x| m.directional(x, &v, &inputs, &mut jv))??;
        for (o, &r) in out.iter_mut().zip(unknowns) {
            *o = jv[self.derivative_index(r).expect("checked")];
        }
        Ok(())
    }
}
