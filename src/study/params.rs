//! The FullCar parameter set, independent of the FMI layer: every parameter's name, type, unit,
//! default, range and group declared once ([`PARAMETERS`]), and a checked set of values
//! ([`ParameterSet`]) that yields the simulator configuration.
//!
//! The vehicle rows are the physics' own (`model::PARAMETERS`, paper Table 1), the solver's
//! parameters and the `solver` row's description are the solver list's (`solver::SOLVERS`), the
//! rest ([`SETTINGS`]) is written here.
//! The FMU's parameter rows are made from this list (adding its value references), the command
//! line's `--set` and `--params`, and the `set` tables of duty-cycle and sweep files check their
//! values against it, so a name, a range and a message are the same everywhere.

use super::solver_row::SOLVER_DESCRIPTION;
use crate::model::elements::{ElementParam, PARAMETERS as ELEMENT_PARAMETERS};
use crate::model::params::{ParamInfo, Range, EXPOSURE_DURATION};
use crate::model::VehicleParams;
use crate::num::Num;
use crate::road::{CoherenceModel, RoadClass, RoadError, RoadSpec};
use crate::sim::{Coupling, Port, RoadSource, SimConfig};
use crate::solver::{SolverError, SolverInfo, MAX_STEP, MIN_STEP, SOLVERS};
use std::fmt;

/// A parameter's value type (FMI: Real or Integer; integers are held exactly as f64).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A real number.
    Real,
    /// A whole number in the range of i32 (the FMU's Integer).
    Integer,
}

/// What a parameter belongs to (which part of the configuration it sets).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Group {
    /// The vehicle of paper Table 1.
    Vehicle,
    /// The integrator and its internal step (`solver`, `solver.step`).
    Solver,
    /// A parameter of one solver, by name (`newmark.beta`, `newmark.gamma`).
    SolverParameter,
    /// Which road and which realisation: `road.source`, `road.class`, `road.seed`.
    Road,
    /// The built-in road's spectrum and coherence (the other `road.*`).
    RoadSpectrum,
    /// The daily exposure time of the comfort outputs.
    Exposure,
    /// Co-simulation settings: which subsystems are external, and the port forces' hold.
    Coupling,
    /// The nonlinear seat and suspension elements (`model::elements`; default the paper's
    /// linear ones).
    Element,
}

/// One parameter: everything the FMU row, `--set` and a study file need to know about it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Parameter {
    /// Name (FMU variable, `--set NAME`, the key of a file's `set` table).
    pub name: &'static str,
    /// Value type.
    pub kind: Kind,
    /// SI unit as the FMU's UnitDefinitions spell it; empty for a ratio or a code.
    pub unit: &'static str,
    /// Default (the FMU's start value).
    pub default: f64,
    /// Accepted values (inclusive).
    pub range: Range,
    /// Which part of the configuration it sets.
    pub group: Group,
    /// One-line description (the FMU row's).
    pub description: &'static str,
}

const fn real(
    name: &'static str,
    default: f64,
    unit: &'static str,
    min: f64,
    max: f64,
    group: Group,
    description: &'static str,
) -> Parameter {
    Parameter {
        name,
        kind: Kind::Real,
        unit,
        default,
        range: Range { min, max },
        group,
        description,
    }
}

const fn integer(
    name: &'static str,
    default: i32,
    min: i32,
    max: i32,
    group: Group,
    description: &'static str,
) -> Parameter {
    Parameter {
        name,
        kind: Kind::Integer,
        unit: "",
        default: default as f64,
        range: Range {
            min: min as f64,
            max: max as f64,
        },
        group,
        description,
    }
}

/// The vehicle row of `p` (paper Table 1).
const fn vehicle(p: &ParamInfo) -> Parameter {
    real(
        p.name,
        p.default,
        p.unit,
        p.range.min,
        p.range.max,
        Group::Vehicle,
        p.description,
    )
}

/// The largest road seed (the FMU's Integer is an i32).
pub const MAX_SEED: u64 = i32::MAX as u64;

/// The parameters that are neither the vehicle's nor a solver's, in the FMU table's order. The
/// first [`SETTINGS_BEFORE_INPUTS`] come before the FMU's inputs, the rest after them.
pub const SETTINGS: &[Parameter] = &[
    integer("solver", 1, 1, SOLVERS.len() as i32, Group::Solver, SOLVER_DESCRIPTION),
    real("solver.step", 0.001, "s", MIN_STEP, MAX_STEP, Group::Solver, "Internal integration step h; the communication step need not be a multiple of it"),
    integer("road.source", 1, 0, 1, Group::Road, "Road: 0 = the road.z_* inputs, 1 = built-in ISO 8608 random road"),
    integer("road.class", 5, 1, 8, Group::Road, "ISO 8608 road class 1..8 = A..H (5 = E, the paper's road)"),
    real("road.Gd_n0", 0.0, "m3", 0.0, 1.0, Group::RoadSpectrum, "Displacement PSD Gd(n0) at n0 = 0.1 cycles/m; 0 = the class's geometric mean"),
    integer("road.seed", 1, 0, MAX_SEED as i32, Group::Road, "Seed of the built-in road's random phases (same seed, same road)"),
    integer("road.coherence_model", 0, 0, 1, Group::RoadSpectrum, "How the left/right coherence gamma(n) of paper eq. 2 is read (a modelling assumption): 0 ordinary coherence, cross-spectrum gamma Gd (right = gamma left + sqrt(1 - gamma^2) independent); 1 squared coherence, right = sqrt(gamma) left + sqrt(1 - gamma) independent (tracks more alike, less roll)"),
    real("road.coherence_cutoff", 0.2, "1/m", 0.0, 100.0, Group::RoadSpectrum, "Left/right coherence cut-off nl, cycles/m (paper, after Fossati et al.)"),
    real("road.n_min", 0.011, "1/m", 1e-6, 100.0, Group::RoadSpectrum, "Lowest spatial frequency of the built-in road, cycles/m (< road.n_max, >= road.n_max / 4096)"),
    real("road.n_max", 2.83, "1/m", 1e-6, 100.0, Group::RoadSpectrum, "Highest spatial frequency of the built-in road, cycles/m"),
    real("road.waviness", 2.0, "", 0.5, 5.0, Group::RoadSpectrum, "Exponent w of the road PSD Gd(n) = Gd(n0) (n / n0)^-w (ISO 8608: 2)"),
    real("exposure.duration", 14400.0, "s", EXPOSURE_DURATION.min, EXPOSURE_DURATION.max, Group::Exposure, "Daily exposure time the comfort.A8 and comfort.aren outputs assume (paper: 4 x 1 h; at most one day)"),
    integer("seat.coupling", 0, 0, 1, Group::Coupling, "Seat: 0 built-in (paper eq. 6), 1 external (the seat DoF is dropped; seat_mount.* ports; seat and comfort outputs are 0)"),
    integer("tire.coupling", 0, 0, 1, Group::Coupling, "Tires: 0 built-in, 1 external (the four tire spring-dampers are dropped; wheel_*.f_z inputs)"),
    integer("coupling.extrapolation", 0, 0, 1, Group::Coupling, "Port forces between communication points when the host gives no input derivative: 0 held, 1 continued with the slope of the last two values set (first-order hold, for hosts that pass values only, e.g. libcosim, ecos)"),
    integer("seat.axes", 0, 0, 1, Group::Exposure, "Seat x and y health meters (Wd, 1.4) and roll and pitch comfort meters (We) from seat.a_x, seat.a_y, body.roll_acc, body.pitch_acc: 0 off (the comfort_x.*, comfort_y.* and three-axis comfort.* outputs are 0), 1 on (Co-Simulation: solver.step <= 0.001 s; Model Exchange: the meters are 32 more continuous states, whose derivatives are 0 while off)"),
    integer("seat.trade_offs", 0, 0, 1, Group::Exposure, "The seat designer's trade-offs (SEAT value, seat travel, suspension working space, dynamic tire load; ISO 10326-1 for the SEAT value): 0 off (the trade_offs.* outputs and the per-corner deflection_rms, deflection_peak, dynamic_load_ratio read 0 with trade_offs.valid = 0), 1 on from the start of the run (Co-Simulation with the built-in seat only, solver.step <= 0.001 s; Model Exchange refuses it: its integrator has no per-step meters)"),
    real("seat.end_stop_gap", crate::sim::trade_offs::DEFAULT_END_STOP_GAP, "m", crate::sim::trade_offs::END_STOP_GAP.min, crate::sim::trade_offs::END_STOP_GAP.max, Group::Exposure, "End-stop gap of the seat's travel relative to its mount (m, +-): trade_offs.beyond_end_stop is the share of the time beyond it (default 0.05, half a suspension seat's typical 100 mm stroke; used with seat.trade_offs = 1)"),
];

/// How many of [`SETTINGS`] the FMU table lists before its inputs (the couplings come after).
pub const SETTINGS_BEFORE_INPUTS: usize = 12;

/// The number of solver parameters of all solvers.
const fn solver_param_count(solvers: &[SolverInfo]) -> usize {
    let (mut n, mut i) = (0, 0);
    while i < solvers.len() {
        n += solvers[i].params.len();
        i += 1;
    }
    n
}

/// The row of the element parameter `e` (an Integer for the curves' point counts).
const fn element(e: &ElementParam) -> Parameter {
    let p = &e.info;
    let mut row = real(
        p.name,
        p.default,
        p.unit,
        p.range.min,
        p.range.max,
        Group::Element,
        p.description,
    );
    if e.integer {
        row.kind = Kind::Integer;
    }
    row
}

/// Every parameter: the vehicle (Table 1), `solver` and `solver.step`, the solvers' own
/// parameters, the other [`SETTINGS`], then the nonlinear elements (the FMU table's order).
pub const PARAMETERS: &[Parameter] = &all::<
    {
        crate::model::PARAMETERS.len()
            + solver_param_count(SOLVERS)
            + SETTINGS.len()
            + ELEMENT_PARAMETERS.len()
    },
>();

const fn all<const N: usize>() -> [Parameter; N] {
    let vehicle_rows = crate::model::PARAMETERS;
    let mut out = [SETTINGS[0]; N];
    let mut k = 0;
    let mut i = 0;
    while i < vehicle_rows.len() {
        out[k] = vehicle(&vehicle_rows[i]);
        k += 1;
        i += 1;
    }
    // `solver`, `solver.step`, then each solver's parameters, then the rest.
    out[k] = SETTINGS[0];
    out[k + 1] = SETTINGS[1];
    k += 2;
    let mut s = 0;
    while s < SOLVERS.len() {
        let ps = SOLVERS[s].params;
        let mut j = 0;
        while j < ps.len() {
            let p = &ps[j];
            out[k] = real(
                p.name,
                p.default,
                p.unit,
                p.min,
                p.max,
                Group::SolverParameter,
                p.description,
            );
            k += 1;
            j += 1;
        }
        s += 1;
    }
    i = 2;
    while i < SETTINGS.len() {
        out[k] = SETTINGS[i];
        k += 1;
        i += 1;
    }
    i = 0;
    while i < ELEMENT_PARAMETERS.len() {
        out[k] = element(&ELEMENT_PARAMETERS[i]);
        k += 1;
        i += 1;
    }
    out
}

/// The parameter called `name`.
pub fn parameter(name: &str) -> Option<&'static Parameter> {
    PARAMETERS.iter().find(|p| p.name == name)
}

fn index(name: &str) -> Option<usize> {
    PARAMETERS.iter().position(|p| p.name == name)
}

/// A refused parameter value or combination: the parameter, the value and what is allowed.
#[derive(Clone, Debug, PartialEq)]
pub enum ParameterError {
    /// No parameter has this name.
    Unknown(String),
    /// Not finite, outside the parameter's range, or not a whole number for an Integer.
    OutOfRange {
        /// The parameter.
        name: &'static str,
        /// The refused value.
        value: f64,
        /// Its type (an Integer is shown without a fraction).
        kind: Kind,
        /// The accepted values.
        range: Range,
    },
    /// A code in its range that names nothing, or a value the configuration cannot take.
    Invalid {
        /// The parameter.
        name: &'static str,
        /// The refused value.
        value: f64,
        /// What is allowed, in words.
        allowed: &'static str,
    },
    /// A solver parameter or combination the solver refuses (e.g. Newmark's β with γ).
    Solver(SolverError),
    /// A road spectrum value the road refuses.
    Road(RoadError),
    /// A nonlinear element's curve or combination (checked as a whole).
    Element(crate::model::elements::ElementError),
}

impl ParameterError {
    /// The parameter's name (the unknown name as given).
    pub fn name(&self) -> &str {
        match self {
            Self::Unknown(n) => n,
            Self::OutOfRange { name, .. } | Self::Invalid { name, .. } => name,
            Self::Solver(_) => "solver",
            Self::Road(e) => e.field(),
            Self::Element(e) => &e.name,
        }
    }
}

/// `value` as the parameter's type prints it.
struct Shown(f64, Kind);

impl fmt::Display for Shown {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.1 {
            Kind::Integer if self.0.fract() == 0.0 && self.0.abs() < 9.0e15 => {
                write!(f, "{}", self.0 as i64)
            }
            _ => Num(self.0).fmt(f),
        }
    }
}

impl fmt::Display for ParameterError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Unknown(name) => write!(f, "unknown parameter '{name}'"),
            Self::OutOfRange {
                name,
                value,
                kind,
                range,
            } => {
                let whole = if *kind == Kind::Integer && value.fract() != 0.0 {
                    "a whole number "
                } else {
                    ""
                };
                write!(
                    f,
                    "{name} = {} is invalid: must be {whole}in [{}, {}]",
                    Shown(*value, *kind),
                    Shown(range.min, *kind),
                    Shown(range.max, *kind)
                )
            }
            Self::Invalid {
                name,
                value,
                allowed,
            } => write!(
                f,
                "{name} = {} is invalid: must be {allowed}",
                Shown(*value, Kind::Integer)
            ),
            Self::Solver(e) => e.fmt(f),
            Self::Road(e) => e.fmt(f),
            Self::Element(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for ParameterError {}

impl From<SolverError> for ParameterError {
    fn from(e: SolverError) -> Self {
        Self::Solver(e)
    }
}

impl From<RoadError> for ParameterError {
    fn from(e: RoadError) -> Self {
        Self::Road(e)
    }
}

impl Parameter {
    /// Checks `value` against this parameter's range (and, for an Integer, that it is whole).
    pub fn check(&self, value: f64) -> Result<(), ParameterError> {
        let whole = self.kind == Kind::Real || value.fract() == 0.0;
        if value.is_finite() && whole && self.range.contains(value) {
            Ok(())
        } else {
            Err(ParameterError::OutOfRange {
                name: self.name,
                value,
                kind: self.kind,
                range: self.range,
            })
        }
    }
}

/// One value per parameter of [`PARAMETERS`], each checked against its row when set.
#[derive(Clone, Debug, PartialEq)]
pub struct ParameterSet {
    values: Vec<f64>,
}

impl Default for ParameterSet {
    /// Every parameter at its default.
    fn default() -> Self {
        Self {
            values: PARAMETERS.iter().map(|p| p.default).collect(),
        }
    }
}

impl ParameterSet {
    /// The set with each value read by `value` from a store that checked it against its
    /// parameter's row when it was written (the FMU's set-time check reads the same rows).
    pub fn from_checked(value: impl Fn(&Parameter) -> f64) -> Self {
        Self {
            values: PARAMETERS.iter().map(value).collect(),
        }
    }

    /// The value of the parameter called `name`.
    pub fn get(&self, name: &str) -> Option<f64> {
        index(name).map(|i| self.values[i])
    }

    /// Sets the parameter called `name` after checking it; on error nothing changes.
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), ParameterError> {
        let i = index(name).ok_or_else(|| ParameterError::Unknown(name.to_string()))?;
        PARAMETERS[i].check(value)?;
        self.values[i] = value;
        Ok(())
    }

    /// Every parameter with its value, in [`PARAMETERS`] order.
    pub fn iter(&self) -> impl Iterator<Item = (&'static Parameter, f64)> + '_ {
        PARAMETERS.iter().zip(self.values.iter().copied())
    }

    fn value(&self, name: &str) -> f64 {
        self.get(name).unwrap_or(f64::NAN)
    }

    /// An Integer parameter's value (held exactly; a value that is not whole reads as invalid).
    fn code(&self, name: &str) -> i64 {
        let x = self.value(name);
        if x.fract() == 0.0 && x.abs() < 9.0e15 {
            x as i64
        } else {
            i64::MIN
        }
    }

    /// The vehicle (Table 1 with the values set).
    pub fn vehicle(&self) -> VehicleParams {
        let mut v = VehicleParams::default();
        for p in crate::model::PARAMETERS {
            *(p.slot)(&mut v) = self.value(p.name);
        }
        for e in ELEMENT_PARAMETERS {
            *(e.info.slot)(&mut v) = self.value(e.info.name);
        }
        v
    }

    /// The couplings `seat.coupling` and `tire.coupling` describe.
    pub fn coupling(&self) -> Result<Coupling, ParameterError> {
        let port = |name: &'static str| match self.code(name) {
            0 => Ok(Port::Builtin),
            1 => Ok(Port::External),
            c => Err(ParameterError::Invalid {
                name,
                value: c as f64,
                allowed: "0 (built-in) or 1 (external)",
            }),
        };
        Ok(Coupling {
            seat: port("seat.coupling")?,
            tires: port("tire.coupling")?,
        })
    }

    /// Whether the port forces continue with their last slope (`coupling.extrapolation` = 1).
    pub fn force_extrapolation(&self) -> bool {
        self.code("coupling.extrapolation") == 1
    }

    /// The simulator configuration: the vehicle, the solver with its parameters by name, the
    /// internal step, the road (the built-in ISO 8608 road with its spectrum, or the inputs) and
    /// the exposure time. The solver's own checks (Newmark's β with γ) run here; the road as a
    /// whole is checked where it is built ([`RoadSpec::validate`]).
    pub fn config(&self) -> Result<SimConfig, ParameterError> {
        let vehicle = self.vehicle();
        vehicle
            .elements
            .validate()
            .map_err(ParameterError::Element)?;
        let solver = crate::solver::list::by_code(self.code("solver"))?
            .kind_with(|name| self.value(name))?;
        let road = match self.code("road.source") {
            0 => RoadSource::External,
            1 => {
                let code = self.code("road.class");
                let class = RoadClass::from_index(code).ok_or(ParameterError::Invalid {
                    name: "road.class",
                    value: code as f64,
                    allowed: "1..8 (A..H)",
                })?;
                let seed = self.code("road.seed");
                let seed = u64::try_from(seed).map_err(|_| ParameterError::Invalid {
                    name: "road.seed",
                    value: seed as f64,
                    allowed: ">= 0",
                })?;
                let mut spec = RoadSpec::iso8608(class, seed);
                let gd = self.value("road.Gd_n0");
                if gd > 0.0 {
                    spec.gd_n0 = gd;
                }
                spec.coherence_cutoff = self.value("road.coherence_cutoff");
                spec.n_min = self.value("road.n_min");
                spec.n_max = self.value("road.n_max");
                spec.waviness = self.value("road.waviness");
                spec.coherence_model =
                    CoherenceModel::from_code(self.code("road.coherence_model"))?;
                RoadSource::Builtin(spec)
            }
            s => {
                return Err(ParameterError::Invalid {
                    name: "road.source",
                    value: s as f64,
                    allowed: "0 (inputs) or 1 (built-in)",
                })
            }
        };
        Ok(SimConfig {
            vehicle,
            solver,
            step: self.value("solver.step"),
            road,
            exposure_duration: self.value("exposure.duration"),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_defaults_give_the_default_configuration() {
        let cfg = ParameterSet::default().config().unwrap();
        let d = SimConfig::default();
        assert_eq!(cfg.vehicle, d.vehicle);
        assert_eq!(cfg.solver, d.solver);
        assert_eq!(cfg.step, d.step);
        assert_eq!(cfg.exposure_duration, d.exposure_duration);
        match (cfg.road, d.road) {
            (RoadSource::Builtin(a), RoadSource::Builtin(b)) => assert_eq!(a, b),
            _ => panic!("the default road is the built-in one"),
        }
        assert!(ParameterSet::default().coupling().unwrap().is_builtin());
    }

    #[test]
    fn names_are_unique_and_defaults_in_range() {
        for (i, a) in PARAMETERS.iter().enumerate() {
            assert!(
                PARAMETERS[i + 1..].iter().all(|b| b.name != a.name),
                "{}",
                a.name
            );
            assert_eq!(a.check(a.default), Ok(()), "{}", a.name);
        }
        assert_eq!(SETTINGS[SETTINGS_BEFORE_INPUTS].name, "seat.coupling");
    }

    #[test]
    fn a_refused_value_names_the_parameter_the_value_and_the_range_and_changes_nothing() {
        let mut s = ParameterSet::default();
        let e = s.set("seat.k", 0.0).unwrap_err();
        assert_eq!(e.to_string(), "seat.k = 0 is invalid: must be in [1, 1e9]");
        assert_eq!(e.name(), "seat.k");
        let e = s.set("road.class", 9.0).unwrap_err();
        assert_eq!(
            e.to_string(),
            "road.class = 9 is invalid: must be in [1, 8]"
        );
        let e = s.set("road.class", 2.5).unwrap_err();
        assert_eq!(
            e.to_string(),
            "road.class = 2.5 is invalid: must be a whole number in [1, 8]"
        );
        assert!(matches!(
            s.set("seat.kk", 1.0),
            Err(ParameterError::Unknown(_))
        ));
        assert_eq!(s, ParameterSet::default());
        s.set("geometry.lf", 1.5).unwrap();
        s.set("road.class", 3.0).unwrap();
        let cfg = s.config().unwrap();
        assert_eq!(cfg.vehicle.lf, 1.5);
        match cfg.road {
            RoadSource::Builtin(r) => {
                assert_eq!(r.gd_n0, RoadClass::C.gd_n0(crate::road::Bound::Mean))
            }
            _ => panic!("built-in road"),
        }
    }

    #[test]
    fn the_solver_checks_its_parameters_by_name() {
        let mut s = ParameterSet::default();
        s.set("newmark.beta", 0.25).unwrap();
        s.set("newmark.gamma", 1.0).unwrap();
        let e = s.config().unwrap_err();
        assert!(matches!(e, ParameterError::Solver(_)), "{e}");
        assert!(e.to_string().contains("newmark.beta"), "{e}");
    }
}
