//! The seat's three axes in `sweep` (`three_axis = true` in the sweep file): columns after the
//! z-only ones, the same from the command line's drives and from a host's FMU metrics
//! (`--combine`, `seat.axes = 1`), and their summary. The rules are the library's
//! ([`three_axis::assess`], docs/domain.md sections 4 and 4a).

use super::cycle_axes::AxisPeriods;
use crate::comfort::exposure::Period;
use crate::comfort::three_axis::{self, AxisDay};
use crate::study::FmuAxes;

/// The columns added at the end of results.csv, in order.
pub const COLUMNS: [&str; 10] = [
    "awx_m_s2",
    "awy_m_s2",
    "awz_m_s2",
    "a8_x_m_s2",
    "a8_y_m_s2",
    "a8_z_m_s2",
    "eu_a8_axes_m_s2",
    "eu_a8_axis",
    "aren_resultant_m_s2",
    "vdvr_resultant_m_s1_75",
];

/// One drive's x and y (factor 1.4 in): aw and the VDV over the measured time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Xy {
    aw_x: f64,
    vdv_x: f64,
    aw_y: f64,
    vdv_y: f64,
}

impl Xy {
    /// From the command line's meters.
    pub fn of(p: &AxisPeriods) -> Self {
        Self {
            aw_x: p.x.aw,
            vdv_x: p.x.vdv,
            aw_y: p.y.aw,
            vdv_y: p.y.vdv,
        }
    }

    /// From the FMU's `comfort_x.*` and `comfort_y.*` outputs.
    pub fn of_fmu(a: &FmuAxes) -> Self {
        Self {
            aw_x: a.aw_x,
            vdv_x: a.vdv_x,
            aw_y: a.aw_y,
            vdv_y: a.vdv_y,
        }
    }
}

/// The three-axis columns of a day from its z periods `z` (names, exposure and measured times:
/// every axis of a drive is measured over the same samples) and each drive's x and y.
pub fn columns(z: &[Period], xy: &[Xy]) -> Result<Vec<String>, String> {
    if z.len() != xy.len() {
        return Err(format!(
            "{} drives with x and y for {} periods",
            xy.len(),
            z.len()
        ));
    }
    let period = |aw: f64, vdv: f64, z: &Period| Period {
        aw,
        vdv,
        ..z.clone()
    };
    let day = AxisDay {
        x: xy
            .iter()
            .zip(z)
            .map(|(a, z)| period(a.aw_x, a.vdv_x, z))
            .collect(),
        y: xy
            .iter()
            .zip(z)
            .map(|(a, z)| period(a.aw_y, a.vdv_y, z))
            .collect(),
        z: z.to_vec(),
    };
    let t: f64 = z.iter().map(|p| p.exposure_s).sum();
    // The day's energy-mean aw, as aw_m_s2 is for z.
    let mean =
        |ps: &[Period]| (ps.iter().map(|p| p.aw * p.aw * p.exposure_s).sum::<f64>() / t).sqrt();
    let a = three_axis::assess(&day);
    let values = [
        ("awx", mean(&day.x)),
        ("awy", mean(&day.y)),
        ("awz", mean(&day.z)),
        ("A(8) x", a.a8.x),
        ("A(8) y", a.a8.y),
        ("A(8) z", a.a8.z),
        ("EU A(8)", a.eu_a8.value),
        ("NHO-09 aren", a.nho09_aren.value),
        ("NHO-09 VDVR", a.nho09_vdvr.value),
    ];
    crate::finite::check(values, t).map_err(|e| e.to_string())?;
    let csv = super::output::csv_number;
    let mut v: Vec<String> = values[..7].iter().map(|&(_, x)| csv(x)).collect();
    v.push(a.eu_a8_axis.name().to_string());
    v.extend(values[7..].iter().map(|&(_, x)| csv(x)));
    Ok(v)
}

/// The x and y of a command-line run's drives; an error if any was not measured.
pub fn cli_xy(drives: &[Option<AxisPeriods>]) -> Result<Vec<Xy>, String> {
    drives
        .iter()
        .map(|d| {
            d.as_ref().map(Xy::of).ok_or_else(|| {
                "three_axis = true: the seat's x and y meters need step <= 0.001 s".to_string()
            })
        })
        .collect()
}

/// The summary columns added when results.csv has the three axes: the Directive's three-axis
/// A(8) and NHO-09's resultant aren over a condition's seeds (mean, share above the limit) and
/// the axis most often highest.
pub const SUMMARY: &str = ",eu_a8_axes_mean_m_s2,eu_a8_axes_above_limit,eu_a8_axis_most,aren_resultant_mean_m_s2,aren_resultant_above_limit";

/// The axis named most often in `axes` (x before y before z on a tie).
pub fn most(axes: &[&str]) -> &'static str {
    let count = |a: &&str| axes.iter().filter(|b| *b == a).count();
    let mut best = "x";
    for a in ["y", "z"] {
        if count(&a) > count(&best) {
            best = a;
        }
    }
    best
}
