//! Whether the internal step resolves the vehicle's modes and the road (a warning, not an error:
//! the run is valid, its accuracy is what the step allows).

use crate::solver::SolverKind;

/// Largest h f_max without a warning for Newmark and central differences, f_max the fastest
/// mode: 10 steps per period. There Newmark's period error (ω h)² / 12 is 3.3 % for that mode;
/// on the paper's case (class E, 10 m/s) aw is then within about 3 % of the converged value
/// (h = 10 ms: Newmark −3.1 %, central differences +2.1 %; h = 5 ms: −0.75 %, +0.58 %). The
/// state-space form is exact for its input at any h, so this does not apply to it.
pub const MAX_STEPS_FRACTION: f64 = 0.1;

/// Largest h f_road without a warning for any solver, f_road = n_max |v| the highest road
/// frequency: the Nyquist limit of the road samples the solvers see (above it the road aliases).
pub const MAX_ROAD_FRACTION: f64 = 0.5;

/// A warning when step `h` is too coarse for `solver` to resolve the fastest mode `f_max_hz`, or
/// for the road samples to hold its frequencies up to `road_f_max_hz` (0: no built-in road);
/// `None` when it resolves both.
pub fn resolution_warning(
    solver: SolverKind,
    h: f64,
    f_max_hz: f64,
    road_f_max_hz: f64,
) -> Option<String> {
    let mut why = Vec::new();
    let mut limit = f64::INFINITY;
    if !solver.info().exact && h * f_max_hz > MAX_STEPS_FRACTION {
        why.push(format!(
            "{} resolves the vehicle's fastest mode ({f_max_hz:.3} Hz) with only {:.1} steps per \
             period (at least {:.0} needed)",
            solver.name(),
            1.0 / (h * f_max_hz),
            1.0 / MAX_STEPS_FRACTION
        ));
        limit = limit.min(MAX_STEPS_FRACTION / f_max_hz);
    }
    if h * road_f_max_hz > MAX_ROAD_FRACTION {
        why.push(format!(
            "the road's content up to {road_f_max_hz:.3} Hz (road.n_max x |speed|) is sampled \
             {:.2} times per period and aliases (at least 2 needed)",
            1.0 / (h * road_f_max_hz)
        ));
        limit = limit.min(MAX_ROAD_FRACTION / road_f_max_hz);
    }
    (!why.is_empty()).then(|| {
        format!(
            "solver.step = {h} s is too coarse: {}; the motion and the comfort metrics can be far \
             off; use solver.step <= {limit:.3e} s",
            why.join("; ")
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_papers_step_warns_and_1_ms_does_not() {
        let nm = SolverKind::newmark_default();
        let w = resolution_warning(nm, 0.08825, 13.18, 28.3).unwrap();
        assert!(
            w.contains("solver.step = 0.08825") && w.contains("newmark"),
            "{w}"
        );
        assert!(resolution_warning(nm, 1e-3, 13.18, 28.3).is_none());
        assert!(resolution_warning(nm, 5e-3, 13.18, 28.3).is_none());
        assert!(resolution_warning(nm, 0.01, 13.18, 28.3).is_some());
        // The state-space form is exact for its input: only the road's sampling matters.
        assert!(resolution_warning(SolverKind::StateSpace, 0.01, 13.18, 28.3).is_none());
        let w = resolution_warning(SolverKind::StateSpace, 0.08825, 13.18, 28.3).unwrap();
        assert!(w.contains("road") && !w.contains("fastest mode"), "{w}");
    }
}
