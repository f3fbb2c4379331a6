//! Daily exposure to whole-body vibration: EU Directive 2002/44/EC and the Brazilian NHO-09.
//!
//! Both normalise to an 8 h working day. The r.m.s. route scales energy linearly with time
//! (A(8) = aw sqrt(T / 8 h), NHO-09 aren = sqrt(sum arep_i^2 T_i / 8 h)); the dose route is a fourth
//! power, so a VDV measured over T_meas extrapolates as VDV_exp = VDV_meas (T_exp / T_meas)^(1/4)
//! and periods combine as VDVR = (sum VDV_i^4)^(1/4) (ISO 2631-1 6.3.2; NHO-09).

use super::VibrationMeter;
use serde::Serialize;

/// Eight hours in seconds, the reference day of A(8) and aren.
pub const EIGHT_HOURS_S: f64 = 8.0 * 3600.0;
/// Seated health factor for x and y (ISO 2631-1 7.2.3, NHO-09 arep).
pub const K_X: f64 = 1.4;
/// Seated health factor for y.
pub const K_Y: f64 = 1.4;
/// Seated health factor for z (the seat vertical of this model).
pub const K_Z: f64 = 1.0;

/// One exposure period of the working day.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Period {
    /// Label (e.g. "period 1").
    pub name: String,
    /// Representative weighted r.m.s. acceleration arep, axis factor applied (m/s2).
    pub aw: f64,
    /// VDV measured over `measured_s`, axis factor applied (m/s^1.75).
    pub vdv: f64,
    /// Duration of the measurement that gave `aw` and `vdv` (s).
    pub measured_s: f64,
    /// Time the worker is exposed to this vibration during the day (s).
    pub exposure_s: f64,
}

impl Period {
    /// A period from an online measurement (already weighted; pass the axis factor as `k`, e.g.
    /// [`K_Z`]) that represents `exposure_s` seconds of the day.
    pub fn from_meter(name: &str, meter: &VibrationMeter, k: f64, exposure_s: f64) -> Self {
        Period {
            name: name.to_string(),
            aw: k * meter.aw(),
            vdv: k * meter.vdv(),
            measured_s: meter.duration(),
            exposure_s,
        }
    }

    /// The VDV extrapolated to the exposure time: VDV_meas (T_exp / T_meas)^(1/4); 0 when nothing
    /// was measured yet.
    pub fn vdv_exposure(&self) -> f64 {
        if self.measured_s > 0.0 {
            self.vdv * (self.exposure_s / self.measured_s).powf(0.25)
        } else {
            0.0
        }
    }
}

/// The paper's working day (Mondin et al. 2024, section 3.3): four exposure periods of about one
/// hour each, all with the same measured vibration.
pub fn paper_periods(aw: f64, vdv: f64, measured_s: f64) -> Vec<Period> {
    (1..=4)
        .map(|i| Period {
            name: format!("period {i}"),
            aw,
            vdv,
            measured_s,
            exposure_s: 3600.0,
        })
        .collect()
}

/// EU daily exposure A(8) = aw sqrt(T / 8 h) (m/s2).
pub fn a8(aw: f64, exposure_s: f64) -> f64 {
    aw * (exposure_s / EIGHT_HOURS_S).sqrt()
}

/// NHO-09 normalised resultant exposure aren = sqrt(sum arep_i^2 T_i / 8 h) (m/s2); with one axis
/// it is also the EU A(8) of a day made of several periods.
pub fn aren(periods: &[Period]) -> f64 {
    let energy: f64 = periods.iter().map(|p| p.aw * p.aw * p.exposure_s).sum();
    (energy / EIGHT_HOURS_S).sqrt()
}

/// Daily dose VDVR = (sum_i VDV_exp,i^4)^(1/4) (m/s^1.75), each period extrapolated to its exposure.
pub fn vdvr(periods: &[Period]) -> f64 {
    periods
        .iter()
        .map(|p| p.vdv_exposure().powi(4))
        .sum::<f64>()
        .powf(0.25)
}

/// Where a daily value falls against an action level and a limit.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum Verdict {
    /// At or below the action level.
    BelowAction,
    /// Above the action level, at or below the limit.
    ActionExceeded,
    /// Above the limit.
    LimitExceeded,
}

/// An action level and a limit in the unit of the value judged.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Limits {
    /// Exposure action value.
    pub action: f64,
    /// Exposure limit value.
    pub limit: f64,
}

/// EU 2002/44/EC art. 3 on A(8) (m/s2).
pub const EU_A8: Limits = Limits {
    action: 0.5,
    limit: 1.15,
};
/// EU 2002/44/EC art. 3 on the daily VDV (m/s^1.75).
pub const EU_VDV: Limits = Limits {
    action: 9.1,
    limit: 21.0,
};
/// NHO-09 on aren (m/s2). NHO-09 also names an intermediate band from 0.9 m/s2 (not modelled).
pub const NHO09_AREN: Limits = Limits {
    action: 0.5,
    limit: 1.1,
};
/// NHO-09 on VDVR (m/s^1.75).
pub const NHO09_VDVR: Limits = Limits {
    action: 9.1,
    limit: 21.0,
};

impl Limits {
    /// Judges `value`: levels are "exceeded" only when strictly passed.
    pub fn verdict(&self, value: f64) -> Verdict {
        if value > self.limit {
            Verdict::LimitExceeded
        } else if value > self.action {
            Verdict::ActionExceeded
        } else {
            Verdict::BelowAction
        }
    }
}

/// A value with its verdict.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Judged {
    /// The daily value.
    pub value: f64,
    /// Its verdict against the limits.
    pub verdict: Verdict,
    /// The limits used.
    pub limits: Limits,
}

impl Judged {
    fn new(value: f64, limits: Limits) -> Self {
        Judged {
            value,
            verdict: limits.verdict(value),
            limits,
        }
    }
}

/// The whole daily assessment of a list of periods under both regulations.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DailyExposure {
    /// The periods assessed.
    pub periods: Vec<Period>,
    /// Total exposure time (s).
    pub exposure_s: f64,
    /// EU A(8) (m/s2), equal to aren for one axis.
    pub eu_a8: Judged,
    /// EU daily VDV (m/s^1.75).
    pub eu_vdv: Judged,
    /// NHO-09 aren (m/s2).
    pub nho09_aren: Judged,
    /// NHO-09 VDVR (m/s^1.75).
    pub nho09_vdvr: Judged,
}

/// Assesses a working day made of `periods`.
pub fn assess(periods: &[Period]) -> DailyExposure {
    let a = aren(periods);
    let v = vdvr(periods);
    DailyExposure {
        periods: periods.to_vec(),
        exposure_s: periods.iter().map(|p| p.exposure_s).sum(),
        eu_a8: Judged::new(a, EU_A8),
        eu_vdv: Judged::new(v, EU_VDV),
        nho09_aren: Judged::new(a, NHO09_AREN),
        nho09_vdvr: Judged::new(v, NHO09_VDVR),
    }
}
