//! The seat surface's fore-and-aft (x) and lateral (y) accelerations from the body's pitch and
//! roll, as an accelerometer fixed to the seat measures them in its own (basicentric) axes
//! (ISO 2631-1 clause 5; derivation and signs in docs/domain.md section 4a).
//!
//! The seat is rigid horizontally and sits at (ls, bs, hs) from the body's CG (ISO 8855 axes);
//! pitch θ (about +y, nose down) and roll φ (about +x, left side up) are small. Then, with
//! g = 9.80665 m/s²:
//!
//! * kinematic part: the displacement of the point is ω × r = (hs θ, −hs φ, bs φ − ls θ), so its
//!   horizontal accelerations are hs θ̈ and −hs φ̈;
//! * gravity part: the accelerometer reads the specific force a − g_vec; tilted by θ its x axis
//!   points down by θ and sees −g θ, tilted by φ its y axis points up by φ and sees +g φ.
//!
//! ax = hs θ̈ − g θ,  ay = −hs φ̈ + g φ: linear in q and q'', two terms each. The model has no
//! fore-and-aft or lateral road input (no braking, traction or cornering), no seat back and no
//! feet: these are the seat pan's x and y from pitch and roll only.

use crate::comfort::exposure::Period;
use crate::comfort::three_axis::{self, Highest, PerAxis};
use crate::comfort::{AxisMeter, ComfortMetrics, MeterAxis, Weighting};
use crate::model::statics::GRAVITY;
use crate::model::{Dof, Vec8, VehicleParams};
use crate::snapshot::{take, Snapshot, SnapshotError};

/// Seat-surface accelerations (ax, ay) in the seat's axes (m/s²) from q and q'' (see the module).
#[inline]
pub fn seat_horizontal(p: &VehicleParams, q: &Vec8, qdd: &Vec8) -> (f64, f64) {
    horizontal(p.seat_h, angles_of(q, qdd))
}

/// Pitch θ, roll φ, θ'' and φ'' from q and q''.
#[inline]
fn angles_of(q: &Vec8, qdd: &Vec8) -> [f64; 4] {
    [
        q[Dof::Pitch as usize],
        q[Dof::Roll as usize],
        qdd[Dof::Pitch as usize],
        qdd[Dof::Roll as usize],
    ]
}

/// (ax, ay) for a seat `hs` above the CG from pitch θ, roll φ, θ'' and φ'' (see the module).
#[inline]
pub(crate) fn horizontal(hs: f64, [theta, phi, theta_dd, phi_dd]: [f64; 4]) -> (f64, f64) {
    (
        hs * theta_dd - GRAVITY * theta,
        -hs * phi_dd + GRAVITY * phi,
    )
}

/// Sections of the Wd and We weightings (Hh, Hl, Ht; no Hs): the four meters skip the
/// pass-through fourth.
const AXIS_SECTIONS: usize = 3;

/// The rotational axes at the seat surface for comfort: We, factor 1 here (the clause 8.2
/// factors, 0.63 and 0.4 m/rad, are applied in [`three_axis::point_vibration_total`]).
pub(crate) const ROTATION: MeterAxis = MeterAxis {
    weighting: Some(Weighting::We),
    factor: 1.0,
};

/// The meters of the seat's other axes besides z: x and y for health (Wd, 1.4), roll and pitch
/// for comfort (We), fed at every grid point from q and q'' (opt-in: four more meters per step).
///
/// The gravity terms carry the static tilt of the start (the road need not be level at x = 0);
/// the meters take the accelerations relative to it. Every weighting has Hh's zero DC gain, so
/// this is exactly the output of filters that stood at that tilt forever, without a start-up
/// step of −g θ0 through Wd.
#[derive(Clone, Debug)]
pub struct SeatAxesMeter {
    x: AxisMeter,
    y: AxisMeter,
    roll: AxisMeter,
    pitch: AxisMeter,
    /// Height of the seat surface above the CG (m), the lever of pitch and roll.
    seat_h: f64,
    /// (ax, ay) at the start, subtracted from every sample.
    offset: (f64, f64),
}

/// What the seat's three axes give: the per-axis metrics (x, y with kx = ky = 1.4, z with kz = 1)
/// and the rules of the two regulations and of ISO 2631-1 clause 8 over them.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SeatAxesMetrics {
    /// Fore-and-aft (Wd, 1.4).
    pub x: ComfortMetrics,
    /// Lateral (Wd, 1.4).
    pub y: ComfortMetrics,
    /// Vertical (Wk, 1): the z-only meter's metrics.
    pub z: ComfortMetrics,
    /// We-weighted r.m.s. roll acceleration (rad/s²).
    pub aw_roll: f64,
    /// We-weighted r.m.s. pitch acceleration (rad/s²).
    pub aw_pitch: f64,
    /// Whether these come from the meters (false: all 0, the axes are not measured).
    pub measured: bool,
}

impl SeatAxesMetrics {
    /// ISO 2631-1 vector sum sqrt((1.4 awx)² + (1.4 awy)² + awz²) (6.5, 7.2.3).
    pub fn vector_sum(&self) -> f64 {
        three_axis::vector_sum(self.per_axis(|m| m.aw))
    }

    /// The Directive's A(8): the highest axis (Annex part B point 1).
    pub fn directive_a8(&self) -> Highest {
        three_axis::highest(self.per_axis(|m| m.a8))
    }

    /// The Directive's daily VDV: the highest axis's VDV extrapolated to the exposure.
    pub fn directive_vdv(&self) -> Highest {
        three_axis::highest(self.per_axis(|m| m.vdvr))
    }

    /// NHO-09 aren of the resultant (one component: the vector sum of the axes' aren).
    pub fn nho09_aren(&self) -> f64 {
        three_axis::vector_sum(self.per_axis(|m| m.aren))
    }

    /// NHO-09 VDVR, the fourth-power resultant of the axes' extrapolated doses.
    pub fn nho09_vdvr(&self) -> f64 {
        three_axis::fourth_power_sum(self.per_axis(|m| m.vdvr))
    }

    /// ISO 2631-1 clause 8.2 point vibration total value at the seat surface (comfort factors:
    /// 1 for x, y, z, so the health factor 1.4 is divided out of x and y).
    pub fn point_vibration_total(&self) -> f64 {
        three_axis::point_vibration_total(
            self.x.aw / crate::comfort::exposure::K_X,
            self.y.aw / crate::comfort::exposure::K_Y,
            self.z.aw,
            self.aw_roll,
            self.aw_pitch,
        )
    }

    fn per_axis(&self, f: impl Fn(&ComfortMetrics) -> f64) -> PerAxis {
        PerAxis {
            x: f(&self.x),
            y: f(&self.y),
            z: f(&self.z),
        }
    }
}

impl SeatAxesMeter {
    /// Whether every axis's metrics are finite ([`AxisMeter::is_finite`]).
    pub(super) fn is_finite(&self) -> bool {
        [&self.x, &self.y, &self.roll, &self.pitch]
            .iter()
            .all(|m| m.is_finite())
    }

    /// The meters for vehicle `p` at internal step `h` (one sample per grid point, so `h` must be
    /// at most [`super::METER_MAX_PERIOD`], where Wd is within 2 % of ISO 2631-1) and a daily
    /// exposure of `exposure_s` s; `q0` the start's displacements (static tilt).
    pub fn new(p: &VehicleParams, h: f64, exposure_s: f64, q0: &Vec8) -> Result<Self, String> {
        if h > super::METER_MAX_PERIOD * (1.0 + 1e-9) {
            return Err(format!(
                "solver.step = {h} s is too coarse for the seat's x and y meters: they sample \
                 at every grid point and need h <= {} s (1 kHz)",
                super::METER_MAX_PERIOD
            ));
        }
        let rate = 1.0 / h;
        let meter = |axis| AxisMeter::new(axis, rate, exposure_s).map_err(|e| e.to_string());
        Ok(Self {
            x: meter(MeterAxis::SEAT_X)?,
            y: meter(MeterAxis::SEAT_Y)?,
            roll: meter(ROTATION)?,
            pitch: meter(ROTATION)?,
            seat_h: p.seat_h,
            offset: seat_horizontal(p, q0, &Vec8::zeros()),
        })
    }

    /// Records the grid point from what the meters read: pitch θ, roll φ, θ'' and φ''.
    #[inline]
    pub fn push_angles(&mut self, angles: [f64; 4]) {
        let (ax, ay) = horizontal(self.seat_h, angles);
        self.x.push_through::<AXIS_SECTIONS>(ax - self.offset.0);
        self.y.push_through::<AXIS_SECTIONS>(ay - self.offset.1);
        self.roll.push_through::<AXIS_SECTIONS>(angles[3]);
        self.pitch.push_through::<AXIS_SECTIONS>(angles[2]);
    }

    /// The x, y, roll and pitch meters (Model Exchange's order, `sim::continuous::AXES`).
    pub(crate) fn meters(&self) -> [&AxisMeter; 4] {
        [&self.x, &self.y, &self.roll, &self.pitch]
    }

    /// Restarts the measurement at a new start with displacements `q0`.
    pub fn reset(&mut self, q0: &Vec8) {
        for m in [&mut self.x, &mut self.y, &mut self.roll, &mut self.pitch] {
            m.reset();
        }
        self.offset = horizontal(self.seat_h, angles_of(q0, &Vec8::zeros()));
    }

    /// The x and y measurements so far as exposure periods of `exposure_s` seconds (factors in).
    pub fn periods(&self, name: &str, exposure_s: f64) -> (Period, Period) {
        (
            self.x.period(name, exposure_s),
            self.y.period(name, exposure_s),
        )
    }

    /// The metrics with the z axis `z` (the simulator's seat meter).
    pub fn metrics(&self, z: ComfortMetrics) -> SeatAxesMetrics {
        SeatAxesMetrics {
            x: self.x.metrics(),
            y: self.y.metrics(),
            z,
            aw_roll: self.roll.meter().aw(),
            aw_pitch: self.pitch.meter().aw(),
            measured: true,
        }
    }
}

/// Snapshot: the start offsets, then the four meters with their last weighted values.
impl Snapshot for SeatAxesMeter {
    fn save(&self, out: &mut Vec<f64>) {
        out.extend_from_slice(&[self.offset.0, self.offset.1]);
        for m in [&self.x, &self.y, &self.roll, &self.pitch] {
            m.save_weighted(out);
            m.save(out);
        }
    }

    fn load(&mut self, input: &mut &[f64]) -> Result<(), SnapshotError> {
        let mut copy = self.clone();
        let o = take(input, 2, "seat axes")?;
        if !(o[0].is_finite() && o[1].is_finite()) {
            return Err(SnapshotError(format!(
                "seat axes: start offsets {o:?} are not finite"
            )));
        }
        copy.offset = (o[0], o[1]);
        for m in [&mut copy.x, &mut copy.y, &mut copy.roll, &mut copy.pitch] {
            m.load_weighted(input)?;
            m.load(input)?;
        }
        *self = copy;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The four meters run their filters through AXIS_SECTIONS sections only: Wd and We must
    /// have no more, or a section would be skipped.
    #[test]
    fn axis_weightings_fit_the_sections_the_meters_run() {
        let m =
            SeatAxesMeter::new(&VehicleParams::default(), 1e-3, 3600.0, &Vec8::zeros()).unwrap();
        for axis in [&m.x, &m.y, &m.roll, &m.pitch] {
            let f = axis.filter().expect("weighted");
            assert!(f.sections() <= AXIS_SECTIONS, "{:?}", f.weighting());
        }
    }

    /// Statics: a body pitched nose down by 0.01 rad at rest tilts the seat's x axis downward,
    /// so the accelerometer's x reads −g sin θ ≈ −0.0981 m/s²; rolled left side up by 0.01 rad
    /// its y axis points up and reads +g φ. A pure pitch acceleration moves a point hs above the
    /// CG forward (ω × r, x component hs θ̈).
    #[test]
    fn signs_of_tilt_and_lever() {
        let p = VehicleParams {
            seat_h: 1.2,
            ..VehicleParams::default()
        };
        let mut q = Vec8::zeros();
        let mut qdd = Vec8::zeros();
        q[Dof::Pitch as usize] = 0.01;
        let (ax, ay) = seat_horizontal(&p, &q, &qdd);
        assert!((ax + 0.01 * GRAVITY).abs() < 1e-15 && ay == 0.0);
        q[Dof::Pitch as usize] = 0.0;
        q[Dof::Roll as usize] = 0.01;
        let (ax, ay) = seat_horizontal(&p, &q, &qdd);
        assert!(ax == 0.0 && (ay - 0.01 * GRAVITY).abs() < 1e-15);
        q[Dof::Roll as usize] = 0.0;
        qdd[Dof::Pitch as usize] = 2.0;
        qdd[Dof::Roll as usize] = 3.0;
        let (ax, ay) = seat_horizontal(&p, &q, &qdd);
        assert!((ax - 2.4).abs() < 1e-15 && (ay + 3.6).abs() < 1e-15);
    }
}
