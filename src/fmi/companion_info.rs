//! What every companion FMU's description shares (the identifier, version, log categories and
//! default experiment, the units, the positive lower bound), below both the Seat/Tire tables
//! ([`super::companion_tables`]) and the Comfort table ([`super::comfort_table`]), which use it
//! and not each other's internals.

use super::schema::*;

/// The units of the Seat and Tire motion variables.
pub(super) const COMPANION_UNITS: &[UnitDef] = &units(["kg", "N/m", "N.s/m", "m", "s", "m/s", "m/s2", "N"]);

/// The log categories of every companion.
pub(super) const COMPANION_LOG: &[(&str, &str)] = &[
    ("logStatusWarning", "Messages with status fmi2Warning"),
    ("logStatusError", "Messages with status fmi2Error"),
    ("logStatusFatal", "Messages with status fmi2Fatal"),
    ("logCalls", "Every FMI function call"),
    ("logInfo", "Information about the configuration at fmi2OK: inputs held or parameters unused in this interface"),
    ("logAll", "Everything"),
];

/// A companion FMU's description: its identifier is its name, and it shares the version, the
/// log categories and the default experiment (10 s at 1 ms) of every companion.
pub(super) const fn companion(
    name: &'static str,
    description: &'static str,
    capabilities: Capabilities,
    units: &'static [UnitDef],
    variables: &'static [Variable],
) -> ModelInfo {
    ModelInfo {
        model_name: name,
        model_identifier: name,
        description,
        version: "0.1.0",
        capabilities,
        model_exchange: None,
        units,
        log_categories: COMPANION_LOG,
        default_experiment: [0.0, 10.0, 1e-6, 0.001],
        variables,
        arrays: &[],
    }
}

/// The Seat's units: the companion units plus those of the comfort metrics.
pub(super) const COMFORT_UNITS: &[UnitDef] = &units(["kg", "N/m", "N.s/m", "m", "s", "m/s", "m/s2", "N", "Hz", "m/s1.75"]);

/// The smallest positive lower bound of a parameter that must be > 0.
pub(super) const POSITIVE: Option<f64> = Some(1e-300);
