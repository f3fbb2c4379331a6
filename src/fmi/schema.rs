//! The FMI 2.0 interface description, as plain data: one [`ModelInfo`] per model drives the
//! generated modelDescription.xml (`crate::package`), the GUID and the get/set dispatch.

/// FMI 2.0 base type of a scalar variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VarType {
    /// `fmi2Real` (f64).
    Real,
    /// `fmi2Integer` (i32); selectors are Integers because libcosim and ecos cannot set Enumerations.
    Integer,
    /// `fmi2Boolean`.
    Boolean,
    /// `fmi2String`.
    String,
}

/// FMI 2.0 `causality`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    /// Set by the host before initialization.
    Parameter,
    /// Computed from parameters during initialization (no start value).
    CalculatedParameter,
    /// Set by the host at communication points.
    Input,
    /// Computed by the FMU.
    Output,
    /// Computed by the FMU, not an output: the Model Exchange continuous states and their
    /// derivatives.
    Local,
    /// The independent variable, time ([`TIME`]; declared under FMI 3.0 only, where a model
    /// description needs exactly one).
    Independent,
}

/// FMI 2.0 `variability`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    /// Changes only before initialization ends.
    Fixed,
    /// Changes only at discrete instants (counters).
    Discrete,
    /// Changes at any communication point.
    Continuous,
}

/// FMI 2.0 `initial`; `Omitted` writes no attribute (required for inputs).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    /// No `initial` attribute.
    Omitted,
    /// The start value is used as is.
    Exact,
    /// Computed by the FMU; no start value allowed.
    Calculated,
}

/// A start value of the variable's type, or none for calculated variables.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Start {
    /// No start value (initial = calculated).
    None,
    /// Real start value.
    Real(f64),
    /// Integer start value.
    Integer(i32),
    /// Boolean start value.
    Boolean(bool),
    /// String start value.
    String(&'static str),
}

/// What an unknown depends on, for ModelStructure.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Deps {
    /// No `dependencies` attribute: depends on every known.
    All,
    /// `dependencies=""`: only through the internal state (no direct feedthrough).
    None,
    /// On exactly these variables (by name).
    On(&'static [&'static str]),
    /// On every parameter (causality parameter) and these variables (by name): for initial
    /// unknowns, whose value follows the parameters and, of the inputs, only these.
    ParametersAnd(&'static [&'static str]),
}

/// One scalar variable: the single source of truth for modelDescription.xml and get/set dispatch.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Variable {
    /// Structured FMI name.
    pub name: &'static str,
    /// Value reference (unique per type).
    pub vr: u32,
    /// Base type.
    pub ty: VarType,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// Initial.
    pub initial: Initial,
    /// Start value.
    pub start: Start,
    /// Unit name (declared in the model's units), "" for none.
    pub unit: &'static str,
    /// Inclusive minimum written to the XML and checked at set time.
    pub min: Option<f64>,
    /// Inclusive maximum written to the XML and checked at set time.
    pub max: Option<f64>,
    /// Description (parameters carry the paper's symbol).
    pub description: &'static str,
    /// Dependencies of an output at communication points (ModelStructure/Outputs).
    pub output_deps: Deps,
    /// Dependencies during initialization (ModelStructure/InitialUnknowns).
    pub initial_deps: Deps,
    /// For a state derivative (Model Exchange): the name of its state (written as the index of
    /// that state in the `derivative` attribute).
    pub derivative_of: Option<&'static str>,
}

/// A unit and its SI base-unit exponents (kg, m, s, A, K, mol, cd, rad), if integer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UnitDef {
    /// Unit name as used by variables.
    pub name: &'static str,
    /// Exponents of kg, m, s, A, K, mol, cd, rad; `None` when not expressible (m/s^1.75).
    pub base: Option<[i32; 8]>,
}

/// Co-Simulation capability flags, written to the XML and honoured by the exports.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Capabilities {
    /// The communication step may change between calls.
    pub can_handle_variable_communication_step_size: bool,
    /// fmi2SetRealInputDerivatives (order 1) is used to extrapolate inputs within a step.
    pub can_interpolate_inputs: bool,
    /// Highest order fmi2GetRealOutputDerivatives provides.
    pub max_output_derivative_order: u32,
    /// fmi2Get/SetFMUstate work.
    pub can_get_and_set_fmu_state: bool,
    /// fmi2(De)SerializeFMUstate work.
    pub can_serialize_fmu_state: bool,
    /// fmi2GetDirectionalDerivative works.
    pub provides_directional_derivative: bool,
}

/// Model Exchange capability flags (the `<ModelExchange>` element); a model without them is
/// Co-Simulation only.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeCapabilities {
    /// fmi2Get/SetFMUstate work under Model Exchange.
    pub can_get_and_set_fmu_state: bool,
    /// fmi2(De)SerializeFMUstate work under Model Exchange.
    pub can_serialize_fmu_state: bool,
    /// fmi2GetDirectionalDerivative works under Model Exchange.
    pub provides_directional_derivative: bool,
    /// Whether the host may skip fmi2CompletedIntegratorStep.
    pub completed_integrator_step_not_needed: bool,
    /// The event indicators, in order (FMI 2.0 declares their number, FMI 3.0 each one as a
    /// variable with an `<EventIndicator>` element).
    pub event_indicators: &'static [EventIndicator],
    /// The knowns any output may depend on in continuous-time mode (by name: the states and the
    /// inputs that act at once), added to each output's declared dependencies.
    pub output_knowns: &'static [&'static str],
}

/// One event indicator of a Model Exchange model: a function of the states and inputs whose sign
/// change is an event the host's integrator must locate. FMI 3.0 makes it a Float64 variable
/// (causality local, read under Model Exchange); FMI 2.0 has only their number.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EventIndicator {
    /// Structured FMI name (`event.stop_upper`).
    pub name: &'static str,
    /// Value reference, unique among the model's variables.
    pub vr: u32,
    /// Unit name (declared in the model's units).
    pub unit: &'static str,
    /// What it is and where it changes sign.
    pub description: &'static str,
}

impl MeCapabilities {
    /// The number of event indicators.
    pub const fn number_of_event_indicators(&self) -> u32 {
        self.event_indicators.len() as u32
    }
}

/// Everything the model description says about one model.
#[derive(Clone, Copy, Debug)]
pub struct ModelInfo {
    /// `modelName`.
    pub model_name: &'static str,
    /// `modelIdentifier`: the binary's and the archive's name.
    pub model_identifier: &'static str,
    /// Model description text.
    pub description: &'static str,
    /// Model version.
    pub version: &'static str,
    /// Capability flags.
    pub capabilities: Capabilities,
    /// Model Exchange flags, if the model provides Model Exchange.
    pub model_exchange: Option<MeCapabilities>,
    /// Every unit a variable uses.
    pub units: &'static [UnitDef],
    /// Log categories (name, description); the first ones are the standard status categories.
    pub log_categories: &'static [(&'static str, &'static str)],
    /// DefaultExperiment: start, stop, tolerance, step size.
    pub default_experiment: [f64; 4],
    /// The variables, in the order they appear in the XML.
    pub variables: &'static [Variable],
    /// FMI 3.0 array views of scalar variables (wheel quantities); empty when there are none.
    pub arrays: &'static [ArrayVar],
}

/// An FMI 3.0 array variable (`<Dimension start="n"/>`) whose elements are scalar variables of
/// the same table, in order: getting or setting the array gets or sets those scalars, so the two
/// names are one storage. Type, causality, variability, initial, unit and ranges are the
/// elements' (which must agree); FMI 2.0 has no arrays and does not show them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArrayVar {
    /// Structured FMI name (`wheel.z`).
    pub name: &'static str,
    /// Value reference, unique among the model's variables of every type.
    pub vr: u32,
    /// Description.
    pub description: &'static str,
    /// The element variables' names, in array order.
    pub elements: &'static [&'static str],
}

/// FNV-1a (64 bit) over `bytes`, continuing from `h`.
pub const fn fnv1a(mut h: u64, bytes: &[u8]) -> u64 {
    let mut i = 0;
    while i < bytes.len() {
        h ^= bytes[i] as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
        i += 1;
    }
    h
}

/// A GUID-shaped identifier of `text`: two FNV-1a hashes with different offsets (`salt` makes
/// the FMI 3.0 token differ from the 2.0 GUID of the same text).
fn hash_id(text: &str, salt: u64) -> String {
    let a = fnv1a(0xcbf2_9ce4_8422_2325 ^ salt, text.as_bytes());
    let b = fnv1a(0x6c62_272e_07bb_0142 ^ salt, text.as_bytes());
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        a >> 32,
        (a >> 16) & 0xffff,
        a & 0xffff,
        b >> 48,
        b & 0xffff_ffff_ffff
    )
}

impl ModelInfo {
    /// The GUID: two FNV-1a hashes (different offsets) of everything a host binds to (identifier,
    /// capability flags, units, every variable's attributes). It changes exactly when the interface
    /// changes, and fmi2Instantiate rejects any other.
    pub fn guid(&self) -> String {
        hash_id(&self.interface_text(), 0)
    }

    /// Canonical text of the interface, hashed by [`ModelInfo::guid`]. The Model Exchange
    /// additions (its flags, a derivative's state) are written only where present, so a model
    /// without Model Exchange keeps the GUID it had before they existed.
    pub fn interface_text(&self) -> String {
        let mut s = format!(
            "{}|{}|{}|{:?}|{:?}|{:?}",
            self.model_name,
            self.model_identifier,
            self.version,
            self.capabilities,
            self.default_experiment,
            self.log_categories
        );
        if let Some(me) = &self.model_exchange {
            s.push_str(&format!("|{me:?}"));
        }
        s.push('\n');
        for u in self.units {
            s.push_str(&format!("{u:?}\n"));
        }
        for v in self.variables {
            let text = format!("{v:?}");
            s.push_str(&text.replace(", derivative_of: None", ""));
            s.push('\n');
        }
        s
    }

    /// The variable called `name`.
    pub fn variable(&self, name: &str) -> Option<&'static Variable> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// The FMI 3.0 instantiationToken: the GUID's hash over the interface text and the array
    /// views, so it changes whenever the FMI 3.0 interface does (and a 2.0 GUID never matches).
    pub fn instantiation_token(&self) -> String {
        let mut text = self.interface_text();
        for a in self.arrays {
            text.push_str(&format!("{a:?}\n"));
        }
        hash_id(&text, 3)
    }

    /// The array view with value reference `vr`.
    pub fn array(&self, vr: u32) -> Option<&'static ArrayVar> {
        self.arrays.iter().find(|a| a.vr == vr)
    }

    /// The element variables of `a`, in array order (every name is in the table: a test checks).
    pub fn elements(&self, a: &ArrayVar) -> Vec<&'static Variable> {
        a.elements.iter().filter_map(|n| self.variable(n)).collect()
    }
}

/// The independent variable of every model under FMI 3.0 (value reference 0, free in every
/// table): reading it gives the instance's current time; it cannot be set.
pub const TIME: Variable = Variable {
    name: "time",
    vr: 0,
    causality: Causality::Independent,
    variability: Variability::Continuous,
    initial: Initial::Omitted,
    description: "Simulation time",
    ..BASE
};

/// The fields every constructor shares (a fixed Real parameter, no start, depending on every
/// known); each constructor states only what differs.
pub const BASE: Variable = Variable {
    name: "",
    vr: 0,
    ty: VarType::Real,
    causality: Causality::Parameter,
    variability: Variability::Fixed,
    initial: Initial::Exact,
    start: Start::None,
    unit: "",
    min: None,
    max: None,
    description: "",
    output_deps: Deps::All,
    initial_deps: Deps::All,
    derivative_of: None,
};

/// An output computed by the FMU without direct feedthrough (it changes only in fmi2DoStep).
const OUTPUT: Variable = Variable {
    causality: Causality::Output,
    variability: Variability::Continuous,
    initial: Initial::Calculated,
    output_deps: Deps::None,
    ..BASE
};

/// A fixed Real parameter with a start value.
pub const fn real_param(
    name: &'static str,
    vr: u32,
    start: f64,
    unit: &'static str,
    min: Option<f64>,
    max: Option<f64>,
    description: &'static str,
) -> Variable {
    Variable {
        name,
        vr,
        start: Start::Real(start),
        unit,
        min,
        max,
        description,
        ..BASE
    }
}

/// A fixed Integer parameter (a selector or a seed) with a start value.
pub const fn int_param(
    name: &'static str,
    vr: u32,
    start: i32,
    min: i32,
    max: i32,
    description: &'static str,
) -> Variable {
    Variable {
        name,
        vr,
        ty: VarType::Integer,
        start: Start::Integer(start),
        min: Some(min as f64),
        max: Some(max as f64),
        description,
        ..BASE
    }
}

/// A continuous Real input (no `initial` attribute, as FMI 2.0 requires for inputs).
pub const fn real_input(
    name: &'static str,
    vr: u32,
    start: f64,
    unit: &'static str,
    min: Option<f64>,
    description: &'static str,
) -> Variable {
    Variable {
        name,
        vr,
        causality: Causality::Input,
        variability: Variability::Continuous,
        initial: Initial::Omitted,
        start: Start::Real(start),
        unit,
        min,
        description,
        ..BASE
    }
}

impl Variable {
    /// The same output with direct feedthrough from the named inputs (FMI 2.0 ModelStructure
    /// `dependencies`): its value changes as soon as one of them is set.
    pub const fn feedthrough(mut self, inputs: &'static [&'static str]) -> Self {
        self.output_deps = Deps::On(inputs);
        self
    }

    /// The same output with these dependencies at initialization (ModelStructure/InitialUnknowns),
    /// instead of "every known".
    pub const fn initial(mut self, deps: Deps) -> Self {
        self.initial_deps = deps;
        self
    }
}

/// A continuous Real output without direct feedthrough (it changes only in fmi2DoStep); see
/// [`Variable::feedthrough`] for one that follows its inputs at once.
pub const fn real_output(
    name: &'static str,
    vr: u32,
    unit: &'static str,
    description: &'static str,
) -> Variable {
    Variable {
        name,
        vr,
        unit,
        description,
        ..OUTPUT
    }
}

/// A Real calculated parameter depending on the listed parameters.
pub const fn real_calculated(
    name: &'static str,
    vr: u32,
    unit: &'static str,
    deps: &'static [&'static str],
    description: &'static str,
) -> Variable {
    Variable {
        name,
        vr,
        causality: Causality::CalculatedParameter,
        initial: Initial::Calculated,
        unit,
        description,
        initial_deps: Deps::On(deps),
        ..BASE
    }
}

/// A discrete Integer output (a counter) without direct feedthrough.
pub const fn int_output(name: &'static str, vr: u32, description: &'static str) -> Variable {
    Variable {
        name,
        vr,
        ty: VarType::Integer,
        variability: Variability::Discrete,
        description,
        ..OUTPUT
    }
}

/// A Model Exchange continuous state (causality local, computed at initialization).
pub const fn real_state(
    name: &'static str,
    vr: u32,
    unit: &'static str,
    description: &'static str,
) -> Variable {
    Variable {
        causality: Causality::Local,
        output_deps: Deps::All,
        initial_deps: Deps::All,
        ..real_output(name, vr, unit, description)
    }
}

/// The derivative of state `state` (its `derivative` attribute), depending on exactly `deps`
/// (ModelStructure/Derivatives).
pub const fn real_derivative(
    name: &'static str,
    vr: u32,
    unit: &'static str,
    state: &'static str,
    deps: &'static [&'static str],
    description: &'static str,
) -> Variable {
    Variable {
        derivative_of: Some(state),
        output_deps: Deps::On(deps),
        ..real_state(name, vr, unit, description)
    }
}

/// `parts` one after the other: a table assembled from rows built elsewhere (the vehicle
/// parameters from the physics' list, the outputs with their accessors).
///
/// # Panics
/// At compile time, if `N` is not the total length.
pub const fn concat<const N: usize>(parts: &[&[Variable]]) -> [Variable; N] {
    let mut out = [BASE; N];
    let mut k = 0;
    let mut p = 0;
    while p < parts.len() {
        let mut i = 0;
        while i < parts[p].len() {
            out[k] = parts[p][i];
            k += 1;
            i += 1;
        }
        p += 1;
    }
    assert!(k == N, "concat: N is not the total length");
    out
}

/// One output row: the variable and how the model computes it (`read`: an [`Accessor`] of the
/// model state, or a model's own kind of signal). The model answers a value reference with its
/// row ([`output_row`]), so adding an output is one row.
pub struct Row<R: 'static> {
    /// The variable.
    pub var: Variable,
    /// How its value (and rate) are computed.
    pub read: R,
}

/// An output's value and, where the model knows it, its time derivative
/// (fmi2GetRealOutputDerivatives), on the model state `S`.
pub struct Accessor<S: 'static> {
    /// Its value.
    pub value: fn(&S) -> f64,
    /// Its first time derivative, if known.
    pub rate: Option<fn(&S) -> f64>,
}

/// An output row without a known rate.
pub const fn row<S>(var: Variable, value: fn(&S) -> f64) -> Row<Accessor<S>> {
    Row {
        var,
        read: Accessor { value, rate: None },
    }
}

/// An output row with its rate.
pub const fn row_with_rate<S>(
    var: Variable,
    value: fn(&S) -> f64,
    rate: fn(&S) -> f64,
) -> Row<Accessor<S>> {
    Row {
        var,
        read: Accessor {
            value,
            rate: Some(rate),
        },
    }
}

/// The variables of `rows`, for [`concat()`].
pub const fn row_vars<R, const N: usize>(rows: &[Row<R>]) -> [Variable; N] {
    let mut out = [BASE; N];
    let mut i = 0;
    while i < N {
        out[i] = rows[i].var;
        i += 1;
    }
    out
}

/// The output row of type `ty` with value reference `vr`.
pub fn output_row<R>(rows: &'static [Row<R>], ty: VarType, vr: u32) -> Option<&'static Row<R>> {
    rows.iter().find(|r| r.var.vr == vr && r.var.ty == ty)
}

/// Every unit any model uses, with its SI base-unit exponents (kg, m, s, A, K, mol, cd, rad),
/// stated once; a model lists the names it declares ([`units`]).
#[rustfmt::skip]
pub const UNITS: &[UnitDef] = &[
    UnitDef { name: "kg", base: Some([1, 0, 0, 0, 0, 0, 0, 0]) },
    UnitDef { name: "N/m", base: Some([1, 0, -2, 0, 0, 0, 0, 0]) },
    UnitDef { name: "N.s/m", base: Some([1, 0, -1, 0, 0, 0, 0, 0]) },
    UnitDef { name: "m", base: Some([0, 1, 0, 0, 0, 0, 0, 0]) },
    UnitDef { name: "kg.m2", base: Some([1, 2, 0, 0, 0, 0, 0, 0]) },
    UnitDef { name: "s", base: Some([0, 0, 1, 0, 0, 0, 0, 0]) },
    UnitDef { name: "m3", base: Some([0, 3, 0, 0, 0, 0, 0, 0]) },
    UnitDef { name: "1/m", base: Some([0, -1, 0, 0, 0, 0, 0, 0]) },
    UnitDef { name: "m/s", base: Some([0, 1, -1, 0, 0, 0, 0, 0]) },
    UnitDef { name: "m/s2", base: Some([0, 1, -2, 0, 0, 0, 0, 0]) },
    UnitDef { name: "rad", base: Some([0, 0, 0, 0, 0, 0, 0, 1]) },
    UnitDef { name: "rad/s", base: Some([0, 0, -1, 0, 0, 0, 0, 1]) },
    UnitDef { name: "rad/s2", base: Some([0, 0, -2, 0, 0, 0, 0, 1]) },
    UnitDef { name: "N", base: Some([1, 1, -2, 0, 0, 0, 0, 0]) },
    UnitDef { name: "Hz", base: Some([0, 0, -1, 0, 0, 0, 0, 0]) },
    // ISO 2631-1's dose values (VDV, MSDV): no integer exponents.
    UnitDef { name: "m/s1.75", base: None },
    UnitDef { name: "m/s1.5", base: None },
];

/// Whether two strings are equal, in a `const` context (the tables' name look-ups).
pub(crate) const fn str_eq(a: &str, b: &str) -> bool {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    if a.len() != b.len() {
        return false;
    }
    let mut i = 0;
    while i < a.len() {
        if a[i] != b[i] {
            return false;
        }
        i += 1;
    }
    true
}

/// The [`UNITS`] called `names`, in that order.
///
/// # Panics
/// At compile time, for a name [`UNITS`] does not define.
pub const fn units<const N: usize>(names: [&str; N]) -> [UnitDef; N] {
    let mut out = [UNITS[0]; N];
    let mut i = 0;
    while i < N {
        let mut k = 0;
        while !str_eq(UNITS[k].name, names[i]) {
            k += 1;
            assert!(k < UNITS.len(), "unit not in UNITS");
        }
        out[i] = UNITS[k];
        i += 1;
    }
    out
}
