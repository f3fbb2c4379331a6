//! One check that a result is a number: a simulated state or a metric that is NaN or infinite
//! becomes a [`NonFinite`] error naming the quantity, its value and the simulated time, instead of
//! a report, a table row, a figure or a verdict computed from it.
//!
//! Every command of the CLI and the FMUs' comfort meters use it ([`first`] is also what
//! [`crate::comfort::ComfortMetrics::first_non_finite`] runs). It reads results; it is called at
//! the end of a run or at a communication point, never per internal step, so it costs nothing in
//! the integration loop.

use crate::comfort::exposure::DailyExposure;
use crate::comfort::VibrationMeter;
use crate::model::matrices::DOF_NAMES as DOF;
use crate::num::Time;
use crate::sim::Simulator;
use std::fmt;

/// A state or metric that is not a finite number, at simulated time `time_s`.
#[derive(Clone, Debug, PartialEq)]
pub struct NonFinite {
    /// What it is (an FMU output name, a degree of freedom, a daily value).
    pub quantity: String,
    /// Its value (NaN or ±inf).
    pub value: f64,
    /// Simulated time (s) at which it was found.
    pub time_s: f64,
}

impl fmt::Display for NonFinite {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} = {} at t = {} s is not a finite number: the simulation diverged (an input is \
             beyond what the model can represent); no result is reported",
            self.quantity,
            self.value,
            Time(self.time_s)
        )
    }
}

impl std::error::Error for NonFinite {}

/// The first (name, value) pair whose value is not finite.
pub fn first<'a>(values: impl IntoIterator<Item = (&'a str, f64)>) -> Option<(&'a str, f64)> {
    values.into_iter().find(|(_, x)| !x.is_finite())
}

/// `Err` naming the first non-finite value of `values` at time `time_s`.
pub fn check<'a>(
    values: impl IntoIterator<Item = (&'a str, f64)>,
    time_s: f64,
) -> Result<(), NonFinite> {
    match first(values) {
        None => Ok(()),
        Some((name, value)) => Err(NonFinite {
            quantity: name.to_string(),
            value,
            time_s,
        }),
    }
}

/// The simulator's state (displacements, velocities, accelerations of every degree of freedom)
/// and, with a built-in seat, its comfort meter, at the current time.
pub fn simulator(sim: &Simulator) -> Result<(), NonFinite> {
    let t = sim.time();
    let k = sim.kinematics();
    for (i, name) in DOF.iter().enumerate() {
        let x = [k.q[i], k.qd[i], k.qdd[i]];
        if let Some(j) = x.iter().position(|v| !v.is_finite()) {
            let what = ["displacement", "velocity", "acceleration"][j];
            return Err(NonFinite {
                quantity: format!("{name} {what}"),
                value: x[j],
                time_s: t,
            });
        }
    }
    match sim.comfort() {
        Some(c) => meter(c.meter(), t),
        None => Ok(()),
    }
}

/// A vibration meter's metrics (aw, MTVV, VDV, crest factor) at time `time_s`.
pub fn meter(m: &VibrationMeter, time_s: f64) -> Result<(), NonFinite> {
    check(
        [
            ("aw", m.aw()),
            ("MTVV", m.mtvv()),
            ("VDV", m.vdv()),
            ("crest factor", m.crest_factor()),
        ],
        time_s,
    )
}

/// The daily values of a working day (A(8), daily VDV, aren, VDVR) before any verdict is read
/// from them; `time_s` is the simulated time they come from.
pub fn daily(d: &DailyExposure, time_s: f64) -> Result<(), NonFinite> {
    check(
        [
            ("EU A(8)", d.eu_a8.value),
            ("EU daily VDV", d.eu_vdv.value),
            ("NHO-09 aren", d.nho09_aren.value),
            ("NHO-09 VDVR", d.nho09_vdvr.value),
        ],
        time_s,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_first_non_finite_value_is_named_with_the_time() {
        assert!(check([("a", 1.0), ("b", -2.0)], 3.0).is_ok());
        let e = check([("a", 1.0), ("b", f64::NAN), ("c", f64::INFINITY)], 2.5).unwrap_err();
        assert_eq!((e.quantity.as_str(), e.time_s), ("b", 2.5));
        assert!(e.to_string().starts_with("b = NaN at t = 2.5 s"), "{e}");
    }
}
