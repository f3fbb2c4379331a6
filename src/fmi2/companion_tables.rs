// The Seat and Tire companion FMUs' interfaces, as plain data.
//
// `include!`d by build.rs and by the crate (after schema.rs): no `use`, no inner attributes.

/// Value references of the Seat variables.
pub mod seat_vr {
    /// seat.m, seat.k, seat.c, seat.stop_gap, seat.stop_k, seat.step (parameters 1..=6).
    pub const PARAM_FIRST: u32 = 1;
    /// base.z, base.v_z, base.a_z (inputs).
    pub const BASE_FIRST: u32 = 10;
    /// base.f_z (output); seat.z, seat.v, seat.a, seat.deflection follow.
    pub const OUTPUT_FIRST: u32 = 20;
}

/// Value references of the Tire variables.
pub mod tire_vr {
    /// tire.k, tire.c, tire.preload (parameters 1..=3).
    pub const PARAM_FIRST: u32 = 1;
    /// Integer tire.lift_off.
    pub const LIFT_OFF: u32 = 1;
    /// Integer tire.extrapolation.
    pub const EXTRAPOLATION: u32 = 2;
    /// hub.z, hub.v_z, road.z, road.v_z (inputs).
    pub const INPUT_FIRST: u32 = 10;
    /// hub.f_z (output); tire.in_contact, tire.lift_off_count, tire.lift_off_time follow.
    pub const OUTPUT_FIRST: u32 = 20;
}

const COMPANION_UNITS: &[UnitDef] = &[
    UnitDef { name: "kg", base: Some([1, 0, 0, 0, 0, 0, 0, 0]) },
    UnitDef { name: "N/m", base: Some([1, 0, -2, 0, 0, 0, 0, 0]) },
    UnitDef { name: "N.s/m", base: Some([1, 0, -1, 0, 0, 0, 0, 0]) },
    UnitDef { name: "m", base: Some([0, 1, 0, 0, 0, 0, 0, 0]) },
    UnitDef { name: "s", base: Some([0, 0, 1, 0, 0, 0, 0, 0]) },
    UnitDef { name: "m/s", base: Some([0, 1, -1, 0, 0, 0, 0, 0]) },
    UnitDef { name: "m/s2", base: Some([0, 1, -2, 0, 0, 0, 0, 0]) },
    UnitDef { name: "N", base: Some([1, 1, -2, 0, 0, 0, 0, 0]) },
];

const COMPANION_LOG: &[(&str, &str)] = &[
    ("logStatusWarning", "Messages with status fmi2Warning"),
    ("logStatusError", "Messages with status fmi2Error"),
    ("logStatusFatal", "Messages with status fmi2Fatal"),
    ("logCalls", "Every FMI function call"),
    ("logAll", "Everything"),
];

/// The Seat extrapolates its base from base.z, base.v_z, base.a_z (no input derivatives needed)
/// and gives the force rate as an output derivative.
const SEAT_CAPS: Capabilities = Capabilities {
    can_handle_variable_communication_step_size: true,
    can_interpolate_inputs: false,
    max_output_derivative_order: 1,
    can_get_and_set_fmu_state: true,
    can_serialize_fmu_state: true,
    provides_directional_derivative: false,
};

/// The Tire uses the input derivatives of hub.v_z and road.v_z (accelerations) to extrapolate
/// its inputs, and gives the force rate as an output derivative.
const TIRE_CAPS: Capabilities = Capabilities {
    can_interpolate_inputs: true,
    ..SEAT_CAPS
};

/// The Seat variables.
pub const SEAT_VARIABLES: &[Variable] = &[
    real_param("seat.m", 1, 100.0, "kg", Some(1.0), Some(2000.0), "Mass of seat and occupant (paper Table 1 m1)"),
    real_param("seat.k", 2, 98935.0, "N/m", Some(1.0), Some(1e9), "Seat stiffness (Table 1 k1)"),
    real_param("seat.c", 3, 615.0, "N.s/m", Some(0.0), Some(1e7), "Seat damping (Table 1 c1)"),
    real_param("seat.stop_gap", 4, 0.0, "m", Some(0.0), Some(1.0), "Free travel |z - z_base| before the end stop engages; 0 = no end stop"),
    real_param("seat.stop_k", 5, 0.0, "N/m", Some(0.0), Some(1e9), "End-stop stiffness beyond the gap"),
    real_param("seat.step", 6, 0.0001, "s", Some(1e-6), Some(1.0), "Runge-Kutta 4 substep; at most the RK4 stability limit of the seat (checked at fmi2ExitInitializationMode, the limit in the message)"),
    real_input("base.z", 10, 0.0, "m", None, "Vertical displacement of the seat mount point (FullCar seat_mount.z)"),
    real_input("base.v_z", 11, 0.0, "m/s", None, "Vertical velocity of the mount point (FullCar seat_mount.v_z)"),
    real_input("base.a_z", 12, 0.0, "m/s2", None, "Vertical acceleration of the mount point (FullCar seat_mount.a_z), for quadratic extrapolation"),
    real_output("base.f_z", 20, "N", "Force of the seat on the body at the mount point, positive up (FullCar seat_mount.f_z)").feedthrough(&["base.z", "base.v_z"]).initial(Deps::None),
    real_output("seat.z", 21, "m", "Seat vertical displacement from static equilibrium").initial(Deps::On(&["base.z"])),
    real_output("seat.v", 22, "m/s", "Seat vertical velocity").initial(Deps::On(&["base.v_z"])),
    real_output("seat.a", 23, "m/s2", "Seat vertical acceleration (unweighted; ISO 2631-1 input)").feedthrough(&["base.z", "base.v_z"]).initial(Deps::None),
    real_output("seat.deflection", 24, "m", "Seat deflection z - z_base").feedthrough(&["base.z"]).initial(Deps::None),
    // ISO 2631-1 of the seat's own acceleration (comfort_table.rs has the value references).
    real_param("exposure.duration", seat_comfort_vr::EXPOSURE, 14400.0, "s", POSITIVE, None, "Daily exposure time the comfort.A8, comfort.aren and comfort.vdvr outputs assume (Mondin et al.: 4 x 1 h)"),
    real_param("comfort.sample_rate", seat_comfort_vr::SAMPLE_RATE, 1000.0, "Hz", Some(200.0), Some(1.0e6), "Fixed rate at which the comfort meter samples seat.a, on the seat's own time grid t0 + k / fs, independent of seat.step and of the communication step"),
    real_output("comfort.a_w", seat_comfort_vr::OUTPUT_FIRST, "m/s2", "Wk-weighted seat acceleration at the last meter sample (ISO 2631-1, kz = 1)").initial(Deps::None),
    real_output("comfort.aw", seat_comfort_vr::OUTPUT_FIRST + 1, "m/s2", "r.m.s. of the weighted seat acceleration since the start (ISO 2631-1 eq. 1)").initial(Deps::None),
    real_output("comfort.mtvv", seat_comfort_vr::OUTPUT_FIRST + 2, "m/s2", "Maximum transient vibration value, 1 s running r.m.s. (ISO 2631-1 eq. 3)").initial(Deps::None),
    real_output("comfort.vdv", seat_comfort_vr::OUTPUT_FIRST + 3, "m/s1.75", "Vibration dose value since the start (ISO 2631-1 eq. 5)").initial(Deps::None),
    real_output("comfort.crest_factor", seat_comfort_vr::OUTPUT_FIRST + 4, "", "Crest factor max|a_w| / aw (ISO 2631-1 6.2.1)").initial(Deps::None),
    real_output("comfort.A8", seat_comfort_vr::OUTPUT_FIRST + 5, "m/s2", "Daily exposure A(8) = aw sqrt(T / 8 h), T = exposure.duration (2002/44/EC)").initial(Deps::None),
    real_output("comfort.aren", seat_comfort_vr::OUTPUT_FIRST + 6, "m/s2", "Normalised exposure aren (NHO-09), T = exposure.duration").initial(Deps::None),
    real_output("comfort.vdvr", seat_comfort_vr::OUTPUT_FIRST + 7, "m/s1.75", "Resulting vibration dose value VDVR (NHO-09), T = exposure.duration").initial(Deps::None),
];

/// The Seat FMU (modelIdentifier Seat).
pub const SEAT_INFO: ModelInfo = ModelInfo {
    model_name: "Seat",
    model_identifier: "Seat",
    description: "Seat plus occupant, 1-DOF on a moving base (Mondin et al. Table 1), optional end stops, ISO 2631-1 comfort of its acceleration: companion of FullCar with seat.coupling = 1",
    version: "0.1.0",
    capabilities: SEAT_CAPS,
    model_exchange: None,
    units: COMFORT_UNITS,
    log_categories: COMPANION_LOG,
    default_experiment: [0.0, 10.0, 1e-6, 0.001],
    variables: SEAT_VARIABLES,
};

/// The Tire variables.
pub const TIRE_VARIABLES: &[Variable] = &[
    real_param("tire.k", 1, 200000.0, "N/m", Some(1.0), Some(1e9), "Tire vertical stiffness (Table 1 k6..k9)"),
    real_param("tire.c", 2, 615.0, "N.s/m", Some(0.0), Some(1e7), "Tire vertical damping (Table 1 c6..c9)"),
    real_param("tire.preload", 3, 10215.190084, "N", Some(0.0), Some(1e7), "Static load F0 (FullCar tire_*.f_static; default: front-right of Table 1)"),
    int_param("tire.lift_off", 1, 1, 0, 1, "1: the force never pulls (max(0, F)), the wheel can leave the road; 0: linear tire"),
    int_param("tire.extrapolation", 2, 1, 0, 1, "1: between communication points the inputs move with their rates (hub.z with hub.v_z, hub.v_z with its input derivative; road likewise), so the force after a step refers to the step end; 0: inputs held as set"),
    real_input("hub.z", 10, 0.0, "m", None, "Wheel hub vertical displacement (FullCar wheel_*.z)"),
    real_input("hub.v_z", 11, 0.0, "m/s", None, "Wheel hub vertical velocity (FullCar wheel_*.v_z); its input derivative is the hub acceleration (FullCar output derivative of wheel_*.v_z)"),
    real_input("road.z", 12, 0.0, "m", None, "Road height under the wheel (FullCar wheel_*.road_z)"),
    real_input("road.v_z", 13, 0.0, "m/s", None, "Road rate under the wheel (FullCar wheel_*.road_v)"),
    real_output("hub.f_z", 20, "N", "Total tire force on the wheel, positive up: max(0, F0 + k (zr - zw) + c (vr - vw)) (FullCar wheel_*.f_z)").feedthrough(&["hub.z", "hub.v_z", "road.z", "road.v_z"]),
    real_output("tire.in_contact", 21, "", "1 while the tire carries load, 0 while the wheel is off the road"),
    real_output("tire.lift_off_count", 22, "", "Lift-off episodes since the start"),
    real_output("tire.lift_off_time", 23, "s", "Total time off the road since the start"),
];

/// The Tire FMU (modelIdentifier Tire).
pub const TIRE_INFO: ModelInfo = ModelInfo {
    model_name: "Tire",
    model_identifier: "Tire",
    description: "Point-contact tire with lift-off (Mondin et al. Table 1 k, c; static preload): companion of FullCar with tire.coupling = 1",
    version: "0.1.0",
    capabilities: TIRE_CAPS,
    model_exchange: None,
    units: COMPANION_UNITS,
    log_categories: COMPANION_LOG,
    default_experiment: [0.0, 10.0, 1e-6, 0.001],
    variables: TIRE_VARIABLES,
};
