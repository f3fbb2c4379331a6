//! TEMPORARY stand-in (fmi branch only) for the lead's simulator: a 1-DOF seat on the front-right
//! road input, just enough to exercise the FMI layer. Replaced by main's `sim` on merge.

use crate::model::VehicleParams;
use crate::road::RoadSpec;
use crate::snapshot::{take, Snapshot, SnapshotError};
use crate::solver::SolverKind;

/// Road source.
#[derive(Clone, Debug)]
pub enum RoadSource {
    /// Inputs.
    External,
    /// Built in.
    Builtin(RoadSpec),
}

/// Config.
#[derive(Clone, Debug)]
pub struct SimConfig {
    /// Vehicle.
    pub vehicle: VehicleParams,
    /// Solver.
    pub solver: SolverKind,
    /// Step.
    pub step: f64,
    /// Road.
    pub road: RoadSource,
    /// Exposure.
    pub exposure_duration: f64,
}

impl Default for SimConfig {
    fn default() -> Self {
        Self {
            vehicle: VehicleParams::default(),
            solver: SolverKind::Newmark {
                beta: 0.25,
                gamma: 0.5,
            },
            step: 1e-3,
            road: RoadSource::Builtin(RoadSpec::iso8608(
                crate::road::RoadClass::from_index(5).unwrap(),
                1,
            )),
            exposure_duration: 14400.0,
        }
    }
}

/// Error.
#[derive(Debug, Clone)]
pub struct SimError(pub String);

impl std::fmt::Display for SimError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

/// Outputs.
#[derive(Clone, Copy, Debug, Default)]
#[allow(missing_docs)]
pub struct Outputs {
    pub seat_z: f64,
    pub seat_v: f64,
    pub seat_a: f64,
    pub body_z: f64,
    pub body_v: f64,
    pub body_a: f64,
    pub pitch: f64,
    pub pitch_rate: f64,
    pub pitch_acc: f64,
    pub roll: f64,
    pub roll_rate: f64,
    pub roll_acc: f64,
    pub wheel_z: [f64; 4],
    pub road_z: [f64; 4],
    pub suspension_deflection: [f64; 4],
    pub tire_force: [f64; 4],
    pub comfort_a_w: f64,
    pub comfort_aw: f64,
    pub comfort_mtvv: f64,
    pub comfort_vdv: f64,
    pub comfort_crest_factor: f64,
    pub comfort_a8: f64,
    pub comfort_aren: f64,
    pub comfort_vdvr: f64,
}

/// Stand-in simulator.
#[derive(Clone, Debug)]
pub struct Simulator {
    cfg: SimConfig,
    t0: f64,
    n: u64,
    z: f64,
    v: f64,
    speed: f64,
    road: [f64; 4],
    road_dot: [f64; 4],
    road_t: f64,
    sum_a2: f64,
}

impl Simulator {
    /// New.
    pub fn new(cfg: SimConfig) -> Result<Self, SimError> {
        cfg.vehicle
            .validate()
            .map_err(|e| SimError(e.to_string()))?;
        if !(cfg.step.is_finite() && cfg.step > 0.0 && cfg.step <= 0.1) {
            return Err(SimError(format!(
                "solver.step = {} invalid: must be in (0, 0.1]",
                cfg.step
            )));
        }
        if !(cfg.exposure_duration.is_finite() && cfg.exposure_duration > 0.0) {
            return Err(SimError(format!(
                "exposure.duration = {} invalid: must be > 0",
                cfg.exposure_duration
            )));
        }
        Ok(Self {
            cfg,
            t0: 0.0,
            n: 0,
            z: 0.0,
            v: 0.0,
            speed: 10.0,
            road: [0.0; 4],
            road_dot: [0.0; 4],
            road_t: 0.0,
            sum_a2: 0.0,
        })
    }
    /// Config.
    pub fn config(&self) -> &SimConfig {
        &self.cfg
    }
    /// Time.
    pub fn time(&self) -> f64 {
        self.t0 + self.n as f64 * self.cfg.step
    }
    /// Reset time.
    pub fn reset_time(&mut self, t0: f64) {
        self.t0 = t0;
        self.n = 0;
        self.road_t = t0;
    }
    /// Speed.
    pub fn set_speed(&mut self, v: f64) -> Result<(), SimError> {
        if !(v.is_finite() && v >= 0.0) {
            return Err(SimError(format!(
                "speed = {v} invalid: must be finite and >= 0"
            )));
        }
        self.speed = v;
        Ok(())
    }
    /// Road inputs.
    pub fn set_road_inputs(&mut self, z: [f64; 4], zdot: [f64; 4]) -> Result<(), SimError> {
        if z.iter().chain(zdot.iter()).any(|x| !x.is_finite()) {
            return Err(SimError("road input not finite".into()));
        }
        self.road = z;
        self.road_dot = zdot;
        self.road_t = self.time();
        Ok(())
    }
    fn road_at(&self, t: f64) -> f64 {
        match self.cfg.road {
            RoadSource::External => self.road[0] + self.road_dot[0] * (t - self.road_t),
            RoadSource::Builtin(ref r) => {
                0.01 * (r.gd_n0 * 1e4).sqrt() * (t * self.speed * 0.3).sin()
            }
        }
    }
    fn acc(&self, z: f64, v: f64, t: f64) -> f64 {
        let p = &self.cfg.vehicle;
        (p.seat_k * (self.road_at(t) - z) - p.seat_c * v) / p.seat_m
    }
    /// Advance.
    pub fn advance(&mut self, t_end: f64) -> Result<(), SimError> {
        if !t_end.is_finite() {
            return Err(SimError("t_end not finite".into()));
        }
        let h = self.cfg.step;
        while self.time() + 0.5 * h <= t_end {
            let t = self.time();
            let a = self.acc(self.z, self.v, t);
            self.v += h * a;
            self.z += h * self.v;
            self.n += 1;
            let a1 = self.acc(self.z, self.v, self.time());
            self.sum_a2 += a1 * a1 * h;
        }
        Ok(())
    }
    /// Outputs.
    pub fn outputs(&self) -> Outputs {
        let t = self.time();
        let a = self.acc(self.z, self.v, t);
        let el = (t - self.t0).max(1e-12);
        Outputs {
            seat_z: self.z,
            seat_v: self.v,
            seat_a: a,
            road_z: [self.road_at(t); 4],
            comfort_a_w: a,
            comfort_aw: (self.sum_a2 / el).sqrt(),
            ..Default::default()
        }
    }
    /// Output derivatives.
    pub fn output_derivatives(&self) -> Outputs {
        Outputs {
            seat_z: self.v,
            seat_v: self.acc(self.z, self.v, self.time()),
            ..Default::default()
        }
    }
    /// Natural frequencies.
    pub fn natural_frequencies(&self) -> [f64; 8] {
        let p = &self.cfg.vehicle;
        let f = (p.seat_k / p.seat_m).sqrt() / (2.0 * std::f64::consts::PI);
        [f; 8]
    }
    /// CFD max step.
    pub fn cfd_max_step(&self) -> f64 {
        2.0 / (self.cfg.vehicle.seat_k / self.cfg.vehicle.seat_m).sqrt()
    }
}

impl Snapshot for Simulator {
    fn save(&self, out: &mut Vec<f64>) {
        out.extend_from_slice(&[
            self.t0,
            self.n as f64,
            self.z,
            self.v,
            self.speed,
            self.road_t,
            self.sum_a2,
        ]);
        out.extend_from_slice(&self.road);
        out.extend_from_slice(&self.road_dot);
    }
    fn load(&mut self, input: &mut &[f64]) -> Result<(), SnapshotError> {
        let s = take(input, 15, "stand-in simulator")?;
        self.t0 = s[0];
        self.n = s[1] as u64;
        self.z = s[2];
        self.v = s[3];
        self.speed = s[4];
        self.road_t = s[5];
        self.sum_a2 = s[6];
        self.road.copy_from_slice(&s[7..11]);
        self.road_dot.copy_from_slice(&s[11..15]);
        Ok(())
    }
}
