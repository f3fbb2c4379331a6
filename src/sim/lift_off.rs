//! Wheel lift-off of the linear tires: where the model leaves its range.
//!
//! Eq. 6 has no gravity; its tire force is the dynamic part kt (zr − zw) + ct (żr − żw) about the
//! static load F0 of the weight distribution ([`crate::model::static_tire_loads`]). A real tire carries
//! F0 + that and cannot pull: once the total goes below zero the wheel would leave the road, but the
//! linear spring-damper keeps pulling it down, and every number computed from then on (seat
//! acceleration, comfort metrics) belongs to a car glued to the road. This meter records how often
//! and how long that happens, sampled at every internal grid point (time resolution h).
//!
//! With external tires the total force is the force the host sets (`wheel_*.f_z`, never
//! extrapolated from zero or above into a pull): a linear external tire that pulls is counted too;
//! a tire model with lift-off never gives a negative one. The FMU warns only for built-in tires
//! (an external tire reports its own contact).

use serde::Serialize;

/// Lift-off statistics since the start of the run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LiftOff {
    /// Lift-off events summed over the four wheels: a wheel's total force going from >= 0 to < 0.
    pub events: u64,
    /// Total time during which at least one wheel's total force was below zero (s), counted in whole
    /// internal steps.
    pub time_s: f64,
    /// The smallest total tire force of any wheel so far (N); negative when a tire pulled.
    pub min_force_n: f64,
    /// Wheel (0..4 = FR, FL, RR, RL) and grid time (s) of the first event, if any.
    pub first: Option<(usize, f64)>,
    /// Which wheels pull at the last grid point.
    #[serde(skip)]
    pulling: [bool; 4],
}

impl Default for LiftOff {
    fn default() -> Self {
        Self {
            events: 0,
            time_s: 0.0,
            min_force_n: f64::INFINITY,
            first: None,
            pulling: [false; 4],
        }
    }
}

/// Wheel names in the model's order, for messages.
pub const WHEELS: [&str; 4] = ["FR", "FL", "RR", "RL"];

impl LiftOff {
    /// Records the total tire forces `total` (N, FR, FL, RR, RL) at grid time `t`, reached after a
    /// step of `dt` seconds (0 for the initial point).
    #[inline]
    pub fn record(&mut self, total: [f64; 4], t: f64, dt: f64) {
        // The usual step, at the cost of four comparisons: no wheel pulled before, and every
        // force is at least max(0, smallest so far), so nothing below would change (the same
        // result as the full update; NaN forces fail the comparisons and take it).
        let floor = if self.min_force_n > 0.0 {
            self.min_force_n
        } else {
            0.0
        };
        let above = (total[0] >= floor) & (total[1] >= floor) & (total[2] >= floor);
        if above & (total[3] >= floor) & !self.any_pulling() {
            return;
        }
        self.record_change(total, t, dt);
    }

    /// [`Self::record`] when a wheel pulls, pulled at the last grid point, or sets a new minimum.
    #[inline(never)]
    fn record_change(&mut self, total: [f64; 4], t: f64, dt: f64) {
        let mut any = false;
        for (w, &f) in total.iter().enumerate() {
            if f < self.min_force_n {
                self.min_force_n = f;
            }
            let pulls = f < 0.0;
            if pulls && !self.pulling[w] {
                self.events += 1;
                if self.first.is_none() {
                    self.first = Some((w, t));
                }
            }
            self.pulling[w] = pulls;
            any |= pulls;
        }
        if any {
            self.time_s += dt;
        }
    }

    /// Whether any wheel pulls at the last grid point.
    pub fn any_pulling(&self) -> bool {
        self.pulling.iter().any(|&p| p)
    }

    /// The message for a user when a tire pulled, naming the first wheel and time; `None` if no
    /// tire ever did.
    pub fn warning(&self) -> Option<String> {
        let (w, t) = self.first?;
        Some(format!(
            "wheel lift-off: the total tire force of the {} wheel (static load + dynamic force) went below zero at t = {} s; {} lift-off events so far, minimum total force {:.1} N. The linear tire model is outside its range on this road/speed (it pulls the wheel to the road); results from then on are not those of a real car. Use external tires (tire.coupling = 1) with Tire.fmu and tire.lift_off = 1 for wheels that leave the road",
            WHEELS[w], crate::num::Time(t), self.events, self.min_force_n
        ))
    }

    /// Snapshot layout: events, time, min force, first wheel (−1 none), first time, 4 flags.
    pub(super) fn to_vec(self) -> [f64; 9] {
        let (fw, ft) = self.first.map_or((-1.0, 0.0), |(w, t)| (w as f64, t));
        let p = self.pulling.map(|b| f64::from(u8::from(b)));
        [
            self.events as f64,
            self.time_s,
            self.min_force_n,
            fw,
            ft,
            p[0],
            p[1],
            p[2],
            p[3],
        ]
    }

    /// Inverse of [`Self::to_vec`]; `None` for values no run produces.
    pub(super) fn from_slice(v: &[f64]) -> Option<Self> {
        let count_ok = v[0] >= 0.0 && v[0].fract() == 0.0 && v[0] < 2f64.powi(53);
        let flags_ok = v[5..9].iter().all(|&x| x == 0.0 || x == 1.0);
        let first_ok = v[3] == -1.0 || (0.0..4.0).contains(&v[3]) && v[3].fract() == 0.0;
        if !(count_ok
            && flags_ok
            && first_ok
            && v[1].is_finite()
            && v[1] >= 0.0
            && !v[2].is_nan()
            && v[4].is_finite())
        {
            return None;
        }
        Some(Self {
            events: v[0] as u64,
            time_s: v[1],
            min_force_n: v[2],
            first: (v[3] >= 0.0).then(|| (v[3] as usize, v[4])),
            pulling: [v[5] == 1.0, v[6] == 1.0, v[7] == 1.0, v[8] == 1.0],
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_each_wheel_entering_tension_once_and_the_time_any_pulls() {
        let mut l = LiftOff::default();
        l.record([1.0; 4], 0.0, 0.0);
        assert_eq!((l.events, l.time_s, l.first), (0, 0.0, None));
        l.record([-1.0, 1.0, 1.0, 1.0], 0.1, 0.1);
        l.record([-2.0, -1.0, 1.0, 1.0], 0.2, 0.1);
        l.record([1.0, -1.0, 1.0, 1.0], 0.3, 0.1);
        l.record([1.0; 4], 0.4, 0.1);
        l.record([-3.0, 1.0, 1.0, 1.0], 0.5, 0.1);
        assert_eq!(l.events, 3);
        assert!((l.time_s - 0.4).abs() < 1e-12, "{}", l.time_s);
        assert_eq!(l.min_force_n, -3.0);
        assert_eq!(l.first, Some((0, 0.1)));
        assert!(l.warning().unwrap().contains("FR wheel"));
        let back = LiftOff::from_slice(&l.to_vec()).unwrap();
        assert_eq!(back, l);
        assert!(LiftOff::from_slice(&[0.5, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 0.0]).is_none());
    }
}
