//! The simulator's side of the nonlinear elements (docs/domain.md section 6): which elements a
//! run integrates, the solver that integrates them ([`crate::solver::Nonlinear`]: Newmark or
//! central differences; the state-space solution is exact for the linear car only and refuses
//! them), central differences' step limit at the elements' stiffest, and a failed Newton step as
//! an error.

use super::coupling::{coupled_matrices, Coupling, Port};
use super::{SimConfig, SimError};
use crate::model::elements::CarElements;
use crate::model::{Matrices, Vec8, VehicleParams};
use crate::num::Num;
use crate::solver::nonlinear::{Failure, ELEMENT_NAMES, MAX_NEWTON, NEWTON_TOL};
use crate::solver::{cfd_max_step, Nonlinear, RoadSample, Solver, SolverKind};

/// The elements a run with `coupling` integrates, or `None` when they are all linear (then the
/// matrices are the whole model). An external seat replaces the seat's element with its own
/// model, so the seat's nonlinear parameters have no part in such a run.
pub(super) fn in_use(p: &VehicleParams, coupling: Coupling) -> Option<CarElements> {
    let e = &p.elements;
    let seat = e.seat.is_linear() || coupling.seat == Port::External;
    if seat && e.front.is_linear() && e.rear.is_linear() {
        return None;
    }
    let mut elements = CarElements::new(p);
    if coupling.seat == Port::External {
        elements.rows[0] = Vec8::zeros();
    }
    Some(elements)
}

/// The car with every element at its stiffest tangent ([`crate::model::elements::ElementLaw::stiffest`]),
/// as a linear car: the configuration whose central-difference limit bounds the nonlinear one.
pub fn stiffest_car(p: &VehicleParams) -> VehicleParams {
    let e = CarElements::new(p);
    let mut s = *p;
    (s.seat_k, s.seat_c) = e.laws[0].stiffest();
    (s.front_k_susp, s.front_c_susp) = e.laws[1].stiffest();
    (s.rear_k_susp, s.rear_c_susp) = e.laws[3].stiffest();
    s.elements = Default::default();
    s
}

/// The integrator of a run whose car has the nonlinear `elements`, on the linearised matrices
/// of the run (`mats`), and central differences' stability limit at the elements' stiffest.
/// Refuses the state-space solver, and a central-difference step above that limit.
pub(super) fn solver(
    cfg: &SimConfig,
    coupling: Coupling,
    mats: &Matrices,
    elements: CarElements,
) -> Result<(Solver, f64), SimError> {
    let sites = cfg.vehicle.elements.nonlinear_sites();
    if cfg.solver == SolverKind::StateSpace {
        return Err(SimError::Invalid(format!(
            "solver = 3 (state space) is exact for the linear car only and does not integrate \
             the nonlinear elements of the {sites}: use solver = 1 (Newmark, any step) or 2 \
             (central differences), or the paper's linear elements there"
        )));
    }
    let nl = Nonlinear::new(cfg.solver, mats, elements, cfg.step)?;
    let stiff = stiffest_car(&cfg.vehicle);
    let stiff_mats = if coupling.is_builtin() {
        Matrices::assemble(&stiff)
    } else {
        coupled_matrices(&stiff, coupling)
    };
    let limit = cfd_max_step(&stiff_mats);
    if cfg.solver == SolverKind::CentralDifference && cfg.step > limit {
        return Err(SimError::Invalid(format!(
            "solver.step = {} s exceeds the central difference stability limit {} s of this car \
             with the nonlinear elements of the {sites} at their stiffest (each spring's steepest \
             segment and damper's steepest slope with its stiffer stop engaged; the linearised \
             car's limit is {} s): use solver.step <= {} s or solver = 1 (Newmark, any step)",
            Num(cfg.step),
            Num(limit),
            Num(cfd_max_step(mats)),
            Num(limit)
        )));
    }
    Ok((Solver::Nonlinear(Box::new(nl)), limit))
}

impl super::Simulator {
    /// The failed Newton step of the nonlinear elements since the last reset as an error (every
    /// stepping path returns it: [`super::Simulator::advance`], the driven steps, the
    /// comparisons), else `Ok`.
    pub(super) fn step_failure(&self) -> Result<(), SimError> {
        match self.solver.nonlinear().and_then(Nonlinear::failure) {
            Some(f) => Err(failure_error(&f, self.grid_time(), self.cfg.step)),
            None => Ok(()),
        }
    }
}

/// A failed Newton step as an error, at grid time `t_now` with step `h`.
fn failure_error(f: &Failure, t_now: f64, h: f64) -> SimError {
    let t = t_now - f.later as f64 * h;
    SimError::Invalid(format!(
        "the nonlinear elements' Newton iterations did not converge in the step to t = {} s: \
         the {} still moved by {} (m or rad) after {MAX_NEWTON} iterations (required: \
         |dq| <= {} (1 + |q|)), nor on a stop's contact with a force the contact can carry: \
         use central differences (solver = 2) or a smaller solver.step",
        Num(t),
        ELEMENT_NAMES[f.element],
        Num(f.last_correction),
        Num(NEWTON_TOL)
    ))
}

/// The static equilibrium the run starts in: the linear one `q` (K q = Kr zr + f), or with the
/// nonlinear elements the one their forces give ([`Nonlinear::static_equilibrium`]).
pub(super) fn equilibrium(solver: &Solver, q: Vec8, road: &RoadSample, f: &Vec8) -> Vec8 {
    match solver.nonlinear() {
        Some(nl) => nl.static_equilibrium(&q, road, f),
        None => q,
    }
}
