//! The seat designer's trade-offs over a run (docs/domain.md section 4c): what a softer seat or
//! suspension buys in comfort against what it costs in travel and grip.
//!
//! * SEAT value: 100 aw(seat surface) / aw(floor at the seat mount), both Wk-weighted r.m.s.
//!   (ISO 10326-1:2016 clause 3, the seat effective amplitude transmissibility; ISO 2631-1
//!   Table 3 gives Wk for z at the seat). Below 100 % the seat isolates, above it amplifies.
//! * Seat travel z_s − z_m (seat minus its mount point e_s · q): r.m.s., peak and the share of
//!   the samples with |z_s − z_m| above the end-stop gap.
//! * Suspension working space, per corner: the deflection e_w · q − z_w (body point minus
//!   wheel, the model's suspension element): r.m.s. and peak.
//! * Dynamic tire load, per wheel: r.m.s. of kt (zr − zw) + ct (żr − żw) over the static load F0
//!   (the dynamic load coefficient).
//!
//! Every quantity is one sample per internal grid point; the SEAT value's two Wk meters (seat
//! surface q''_s, floor e_s · q'') start together, so they see the same samples and start-up. Displacements are measured from the
//! model's zero, the static equilibrium on a level road (gravity's sag is not in q). Opt-in:
//! [`super::Simulator::enable_trade_offs`] adds this meter to the internal step.

use super::Running;
use crate::comfort::{AxisMeter, MeterAxis};
use crate::model::matrices::{body_point, wheel_positions, Vec8};
use crate::model::params::Range;
use crate::model::{Dof, VehicleParams};
use crate::solver::Kinematics;

/// End-stop gap of the seat's travel (m, ±): from a stiff seat's few millimetres to the half
/// stroke of a long-travel suspension seat.
pub const END_STOP_GAP: Range = Range {
    min: 1e-3,
    max: 0.5,
};

/// Default end-stop gap (m): ±50 mm, half of the 100 mm stroke typical of a suspension seat
/// (a round figure, not a standard's; set the seat's own).
pub const DEFAULT_END_STOP_GAP: f64 = 0.05;

/// The running statistics of the trade-offs (see the module).
#[derive(Clone, Debug)]
pub struct TradeOffMeter {
    seat: AxisMeter,
    floor: AxisMeter,
    travel: Running,
    beyond: u64,
    gap: f64,
    deflection: [Running; 4],
    tire: [Running; 4],
    static_load: [f64; 4],
    mount: Vec8,
    corners: [Vec8; 4],
}

/// What [`TradeOffMeter`] measured (SI units; ratios as fractions except the SEAT value in %).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TradeOffs {
    /// SEAT value 100 aw_seat / aw_floor (%); `None` when the floor did not move (aw_floor = 0).
    pub seat_pct: Option<f64>,
    /// Wk-weighted r.m.s. at the seat surface (m/s²).
    pub aw_seat: f64,
    /// Wk-weighted r.m.s. on the floor at the seat mount (m/s²).
    pub aw_floor: f64,
    /// r.m.s. of the seat's travel relative to its mount (m).
    pub travel_rms: f64,
    /// Largest |travel| (m).
    pub travel_peak: f64,
    /// The end-stop gap (m, ±).
    pub end_stop_gap: f64,
    /// Share of the samples with |travel| above the gap (0..1).
    pub beyond_gap: f64,
    /// r.m.s. suspension deflection per corner FR, FL, RR, RL (m).
    pub deflection_rms: [f64; 4],
    /// Largest |deflection| per corner (m).
    pub deflection_peak: [f64; 4],
    /// r.m.s. dynamic tire force over the static load per wheel (dimensionless).
    pub tire_load_rms: [f64; 4],
    /// Samples measured.
    pub samples: u64,
}

impl TradeOffMeter {
    /// The meter for vehicle `p` at internal step `h` (one sample per grid point: `h` at most
    /// [`super::METER_MAX_PERIOD`]) with end-stop gap `gap` (m, [`END_STOP_GAP`]).
    pub fn new(p: &VehicleParams, h: f64, gap: f64, exposure_s: f64) -> Result<Self, String> {
        if !END_STOP_GAP.contains(gap) {
            return Err(format!(
                "seat end-stop gap = {gap} m is invalid: must be {} m",
                END_STOP_GAP.describe()
            ));
        }
        if h > super::METER_MAX_PERIOD * (1.0 + 1e-9) {
            return Err(format!(
                "solver.step = {h} s is too coarse for the seat's trade-offs: the floor meter \
                 samples at every grid point and needs h <= {} s (1 kHz)",
                super::METER_MAX_PERIOD
            ));
        }
        let meter =
            || AxisMeter::new(MeterAxis::SEAT_Z, 1.0 / h, exposure_s).map_err(|e| e.to_string());
        let pos = wheel_positions(p);
        Ok(Self {
            seat: meter()?,
            floor: meter()?,
            travel: Running::default(),
            beyond: 0,
            gap,
            deflection: [Running::default(); 4],
            tire: [Running::default(); 4],
            static_load: crate::model::static_tire_loads(p),
            mount: super::coupling::mount_row(p),
            corners: std::array::from_fn(|w| {
                let mut e = body_point(pos[w].0, pos[w].1);
                e[Dof::WheelFr as usize + w] -= 1.0;
                e
            }),
        })
    }

    /// Records one grid point: the kinematics `k` and the dynamic tire forces `f_dyn` (N).
    pub fn push(&mut self, k: &Kinematics, f_dyn: [f64; 4]) {
        self.seat.push(k.qdd[Dof::Seat as usize]);
        self.floor.push(self.mount.dot(&k.qdd));
        let travel = k.q[Dof::Seat as usize] - self.mount.dot(&k.q);
        self.travel.push(travel);
        self.beyond += u64::from(travel.abs() > self.gap);
        for (w, f) in f_dyn.into_iter().enumerate() {
            self.deflection[w].push(self.corners[w].dot(&k.q));
            self.tire[w].push(f);
        }
    }

    /// Restarts the measurement (filter and statistics cleared).
    pub fn reset(&mut self) {
        self.seat.reset();
        self.floor.reset();
        self.travel = Running::default();
        self.beyond = 0;
        self.deflection = [Running::default(); 4];
        self.tire = [Running::default(); 4];
    }

    /// Whether every accumulator is finite.
    pub fn is_finite(&self) -> bool {
        self.seat.is_finite()
            && self.floor.is_finite()
            && std::iter::once(&self.travel)
                .chain(&self.deflection)
                .chain(&self.tire)
                .all(|r| r.rms().is_none_or(f64::is_finite))
    }

    /// The trade-offs so far; `None` before the first sample.
    pub fn result(&self) -> Option<TradeOffs> {
        let n = self.travel.count();
        let rms = |r: &Running| r.rms().unwrap_or(0.0);
        let aw_seat = self.seat.meter().aw();
        let aw_floor = self.floor.meter().aw();
        (n > 0).then(|| TradeOffs {
            seat_pct: (aw_floor > 0.0).then(|| 100.0 * aw_seat / aw_floor),
            aw_seat,
            aw_floor,
            travel_rms: rms(&self.travel),
            travel_peak: self.travel.peak(),
            end_stop_gap: self.gap,
            beyond_gap: self.beyond as f64 / n as f64,
            deflection_rms: self.deflection.each_ref().map(rms),
            deflection_peak: self.deflection.each_ref().map(Running::peak),
            tire_load_rms: std::array::from_fn(|w| rms(&self.tire[w]) / self.static_load[w]),
            samples: n,
        })
    }
}
