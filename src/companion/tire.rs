//! Point-contact tire with lift-off (paper Table 1: k and c of the tire).
//!
//! The force on the wheel (positive up, i.e. compression) is
//! F = max(0, F0 + k (zr − zw) + c (żr − żw)): the static preload F0 (the wheel's share of the
//! vehicle weight, [`crate::sim::static_tire_loads`]) plus the linear spring-damper of eq. 6,
//! clipped so that the tire never pulls the wheel down. Without lift-off (linear tire) F is not
//! clipped and the built-in tire of the FullCar is recovered exactly.
//!
//! The tire has no state of its own besides lift-off statistics: an episode starts when the force
//! becomes zero at a communication point after being positive, and its duration is accumulated
//! over the communication steps that start airborne.

use crate::snapshot::{take, Snapshot, SnapshotError};

/// Tire parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TireParams {
    /// Vertical stiffness k (N/m).
    pub k: f64,
    /// Vertical damping c (N.s/m).
    pub c: f64,
    /// Static preload F0 (N).
    pub preload: f64,
    /// Whether the force is clipped at zero (the tire can leave the road).
    pub lift_off: bool,
}

impl Default for TireParams {
    /// Table 1 front tire with the default vehicle's front-right static load, lift-off on.
    fn default() -> Self {
        let v = crate::model::VehicleParams::default();
        Self {
            k: v.front_k_tire,
            c: v.front_c_tire,
            preload: crate::sim::static_tire_loads(&v)[0],
            lift_off: true,
        }
    }
}

impl TireParams {
    /// Checks every value; the message names the parameter.
    pub fn validate(&self) -> Result<(), String> {
        for (name, v, ok) in [
            ("tire.k", self.k, self.k > 0.0),
            ("tire.c", self.c, self.c >= 0.0),
            ("tire.preload", self.preload, self.preload >= 0.0),
        ] {
            if !(v.is_finite() && ok) {
                return Err(format!("{name} = {v} is invalid"));
            }
        }
        Ok(())
    }
}

/// The tire with its inputs and lift-off statistics.
#[derive(Debug, Clone, PartialEq)]
pub struct Tire {
    p: TireParams,
    t: f64,
    /// Hub z, hub v, road z, road v.
    inputs: [f64; 4],
    in_contact: bool,
    episodes: u64,
    airborne: f64,
}

impl Tire {
    /// A tire at time 0, in contact.
    pub fn new(p: TireParams) -> Result<Self, String> {
        p.validate()?;
        Ok(Self {
            p,
            t: 0.0,
            inputs: [0.0; 4],
            in_contact: true,
            episodes: 0,
            airborne: 0.0,
        })
    }

    /// Restarts at `t0` with the statistics cleared.
    pub fn reset(&mut self, t0: f64) {
        self.t = t0;
        self.in_contact = true;
        self.episodes = 0;
        self.airborne = 0.0;
    }

    /// Sets the hub displacement and velocity and the road height and rate under the wheel.
    pub fn set_inputs(
        &mut self,
        hub_z: f64,
        hub_v: f64,
        road_z: f64,
        road_v: f64,
    ) -> Result<(), String> {
        let v = [hub_z, hub_v, road_z, road_v];
        if v.iter().any(|x| !x.is_finite()) {
            return Err(format!("tire inputs {v:?} are invalid: must be finite"));
        }
        self.inputs = v;
        Ok(())
    }

    /// The unclipped linear force F0 + k (zr − zw) + c (żr − żw) (N).
    pub fn linear_force(&self) -> f64 {
        let [zw, vw, zr, vr] = self.inputs;
        self.p.preload + self.p.k * (zr - zw) + self.p.c * (vr - vw)
    }

    /// Force on the wheel, positive up (N); never negative with lift-off.
    pub fn force(&self) -> f64 {
        let f = self.linear_force();
        if self.p.lift_off {
            f.max(0.0)
        } else {
            f
        }
    }

    /// Whether the tire carries load now.
    pub fn in_contact(&self) -> bool {
        !self.p.lift_off || self.linear_force() > 0.0
    }

    /// Advances to `t_end`, updating the lift-off statistics from the state at the step start.
    pub fn advance(&mut self, t_end: f64) -> Result<(), String> {
        if !(t_end.is_finite() && t_end >= self.t - 1e-12) {
            return Err(format!(
                "cannot advance the tire to t = {t_end} s from {} s",
                self.t
            ));
        }
        if self.in_contact() {
            self.in_contact = true;
        } else {
            if self.in_contact {
                self.episodes += 1;
            }
            self.in_contact = false;
            self.airborne += t_end - self.t;
        }
        self.t = t_end;
        Ok(())
    }

    /// Current time (s).
    pub fn time(&self) -> f64 {
        self.t
    }

    /// Number of lift-off episodes so far.
    pub fn lift_off_count(&self) -> u64 {
        self.episodes
    }

    /// Total time airborne so far (s).
    pub fn lift_off_time(&self) -> f64 {
        self.airborne
    }

    /// The parameters.
    pub fn params(&self) -> &TireParams {
        &self.p
    }
}

/// Snapshot: t, the four inputs, contact flag, episodes, airborne time (8 values).
impl Snapshot for Tire {
    fn save(&self, out: &mut Vec<f64>) {
        out.push(self.t);
        out.extend(self.inputs);
        out.extend([
            f64::from(u8::from(self.in_contact)),
            self.episodes as f64,
            self.airborne,
        ]);
    }

    fn load(&mut self, input: &mut &[f64]) -> Result<(), SnapshotError> {
        let v = take(input, 8, "tire state")?;
        self.t = v[0];
        self.inputs = [v[1], v[2], v[3], v[4]];
        self.in_contact = v[5] != 0.0;
        self.episodes = v[6] as u64;
        self.airborne = v[7];
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn force_never_pulls_and_episodes_are_counted() {
        let p = TireParams::default();
        let mut t = Tire::new(p).unwrap();
        // Hub 1 cm above the point where the preload is used up: airborne.
        let lift = p.preload / p.k + 0.01;
        let mut time = 0.0;
        for (i, hub) in [0.0, lift, lift, 0.0, lift, 0.0].iter().enumerate() {
            t.set_inputs(*hub, 0.0, 0.0, 0.0).unwrap();
            assert!(t.force() >= 0.0);
            if *hub > 0.0 {
                assert_eq!(t.force(), 0.0, "step {i}");
                assert!(t.linear_force() < 0.0);
            } else {
                assert_eq!(t.force(), p.preload);
            }
            time += 0.1;
            t.advance(time).unwrap();
        }
        assert_eq!(t.lift_off_count(), 2);
        assert!((t.lift_off_time() - 0.3).abs() < 1e-12);
        let linear = Tire::new(TireParams {
            lift_off: false,
            ..p
        })
        .unwrap();
        let mut l = linear;
        l.set_inputs(lift, 0.0, 0.0, 0.0).unwrap();
        assert!(l.force() < 0.0);
    }
}
