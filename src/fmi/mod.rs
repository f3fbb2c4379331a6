//! The FMI interface: the only module with FFI and `unsafe`. The variable tables, the instances
//! and the state machine are the same for every FMI version; [`fmi2`] and [`fmi3`] hold each
//! version's C types and functions, thin wrappers over the shared C boundary ([`boundary`]).
//!
//! One variable table per model ([`schema::ModelInfo`], plain data) drives the generated
//! modelDescription.xml ([`crate::package`]) and the get/set dispatch, so the two cannot disagree. The layer is
//! generic over [`model::FmuModel`]; [`fullcar::FullCar`] adapts the simulator to it. The C
//! functions in [`fmi2::exports`] and [`fmi3::exports`] check pointers and the FMI state table
//! ([`state`]), never unwind into the host, and report failures through the host's logger
//! ([`logger`]).
//!
//! Documented behaviour: inputs are held over a communication step unless the host gives their
//! first derivatives (fmi2SetRealInputDerivatives, canInterpolateInputs), then extrapolated
//! linearly; setting an input value clears its derivative; `speed` is always held.

pub mod boundary;
pub mod co_simulation;
pub mod fmi2;
pub mod fmi3;
pub mod fmu_state;
pub mod fullcar;
mod fullcar_expected;
pub mod host;
pub mod instance;
pub mod instantiate;
pub mod logger;
pub mod model;
pub mod model_exchange;
pub mod registry;
pub mod resources;
pub mod schema;
pub mod state;

// The tables keep one variable per line (rustfmt would spread each over a dozen).
#[rustfmt::skip]
pub mod comfort_table;
#[rustfmt::skip]
mod companion_info;
#[rustfmt::skip]
pub mod companion_tables;
#[rustfmt::skip]
pub mod fullcar_table;
#[rustfmt::skip]
pub mod fullcar_events;
/// The Seat and Tire companion FMU models.
pub mod companions;

pub use fullcar_table::{
    vr, FULLCAR_INFO, FULLCAR_UNITS, FULLCAR_VARIABLES, FULLCAR_VEHICLE_NAMES,
};

#[cfg(test)]
mod tests {
    /// The table modules import in one direction: the Seat/Tire tables use the Comfort table
    /// (the Seat's comfort rows), both use `companion_info`, and neither is imported back.
    #[test]
    fn table_imports_form_no_circle() {
        let uses = |src: &str, module: &str| {
            src.lines()
                .map(|l| l.trim_start().trim_start_matches("pub "))
                .any(|l| l.starts_with("use ") && l.contains(module))
        };
        let comfort = include_str!("comfort_table.rs");
        let info = include_str!("companion_info.rs");
        assert!(!uses(comfort, "companion_tables"));
        assert!(!uses(info, "companion_tables") && !uses(info, "comfort_table"));
        assert!(uses(include_str!("companion_tables.rs"), "comfort_table"));
    }
}
