//! The three-axis verdict of `exposure` beside the paper's z-only one: x and y at the seat
//! surface from pitch and roll (Wd, 1.4), z (Wk, 1), the Directive's highest axis, NHO-09's
//! resultant and ISO 2631-1's comfort value with the rotations (docs/domain.md section 4a).

use crate::comfort::exposure::{Judged, Limits, Period, Verdict};
use crate::comfort::three_axis::{self, AxisDay, PerAxis, SeatAxis};
use crate::comfort::ComfortMetrics;
use crate::sim::Simulator;
use serde::Serialize;

/// What the seat's x and y do not hold, said beside every three-axis verdict.
pub const NOT_MODELLED: &str = "x and y come from the body's pitch and roll only: the seat is \
     rigid horizontally, there is no fore-and-aft or lateral road input (no braking, traction or \
     cornering), no seat back and no feet";

/// One horizontal axis of the run (factor 1.4 applied).
#[derive(Debug, Clone, Serialize)]
pub struct AxisRun {
    /// Weighted r.m.s. times 1.4 (m/s²).
    pub aw_m_s2: f64,
    /// MTVV times 1.4 (m/s²).
    pub mtvv_m_s2: f64,
    /// VDV over the run times 1.4 (m/s^1.75).
    pub vdv_m_s1_75: f64,
    /// Crest factor.
    pub crest_factor: f64,
}

impl AxisRun {
    fn of(m: &ComfortMetrics) -> Self {
        Self {
            aw_m_s2: m.aw,
            mtvv_m_s2: m.mtvv,
            vdv_m_s1_75: m.vdv,
            crest_factor: m.crest_factor,
        }
    }
}

/// A daily value under one rule, with its unit and, for the Directive, its axis.
#[derive(Debug, Clone, Serialize)]
pub struct Rule {
    /// The daily value.
    pub value: f64,
    /// Its unit.
    pub unit: &'static str,
    /// Against the regulation's levels.
    pub verdict: Verdict,
    /// The levels.
    pub limits: Limits,
    /// The highest axis (the Directive's rule); absent for a resultant.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub axis: Option<&'static str>,
}

impl Rule {
    /// A judged daily value with its unit and, for the Directive's rule, its axis.
    pub fn new(j: Judged, unit: &'static str, axis: Option<SeatAxis>) -> Self {
        Self {
            value: j.value,
            unit,
            verdict: j.verdict,
            limits: j.limits,
            axis: axis.map(SeatAxis::name),
        }
    }
}

/// A day's rules on the seat's three axes (the library's [`three_axis::assess`]): each axis's
/// values, the Directive's highest axis, NHO-09's resultant and what the model does not hold.
#[derive(Debug, Clone, Serialize)]
pub struct DayRules {
    /// Each axis's daily A(8), factors applied (m/s²).
    pub a8_m_s2: PerAxis,
    /// Each axis's daily VDV, factors applied (m/s^1.75).
    pub vdv_m_s1_75: PerAxis,
    /// Directive 2002/44/EC A(8): the highest axis.
    pub eu_a8: Rule,
    /// Directive 2002/44/EC daily VDV: the highest axis.
    pub eu_vdv: Rule,
    /// NHO-09 aren of the resultant.
    pub nho09_aren: Rule,
    /// NHO-09 VDVR of the resultant.
    pub nho09_vdvr: Rule,
    /// What the model does not hold ([`NOT_MODELLED`]).
    pub not_modelled: &'static str,
}

impl DayRules {
    /// The rules of an assessed day.
    pub fn of(d: &three_axis::ThreeAxisDaily) -> Self {
        Self {
            a8_m_s2: d.a8,
            vdv_m_s1_75: d.vdv,
            eu_a8: Rule::new(d.eu_a8, "m/s2", Some(d.eu_a8_axis)),
            eu_vdv: Rule::new(d.eu_vdv, "m/s1.75", Some(d.eu_vdv_axis)),
            nho09_aren: Rule::new(d.nho09_aren, "m/s2", None),
            nho09_vdvr: Rule::new(d.nho09_vdvr, "m/s1.75", None),
            not_modelled: NOT_MODELLED,
        }
    }

    /// The four rules' lines ([`print_rules`]).
    pub fn print(&self) {
        print_rules([
            &self.eu_a8,
            &self.eu_vdv,
            &self.nho09_aren,
            &self.nho09_vdvr,
        ]);
    }
}

/// The seat's three axes over the main run and its day (JSON key `run.three_axis`).
#[derive(Debug, Clone, Serialize)]
pub struct ThreeAxis {
    /// Seat surface height above the body's CG (m), the lever of pitch and roll.
    pub seat_h_m: f64,
    /// Fore-and-aft (Wd, 1.4).
    pub x: AxisRun,
    /// Lateral (Wd, 1.4).
    pub y: AxisRun,
    /// ISO 2631-1 vector sum sqrt((1.4 awx)² + (1.4 awy)² + awz²) of the run (m/s²).
    pub vector_sum_m_s2: f64,
    /// The day's rules (their keys stand in this object).
    #[serde(flatten)]
    pub day: DayRules,
    /// We-weighted r.m.s. roll acceleration (rad/s²).
    pub aw_roll_rad_s2: f64,
    /// We-weighted r.m.s. pitch acceleration (rad/s²).
    pub aw_pitch_rad_s2: f64,
    /// ISO 2631-1 8.2 point vibration total value at the seat surface for comfort (m/s²).
    pub point_vibration_total_m_s2: f64,
    /// Its ISO 2631-1 Annex C comfort reaction(s).
    pub comfort_band: String,
}

/// The three axes of `sim` after its run, with the day made of the z periods `z` (whose
/// measurement, names and exposures the x and y periods repeat); `None` if the seat's x and y
/// meters did not run.
pub fn of(sim: &Simulator, z: &[Period]) -> Option<ThreeAxis> {
    let meter = sim.seat_axes_meter()?;
    let m = sim.seat_axes()?;
    let (x, y): (Vec<_>, Vec<_>) = z
        .iter()
        .map(|p| meter.periods(&p.name, p.exposure_s))
        .unzip();
    let day = AxisDay {
        x,
        y,
        z: z.to_vec(),
    };
    let d = three_axis::assess(&day);
    let av = m.point_vibration_total();
    Some(ThreeAxis {
        seat_h_m: sim.config().vehicle.seat_h,
        x: AxisRun::of(&m.x),
        y: AxisRun::of(&m.y),
        vector_sum_m_s2: m.vector_sum(),
        day: DayRules::of(&d),
        aw_roll_rad_s2: m.aw_roll,
        aw_pitch_rad_s2: m.aw_pitch,
        point_vibration_total_m_s2: av,
        comfort_band: three_axis::comfort_band(av),
    })
}

/// The text report's lines.
pub fn print(t: &ThreeAxis) {
    println!(
        "Three axes at the seat surface (x, y: Wd, k = 1.4; z: Wk, k = 1; seat {:.2} m above the CG):",
        t.seat_h_m
    );
    for (name, a) in [("x", &t.x), ("y", &t.y)] {
        println!(
            "  {name}  1.4 aw = {:.3} m/s2   MTVV = {:.3} m/s2   VDV = {:.2} m/s^1.75   crest factor = {:.2}",
            a.aw_m_s2, a.mtvv_m_s2, a.vdv_m_s1_75, a.crest_factor
        );
    }
    println!(
        "  vector sum (ISO 2631-1 6.5) = {:.3} m/s2",
        t.vector_sum_m_s2
    );
    t.day.print();
    println!(
        "  comfort (ISO 2631-1 8.2, with roll and pitch, We): point vibration total value {:.3} m/s2: {}",
        t.point_vibration_total_m_s2, t.comfort_band
    );
    println!("  Not in the model: {}.", t.day.not_modelled);
}

/// The lines of the three-axis day: EU A(8) and VDV (with the highest axis named), NHO-09 aren
/// and VDVR (the resultant), in that order.
pub fn print_rules(rules: [&Rule; 4]) {
    for (name, r) in ["EU A(8)", "EU VDV", "NHO-09 aren", "NHO-09 VDVR"]
        .into_iter()
        .zip(rules)
    {
        let rule = r
            .axis
            .map_or("resultant".to_string(), |a| format!("highest axis: {a}"));
        println!(
            "  {:<12} {:>7.3}  (action {}, limit {})  {}  [{rule}]",
            name,
            r.value,
            r.limits.action,
            r.limits.limit,
            r.verdict.text()
        );
    }
}
