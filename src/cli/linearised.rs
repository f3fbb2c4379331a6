//! What the linear analyses (`modes`, `frf`) say about a car with nonlinear elements: their
//! matrices hold the elements' linearisation about the static equilibrium (docs/domain.md
//! section 6), so their answers are the small-motion ones.

use crate::model::VehicleParams;
use serde_json::{json, Value};

/// The text line, `None` for the paper's linear elements.
pub fn line(p: &VehicleParams) -> Option<String> {
    (!p.elements.is_linear()).then(|| {
        format!(
            "note: the nonlinear elements of the {} are linearised about the static equilibrium \
             (spring slope at 0, damper mean of bump and rebound slopes, stops not engaged)",
            p.elements.nonlinear_sites()
        )
    })
}

/// Prints [`line`] if there is one.
pub fn print(p: &VehicleParams) {
    if let Some(l) = line(p) {
        println!("{l}");
    }
}

/// Adds the JSON field `nonlinear_elements` to `out` for a car with nonlinear elements.
pub fn add_json(p: &VehicleParams, out: &mut Value) {
    if !p.elements.is_linear() {
        out["nonlinear_elements"] = json!({
            "sites": p.elements.nonlinear_sites(),
            "treatment": "linearised about the static equilibrium",
        });
    }
}
