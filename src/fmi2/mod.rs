//! FMI 2.0 Co-Simulation and (FullCar) Model Exchange: the only module with FFI and `unsafe`.
//!
//! One variable table per model ([`schema::ModelInfo`], plain data shared with build.rs) drives the
//! generated modelDescription.xml and the get/set dispatch, so the two cannot disagree. The layer is
//! generic over [`model::FmuModel`]; [`fullcar::FullCar`] adapts the simulator to it. The C
//! functions in [`exports`] check pointers and the FMI state table ([`state`]), never unwind into
//! the host, and report failures through the host's logger ([`logger`]).
//!
//! Documented behaviour: inputs are held over a communication step unless the host gives their
//! first derivatives (fmi2SetRealInputDerivatives, canInterpolateInputs), then extrapolated
//! linearly; setting an input value clears its derivative; `speed` is always held.

pub mod exports;
pub mod exports_me;
pub mod fmu_state;
pub mod fullcar;
pub mod instance;
pub mod logger;
pub mod model;
pub mod model_exchange;
pub mod registry;
pub mod resources;
/// The interface description types (plain data, also compiled into build.rs).
pub mod schema;
pub mod state;
pub mod types;

/// The FullCar variable table (plain data, also compiled into build.rs).
pub mod fullcar_table {
    use super::schema::*;
    include!("fullcar_table.rs");
}

/// The Seat and Tire companion tables (plain data, also compiled into build.rs).
pub mod companion_tables {
    use super::schema::*;
    include!("companion_tables.rs");
    include!("comfort_table.rs");
}
/// The Seat and Tire companion FMU models.
pub mod companions;
/// OSP-IS port descriptions shipped beside the FMUs.
pub mod osp;

pub use fullcar_table::{
    vr, FULLCAR_INFO, FULLCAR_UNITS, FULLCAR_VARIABLES, FULLCAR_VEHICLE_NAMES,
};
