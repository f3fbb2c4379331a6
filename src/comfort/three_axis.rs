//! The seat in three axes: what Directive 2002/44/EC, NHO-09 and ISO 2631-1 make of the x, y
//! and z measurements at the seat surface (docs/domain.md section 4a).
//!
//! * Directive 2002/44/EC, Annex part B point 1: A(8) and the daily VDV are the **highest** of
//!   the three axes' values with the factors 1.4, 1.4, 1 ([`Highest`], which names the axis).
//! * NHO-09 (FUNDACENTRO 2013): arep is the **resultant** of the three axes,
//!   sqrt((1.4 amx)² + (1.4 amy)² + amz²), aren = arep sqrt(T / 8 h) over the day's components;
//!   VDVR is the fourth-power resultant of the axes' extrapolated doses,
//!   (VDVexp,x⁴ + VDVexp,y⁴ + VDVexp,z⁴)^(1/4) ([`nho09_aren`], [`nho09_vdvr`]).
//! * ISO 2631-1 6.5 / 7.2.3: the vector sum of the factored axes for health ([`vector_sum`]),
//!   equal to NHO-09's arep for one component.
//! * ISO 2631-1 clause 8.2: the point vibration total value at the seat surface for comfort, from
//!   the translational axes (factors 1) and the rotational ones (We; rx 0.63 m/rad, ry 0.4 m/rad,
//!   rz 0.2 m/rad; this model has no yaw, rz = 0), judged against the comfort reactions of
//!   Annex C ([`comfort_band`]).

use super::exposure::{self, Judged, Period};
use serde::Serialize;

/// A seat-surface axis (ISO 2631-1 Figure 1, basicentric: x back-to-chest, y right-to-left,
/// z buttocks-to-head; for a forward-facing seat these are ISO 8855's x, y, z).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum SeatAxis {
    /// Fore-and-aft.
    X,
    /// Lateral.
    Y,
    /// Vertical.
    Z,
}

impl SeatAxis {
    /// The axis's letter as the reports print it.
    pub fn name(self) -> &'static str {
        match self {
            SeatAxis::X => "x",
            SeatAxis::Y => "y",
            SeatAxis::Z => "z",
        }
    }

    /// The axis as the FMUs' Real outputs give it: 1 x, 2 y, 3 z (0 is left for "not measured").
    pub fn code(self) -> f64 {
        match self {
            SeatAxis::X => 1.0,
            SeatAxis::Y => 2.0,
            SeatAxis::Z => 3.0,
        }
    }
}

/// Comfort factor of the rotational axis rx (roll) at the seat surface (ISO 2631-1 8.2, m/rad).
pub const COMFORT_K_RX: f64 = 0.63;
/// Comfort factor of the rotational axis ry (pitch) at the seat surface (ISO 2631-1 8.2, m/rad).
pub const COMFORT_K_RY: f64 = 0.4;

/// A value per seat axis (x, y, z), each with its health factor applied already.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct PerAxis {
    /// Fore-and-aft (kx = 1.4 applied).
    pub x: f64,
    /// Lateral (ky = 1.4 applied).
    pub y: f64,
    /// Vertical (kz = 1).
    pub z: f64,
}

impl PerAxis {
    fn iter(self) -> [(SeatAxis, f64); 3] {
        [
            (SeatAxis::X, self.x),
            (SeatAxis::Y, self.y),
            (SeatAxis::Z, self.z),
        ]
    }
}

/// The highest axis's value and which axis it is.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Highest {
    /// The axis with the largest value (the first of x, y, z on a tie).
    pub axis: SeatAxis,
    /// Its value.
    pub value: f64,
}

/// The Directive's rule: the highest of the (factored) axis values, with its axis.
pub fn highest(v: PerAxis) -> Highest {
    let mut best = Highest {
        axis: SeatAxis::X,
        value: v.x,
    };
    for (axis, value) in v.iter() {
        if value > best.value {
            best = Highest { axis, value };
        }
    }
    best
}

/// ISO 2631-1 vector sum sqrt(x² + y² + z²) of factored axis values (6.5; 7.2.3 for health).
pub fn vector_sum(v: PerAxis) -> f64 {
    (v.x * v.x + v.y * v.y + v.z * v.z).sqrt()
}

/// The day of one axis: its periods (factor applied in each period's aw and VDV).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct AxisDay {
    /// The day's components on x.
    pub x: Vec<Period>,
    /// On y.
    pub y: Vec<Period>,
    /// On z.
    pub z: Vec<Period>,
}

/// Each axis's daily A(8) = sqrt(Σ aw_i² T_i / 8 h) (Directive Annex part B point 1).
pub fn daily_a8(day: &AxisDay) -> PerAxis {
    PerAxis {
        x: exposure::aren(&day.x),
        y: exposure::aren(&day.y),
        z: exposure::aren(&day.z),
    }
}

/// Each axis's daily VDV = (Σ VDV_exp,i⁴)^(1/4) (the fourth-power dose method).
pub fn daily_vdv(day: &AxisDay) -> PerAxis {
    PerAxis {
        x: exposure::vdvr(&day.x),
        y: exposure::vdvr(&day.y),
        z: exposure::vdvr(&day.z),
    }
}

/// NHO-09 aren from the resultant arep of every component: sqrt(Σ_i arep_i² T_i / 8 h) with
/// arep_i² = Σ_axes (k a_i)², i.e. the vector sum of the axes' daily values.
pub fn nho09_aren(day: &AxisDay) -> f64 {
    vector_sum(daily_a8(day))
}

/// NHO-09 VDVR = (Σ_axes VDVexp_axis⁴)^(1/4), each axis's VDVexp combining its components.
pub fn nho09_vdvr(day: &AxisDay) -> f64 {
    fourth_power_sum(daily_vdv(day))
}

/// (x⁴ + y⁴ + z⁴)^(1/4): NHO-09's resultant of the axes' vibration dose values.
pub fn fourth_power_sum(v: PerAxis) -> f64 {
    (v.x.powi(4) + v.y.powi(4) + v.z.powi(4)).powf(0.25)
}

/// A working day judged on the seat's three axes by the two regulations' own rules.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ThreeAxisDaily {
    /// Each axis's daily A(8) (factors applied, m/s²).
    pub a8: PerAxis,
    /// Each axis's daily VDV (factors applied, m/s^1.75).
    pub vdv: PerAxis,
    /// Directive 2002/44/EC A(8): the highest axis's, against its action and limit values.
    pub eu_a8: Judged,
    /// The axis of [`Self::eu_a8`].
    pub eu_a8_axis: SeatAxis,
    /// Directive 2002/44/EC daily VDV: the highest axis's.
    pub eu_vdv: Judged,
    /// The axis of [`Self::eu_vdv`].
    pub eu_vdv_axis: SeatAxis,
    /// NHO-09 aren of the resultant ([`nho09_aren`]).
    pub nho09_aren: Judged,
    /// NHO-09 VDVR of the resultant ([`nho09_vdvr`]).
    pub nho09_vdvr: Judged,
}

/// Judges the day `day` on three axes (the z-only judgement is [`exposure::assess`] of `day.z`).
pub fn assess(day: &AxisDay) -> ThreeAxisDaily {
    let (a8, vdv) = (daily_a8(day), daily_vdv(day));
    let (ha, hv) = (highest(a8), highest(vdv));
    ThreeAxisDaily {
        a8,
        vdv,
        eu_a8: Judged::new(ha.value, exposure::EU_A8),
        eu_a8_axis: ha.axis,
        eu_vdv: Judged::new(hv.value, exposure::EU_VDV),
        eu_vdv_axis: hv.axis,
        nho09_aren: Judged::new(nho09_aren(day), exposure::NHO09_AREN),
        nho09_vdvr: Judged::new(nho09_vdvr(day), exposure::NHO09_VDVR),
    }
}

/// ISO 2631-1 clause 8.2 point vibration total value at the seat surface for comfort (m/s²):
/// sqrt(awx² + awy² + awz² + (0.63 awrx)² + (0.4 awry)²), translational factors 1, the r.m.s.
/// values unfactored (Wd, Wd, Wk; We on the rotations, rad/s²). rz (yaw) is not in the model.
pub fn point_vibration_total(awx: f64, awy: f64, awz: f64, aw_roll: f64, aw_pitch: f64) -> f64 {
    let (rx, ry) = (COMFORT_K_RX * aw_roll, COMFORT_K_RY * aw_pitch);
    (awx * awx + awy * awy + awz * awz + rx * rx + ry * ry).sqrt()
}

/// The comfort reactions of ISO 2631-1 Annex C (C.2.3), with their ranges (m/s²) as printed.
/// The ranges overlap on purpose (the text says reactions depend on many factors); a value in an
/// overlap belongs to both bands and [`comfort_band`] names both.
pub const COMFORT_BANDS: [(f64, f64, &str); 6] = [
    (0.0, 0.315, "not uncomfortable"),
    (0.315, 0.63, "a little uncomfortable"),
    (0.5, 1.0, "fairly uncomfortable"),
    (0.8, 1.6, "uncomfortable"),
    (1.25, 2.5, "very uncomfortable"),
    (2.0, f64::INFINITY, "extremely uncomfortable"),
];

/// Every Annex C band `av` falls in, joined with " / " (e.g. 0.9 m/s²: "fairly uncomfortable /
/// uncomfortable"). "Less than 0.315" and "greater than 2" are strict as printed; the closed
/// ranges between include their ends.
pub fn comfort_band(av: f64) -> String {
    let mut names = Vec::new();
    for (i, &(lo, hi, name)) in COMFORT_BANDS.iter().enumerate() {
        let inside = match i {
            0 => av < hi,
            5 => av > lo,
            _ => av >= lo && av <= hi,
        };
        if inside {
            names.push(name);
        }
    }
    names.join(" / ")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn period(aw: f64, vdv: f64, measured_s: f64, exposure_s: f64) -> Period {
        Period {
            name: "p".into(),
            aw,
            vdv,
            measured_s,
            exposure_s,
        }
    }

    /// The Directive takes the highest axis, and says which; ties go to the first.
    #[test]
    fn highest_axis_is_named() {
        let h = highest(PerAxis {
            x: 0.7,
            y: 0.9,
            z: 0.8,
        });
        assert_eq!((h.axis, h.value), (SeatAxis::Y, 0.9));
        let h = highest(PerAxis {
            x: 0.5,
            y: 0.5,
            z: 0.5,
        });
        assert_eq!(h.axis, SeatAxis::X);
    }

    /// A hand-computed day: x aw 0.5 (factored) for 4 h, y 0.3 for 4 h, z 0.6 for 4 h measured
    /// over 1 h each. A(8) per axis = aw sqrt(4/8): 0.35355, 0.21213, 0.42426; the Directive's
    /// is z, 0.42426; NHO-09 aren = sqrt(0.5² + 0.3² + 0.6²) sqrt(1/2) = 0.59161.
    /// VDV: x 8, y 4, z 6 over 1 h, exposed 4 h: each times 4^(1/4) = 1.41421; the Directive's
    /// daily VDV is x, 11.3137; VDVR = (8⁴ + 4⁴ + 6⁴)^(1/4) 4^(1/4) = 12.2599.
    #[test]
    fn directive_highest_and_nho09_resultant_by_hand() {
        let day = AxisDay {
            x: vec![period(0.5, 8.0, 3600.0, 14400.0)],
            y: vec![period(0.3, 4.0, 3600.0, 14400.0)],
            z: vec![period(0.6, 6.0, 3600.0, 14400.0)],
        };
        let a8 = daily_a8(&day);
        let h = highest(a8);
        assert_eq!(h.axis, SeatAxis::Z);
        assert!((h.value - 0.6 * 0.5f64.sqrt()).abs() < 1e-12);
        let aren = nho09_aren(&day);
        assert!((aren - (0.25f64 + 0.09 + 0.36).sqrt() * 0.5f64.sqrt()).abs() < 1e-12);
        assert!((aren - 0.591_608).abs() < 1e-6, "{aren}");
        let v = highest(daily_vdv(&day));
        assert_eq!(v.axis, SeatAxis::X);
        assert!((v.value - 8.0 * 2f64.sqrt()).abs() < 1e-12, "{}", v.value);
        let vdvr = nho09_vdvr(&day);
        let by_hand = (4096.0f64 + 256.0 + 1296.0).powf(0.25) * 2f64.sqrt();
        assert!((vdvr - by_hand).abs() < 1e-12, "{vdvr} {by_hand}");
        assert!((vdvr - 12.2599).abs() < 1e-4, "{vdvr}");
    }

    /// NHO-09's resultant over components equals the component-wise arep route:
    /// aren² = Σ_i Σ_axes (k a_ij)² T_i / 8 h, whichever order the sums take.
    /// x carries the highest A(8) (0.5 x sqrt(0.5) = 0.354, below the Directive's 0.5 action
    /// value), but the NHO-09 resultant of the same day, 0.521 m/s², is above its 0.5 action level.
    #[test]
    fn three_axis_day_is_judged_by_each_rule() {
        let day = AxisDay {
            x: vec![period(0.5, 8.0, 3600.0, 14400.0)],
            y: vec![period(0.3, 4.0, 3600.0, 14400.0)],
            z: vec![period(0.45, 6.0, 3600.0, 14400.0)],
        };
        let d = assess(&day);
        assert_eq!(d.eu_a8_axis, SeatAxis::X);
        assert!((d.eu_a8.value - 0.5 * 0.5f64.sqrt()).abs() < 1e-12);
        assert_eq!(d.eu_a8.verdict, exposure::Verdict::BelowAction);
        assert_eq!(d.eu_vdv_axis, SeatAxis::X);
        assert_eq!(d.nho09_aren.value, nho09_aren(&day));
        assert!(
            (d.nho09_aren.value - (0.25f64 + 0.09 + 0.2025).sqrt() * 0.5f64.sqrt()).abs() < 1e-12
        );
        assert_eq!(d.nho09_aren.verdict, exposure::Verdict::ActionExceeded);
        assert_eq!(d.nho09_vdvr.value, nho09_vdvr(&day));
        // The z-only verdict of the same day.
        assert_eq!(exposure::assess(&day.z).eu_a8.value, d.a8.z);
    }

    #[test]
    fn nho09_resultant_of_two_components() {
        let day = AxisDay {
            x: vec![
                period(0.4, 1.0, 600.0, 7200.0),
                period(0.2, 1.0, 600.0, 3600.0),
            ],
            y: vec![
                period(0.1, 1.0, 600.0, 7200.0),
                period(0.5, 1.0, 600.0, 3600.0),
            ],
            z: vec![
                period(0.3, 1.0, 600.0, 7200.0),
                period(0.3, 1.0, 600.0, 3600.0),
            ],
        };
        let arep1 = (0.16f64 + 0.01 + 0.09).sqrt();
        let arep2 = (0.04f64 + 0.25 + 0.09).sqrt();
        let want = ((arep1 * arep1 * 7200.0 + arep2 * arep2 * 3600.0) / 28800.0).sqrt();
        assert!((nho09_aren(&day) - want).abs() < 1e-12);
    }

    /// Clause 8.2 by hand: x 0.3, y 0.4, z 1.2 and rotations 0.5 rad/s² (roll), 1 rad/s² (pitch):
    /// sqrt(0.09 + 0.16 + 1.44 + 0.315² + 0.4²) = 1.39615; Annex C: "uncomfortable" and "very
    /// uncomfortable" (1.25-2.5 overlaps 0.8-1.6).
    #[test]
    fn point_vibration_total_value_and_its_bands() {
        let av = point_vibration_total(0.3, 0.4, 1.2, 0.5, 1.0);
        let want = (0.09f64 + 0.16 + 1.44 + 0.315 * 0.315 + 0.16).sqrt();
        assert!((av - want).abs() < 1e-12);
        assert!((av - 1.39615).abs() < 1e-5, "{av}");
        assert_eq!(comfort_band(av), "uncomfortable / very uncomfortable");
        assert_eq!(comfort_band(0.2), "not uncomfortable");
        assert_eq!(comfort_band(0.315), "a little uncomfortable");
        assert_eq!(
            comfort_band(0.55),
            "a little uncomfortable / fairly uncomfortable"
        );
        assert_eq!(comfort_band(0.7), "fairly uncomfortable");
        assert_eq!(comfort_band(2.0), "very uncomfortable");
        assert_eq!(comfort_band(3.0), "extremely uncomfortable");
    }
}
