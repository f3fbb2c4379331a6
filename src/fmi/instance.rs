//! One FMU instance over one model description: the host-facing part ([`Host`]: the FMI state,
//! the logger, the values the host set, the experiment) and the driver of the interface it was
//! created for, Co-Simulation ([`super::co_simulation::CoSimulation`]: the FMU integrates) or
//! Model Exchange ([`super::model_exchange::ModelExchange`]: the host integrates). The functions
//! both interfaces share (the state, logging, debug categories, warnings and notes,
//! initialization and termination, reset) are the instance's; the others go to its driver with
//! the host part.
//!
//! The C exports (exports/) only convert arguments and check the state table; everything else
//! happens here in safe Rust, returning `Err(reason)` that the exports log and turn into fmi2Error.

use super::co_simulation::CoSimulation;
use super::host::Host;
use super::logger::Logger;
use super::model::{FmuModel, Value};
use super::model_exchange::{MeModel, ModelExchange};
use super::schema::{Capabilities, ModelInfo, VarType};
use super::state::State;
use std::any::Any;
use std::path::PathBuf;

/// The Model Exchange functions, declared once for [`Component`] and [`Driver`] (the driver's
/// take the host part too): `decl` declares them, `refuse` gives each a body refusing the call
/// with [`co_simulation_only`]'s reason, `forward` passes each to the instance's driver.
macro_rules! me_functions {
    ($mac:ident) => {
        $mac! {
            fn enter_event_mode(&mut self) -> Result<(), String>;
            /// The event iteration: `Ok(EventUpdate)` says what changed (this model has no events).
            fn new_discrete_states(&mut self) -> Result<EventUpdate, String>;
            fn enter_continuous_time_mode(&mut self) -> Result<(), String>;
            /// Queues a warning when the model has one (logged with fmi2Warning).
            fn completed_integrator_step(&mut self) -> Result<(), String>;
            fn set_time(&mut self, t: f64) -> Result<(), String>;
            fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), String>;
            fn get_event_indicators(&mut self, out: &mut [f64]) -> Result<(), String>;
            fn get_continuous_states(&mut self, out: &mut [f64]) -> Result<(), String>;
            fn get_derivatives(&mut self, out: &mut [f64]) -> Result<(), String>;
            fn get_nominals_of_continuous_states(&mut self, out: &mut [f64]) -> Result<(), String>;
            /// fmi3GetNumberOfContinuousStates.
            fn number_of_continuous_states(&mut self) -> Result<usize, String>;
            /// fmi3GetNumberOfEventIndicators.
            fn number_of_event_indicators(&mut self) -> Result<usize, String>;
        }
    };
}

macro_rules! decl {
    ($($(#[$attr:meta])* fn $name:ident(&mut self $(, $arg:ident: $ty:ty)*) -> $ret:ty;)*) => {
        $( $(#[$attr])* fn $name(&mut self $(, $arg: $ty)*) -> $ret; )*
    };
}

macro_rules! refuse {
    ($($(#[$attr:meta])* fn $name:ident(&mut self $(, $arg:ident: $ty:ty)*) -> $ret:ty;)*) => {
        $(
            $(#[$attr])*
            fn $name(&mut self, host: &mut Host $(, $arg: $ty)*) -> $ret {
                let _ = host;
                $(let _ = $arg;)*
                Err(co_simulation_only())
            }
        )*
    };
}

macro_rules! forward {
    ($($(#[$attr:meta])* fn $name:ident(&mut self $(, $arg:ident: $ty:ty)*) -> $ret:ty;)*) => {
        $(
            fn $name(&mut self $(, $arg: $ty)*) -> $ret {
                self.driver.$name(&mut self.host $(, $arg)*)
            }
        )*
    };
}

fn co_simulation_only() -> String {
    "this instance was created as Co-Simulation (fmuType fmi2CoSimulation): Model Exchange \
     functions need an instance of fmuType fmi2ModelExchange"
        .into()
}

/// What an instance offers the exports, whatever the model and the interface (object safe, so
/// one set of exports serves every model in the library; [`Instance`] implements it).
#[allow(missing_docs)]
pub trait Component: Send {
    fn info(&self) -> &'static ModelInfo;
    /// The capability flags of the interface this instance was created for (`<CoSimulation>`'s,
    /// or `<ModelExchange>`'s), which the state table checks each function against.
    fn capabilities(&self) -> Capabilities {
        self.info().capabilities
    }
    /// The host-facing part, the same under both interfaces (the defaults below use it).
    fn host(&self) -> &Host;
    fn host_mut(&mut self) -> &mut Host;
    fn logger(&self) -> &Logger {
        &self.host().log
    }
    fn state(&self) -> State {
        self.host().state
    }
    /// Moves to the Error state (after a panic or a failed step).
    fn fail(&mut self) {
        self.host_mut().state = State::Error;
    }
    fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Result<(), String> {
        self.host_mut().log.set_debug_logging(on, categories)
    }
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), String>;
    fn enter_initialization_mode(&mut self) -> Result<(), String> {
        self.host_mut().state = State::InitializationMode;
        Ok(())
    }
    fn exit_initialization_mode(&mut self) -> Result<(), String>;
    fn terminate(&mut self) -> Result<(), String> {
        self.host_mut().state = State::Terminated;
        Ok(())
    }
    fn reset(&mut self) -> Result<(), String>;
    fn get(&mut self, ty: VarType, vrs: &[u32]) -> Result<Vec<Value>, String>;
    fn get_reals(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), String>;
    /// Queues a warning when a value set has no effect (the reason, once per instance).
    fn set(&mut self, ty: VarType, vrs: &[u32], values: Vec<Value>) -> Result<(), String>;
    /// Queues a note (logged at OK) when some derivatives are ignored (the reason).
    fn set_real_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Result<(), String>;
    /// Queues a warning when some rates are unknown to the model (given as 0).
    fn get_real_output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> Result<(), String>;
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), String>;
    /// The warnings queued by the call just made (the boundary logs them with fmi2Warning).
    fn take_warnings(&mut self) -> Vec<String> {
        self.host_mut().warnings.take()
    }
    /// The notes queued by the call just made (the boundary logs them at OK in `logInfo`).
    fn take_notes(&mut self) -> Vec<String> {
        self.host_mut().warnings.take_notes()
    }
    fn last_successful_time(&self) -> f64;
    fn save(&self) -> Box<dyn Any + Send>;
    fn restore(&mut self, saved: &(dyn Any + Send)) -> Result<(), String>;
    fn serialize(&self, saved: &(dyn Any + Send)) -> Result<Vec<u8>, String>;
    fn deserialize(&self, bytes: &[u8]) -> Result<Box<dyn Any + Send>, String>;
    fn resource_dir(&self) -> Option<&PathBuf> {
        self.host().resources.as_ref()
    }

    // Model Exchange (FMI 2.0 chapter 3). A Co-Simulation instance refuses each with the reason;
    // the state table lets most of them through only in Model Exchange states anyway.
    me_functions!(decl);
    /// The event indicators' values in the current state (read as FMI 3.0 variables); under Model
    /// Exchange those of fmi3GetEventIndicators.
    fn event_indicator_values(&mut self) -> Result<Vec<f64>, String>;
    /// fmi2GetDirectionalDerivative: the derivatives of `unknowns` along `dv_known` in `knowns`.
    fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        out: &mut [f64],
    ) -> Result<(), String>;
}

/// One way of driving an instance: what differs between Co-Simulation and Model Exchange, on
/// the instance's host part. The Model Exchange functions refuse by default (Co-Simulation).
#[allow(missing_docs)]
pub trait Driver: Send {
    /// The capability flags of this interface, given the model's `<CoSimulation>` ones.
    fn capabilities(&self, info: &'static ModelInfo) -> Capabilities {
        info.capabilities
    }
    /// Back to the driver of a fresh instance (fmi2Reset; the instance resets the host part).
    fn reset(&mut self);
    fn setup_experiment(
        &mut self,
        host: &mut Host,
        start: f64,
        stop: Option<f64>,
    ) -> Result<(), String>;
    fn exit_initialization_mode(&mut self, host: &mut Host) -> Result<(), String>;
    /// The value of variable `vr` of type `ty` (every getter reads through it).
    fn read(&mut self, host: &mut Host, ty: VarType, vr: u32) -> Result<Value, String>;
    /// The Real variable `vr`; a driver with a faster path for Reals overrides it.
    fn read_real(&mut self, host: &mut Host, vr: u32) -> Result<f64, String> {
        match self.read(host, VarType::Real, vr)? {
            Value::Real(x) => Ok(x),
            other => Err(format!("value reference {vr} holds {other:?}, not a Real")),
        }
    }
    /// The values of `vrs`, each by [`Driver::read`].
    fn get(&mut self, host: &mut Host, ty: VarType, vrs: &[u32]) -> Result<Vec<Value>, String> {
        vrs.iter().map(|&vr| self.read(host, ty, vr)).collect()
    }
    /// The Reals `vrs` into `out`, each by [`Driver::read_real`].
    fn get_reals(&mut self, host: &mut Host, vrs: &[u32], out: &mut [f64]) -> Result<(), String> {
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = self.read_real(host, vr)?;
        }
        Ok(())
    }
    fn set(
        &mut self,
        host: &mut Host,
        ty: VarType,
        vrs: &[u32],
        values: Vec<Value>,
    ) -> Result<(), String>;
    fn set_real_input_derivatives(
        &mut self,
        host: &mut Host,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Result<(), String>;
    fn get_real_output_derivatives(
        &mut self,
        host: &mut Host,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> Result<(), String>;
    fn do_step(&mut self, host: &mut Host, t: f64, h: f64) -> Result<(), String>;
    fn last_successful_time(&self) -> f64;
    fn save(&self, host: &Host) -> Box<dyn Any + Send>;
    fn restore(&mut self, host: &mut Host, saved: &(dyn Any + Send)) -> Result<(), String>;
    fn serialize(&self, saved: &(dyn Any + Send)) -> Result<Vec<u8>, String>;
    fn deserialize(&self, host: &Host, bytes: &[u8]) -> Result<Box<dyn Any + Send>, String>;
    fn directional_derivative(
        &mut self,
        host: &mut Host,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        out: &mut [f64],
    ) -> Result<(), String>;
    fn event_indicator_values(&mut self, host: &mut Host) -> Result<Vec<f64>, String> {
        let mut z = vec![0.0; self.number_of_event_indicators(host)?];
        self.get_event_indicators(host, &mut z)?;
        Ok(z)
    }
    me_functions!(refuse);
}

/// An FMU instance: one model description, the host part and the driver of its interface.
pub struct Instance {
    host: Host,
    driver: Box<dyn Driver>,
}

impl Instance {
    /// A fresh Co-Simulation instance of `M`, in state Instantiated with the start values.
    pub fn co_simulation<M: FmuModel>(log: Logger, resources: Option<PathBuf>) -> Self {
        Self {
            host: Host::new(M::info(), log, resources),
            driver: Box::new(CoSimulation::<M>::new()),
        }
    }

    /// A fresh Model Exchange instance of `M`, in state Instantiated with the start values.
    pub fn model_exchange<M: MeModel>(log: Logger, resources: Option<PathBuf>) -> Self {
        Self {
            host: Host::new(M::info(), log, resources),
            driver: Box::new(ModelExchange::<M>::new()),
        }
    }
}

impl Component for Instance {
    fn info(&self) -> &'static ModelInfo {
        self.host.values.info()
    }
    fn capabilities(&self) -> Capabilities {
        self.driver.capabilities(self.info())
    }
    fn host(&self) -> &Host {
        &self.host
    }
    fn host_mut(&mut self) -> &mut Host {
        &mut self.host
    }
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), String> {
        self.driver.setup_experiment(&mut self.host, start, stop)
    }
    fn exit_initialization_mode(&mut self) -> Result<(), String> {
        self.driver.exit_initialization_mode(&mut self.host)
    }
    fn reset(&mut self) -> Result<(), String> {
        let info = self.info();
        let log = self.host.log.clone();
        self.host = Host::new(info, log, self.host.resources.take());
        self.driver.reset();
        Ok(())
    }
    fn get(&mut self, ty: VarType, vrs: &[u32]) -> Result<Vec<Value>, String> {
        self.driver.get(&mut self.host, ty, vrs)
    }
    fn get_reals(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), String> {
        self.driver.get_reals(&mut self.host, vrs, out)
    }
    fn set(&mut self, ty: VarType, vrs: &[u32], values: Vec<Value>) -> Result<(), String> {
        self.driver.set(&mut self.host, ty, vrs, values)
    }
    fn set_real_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Result<(), String> {
        self.driver
            .set_real_input_derivatives(&mut self.host, vrs, orders, values)
    }
    fn get_real_output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> Result<(), String> {
        self.driver
            .get_real_output_derivatives(&mut self.host, vrs, orders, out)
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        self.driver.do_step(&mut self.host, t, h)
    }
    fn last_successful_time(&self) -> f64 {
        self.driver.last_successful_time()
    }
    fn save(&self) -> Box<dyn Any + Send> {
        self.driver.save(&self.host)
    }
    fn restore(&mut self, saved: &(dyn Any + Send)) -> Result<(), String> {
        self.driver.restore(&mut self.host, saved)
    }
    fn serialize(&self, saved: &(dyn Any + Send)) -> Result<Vec<u8>, String> {
        self.driver.serialize(saved)
    }
    fn deserialize(&self, bytes: &[u8]) -> Result<Box<dyn Any + Send>, String> {
        self.driver.deserialize(&self.host, bytes)
    }
    fn event_indicator_values(&mut self) -> Result<Vec<f64>, String> {
        self.driver.event_indicator_values(&mut self.host)
    }
    fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        out: &mut [f64],
    ) -> Result<(), String> {
        self.driver
            .directional_derivative(&mut self.host, unknowns, knowns, dv_known, out)
    }
    me_functions!(forward);
}

/// What fmi2NewDiscreteStates reports (FMI 2.0 fmi2EventInfo, without the C layout).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EventUpdate {
    /// Another event iteration is needed.
    pub new_discrete_states_needed: bool,
    /// The model asks the host to end the simulation.
    pub terminate_simulation: bool,
    /// The nominals of the continuous states changed.
    pub nominals_changed: bool,
    /// The values of the continuous states changed.
    pub values_changed: bool,
    /// The next time event, if any.
    pub next_event_time: Option<f64>,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::fullcar::FullCar;
    use crate::fmi::model_exchange::FullCarMe;
    use crate::fmi::vr;

    fn log() -> Logger {
        Logger::new(None, std::ptr::null_mut(), "t", &[], false)
    }

    /// Both drivers run on the one host part: the same values, state machine and reset, each
    /// with its own interface's capabilities; Model Exchange functions are refused under
    /// Co-Simulation, and a saved FMU state belongs to the driver that saved it.
    #[test]
    fn both_drivers_share_the_host_part() {
        let speed = |i: &mut Instance| i.get(VarType::Real, &[vr::SPEED]).unwrap();
        let both = [
            Instance::co_simulation::<FullCar>(log(), None),
            Instance::model_exchange::<FullCarMe>(log(), None),
        ];
        for mut i in both {
            assert_eq!(i.info().model_identifier, "FullCar");
            i.set(VarType::Real, &[vr::SPEED], vec![Value::Real(5.0)])
                .unwrap();
            assert_eq!(speed(&mut i), [Value::Real(5.0)]);
            i.enter_initialization_mode().unwrap();
            assert_eq!(i.state(), State::InitializationMode);
            i.reset().unwrap();
            assert_eq!(i.state(), State::Instantiated);
            assert_eq!(speed(&mut i), [Value::Real(10.0)]);
        }
        let mut cs = Instance::co_simulation::<FullCar>(log(), None);
        let mut me = Instance::model_exchange::<FullCarMe>(log(), None);
        assert!(cs.capabilities().can_interpolate_inputs);
        assert!(!me.capabilities().can_interpolate_inputs);
        assert!(cs.set_time(0.0).is_err());
        assert_eq!(
            me.number_of_continuous_states(),
            Ok(crate::sim::continuous::N_STATES)
        );
        assert!(me.restore(&*cs.save()).is_err());
        assert!(cs.restore(&*me.save()).is_err());
        assert!(cs.restore(&*cs.save()).is_ok());
    }
}
