//! sim::SolverComparison, the analysis behind `fullcar simulate` and the paper's Figure 2: the
//! three integrators on one road, the state-space solution as reference.

use fullcar::paper::STEP_S;
use fullcar::road::{RoadClass, RoadSpec};
use fullcar::sim::{RoadSource, SimConfig, SolverComparison};
use fullcar::solver::SolverKind;

fn base(step: f64) -> SimConfig {
    SimConfig {
        step,
        road: RoadSource::Builtin(RoadSpec::iso8608(RoadClass::E, 3)),
        ..SimConfig::default()
    }
}

fn all() -> [SolverKind; 3] {
    [
        SolverKind::newmark_default(),
        SolverKind::CentralDifference,
        SolverKind::StateSpace,
    ]
}

#[test]
fn three_solvers_at_1_ms_agree_with_the_state_space_reference() {
    let mut c = SolverComparison::new(&base(1e-3), &all(), 20.0).unwrap();
    assert_eq!(c.running_names(), ["newmark", "cfd", "state-space"]);
    assert_eq!(c.reference(), Some(SolverKind::StateSpace));
    c.comparison_mut().advance(2.0).unwrap();
    let r = c.results();
    assert_eq!(r.len(), 3);
    // The reference has r.m.s. but no deviation from itself.
    assert!(r[2].rms.is_some() && r[2].max_abs_deviation.is_none());
    let mut largest: f64 = 0.0;
    for m in &r[..2] {
        assert!(m.refused.is_none());
        let rel = m.relative_deviation.unwrap();
        let dev = m.max_abs_deviation.unwrap();
        for s in 0..4 {
            // Each deviation is the max |difference| over the reference r.m.s.
            let expect = dev[s] / r[2].rms.unwrap()[s];
            assert!((rel[s] - expect).abs() <= 1e-12 * expect, "{rel:?} {dev:?}");
            // At h = 1 ms both second-order methods follow the exact solution closely (the
            // paper's Figure 2: the curves coincide).
            assert!(rel[s] > 0.0 && rel[s] < 0.1, "{:?} {rel:?}", m.kind);
            largest = largest.max(rel[s]);
        }
    }
    assert_eq!(c.largest_relative_deviation(), Some(largest));
    assert!(c.cfd_max_step() > 1e-3 && c.cfd_max_step() < STEP_S);
}

#[test]
fn central_differences_are_refused_at_the_papers_step_and_named_with_the_reason() {
    // Paper section 3.2: h = 0.08825 s, above the central-difference stability limit.
    let mut c = SolverComparison::new(&base(STEP_S), &all(), 20.0).unwrap();
    assert_eq!(c.running_names(), ["newmark", "state-space"]);
    assert_eq!(c.reference(), Some(SolverKind::StateSpace));
    assert!(!c.warnings().is_empty(), "the coarse step is warned about");
    c.comparison_mut().advance(5.0).unwrap();
    let r = c.results();
    let why = r[1].refused.as_deref().unwrap();
    assert!(
        why.contains("0.08825") && why.contains("stability limit"),
        "{why}"
    );
    assert!(r[1].rms.is_none() && r[1].relative_deviation.is_none());
    assert!(r[0].relative_deviation.is_some());
}

#[test]
fn one_solver_has_no_reference_and_no_deviation() {
    let mut c = SolverComparison::new(&base(1e-3), &[SolverKind::StateSpace], 20.0).unwrap();
    assert_eq!(c.reference(), None);
    c.comparison_mut().advance(0.5).unwrap();
    let r = c.results();
    assert!(r[0].rms.unwrap().iter().all(|x| *x > 0.0));
    assert!(r[0].max_abs_deviation.is_none());
    assert_eq!(c.largest_relative_deviation(), None);
}

#[test]
fn no_result_before_the_first_step() {
    let c = SolverComparison::new(&base(1e-3), &all(), 20.0).unwrap();
    assert!(c.results().iter().all(|m| m.rms.is_none()));
}

#[test]
fn all_refused_gives_each_reason_once() {
    let kinds = [SolverKind::CentralDifference, SolverKind::CentralDifference];
    let e = SolverComparison::new(&base(STEP_S), &kinds, 20.0)
        .err()
        .unwrap()
        .to_string();
    assert!(e.contains("stability limit"), "{e}");
    assert_eq!(
        e.matches("exceeds the central difference").count(),
        1,
        "one reason once: {e}"
    );
    assert!(SolverComparison::new(&base(1e-3), &[], 20.0).is_err());
}
