//! The Seat and Tire companion FMUs: the variable tables of `companion_tables.rs` mapped
//! onto [`crate::companion`]. No physics here.

use super::companion_tables::{
    comfort_vr, seat_comfort_vr, seat_vr, tire_vr, COMFORT_INFO, COMFORT_OUTPUTS,
    SEAT_COMFORT_OUTPUTS, SEAT_INFO, SEAT_OUTPUTS, TIRE_INFO, TIRE_OUTPUTS,
};
use super::model::{FmuModel, Values};
use super::model::{Ignored, Value, Warnings};
use super::model_exchange::MeModel;
use super::schema::{output_row, Accessor, ModelInfo, Row, VarType, Variable};
use crate::comfort::Weighting;
use crate::companion::continuous::{ContinuousSeat, ContinuousTire, SEAT_STATES, TIRE_STATES};
use crate::companion::{AccelerationMeter, SeatParams, SeatWithComfort, Tire, TireParams};
use crate::num::Num;
use crate::sim::MAX_STEPS_PER_CALL;
use crate::snapshot::{Snapshot, SnapshotError};

/// Each companion FMU's state is its model's: FMU states save and load the wrapped model.
macro_rules! snapshot_of_inner {
    ($($fmu:ty),*) => {$(
        impl Snapshot for $fmu {
            fn save(&self, out: &mut Vec<f64>) {
                self.0.save(out)
            }
            fn load(&mut self, input: &mut &[f64]) -> Result<(), SnapshotError> {
                self.0.load(input)
            }
        }
    )*};
}

snapshot_of_inner!(SeatFmu, TireFmu, ComfortFmu, SeatMe, TireMe);

/// The name of `info`'s Real variable `vr` (outputs are matched by name, whatever their numbers).
fn real_name(info: &ModelInfo, vr: u32) -> Option<&'static str> {
    info.variables
        .iter()
        .find(|v| v.ty == VarType::Real && v.vr == vr)
        .map(|v| v.name)
}

/// The seat parameters of the table's values.
fn seat_params(values: &Values) -> SeatParams {
    let r = |i: u32| values.real(seat_vr::PARAM_FIRST + i);
    SeatParams {
        m: r(0),
        k: r(1),
        c: r(2),
        stop_gap: r(3),
        stop_k: r(4),
        step: r(5),
    }
}

/// The tire parameters of the table's values.
fn tire_params(values: &Values) -> TireParams {
    let r = |i: u32| values.real(tire_vr::PARAM_FIRST + i);
    TireParams {
        k: r(0),
        c: r(1),
        preload: r(2),
        lift_off: values.integer(tire_vr::LIFT_OFF) != 0,
    }
}

/// Why a parameter of the Co-Simulation's own integration or sampling has no effect under Model
/// Exchange (the host integrates; the Wk filter is analogue), or `None`.
fn unused_under_me(var: &Variable, names: &[(&str, &str)]) -> Option<Ignored> {
    names
        .iter()
        .find(|(n, _)| *n == var.name)
        .map(|(n, why)| Ignored::Note(format!("{n} is not used under Model Exchange: {why}")))
}

/// The Seat in continuous time (Model Exchange): [`ContinuousSeat`] on the Seat's table.
#[derive(Clone)]
pub struct SeatMe(ContinuousSeat);

impl MeModel for SeatMe {
    type Calculated = ();
    const STATE_FIRST: u32 = seat_vr::STATE_FIRST;
    const DERIVATIVE_FIRST: u32 = seat_vr::DERIVATIVE_FIRST;
    const N_STATES: usize = SEAT_STATES;

    fn info() -> &'static ModelInfo {
        &SEAT_INFO
    }

    fn build(values: &Values) -> Result<Self, String> {
        ContinuousSeat::new(seat_params(values), values.real(seat_comfort_vr::EXPOSURE)).map(Self)
    }

    fn apply(&mut self, values: &Values) -> Result<(), String> {
        let b = |i: u32| values.real(seat_vr::BASE_FIRST + i);
        self.0.set_base(b(0), b(1), b(2))
    }

    fn start(&mut self, t0: f64) -> Vec<f64> {
        self.0.start(t0).to_vec()
    }

    fn derivatives(&mut self, x: &[f64], dx: &mut [f64]) {
        self.0.derivatives(x, dx);
    }

    fn event_indicators(&mut self, x: &[f64], out: &mut [f64]) {
        self.0.event_indicators(x, out);
    }

    fn output(&mut self, ty: VarType, vr: u32, t: f64, x: &[f64]) -> Option<Value> {
        if ty != VarType::Real {
            return None;
        }
        let s = &self.0;
        let comfort = || s.comfort(t, x);
        let v = match real_name(&SEAT_INFO, vr)? {
            "base.f_z" => s.force(x),
            "seat.z" => x[0],
            "seat.v" => x[1],
            "seat.a" => s.acceleration(x),
            "seat.deflection" => s.deflection(x),
            "comfort.a_w" => comfort().a_w,
            "comfort.aw" => comfort().aw,
            "comfort.mtvv" => comfort().mtvv,
            "comfort.vdv" => comfort().vdv,
            "comfort.crest_factor" => comfort().crest_factor,
            "comfort.A8" => comfort().a8,
            "comfort.aren" => comfort().aren,
            "comfort.vdvr" => comfort().vdvr,
            _ => return None,
        };
        Some(Value::Real(v))
    }

    fn completed_step(&mut self, t: f64, x: &[f64], _warnings: &mut Warnings) {
        self.0.completed_step(t, x);
    }

    fn nominals(&self) -> Vec<f64> {
        ContinuousSeat::nominals().to_vec()
    }

    fn calculated(_values: &Values) -> Result<(), String> {
        Ok(())
    }

    fn calculated_value(_c: &(), _vr: u32) -> Option<f64> {
        None
    }

    fn check(var: &Variable, value: &Value) -> Result<(), String> {
        <SeatFmu as FmuModel>::check(var, value)
    }

    fn input_ignored(values: &Values, var: &Variable, value: &Value) -> Option<Ignored> {
        unused_under_me(
            var,
            &[
                ("seat.step", "it is the Co-Simulation's Runge-Kutta substep; the host's integrator steps here"),
                ("comfort.sample_rate", "the Wk filter is the analogue Annex A state space, exact at every instant"),
            ],
        )
        .or_else(|| <SeatFmu as FmuModel>::input_ignored(values, var, value).map(Ignored::Warning))
    }
}

/// The Tire in continuous time (Model Exchange): [`ContinuousTire`] on the Tire's table.
#[derive(Clone)]
pub struct TireMe(ContinuousTire);

impl MeModel for TireMe {
    type Calculated = ();
    const STATE_FIRST: u32 = tire_vr::STATE_FIRST;
    const DERIVATIVE_FIRST: u32 = tire_vr::DERIVATIVE_FIRST;
    const N_STATES: usize = TIRE_STATES;

    fn info() -> &'static ModelInfo {
        &TIRE_INFO
    }

    fn build(values: &Values) -> Result<Self, String> {
        ContinuousTire::new(tire_params(values)).map(Self)
    }

    fn apply(&mut self, values: &Values) -> Result<(), String> {
        let u = |i: u32| values.real(tire_vr::INPUT_FIRST + i);
        self.0.set_inputs(u(0), u(1), u(2), u(3))
    }

    fn start(&mut self, _t0: f64) -> Vec<f64> {
        self.0.start().to_vec()
    }

    fn derivatives(&mut self, _x: &[f64], dx: &mut [f64]) {
        self.0.derivatives(dx);
    }

    fn event_indicators(&mut self, _x: &[f64], out: &mut [f64]) {
        self.0.event_indicators(out);
    }

    fn output(&mut self, ty: VarType, vr: u32, _t: f64, x: &[f64]) -> Option<Value> {
        if ty != VarType::Real {
            return None;
        }
        let t = &self.0;
        let v = match real_name(&TIRE_INFO, vr)? {
            "hub.f_z" => t.force(),
            "tire.in_contact" => f64::from(u8::from(t.in_contact())),
            "tire.lift_off_count" => t.lift_off_count() as f64,
            "tire.lift_off_time" => x[0],
            _ => return None,
        };
        Some(Value::Real(v))
    }

    /// The contact as of this step (a lift-off episode starts where it is seen to end).
    fn completed_step(&mut self, _t: f64, _x: &[f64], _warnings: &mut Warnings) {
        self.0.record();
    }

    /// At an event (the host located the unclipped force crossing 0): the contact there.
    fn event(&mut self, _t: f64, _x: &[f64]) {
        self.0.record();
    }

    fn nominals(&self) -> Vec<f64> {
        vec![1.0]
    }

    fn calculated(_values: &Values) -> Result<(), String> {
        Ok(())
    }

    fn calculated_value(_c: &(), _vr: u32) -> Option<f64> {
        None
    }

    fn check(var: &Variable, value: &Value) -> Result<(), String> {
        <TireFmu as FmuModel>::check(var, value)
    }

    fn input_ignored(values: &Values, var: &Variable, value: &Value) -> Option<Ignored> {
        unused_under_me(
            var,
            &[(
                "tire.extrapolation",
                "it extrapolates the inputs between communication points; the host gives them at every instant here",
            )],
        )
        .or_else(|| <TireFmu as FmuModel>::input_ignored(values, var, value).map(Ignored::Warning))
    }
}

/// Value reference `r` among the states `x` (from `first`) and their derivatives `dx` (from
/// `der_first`).
fn local<const N: usize>(
    (x, dx): ([f64; N], [f64; N]),
    first: u32,
    der_first: u32,
    r: u32,
) -> Option<f64> {
    let at = |base: u32| r.checked_sub(base).map(|i| i as usize).filter(|&i| i < N);
    at(first)
        .map(|i| x[i])
        .or_else(|| at(der_first).map(|i| dx[i]))
}

/// The Seat FMU model (the seat with the meter of its acceleration).
#[derive(Clone)]
pub struct SeatFmu(SeatWithComfort);

/// The value of the output row of `rows` with value reference `vr`, for the model state `m`.
fn value<S>(rows: &'static [Row<Accessor<S>>], m: &S, vr: u32) -> Option<f64> {
    output_row(rows, VarType::Real, vr).map(|r| (r.read.value)(m))
}

/// The rates of the outputs `vrs` of `rows` into `out`; `Err(vr)` for the first without one.
fn rates<S>(
    rows: &[&'static [Row<Accessor<S>>]],
    m: &S,
    vrs: &[u32],
    out: &mut [f64],
) -> Result<(), u32> {
    for (o, &r) in out.iter_mut().zip(vrs) {
        let rate = rows
            .iter()
            .find_map(|rows| output_row(rows, VarType::Real, r))
            .and_then(|row| row.read.rate)
            .ok_or(r)?;
        *o = rate(m);
    }
    Ok(())
}

impl FmuModel for SeatFmu {
    fn info() -> &'static ModelInfo {
        &SEAT_INFO
    }

    fn build(values: &Values) -> Result<Self, String> {
        SeatWithComfort::new(
            seat_params(values),
            values.real(seat_comfort_vr::EXPOSURE),
            values.real(seat_comfort_vr::SAMPLE_RATE),
        )
        .map(Self)
    }

    fn reset_time(&mut self, t0: f64) {
        self.0.reset(t0);
    }

    fn apply_inputs(&mut self, values: &Values) -> Result<(), String> {
        let b = |i: u32| values.real(seat_vr::BASE_FIRST + i);
        self.0.set_base(b(0), b(1), b(2))
    }

    /// The per-call bound on substeps, checked before anything changes.
    fn check_step(&self, t_end: f64) -> Result<(), String> {
        let n = self.0.substeps_to(t_end);
        if n > MAX_STEPS_PER_CALL {
            return Err(format!(
                "a step to t = {} s needs {} Runge-Kutta substeps of seat.step = {} s, more than \
                 the {} one fmi2DoStep may take: use a shorter communication step",
                Num(t_end),
                Num(n),
                Num(self.0.params().step),
                Num(MAX_STEPS_PER_CALL)
            ));
        }
        Ok(())
    }

    fn advance(&mut self, t_end: f64) -> Result<(), String> {
        self.0.advance(t_end)
    }

    fn time(&self) -> f64 {
        self.0.seat().time()
    }

    fn real(&self, vr: u32) -> Option<f64> {
        value(SEAT_OUTPUTS, &self.0, vr).or_else(|| value(SEAT_COMFORT_OUTPUTS, &self.0, vr))
    }

    /// d/dt of base.f_z (the force rate, for the FullCar's first-order hold), seat.z, seat.v,
    /// seat.a and seat.deflection at the current time.
    fn real_derivatives(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), u32> {
        rates(&[SEAT_OUTPUTS], &self.0, vrs, out)
    }

    /// state.* and der(state.*) from the seat's integrator and meter
    /// ([`SeatWithComfort::continuous_state`]).
    fn local_real(&mut self, r: u32) -> Option<f64> {
        local(
            self.0.continuous_state(),
            seat_vr::STATE_FIRST,
            seat_vr::DERIVATIVE_FIRST,
            r,
        )
    }

    fn event_indicators(&self, out: &mut [f64]) {
        self.0.event_indicators(out);
    }
}

/// The Tire FMU model.
#[derive(Clone)]
pub struct TireFmu(Tire);

impl FmuModel for TireFmu {
    fn info() -> &'static ModelInfo {
        &TIRE_INFO
    }

    fn build(values: &Values) -> Result<Self, String> {
        Tire::new(tire_params(values)).map(|mut t| {
            t.set_extrapolation(values.integer(tire_vr::EXTRAPOLATION) != 0);
            Self(t)
        })
    }

    fn reset_time(&mut self, t0: f64) {
        self.0.reset(t0);
    }

    fn apply_inputs(&mut self, values: &Values) -> Result<(), String> {
        let u = |i: u32| values.real(tire_vr::INPUT_FIRST + i);
        self.0.set_inputs(u(0), u(1), u(2), u(3))?;
        // The accelerations are the input derivatives of hub.v_z and road.v_z
        // (canInterpolateInputs); derivatives of hub.z and road.z are not needed: their rates are
        // the velocity inputs.
        let d = |i: u32| values.real_derivative(tire_vr::INPUT_FIRST + i);
        self.0.set_input_accelerations(d(1), d(3))
    }

    fn advance(&mut self, t_end: f64) -> Result<(), String> {
        self.0.advance(t_end)
    }

    fn time(&self) -> f64 {
        self.0.time()
    }

    /// hub.z and road.z need no derivative: their rates are the velocity inputs hub.v_z and
    /// road.v_z (the host gets fmi2Warning, as from the FullCar).
    fn input_derivative_ignored(_values: &Values, var: &Variable) -> Option<String> {
        let rate = match var.vr {
            tire_vr::HUB_Z => "hub.v_z",
            tire_vr::ROAD_Z => "road.v_z",
            _ => return None,
        };
        Some(format!(
            "{}: input derivative ignored (its rate is the input {rate}; the derivatives of \
             hub.v_z and road.v_z are used)",
            var.name
        ))
    }

    fn real(&self, vr: u32) -> Option<f64> {
        value(TIRE_OUTPUTS, &self.0, vr)
    }

    /// d/dt of hub.f_z (the force rate at the extrapolated inputs, for the FullCar's first-order
    /// hold) and of the contact counters.
    fn real_derivatives(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), u32> {
        rates(&[TIRE_OUTPUTS], &self.0, vrs, out)
    }

    /// state.airborne_time and its rate from the tire's own contact record.
    fn local_real(&mut self, r: u32) -> Option<f64> {
        let (x, dx) = self.0.continuous_state();
        local(
            ([x], [dx]),
            tire_vr::STATE_FIRST,
            tire_vr::DERIVATIVE_FIRST,
            r,
        )
    }

    fn event_indicators(&self, out: &mut [f64]) {
        if let Some(z) = out.first_mut() {
            *z = self.0.event_indicator();
        }
    }
}

/// The Comfort FMU model.
#[derive(Clone)]
pub struct ComfortFmu(AccelerationMeter);

impl FmuModel for ComfortFmu {
    fn info() -> &'static ModelInfo {
        &COMFORT_INFO
    }

    fn build(values: &Values) -> Result<Self, String> {
        let weighting = match values.integer(comfort_vr::WEIGHTING) {
            0 => None,
            1 => Some(Weighting::Wk),
            2 => Some(Weighting::Wd),
            3 => Some(Weighting::Wf),
            w => {
                return Err(format!(
                    "comfort.weighting = {w} is invalid: must be 0 (none), 1 (Wk), 2 (Wd) or 3 (Wf)"
                ))
            }
        };
        AccelerationMeter::new(
            crate::comfort::MeterAxis {
                weighting,
                factor: values.real(comfort_vr::K),
            },
            values.real(comfort_vr::SAMPLE_RATE),
            values.real(comfort_vr::EXPOSURE),
        )
        .map(Self)
    }

    fn reset_time(&mut self, t0: f64) {
        self.0.reset(t0);
    }

    fn apply_inputs(&mut self, values: &Values) -> Result<(), String> {
        let axis = |vr| [values.real(vr), values.real_derivative(vr)];
        self.0.set_inputs([
            axis(comfort_vr::INPUT),
            axis(comfort_vr::INPUT_X),
            axis(comfort_vr::INPUT_Y),
        ])
    }

    /// The per-call bound on meter samples, checked before anything changes.
    fn check_step(&self, t_end: f64) -> Result<(), String> {
        self.0.check_advance(t_end)
    }

    fn advance(&mut self, t_end: f64) -> Result<(), String> {
        self.0.advance(t_end)
    }

    fn time(&self) -> f64 {
        self.0.time()
    }

    /// The Seat's eight comfort.* outputs, then comfort.msdv (Comfort only).
    fn real(&self, vr: u32) -> Option<f64> {
        value(COMFORT_OUTPUTS, &self.0, vr)
    }

    /// maxOutputDerivativeOrder = 0: no rates.
    fn real_derivatives(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), u32> {
        rates(&[COMFORT_OUTPUTS], &self.0, vrs, out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::schema::Causality;

    /// Every output of both tables is dispatched.
    #[test]
    fn every_companion_output_is_dispatched() {
        let seat = SeatFmu::build(&Values::new(&SEAT_INFO)).unwrap();
        let tire = TireFmu::build(&Values::new(&TIRE_INFO)).unwrap();
        let comfort = ComfortFmu::build(&Values::new(&COMFORT_INFO)).unwrap();
        for v in COMFORT_INFO
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Output)
        {
            assert!(comfort.real(v.vr).is_some(), "{}", v.name);
        }
        for v in SEAT_INFO
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Output)
        {
            assert!(seat.real(v.vr).is_some(), "{}", v.name);
        }
        for v in TIRE_INFO
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Output)
        {
            assert!(tire.real(v.vr).is_some(), "{}", v.name);
        }
        // The default preload is the default vehicle's front-right static load.
        let f0 = crate::model::static_tire_loads(&crate::model::VehicleParams::default())[0];
        assert!((tire.real(tire_vr::OUTPUT_FIRST).unwrap() - f0).abs() < 1e-5);
    }
}
