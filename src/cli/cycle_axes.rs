//! The three-axis day of a duty cycle (`exposure --cycle`), beside its z-only day: each period's
//! x and y (Wd, 1.4) from pitch and roll and z (Wk, 1), each axis's day from the partial
//! exposures, the Directive's highest axis and NHO-09's resultant (docs/domain.md sections 4
//! and 4a; the rules are the library's [`three_axis::assess`]).

use super::seat_axes::DayRules;
use crate::comfort::exposure::Period;
use crate::comfort::three_axis::{self, AxisDay, PerAxis};
use crate::sim::Simulator;
use serde::Serialize;

/// A drive's x and y measurements (factor 1.4 in), exposure time not yet given.
#[derive(Clone, Debug, PartialEq)]
pub struct AxisPeriods {
    /// Fore-and-aft.
    pub x: Period,
    /// Lateral.
    pub y: Period,
}

impl AxisPeriods {
    /// The x and y meters of `sim` after its drive; `None` if they did not run.
    pub fn of(sim: &Simulator) -> Option<Self> {
        let (x, y) = sim.seat_axes_meter()?.periods("", 0.0);
        Some(Self { x, y })
    }
}

/// One period on the three axes (factors applied).
#[derive(Debug, Clone, Serialize)]
pub struct PeriodAxes {
    /// The period's name.
    pub name: String,
    /// Exposure time (s).
    pub duration_s: f64,
    /// 1.4 awx, 1.4 awy, awz (m/s²).
    pub aw_m_s2: PerAxis,
    /// Each axis's VDV extrapolated to the exposure time (m/s^1.75).
    pub vdv_exposure_m_s1_75: PerAxis,
}

/// The day on the three axes (JSON key `three_axis` of `exposure --cycle`).
#[derive(Debug, Clone, Serialize)]
pub struct CycleAxes {
    /// Per period.
    pub periods: Vec<PeriodAxes>,
    /// The day's rules (their keys stand in this object).
    #[serde(flatten)]
    pub day: DayRules,
}

/// The three-axis day from the periods' z measurements `z` (the z-only day's periods, with
/// their names and exposure times) and each period's x and y; `None` if any period's x and y
/// were not measured.
pub fn day(z: &[Period], xy: &[Option<AxisPeriods>]) -> Option<CycleAxes> {
    let xy: Vec<&AxisPeriods> = xy.iter().map(Option::as_ref).collect::<Option<_>>()?;
    let with = |p: &Period, z: &Period| Period {
        name: z.name.clone(),
        exposure_s: z.exposure_s,
        ..p.clone()
    };
    let d = AxisDay {
        x: xy.iter().zip(z).map(|(a, z)| with(&a.x, z)).collect(),
        y: xy.iter().zip(z).map(|(a, z)| with(&a.y, z)).collect(),
        z: z.to_vec(),
    };
    let periods = (0..z.len())
        .map(|i| PeriodAxes {
            name: z[i].name.clone(),
            duration_s: z[i].exposure_s,
            aw_m_s2: PerAxis {
                x: d.x[i].aw,
                y: d.y[i].aw,
                z: d.z[i].aw,
            },
            vdv_exposure_m_s1_75: PerAxis {
                x: d.x[i].vdv_exposure(),
                y: d.y[i].vdv_exposure(),
                z: d.z[i].vdv_exposure(),
            },
        })
        .collect();
    Some(CycleAxes {
        periods,
        day: DayRules::of(&three_axis::assess(&d)),
    })
}

/// The text report's lines.
pub fn print(t: &CycleAxes) {
    println!(
        "Three axes at the seat surface over the day (x, y: Wd, k = 1.4; z: Wk, k = 1); the values above are the z axis only:"
    );
    for p in &t.periods {
        println!(
            "  {:<14} 1.4 awx = {:.3}  1.4 awy = {:.3}  awz = {:.3} m/s2",
            p.name, p.aw_m_s2.x, p.aw_m_s2.y, p.aw_m_s2.z
        );
    }
    let a8 = &t.day.a8_m_s2;
    println!(
        "  A(8) per axis: x {:.3}  y {:.3}  z {:.3} m/s2",
        a8.x, a8.y, a8.z
    );
    t.day.print();
    println!("  Not in the model: {}.", t.day.not_modelled);
}
