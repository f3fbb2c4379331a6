//! The FullCar FMU's interface, as plain data: the variable table that the model description,
//! the get/set dispatch, the CLI's `--outputs` and the interface documentation all read.

use super::schema::*;
use crate::comfort::three_axis::Highest;
use crate::model::elements::PARAMETERS as ELEMENTS;
use crate::model::params::{ParamInfo, PARAMETERS};
use crate::sim::seat_axes::SeatAxesMetrics;
use crate::sim::trade_offs::TradeOffs;
use crate::sim::{LiftOff, Outputs};
use crate::study::params as study;

/// Value references of the FullCar variables, unique across types (FMI 3.0 requires it; the FMI 2.0
/// interface uses the same numbers).
pub mod vr {
    use crate::model::NWHEEL;
    use crate::sim::continuous::{AXES, N_STATES};
    use std::ops::Range;

    /// First vehicle parameter; vehicle parameter i of `PARAMETERS` has value reference 1 + i.
    pub const VEHICLE_FIRST: u32 = 1;
    /// One past the last vehicle parameter.
    pub const VEHICLE_END: u32 = VEHICLE_FIRST + crate::model::PARAMETERS.len() as u32;
    /// solver.step
    pub const SOLVER_STEP: u32 = 30;
    /// The solvers' parameters, in the order of the solver list (newmark.beta, newmark.gamma).
    pub const SOLVER_PARAM_FIRST: u32 = 31;
    /// One past the last value reference free for solver parameters.
    pub const SOLVER_PARAM_END: u32 = 40;
    /// road.Gd_n0
    pub const ROAD_GD_N0: u32 = 40;
    /// road.coherence_cutoff
    pub const ROAD_COHERENCE: u32 = 41;
    /// road.n_min
    pub const ROAD_N_MIN: u32 = 42;
    /// road.n_max
    pub const ROAD_N_MAX: u32 = 43;
    /// road.waviness
    pub const ROAD_WAVINESS: u32 = 44;
    /// exposure.duration
    pub const EXPOSURE: u32 = 50;
    /// speed (input)
    pub const SPEED: u32 = 60;
    /// road.z_fr, road.z_fl, road.z_rr, road.z_rl (inputs) start here.
    pub const ROAD_Z_FIRST: u32 = 61;
    /// The first output (each output row states its own value reference).
    pub const OUTPUT_FIRST: u32 = 100;
    /// modal.f1 .. modal.f8 start here.
    pub const MODAL_FIRST: u32 = 200;
    /// modal.f8, the last natural frequency.
    pub const MODAL_LAST: u32 = MODAL_FIRST + crate::model::NDOF as u32 - 1;
    /// tire_fr.force .. tire_rl.force (outputs) start here.
    pub const TIRE_FORCE_OUTPUT_FIRST: u32 = 124;
    /// solver.cfd_max_step
    pub const CFD_MAX_STEP: u32 = 210;
    /// Integer `solver`.
    pub const SOLVER: u32 = 501;
    /// Integer `road.source`.
    pub const ROAD_SOURCE: u32 = 502;
    /// Integer `road.class`.
    pub const ROAD_CLASS: u32 = 503;
    /// Integer `road.seed`.
    pub const ROAD_SEED: u32 = 504;
    /// Integer `seat.coupling`.
    pub const SEAT_COUPLING: u32 = 505;
    /// Integer `tire.coupling`.
    pub const TIRE_COUPLING: u32 = 506;
    /// coupling.extrapolation
    pub const COUPLING_EXTRAPOLATION: u32 = 507;
    /// Integer `road.coherence_model`.
    pub const ROAD_COHERENCE_MODEL: u32 = 508;
    /// Integer output `tire.lift_off_count`.
    pub const LIFT_OFF_COUNT: u32 = 510;
    /// Whether the seat's x and y meters run (`seat.axes`).
    pub const SEAT_AXES: u32 = 509;
    /// Whether the seat designer's trade-offs are measured (`seat.trade_offs`).
    pub const TRADE_OFFS: u32 = 511;
    /// seat.end_stop_gap (m).
    pub const END_STOP_GAP: u32 = 51;
    /// The trade-off outputs (trade_offs.valid, the SEAT value, ..., the tire loads) start here.
    pub const TRADE_OFF_FIRST: u32 = 180;
    /// seat_mount.f_z (input).
    pub const SEAT_FORCE: u32 = 70;
    /// wheel_fr.f_z .. wheel_rl.f_z (inputs) start here.
    pub const TIRE_FORCE_FIRST: u32 = 71;
    /// tire_fr.f_static .. tire_rl.f_static (calculated) start here.
    pub const F_STATIC_FIRST: u32 = 220;
    /// tire_rl.f_static, the last static load.
    pub const F_STATIC_LAST: u32 = F_STATIC_FIRST + crate::model::NWHEEL as u32 - 1;
    /// Real calculated parameters expected.valid, expected.aw, ... (the stationary method).
    pub const EXPECTED_FIRST: u32 = 230;
    /// The seven expected.* value references.
    pub const EXPECTED: Range<u32> = EXPECTED_FIRST..EXPECTED_FIRST + 7;
    /// Model Exchange continuous states start here (the 27 before the seat axes', in the order
    /// of sim::continuous).
    pub const STATE_FIRST: u32 = 300;
    /// Their derivatives start here, in the same order.
    pub const DERIVATIVE_FIRST: u32 = 340;
    /// The seat-axis meters' states (sim::continuous::AXES on) start here: 300..340 is full.
    pub const AXIS_STATE_FIRST: u32 = 600;
    /// Their derivatives start here.
    pub const AXIS_DERIVATIVE_FIRST: u32 = 640;
    /// road.v_fr .. road.v_rl (inputs: the road rates under Model Exchange) start here.
    pub const ROAD_V_FIRST: u32 = 380;
    /// The FMI 3.0 per-wheel arrays (road.z, road.v, ...) start here, in table order.
    pub const ARRAY_FIRST: u32 = 400;
    /// The nonlinear elements' parameters (`model::elements::PARAMETERS`) start here, in
    /// their table's order.
    pub const ELEMENT_FIRST: u32 = 1000;

    /// Four per-wheel value references from `first` (fr, fl, rr, rl).
    const fn wheels(first: u32) -> Range<u32> {
        first..first + NWHEEL as u32
    }
    /// road.z_fr .. road.z_rl.
    pub const ROAD_Z: Range<u32> = wheels(ROAD_Z_FIRST);
    /// road.v_fr .. road.v_rl.
    pub const ROAD_V: Range<u32> = wheels(ROAD_V_FIRST);
    /// wheel_fr.f_z .. wheel_rl.f_z.
    pub const TIRE_FORCE: Range<u32> = wheels(TIRE_FORCE_FIRST);
    /// The Model Exchange states state.* before the seat axes'.
    pub const STATES: Range<u32> = STATE_FIRST..STATE_FIRST + AXES as u32;
    /// The seat axes' states.
    pub const AXIS_STATES: Range<u32> = AXIS_STATE_FIRST..AXIS_STATE_FIRST + (N_STATES - AXES) as u32;

    /// The value reference of state `i` (sim::continuous order).
    pub const fn state(i: usize) -> u32 {
        if i < AXES {
            STATE_FIRST + i as u32
        } else {
            AXIS_STATE_FIRST + (i - AXES) as u32
        }
    }

    /// The value reference of the derivative of state `i`.
    pub const fn derivative(i: usize) -> u32 {
        state(i) - STATE_FIRST + DERIVATIVE_FIRST
    }

    /// The state whose value reference is `r`.
    pub fn state_index(r: u32) -> Option<usize> {
        (0..N_STATES).find(|&i| state(i) == r)
    }

    /// The state whose derivative's value reference is `r`.
    pub fn derivative_index(r: u32) -> Option<usize> {
        (0..N_STATES).find(|&i| derivative(i) == r)
    }
}

/// Names of the vehicle parameters (paper Table 1) and its elements' (whose linearisation the
/// matrices hold), the knowns the calculated parameters use.
pub const FULLCAR_VEHICLE_NAMES: &[&str] = &names::<{ PARAMETERS.len() + ELEMENTS.len() }>(PARAMETERS, &[]);

/// What solver.cfd_max_step depends on: the vehicle with its elements (the stiffest they can
/// get) and which elements the couplings remove.
pub const CFD_LIMIT_DEPS: &[&str] =
    &names::<{ PARAMETERS.len() + ELEMENTS.len() + 2 }>(PARAMETERS, &["seat.coupling", "tire.coupling"]);

/// The names of `params`, of the element parameters, then `more`.
const fn names<const N: usize>(params: &[ParamInfo], more: &[&'static str]) -> [&'static str; N] {
    let mut out = [""; N];
    let mut i = 0;
    while i < N {
        out[i] = if i < params.len() {
            params[i].name
        } else if i < params.len() + ELEMENTS.len() {
            ELEMENTS[i - params.len()].info.name
        } else {
            more[i - params.len() - ELEMENTS.len()]
        };
        i += 1;
    }
    out
}

/// Units used by the FullCar variables: every unit of [`UNITS`] but the Comfort FMU's MSDV unit.
pub const FULLCAR_UNITS: &[UnitDef] = &units([
    "kg", "N/m", "N.s/m", "m", "kg.m2", "s", "m3", "1/m", "m/s", "m/s2", "rad", "rad/s", "rad/s2", "N",
    "Hz", "m/s1.75",
]);

/// What FullCar's outputs depend on at initialization (static equilibrium K q = Kr zr on the road
/// at t0, at rest). Displacements: the parameters and the road heights (the road.z_* inputs with
/// road.source = 0); not the speed (x = 0) and not the port forces.
const INIT_DISPLACEMENT: Deps = Deps::ParametersAnd(&["road.z_fr", "road.z_fl", "road.z_rr", "road.z_rl"]);
/// Accelerations M⁻¹ (Cr żr + F − K q): the road rate (speed × slope of the built-in road), the
/// road heights (with external ports K q ≠ Kr zr) and the external seat and tire forces.
const INIT_ACCELERATION: Deps = Deps::ParametersAnd(&[
    "speed", "road.z_fr", "road.z_fl", "road.z_rr", "road.z_rl", "seat_mount.f_z",
    "wheel_fr.f_z", "wheel_fl.f_z", "wheel_rr.f_z", "wheel_rl.f_z",
]);
/// Velocities start at 0 and the comfort metrics have no sample yet: constants.
const INIT_CONSTANT: Deps = Deps::None;
/// Road rates: speed times the built-in road's slope (external road rates are input derivatives).
const INIT_ROAD_RATE: Deps = Deps::ParametersAnd(&["speed"]);

/// The FullCar variables: parameters, inputs, outputs, calculated parameters.
/// The FullCar variables in XML order: vehicle parameters, settings and inputs, outputs,
/// calculated parameters.
pub const FULLCAR_VARIABLES: &[Variable] = &concat::<{ study::PARAMETERS.len() + INPUTS.len() + PORT_INPUTS.len() + FULLCAR_OUTPUTS.len() + CALCULATED.len() }>(&[
    &parameter_rows::<PARAMETERS_BEFORE_INPUTS>(0),
    INPUTS,
    &parameter_rows::<{ study::PARAMETERS.len() - PARAMETERS_BEFORE_INPUTS }>(PARAMETERS_BEFORE_INPUTS),
    PORT_INPUTS,
    &row_vars::<_, { FULLCAR_OUTPUTS.len() }>(FULLCAR_OUTPUTS),
    CALCULATED,
]);

/// The value reference of each parameter of [`study::PARAMETERS`] that is neither the vehicle's
/// nor a solver's, by name (a parameter without one fails to compile).
const PARAMETER_VRS: &[(&str, u32)] = &[
    ("solver", vr::SOLVER),
    ("solver.step", vr::SOLVER_STEP),
    ("road.source", vr::ROAD_SOURCE),
    ("road.class", vr::ROAD_CLASS),
    ("road.Gd_n0", vr::ROAD_GD_N0),
    ("road.seed", vr::ROAD_SEED),
    ("road.coherence_model", vr::ROAD_COHERENCE_MODEL),
    ("road.coherence_cutoff", vr::ROAD_COHERENCE),
    ("road.n_min", vr::ROAD_N_MIN),
    ("road.n_max", vr::ROAD_N_MAX),
    ("road.waviness", vr::ROAD_WAVINESS),
    ("exposure.duration", vr::EXPOSURE),
    ("seat.coupling", vr::SEAT_COUPLING),
    ("seat.axes", vr::SEAT_AXES),
    ("seat.trade_offs", vr::TRADE_OFFS),
    ("seat.end_stop_gap", vr::END_STOP_GAP),
    ("tire.coupling", vr::TIRE_COUPLING),
    ("coupling.extrapolation", vr::COUPLING_EXTRAPOLATION),
];

/// How many of `study::PARAMETERS[..end]` are solver parameters.
const fn solver_params_before(end: usize) -> usize {
    let (mut n, mut i) = (0, 0);
    while i < end {
        if matches!(study::PARAMETERS[i].group, study::Group::SolverParameter) {
            n += 1;
        }
        i += 1;
    }
    n
}

/// The solver parameters take SOLVER_PARAM_FIRST.. in list order; more than the free value
/// references fails to compile.
const _: () = assert!(
    solver_params_before(study::PARAMETERS.len()) <= (vr::SOLVER_PARAM_END - vr::SOLVER_PARAM_FIRST) as usize,
    "the solver parameters outgrow their value references"
);

/// The value reference of the parameter `p`: VEHICLE_FIRST + position for the vehicle,
/// SOLVER_PARAM_FIRST + its place among the solver parameters (the solver list's order) for a
/// solver's, else its entry of [`PARAMETER_VRS`].
const fn parameter_vr(p: &study::Parameter, position: usize) -> u32 {
    if matches!(p.group, study::Group::Vehicle) {
        return vr::VEHICLE_FIRST + position as u32;
    }
    if matches!(p.group, study::Group::SolverParameter) {
        return vr::SOLVER_PARAM_FIRST + solver_params_before(position) as u32;
    }
    if matches!(p.group, study::Group::Element) {
        return vr::ELEMENT_FIRST + (position - (study::PARAMETERS.len() - ELEMENTS.len())) as u32;
    }
    let mut i = 0;
    while i < PARAMETER_VRS.len() {
        if str_eq(PARAMETER_VRS[i].0, p.name) {
            return PARAMETER_VRS[i].1;
        }
        i += 1;
    }
    panic!("a parameter without a value reference in PARAMETER_VRS")
}

/// The FMU rows of the library's parameters `study::PARAMETERS[from..from + N]`: name, default,
/// unit, range and description stated once there; this table adds the value references.
const fn parameter_rows<const N: usize>(from: usize) -> [Variable; N] {
    let mut out = [BASE; N];
    let mut i = 0;
    while i < N {
        let p = &study::PARAMETERS[from + i];
        let r = parameter_vr(p, from + i);
        out[i] = match p.kind {
            study::Kind::Real => real_param(p.name, r, p.default, p.unit, Some(p.range.min), Some(p.range.max), p.description),
            study::Kind::Integer => int_param(p.name, r, p.default as i32, p.range.min as i32, p.range.max as i32, p.description),
        };
        i += 1;
    }
    out
}

/// How many of [`study::PARAMETERS`] come before the inputs in the XML order (the vehicle, the
/// solver and its parameters, the road and the exposure); the couplings follow the inputs.
const PARAMETERS_BEFORE_INPUTS: usize = study::PARAMETERS.len() - (study::SETTINGS.len() - study::SETTINGS_BEFORE_INPUTS);

/// The inputs listed between the road and exposure parameters and the couplings.
const INPUTS: &[Variable] = &[
    Variable {
        max: Some(277.0),
        ..real_input("speed", vr::SPEED, 10.0, "m/s", Some(-277.0), "Forward speed, |speed| <= 277 m/s; negative drives backwards (x decreases, the rear wheels lead); 0 on the built-in road from the start: a standing car; held constant within a communication step")
    },
    real_input("road.z_fr", vr::ROAD_Z_FIRST, 0.0, "m", None, "Road height under the front-right wheel (used when road.source = 0)"),
    real_input("road.z_fl", vr::ROAD_Z_FIRST + 1, 0.0, "m", None, "Road height under the front-left wheel (used when road.source = 0)"),
    real_input("road.z_rr", vr::ROAD_Z_FIRST + 2, 0.0, "m", None, "Road height under the rear-right wheel (used when road.source = 0)"),
    real_input("road.z_rl", vr::ROAD_Z_FIRST + 3, 0.0, "m", None, "Road height under the rear-left wheel (used when road.source = 0)"),
];

/// The inputs after the couplings (the Model Exchange road rates and the port forces).
const PORT_INPUTS: &[Variable] = &[
    real_input("road.v_fr", vr::ROAD_V_FIRST, 0.0, "m/s", None, "Rate of road.z_fr (road.source = 0) under Model Exchange, where a host cannot give input derivatives: the tire damping's road rate in tire_fr.force and wheel_fr.road_v (the states need none); ignored under Co-Simulation, which takes the input derivative of road.z_fr"),
    real_input("road.v_fl", vr::ROAD_V_FIRST + 1, 0.0, "m/s", None, "Rate of road.z_fl under Model Exchange (road.source = 0); ignored under Co-Simulation"),
    real_input("road.v_rr", vr::ROAD_V_FIRST + 2, 0.0, "m/s", None, "Rate of road.z_rr under Model Exchange (road.source = 0); ignored under Co-Simulation"),
    real_input("road.v_rl", vr::ROAD_V_FIRST + 3, 0.0, "m/s", None, "Rate of road.z_rl under Model Exchange (road.source = 0); ignored under Co-Simulation"),
    real_input("seat_mount.f_z", vr::SEAT_FORCE, 0.0, "N", None, "Force of the external seat on the body at the seat mount point, positive up (seat.coupling = 1)"),
    real_input("wheel_fr.f_z", vr::TIRE_FORCE_FIRST, 10215.190084, "N", None, "Total vertical tire force on the front-right wheel, positive up; the static load tire_fr.f_static is subtracted (tire.coupling = 1). Start: the default vehicle's static load; until set, the FMU uses tire_fr.f_static of the parameters set"),
    real_input("wheel_fl.f_z", vr::TIRE_FORCE_FIRST + 1, 10515.012343, "N", None, "Total vertical tire force on the front-left wheel (tire.coupling = 1); until set, tire_fl.f_static"),
    real_input("wheel_rr.f_z", vr::TIRE_FORCE_FIRST + 2, 8054.598866, "N", None, "Total vertical tire force on the rear-right wheel (tire.coupling = 1); until set, tire_rr.f_static"),
    real_input("wheel_rl.f_z", vr::TIRE_FORCE_FIRST + 3, 8245.109107, "N", None, "Total vertical tire force on the rear-left wheel (tire.coupling = 1); until set, tire_rl.f_static"),
];

/// How the FMU (and the CLI's `--outputs`) computes an output.
#[derive(Clone, Copy, Debug)]
pub enum Signal {
    /// A field of [`Outputs`]; its rate is the same field of the simulator's output derivatives
    /// (NaN where the model does not know it).
    Field(fn(&Outputs) -> f64),
    /// A statistic of the run so far ([`LiftOff`], kept alike by the Co-Simulation's
    /// simulator and by Model Exchange's completed integrator steps), and its rate where known.
    Run(fn(&LiftOff) -> f64, Option<fn(&LiftOff) -> f64>),
    /// An Integer counter of the run.
    Count(fn(&LiftOff) -> i32),
    /// A figure of the seat designer's trade-offs ([`TradeOffs`], `seat.trade_offs = 1`); 0
    /// while none is measured (off, an external seat, no sample yet), as trade_offs.valid says.
    Trade(fn(&TradeOffs) -> f64),
}

impl Signal {
    /// The value for the outputs `o`, the run statistics `run` and the trade-offs `trade`;
    /// Integer outputs as f64.
    pub fn value(self, o: &Outputs, run: &LiftOff, trade: Option<&TradeOffs>) -> f64 {
        match self {
            Signal::Field(f) => f(o),
            Signal::Run(f, _) => f(run),
            Signal::Count(f) => f64::from(f(run)),
            Signal::Trade(f) => trade.map_or(0.0, f),
        }
    }
}

/// The Directive's highest axis as a number (1 x, 2 y, 3 z), 0 while the seat's three axes are
/// not measured (`seat.axes` = 0 or an external seat).
fn axis_code(o: &Outputs, rule: fn(&SeatAxesMetrics) -> Highest) -> f64 {
    if !o.axes.measured {
        return 0.0;
    }
    rule(&o.axes).axis.code()
}

/// One FullCar output: its variable and its [`Signal`]; adding an output is one row here.
pub type Output = Row<Signal>;

/// The output of type `ty` with value reference `vr`.
pub fn fullcar_output(ty: VarType, vr: u32) -> Option<&'static Output> {
    output_row(FULLCAR_OUTPUTS, ty, vr)
}

/// The outputs, in XML order.
pub const FULLCAR_OUTPUTS: &[Output] = &[
    Output { var: real_output("seat.z", vr::OUTPUT_FIRST, "m", "Seat vertical displacement (q1)").initial(INIT_DISPLACEMENT), read: Signal::Field(|o| o.seat_z) },
    Output { var: real_output("seat.v", vr::OUTPUT_FIRST + 1, "m/s", "Seat vertical velocity").initial(INIT_CONSTANT), read: Signal::Field(|o| o.seat_v) },
    Output { var: real_output("seat.a", vr::OUTPUT_FIRST + 2, "m/s2", "Seat vertical acceleration (unweighted)").initial(INIT_ACCELERATION), read: Signal::Field(|o| o.seat_a) },
    Output { var: real_output("body.z", vr::OUTPUT_FIRST + 3, "m", "Body (CG) vertical displacement (q2)").initial(INIT_DISPLACEMENT), read: Signal::Field(|o| o.body_z) },
    Output { var: real_output("body.v", vr::OUTPUT_FIRST + 4, "m/s", "Body vertical velocity").initial(INIT_CONSTANT), read: Signal::Field(|o| o.body_v) },
    Output { var: real_output("body.a", vr::OUTPUT_FIRST + 5, "m/s2", "Body vertical acceleration").initial(INIT_ACCELERATION), read: Signal::Field(|o| o.body_a) },
    Output { var: real_output("body.pitch", vr::OUTPUT_FIRST + 6, "rad", "Body pitch angle (q3)").initial(INIT_DISPLACEMENT), read: Signal::Field(|o| o.pitch) },
    Output { var: real_output("body.pitch_rate", vr::OUTPUT_FIRST + 7, "rad/s", "Body pitch rate").initial(INIT_CONSTANT), read: Signal::Field(|o| o.pitch_rate) },
    Output { var: real_output("body.pitch_acc", vr::OUTPUT_FIRST + 8, "rad/s2", "Body pitch acceleration").initial(INIT_ACCELERATION), read: Signal::Field(|o| o.pitch_acc) },
    Output { var: real_output("body.roll", vr::OUTPUT_FIRST + 9, "rad", "Body roll angle (q4)").initial(INIT_DISPLACEMENT), read: Signal::Field(|o| o.roll) },
    Output { var: real_output("body.roll_rate", vr::OUTPUT_FIRST + 10, "rad/s", "Body roll rate").initial(INIT_CONSTANT), read: Signal::Field(|o| o.roll_rate) },
    Output { var: real_output("body.roll_acc", vr::OUTPUT_FIRST + 11, "rad/s2", "Body roll acceleration").initial(INIT_ACCELERATION), read: Signal::Field(|o| o.roll_acc) },
    Output { var: real_output("wheel_fr.z", vr::OUTPUT_FIRST + 12, "m", "Front-right wheel vertical displacement (q5)").initial(INIT_DISPLACEMENT), read: Signal::Field(|o| o.wheel_z[0]) },
    Output { var: real_output("wheel_fl.z", vr::OUTPUT_FIRST + 13, "m", "Front-left wheel vertical displacement (q6)").initial(INIT_DISPLACEMENT), read: Signal::Field(|o| o.wheel_z[1]) },
    Output { var: real_output("wheel_rr.z", vr::OUTPUT_FIRST + 14, "m", "Rear-right wheel vertical displacement (q7)").initial(INIT_DISPLACEMENT), read: Signal::Field(|o| o.wheel_z[2]) },
    Output { var: real_output("wheel_rl.z", vr::OUTPUT_FIRST + 15, "m", "Rear-left wheel vertical displacement (q8)").initial(INIT_DISPLACEMENT), read: Signal::Field(|o| o.wheel_z[3]) },
    Output { var: real_output("wheel_fr.road_z", vr::OUTPUT_FIRST + 16, "m", "Road height applied under the front-right wheel").initial(INIT_DISPLACEMENT), read: Signal::Field(|o| o.road_z[0]) },
    Output { var: real_output("wheel_fl.road_z", vr::OUTPUT_FIRST + 17, "m", "Road height applied under the front-left wheel").initial(INIT_DISPLACEMENT), read: Signal::Field(|o| o.road_z[1]) },
    Output { var: real_output("wheel_rr.road_z", vr::OUTPUT_FIRST + 18, "m", "Road height applied under the rear-right wheel").initial(INIT_DISPLACEMENT), read: Signal::Field(|o| o.road_z[2]) },
    Output { var: real_output("wheel_rl.road_z", vr::OUTPUT_FIRST + 19, "m", "Road height applied under the rear-left wheel").initial(INIT_DISPLACEMENT), read: Signal::Field(|o| o.road_z[3]) },
    Output { var: real_output("suspension_fr.deflection", vr::OUTPUT_FIRST + 20, "m", "Front-right suspension deflection").initial(INIT_DISPLACEMENT), read: Signal::Field(|o| o.suspension_deflection[0]) },
    Output { var: real_output("suspension_fl.deflection", vr::OUTPUT_FIRST + 21, "m", "Front-left suspension deflection").initial(INIT_DISPLACEMENT), read: Signal::Field(|o| o.suspension_deflection[1]) },
    Output { var: real_output("suspension_rr.deflection", vr::OUTPUT_FIRST + 22, "m", "Rear-right suspension deflection").initial(INIT_DISPLACEMENT), read: Signal::Field(|o| o.suspension_deflection[2]) },
    Output { var: real_output("suspension_rl.deflection", vr::OUTPUT_FIRST + 23, "m", "Rear-left suspension deflection").initial(INIT_DISPLACEMENT), read: Signal::Field(|o| o.suspension_deflection[3]) },
    // With tire.coupling = 1 the tire force is the external input itself (minus the static load).
    Output { var: real_output("tire_fr.force", vr::TIRE_FORCE_OUTPUT_FIRST, "N", "Front-right dynamic tire force").feedthrough(&["wheel_fr.f_z"]).initial(Deps::ParametersAnd(&["speed", "road.z_fr", "road.z_fl", "road.z_rr", "road.z_rl", "wheel_fr.f_z"])), read: Signal::Field(|o| o.tire_force[0]) },
    Output { var: real_output("tire_fl.force", vr::TIRE_FORCE_OUTPUT_FIRST + 1, "N", "Front-left dynamic tire force").feedthrough(&["wheel_fl.f_z"]).initial(Deps::ParametersAnd(&["speed", "road.z_fr", "road.z_fl", "road.z_rr", "road.z_rl", "wheel_fl.f_z"])), read: Signal::Field(|o| o.tire_force[1]) },
    Output { var: real_output("tire_rr.force", vr::TIRE_FORCE_OUTPUT_FIRST + 2, "N", "Rear-right dynamic tire force").feedthrough(&["wheel_rr.f_z"]).initial(Deps::ParametersAnd(&["speed", "road.z_fr", "road.z_fl", "road.z_rr", "road.z_rl", "wheel_rr.f_z"])), read: Signal::Field(|o| o.tire_force[2]) },
    Output { var: real_output("tire_rl.force", vr::TIRE_FORCE_OUTPUT_FIRST + 3, "N", "Rear-left dynamic tire force").feedthrough(&["wheel_rl.f_z"]).initial(Deps::ParametersAnd(&["speed", "road.z_fr", "road.z_fl", "road.z_rr", "road.z_rl", "wheel_rl.f_z"])), read: Signal::Field(|o| o.tire_force[3]) },
    Output { var: real_output("comfort.a_w", vr::OUTPUT_FIRST + 28, "m/s2", "Wk-weighted seat acceleration now (ISO 2631-1); 0 with seat.coupling = 1 (no seat in FullCar then: use the comfort.* outputs of Seat.fmu or Comfort.fmu)").initial(INIT_CONSTANT), read: Signal::Field(|o| o.comfort.a_w) },
    Output { var: real_output("comfort.aw", vr::OUTPUT_FIRST + 29, "m/s2", "r.m.s. of the weighted seat acceleration since the start (ISO 2631-1 eq. 1); 0 with seat.coupling = 1 (no seat in FullCar then: use the comfort.* outputs of Seat.fmu or Comfort.fmu)").initial(INIT_CONSTANT), read: Signal::Field(|o| o.comfort.aw) },
    Output { var: real_output("comfort.mtvv", vr::OUTPUT_FIRST + 30, "m/s2", "Maximum transient vibration value, 1 s running r.m.s. (ISO 2631-1 eq. 3); 0 with seat.coupling = 1 (no seat in FullCar then: use the comfort.* outputs of Seat.fmu or Comfort.fmu)").initial(INIT_CONSTANT), read: Signal::Field(|o| o.comfort.mtvv) },
    Output { var: real_output("comfort.vdv", vr::OUTPUT_FIRST + 31, "m/s1.75", "Vibration dose value since the start (ISO 2631-1 eq. 5); 0 with seat.coupling = 1 (no seat in FullCar then: use the comfort.* outputs of Seat.fmu or Comfort.fmu)").initial(INIT_CONSTANT), read: Signal::Field(|o| o.comfort.vdv) },
    Output { var: real_output("comfort.crest_factor", vr::OUTPUT_FIRST + 32, "", "Crest factor max|a_w| / aw (ISO 2631-1 6.2.1); 0 with seat.coupling = 1 (no seat in FullCar then: use the comfort.* outputs of Seat.fmu or Comfort.fmu)").initial(INIT_CONSTANT), read: Signal::Field(|o| o.comfort.crest_factor) },
    Output { var: real_output("comfort.A8", vr::OUTPUT_FIRST + 33, "m/s2", "Daily exposure A(8) = aw sqrt(T / 8 h), T = exposure.duration (2002/44/EC); 0 with seat.coupling = 1 (no seat in FullCar then: use the comfort.* outputs of Seat.fmu or Comfort.fmu)").initial(INIT_CONSTANT), read: Signal::Field(|o| o.comfort.a8) },
    Output { var: real_output("comfort.aren", vr::OUTPUT_FIRST + 34, "m/s2", "Normalised exposure aren (NHO-09), T = exposure.duration; 0 with seat.coupling = 1 (no seat in FullCar then: use the comfort.* outputs of Seat.fmu or Comfort.fmu)").initial(INIT_CONSTANT), read: Signal::Field(|o| o.comfort.aren) },
    Output { var: real_output("comfort.vdvr", vr::OUTPUT_FIRST + 35, "m/s1.75", "Resulting vibration dose value VDVR (NHO-09), T = exposure.duration; 0 with seat.coupling = 1 (no seat in FullCar then: use the comfort.* outputs of Seat.fmu or Comfort.fmu)").initial(INIT_CONSTANT), read: Signal::Field(|o| o.comfort.vdvr) },
    Output { var: real_output("seat_mount.z", vr::OUTPUT_FIRST + 36, "m", "Seat mount point on the body: vertical displacement (the external seat's base)").initial(INIT_DISPLACEMENT), read: Signal::Field(|o| o.seat_mount_z) },
    Output { var: real_output("seat_mount.v_z", vr::OUTPUT_FIRST + 37, "m/s", "Seat mount point vertical velocity").initial(INIT_CONSTANT), read: Signal::Field(|o| o.seat_mount_v) },
    Output { var: real_output("seat_mount.a_z", vr::OUTPUT_FIRST + 38, "m/s2", "Seat mount point vertical acceleration").initial(INIT_ACCELERATION), read: Signal::Field(|o| o.seat_mount_a) },
    Output { var: real_output("wheel_fr.v_z", vr::OUTPUT_FIRST + 39, "m/s", "Front-right wheel hub vertical velocity").initial(INIT_CONSTANT), read: Signal::Field(|o| o.wheel_v[0]) },
    Output { var: real_output("wheel_fl.v_z", vr::OUTPUT_FIRST + 40, "m/s", "Front-left wheel hub vertical velocity").initial(INIT_CONSTANT), read: Signal::Field(|o| o.wheel_v[1]) },
    Output { var: real_output("wheel_rr.v_z", vr::OUTPUT_FIRST + 41, "m/s", "Rear-right wheel hub vertical velocity").initial(INIT_CONSTANT), read: Signal::Field(|o| o.wheel_v[2]) },
    Output { var: real_output("wheel_rl.v_z", vr::OUTPUT_FIRST + 42, "m/s", "Rear-left wheel hub vertical velocity").initial(INIT_CONSTANT), read: Signal::Field(|o| o.wheel_v[3]) },
    Output { var: real_output("wheel_fr.road_v", vr::OUTPUT_FIRST + 43, "m/s", "Road rate under the front-right wheel").initial(INIT_ROAD_RATE), read: Signal::Field(|o| o.road_v[0]) },
    Output { var: real_output("wheel_fl.road_v", vr::OUTPUT_FIRST + 44, "m/s", "Road rate under the front-left wheel").initial(INIT_ROAD_RATE), read: Signal::Field(|o| o.road_v[1]) },
    Output { var: real_output("wheel_rr.road_v", vr::OUTPUT_FIRST + 45, "m/s", "Road rate under the rear-right wheel").initial(INIT_ROAD_RATE), read: Signal::Field(|o| o.road_v[2]) },
    Output { var: real_output("wheel_rl.road_v", vr::OUTPUT_FIRST + 46, "m/s", "Road rate under the rear-left wheel").initial(INIT_ROAD_RATE), read: Signal::Field(|o| o.road_v[3]) },
    // The linear tires' range: total force = static load tire_*.f_static + tire_*.force.
    Output { var: real_output("tire.lift_off_time", vr::OUTPUT_FIRST + 47, "s", "Total time with any total tire force (tire_*.f_static + tire_*.force) below zero since the start, in internal steps: the linear tire pulls the wheel to the road, outside its range (use Tire.fmu with tire.lift_off = 1); fmi2Warning when it first happens").initial(INIT_CONSTANT), read: Signal::Run(|s| s.time_s, Some(|s| f64::from(u8::from(s.any_pulling())))) },
    Output { var: real_output("tire.min_force", vr::OUTPUT_FIRST + 48, "N", "Smallest total tire force tire_*.f_static + tire_*.force of any wheel since the start; below zero the linear tire model is outside its range").initial(INIT_ACCELERATION), read: Signal::Run(|s| s.min_force_n, None) },
    Output { var: int_output("tire.lift_off_count", vr::LIFT_OFF_COUNT, "Wheel lift-off events since the start, summed over the four wheels: a total tire force tire_*.f_static + tire_*.force going below zero").initial(INIT_ACCELERATION), read: Signal::Count(|s| i32::try_from(s.events).unwrap_or(i32::MAX)) },
    Output { var: real_output("seat.a_x", 150, "m/s2", "Seat-surface fore-and-aft acceleration in the seat's axes, seat.h * body.pitch_acc - g * body.pitch (pitch lever and gravity along the tilted x axis; unweighted; the seat is rigid horizontally, so it is also the mount's: the base input of an external seat model)").initial(INIT_ACCELERATION), read: Signal::Field(|o| o.seat_ax) },
    Output { var: real_output("seat.a_y", 151, "m/s2", "Seat-surface lateral acceleration in the seat's axes, -seat.h * body.roll_acc + g * body.roll (roll lever and gravity along the tilted y axis; unweighted; also the mount's)").initial(INIT_ACCELERATION), read: Signal::Field(|o| o.seat_ay) },
    Output { var: real_output("comfort_x.aw", 152, "m/s2", "r.m.s. of the Wd-weighted seat fore-and-aft acceleration seat.a_x times kx = 1.4 since the start (ISO 2631-1 eq. 1, 7.2.3); the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0").initial(INIT_CONSTANT), read: Signal::Field(|o| o.axes.x.aw) },
    Output { var: real_output("comfort_x.mtvv", 153, "m/s2", "MTVV of the seat fore-and-aft axis, 1 s running r.m.s. (Wd, 1.4; ISO 2631-1 eq. 3); the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0").initial(INIT_CONSTANT), read: Signal::Field(|o| o.axes.x.mtvv) },
    Output { var: real_output("comfort_x.vdv", 154, "m/s1.75", "Vibration dose value of the seat fore-and-aft axis since the start (Wd, 1.4; ISO 2631-1 eq. 5); the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0").initial(INIT_CONSTANT), read: Signal::Field(|o| o.axes.x.vdv) },
    Output { var: real_output("comfort_x.crest_factor", 155, "", "Crest factor of the seat fore-and-aft axis (Wd; ISO 2631-1 6.2.1); the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0").initial(INIT_CONSTANT), read: Signal::Field(|o| o.axes.x.crest_factor) },
    Output { var: real_output("comfort_x.A8", 156, "m/s2", "A(8) of the seat fore-and-aft axis, 1.4 awx sqrt(T / 8 h), T = exposure.duration (2002/44/EC); the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0").initial(INIT_CONSTANT), read: Signal::Field(|o| o.axes.x.a8) },
    Output { var: real_output("comfort_y.aw", 157, "m/s2", "r.m.s. of the Wd-weighted seat lateral acceleration seat.a_y times ky = 1.4 since the start (ISO 2631-1 eq. 1, 7.2.3); the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0").initial(INIT_CONSTANT), read: Signal::Field(|o| o.axes.y.aw) },
    Output { var: real_output("comfort_y.mtvv", 158, "m/s2", "MTVV of the seat lateral axis, 1 s running r.m.s. (Wd, 1.4; ISO 2631-1 eq. 3); the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0").initial(INIT_CONSTANT), read: Signal::Field(|o| o.axes.y.mtvv) },
    Output { var: real_output("comfort_y.vdv", 159, "m/s1.75", "Vibration dose value of the seat lateral axis since the start (Wd, 1.4; ISO 2631-1 eq. 5); the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0").initial(INIT_CONSTANT), read: Signal::Field(|o| o.axes.y.vdv) },
    Output { var: real_output("comfort_y.crest_factor", 160, "", "Crest factor of the seat lateral axis (Wd; ISO 2631-1 6.2.1); the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0").initial(INIT_CONSTANT), read: Signal::Field(|o| o.axes.y.crest_factor) },
    Output { var: real_output("comfort_y.A8", 161, "m/s2", "A(8) of the seat lateral axis, 1.4 awy sqrt(T / 8 h), T = exposure.duration (2002/44/EC); the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0").initial(INIT_CONSTANT), read: Signal::Field(|o| o.axes.y.a8) },
    Output { var: real_output("comfort.vector_sum", 162, "m/s2", "ISO 2631-1 vector sum sqrt((1.4 awx)^2 + (1.4 awy)^2 + awz^2) for health (6.5, 7.2.3); the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0").initial(INIT_CONSTANT), read: Signal::Field(|o| o.axes.vector_sum()) },
    Output { var: real_output("comfort.A8_highest", 163, "m/s2", "Directive 2002/44/EC A(8): the highest of the three axes' A(8) (1.4 awx, 1.4 awy, awz; Annex part B point 1); comfort.A8 is the z axis alone; the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0").initial(INIT_CONSTANT), read: Signal::Field(|o| o.axes.directive_a8().value) },
    Output { var: real_output("comfort.A8_axis", 164, "", "The axis of comfort.A8_highest: 1 x, 2 y, 3 z (0 when not measured); the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0").initial(INIT_CONSTANT), read: Signal::Field(|o| axis_code(o, |a| a.directive_a8())) },
    Output { var: real_output("comfort.vdv_highest", 165, "m/s1.75", "Directive 2002/44/EC daily VDV: the highest of the three axes' VDV extrapolated to exposure.duration; comfort.vdvr is the z axis alone; the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0").initial(INIT_CONSTANT), read: Signal::Field(|o| o.axes.directive_vdv().value) },
    Output { var: real_output("comfort.vdv_axis", 166, "", "The axis of comfort.vdv_highest: 1 x, 2 y, 3 z (0 when not measured); the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0").initial(INIT_CONSTANT), read: Signal::Field(|o| axis_code(o, |a| a.directive_vdv())) },
    Output { var: real_output("comfort.aren_resultant", 167, "m/s2", "NHO-09 aren of the resultant sqrt((1.4 awx)^2 + (1.4 awy)^2 + awz^2), T = exposure.duration; comfort.aren is the z axis alone, as in the paper; the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0").initial(INIT_CONSTANT), read: Signal::Field(|o| o.axes.nho09_aren()) },
    Output { var: real_output("comfort.vdvr_resultant", 168, "m/s1.75", "NHO-09 VDVR of the three axes, ((1.4 VDVx)^4 + (1.4 VDVy)^4 + VDVz^4)^(1/4) extrapolated to exposure.duration; comfort.vdvr is the z axis alone; the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0").initial(INIT_CONSTANT), read: Signal::Field(|o| o.axes.nho09_vdvr()) },
    Output { var: real_output("comfort.point_vibration_total", 169, "m/s2", "ISO 2631-1 8.2 point vibration total value at the seat surface for comfort: sqrt(awx^2 + awy^2 + awz^2 + (0.63 aw_roll)^2 + (0.4 aw_pitch)^2), translational factors 1, no yaw in the model; the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0").initial(INIT_CONSTANT), read: Signal::Field(|o| o.axes.point_vibration_total()) },
    Output { var: real_output("comfort.aw_roll", 170, "rad/s2", "r.m.s. of the We-weighted body roll acceleration since the start (ISO 2631-1 Table A.2), the seat's rx; the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0").initial(INIT_CONSTANT), read: Signal::Field(|o| o.axes.aw_roll) },
    Output { var: real_output("comfort.aw_pitch", 171, "rad/s2", "r.m.s. of the We-weighted body pitch acceleration since the start, the seat's ry; the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0").initial(INIT_CONSTANT), read: Signal::Field(|o| o.axes.aw_pitch) },
    // The seat designer's trade-offs (seat.trade_offs = 1; docs/domain.md section 4c).
    Output { var: real_output("trade_offs.valid", vr::TRADE_OFF_FIRST, "", "1 when the seat designer's trade-offs (trade_offs.*, suspension_*.deflection_rms/_peak, tire_*.dynamic_load_ratio) hold a measurement, 0 when they are not measured (seat.trade_offs = 0, seat.coupling = 1) or before the first step: then they read 0, which is not a figure").initial(INIT_CONSTANT), read: Signal::Trade(|_| 1.0) },
    Output { var: real_output("trade_offs.seat_value", vr::TRADE_OFF_FIRST + 1, "", "SEAT value 100 trade_offs.aw_seat / trade_offs.aw_floor in percent (ISO 10326-1 seat effective amplitude transmissibility, Wk): below 100 the seat isolates; 0 also while the floor has not moved (trade_offs.aw_floor = 0, e.g. a standing car: no SEAT value); 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)").initial(INIT_CONSTANT), read: Signal::Trade(|t| t.seat_pct.unwrap_or(0.0)) },
    Output { var: real_output("trade_offs.aw_seat", vr::TRADE_OFF_FIRST + 2, "m/s2", "Wk-weighted r.m.s. seat-surface acceleration over the trade-offs' samples (ISO 2631-1 Table 3); 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)").initial(INIT_CONSTANT), read: Signal::Trade(|t| t.aw_seat) },
    Output { var: real_output("trade_offs.aw_floor", vr::TRADE_OFF_FIRST + 3, "m/s2", "Wk-weighted r.m.s. floor acceleration at the seat mount (the SEAT value's denominator); 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)").initial(INIT_CONSTANT), read: Signal::Trade(|t| t.aw_floor) },
    Output { var: real_output("trade_offs.seat_travel_rms", vr::TRADE_OFF_FIRST + 4, "m", "r.m.s. of the seat's travel relative to its mount, seat.z - seat_mount.z; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)").initial(INIT_CONSTANT), read: Signal::Trade(|t| t.travel_rms) },
    Output { var: real_output("trade_offs.seat_travel_peak", vr::TRADE_OFF_FIRST + 5, "m", "Largest |seat.z - seat_mount.z|; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)").initial(INIT_CONSTANT), read: Signal::Trade(|t| t.travel_peak) },
    Output { var: real_output("trade_offs.beyond_end_stop", vr::TRADE_OFF_FIRST + 6, "", "Share of the samples (0..1) with |seat.z - seat_mount.z| above seat.end_stop_gap; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)").initial(INIT_CONSTANT), read: Signal::Trade(|t| t.beyond_gap) },
    Output { var: real_output("suspension_fr.deflection_rms", vr::TRADE_OFF_FIRST + 7, "m", "Front-right suspension working space: r.m.s. of suspension_fr.deflection; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)").initial(INIT_CONSTANT), read: Signal::Trade(|t| t.deflection_rms[0]) },
    Output { var: real_output("suspension_fl.deflection_rms", vr::TRADE_OFF_FIRST + 8, "m", "Front-left suspension working space: r.m.s. of suspension_fl.deflection; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)").initial(INIT_CONSTANT), read: Signal::Trade(|t| t.deflection_rms[1]) },
    Output { var: real_output("suspension_rr.deflection_rms", vr::TRADE_OFF_FIRST + 9, "m", "Rear-right suspension working space: r.m.s. of suspension_rr.deflection; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)").initial(INIT_CONSTANT), read: Signal::Trade(|t| t.deflection_rms[2]) },
    Output { var: real_output("suspension_rl.deflection_rms", vr::TRADE_OFF_FIRST + 10, "m", "Rear-left suspension working space: r.m.s. of suspension_rl.deflection; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)").initial(INIT_CONSTANT), read: Signal::Trade(|t| t.deflection_rms[3]) },
    Output { var: real_output("suspension_fr.deflection_peak", vr::TRADE_OFF_FIRST + 11, "m", "Front-right suspension working space: largest |suspension_fr.deflection|; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)").initial(INIT_CONSTANT), read: Signal::Trade(|t| t.deflection_peak[0]) },
    Output { var: real_output("suspension_fl.deflection_peak", vr::TRADE_OFF_FIRST + 12, "m", "Front-left suspension working space: largest |suspension_fl.deflection|; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)").initial(INIT_CONSTANT), read: Signal::Trade(|t| t.deflection_peak[1]) },
    Output { var: real_output("suspension_rr.deflection_peak", vr::TRADE_OFF_FIRST + 13, "m", "Rear-right suspension working space: largest |suspension_rr.deflection|; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)").initial(INIT_CONSTANT), read: Signal::Trade(|t| t.deflection_peak[2]) },
    Output { var: real_output("suspension_rl.deflection_peak", vr::TRADE_OFF_FIRST + 14, "m", "Rear-left suspension working space: largest |suspension_rl.deflection|; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)").initial(INIT_CONSTANT), read: Signal::Trade(|t| t.deflection_peak[3]) },
    Output { var: real_output("tire_fr.dynamic_load_ratio", vr::TRADE_OFF_FIRST + 15, "", "Front-right dynamic load coefficient: r.m.s. of tire_fr.force over the static load tire_fr.f_static; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)").initial(INIT_CONSTANT), read: Signal::Trade(|t| t.tire_load_rms[0]) },
    Output { var: real_output("tire_fl.dynamic_load_ratio", vr::TRADE_OFF_FIRST + 16, "", "Front-left dynamic load coefficient: r.m.s. of tire_fl.force over the static load tire_fl.f_static; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)").initial(INIT_CONSTANT), read: Signal::Trade(|t| t.tire_load_rms[1]) },
    Output { var: real_output("tire_rr.dynamic_load_ratio", vr::TRADE_OFF_FIRST + 17, "", "Rear-right dynamic load coefficient: r.m.s. of tire_rr.force over the static load tire_rr.f_static; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)").initial(INIT_CONSTANT), read: Signal::Trade(|t| t.tire_load_rms[2]) },
    Output { var: real_output("tire_rl.dynamic_load_ratio", vr::TRADE_OFF_FIRST + 18, "", "Rear-left dynamic load coefficient: r.m.s. of tire_rl.force over the static load tire_rl.f_static; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)").initial(INIT_CONSTANT), read: Signal::Trade(|t| t.tire_load_rms[3]) },
];

/// A calculated parameter of the stationary method: it follows the parameters and the speed set
/// before initialization ends.
const fn expected(name: &'static str, vr: u32, unit: &'static str, description: &'static str) -> Variable {
    Variable {
        initial_deps: Deps::ParametersAnd(&["speed"]),
        ..real_calculated(name, vr, unit, &[], description)
    }
}

/// Calculated parameters.
const CALCULATED: &[Variable] = &[
    real_calculated("modal.f1", vr::MODAL_FIRST, "Hz", FULLCAR_VEHICLE_NAMES, "Undamped natural frequency 1 (lowest) for the parameters set"),
    real_calculated("modal.f2", vr::MODAL_FIRST + 1, "Hz", FULLCAR_VEHICLE_NAMES, "Undamped natural frequency 2"),
    real_calculated("modal.f3", vr::MODAL_FIRST + 2, "Hz", FULLCAR_VEHICLE_NAMES, "Undamped natural frequency 3"),
    real_calculated("modal.f4", vr::MODAL_FIRST + 3, "Hz", FULLCAR_VEHICLE_NAMES, "Undamped natural frequency 4"),
    real_calculated("modal.f5", vr::MODAL_FIRST + 4, "Hz", FULLCAR_VEHICLE_NAMES, "Undamped natural frequency 5"),
    real_calculated("modal.f6", vr::MODAL_FIRST + 5, "Hz", FULLCAR_VEHICLE_NAMES, "Undamped natural frequency 6"),
    real_calculated("modal.f7", vr::MODAL_FIRST + 6, "Hz", FULLCAR_VEHICLE_NAMES, "Undamped natural frequency 7"),
    real_calculated("modal.f8", vr::MODAL_FIRST + 7, "Hz", FULLCAR_VEHICLE_NAMES, "Undamped natural frequency 8 (highest)"),
    real_calculated("solver.cfd_max_step", vr::CFD_MAX_STEP, "s", CFD_LIMIT_DEPS, "Stability limit of central differences (paper eq. 8, damping included) for the equations integrated: without the springs of an external seat or tires when coupled"),
    real_calculated("tire_fr.f_static", vr::F_STATIC_FIRST, "N", FULLCAR_VEHICLE_NAMES, "Static front-right tire load from the weight distribution (the Tire preload)"),
    real_calculated("tire_fl.f_static", vr::F_STATIC_FIRST + 1, "N", FULLCAR_VEHICLE_NAMES, "Static front-left tire load"),
    real_calculated("tire_rr.f_static", vr::F_STATIC_FIRST + 2, "N", FULLCAR_VEHICLE_NAMES, "Static rear-right tire load"),
    real_calculated("tire_rl.f_static", vr::F_STATIC_FIRST + 3, "N", FULLCAR_VEHICLE_NAMES, "Static rear-left tire load"),
    expected("expected.valid", vr::EXPECTED_FIRST, "", "1 when the expected.* values below hold: the stationary (spectral) method of the linear car on the built-in ISO 8608 road (road.source = 1, seat.coupling = tire.coupling = 0) at the speed at initialization, |speed| >= 0.01 m/s, every mode damped; else 0, the expected.* values are 0 and the reason is logged at OK. Computed at the first read (about 1 ms), never per step"),
    expected("expected.aw", vr::EXPECTED_FIRST + 1, "m/s2", "Expected Wk-weighted r.m.s. of the seat's z over all road realisations (ISO 2631-1 eq. 1, kz = 1; exposure --method spectral): valid for the built-in road and the linear car only (no lift-off, no end stops), see expected.valid"),
    expected("expected.awx", vr::EXPECTED_FIRST + 2, "m/s2", "Expected 1.4 x Wd-weighted r.m.s. of the seat's fore-and-aft acceleration (ISO 2631-1 7.2.3), the rigid seat seat.h above the CG; valid for the built-in road and the linear car only, see expected.valid"),
    expected("expected.awy", vr::EXPECTED_FIRST + 3, "m/s2", "Expected 1.4 x Wd-weighted r.m.s. of the seat's lateral acceleration (ISO 2631-1 7.2.3); valid for the built-in road and the linear car only, see expected.valid"),
    expected("expected.A8_highest", vr::EXPECTED_FIRST + 4, "m/s2", "Directive 2002/44/EC A(8) of an 8 h day of this drive: the highest of expected.aw, expected.awx, expected.awy (Annex part B point 1); valid for the built-in road and the linear car only, see expected.valid"),
    expected("expected.aren_resultant", vr::EXPECTED_FIRST + 5, "m/s2", "NHO-09 aren of an 8 h day of this drive, the resultant of the three axes sqrt(expected.aw^2 + expected.awx^2 + expected.awy^2); valid for the built-in road and the linear car only, see expected.valid"),
    expected("expected.aren", vr::EXPECTED_FIRST + 6, "m/s2", "NHO-09 aren of an 8 h day of this drive from the z axis alone, as the paper; valid for the built-in road and the linear car only, see expected.valid"),
    // Model Exchange: continuous states (value references STATE_FIRST + i) and their
    // derivatives (DERIVATIVE_FIRST + i), in the order of sim::continuous; the derivatives' dependencies are the
    // exact Jacobian's pattern, union over road.source (tests/fmi_model_exchange.rs checks it).
    real_state("state.seat.z", vr::STATE_FIRST, "m", "Model Exchange state: Seat displacement q1"),
    real_state("state.body.z", vr::STATE_FIRST + 1, "m", "Model Exchange state: Body displacement q2"),
    real_state("state.body.pitch", vr::STATE_FIRST + 2, "rad", "Model Exchange state: Body pitch q3"),
    real_state("state.body.roll", vr::STATE_FIRST + 3, "rad", "Model Exchange state: Body roll q4"),
    real_state("state.wheel_fr.z", vr::STATE_FIRST + 4, "m", "Model Exchange state: Front-right wheel displacement q5"),
    real_state("state.wheel_fl.z", vr::STATE_FIRST + 5, "m", "Model Exchange state: Front-left wheel displacement q6"),
    real_state("state.wheel_rr.z", vr::STATE_FIRST + 6, "m", "Model Exchange state: Rear-right wheel displacement q7"),
    real_state("state.wheel_rl.z", vr::STATE_FIRST + 7, "m", "Model Exchange state: Rear-left wheel displacement q8"),
    real_state("state.seat.v", vr::STATE_FIRST + 8, "m/s", "Model Exchange state: Seat velocity"),
    real_state("state.body.v", vr::STATE_FIRST + 9, "m/s", "Model Exchange state: Body velocity"),
    real_state("state.body.pitch_rate", vr::STATE_FIRST + 10, "rad/s", "Model Exchange state: Body pitch rate"),
    real_state("state.body.roll_rate", vr::STATE_FIRST + 11, "rad/s", "Model Exchange state: Body roll rate"),
    real_state("state.wheel_fr.v_shifted", vr::STATE_FIRST + 12, "m/s", "Model Exchange state: Front-right wheel velocity minus (c_tire / m_wheel) times the road height under it (the paper eq. 10 state q' - M^-1 Cr zr)"),
    real_state("state.wheel_fl.v_shifted", vr::STATE_FIRST + 13, "m/s", "Model Exchange state: Front-left wheel velocity minus (c_tire / m_wheel) times the road height under it (the paper eq. 10 state q' - M^-1 Cr zr)"),
    real_state("state.wheel_rr.v_shifted", vr::STATE_FIRST + 14, "m/s", "Model Exchange state: Rear-right wheel velocity minus (c_tire / m_wheel) times the road height under it (the paper eq. 10 state q' - M^-1 Cr zr)"),
    real_state("state.wheel_rl.v_shifted", vr::STATE_FIRST + 15, "m/s", "Model Exchange state: Rear-left wheel velocity minus (c_tire / m_wheel) times the road height under it (the paper eq. 10 state q' - M^-1 Cr zr)"),
    real_state("state.distance", vr::STATE_FIRST + 16, "m", "Model Exchange state: Distance travelled by the front axle; the built-in road is evaluated at it (rear axle: minus the wheelbase)"),
    real_state("state.wk[1]", vr::STATE_FIRST + 17, "m/s2", "Model Exchange state: ISO 2631-1 Wk filter state 1 (analogue Annex A sections in state space)"),
    real_state("state.wk[2]", vr::STATE_FIRST + 18, "m/s2", "Model Exchange state: ISO 2631-1 Wk filter state 2 (analogue Annex A sections in state space)"),
    real_state("state.wk[3]", vr::STATE_FIRST + 19, "m/s2", "Model Exchange state: ISO 2631-1 Wk filter state 3 (analogue Annex A sections in state space)"),
    real_state("state.wk[4]", vr::STATE_FIRST + 20, "m/s2", "Model Exchange state: ISO 2631-1 Wk filter state 4 (analogue Annex A sections in state space)"),
    real_state("state.wk[5]", vr::STATE_FIRST + 21, "m/s2", "Model Exchange state: ISO 2631-1 Wk filter state 5 (analogue Annex A sections in state space)"),
    real_state("state.wk[6]", vr::STATE_FIRST + 22, "m/s2", "Model Exchange state: ISO 2631-1 Wk filter state 6 (analogue Annex A sections in state space)"),
    real_state("state.wk[7]", vr::STATE_FIRST + 23, "m/s2", "Model Exchange state: ISO 2631-1 Wk filter state 7 (analogue Annex A sections in state space)"),
    real_state("state.wk[8]", vr::STATE_FIRST + 24, "m/s2", "Model Exchange state: ISO 2631-1 Wk filter state 8 (analogue Annex A sections in state space)"),
    real_state("state.aw2_integral", vr::STATE_FIRST + 25, "", "Model Exchange state: Integral of the squared Wk-weighted seat acceleration (comfort.aw = sqrt(it / T))"),
    real_state("state.aw4_integral", vr::STATE_FIRST + 26, "", "Model Exchange state: Integral of the fourth power of the Wk-weighted seat acceleration (comfort.vdv = its fourth root)"),
    real_derivative("der(state.seat.z)", vr::DERIVATIVE_FIRST, "m/s", "state.seat.z", &["state.seat.v"], "Time derivative of state.seat.z"),
    real_derivative("der(state.body.z)", vr::DERIVATIVE_FIRST + 1, "m/s", "state.body.z", &["state.body.v"], "Time derivative of state.body.z"),
    real_derivative("der(state.body.pitch)", vr::DERIVATIVE_FIRST + 2, "rad/s", "state.body.pitch", &["state.body.pitch_rate"], "Time derivative of state.body.pitch"),
    real_derivative("der(state.body.roll)", vr::DERIVATIVE_FIRST + 3, "rad/s", "state.body.roll", &["state.body.roll_rate"], "Time derivative of state.body.roll"),
    real_derivative("der(state.wheel_fr.z)", vr::DERIVATIVE_FIRST + 4, "m/s", "state.wheel_fr.z", &["state.wheel_fr.v_shifted", "state.distance", "road.z_fr"], "Time derivative of state.wheel_fr.z"),
    real_derivative("der(state.wheel_fl.z)", vr::DERIVATIVE_FIRST + 5, "m/s", "state.wheel_fl.z", &["state.wheel_fl.v_shifted", "state.distance", "road.z_fl"], "Time derivative of state.wheel_fl.z"),
    real_derivative("der(state.wheel_rr.z)", vr::DERIVATIVE_FIRST + 6, "m/s", "state.wheel_rr.z", &["state.wheel_rr.v_shifted", "state.distance", "road.z_rr"], "Time derivative of state.wheel_rr.z"),
    real_derivative("der(state.wheel_rl.z)", vr::DERIVATIVE_FIRST + 7, "m/s", "state.wheel_rl.z", &["state.wheel_rl.v_shifted", "state.distance", "road.z_rl"], "Time derivative of state.wheel_rl.z"),
    real_derivative("der(state.seat.v)", vr::DERIVATIVE_FIRST + 8, "m/s2", "state.seat.v", &["state.seat.z", "state.body.z", "state.body.pitch", "state.body.roll", "state.seat.v", "state.body.v", "state.body.pitch_rate", "state.body.roll_rate"], "Time derivative of state.seat.v"),
    real_derivative("der(state.body.v)", vr::DERIVATIVE_FIRST + 9, "m/s2", "state.body.v", &["state.seat.z", "state.body.z", "state.body.pitch", "state.body.roll", "state.wheel_fr.z", "state.wheel_fl.z", "state.wheel_rr.z", "state.wheel_rl.z", "state.seat.v", "state.body.v", "state.body.pitch_rate", "state.body.roll_rate", "state.wheel_fr.v_shifted", "state.wheel_fl.v_shifted", "state.wheel_rr.v_shifted", "state.wheel_rl.v_shifted", "state.distance", "road.z_fr", "road.z_fl", "road.z_rr", "road.z_rl"], "Time derivative of state.body.v"),
    real_derivative("der(state.body.pitch_rate)", vr::DERIVATIVE_FIRST + 10, "rad/s2", "state.body.pitch_rate", &["state.seat.z", "state.body.z", "state.body.pitch", "state.body.roll", "state.wheel_fr.z", "state.wheel_fl.z", "state.wheel_rr.z", "state.wheel_rl.z", "state.seat.v", "state.body.v", "state.body.pitch_rate", "state.body.roll_rate", "state.wheel_fr.v_shifted", "state.wheel_fl.v_shifted", "state.wheel_rr.v_shifted", "state.wheel_rl.v_shifted", "state.distance", "road.z_fr", "road.z_fl", "road.z_rr", "road.z_rl"], "Time derivative of state.body.pitch_rate"),
    real_derivative("der(state.body.roll_rate)", vr::DERIVATIVE_FIRST + 11, "rad/s2", "state.body.roll_rate", &["state.seat.z", "state.body.z", "state.body.pitch", "state.body.roll", "state.wheel_fr.z", "state.wheel_fl.z", "state.wheel_rr.z", "state.wheel_rl.z", "state.seat.v", "state.body.v", "state.body.pitch_rate", "state.body.roll_rate", "state.wheel_fr.v_shifted", "state.wheel_fl.v_shifted", "state.wheel_rr.v_shifted", "state.wheel_rl.v_shifted", "state.distance", "road.z_fr", "road.z_fl", "road.z_rr", "road.z_rl"], "Time derivative of state.body.roll_rate"),
    real_derivative("der(state.wheel_fr.v_shifted)", vr::DERIVATIVE_FIRST + 12, "m/s2", "state.wheel_fr.v_shifted", &["state.body.z", "state.body.pitch", "state.body.roll", "state.wheel_fr.z", "state.body.v", "state.body.pitch_rate", "state.body.roll_rate", "state.wheel_fr.v_shifted", "state.distance", "road.z_fr"], "Time derivative of state.wheel_fr.v_shifted"),
    real_derivative("der(state.wheel_fl.v_shifted)", vr::DERIVATIVE_FIRST + 13, "m/s2", "state.wheel_fl.v_shifted", &["state.body.z", "state.body.pitch", "state.body.roll", "state.wheel_fl.z", "state.body.v", "state.body.pitch_rate", "state.body.roll_rate", "state.wheel_fl.v_shifted", "state.distance", "road.z_fl"], "Time derivative of state.wheel_fl.v_shifted"),
    real_derivative("der(state.wheel_rr.v_shifted)", vr::DERIVATIVE_FIRST + 14, "m/s2", "state.wheel_rr.v_shifted", &["state.body.z", "state.body.pitch", "state.body.roll", "state.wheel_rr.z", "state.body.v", "state.body.pitch_rate", "state.body.roll_rate", "state.wheel_rr.v_shifted", "state.distance", "road.z_rr"], "Time derivative of state.wheel_rr.v_shifted"),
    real_derivative("der(state.wheel_rl.v_shifted)", vr::DERIVATIVE_FIRST + 15, "m/s2", "state.wheel_rl.v_shifted", &["state.body.z", "state.body.pitch", "state.body.roll", "state.wheel_rl.z", "state.body.v", "state.body.pitch_rate", "state.body.roll_rate", "state.wheel_rl.v_shifted", "state.distance", "road.z_rl"], "Time derivative of state.wheel_rl.v_shifted"),
    real_derivative("der(state.distance)", vr::DERIVATIVE_FIRST + 16, "m/s", "state.distance", &["speed"], "Time derivative of state.distance"),
    real_derivative("der(state.wk[1])", vr::DERIVATIVE_FIRST + 17, "", "state.wk[1]", &["state.wk[2]"], "Time derivative of state.wk[1]"),
    real_derivative("der(state.wk[2])", vr::DERIVATIVE_FIRST + 18, "", "state.wk[2]", &["state.seat.z", "state.body.z", "state.body.pitch", "state.body.roll", "state.seat.v", "state.body.v", "state.body.pitch_rate", "state.body.roll_rate", "state.wk[1]", "state.wk[2]"], "Time derivative of state.wk[2]"),
    real_derivative("der(state.wk[3])", vr::DERIVATIVE_FIRST + 19, "", "state.wk[3]", &["state.wk[4]"], "Time derivative of state.wk[3]"),
    real_derivative("der(state.wk[4])", vr::DERIVATIVE_FIRST + 20, "", "state.wk[4]", &["state.seat.z", "state.body.z", "state.body.pitch", "state.body.roll", "state.seat.v", "state.body.v", "state.body.pitch_rate", "state.body.roll_rate", "state.wk[1]", "state.wk[2]", "state.wk[3]", "state.wk[4]"], "Time derivative of state.wk[4]"),
    real_derivative("der(state.wk[5])", vr::DERIVATIVE_FIRST + 21, "", "state.wk[5]", &["state.wk[6]"], "Time derivative of state.wk[5]"),
    real_derivative("der(state.wk[6])", vr::DERIVATIVE_FIRST + 22, "", "state.wk[6]", &["state.wk[3]", "state.wk[5]", "state.wk[6]"], "Time derivative of state.wk[6]"),
    real_derivative("der(state.wk[7])", vr::DERIVATIVE_FIRST + 23, "", "state.wk[7]", &["state.wk[8]"], "Time derivative of state.wk[7]"),
    real_derivative("der(state.wk[8])", vr::DERIVATIVE_FIRST + 24, "", "state.wk[8]", &["state.wk[5]", "state.wk[6]", "state.wk[7]", "state.wk[8]"], "Time derivative of state.wk[8]"),
    real_derivative("der(state.aw2_integral)", vr::DERIVATIVE_FIRST + 25, "", "state.aw2_integral", &["state.wk[5]", "state.wk[6]", "state.wk[7]", "state.wk[8]"], "Time derivative of state.aw2_integral"),
    real_derivative("der(state.aw4_integral)", vr::DERIVATIVE_FIRST + 26, "", "state.aw4_integral", &["state.wk[5]", "state.wk[6]", "state.wk[7]", "state.wk[8]"], "Time derivative of state.aw4_integral"),
    // The seat axes' meters (x, y, roll, pitch; sim::continuous::AXES on), at value references
    // AXIS_STATE_FIRST + i and AXIS_DERIVATIVE_FIRST + i.
    real_state("state.wd_x[1]", vr::AXIS_STATE_FIRST, "m/s2", "Model Exchange state: ISO 2631-1 Wd filter state 1 of seat.a_x relative to the start's tilt (analogue Annex A sections in state space; 0 unless seat.axes = 1)"),
    real_state("state.wd_x[2]", vr::AXIS_STATE_FIRST + 1, "m/s2", "Model Exchange state: ISO 2631-1 Wd filter state 2 of seat.a_x relative to the start's tilt (analogue Annex A sections in state space; 0 unless seat.axes = 1)"),
    real_state("state.wd_x[3]", vr::AXIS_STATE_FIRST + 2, "m/s2", "Model Exchange state: ISO 2631-1 Wd filter state 3 of seat.a_x relative to the start's tilt (analogue Annex A sections in state space; 0 unless seat.axes = 1)"),
    real_state("state.wd_x[4]", vr::AXIS_STATE_FIRST + 3, "m/s2", "Model Exchange state: ISO 2631-1 Wd filter state 4 of seat.a_x relative to the start's tilt (analogue Annex A sections in state space; 0 unless seat.axes = 1)"),
    real_state("state.wd_x[5]", vr::AXIS_STATE_FIRST + 4, "m/s2", "Model Exchange state: ISO 2631-1 Wd filter state 5 of seat.a_x relative to the start's tilt (analogue Annex A sections in state space; 0 unless seat.axes = 1)"),
    real_state("state.wd_x[6]", vr::AXIS_STATE_FIRST + 5, "m/s2", "Model Exchange state: ISO 2631-1 Wd filter state 6 of seat.a_x relative to the start's tilt (analogue Annex A sections in state space; 0 unless seat.axes = 1)"),
    real_state("state.aw2_integral_x", vr::AXIS_STATE_FIRST + 6, "", "Model Exchange state: Integral of the squared Wd-weighted seat x acceleration times 1.4 (comfort_x.aw = sqrt(it / T); 0 unless seat.axes = 1)"),
    real_state("state.aw4_integral_x", vr::AXIS_STATE_FIRST + 7, "", "Model Exchange state: Integral of the fourth power of the Wd-weighted seat x acceleration times 1.4 (comfort_x.vdv = its fourth root; 0 unless seat.axes = 1)"),
    real_state("state.wd_y[1]", vr::AXIS_STATE_FIRST + 8, "m/s2", "Model Exchange state: ISO 2631-1 Wd filter state 1 of seat.a_y relative to the start's tilt (analogue Annex A sections in state space; 0 unless seat.axes = 1)"),
    real_state("state.wd_y[2]", vr::AXIS_STATE_FIRST + 9, "m/s2", "Model Exchange state: ISO 2631-1 Wd filter state 2 of seat.a_y relative to the start's tilt (analogue Annex A sections in state space; 0 unless seat.axes = 1)"),
    real_state("state.wd_y[3]", vr::AXIS_STATE_FIRST + 10, "m/s2", "Model Exchange state: ISO 2631-1 Wd filter state 3 of seat.a_y relative to the start's tilt (analogue Annex A sections in state space; 0 unless seat.axes = 1)"),
    real_state("state.wd_y[4]", vr::AXIS_STATE_FIRST + 11, "m/s2", "Model Exchange state: ISO 2631-1 Wd filter state 4 of seat.a_y relative to the start's tilt (analogue Annex A sections in state space; 0 unless seat.axes = 1)"),
    real_state("state.wd_y[5]", vr::AXIS_STATE_FIRST + 12, "m/s2", "Model Exchange state: ISO 2631-1 Wd filter state 5 of seat.a_y relative to the start's tilt (analogue Annex A sections in state space; 0 unless seat.axes = 1)"),
    real_state("state.wd_y[6]", vr::AXIS_STATE_FIRST + 13, "m/s2", "Model Exchange state: ISO 2631-1 Wd filter state 6 of seat.a_y relative to the start's tilt (analogue Annex A sections in state space; 0 unless seat.axes = 1)"),
    real_state("state.aw2_integral_y", vr::AXIS_STATE_FIRST + 14, "", "Model Exchange state: Integral of the squared Wd-weighted seat y acceleration times 1.4 (comfort_y.aw = sqrt(it / T); 0 unless seat.axes = 1)"),
    real_state("state.aw4_integral_y", vr::AXIS_STATE_FIRST + 15, "", "Model Exchange state: Integral of the fourth power of the Wd-weighted seat y acceleration times 1.4 (comfort_y.vdv = its fourth root; 0 unless seat.axes = 1)"),
    real_state("state.we_roll[1]", vr::AXIS_STATE_FIRST + 16, "rad/s2", "Model Exchange state: ISO 2631-1 We filter state 1 of the body roll acceleration (analogue Annex A sections in state space; 0 unless seat.axes = 1)"),
    real_state("state.we_roll[2]", vr::AXIS_STATE_FIRST + 17, "rad/s2", "Model Exchange state: ISO 2631-1 We filter state 2 of the body roll acceleration (analogue Annex A sections in state space; 0 unless seat.axes = 1)"),
    real_state("state.we_roll[3]", vr::AXIS_STATE_FIRST + 18, "rad/s2", "Model Exchange state: ISO 2631-1 We filter state 3 of the body roll acceleration (analogue Annex A sections in state space; 0 unless seat.axes = 1)"),
    real_state("state.we_roll[4]", vr::AXIS_STATE_FIRST + 19, "rad/s2", "Model Exchange state: ISO 2631-1 We filter state 4 of the body roll acceleration (analogue Annex A sections in state space; 0 unless seat.axes = 1)"),
    real_state("state.we_roll[5]", vr::AXIS_STATE_FIRST + 20, "rad/s2", "Model Exchange state: ISO 2631-1 We filter state 5 of the body roll acceleration (analogue Annex A sections in state space; 0 unless seat.axes = 1)"),
    real_state("state.we_roll[6]", vr::AXIS_STATE_FIRST + 21, "rad/s2", "Model Exchange state: ISO 2631-1 We filter state 6 of the body roll acceleration (analogue Annex A sections in state space; 0 unless seat.axes = 1)"),
    real_state("state.aw2_integral_roll", vr::AXIS_STATE_FIRST + 22, "", "Model Exchange state: Integral of the squared We-weighted body roll acceleration (comfort.aw_roll = sqrt(it / T); 0 unless seat.axes = 1)"),
    real_state("state.aw4_integral_roll", vr::AXIS_STATE_FIRST + 23, "", "Model Exchange state: Integral of the fourth power of the We-weighted body roll acceleration (0 unless seat.axes = 1)"),
    real_state("state.we_pitch[1]", vr::AXIS_STATE_FIRST + 24, "rad/s2", "Model Exchange state: ISO 2631-1 We filter state 1 of the body pitch acceleration (analogue Annex A sections in state space; 0 unless seat.axes = 1)"),
    real_state("state.we_pitch[2]", vr::AXIS_STATE_FIRST + 25, "rad/s2", "Model Exchange state: ISO 2631-1 We filter state 2 of the body pitch acceleration (analogue Annex A sections in state space; 0 unless seat.axes = 1)"),
    real_state("state.we_pitch[3]", vr::AXIS_STATE_FIRST + 26, "rad/s2", "Model Exchange state: ISO 2631-1 We filter state 3 of the body pitch acceleration (analogue Annex A sections in state space; 0 unless seat.axes = 1)"),
    real_state("state.we_pitch[4]", vr::AXIS_STATE_FIRST + 27, "rad/s2", "Model Exchange state: ISO 2631-1 We filter state 4 of the body pitch acceleration (analogue Annex A sections in state space; 0 unless seat.axes = 1)"),
    real_state("state.we_pitch[5]", vr::AXIS_STATE_FIRST + 28, "rad/s2", "Model Exchange state: ISO 2631-1 We filter state 5 of the body pitch acceleration (analogue Annex A sections in state space; 0 unless seat.axes = 1)"),
    real_state("state.we_pitch[6]", vr::AXIS_STATE_FIRST + 29, "rad/s2", "Model Exchange state: ISO 2631-1 We filter state 6 of the body pitch acceleration (analogue Annex A sections in state space; 0 unless seat.axes = 1)"),
    real_state("state.aw2_integral_pitch", vr::AXIS_STATE_FIRST + 30, "", "Model Exchange state: Integral of the squared We-weighted body pitch acceleration (comfort.aw_pitch = sqrt(it / T); 0 unless seat.axes = 1)"),
    real_state("state.aw4_integral_pitch", vr::AXIS_STATE_FIRST + 31, "", "Model Exchange state: Integral of the fourth power of the We-weighted body pitch acceleration (0 unless seat.axes = 1)"),
    real_derivative("der(state.wd_x[1])", vr::AXIS_DERIVATIVE_FIRST, "", "state.wd_x[1]", &["state.wd_x[2]"], "Time derivative of state.wd_x[1]"),
    real_derivative("der(state.wd_x[2])", vr::AXIS_DERIVATIVE_FIRST + 1, "", "state.wd_x[2]", &["state.seat.z", "state.body.z", "state.body.pitch", "state.body.roll", "state.wheel_fr.z", "state.wheel_fl.z", "state.wheel_rr.z", "state.wheel_rl.z", "state.seat.v", "state.body.v", "state.body.pitch_rate", "state.body.roll_rate", "state.wheel_fr.v_shifted", "state.wheel_fl.v_shifted", "state.wheel_rr.v_shifted", "state.wheel_rl.v_shifted", "state.distance", "state.wd_x[1]", "state.wd_x[2]", "road.z_fr", "road.z_fl", "road.z_rr", "road.z_rl"], "Time derivative of state.wd_x[2]"),
    real_derivative("der(state.wd_x[3])", vr::AXIS_DERIVATIVE_FIRST + 2, "", "state.wd_x[3]", &["state.wd_x[4]"], "Time derivative of state.wd_x[3]"),
    real_derivative("der(state.wd_x[4])", vr::AXIS_DERIVATIVE_FIRST + 3, "", "state.wd_x[4]", &["state.seat.z", "state.body.z", "state.body.pitch", "state.body.roll", "state.wheel_fr.z", "state.wheel_fl.z", "state.wheel_rr.z", "state.wheel_rl.z", "state.seat.v", "state.body.v", "state.body.pitch_rate", "state.body.roll_rate", "state.wheel_fr.v_shifted", "state.wheel_fl.v_shifted", "state.wheel_rr.v_shifted", "state.wheel_rl.v_shifted", "state.distance", "state.wd_x[1]", "state.wd_x[2]", "state.wd_x[3]", "state.wd_x[4]", "road.z_fr", "road.z_fl", "road.z_rr", "road.z_rl"], "Time derivative of state.wd_x[4]"),
    real_derivative("der(state.wd_x[5])", vr::AXIS_DERIVATIVE_FIRST + 4, "", "state.wd_x[5]", &["state.wd_x[6]"], "Time derivative of state.wd_x[5]"),
    real_derivative("der(state.wd_x[6])", vr::AXIS_DERIVATIVE_FIRST + 5, "", "state.wd_x[6]", &["state.wd_x[3]", "state.wd_x[5]", "state.wd_x[6]"], "Time derivative of state.wd_x[6]"),
    real_derivative("der(state.aw2_integral_x)", vr::AXIS_DERIVATIVE_FIRST + 6, "", "state.aw2_integral_x", &["state.wd_x[5]", "state.wd_x[6]"], "Time derivative of state.aw2_integral_x"),
    real_derivative("der(state.aw4_integral_x)", vr::AXIS_DERIVATIVE_FIRST + 7, "", "state.aw4_integral_x", &["state.wd_x[5]", "state.wd_x[6]"], "Time derivative of state.aw4_integral_x"),
    real_derivative("der(state.wd_y[1])", vr::AXIS_DERIVATIVE_FIRST + 8, "", "state.wd_y[1]", &["state.wd_y[2]"], "Time derivative of state.wd_y[1]"),
    real_derivative("der(state.wd_y[2])", vr::AXIS_DERIVATIVE_FIRST + 9, "", "state.wd_y[2]", &["state.seat.z", "state.body.z", "state.body.pitch", "state.body.roll", "state.wheel_fr.z", "state.wheel_fl.z", "state.wheel_rr.z", "state.wheel_rl.z", "state.seat.v", "state.body.v", "state.body.pitch_rate", "state.body.roll_rate", "state.wheel_fr.v_shifted", "state.wheel_fl.v_shifted", "state.wheel_rr.v_shifted", "state.wheel_rl.v_shifted", "state.distance", "state.wd_y[1]", "state.wd_y[2]", "road.z_fr", "road.z_fl", "road.z_rr", "road.z_rl"], "Time derivative of state.wd_y[2]"),
    real_derivative("der(state.wd_y[3])", vr::AXIS_DERIVATIVE_FIRST + 10, "", "state.wd_y[3]", &["state.wd_y[4]"], "Time derivative of state.wd_y[3]"),
    real_derivative("der(state.wd_y[4])", vr::AXIS_DERIVATIVE_FIRST + 11, "", "state.wd_y[4]", &["state.seat.z", "state.body.z", "state.body.pitch", "state.body.roll", "state.wheel_fr.z", "state.wheel_fl.z", "state.wheel_rr.z", "state.wheel_rl.z", "state.seat.v", "state.body.v", "state.body.pitch_rate", "state.body.roll_rate", "state.wheel_fr.v_shifted", "state.wheel_fl.v_shifted", "state.wheel_rr.v_shifted", "state.wheel_rl.v_shifted", "state.distance", "state.wd_y[1]", "state.wd_y[2]", "state.wd_y[3]", "state.wd_y[4]", "road.z_fr", "road.z_fl", "road.z_rr", "road.z_rl"], "Time derivative of state.wd_y[4]"),
    real_derivative("der(state.wd_y[5])", vr::AXIS_DERIVATIVE_FIRST + 12, "", "state.wd_y[5]", &["state.wd_y[6]"], "Time derivative of state.wd_y[5]"),
    real_derivative("der(state.wd_y[6])", vr::AXIS_DERIVATIVE_FIRST + 13, "", "state.wd_y[6]", &["state.wd_y[3]", "state.wd_y[5]", "state.wd_y[6]"], "Time derivative of state.wd_y[6]"),
    real_derivative("der(state.aw2_integral_y)", vr::AXIS_DERIVATIVE_FIRST + 14, "", "state.aw2_integral_y", &["state.wd_y[5]", "state.wd_y[6]"], "Time derivative of state.aw2_integral_y"),
    real_derivative("der(state.aw4_integral_y)", vr::AXIS_DERIVATIVE_FIRST + 15, "", "state.aw4_integral_y", &["state.wd_y[5]", "state.wd_y[6]"], "Time derivative of state.aw4_integral_y"),
    real_derivative("der(state.we_roll[1])", vr::AXIS_DERIVATIVE_FIRST + 16, "", "state.we_roll[1]", &["state.we_roll[2]"], "Time derivative of state.we_roll[1]"),
    real_derivative("der(state.we_roll[2])", vr::AXIS_DERIVATIVE_FIRST + 17, "", "state.we_roll[2]", &["state.seat.z", "state.body.z", "state.body.pitch", "state.body.roll", "state.wheel_fr.z", "state.wheel_fl.z", "state.wheel_rr.z", "state.wheel_rl.z", "state.seat.v", "state.body.v", "state.body.pitch_rate", "state.body.roll_rate", "state.wheel_fr.v_shifted", "state.wheel_fl.v_shifted", "state.wheel_rr.v_shifted", "state.wheel_rl.v_shifted", "state.distance", "state.we_roll[1]", "state.we_roll[2]", "road.z_fr", "road.z_fl", "road.z_rr", "road.z_rl"], "Time derivative of state.we_roll[2]"),
    real_derivative("der(state.we_roll[3])", vr::AXIS_DERIVATIVE_FIRST + 18, "", "state.we_roll[3]", &["state.we_roll[4]"], "Time derivative of state.we_roll[3]"),
    real_derivative("der(state.we_roll[4])", vr::AXIS_DERIVATIVE_FIRST + 19, "", "state.we_roll[4]", &["state.seat.z", "state.body.z", "state.body.pitch", "state.body.roll", "state.wheel_fr.z", "state.wheel_fl.z", "state.wheel_rr.z", "state.wheel_rl.z", "state.seat.v", "state.body.v", "state.body.pitch_rate", "state.body.roll_rate", "state.wheel_fr.v_shifted", "state.wheel_fl.v_shifted", "state.wheel_rr.v_shifted", "state.wheel_rl.v_shifted", "state.distance", "state.we_roll[1]", "state.we_roll[2]", "state.we_roll[3]", "state.we_roll[4]", "road.z_fr", "road.z_fl", "road.z_rr", "road.z_rl"], "Time derivative of state.we_roll[4]"),
    real_derivative("der(state.we_roll[5])", vr::AXIS_DERIVATIVE_FIRST + 20, "", "state.we_roll[5]", &["state.we_roll[6]"], "Time derivative of state.we_roll[5]"),
    real_derivative("der(state.we_roll[6])", vr::AXIS_DERIVATIVE_FIRST + 21, "", "state.we_roll[6]", &["state.we_roll[3]", "state.we_roll[5]", "state.we_roll[6]"], "Time derivative of state.we_roll[6]"),
    real_derivative("der(state.aw2_integral_roll)", vr::AXIS_DERIVATIVE_FIRST + 22, "", "state.aw2_integral_roll", &["state.we_roll[5]", "state.we_roll[6]"], "Time derivative of state.aw2_integral_roll"),
    real_derivative("der(state.aw4_integral_roll)", vr::AXIS_DERIVATIVE_FIRST + 23, "", "state.aw4_integral_roll", &["state.we_roll[5]", "state.we_roll[6]"], "Time derivative of state.aw4_integral_roll"),
    real_derivative("der(state.we_pitch[1])", vr::AXIS_DERIVATIVE_FIRST + 24, "", "state.we_pitch[1]", &["state.we_pitch[2]"], "Time derivative of state.we_pitch[1]"),
    real_derivative("der(state.we_pitch[2])", vr::AXIS_DERIVATIVE_FIRST + 25, "", "state.we_pitch[2]", &["state.seat.z", "state.body.z", "state.body.pitch", "state.body.roll", "state.wheel_fr.z", "state.wheel_fl.z", "state.wheel_rr.z", "state.wheel_rl.z", "state.seat.v", "state.body.v", "state.body.pitch_rate", "state.body.roll_rate", "state.wheel_fr.v_shifted", "state.wheel_fl.v_shifted", "state.wheel_rr.v_shifted", "state.wheel_rl.v_shifted", "state.distance", "state.we_pitch[1]", "state.we_pitch[2]", "road.z_fr", "road.z_fl", "road.z_rr", "road.z_rl"], "Time derivative of state.we_pitch[2]"),
    real_derivative("der(state.we_pitch[3])", vr::AXIS_DERIVATIVE_FIRST + 26, "", "state.we_pitch[3]", &["state.we_pitch[4]"], "Time derivative of state.we_pitch[3]"),
    real_derivative("der(state.we_pitch[4])", vr::AXIS_DERIVATIVE_FIRST + 27, "", "state.we_pitch[4]", &["state.seat.z", "state.body.z", "state.body.pitch", "state.body.roll", "state.wheel_fr.z", "state.wheel_fl.z", "state.wheel_rr.z", "state.wheel_rl.z", "state.seat.v", "state.body.v", "state.body.pitch_rate", "state.body.roll_rate", "state.wheel_fr.v_shifted", "state.wheel_fl.v_shifted", "state.wheel_rr.v_shifted", "state.wheel_rl.v_shifted", "state.distance", "state.we_pitch[1]", "state.we_pitch[2]", "state.we_pitch[3]", "state.we_pitch[4]", "road.z_fr", "road.z_fl", "road.z_rr", "road.z_rl"], "Time derivative of state.we_pitch[4]"),
    real_derivative("der(state.we_pitch[5])", vr::AXIS_DERIVATIVE_FIRST + 28, "", "state.we_pitch[5]", &["state.we_pitch[6]"], "Time derivative of state.we_pitch[5]"),
    real_derivative("der(state.we_pitch[6])", vr::AXIS_DERIVATIVE_FIRST + 29, "", "state.we_pitch[6]", &["state.we_pitch[3]", "state.we_pitch[5]", "state.we_pitch[6]"], "Time derivative of state.we_pitch[6]"),
    real_derivative("der(state.aw2_integral_pitch)", vr::AXIS_DERIVATIVE_FIRST + 30, "", "state.aw2_integral_pitch", &["state.we_pitch[5]", "state.we_pitch[6]"], "Time derivative of state.aw2_integral_pitch"),
    real_derivative("der(state.aw4_integral_pitch)", vr::AXIS_DERIVATIVE_FIRST + 31, "", "state.aw4_integral_pitch", &["state.we_pitch[5]", "state.we_pitch[6]"], "Time derivative of state.aw4_integral_pitch"),
];

/// What any output may depend on under Model Exchange: the states, the speed (the built-in
/// road's rate) and the road inputs with their rates.
const FULLCAR_ME_OUTPUT_KNOWNS: &[&str] = &[
    "state.seat.z", "state.body.z", "state.body.pitch", "state.body.roll", "state.wheel_fr.z",
    "state.wheel_fl.z", "state.wheel_rr.z", "state.wheel_rl.z", "state.seat.v", "state.body.v",
    "state.body.pitch_rate", "state.body.roll_rate", "state.wheel_fr.v_shifted",
    "state.wheel_fl.v_shifted", "state.wheel_rr.v_shifted", "state.wheel_rl.v_shifted",
    "state.distance", "state.wk[1]", "state.wk[2]", "state.wk[3]", "state.wk[4]", "state.wk[5]",
    "state.wk[6]", "state.wk[7]", "state.wk[8]", "state.aw2_integral", "state.aw4_integral",
    "state.wd_x[1]", "state.wd_x[2]", "state.wd_x[3]", "state.wd_x[4]", "state.wd_x[5]", "state.wd_x[6]", "state.aw2_integral_x", "state.aw4_integral_x", "state.wd_y[1]", "state.wd_y[2]", "state.wd_y[3]", "state.wd_y[4]", "state.wd_y[5]", "state.wd_y[6]", "state.aw2_integral_y", "state.aw4_integral_y", "state.we_roll[1]", "state.we_roll[2]", "state.we_roll[3]", "state.we_roll[4]", "state.we_roll[5]", "state.we_roll[6]", "state.aw2_integral_roll", "state.aw4_integral_roll", "state.we_pitch[1]", "state.we_pitch[2]", "state.we_pitch[3]", "state.we_pitch[4]", "state.we_pitch[5]", "state.we_pitch[6]", "state.aw2_integral_pitch", "state.aw4_integral_pitch",
    "speed", "road.z_fr", "road.z_fl", "road.z_rr", "road.z_rl", "road.v_fr", "road.v_fl",
    "road.v_rr", "road.v_rl",
];

/// The FullCar FMU (modelIdentifier FullCar).
pub const FULLCAR_INFO: ModelInfo = ModelInfo {
    model_name: "FullCar",
    model_identifier: "FullCar",
    description: "8-DOF full-car ride model with driver's seat (Mondin et al., CILAMCE 2024): ISO 8608 road, ISO 2631-1 comfort",
    version: "0.1.0",
    capabilities: Capabilities {
        can_handle_variable_communication_step_size: true,
        can_interpolate_inputs: true,
        max_output_derivative_order: 1,
        can_get_and_set_fmu_state: true,
        can_serialize_fmu_state: true,
        provides_directional_derivative: true,
    },
    model_exchange: Some(MeCapabilities {
        can_get_and_set_fmu_state: true,
        can_serialize_fmu_state: true,
        provides_directional_derivative: true,
        completed_integrator_step_not_needed: false,
        event_indicators: super::fullcar_events::FULLCAR_EVENT_INDICATORS,
        output_knowns: FULLCAR_ME_OUTPUT_KNOWNS,
    }),
    units: FULLCAR_UNITS,
    log_categories: &[
        ("logStatusWarning", "Messages with status fmi2Warning"),
        ("logStatusError", "Messages with status fmi2Error"),
        ("logStatusFatal", "Messages with status fmi2Fatal"),
        ("logCalls", "Every FMI function call"),
        ("logSolver", "Integrator and step information"),
        ("logInfo", "Information about the configuration at fmi2OK: what a coupling expects, inputs held or parameters unused in this interface"),
        ("logAll", "Everything"),
    ],
    default_experiment: [0.0, 10.0, 1e-6, 0.01],
    variables: FULLCAR_VARIABLES,
    arrays: FULLCAR_ARRAYS,
};

/// An FMI 3.0 array over the ten points of one element curve (`model::elements::CURVE_POINTS`):
/// the whole table in one set.
macro_rules! curve_array {
    ($name:literal, $k:literal, $desc:literal) => {
        ArrayVar {
            name: $name,
            vr: vr::ARRAY_FIRST + $k,
            description: $desc,
            elements: &[
                concat!($name, "1"), concat!($name, "2"), concat!($name, "3"), concat!($name, "4"),
                concat!($name, "5"), concat!($name, "6"), concat!($name, "7"), concat!($name, "8"),
                concat!($name, "9"), concat!($name, "10"),
            ],
        }
    };
}
const _: () = assert!(crate::model::elements::CURVE_POINTS == 10, "curve_array! lists ten points");

/// FMI 3.0 arrays of the per-wheel variables, element i being wheel i of the paper's order (fr,
/// fl, rr, rl): one connection or one get in place of four; and of the element curves' points. The scalar names stay (FMI 2.0 and
/// hosts without arrays use them); an array and its elements are the same values.
pub const FULLCAR_ARRAYS: &[ArrayVar] = &[
    ArrayVar { name: "road.z", vr: vr::ARRAY_FIRST, description: "Road heights under the wheels fr, fl, rr, rl (used when road.source = 0)", elements: &["road.z_fr", "road.z_fl", "road.z_rr", "road.z_rl"] },
    ArrayVar { name: "road.v", vr: vr::ARRAY_FIRST + 1, description: "Rates of road.z under Model Exchange (road.source = 0); ignored under Co-Simulation", elements: &["road.v_fr", "road.v_fl", "road.v_rr", "road.v_rl"] },
    ArrayVar { name: "wheel.f_z", vr: vr::ARRAY_FIRST + 2, description: "Total vertical tire forces on the wheels fr, fl, rr, rl (tire.coupling = 1)", elements: &["wheel_fr.f_z", "wheel_fl.f_z", "wheel_rr.f_z", "wheel_rl.f_z"] },
    ArrayVar { name: "wheel.z", vr: vr::ARRAY_FIRST + 3, description: "Wheel vertical displacements fr, fl, rr, rl (q5..q8)", elements: &["wheel_fr.z", "wheel_fl.z", "wheel_rr.z", "wheel_rl.z"] },
    ArrayVar { name: "wheel.road_z", vr: vr::ARRAY_FIRST + 4, description: "Road heights applied under the wheels fr, fl, rr, rl", elements: &["wheel_fr.road_z", "wheel_fl.road_z", "wheel_rr.road_z", "wheel_rl.road_z"] },
    ArrayVar { name: "suspension.deflection", vr: vr::ARRAY_FIRST + 5, description: "Suspension deflections fr, fl, rr, rl", elements: &["suspension_fr.deflection", "suspension_fl.deflection", "suspension_rr.deflection", "suspension_rl.deflection"] },
    ArrayVar { name: "tire.force", vr: vr::ARRAY_FIRST + 6, description: "Dynamic tire forces fr, fl, rr, rl", elements: &["tire_fr.force", "tire_fl.force", "tire_rr.force", "tire_rl.force"] },
    ArrayVar { name: "wheel.v_z", vr: vr::ARRAY_FIRST + 7, description: "Wheel hub vertical velocities fr, fl, rr, rl", elements: &["wheel_fr.v_z", "wheel_fl.v_z", "wheel_rr.v_z", "wheel_rl.v_z"] },
    ArrayVar { name: "wheel.road_v", vr: vr::ARRAY_FIRST + 8, description: "Road rates under the wheels fr, fl, rr, rl", elements: &["wheel_fr.road_v", "wheel_fl.road_v", "wheel_rr.road_v", "wheel_rl.road_v"] },
    ArrayVar { name: "tire.f_static", vr: vr::ARRAY_FIRST + 9, description: "Static tire loads fr, fl, rr, rl", elements: &["tire_fr.f_static", "tire_fl.f_static", "tire_rr.f_static", "tire_rl.f_static"] },
    curve_array!("seat.damper_v", 10, "The seat damper curve's elongation rates (m/s, increasing; the first seat.damper_points are used)"),
    curve_array!("seat.damper_f", 11, "The seat damper curve's forces (N, tension positive)"),
    curve_array!("seat.spring_x", 12, "The seat spring curve's elongations from the static equilibrium (m, increasing; the first seat.spring_points are used)"),
    curve_array!("seat.spring_f", 13, "The seat spring curve's forces over the static load (N)"),
    curve_array!("front.damper_v", 14, "The front damper curve's elongation rates (m/s, increasing; the first front.damper_points are used)"),
    curve_array!("front.damper_f", 15, "The front damper curve's forces (N, tension positive)"),
    curve_array!("front.spring_x", 16, "The front spring curve's elongations from the static equilibrium (m, increasing; the first front.spring_points are used)"),
    curve_array!("front.spring_f", 17, "The front spring curve's forces over the static load (N)"),
    curve_array!("rear.damper_v", 18, "The rear damper curve's elongation rates (m/s, increasing; the first rear.damper_points are used)"),
    curve_array!("rear.damper_f", 19, "The rear damper curve's forces (N, tension positive)"),
    curve_array!("rear.spring_x", 20, "The rear spring curve's elongations from the static equilibrium (m, increasing; the first rear.spring_points are used)"),
    curve_array!("rear.spring_f", 21, "The rear spring curve's forces over the static load (N)"),
];
