//! The tire lift-off remark of `simulate` and `exposure`: a linear tire whose total force goes
//! below zero pulls the wheel to the road, and the run is outside the model's range.

use crate::sim::{LiftOff, Simulator};
use serde::Serialize;

/// Lift-off of one run, for the JSON report (key `tire_lift_off`).
#[derive(Debug, Clone, Serialize)]
pub struct TireLiftOff {
    /// Integrator of the run.
    pub solver: String,
    /// Lift-off events summed over the four wheels (total force going below zero).
    pub events: u64,
    /// Time with any total tire force below zero (s).
    pub time_s: f64,
    /// Smallest total tire force (static load + dynamic force) of any wheel (N).
    pub min_total_force_n: f64,
    /// First wheel to pull (FR, FL, RR, RL), if any.
    pub first_wheel: Option<&'static str>,
    /// Time of the first event (s), if any.
    pub first_time_s: Option<f64>,
}

impl TireLiftOff {
    /// The statistics of `sim` so far.
    pub fn of(sim: &Simulator) -> Self {
        let l: &LiftOff = sim.lift_off();
        Self {
            solver: sim.config().solver.name().to_string(),
            events: l.events,
            time_s: l.time_s,
            min_total_force_n: l.min_force_n,
            first_wheel: l.first.map(|(w, _)| crate::sim::lift_off::WHEELS[w]),
            first_time_s: l.first.map(|(_, t)| t),
        }
    }

    /// One line for the text report.
    pub fn line(&self) -> String {
        if self.events == 0 {
            return format!(
                "tire lift-off ({}): none (smallest total tire force {:.0} N)",
                self.solver, self.min_total_force_n
            );
        }
        format!(
            "tire lift-off ({}): {}, {:.3} s with a tire force below zero (minimum {:.0} N, first: {} wheel at t = {} s). \
             The linear tire model is outside its range on this road/speed (it pulls the wheel to the road); use the FMU with \
             tire.coupling = 1 and Tire.fmu (tire.lift_off = 1) for wheels that leave the road",
            self.solver,
            super::output::count(self.events as usize, "event", "events"),
            self.time_s,
            self.min_total_force_n,
            self.first_wheel.unwrap_or("-"),
            self.first_time_s.unwrap_or(0.0)
        )
    }
}
