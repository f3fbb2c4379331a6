//! The Comfort FMU's interface and the Seat's comfort outputs, as plain data.

use super::companion_info::{companion, POSITIVE};
use super::schema::*;
use crate::comfort::three_axis::Highest;
use crate::companion::AccelerationMeter;
use crate::sim::seat_axes::SeatAxesMetrics;

/// Value references of the Seat's comfort variables.
pub mod seat_comfort_vr {
    /// Real exposure.duration.
    pub const EXPOSURE: u32 = 30;
    /// Real comfort.sample_rate.
    pub const SAMPLE_RATE: u32 = 31;
    /// comfort.a_w, comfort.aw, comfort.mtvv, comfort.vdv, comfort.crest_factor, comfort.A8,
    /// comfort.aren, comfort.vdvr (outputs) from here.
    pub const OUTPUT_FIRST: u32 = 40;
}

/// Value references of the Comfort variables.
pub mod comfort_vr {
    /// Integer comfort.weighting.
    pub const WEIGHTING: u32 = 5;
    /// Real comfort.k.
    pub const K: u32 = 1;
    /// Real exposure.duration.
    pub const EXPOSURE: u32 = 2;
    /// Real comfort.sample_rate.
    pub const SAMPLE_RATE: u32 = 3;
    /// Real input acceleration (the main axis, z in a seat).
    pub const INPUT: u32 = 10;
    /// Real inputs acceleration_x, acceleration_y (the seat's fore-and-aft and lateral axes).
    pub const INPUT_X: u32 = 11;
    /// See [`INPUT_X`].
    pub const INPUT_Y: u32 = 12;
    /// The eight comfort.* outputs from here (same order as the Seat's), then comfort.msdv.
    pub const OUTPUT_FIRST: u32 = 20;
    /// The x and y axes' outputs and the three axes' rules from here.
    pub const AXES_FIRST: u32 = 40;
}

/// The units the Comfort FMU's variables use (its MSDV's m/s1.5 besides the Seat's).
const COMFORT_FMU_UNITS: &[UnitDef] = &units(["s", "m/s2", "Hz", "m/s1.75", "m/s1.5"]);

/// The Comfort meter evaluates nothing between its samples it could give a rate of, and takes the
/// acceleration's rate (first-order hold) when the host gives one.
const COMFORT_CAPS: Capabilities = Capabilities {
    can_handle_variable_communication_step_size: true,
    can_interpolate_inputs: true,
    max_output_derivative_order: 0,
    can_get_and_set_fmu_state: true,
    can_serialize_fmu_state: true,
    provides_directional_derivative: false,
};


/// The Comfort variables in XML order.
pub const COMFORT_VARIABLES: &[Variable] = &concat::<{ COMFORT_SETTINGS.len() + COMFORT_OUTPUTS.len() }>(&[
    COMFORT_SETTINGS,
    &row_vars::<_, { COMFORT_OUTPUTS.len() }>(COMFORT_OUTPUTS),
]);

/// The Comfort parameters and input.
const COMFORT_SETTINGS: &[Variable] = &[
    int_param("comfort.weighting", comfort_vr::WEIGHTING, 1, 0, 3, "ISO 2631-1 Annex A frequency weighting of the input: 0 none (the input is taken as already weighted), 1 Wk (vertical, seated, health and comfort), 2 Wd (horizontal x/y, seated), 3 Wf (vertical, motion sickness, 0.1-0.5 Hz: read comfort.msdv)"),
    real_param("comfort.k", comfort_vr::K, 1.0, "", POSITIVE, None, "Axis multiplying factor k applied to the weighted acceleration (ISO 2631-1 7.2.3, health, seated: 1 for z, 1.4 for x and y)"),
    real_param("exposure.duration", comfort_vr::EXPOSURE, 14400.0, "s", POSITIVE, None, "Daily exposure time the comfort.A8, comfort.aren and comfort.vdvr outputs assume (Mondin et al.: 4 x 1 h)"),
    real_param("comfort.sample_rate", comfort_vr::SAMPLE_RATE, 1000.0, "Hz", Some(200.0), Some(1.0e6), "Fixed rate at which the meter samples the input, on its own time grid t0 + k / fs (> 200 Hz; at 1 kHz the digital Wk is within 1.4 % of Annex A up to 80 Hz)"),
    real_input("acceleration", comfort_vr::INPUT, 0.0, "m/s2", None, "Acceleration to evaluate (unweighted unless comfort.weighting = 0), e.g. a seat model's seat acceleration. Between communication points: the value set plus its input derivative times the elapsed time if the host gives one, else held; sampled at comfort.sample_rate"),
    real_input("acceleration_x", comfort_vr::INPUT_X, 0.0, "m/s2", None, "Seat-surface fore-and-aft acceleration (unweighted), always weighted Wd with kx = 1.4 (ISO 2631-1 Table 1, 7.2.3, health, seated); 0 unless connected. Held or first-order hold and sampled as acceleration"),
    real_input("acceleration_y", comfort_vr::INPUT_Y, 0.0, "m/s2", None, "Seat-surface lateral acceleration (unweighted), always weighted Wd with ky = 1.4 (ISO 2631-1 Table 1, 7.2.3, health, seated); 0 unless connected. Held or first-order hold and sampled as acceleration"),
];

/// The Comfort outputs (maxOutputDerivativeOrder = 0: no rates).
pub const COMFORT_OUTPUTS: &[Row<Accessor<AccelerationMeter>>] = &[
    row(real_output("comfort.a_w", comfort_vr::OUTPUT_FIRST, "m/s2", "Weighted acceleration times comfort.k at the last sample").initial(Deps::None), |m| m.comfort().a_w),
    row(real_output("comfort.aw", comfort_vr::OUTPUT_FIRST + 1, "m/s2", "r.m.s. of the weighted acceleration since the start (ISO 2631-1 eq. 1)").initial(Deps::None), |m| m.comfort().aw),
    row(real_output("comfort.mtvv", comfort_vr::OUTPUT_FIRST + 2, "m/s2", "Maximum transient vibration value, 1 s running r.m.s. (ISO 2631-1 eq. 3)").initial(Deps::None), |m| m.comfort().mtvv),
    row(real_output("comfort.vdv", comfort_vr::OUTPUT_FIRST + 3, "m/s1.75", "Vibration dose value since the start (ISO 2631-1 eq. 5)").initial(Deps::None), |m| m.comfort().vdv),
    row(real_output("comfort.crest_factor", comfort_vr::OUTPUT_FIRST + 4, "", "Crest factor max|a_w| / aw (ISO 2631-1 6.2.1); 0 while aw is 0").initial(Deps::None), |m| m.comfort().crest_factor),
    row(real_output("comfort.A8", comfort_vr::OUTPUT_FIRST + 5, "m/s2", "Daily exposure A(8) = aw sqrt(T / 8 h), T = exposure.duration (2002/44/EC)").initial(Deps::None), |m| m.comfort().a8),
    row(real_output("comfort.aren", comfort_vr::OUTPUT_FIRST + 6, "m/s2", "Normalised exposure aren (NHO-09), T = exposure.duration").initial(Deps::None), |m| m.comfort().aren),
    row(real_output("comfort.vdvr", comfort_vr::OUTPUT_FIRST + 7, "m/s1.75", "Resulting vibration dose value VDVR (NHO-09), the dose extrapolated to T = exposure.duration").initial(Deps::None), |m| m.comfort().vdvr),
    row(real_output("comfort.msdv", comfort_vr::OUTPUT_FIRST + 8, "m/s1.5", "Motion sickness dose value MSDV = (integral of (k a_w)^2 dt)^(1/2) since the start (ISO 2631-1 9.2.2 eq. 12), the clause 9 measure with comfort.weighting = 3 (Wf)").initial(Deps::None), |m| m.comfort().msdv),
    row(real_output("comfort_x.aw", comfort_vr::AXES_FIRST, "m/s2", "r.m.s. of the Wd-weighted acceleration_x times kx = 1.4 since the start (ISO 2631-1 eq. 1, 7.2.3)").initial(Deps::None), |m| m.axes().x.aw),
    row(real_output("comfort_x.vdv", comfort_vr::AXES_FIRST + 1, "m/s1.75", "Vibration dose value of acceleration_x since the start (Wd, 1.4; ISO 2631-1 eq. 5)").initial(Deps::None), |m| m.axes().x.vdv),
    row(real_output("comfort_x.A8", comfort_vr::AXES_FIRST + 2, "m/s2", "A(8) of the x axis, 1.4 awx sqrt(T / 8 h), T = exposure.duration (2002/44/EC)").initial(Deps::None), |m| m.axes().x.a8),
    row(real_output("comfort_y.aw", comfort_vr::AXES_FIRST + 3, "m/s2", "r.m.s. of the Wd-weighted acceleration_y times ky = 1.4 since the start (ISO 2631-1 eq. 1, 7.2.3)").initial(Deps::None), |m| m.axes().y.aw),
    row(real_output("comfort_y.vdv", comfort_vr::AXES_FIRST + 4, "m/s1.75", "Vibration dose value of acceleration_y since the start (Wd, 1.4; ISO 2631-1 eq. 5)").initial(Deps::None), |m| m.axes().y.vdv),
    row(real_output("comfort_y.A8", comfort_vr::AXES_FIRST + 5, "m/s2", "A(8) of the y axis, 1.4 awy sqrt(T / 8 h), T = exposure.duration (2002/44/EC)").initial(Deps::None), |m| m.axes().y.a8),
    row(real_output("comfort.vector_sum", comfort_vr::AXES_FIRST + 6, "m/s2", "ISO 2631-1 vector sum sqrt(comfort_x.aw^2 + comfort_y.aw^2 + comfort.aw^2) for health (6.5, 7.2.3); the three-axis values are the regulations' with the default comfort.weighting = 1 (Wk) and comfort.k = 1 on the z input acceleration").initial(Deps::None), |m| m.axes().vector_sum()),
    row(real_output("comfort.A8_highest", comfort_vr::AXES_FIRST + 7, "m/s2", "Directive 2002/44/EC A(8): the highest of comfort_x.A8, comfort_y.A8 and comfort.A8 (Annex part B point 1); the regulation's value with comfort.weighting = 1 (Wk) and comfort.k = 1").initial(Deps::None), |m| m.axes().directive_a8().value),
    row(real_output("comfort.A8_axis", comfort_vr::AXES_FIRST + 8, "", "The axis of comfort.A8_highest: 1 x, 2 y, 3 z (the input acceleration); the first on a tie").initial(Deps::None), |m| axis_code(m, SeatAxesMetrics::directive_a8)),
    row(real_output("comfort.vdv_highest", comfort_vr::AXES_FIRST + 9, "m/s1.75", "Directive 2002/44/EC daily VDV: the highest of the three axes' VDV extrapolated to exposure.duration (comfort.vdvr is the z axis alone)").initial(Deps::None), |m| m.axes().directive_vdv().value),
    row(real_output("comfort.vdv_axis", comfort_vr::AXES_FIRST + 10, "", "The axis of comfort.vdv_highest: 1 x, 2 y, 3 z (the input acceleration); the first on a tie").initial(Deps::None), |m| axis_code(m, SeatAxesMetrics::directive_vdv)),
    row(real_output("comfort.aren_resultant", comfort_vr::AXES_FIRST + 11, "m/s2", "NHO-09 aren of the resultant sqrt((1.4 awx)^2 + (1.4 awy)^2 + awz^2), T = exposure.duration (comfort.aren is the z axis alone); the regulation's value with comfort.weighting = 1 (Wk) and comfort.k = 1").initial(Deps::None), |m| m.axes().nho09_aren()),
    row(real_output("comfort.vdvr_resultant", comfort_vr::AXES_FIRST + 12, "m/s1.75", "NHO-09 VDVR of the three axes, the fourth-power resultant of their doses extrapolated to exposure.duration (comfort.vdvr is the z axis alone)").initial(Deps::None), |m| m.axes().nho09_vdvr()),
];

/// The Directive's highest axis as a number (1 x, 2 y, 3 z).
fn axis_code(m: &AccelerationMeter, rule: fn(&SeatAxesMetrics) -> Highest) -> f64 {
    rule(&m.axes()).axis.code()
}

/// The Comfort FMU (modelIdentifier Comfort).
pub const COMFORT_INFO: ModelInfo = companion(
    "Comfort",
    "ISO 2631-1 whole-body vibration meter (Wk / Wd / Wf weighting, aw, MTVV, VDV, crest factor, MSDV) with EU A(8) and NHO-09 aren / VDVR: the comfort verdict for any seat model's acceleration",
    COMFORT_CAPS,
    COMFORT_FMU_UNITS,
    COMFORT_VARIABLES,
);
