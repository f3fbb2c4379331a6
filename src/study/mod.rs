//! Studies over the model, independent of the FMI layer and of the command line: the parameter
//! set ([`params`]), drives and duty cycles ([`cycle`]), what a drive measured at the seat and how
//! drives combine into a working day ([`day`]), and sweep plans ([`sweep`]).
//!
//! The command line (`exposure --cycle`, `sweep`) and the Python package call these instead of
//! writing the combination again, so every route gives the same numbers bit for bit.

pub mod cycle;
pub mod day;
pub mod params;
mod solver_row;
pub mod sweep;

pub use day::{DayMetrics, DriveMetrics, FmuAxes, FmuDrive};
pub use params::{Group, Kind, Parameter, ParameterError, ParameterSet, PARAMETERS};
