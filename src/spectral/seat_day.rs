//! The seat's expected values of one stationary drive and its working day, in one call: what
//! FullCar's `expected.*` calculated parameters give (docs/domain.md section 4b).

use super::daily;
use super::output::Output;
use super::response::{stationary, Drive, DEFAULT_TOLERANCE};
use super::SpectralError;

/// The seat's stationary values (factors applied) and the day made of one period of them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SeatDay {
    /// Wk-weighted r.m.s. of the seat's z, kz = 1 (m/s²).
    pub aw_z: f64,
    /// 1.4 times the Wd-weighted r.m.s. of the seat's x (m/s²).
    pub aw_x: f64,
    /// 1.4 times the Wd-weighted r.m.s. of the seat's y (m/s²).
    pub aw_y: f64,
    /// Directive 2002/44/EC A(8): the highest axis's (Annex part B point 1, m/s²).
    pub eu_a8: f64,
    /// NHO-09 aren of the three axes' resultant (m/s²).
    pub nho09_aren: f64,
    /// NHO-09 aren of the z axis alone, as the paper (m/s²).
    pub aren_z: f64,
}

/// The seat's values for `drive` and a day of `day_s` seconds of it, integrated to the default
/// tolerance ([`DEFAULT_TOLERANCE`]); the errors of [`stationary`] and [`daily::day`].
pub fn seat_day(drive: &Drive, day_s: f64) -> Result<SeatDay, SpectralError> {
    let s = stationary(drive, &Output::SEAT, DEFAULT_TOLERANCE)?;
    let day = daily::day(&s, &[day_s])?;
    let factored = |o: Output| {
        s.get(o)
            .and_then(|r| r.weighted)
            .map(|w| w.axis.factor * w.rms)
            .ok_or_else(|| SpectralError::Output(format!("{} was not computed", o.name())))
    };
    Ok(SeatDay {
        aw_z: factored(Output::SeatZ)?,
        aw_x: factored(Output::SeatX)?,
        aw_y: factored(Output::SeatY)?,
        eu_a8: day.three_axis.eu_a8.value,
        nho09_aren: day.three_axis.nho09_aren.value,
        aren_z: day.z.nho09_aren.value,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::comfort::exposure::EIGHT_HOURS_S;
    use crate::model::VehicleParams;
    use crate::road::{RoadClass, RoadSpec};

    /// An 8 h day of one drive: each axis's A(8) is its aw, the Directive takes the highest,
    /// NHO-09 the resultant, and the z-only aren is aw z (Directive Annex part B point 1, NHO-09).
    #[test]
    fn the_eight_hour_day_is_the_axes_own_values() {
        let drive = Drive {
            vehicle: VehicleParams::default(),
            road: RoadSpec::iso8608(RoadClass::E, 1),
            speed_m_s: 10.0,
        };
        let d = seat_day(&drive, EIGHT_HOURS_S).unwrap();
        let rel = |a: f64, b: f64| (a / b - 1.0).abs();
        assert!(rel(d.aren_z, d.aw_z) < 1e-14, "{d:?}");
        assert!(
            rel(d.eu_a8, d.aw_z.max(d.aw_x).max(d.aw_y)) < 1e-14,
            "{d:?}"
        );
        let resultant = (d.aw_z * d.aw_z + d.aw_x * d.aw_x + d.aw_y * d.aw_y).sqrt();
        assert!(rel(d.nho09_aren, resultant) < 1e-14, "{d:?}");
        // A standing car has no stationary answer.
        let standing = Drive {
            speed_m_s: 0.0,
            ..drive
        };
        assert!(matches!(
            seat_day(&standing, EIGHT_HOURS_S),
            Err(SpectralError::Speed(_))
        ));
    }
}
