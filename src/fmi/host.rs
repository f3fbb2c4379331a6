//! The host-facing part of an instance, the same under Co-Simulation and Model Exchange: the
//! logger, the FMI state, the values the host set, the experiment's start and stop time, the
//! resources and the warnings of the current call.
//!
//! Each instance keeps one [`Host`] beside its model; the checks and messages of the functions
//! both interfaces share (fmi2SetupExperiment, the value-reference lookup, the set path) live
//! here once.

use super::logger::Logger;
use super::model::{check_table_range, settable, Ignored, Value, Values, Warnings};
use super::schema::{ModelInfo, VarType, Variable};
use super::state::State;
use crate::num::Num;
use std::path::PathBuf;

/// The host-facing part of an instance (see the module documentation).
#[derive(Clone)]
pub struct Host {
    /// The host's logger.
    pub log: Logger,
    /// Where the instance is in the FMI state machine.
    pub state: State,
    /// The values the host set, and the start values of the others.
    pub values: Values,
    /// startTime of fmi2SetupExperiment (0 until it is called).
    pub start_time: f64,
    /// stopTime of fmi2SetupExperiment, if defined.
    pub stop_time: Option<f64>,
    /// Values were set since the model last read them.
    pub inputs_dirty: bool,
    /// The FMU's resources folder, if the host gave its location.
    pub resources: Option<PathBuf>,
    /// Whether the host was told that an input it set has no effect (said once per instance).
    pub warned_ignored_input: bool,
    /// Warnings of the current call, for the boundary to log (empty between calls).
    pub warnings: Warnings,
}

impl Host {
    /// The host side of a fresh instance of `info`: state Instantiated with the start values.
    pub fn new(info: &'static ModelInfo, log: Logger, resources: Option<PathBuf>) -> Self {
        Self {
            log,
            state: State::Instantiated,
            values: Values::new(info),
            start_time: 0.0,
            stop_time: None,
            inputs_dirty: true,
            resources,
            warned_ignored_input: false,
            warnings: Warnings::default(),
        }
    }

    /// Whether fmi2ExitInitializationMode has completed (and no reset since).
    pub fn initialized(&self) -> bool {
        !matches!(self.state, State::Instantiated | State::InitializationMode)
    }

    /// The index of variable `vr` of type `ty` in the values, or why there is none.
    pub fn position(&self, ty: VarType, vr: u32) -> Result<usize, String> {
        self.values.position(ty, vr).ok_or_else(|| {
            format!(
                "{} has no {ty:?} variable with value reference {vr}",
                self.values.info().model_name
            )
        })
    }

    /// fmi2SetupExperiment's checks; stores startTime and stopTime when they pass (the
    /// instance resets its own time).
    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), String> {
        if !start.is_finite() {
            return Err(format!("startTime = {} is not finite", Num(start)));
        }
        if let Some(s) = stop {
            if !(s.is_finite() && s >= start) {
                return Err(format!(
                    "stopTime = {} is invalid: must be finite and >= startTime = {}",
                    Num(s),
                    Num(start)
                ));
            }
        }
        self.start_time = start;
        self.stop_time = stop;
        Ok(())
    }

    /// fmi2Set*: checks every value first (so on error nothing changes), then stores each one.
    /// `check` is the model's own range check, `ignored` says why a value has no effect (a
    /// warning, queued once per instance, or a note, logged at OK), and `on_store` is what the instance does before a value
    /// is stored (drop a model built from old parameters, clear an input's derivative).
    pub fn set(
        &mut self,
        ty: VarType,
        vrs: &[u32],
        values: Vec<Value>,
        check: impl Fn(&Variable, &Value) -> Result<(), String>,
        ignored: impl Fn(&Values, &Variable, &Value) -> Option<Ignored>,
        mut on_store: impl FnMut(&mut Values, usize),
    ) -> Result<(), String> {
        let initialized = self.initialized();
        let mut checked = Vec::with_capacity(vrs.len());
        for (&vr, v) in vrs.iter().zip(values) {
            let i = self.position(ty, vr)?;
            let var = self.values.variable(i);
            settable(var, initialized)?;
            check_table_range(var, &v)?;
            check(var, &v)?;
            checked.push((i, v));
        }
        for (i, v) in checked {
            match ignored(&self.values, self.values.variable(i), &v) {
                Some(Ignored::Warning(why)) if !self.warned_ignored_input => {
                    self.warned_ignored_input = true;
                    self.warnings.push(why);
                }
                Some(Ignored::Note(why)) => self.warnings.note(why),
                _ => {}
            }
            on_store(&mut self.values, i);
            // A tunable parameter or an input: the model reads it at the next step or read.
            self.inputs_dirty = true;
            self.values.store_from_host(i, v);
        }
        Ok(())
    }
}
