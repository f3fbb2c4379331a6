//! FullCar's `expected.*` calculated parameters: the seat's stationary aw and the 8 h day of the
//! spectral method ([`crate::spectral::seat_day`]) for the configured built-in road and the
//! speed at initialization. No physics here: which configurations have a stationary answer, and
//! the one evaluation (about 1 ms) made at the first read, never per step.
//!
//! Where there is none (the road.z_* inputs, an external seat or tires, nonlinear elements, a
//! standing car, a mode without damping) every `expected.*` value reads 0 and `expected.valid` 0, at fmi2OK: a strict
//! host reads every declared variable, and NaN is no OK value. The reason is logged at OK.

use super::model::Values;
use super::vr;
use crate::comfort::exposure::EIGHT_HOURS_S;
use crate::num::Num;
use crate::sim::{Port, RoadSource};
use crate::spectral::{seat_day, Drive, SeatDay, MIN_SPEED};
use std::cell::OnceCell;

/// The stationary drive of the configuration, or why it has none; its day, computed once.
#[derive(Clone, Debug)]
pub struct Expected {
    /// The speed `drive` is for (m/s).
    speed: f64,
    drive: Result<Drive, String>,
    day: OnceCell<Result<SeatDay, String>>,
}

impl Expected {
    /// The drive the parameter values and the current `speed` describe (`Err`: why none).
    pub fn of(values: &Values) -> Self {
        Self {
            speed: values.real(vr::SPEED),
            drive: drive(values),
            day: OnceCell::new(),
        }
    }

    /// Follows the speed set so far (before initialization ends: afterwards the values are
    /// fixed); keeps the day evaluated when the speed is the same.
    pub fn follow_speed(&mut self, values: &Values) {
        if values.real(vr::SPEED).to_bits() != self.speed.to_bits() {
            *self = Self::of(values);
        }
    }

    /// Why the values are 0, if known without evaluating the day: `None` for a drive not yet
    /// evaluated.
    pub fn known_unavailable(&self) -> Option<&str> {
        match (&self.drive, self.day.get()) {
            (Err(why), _) | (_, Some(Err(why))) => Some(why),
            _ => None,
        }
    }

    /// The day, evaluated at the first call.
    fn day(&self) -> &Result<SeatDay, String> {
        self.day.get_or_init(|| {
            let d = self.drive.as_ref().map_err(Clone::clone)?;
            seat_day(d, EIGHT_HOURS_S)
                .map_err(|e| format!("no stationary answer for this configuration: {e}"))
        })
    }

    /// The `expected.*` value with value reference `r`.
    pub fn real(&self, r: u32) -> Option<f64> {
        if !vr::EXPECTED.contains(&r) {
            return None;
        }
        let Ok(d) = self.day() else {
            return Some(0.0);
        };
        Some(match r - vr::EXPECTED_FIRST {
            0 => 1.0,
            1 => d.aw_z,
            2 => d.aw_x,
            3 => d.aw_y,
            4 => d.eu_a8,
            5 => d.nho09_aren,
            _ => d.aren_z,
        })
    }
}

/// The stationary drive of `values`, or the reason there is none.
fn drive(values: &Values) -> Result<Drive, String> {
    let cfg = super::fullcar::config(values)?;
    let RoadSource::Builtin(road) = cfg.road else {
        return Err(
            "road.source = 0: the road is the road.z_* inputs, which have no \
                    stationary spectrum (set road.source = 1 for the built-in ISO 8608 road)"
                .into(),
        );
    };
    let c = super::fullcar::coupling(values)?;
    if c.seat != Port::Builtin || c.tires != Port::Builtin {
        return Err(
            "seat.coupling or tire.coupling = 1: the stationary method is for the \
                    linear car with its built-in seat and tires"
                .into(),
        );
    }
    if !cfg.vehicle.elements.is_linear() {
        return Err(format!(
            "nonlinear elements at the {}: the stationary method is for the linear car (its \
             linearisation would be taken for the car)",
            cfg.vehicle.elements.nonlinear_sites()
        ));
    }
    let speed = values.real(vr::SPEED);
    if speed.abs() < MIN_SPEED {
        return Err(format!(
            "speed = {} m/s: a standing car (|speed| < {MIN_SPEED} m/s) has no road input",
            Num(speed)
        ));
    }
    Ok(Drive {
        vehicle: cfg.vehicle,
        road,
        speed_m_s: speed,
    })
}
