//! Point-contact tire with lift-off (paper Table 1: k and c of the tire).
//!
//! The force on the wheel (positive up, i.e. compression) is
//! F = max(0, F0 + k (zr − zw) + c (żr − żw)): the static preload F0 (the wheel's share of the
//! vehicle weight, [`crate::model::static_tire_loads`]) plus the linear spring-damper of eq. 6,
//! clipped so that the tire never pulls the wheel down. Without lift-off (linear tire) F is not
//! clipped and the built-in tire of the FullCar is recovered exactly.
//!
//! The tire has no state of its own besides lift-off statistics: an episode starts when the force
//! becomes zero at a communication point after being positive, and its duration is accumulated
//! over the communication steps that start airborne.
//!
//! Input extrapolation (on by default): between communication points the kinematic inputs move
//! with their rates, z(t) = z + v r + a r²/2 and v(t) = v + a r (r = t − t_set, a the accelerations
//! of [`Tire::set_input_accelerations`], 0 if not given), so that after [`Tire::advance`] the force
//! refers to the extrapolated inputs at the new time. An algebraic element with direct feedthrough
//! otherwise reports in a Jacobi exchange the force of the previous communication point, an O(H)
//! lag with a large constant (stiff tire); with the extrapolation the lag is O(H²) in velocity and
//! O(H³) in displacement. [`Tire::force_rate`] is dF/dt for a first-order hold on the vehicle side.

use crate::model::params::{self, Range};
use crate::num::Num;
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
            preload: crate::model::static_tire_loads(&v)[0],
            lift_off: true,
        }
    }
}

/// Accepted values of each tire parameter (the FullCar's physical ranges; a preload up to the
/// static wheel load of a 1000 t vehicle), in [`TireParams`] field order. The Tire FMU's
/// modelDescription min/max repeat them (a test checks it).
pub const TIRE_RANGES: [(&str, &str, Range); 3] = [
    ("tire.k", "N/m", params::STIFFNESS),
    ("tire.c", "N.s/m", params::DAMPING),
    ("tire.preload", "N", Range { min: 0.0, max: 1e7 }),
];

impl TireParams {
    /// The unclipped force F0 + k (zr − zw) + c (żr − żw) (N) for hub `zw`, `vw` and road
    /// `zr`, `vr`.
    pub fn linear_force(&self, zw: f64, vw: f64, zr: f64, vr: f64) -> f64 {
        self.preload + self.k * (zr - zw) + self.c * (vr - vw)
    }

    /// Checks every value against [`TIRE_RANGES`]; the message names the parameter, the value
    /// and the range.
    pub fn validate(&self) -> Result<(), String> {
        for ((name, unit, range), v) in TIRE_RANGES.iter().zip([self.k, self.c, self.preload]) {
            if !range.contains(v) {
                return Err(format!(
                    "{name} = {} {unit} is invalid: must be {} {unit}",
                    Num(v),
                    range.describe()
                ));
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
    /// Hub z, hub v, road z, road v, as set at `inputs_t`.
    inputs: [f64; 4],
    /// Hub and road accelerations at `inputs_t` (m/s²).
    accelerations: [f64; 2],
    inputs_t: f64,
    extrapolate: bool,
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
            accelerations: [0.0; 2],
            inputs_t: 0.0,
            extrapolate: true,
            in_contact: true,
            episodes: 0,
            airborne: 0.0,
        })
    }

    /// Restarts at `t0` with the statistics cleared.
    pub fn reset(&mut self, t0: f64) {
        self.t = t0;
        self.inputs_t = t0;
        self.in_contact = true;
        self.episodes = 0;
        self.airborne = 0.0;
    }

    /// Whether the inputs are extrapolated over a step (default) or held as set.
    pub fn set_extrapolation(&mut self, on: bool) {
        self.extrapolate = on;
    }

    /// Sets the hub displacement and velocity and the road height and rate under the wheel at the
    /// current time; the accelerations are reset to 0 (velocities held).
    pub fn set_inputs(
        &mut self,
        hub_z: f64,
        hub_v: f64,
        road_z: f64,
        road_v: f64,
    ) -> Result<(), String> {
        let v = [hub_z, hub_v, road_z, road_v];
        let names = ["hub.z", "hub.v_z", "road.z", "road.v_z"];
        let listed = || {
            names
                .iter()
                .zip(v)
                .map(|(n, x)| format!("{n} = {}", Num(x)))
                .collect::<Vec<_>>()
                .join(", ")
        };
        if v.iter().any(|x| !x.is_finite()) {
            return Err(format!(
                "tire inputs ({}) are invalid: must be finite",
                listed()
            ));
        }
        let old = (self.inputs, self.accelerations, self.inputs_t);
        self.inputs = v;
        self.accelerations = [0.0; 2];
        self.inputs_t = self.t;
        if let Some(bad) = self.first_non_finite() {
            (self.inputs, self.accelerations, self.inputs_t) = old;
            return Err(format!(
                "tire inputs ({}): {bad} is not finite (the inputs are out of any physical range \
                 for this tire)",
                listed()
            ));
        }
        Ok(())
    }

    /// The first output (by FMU name) that is not finite.
    pub fn first_non_finite(&self) -> Option<&'static str> {
        [
            ("hub.f_z", self.force()),
            ("d(hub.f_z)/dt", self.force_rate()),
            ("tire.lift_off_time", self.airborne),
        ]
        .into_iter()
        .find(|(_, x)| !x.is_finite())
        .map(|(n, _)| n)
    }

    /// Sets the hub and road accelerations (m/s²) at the time the inputs were set: the time
    /// derivatives of hub.v_z and road.v_z (FMI input derivatives), used by the extrapolation.
    pub fn set_input_accelerations(&mut self, hub_a: f64, road_a: f64) -> Result<(), String> {
        if !(hub_a.is_finite() && road_a.is_finite()) {
            return Err(format!(
                "tire input accelerations (d(hub.v_z)/dt = {}, d(road.v_z)/dt = {}) are invalid: \
                 must be finite",
                Num(hub_a),
                Num(road_a)
            ));
        }
        let old = self.accelerations;
        self.accelerations = [hub_a, road_a];
        if let Some(bad) = self.first_non_finite() {
            self.accelerations = old;
            return Err(format!(
                "tire input accelerations (d(hub.v_z)/dt = {}, d(road.v_z)/dt = {}): {bad} is not \
                 finite",
                Num(hub_a),
                Num(road_a)
            ));
        }
        Ok(())
    }

    /// Hub z, v, a and road z, v, a at the current time (extrapolated from the last inputs).
    fn kinematics(&self) -> [[f64; 3]; 2] {
        let r = if self.extrapolate {
            self.t - self.inputs_t
        } else {
            0.0
        };
        let [zw, vw, zr, vr] = self.inputs;
        let [aw, ar] = if self.extrapolate {
            self.accelerations
        } else {
            [0.0; 2]
        };
        let at = |z: f64, v: f64, a: f64| [z + v * r + 0.5 * a * r * r, v + a * r, a];
        [at(zw, vw, aw), at(zr, vr, ar)]
    }

    /// The unclipped linear force F0 + k (zr − zw) + c (żr − żw) (N).
    pub fn linear_force(&self) -> f64 {
        let [[zw, vw, _], [zr, vr, _]] = self.kinematics();
        self.p.linear_force(zw, vw, zr, vr)
    }

    /// dF/dt = k (żr − żw) + c (z̈r − z̈w) while in contact, 0 while airborne (N/s).
    pub fn force_rate(&self) -> f64 {
        if !self.in_contact() {
            return 0.0;
        }
        let [[_, vw, aw], [_, vr, ar]] = self.kinematics();
        self.p.k * (vr - vw) + self.p.c * (ar - aw)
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
    /// On error (a target that is not finite or earlier, or outputs at the new time that are not
    /// finite: inputs extrapolated out of range) nothing changes.
    pub fn advance(&mut self, t_end: f64) -> Result<(), String> {
        if !(t_end.is_finite() && t_end >= self.t - 1e-12 * self.t.abs().max(1.0)) {
            return Err(format!(
                "cannot advance the tire to t = {} s from {} s",
                Num(t_end),
                Num(self.t)
            ));
        }
        let mut next = self.clone();
        if next.in_contact() {
            next.in_contact = true;
        } else {
            if next.in_contact {
                next.episodes += 1;
            }
            next.in_contact = false;
            next.airborne += (t_end - next.t).max(0.0);
        }
        next.t = t_end;
        if let Some(bad) = next.first_non_finite() {
            return Err(format!(
                "{bad} is not finite at t = {} s (inputs extrapolated out of any physical range)",
                Num(t_end)
            ));
        }
        *self = next;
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

    /// The Model Exchange state state.airborne_time and its rate (1 while airborne, else 0),
    /// as [`super::continuous::ContinuousTire`] defines them.
    pub fn continuous_state(&self) -> (f64, f64) {
        (self.airborne, if self.in_contact() { 0.0 } else { 1.0 })
    }

    /// The event indicator of [`super::continuous::ContinuousTire::event_indicators`] now: the
    /// unclipped force with lift-off, else 1.
    pub fn event_indicator(&self) -> f64 {
        if self.p.lift_off {
            self.linear_force()
        } else {
            1.0
        }
    }

    /// The parameters.
    pub fn params(&self) -> &TireParams {
        &self.p
    }
}

/// Snapshot: t, the four inputs, two accelerations, input time, extrapolation flag, contact flag,
/// episodes, airborne time (12 values).
impl Snapshot for Tire {
    fn save(&self, out: &mut Vec<f64>) {
        out.push(self.t);
        out.extend(self.inputs);
        out.extend(self.accelerations);
        out.extend([self.inputs_t, f64::from(u8::from(self.extrapolate))]);
        out.extend([
            f64::from(u8::from(self.in_contact)),
            self.episodes as f64,
            self.airborne,
        ]);
    }

    /// A snapshot is untrusted input: values finite, flags 0 or 1, the episode count a whole
    /// number in [0, 2^53], the airborne time >= 0, inputs set at or before the current time and
    /// a finite force; otherwise nothing changes.
    fn load(&mut self, input: &mut &[f64]) -> Result<(), SnapshotError> {
        let mut rest = *input;
        let v = take(&mut rest, 12, "tire state")?;
        let bad = |m: String| Err(SnapshotError(m));
        if let Some(i) = v.iter().position(|x| !x.is_finite()) {
            return bad(format!(
                "tire state value {i} = {} is not finite",
                Num(v[i])
            ));
        }
        let flag = |x: f64, what: &str| match x {
            0.0 => Ok(false),
            1.0 => Ok(true),
            _ => Err(SnapshotError(format!(
                "tire {what} = {} is not 0 or 1",
                Num(x)
            ))),
        };
        if !(v[10] >= 0.0 && v[10] <= 9_007_199_254_740_992.0 && v[10].fract() == 0.0) {
            return bad(format!(
                "tire lift-off count {} is not a whole number in [0, 2^53]",
                Num(v[10])
            ));
        }
        if v[11] < 0.0 {
            return bad(format!("tire airborne time {} s is negative", Num(v[11])));
        }
        if v[7] > v[0] {
            return bad(format!(
                "tire inputs set at t = {} s, after the tire time {} s",
                Num(v[7]),
                Num(v[0])
            ));
        }
        if flag(v[8], "extrapolation flag")? != self.extrapolate {
            return bad("tire extrapolation flag differs from tire.extrapolation".into());
        }
        let next = Self {
            p: self.p,
            t: v[0],
            inputs: [v[1], v[2], v[3], v[4]],
            accelerations: [v[5], v[6]],
            inputs_t: v[7],
            extrapolate: flag(v[8], "extrapolation flag")?,
            in_contact: flag(v[9], "contact flag")?,
            episodes: v[10] as u64,
            airborne: v[11],
        };
        if let Some(out) = next.first_non_finite() {
            return bad(format!("tire state gives {out} not finite"));
        }
        *self = next;
        *input = rest;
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

    /// A hub in uniform acceleration (a quadratic, which the extrapolation reproduces exactly):
    /// after a step the force is that of the hub at the new time; held inputs give the old force.
    #[test]
    fn extrapolated_inputs_give_the_force_at_the_step_end() {
        let p = TireParams {
            lift_off: false,
            ..TireParams::default()
        };
        let (z0, v0, a) = (0.002, -0.3, 12.0);
        let (zr, vr, ar) = (0.001, 0.2, -5.0);
        let h = 1e-3;
        let exact = |t: f64| {
            let zw = z0 + v0 * t + 0.5 * a * t * t;
            let zrt = zr + vr * t + 0.5 * ar * t * t;
            p.preload + p.k * (zrt - zw) + p.c * ((vr + ar * t) - (v0 + a * t))
        };
        let mut t = Tire::new(p).unwrap();
        t.set_inputs(z0, v0, zr, vr).unwrap();
        t.set_input_accelerations(a, ar).unwrap();
        assert!((t.force() - exact(0.0)).abs() < 1e-9);
        t.advance(h).unwrap();
        assert!(
            (t.force() - exact(h)).abs() < 1e-7,
            "{} vs {}",
            t.force(),
            exact(h)
        );
        assert!((t.force() - exact(0.0)).abs() > 1.0);
        // dF/dt against a central difference of the exact force.
        let fd = (exact(h + 1e-6) - exact(h - 1e-6)) / 2e-6;
        assert!(
            (t.force_rate() - fd).abs() < 1e-3 * fd.abs(),
            "{} vs {fd}",
            t.force_rate()
        );
        let mut held = Tire::new(p).unwrap();
        held.set_extrapolation(false);
        held.set_inputs(z0, v0, zr, vr).unwrap();
        held.set_input_accelerations(a, ar).unwrap();
        held.advance(h).unwrap();
        assert_eq!(held.force(), exact(0.0));
        // Snapshot round trip keeps the extrapolation anchor.
        let mut buf = Vec::new();
        t.save(&mut buf);
        let mut back = Tire::new(p).unwrap();
        back.load(&mut buf.as_slice()).unwrap();
        assert_eq!(back, t);
    }

    #[test]
    fn force_rate_is_zero_while_airborne() {
        let p = TireParams::default();
        let mut t = Tire::new(p).unwrap();
        t.set_inputs(p.preload / p.k + 0.01, 0.5, 0.0, 0.0).unwrap();
        assert_eq!(t.force(), 0.0);
        assert_eq!(t.force_rate(), 0.0);
        t.set_inputs(0.0, 0.5, 0.0, 0.0).unwrap();
        assert_eq!(t.force_rate(), -p.k * 0.5);
    }
}
