//! Seat plus occupant as a 1-DOF oscillator on a moving base (paper Table 1: m1, k1, c1).
//!
//! m1 z'' = −F, with F = k1 e + c1 e' + F_stop(e) the force the seat exerts on its base (the body's
//! mount point), e = z − z_b. Displacements are from static equilibrium (gravity balanced, as in
//! eq. 6), so the linear seat with the FullCar's external seat port is the paper's model again.
//!
//! Optional end stops: beyond |e| = gap a further spring k_stop acts, F_stop = k_stop (|e| − gap)
//! sign e (a stiff bump stop; gap = 0 disables it).
//!
//! The base moves with the kinematics (z, v, a) set at the last communication point, extrapolated
//! quadratically in time; the seat is integrated by classical Runge-Kutta 4 with a fixed substep
//! (the last one shortened to land on the requested time), accurate to O(h⁴) between end-stop
//! contacts.

use crate::snapshot::{take, Snapshot, SnapshotError};

/// Seat parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeatParams {
    /// Mass of seat and occupant m1 (kg).
    pub m: f64,
    /// Seat stiffness k1 (N/m).
    pub k: f64,
    /// Seat damping c1 (N.s/m).
    pub c: f64,
    /// Free travel before the end stop engages, |z − z_b| (m); 0 = no end stop.
    pub stop_gap: f64,
    /// End-stop stiffness (N/m).
    pub stop_k: f64,
    /// Integration substep (s).
    pub step: f64,
}

impl Default for SeatParams {
    /// Table 1 values, no end stops, 0.1 ms substep.
    fn default() -> Self {
        let p = crate::model::VehicleParams::default();
        Self {
            m: p.seat_m,
            k: p.seat_k,
            c: p.seat_c,
            stop_gap: 0.0,
            stop_k: 0.0,
            step: 1e-4,
        }
    }
}

impl SeatParams {
    /// Checks every value; the message names the parameter.
    pub fn validate(&self) -> Result<(), String> {
        let checks = [
            ("seat.m", self.m, self.m > 0.0),
            ("seat.k", self.k, self.k > 0.0),
            ("seat.c", self.c, self.c >= 0.0),
            ("seat.stop_gap", self.stop_gap, self.stop_gap >= 0.0),
            ("seat.stop_k", self.stop_k, self.stop_k >= 0.0),
            ("seat.step", self.step, self.step > 0.0),
        ];
        for (name, v, ok) in checks {
            if !(v.is_finite() && ok) {
                return Err(format!("{name} = {v} is invalid"));
            }
        }
        Ok(())
    }
}

/// The seat with its state.
#[derive(Debug, Clone, PartialEq)]
pub struct Seat {
    p: SeatParams,
    t: f64,
    z: f64,
    v: f64,
    /// Base z, v, a at `base_t`.
    base: [f64; 3],
    base_t: f64,
}

impl Seat {
    /// At rest at time 0 on a base at rest.
    pub fn new(p: SeatParams) -> Result<Self, String> {
        p.validate()?;
        Ok(Self {
            p,
            t: 0.0,
            z: 0.0,
            v: 0.0,
            base: [0.0; 3],
            base_t: 0.0,
        })
    }

    /// Restarts at `t0` in equilibrium on the current base position (zero spring deflection).
    pub fn reset(&mut self, t0: f64) {
        self.t = t0;
        self.base_t = t0;
        self.z = self.base[0];
        self.v = self.base[1];
    }

    /// Sets the base kinematics (z m, v m/s, a m/s²) at the current time.
    pub fn set_base(&mut self, z: f64, v: f64, a: f64) -> Result<(), String> {
        if !(z.is_finite() && v.is_finite() && a.is_finite()) {
            return Err(format!(
                "seat base kinematics ({z}, {v}, {a}) are invalid: must be finite"
            ));
        }
        self.base = [z, v, a];
        self.base_t = self.t;
        Ok(())
    }

    fn base_at(&self, t: f64) -> (f64, f64) {
        let r = t - self.base_t;
        let [z, v, a] = self.base;
        (z + v * r + 0.5 * a * r * r, v + a * r)
    }

    fn force_at(&self, t: f64, z: f64, v: f64) -> f64 {
        let (zb, vb) = self.base_at(t);
        let e = z - zb;
        let mut f = self.p.k * e + self.p.c * (v - vb);
        if self.p.stop_gap > 0.0 && e.abs() > self.p.stop_gap {
            f += self.p.stop_k * (e.abs() - self.p.stop_gap) * e.signum();
        }
        f
    }

    /// Integrates to `t_end` (not earlier than [`Self::time`]).
    pub fn advance(&mut self, t_end: f64) -> Result<(), String> {
        if !(t_end.is_finite() && t_end >= self.t - 1e-12) {
            return Err(format!(
                "cannot advance the seat to t = {t_end} s from {} s",
                self.t
            ));
        }
        let inv_m = 1.0 / self.p.m;
        while self.t < t_end {
            let h = self.p.step.min(t_end - self.t);
            if h <= 1e-15 {
                break;
            }
            let (t, z, v) = (self.t, self.z, self.v);
            let acc = |t: f64, z: f64, v: f64| -self.force_at(t, z, v) * inv_m;
            let (k1z, k1v) = (v, acc(t, z, v));
            let (k2z, k2v) = (
                v + 0.5 * h * k1v,
                acc(t + 0.5 * h, z + 0.5 * h * k1z, v + 0.5 * h * k1v),
            );
            let (k3z, k3v) = (
                v + 0.5 * h * k2v,
                acc(t + 0.5 * h, z + 0.5 * h * k2z, v + 0.5 * h * k2v),
            );
            let (k4z, k4v) = (v + h * k3v, acc(t + h, z + h * k3z, v + h * k3v));
            self.z = z + h / 6.0 * (k1z + 2.0 * k2z + 2.0 * k3z + k4z);
            self.v = v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
            self.t = t + h;
        }
        self.t = t_end;
        Ok(())
    }

    /// Current time (s).
    pub fn time(&self) -> f64 {
        self.t
    }

    /// Seat displacement (m).
    pub fn z(&self) -> f64 {
        self.z
    }

    /// Seat velocity (m/s).
    pub fn v(&self) -> f64 {
        self.v
    }

    /// Force the seat exerts on its base (the body), positive up (N).
    pub fn force(&self) -> f64 {
        self.force_at(self.t, self.z, self.v)
    }

    /// dF/dt of [`Self::force`] (N/s): k1 ė + c1 ë (+ the end-stop stiffness times ė while
    /// engaged), with ë = −F/m1 − a_b; for the vehicle's first-order hold of the seat force.
    pub fn force_rate(&self) -> f64 {
        let (zb, vb) = self.base_at(self.t);
        let e = self.z - zb;
        let de = self.v - vb;
        let dde = self.acceleration() - self.base[2];
        let mut k = self.p.k;
        if self.p.stop_gap > 0.0 && e.abs() > self.p.stop_gap {
            k += self.p.stop_k;
        }
        k * de + self.p.c * dde
    }

    /// Rate of the deflection ė = ż − ż_b (m/s).
    pub fn deflection_rate(&self) -> f64 {
        self.v - self.base_at(self.t).1
    }

    /// Seat acceleration (m/s²): −F / m1.
    pub fn acceleration(&self) -> f64 {
        -self.force() / self.p.m
    }

    /// Seat deflection z − z_b (m).
    pub fn deflection(&self) -> f64 {
        self.z - self.base_at(self.t).0
    }

    /// The parameters.
    pub fn params(&self) -> &SeatParams {
        &self.p
    }
}

/// Snapshot: t, z, v, base z, v, a, base time (7 values).
impl Snapshot for Seat {
    fn save(&self, out: &mut Vec<f64>) {
        out.extend([self.t, self.z, self.v]);
        out.extend(self.base);
        out.push(self.base_t);
    }

    fn load(&mut self, input: &mut &[f64]) -> Result<(), SnapshotError> {
        let v = take(input, 7, "seat state")?;
        self.t = v[0];
        self.z = v[1];
        self.v = v[2];
        self.base = [v[3], v[4], v[5]];
        self.base_t = v[6];
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// On a fixed base the free response decays at the damped frequency sqrt(k/m (1 − ζ²)).
    #[test]
    fn free_vibration_has_the_damped_natural_frequency() {
        let p = SeatParams::default();
        let mut s = Seat::new(p).unwrap();
        s.set_base(0.01, 0.0, 0.0).unwrap();
        s.base = [0.01, 0.0, 0.0];
        s.z = 0.0; // displaced 1 cm below the base
        let wn = (p.k / p.m).sqrt();
        let zeta = p.c / (2.0 * (p.k * p.m).sqrt());
        let wd = wn * (1.0 - zeta * zeta).sqrt();
        // Zero crossings of the deflection are pi / wd apart.
        let mut crossings = Vec::new();
        let mut prev = s.deflection();
        let dt = 1e-5;
        for i in 1..100_000 {
            s.advance(i as f64 * dt).unwrap();
            let d = s.deflection();
            if prev.signum() != d.signum() {
                crossings.push(i as f64 * dt);
            }
            prev = d;
            if crossings.len() == 4 {
                break;
            }
        }
        let half = (crossings[3] - crossings[1]) / 2.0;
        assert!((half - std::f64::consts::PI / wd).abs() < 2e-5, "{half}");
    }

    #[test]
    fn end_stop_limits_the_deflection() {
        let free = SeatParams::default();
        let stopped = SeatParams {
            stop_gap: 0.005,
            stop_k: 50.0 * free.k,
            ..free
        };
        let mut peak = [0.0f64; 2];
        for (i, p) in [free, stopped].into_iter().enumerate() {
            let mut s = Seat::new(p).unwrap();
            // The base starts rising at 1 m/s: the seat lags by up to ~v / omega_n = 3 cm.
            s.set_base(0.0, 1.0, 0.0).unwrap();
            for n in 1..2000 {
                s.advance(n as f64 * 1e-4).unwrap();
                peak[i] = peak[i].max(s.deflection().abs());
            }
        }
        assert!(peak[0] > 0.02, "free peak {}", peak[0]);
        assert!(
            peak[1] < 0.5 * peak[0],
            "stopped {} free {}",
            peak[1],
            peak[0]
        );
    }

    /// The force rate is the time derivative of the force along the motion (base moving with
    /// constant acceleration, so the extrapolated base is exact), compared with a central
    /// difference of the integrated force; with and without an engaged end stop.
    #[test]
    fn force_rate_is_the_derivative_of_the_force() {
        let free = SeatParams {
            step: 1e-6,
            ..SeatParams::default()
        };
        let stopped = SeatParams {
            stop_gap: 0.001,
            stop_k: 10.0 * free.k,
            ..free
        };
        for p in [free, stopped] {
            let mut s = Seat::new(p).unwrap();
            s.set_base(0.0, 0.3, 2.0).unwrap();
            let (t, d) = (0.02, 1e-5);
            s.advance(t - d).unwrap();
            let f0 = s.force();
            s.advance(t).unwrap();
            let rate = s.force_rate();
            s.advance(t + d).unwrap();
            let fd = (s.force() - f0) / (2.0 * d);
            assert!((rate - fd).abs() < 1e-4 * fd.abs(), "{rate} vs {fd}");
        }
        let mut s = Seat::new(stopped).unwrap();
        s.set_base(0.0, 0.3, 2.0).unwrap();
        s.advance(0.02).unwrap();
        assert!(
            s.deflection().abs() > stopped.stop_gap,
            "{}",
            s.deflection()
        );
    }
}
