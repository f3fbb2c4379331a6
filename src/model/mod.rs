//! The paper's 8-DOF full-car model: parameters (Table 1), equations of motion (eq. 6),
//! state-space form (eq. 10), modal analysis (Table 2), frequency response (Figure 3) and the
//! static wheel loads.

pub mod eigen;
pub mod elements;
pub mod frf;
pub mod matrices;
pub mod modal;
pub mod params;
pub mod state_space;
pub mod statics;

pub use matrices::{Dof, Matrices, Vec4, Vec8, NDOF, NWHEEL};
pub use modal::{damped_modes, DampedMode, Modes};
pub use params::{ParamError, VehicleParams, PARAMETERS};
pub use state_space::StateSpaceModel;
pub use statics::{static_tire_loads, GRAVITY};
