//! The Co-Simulation run's state in the coordinates of Model Exchange ([`super::continuous`]),
//! computed when read: nothing here runs per step.
//!
//! A host that reads every declared variable of a Co-Simulation instance (FMI 2.0 section 2.2.7
//! lets it read any variable) reads `state.*` and `der(state.*)` too; they are the physical
//! quantities the integrators hold, at the last internal grid point:
//!
//! - the vehicle block x = [q; q' − M⁻¹Cr zr] (paper eq. 10) from the solver's q, q' and the road
//!   zr there, its rate [q'; q'' − M⁻¹Cr zr'] from the solver's own q'' and the road rate (M and
//!   Cr of the monolithic model: the same definition under every coupling);
//! - the front axle's distance s and ṡ = speed;
//! - the Wk filter: the analogue states that the digital filter's state stands for after its last
//!   sample ([`crate::comfort::analog::from_digital`], exact for the trapezoidal rule at the meter
//!   rate), and their rates;
//! - E = ∫ a_w² dt = aw² T and D = ∫ a_w⁴ dt = VDV⁴ of the meter, with rates a_w² and a_w⁴.
//!
//! - the seat axes' meters (seat.axes = 1): the same for each of their Wd and We filters.
//!
//! With an external seat there is no seat acceleration: the filter states and integrals are 0,
//! as the comfort outputs are; so are the axis meters' without seat.axes.

use super::continuous::{axis_states, FILTER, N_STATES, VEHICLE};
use super::continuous::{DISTANCE, METER_STATES};
use super::Simulator;
use crate::comfort::AxisMeter;
use crate::model::matrices::NDOF;

/// Meter `c`'s filter states, E = aw² T and D = VDV⁴ into `x`, their rates into `dx`, from its
/// last weighted value `a_w` (factor in); nothing before its first sample.
fn meter_state(c: &AxisMeter, a_w: f64, x: &mut [f64], dx: &mut [f64]) {
    let meter = c.meter();
    if let (Some(f), true) = (c.filter(), meter.duration() > 0.0) {
        let d = crate::comfort::analog::from_digital(f, a_w / c.factor());
        let n = d.z.len();
        x[..n].copy_from_slice(&d.z);
        dx[..n].copy_from_slice(&d.dz);
        let (aw, vdv) = (meter.aw(), meter.vdv());
        x[n] = aw * aw * meter.duration();
        x[n + 1] = vdv.powi(4);
        let a2 = a_w * a_w;
        dx[n] = a2;
        dx[n + 1] = a2 * a2;
    }
}

impl Simulator {
    /// The Model Exchange states and their time derivatives ([`super::continuous`] order).
    pub fn continuous_state(&self) -> ([f64; N_STATES], [f64; N_STATES]) {
        let (mut x, mut dx) = ([0.0; N_STATES], [0.0; N_STATES]);
        let k = self.kinematics();
        let road = &self.state.road;
        let (m, cr) = (&self.mats.m, &self.mats.cr);
        for i in 0..NDOF {
            // M is diagonal: (M⁻¹Cr zr)_i = (Cr zr)_i / m_ii.
            let (mut crz, mut crzd) = (0.0, 0.0);
            for w in 0..4 {
                crz += cr[(i, w)] * road.z[w];
                crzd += cr[(i, w)] * road.zdot[w];
            }
            x[VEHICLE + i] = k.q[i];
            x[VEHICLE + NDOF + i] = k.qd[i] - crz / m[(i, i)];
            dx[VEHICLE + i] = k.qd[i];
            dx[VEHICLE + NDOF + i] = k.qdd[i] - crzd / m[(i, i)];
        }
        x[DISTANCE] = self.distance_at(self.state.n);
        dx[DISTANCE] = self.car.speed;
        if let Some(c) = self.comfort.as_ref().map(super::SampledMeter::comfort) {
            let r = FILTER..FILTER + METER_STATES;
            meter_state(c, self.state.a_w, &mut x[r.clone()], &mut dx[r]);
        }
        if let Some(axes) = self.seat_axes_meter() {
            for (k, m) in axes.meters().into_iter().enumerate() {
                let r = axis_states(k);
                meter_state(m, m.weighted(), &mut x[r.clone()], &mut dx[r]);
            }
        }
        (x, dx)
    }
}

#[cfg(test)]
mod tests {
    use crate::sim::continuous::{ContinuousCar, FILTER, N_STATES, VEHICLE};
    use crate::sim::{SimConfig, Simulator};

    /// After a run on the built-in road the Co-Simulation's states give the Model Exchange
    /// right-hand side: the vehicle rows of f(x) equal the solver's rates to its own accuracy,
    /// the filter's analogue output C z + D a equals the meter's a_w and the recovered filter
    /// input is the solver's seat acceleration.
    #[test]
    fn co_simulation_state_fits_the_model_exchange_equations() {
        let cfg = SimConfig::default();
        let mut sim = Simulator::new(cfg.clone()).unwrap();
        sim.advance(2.0).unwrap();
        let (x, dx) = sim.continuous_state();
        let mut car = ContinuousCar::new(&cfg).unwrap();
        car.set_speed(sim.speed()).unwrap();
        let mut f = [0.0; N_STATES];
        car.derivatives(&x, &mut f);
        let scale = dx[VEHICLE..VEHICLE + 16]
            .iter()
            .fold(0.0f64, |a, v| a.max(v.abs()));
        for i in VEHICLE..VEHICLE + 16 {
            assert!(
                (f[i] - dx[i]).abs() <= 2e-3 * scale,
                "state {i}: f = {} vs solver {}",
                f[i],
                dx[i]
            );
        }
        let aw = car.weighted_acceleration(&x);
        let a_w = sim.weighted_seat_acceleration();
        assert!(
            (aw - a_w).abs() <= 0.05 * a_w.abs().max(0.01),
            "{aw} vs {a_w}"
        );
        assert!(x[FILTER..FILTER + 8].iter().any(|z| z.abs() > 1e-3));
        assert!(dx[FILTER..FILTER + 8].iter().any(|z| z.abs() > 1e-3));
        assert_eq!(x[crate::sim::continuous::DISTANCE], sim.distance());
    }

    /// With the seat axes the four meters' recovered states give Model Exchange's filter rates:
    /// the rate of each E (a_w² of the analogue filter at the recovered state) is the digital
    /// meter's a_w² to 10 %, and E and D are measured.
    #[test]
    fn co_simulation_axis_states_fit_the_model_exchange_equations() {
        use crate::sim::continuous::{axis_states, AXIS_METER_STATES, N_AXIS_METERS};
        let cfg = SimConfig::default();
        let mut sim = Simulator::new(cfg.clone()).unwrap();
        sim.enable_seat_axes().unwrap();
        sim.advance(2.0).unwrap();
        let (x, dx) = sim.continuous_state();
        let mut car = ContinuousCar::new(&cfg).unwrap();
        car.enable_seat_axes();
        car.start(0.0);
        car.set_speed(sim.speed()).unwrap();
        let mut f = [0.0; N_STATES];
        car.derivatives(&x, &mut f);
        for k in 0..N_AXIS_METERS {
            let r = axis_states(k);
            let e = r.start + AXIS_METER_STATES - 2;
            assert!(dx[e] > 0.0, "meter {k} measured");
            assert!(
                (f[e] - dx[e]).abs() <= 0.1 * dx[e].max(1e-2),
                "meter {k}: {} vs {}",
                f[e],
                dx[e]
            );
            assert!(x[e] > 0.0 && x[e + 1] > 0.0, "meter {k}: E and D");
        }
    }
}
