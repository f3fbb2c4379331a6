//! The one trait a model implements to become an FMU, and the values the host has set.
//!
//! The FMI layer is generic over [`FmuModel`]: FullCar implements it today, the companion Seat and
//! Tire models implement it the same way and reuse every export unchanged.

use super::schema::{Causality, ModelInfo, Start, VarType, Variable};
use crate::snapshot::Snapshot;
use std::collections::HashMap;

/// A value of one of the four base types (FMI 2.0 Real, Integer, Boolean, String; FMI 3.0
/// Float64, Int32, Boolean, String).
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// Real.
    Real(f64),
    /// Integer.
    Integer(i32),
    /// Boolean.
    Boolean(bool),
    /// String.
    String(String),
}

impl std::fmt::Display for Value {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Value::Real(x) => write!(f, "{}", crate::num::Num(*x)),
            Value::Integer(x) => write!(f, "{x}"),
            Value::Boolean(x) => write!(f, "{x}"),
            Value::String(x) => write!(f, "\"{x}\""),
        }
    }
}

/// Current values of every parameter and input (start values until the host sets them), plus the
/// time derivatives of the Real inputs (fmi2SetRealInputDerivatives; 0 when not given).
#[derive(Clone, Debug)]
pub struct Values {
    info: &'static ModelInfo,
    /// Shared by clones (saved FMU states): it never changes.
    index: std::sync::Arc<HashMap<(VarTypeKey, u32), usize>>,
    values: Vec<Value>,
    derivatives: Vec<f64>,
    /// Which values the host has set (the others may follow the parameters: [`FmuModel::input_start`]).
    host_set: Vec<bool>,
}

type VarTypeKey = u8;

fn key(ty: VarType) -> VarTypeKey {
    ty as u8
}

impl Values {
    /// Start values of `info`'s variables (calculated ones hold a placeholder never read).
    pub fn new(info: &'static ModelInfo) -> Self {
        let values = info
            .variables
            .iter()
            .map(|v| match (v.start, v.ty) {
                (Start::Real(x), _) => Value::Real(x),
                (Start::Integer(x), _) => Value::Integer(x),
                (Start::Boolean(x), _) => Value::Boolean(x),
                (Start::String(x), _) => Value::String(x.to_string()),
                (Start::None, VarType::Real) => Value::Real(f64::NAN),
                (Start::None, VarType::Integer) => Value::Integer(0),
                (Start::None, VarType::Boolean) => Value::Boolean(false),
                (Start::None, VarType::String) => Value::String(String::new()),
            })
            .collect();
        let index = info
            .variables
            .iter()
            .enumerate()
            .map(|(i, v)| ((key(v.ty), v.vr), i))
            .collect::<HashMap<_, _>>()
            .into();
        Self {
            info,
            index,
            values,
            derivatives: vec![0.0; info.variables.len()],
            host_set: vec![false; info.variables.len()],
        }
    }

    /// The model these values belong to.
    pub fn info(&self) -> &'static ModelInfo {
        self.info
    }

    /// Position in the variable table of the `ty` variable with value reference `vr`.
    pub fn position(&self, ty: VarType, vr: u32) -> Option<usize> {
        self.index.get(&(key(ty), vr)).copied()
    }

    /// Variable at table position `i`.
    pub fn variable(&self, i: usize) -> &'static Variable {
        &self.info.variables[i]
    }

    /// Value at table position `i`.
    pub fn at(&self, i: usize) -> &Value {
        &self.values[i]
    }

    /// Stores a value at table position `i` (already checked by the caller).
    pub fn store(&mut self, i: usize, v: Value) {
        self.values[i] = v;
    }

    /// Stores a value the host set at position `i` (it then no longer follows the parameters).
    pub fn store_from_host(&mut self, i: usize, v: Value) {
        self.values[i] = v;
        self.host_set[i] = true;
    }

    /// Whether the host has set the value at position `i`.
    pub fn is_host_set(&self, i: usize) -> bool {
        self.host_set[i]
    }

    /// Marks (or unmarks) the value at position `i` as set by the host (restoring a saved state).
    pub fn mark_host_set(&mut self, i: usize, set: bool) {
        self.host_set[i] = set;
    }

    /// Stores an input derivative at table position `i`.
    pub fn store_derivative(&mut self, i: usize, d: f64) {
        self.derivatives[i] = d;
    }

    /// Every value in table order (for serialization).
    pub fn all(&self) -> &[Value] {
        &self.values
    }

    /// Every input derivative in table order (for serialization).
    pub fn all_derivatives(&self) -> &[f64] {
        &self.derivatives
    }

    /// Real parameter or input with value reference `vr`.
    ///
    /// # Panics
    /// If the table has no such Real: a programming error in the model adapter.
    pub fn real(&self, vr: u32) -> f64 {
        match self.position(VarType::Real, vr).map(|i| &self.values[i]) {
            Some(Value::Real(x)) => *x,
            _ => panic!(
                "{}: no Real with value reference {vr}",
                self.info.model_name
            ),
        }
    }

    /// Time derivative of the Real input `vr` set by the host (0 if none).
    pub fn real_derivative(&self, vr: u32) -> f64 {
        self.position(VarType::Real, vr)
            .map_or(0.0, |i| self.derivatives[i])
    }

    /// Integer parameter or input with value reference `vr`.
    ///
    /// # Panics
    /// If the table has no such Integer.
    pub fn integer(&self, vr: u32) -> i32 {
        match self.position(VarType::Integer, vr).map(|i| &self.values[i]) {
            Some(Value::Integer(x)) => *x,
            _ => panic!(
                "{}: no Integer with value reference {vr}",
                self.info.model_name
            ),
        }
    }
}

/// The warnings raised during one FMI call, in order, and the information notes. The instance and
/// the model push them; the boundary logs each warning with fmi2Warning after the call and returns
/// fmi2Warning (FMI 2.0 section 2.1.3: the computation can go on), so every warning takes this one
/// path to the host. A warning says that a result may be wrong; what the user should know about a
/// lawful configuration (what a coupling expects, a parameter unused in this interface) is a note,
/// logged with fmi2OK in the category [`INFO_CATEGORY`] and leaving the call's status OK.
#[derive(Clone, Debug, Default)]
pub struct Warnings {
    warnings: Vec<String>,
    notes: Vec<String>,
}

/// The log category of the notes (declared in every modelDescription.xml).
pub const INFO_CATEGORY: &str = "logInfo";

impl Warnings {
    /// Queues a warning.
    pub fn push(&mut self, warning: String) {
        self.warnings.push(warning);
    }

    /// Queues a note (logged at OK).
    pub fn note(&mut self, note: String) {
        self.notes.push(note);
    }

    /// The queued warnings, oldest first; the queue is empty afterwards.
    pub fn take(&mut self) -> Vec<String> {
        std::mem::take(&mut self.warnings)
    }

    /// The queued notes, oldest first; the queue is empty afterwards.
    pub fn take_notes(&mut self) -> Vec<String> {
        std::mem::take(&mut self.notes)
    }
}

/// What setting an input or parameter means when it has no effect: a possibly wrong result (a
/// signal the host believes it feeds is dropped) or information (a parameter of the other
/// interface).
#[derive(Clone, Debug, PartialEq)]
pub enum Ignored {
    /// fmi2Warning, once per instance.
    Warning(String),
    /// A note at fmi2OK.
    Note(String),
}

/// Checks `value` against the table's type, finiteness and inclusive min/max; the message names the
/// variable, the value and the allowed range.
pub fn check_table_range(var: &Variable, value: &Value) -> Result<(), String> {
    let x = match value {
        Value::Real(x) => *x,
        Value::Integer(i) => f64::from(*i),
        _ => return Ok(()),
    };
    use crate::num::Num;
    let range = match (var.min, var.max) {
        (Some(lo), Some(hi)) => format!("in [{}, {}]", Num(lo), Num(hi)),
        (Some(lo), None) => format!(">= {}", Num(lo)),
        (None, Some(hi)) => format!("<= {}", Num(hi)),
        (None, None) => "finite".to_string(),
    };
    let ok = x.is_finite() && var.min.is_none_or(|lo| x >= lo) && var.max.is_none_or(|hi| x <= hi);
    if ok {
        Ok(())
    } else {
        Err(format!(
            "{} = {value} is invalid: must be {range}",
            var.name
        ))
    }
}

/// A simulation model exposed as an FMU: FMI 2.0 and 3.0, Co-Simulation and Model Exchange. No
/// FMI types appear here: the generic instance does state checks, logging and C conversion.
pub trait FmuModel: Clone + Snapshot + Send + Sized + 'static {
    /// The model's interface (the same table that generated its modelDescription.xml).
    fn info() -> &'static ModelInfo;

    /// Model-specific check of one value before it is stored (the table's min/max and finiteness
    /// are checked already). `Err` names the variable, the value and the allowed range.
    fn check(var: &Variable, value: &Value) -> Result<(), String> {
        let _ = (var, value);
        Ok(())
    }

    /// Builds the model from the parameter values, at time 0.
    fn build(values: &Values) -> Result<Self, String>;

    /// Sets the start time (fmi2SetupExperiment).
    fn reset_time(&mut self, t0: f64);

    /// Applies the current inputs (and their derivatives) at the current time.
    fn apply_inputs(&mut self, values: &Values) -> Result<(), String>;

    /// Whether the model can integrate to `t_end` at all, checked before anything changes (so a
    /// refused step leaves the instance as it was); `Err` names the reason.
    fn check_step(&self, t_end: f64) -> Result<(), String> {
        let _ = t_end;
        Ok(())
    }

    /// Integrates to `t_end`; `Err` if it could not (the instance then enters the Error state).
    fn advance(&mut self, t_end: f64) -> Result<(), String>;

    /// Current model time.
    fn time(&self) -> f64;

    /// Value of a Real output or calculated parameter.
    fn real(&self, vr: u32) -> Option<f64>;

    /// Value of an Integer output or calculated parameter.
    fn integer(&self, vr: u32) -> Option<i32> {
        let _ = vr;
        None
    }

    /// Why input `var`'s first time derivative would be ignored with the parameters in `values`
    /// (FMI 2.0 section 4.2.1, canInterpolateInputs), or `None` if it is used. Ignored ones are
    /// not stored and the instance logs the reason as a note (fmi2OK, `logInfo`), so the host can
    /// see that the model holds what it does not interpolate (documented per input in
    /// README-fmu.md; the input itself is used, held over the step).
    fn input_derivative_ignored(values: &Values, var: &Variable) -> Option<String> {
        let _ = (values, var);
        None
    }

    /// Why setting input `var` to `value` has no effect with the parameters in `values` (e.g. a
    /// road height while the built-in road drives the wheels), or `None`. The value is stored all
    /// the same; the instance queues the reason as a [`Warnings`] entry once per instance, so a
    /// signal the host believes it is feeding is not silently ignored.
    fn input_ignored(values: &Values, var: &Variable, value: &Value) -> Option<String> {
        let _ = (values, var, value);
        None
    }

    /// A parameter-dependent value for an input the host has not set (a declared start is a
    /// constant): the value the model assumes instead, or `None` to keep the declared start.
    fn input_start(&self, vr: u32) -> Option<f64> {
        let _ = vr;
        None
    }

    /// Whether input `vr` may have an [`FmuModel::input_start`] (reading it then builds the model).
    fn has_input_start(vr: u32) -> bool {
        let _ = vr;
        false
    }

    /// Pushes the warnings raised since the last call, each once: about the configuration (its step
    /// too coarse for an accurate result) after fmi2ExitInitializationMode, about the results (the
    /// model leaving its range, an output it cannot compute in this configuration) after it and
    /// after each fmi2DoStep.
    fn warnings(&mut self, out: &mut Warnings) {
        let _ = out;
    }

    /// ∂ output / ∂ input at the current communication point (the direct feedthrough the
    /// ModelStructure declares; 0 where an output changes only in fmi2DoStep), for
    /// fmi2GetDirectionalDerivative under Co-Simulation.
    fn feedthrough(&self, output: u32, input: u32) -> f64 {
        let _ = (output, input);
        0.0
    }

    /// First time derivatives of Real outputs, in the order of `vrs`; `Err(vr)` for the first one
    /// whose derivative the model does not know.
    fn real_derivatives(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), u32>;

    /// The value of the Model Exchange variable `vr` (a Local `state.*` or `der(state.*)`) in
    /// this Co-Simulation state: the physical quantity the model's own integrators hold, computed
    /// when read (README-fmu.md, "Model Exchange variables under Co-Simulation"); `None` if the
    /// model has no such variable.
    fn local_real(&mut self, vr: u32) -> Option<f64> {
        let _ = vr;
        None
    }

    /// The event indicators (the table's `<ModelExchange>` count of them) in this state, from
    /// the same functions Model Exchange evaluates (FMI 3.0 declares them as Float64 variables).
    fn event_indicators(&self, out: &mut [f64]) {
        let _ = out;
    }
}

/// Whether the host may set `var` now: parameters before initialization ends, inputs always.
pub fn settable(var: &Variable, initialized: bool) -> Result<(), String> {
    use super::schema::Variability;
    match var.causality {
        Causality::Input => Ok(()),
        Causality::Parameter if !initialized || var.variability != Variability::Fixed => Ok(()),
        Causality::Parameter => Err(format!(
            "{} is a fixed parameter: it can be set only before fmi2ExitInitializationMode (use fmi2Reset)",
            var.name
        )),
        Causality::CalculatedParameter | Causality::Output => {
            Err(format!("{} is computed by the FMU and cannot be set", var.name))
        }
        Causality::Independent => Err(format!(
            "{} is the independent variable: the host moves it with the step and time functions",
            var.name
        )),
        Causality::Local => Err(format!(
            "{} is a continuous state or derivative: the FMU computes it (states are set with \
             fmi2SetContinuousStates)",
            var.name
        )),
    }
}
