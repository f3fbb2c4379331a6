//! The nonlinear seat and suspension elements in continuous time (Model Exchange,
//! docs/domain.md 6b): their remainder over the linear matrices as an acceleration, its exact
//! tangent for the Jacobian, the static equilibrium they start from and the event indicators
//! where their force laws switch. No FMI types.
//!
//! Eq. 6 with the elements reads M q'' + C q' + K q = Kr zr + Cr zr' + R(q, q'), R the
//! remainder of [`CarElements::remainder`]. In the states x = [q; q' − M⁻¹Cr zr] of eq. 10 the
//! second block gains M⁻¹ R, and the Jacobian gains −M⁻¹ (S dq + D dq') with S, D the
//! remainder's stiffness and damping and dq' = dx₂ + M⁻¹Cr dzr.

use crate::model::elements::{CarElements, SWITCH_SLOTS};
use crate::model::matrices::{Mat8, Vec8, NWHEEL};
use crate::model::VehicleParams;

/// Event indicators of the elements: [`SWITCH_SLOTS`] for each of the seat, FR, FL, RR, RL.
pub const N_ELEMENT_INDICATORS: usize = (1 + NWHEEL) * SWITCH_SLOTS;

/// Newton iterations the static equilibrium may take (piecewise-linear laws end in a few).
const EQUILIBRIUM_ITERATIONS: usize = 60;

/// A nonlinear car's elements with the inverse masses that turn their forces into accelerations.
#[derive(Clone, Debug)]
pub struct ContinuousElements {
    elements: CarElements,
    /// M⁻¹ (diagonal).
    minv: Vec8,
}

impl ContinuousElements {
    /// The elements of `p` with inverse masses `minv`; `None` for the paper's linear car, whose
    /// matrices are the whole model (so its right-hand side stays bit for bit).
    pub fn new(p: &VehicleParams, minv: Vec8) -> Option<Self> {
        let elements = CarElements::new(p);
        (!elements.is_linear()).then_some(Self { elements, minv })
    }

    /// The elements.
    pub fn elements(&self) -> &CarElements {
        &self.elements
    }

    /// M⁻¹ R(q, q'): what the elements add to q'' (and to the rate of x₂).
    #[inline]
    pub fn acceleration(&self, q: &Vec8, qd: &Vec8) -> Vec8 {
        self.elements
            .remainder(q, qd)
            .force
            .component_mul(&self.minv)
    }

    /// The change of [`Self::acceleration`] along (dq, dq'): −M⁻¹ (S dq + D dq'), exact where
    /// the laws are smooth (between events).
    pub fn tangent(&self, q: &Vec8, qd: &Vec8, dq: &Vec8, dqd: &Vec8) -> Vec8 {
        let r = self.elements.remainder(q, qd);
        -(r.stiffness * dq + r.damping * dqd).component_mul(&self.minv)
    }

    /// The static equilibrium K q − R(q, 0) = `load` (= Kr zr), by Newton's method on the
    /// tangent K + S from `q` (the linear equilibrium), halving a step that does not reduce the
    /// residual. The elements are passive (their slopes are not negative), so K + S is positive
    /// definite and the equilibrium unique; a piecewise-linear law converges once the active
    /// pieces are found. Returns the iterate with the smallest residual.
    pub fn equilibrium(&self, k: &Mat8, load: &Vec8, mut q: Vec8) -> Vec8 {
        let zero = Vec8::zeros();
        let residual = |q: &Vec8| k * q - self.elements.remainder(q, &zero).force - load;
        let scale = load.norm() + (k * q).norm() + 1.0;
        let mut g = residual(&q);
        for _ in 0..EQUILIBRIUM_ITERATIONS {
            if g.norm() <= 1e-13 * scale {
                break;
            }
            let tangent: Mat8 = k + self.elements.remainder(&q, &zero).stiffness;
            let Some(step) = tangent.lu().solve(&g) else {
                break;
            };
            let mut t = 1.0;
            loop {
                let next = q - step * t;
                let gn = residual(&next);
                if gn.norm() < g.norm() || t < 1e-6 {
                    if gn.norm() < g.norm() {
                        (q, g) = (next, gn);
                    }
                    break;
                }
                t *= 0.5;
            }
            if t < 1e-6 {
                break;
            }
        }
        q
    }
}

/// The elements' event indicators at (q, q') into `out` ([`N_ELEMENT_INDICATORS`]): element e's
/// switching slots ([`crate::model::elements::ElementLaw::switch_slots`]) at e ×
/// [`SWITCH_SLOTS`], seat, FR, FL, RR, RL; all [`crate::model::elements::UNUSED_SWITCH`] for a
/// linear car (`None`).
pub fn indicators(elements: Option<&CarElements>, q: &Vec8, qd: &Vec8, out: &mut [f64]) {
    let Some(e) = elements else {
        out.fill(crate::model::elements::UNUSED_SWITCH);
        return;
    };
    let mut slots = [0.0; SWITCH_SLOTS];
    for (i, (s, v)) in e.elongations(q, qd).into_iter().enumerate() {
        e.laws[i].switch_slots(s, v, &mut slots);
        out[i * SWITCH_SLOTS..(i + 1) * SWITCH_SLOTS].copy_from_slice(&slots);
    }
}

/// [`indicators`] of vehicle `p` at (q, q') (for a state the Co-Simulation solvers hold).
pub fn indicators_of(p: &VehicleParams, q: &Vec8, qd: &Vec8, out: &mut [f64]) {
    let e = CarElements::new(p);
    indicators((!e.is_linear()).then_some(&e), q, qd, out);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::elements::{ElementLaw, Site, Stop, DAMPER_SLOT, UNUSED_SWITCH};

    #[test]
    fn a_stop_indicator_is_positive_exactly_where_the_stop_pushes() {
        let site = Site {
            bump_stop: Stop {
                gap: 0.02,
                k: 1e5,
                c: 2000.0,
            },
            rebound_stop: Stop {
                gap: 0.03,
                k: 1e5,
                c: 3000.0,
            },
            ..Site::default()
        };
        let law = ElementLaw::new(&site, 0.0, 0.0);
        let mut z = [0.0; SWITCH_SLOTS];
        for s in [-0.05, -0.025, -0.0201, -0.01, 0.0, 0.031, 0.04] {
            for v in [-2.0, -0.3, -0.01, 0.0, 0.01, 0.3, 2.0] {
                law.switch_slots(s, v, &mut z);
                let f = law.tension(s, v).f;
                assert_eq!(z[0] > 0.0, f < 0.0, "bump at s = {s}, v = {v}: {z:?}, {f}");
                assert_eq!(
                    z[1] > 0.0,
                    f > 0.0,
                    "rebound at s = {s}, v = {v}: {z:?}, {f}"
                );
            }
        }
        assert!(z[DAMPER_SLOT..].iter().all(|&x| x == UNUSED_SWITCH));
    }

    #[test]
    fn the_linear_car_has_no_elements_and_constant_indicators() {
        let p = VehicleParams::default();
        assert!(ContinuousElements::new(&p, Vec8::repeat(1.0)).is_none());
        let mut out = [0.0; N_ELEMENT_INDICATORS];
        indicators(None, &Vec8::repeat(0.3), &Vec8::repeat(-1.0), &mut out);
        assert!(out.iter().all(|&x| x == UNUSED_SWITCH));
    }

    #[test]
    fn the_equilibrium_balances_the_static_load_with_a_stop_engaged() {
        let mut p = VehicleParams::default();
        p.elements.front.bump_stop = Stop {
            gap: 0.002,
            k: 2e5,
            c: 0.0,
        };
        p.elements.seat.spring_points = 3.0;
        p.elements.seat.spring_x[..3].copy_from_slice(&[-0.1, 0.0, 0.1]);
        p.elements.seat.spring_f[..3].copy_from_slice(&[-8000.0, 0.0, 2000.0]);
        let m = crate::model::Matrices::assemble(&p);
        let e = ContinuousElements::new(&p, m.mass_diagonal().map(|x| 1.0 / x)).unwrap();
        // A load that pushes the body down far enough to close the front stops.
        let load = Vec8::from_fn(|i, _| if i == 1 { -3e4 } else { 0.0 });
        let q0 = m.k.lu().solve(&load).unwrap();
        let q = e.equilibrium(&m.k, &load, q0);
        let r = m.k * q - e.elements.remainder(&q, &Vec8::zeros()).force - load;
        assert!(r.norm() < 1e-8 * load.norm(), "residual {r}");
        let s = e.elements.elongations(&q, &Vec8::zeros());
        assert!(s[1].0 < -0.002, "the front stop is engaged: s = {}", s[1].0);
        assert!((q - q0).norm() > 1e-4, "the stop moved the equilibrium");
    }
}
