//! One drive's seat metrics and the working day made of drives.
//!
//! Daily values from partial exposures (Directive 2002/44/EC Annex A; ISO 2631-1 6.3.2; NHO-09):
//! A(8) = aren = sqrt(Σ aw_i² T_i / 8 h), daily VDV = VDVR = (Σ VDV_i,exp⁴)^(1/4) with
//! VDV_i,exp = VDV_i,meas (T_i / T_i,meas)^(1/4) ([`exposure::assess`]). A day's own aw is the
//! energy mean sqrt(Σ aw_i² T_i / Σ T_i), its VDV the fourth-power sum of the measured VDVs
//! (ISO 2631-1 6.3.2), its MTVV and crest factor the largest of the drives'.

use crate::comfort::exposure::{self, DailyExposure, Period, Share};
use crate::sim::Simulator;
use serde::{Deserialize, Serialize};

/// What one drive measured at the seat (vertical axis, kz = 1).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct DriveMetrics {
    /// Weighted r.m.s. aw (m/s²).
    pub aw: f64,
    /// MTVV (m/s²).
    pub mtvv: f64,
    /// VDV over the measured time (m/s^1.75).
    pub vdv: f64,
    /// Crest factor.
    pub crest_factor: f64,
    /// Measured time (s).
    pub measured_s: f64,
    /// Tire lift-off events summed over the wheels.
    pub lift_off_events: u64,
}

impl DriveMetrics {
    /// The metrics of `sim`'s seat meter and lift-off record so far; `None` without a built-in
    /// seat.
    pub fn of(sim: &Simulator) -> Option<Self> {
        let m = sim.comfort()?.meter();
        Some(DriveMetrics {
            aw: m.aw(),
            mtvv: m.mtvv(),
            vdv: m.vdv(),
            crest_factor: m.crest_factor(),
            measured_s: m.duration(),
            lift_off_events: sim.lift_off().events,
        })
    }

    /// The metrics a FullCar FMU reports at the end of a drive (its `comfort.aw`, `comfort.mtvv`,
    /// `comfort.vdv`, `comfort.crest_factor`, `tire.lift_off_count`) of `measure_s` s at internal
    /// step `step`: the measured time is the meter's, round(measure_s / step) steps of
    /// [`crate::sim::meter_substeps`] samples of [`crate::sim::meter_period`] each.
    pub fn from_fmu(fmu: &FmuDrive, step: f64, measure_s: f64) -> Self {
        let samples =
            (measure_s / step).round() as u64 * u64::from(crate::sim::meter_substeps(step));
        DriveMetrics {
            aw: fmu.aw,
            mtvv: fmu.mtvv,
            vdv: fmu.vdv,
            crest_factor: fmu.crest_factor,
            measured_s: samples as f64 * crate::sim::meter_period(step),
            lift_off_events: fmu.lift_off_count,
        }
    }

    /// This drive as the period `name` of the day, standing for `exposure_s` s of exposure.
    pub fn period(&self, name: &str, exposure_s: f64) -> Period {
        Period {
            name: name.to_string(),
            aw: exposure::K_Z * self.aw,
            vdv: exposure::K_Z * self.vdv,
            measured_s: self.measured_s,
            exposure_s,
        }
    }
}

/// One drive's metrics as FullCar's FMU outputs give them (what a host running the FMU, e.g. the
/// Dask runner, reads at the end of the drive). In JSON the numbers are text (`"0.35"`, the
/// shortest round-trip digits, Python's `repr`), parsed exactly, so that no digit is lost on the
/// way and the row is the one `fullcar sweep` writes.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FmuDrive {
    /// `comfort.aw` (m/s²).
    #[serde(with = "exact")]
    pub aw: f64,
    /// `comfort.mtvv` (m/s²).
    #[serde(with = "exact")]
    pub mtvv: f64,
    /// `comfort.vdv` (m/s^1.75).
    #[serde(with = "exact")]
    pub vdv: f64,
    /// `comfort.crest_factor`.
    #[serde(with = "exact")]
    pub crest_factor: f64,
    /// `tire.lift_off_count`.
    pub lift_off_count: u64,
    /// The seat's x and y (`seat.axes = 1`), for a sweep with `three_axis = true`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub axes: Option<FmuAxes>,
}

/// The seat's x and y as FullCar's FMU outputs give them (factor 1.4 in), numbers as text.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FmuAxes {
    /// `comfort_x.aw` (m/s²).
    #[serde(with = "exact")]
    pub aw_x: f64,
    /// `comfort_x.vdv` (m/s^1.75).
    #[serde(with = "exact")]
    pub vdv_x: f64,
    /// `comfort_y.aw` (m/s²).
    #[serde(with = "exact")]
    pub aw_y: f64,
    /// `comfort_y.vdv` (m/s^1.75).
    #[serde(with = "exact")]
    pub vdv_y: f64,
}

/// A day's metrics: its own aw, MTVV, VDV and crest factor, the daily values and the lift-off
/// events of all its drives.
#[derive(Clone, Debug, PartialEq)]
pub struct DayMetrics {
    /// Energy-mean aw over the exposure (m/s²).
    pub aw: f64,
    /// Largest MTVV (m/s²).
    pub mtvv: f64,
    /// (Σ VDV_i⁴)^(1/4) of the measured drives (m/s^1.75).
    pub vdv: f64,
    /// Largest crest factor.
    pub crest_factor: f64,
    /// The day under both regulations.
    pub daily: DailyExposure,
    /// Tire lift-off events.
    pub lift_off: u64,
}

/// A day of one drive standing for `exposure_s` s.
pub fn single(d: &DriveMetrics, exposure_s: f64) -> DayMetrics {
    DayMetrics {
        aw: d.aw,
        mtvv: d.mtvv,
        vdv: d.vdv,
        crest_factor: d.crest_factor,
        daily: exposure::assess(&[d.period("run", exposure_s)]),
        lift_off: d.lift_off_events,
    }
}

/// The day of a duty cycle: `periods` are (name, drive, exposure time in s), in order.
pub fn cycle(periods: &[(String, DriveMetrics, f64)]) -> (DayMetrics, Vec<Share>) {
    let list: Vec<Period> = periods.iter().map(|(n, d, t)| d.period(n, *t)).collect();
    let daily = exposure::assess(&list);
    let shares = exposure::shares(&list);
    let t: f64 = periods.iter().map(|p| p.2).sum();
    let energy: f64 = daily
        .periods
        .iter()
        .map(|p| p.aw * p.aw * p.exposure_s)
        .sum();
    let max = |f: fn(&DriveMetrics) -> f64| periods.iter().map(|p| f(&p.1)).fold(0.0, f64::max);
    let day = DayMetrics {
        aw: (energy / t).sqrt(),
        mtvv: max(|d| d.mtvv),
        vdv: periods
            .iter()
            .map(|p| p.1.vdv.powi(4))
            .sum::<f64>()
            .powf(0.25),
        crest_factor: max(|d| d.crest_factor),
        daily,
        lift_off: periods.iter().map(|p| p.1.lift_off_events).sum(),
    };
    (day, shares)
}

/// A number as its text: written with Rust's shortest round-trip digits, read with the correctly
/// rounded `str::parse` (JSON number parsers need not round correctly).
mod exact {
    use serde::{Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(x: &f64, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&x.to_string())
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
        let text = String::deserialize(d)?;
        text.trim()
            .parse()
            .map_err(|_| serde::de::Error::custom(format!("'{text}' is not a number")))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn drive(aw: f64, vdv: f64, measured_s: f64) -> DriveMetrics {
        DriveMetrics {
            aw,
            mtvv: 1.2 * aw,
            vdv,
            crest_factor: 3.0,
            measured_s,
            lift_off_events: 1,
        }
    }

    /// A cycle of one period is the single drive's day; two equal halves give the same daily
    /// values as one period of their total (energy and dose both scale linearly in time).
    #[test]
    fn a_cycle_of_one_period_is_the_single_day() {
        let d = drive(0.5, 4.0, 600.0);
        let (one, shares) = cycle(&[("a".into(), d, 7200.0)]);
        let s = single(&d, 7200.0);
        assert_eq!(one.daily.eu_a8.value, s.daily.eu_a8.value);
        assert_eq!(one.daily.nho09_vdvr.value, s.daily.nho09_vdvr.value);
        assert_eq!(one.aw, d.aw);
        assert_eq!(shares.len(), 1);
        let (two, _) = cycle(&[("a".into(), d, 3600.0), ("b".into(), d, 3600.0)]);
        let rel = |a: f64, b: f64| (a / b - 1.0).abs();
        assert!(rel(two.daily.eu_a8.value, s.daily.eu_a8.value) < 1e-12);
        assert!(rel(two.daily.nho09_vdvr.value, s.daily.nho09_vdvr.value) < 1e-12);
        assert_eq!(two.lift_off, 2);
        assert!(rel(two.vdv, 4.0 * 2f64.powf(0.25)) < 1e-12);
    }

    /// FMU metrics travel as text and come back bit for bit.
    #[test]
    fn fmu_metrics_round_trip_exactly() {
        let f = FmuDrive {
            aw: 3.9732322446811437,
            mtvv: 0.1 + 0.2,
            vdv: 2.3841875195574866,
            crest_factor: 1e-300,
            lift_off_count: 3,
            axes: None,
        };
        let text = serde_json::to_string(&f).unwrap();
        assert!(text.contains(r#""aw":"3.9732322446811437""#), "{text}");
        assert_eq!(serde_json::from_str::<FmuDrive>(&text).unwrap(), f);
        let g = FmuDrive {
            axes: Some(FmuAxes {
                aw_x: 0.1 + 0.2,
                vdv_x: 1e-300,
                aw_y: 2.3841875195574866,
                vdv_y: 7.0,
            }),
            ..f
        };
        let text = serde_json::to_string(&g).unwrap();
        assert_eq!(serde_json::from_str::<FmuDrive>(&text).unwrap(), g);
        assert!(serde_json::from_str::<FmuDrive>(
            r#"{"aw": 1.0, "mtvv": "1", "vdv": "1", "crest_factor": "1", "lift_off_count": 0}"#
        )
        .is_err());
    }
}
