//! The seat designer's trade-offs in `exposure` and `sweep` (library `sim::trade_offs`,
//! definitions and sources in docs/domain.md section 4c): the SEAT value against the seat's travel,
//! the suspension's working space and the dynamic tire load.

use crate::sim::trade_offs::{TradeOffs, END_STOP_GAP};
use serde::Serialize;

/// The corners in the order of every per-corner list.
pub const CORNERS: [&str; 4] = ["FR", "FL", "RR", "RL"];

/// Flags shared by `exposure` and `sweep`.
#[derive(Debug, Clone, clap::Args)]
pub struct Flags {
    /// Also measure the seat designer's trade-offs (SEAT value, seat travel, suspension working
    /// space, dynamic tire load; docs/domain.md section 4c): one more meter and the kinematics
    /// per internal step, on the main run only.
    #[arg(long)]
    pub trade_offs: bool,
    /// The seat's end-stop gap for the share of time beyond it (m, ±; 0.001 to 0.5, default
    /// 0.05: half a suspension seat's typical 100 mm stroke).
    #[arg(long, default_value_t = crate::sim::trade_offs::DEFAULT_END_STOP_GAP,
          allow_hyphen_values = true, value_parser = gap, requires = "trade_offs")]
    pub end_stop_gap: f64,
}

impl Default for Flags {
    /// Not measured, the default gap.
    fn default() -> Self {
        Self {
            trade_offs: false,
            end_stop_gap: crate::sim::trade_offs::DEFAULT_END_STOP_GAP,
        }
    }
}

/// Parses `--end-stop-gap` (m), refusing values outside [`END_STOP_GAP`] with the range.
pub fn gap(s: &str) -> Result<f64, String> {
    let v: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("--end-stop-gap {s}: not a number of metres"))?;
    if END_STOP_GAP.contains(v) {
        Ok(v)
    } else {
        Err(format!(
            "--end-stop-gap {s} m is invalid: must be {} m",
            END_STOP_GAP.describe()
        ))
    }
}

/// The trade-offs of one run (JSON key `run.trade_offs`).
#[derive(Debug, Clone, Serialize)]
pub struct Report {
    /// SEAT value 100 aw_seat / aw_floor (%, ISO 10326-1); null when the floor did not move.
    pub seat_value_pct: Option<f64>,
    /// Wk r.m.s. at the seat surface over the trade-offs' samples (m/s²).
    pub aw_seat_m_s2: f64,
    /// Wk r.m.s. on the floor at the seat mount (m/s²).
    pub aw_floor_m_s2: f64,
    /// r.m.s. of the seat's travel relative to its mount (m).
    pub seat_travel_rms_m: f64,
    /// Largest |travel| (m).
    pub seat_travel_peak_m: f64,
    /// The end-stop gap (m, ±).
    pub end_stop_gap_m: f64,
    /// Share of the time with |travel| beyond the gap (0..1).
    pub beyond_end_stop_share: f64,
    /// The corners of the lists below.
    pub corners: [&'static str; 4],
    /// r.m.s. suspension deflection per corner (m).
    pub suspension_rms_m: [f64; 4],
    /// Largest |suspension deflection| per corner (m).
    pub suspension_peak_m: [f64; 4],
    /// r.m.s. dynamic tire force over the static load per wheel (dimensionless).
    pub dynamic_tire_load_ratio: [f64; 4],
}

impl Report {
    /// The report of the library's figures.
    pub fn of(t: &TradeOffs) -> Self {
        Self {
            seat_value_pct: t.seat_pct,
            aw_seat_m_s2: t.aw_seat,
            aw_floor_m_s2: t.aw_floor,
            seat_travel_rms_m: t.travel_rms,
            seat_travel_peak_m: t.travel_peak,
            end_stop_gap_m: t.end_stop_gap,
            beyond_end_stop_share: t.beyond_gap,
            corners: CORNERS,
            suspension_rms_m: t.deflection_rms,
            suspension_peak_m: t.deflection_peak,
            dynamic_tire_load_ratio: t.tire_load_rms,
        }
    }

    /// The text report's lines.
    pub fn print(&self) {
        println!("Seat designer's trade-offs (main run; docs/domain.md section 4c):");
        match self.seat_value_pct {
            Some(s) => println!(
                "  SEAT value (ISO 10326-1) = {s:.1} %  (seat surface aw {:.3} over floor aw {:.3} m/s2 at the mount, Wk)",
                self.aw_seat_m_s2, self.aw_floor_m_s2
            ),
            None => println!("  SEAT value: none (the floor at the seat mount did not move)"),
        }
        println!(
            "  seat travel relative to its mount: r.m.s. {:.1} mm, peak {:.1} mm, beyond the end stops at +-{:.0} mm {:.2} % of the time",
            1e3 * self.seat_travel_rms_m,
            1e3 * self.seat_travel_peak_m,
            1e3 * self.end_stop_gap_m,
            100.0 * self.beyond_end_stop_share
        );
        let per = |v: &[f64; 4], scale: f64, digits: usize| {
            CORNERS
                .iter()
                .zip(v)
                .map(|(c, x)| format!("{c} {:.digits$}", scale * x))
                .collect::<Vec<_>>()
                .join("  ")
        };
        println!(
            "  suspension working space r.m.s. (mm): {}",
            per(&self.suspension_rms_m, 1e3, 1)
        );
        println!(
            "  suspension working space peak (mm):   {}",
            per(&self.suspension_peak_m, 1e3, 1)
        );
        println!(
            "  dynamic tire load r.m.s. / static load: {}",
            per(&self.dynamic_tire_load_ratio, 1.0, 3)
        );
    }
}
