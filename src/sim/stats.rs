//! Statistics of a few signals over every internal step, without the full outputs.
//!
//! A report of four r.m.s. values needs four numbers per step, not the 24 kinematic outputs and
//! the derived signals of [`super::Outputs`]: [`Simulator::kinematic`] evaluates one element of
//! [q; q'; q''] (one 24-term row in the solvers' modal forms), and [`Comparison`] steps one or
//! several simulators in lockstep over the same internal grid, accumulating per signal the
//! r.m.s. and peak of each run and, against a reference run, the largest absolute difference.
//!
//! The statistics cover the internal grid points t_1 … t_n (every step after the initial
//! equilibrium), whatever the host's reporting interval: decimating the output does not change
//! an r.m.s. or a deviation.

use super::{SimError, Simulator, SpeedProfile};
use crate::model::matrices::NDOF;
use crate::model::Dof;
use crate::solver::{Integrator, Probes};

/// One signal followed by the statistics: an element of the kinematics [q; q'; q''].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Signal(usize);

impl Signal {
    /// Displacement (m or rad) of `dof`.
    pub const fn displacement(dof: Dof) -> Self {
        Self(dof as usize)
    }

    /// Velocity of `dof`.
    pub const fn velocity(dof: Dof) -> Self {
        Self(NDOF + dof as usize)
    }

    /// Acceleration of `dof`.
    pub const fn acceleration(dof: Dof) -> Self {
        Self(2 * NDOF + dof as usize)
    }

    /// The signals the paper compares between integrators (Figure 2): seat and body displacement,
    /// seat and body acceleration.
    pub const PAPER: [Signal; 4] = [
        Self::displacement(Dof::Seat),
        Self::displacement(Dof::Body),
        Self::acceleration(Dof::Seat),
        Self::acceleration(Dof::Body),
    ];

    /// Index into [q; q'; q''] (0..24).
    pub const fn index(self) -> usize {
        self.0
    }
}

/// Running count, r.m.s. and peak of one signal.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Running {
    count: u64,
    sum_sq: f64,
    peak: f64,
}

impl Running {
    /// Adds one sample.
    #[inline]
    pub fn push(&mut self, x: f64) {
        self.count += 1;
        self.sum_sq += x * x;
        // A plain compare instead of f64::max (which blends NaN): the same value, NaN ignored
        // either way.
        if x.abs() > self.peak {
            self.peak = x.abs();
        }
    }

    /// Samples so far.
    pub fn count(&self) -> u64 {
        self.count
    }

    /// Root mean square of the samples; `None` before the first one (no made-up 0).
    pub fn rms(&self) -> Option<f64> {
        (self.count > 0).then(|| (self.sum_sq / self.count as f64).sqrt())
    }

    /// Largest |sample| (0 before the first one).
    pub fn peak(&self) -> f64 {
        self.peak
    }
}

impl Simulator {
    /// Element `signal` of the kinematics at the current grid point, computed alone (bit for bit
    /// the value of [`Simulator::kinematics`]).
    #[inline]
    pub fn kinematic(&self, signal: Signal) -> f64 {
        match &self.coupled {
            None if self.at_rest() => self.rest.element(signal.index()),
            None => self.solver.kinematic(signal.index()),
            Some(_) => self.solver.kinematics().element(signal.index()),
        }
    }

    /// [`Simulator::kinematic`] for several signals at once (one pass over the solver's state).
    #[inline(always)]
    pub fn kinematic_set<const K: usize>(&self, signals: [Signal; K]) -> [f64; K] {
        let mut idx = [0; K];
        for k in 0..K {
            idx[k] = signals[k].index();
        }
        match &self.coupled {
            // A standing car is not stepped: its kinematics are the static equilibrium.
            None if self.at_rest() => idx.map(|i| self.rest.element(i)),
            None => self.solver.kinematic_set(idx),
            Some(_) => {
                let k = self.solver.kinematics();
                idx.map(|i| k.element(i))
            }
        }
    }
}

/// Several runs on one grid (same step, same start), stepped together, with per-signal statistics
/// over every internal step and the deviation of each run from a reference run.
///
/// `N` signals per run, fixed at compile time so that the per-step work is straight-line code.
pub struct Comparison<const N: usize> {
    sims: Vec<Simulator>,
    signals: [Signal; N],
    reference: usize,
    /// Per run, per signal.
    stats: Vec<[Running; N]>,
    /// Per run, per signal: largest |value − reference value|.
    max_dev: Vec<[f64; N]>,
    /// Current values per run.
    values: Vec<[f64; N]>,
    /// Speed along the drive, when not constant.
    profile: Option<SpeedProfile>,
}

impl<const N: usize> Comparison<N> {
    /// Compares `sims` on `signals` against `sims[reference]`. The runs must share the internal
    /// step and grid start and have the built-in seat and tires (the coupled runs' force inputs
    /// are set per communication step by a host, not here).
    pub fn new(
        sims: Vec<Simulator>,
        signals: [Signal; N],
        reference: usize,
    ) -> Result<Self, SimError> {
        let first = sims
            .first()
            .ok_or_else(|| SimError::Invalid("a comparison needs at least one simulator".into()))?;
        if reference >= sims.len() {
            return Err(SimError::Invalid(format!(
                "reference run {reference} does not exist ({} runs)",
                sims.len()
            )));
        }
        let (h, t0) = (first.config().step, first.state.t0);
        for s in &sims {
            if s.config().step != h || s.state.t0 != t0 || s.state.n != first.state.n {
                return Err(SimError::Invalid(
                    "compared runs must share the internal step and the grid".into(),
                ));
            }
            if s.coupled.is_some() {
                return Err(SimError::Invalid(
                    "compared runs must have the built-in seat and tires".into(),
                ));
            }
        }
        let nr = sims.len();
        Ok(Self {
            stats: vec![[Running::default(); N]; nr],
            max_dev: vec![[0.0; N]; nr],
            values: vec![[0.0; N]; nr],
            signals,
            reference,
            sims,
            profile: None,
        })
    }

    /// Drives every run with `profile` from now on (see [`Simulator::advance_driven`]); `None`
    /// holds the speed.
    pub fn set_speed_profile(&mut self, profile: Option<SpeedProfile>) {
        self.profile = profile;
    }

    /// The runs.
    pub fn simulators(&self) -> &[Simulator] {
        &self.sims
    }

    /// The signals followed.
    pub fn signals(&self) -> &[Signal; N] {
        &self.signals
    }

    /// Index of the reference run.
    pub fn reference(&self) -> usize {
        self.reference
    }

    /// Steps every run over each internal grid point up to `t_end` (s) (the grid rule of
    /// [`Simulator::advance`]), updating the statistics at each; the runs' communication time
    /// becomes `t_end`, so [`Simulator::outputs`] gives the outputs there. On error nothing
    /// changes.
    ///
    /// With a speed profile or a measured road every step goes through
    /// [`Simulator::advance_driven`]'s checks; an error there (the end of a measured road) stops
    /// the runs at the step reached.
    pub fn advance(&mut self, t_end: f64) -> Result<(), SimError> {
        let n_end = checked_grid_end(&self.sims[0], t_end)?;
        let signals = self.signals;
        let mut idx = [0; N];
        for k in 0..N {
            idx[k] = signals[k].index();
        }
        // With the seat's q'' among the signals, the step's own pass over the solver's state gives
        // them (Simulator::grid_step_with); otherwise they are asked for after the step.
        let seat = idx.iter().position(|&i| i == super::SEAT_ACCELERATION);
        let plan = Probes::new(idx);
        let step = |sim: &mut Simulator| -> [f64; N] {
            let fused = match seat {
                Some(p) => sim.grid_step_with(&plan, p),
                None => {
                    sim.grid_step();
                    None
                }
            };
            match fused {
                Some(v) => v,
                None => sim.kinematic_set(signals),
            }
        };
        let driven = self.profile.is_some() || self.sims.iter().any(|s| s.road_limit().is_some());
        if let ([sim], [stats], [values], false) = (
            &mut self.sims[..],
            &mut self.stats[..],
            &mut self.values[..],
            driven,
        ) {
            // One run: no deviations, and the values are needed only at the end.
            let steps = n_end.saturating_sub(sim.state.n);
            single_run(sim, steps, signals, seat, stats);
            if steps > 0 {
                *values = sim.kinematic_set(signals);
            }
        } else {
            while self.sims[0].state.n < n_end {
                for ((sim, stats), values) in self
                    .sims
                    .iter_mut()
                    .zip(&mut self.stats)
                    .zip(&mut self.values)
                {
                    if driven {
                        sim.driven_step(self.profile.as_ref())?;
                        *values = sim.kinematic_set(signals);
                    } else {
                        *values = step(sim);
                    }
                    for (st, v) in stats.iter_mut().zip(*values) {
                        st.push(v);
                    }
                }
                self.update_deviations();
            }
        }
        for sim in &self.sims {
            // A nonlinear run whose Newton step failed stops the comparison by name.
            sim.step_failure()?;
        }
        for sim in &mut self.sims {
            sim.state.t_comm = t_end;
        }
        Ok(())
    }

    fn update_deviations(&mut self) {
        if self.sims.len() < 2 {
            return;
        }
        let r = self.values[self.reference];
        for (dev, values) in self.max_dev.iter_mut().zip(&self.values) {
            for ((d, v), r) in dev.iter_mut().zip(values).zip(r) {
                *d = d.max((v - r).abs());
            }
        }
    }

    /// The signals' values of run `run` at the current grid point (zeros before the first step).
    pub fn values(&self, run: usize) -> &[f64; N] {
        &self.values[run]
    }

    /// Statistics of run `run`, per signal.
    pub fn stats(&self, run: usize) -> &[Running; N] {
        &self.stats[run]
    }

    /// Largest |value − reference value| of run `run` over the steps so far, per signal.
    pub fn max_abs_deviation(&self, run: usize) -> &[f64; N] {
        &self.max_dev[run]
    }

    /// [`Self::max_abs_deviation`] relative to the reference run's r.m.s., per signal (0 where
    /// the deviation is 0); `None` before the first step or when a signal deviates from a
    /// reference that is identically zero (no ratio exists).
    pub fn relative_deviation(&self, run: usize) -> Option<[f64; N]> {
        let mut out = [0.0; N];
        for ((o, d), r) in out
            .iter_mut()
            .zip(&self.max_dev[run])
            .zip(&self.stats[self.reference])
        {
            // No deviation is exact agreement, whatever the reference's r.m.s. (a standing car).
            *o = if *d == 0.0 {
                0.0
            } else {
                d / r.rms().filter(|&x| x > 0.0)?
            };
        }
        Some(out)
    }
}

/// `steps` grid steps of one run with the statistics of `signals` (`seat`: the position of the
/// seat's q'' among them, if it is one); compiled for baseline x86-64 and with AVX like
/// `sim::grid_steps`.
#[multiversion::multiversion(targets("x86_64+avx"))]
fn single_run<const N: usize>(
    sim: &mut Simulator,
    steps: u64,
    signals: [Signal; N],
    seat: Option<usize>,
    stats: &mut [Running; N],
) {
    let mut idx = [0; N];
    for k in 0..N {
        idx[k] = signals[k].index();
    }
    let plan = Probes::new(idx);
    for _ in 0..steps {
        let fused = match seat {
            Some(p) => sim.grid_step_with(&plan, p),
            None => {
                sim.grid_step();
                None
            }
        };
        let v = match fused {
            Some(v) => v,
            None => sim.kinematic_set(signals),
        };
        for k in 0..N {
            stats[k].push(v[k]);
        }
    }
}

/// The grid end of [`Simulator::advance`] for `t_end`, after its check of the target.
pub(super) fn checked_grid_end(sim: &Simulator, t_end: f64) -> Result<u64, SimError> {
    let (h, t0, t) = (sim.config().step, sim.state.t0, sim.state.t_comm);
    if !t_end.is_finite() || t_end < t - super::GRID_TOL * h.max(t.abs()) {
        return Err(SimError::Invalid(format!(
            "cannot advance to t = {t_end} s from t = {t} s: the target must be finite and not earlier"
        )));
    }
    Ok(grid_end(t_end, t0, h))
}

/// The last grid index n with t0 + n h <= t_end, within the relative tolerance of
/// [`Simulator::advance`] (so both take the same steps).
fn grid_end(t_end: f64, t0: f64, h: f64) -> u64 {
    let n = (((t_end - t0) / h) * (1.0 + super::GRID_TOL) + super::GRID_TOL).floor();
    if n < 0.0 {
        0
    } else {
        n as u64
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::{RoadClass, RoadSpec};
    use crate::sim::{RoadSource, SimConfig};
    use crate::solver::SolverKind;

    fn sim(kind: SolverKind) -> Simulator {
        Simulator::new(SimConfig {
            solver: kind,
            road: RoadSource::Builtin(RoadSpec::iso8608(RoadClass::E, 3)),
            ..SimConfig::default()
        })
        .unwrap()
    }

    #[test]
    fn running_rms_and_peak() {
        let mut r = Running::default();
        assert_eq!(r.rms(), None);
        for x in [3.0, -4.0] {
            r.push(x);
        }
        assert_eq!(r.count(), 2);
        assert!((r.rms().unwrap() - 12.5f64.sqrt()).abs() < 1e-15);
        assert_eq!(r.peak(), 4.0);
    }

    /// The comparison takes the simulator's own steps and its statistics are those of the full
    /// outputs sampled at every grid point, computed independently here.
    #[test]
    fn statistics_equal_those_of_the_full_outputs_at_every_step() {
        let kinds = [
            SolverKind::StateSpace,
            SolverKind::newmark_default(),
            SolverKind::CentralDifference,
        ];
        let mut cmp = Comparison::new(kinds.map(sim).to_vec(), Signal::PAPER, 0).unwrap();
        let mut refs: Vec<Simulator> = kinds.map(sim).to_vec();
        let (mut sumsq, mut dev) = ([[0.0f64; 4]; 3], [[0.0f64; 4]; 3]);
        let n = 2000;
        for k in 1..=n {
            let t = k as f64 * 1e-3;
            let mut v = [[0.0; 4]; 3];
            for (i, s) in refs.iter_mut().enumerate() {
                s.advance(t).unwrap();
                let o = s.outputs();
                v[i] = [o.seat_z, o.body_z, o.seat_a, o.body_a];
            }
            for i in 0..3 {
                for j in 0..4 {
                    sumsq[i][j] += v[i][j] * v[i][j];
                    dev[i][j] = dev[i][j].max((v[i][j] - v[0][j]).abs());
                }
            }
        }
        // Uneven reporting times: the statistics still cover every grid point.
        for t in [0.0005, 0.7, 0.7, 1.2345, 2.0] {
            cmp.advance(t).unwrap();
        }
        for i in 0..3 {
            assert_eq!(cmp.simulators()[i].grid_steps(), n);
            let st = cmp.stats(i);
            for j in 0..4 {
                assert_eq!(st[j].count(), n);
                let rms = (sumsq[i][j] / n as f64).sqrt();
                assert!(rms > 0.0);
                assert!((st[j].rms().unwrap() - rms).abs() <= 1e-12 * rms, "{i} {j}");
                assert_eq!(cmp.max_abs_deviation(i)[j], dev[i][j], "{i} {j}");
            }
            assert_eq!(cmp.values(i)[2], refs[i].outputs().seat_a);
        }
        assert!(cmp.max_abs_deviation(0).iter().all(|&d| d == 0.0));
        let rel = cmp.relative_deviation(1).unwrap();
        let rms0 = cmp.stats(0)[3].rms().unwrap();
        assert_eq!(rel[3], dev[1][3] / rms0);
        assert!(rel.iter().all(|&r| r > 0.0 && r < 0.05), "{rel:?}");
    }

    #[test]
    fn grid_rule_matches_the_simulator() {
        for t in [
            0.0,
            1e-3,
            0.0015,
            0.1,
            0.3,
            1.0 / 3.0,
            7.0,
            3599.999,
            3600.0,
        ] {
            let mut s = sim(SolverKind::StateSpace);
            s.advance(t).unwrap();
            assert_eq!(grid_end(t, 0.0, 1e-3), s.grid_steps(), "t = {t}");
        }
    }

    #[test]
    fn refuses_bad_comparisons_and_targets() {
        assert!(Comparison::new(vec![], Signal::PAPER, 0).is_err());
        assert!(Comparison::new(vec![sim(SolverKind::StateSpace)], Signal::PAPER, 1).is_err());
        let coarse = Simulator::new(SimConfig {
            step: 2e-3,
            ..SimConfig::default()
        })
        .unwrap();
        let e = Comparison::new(vec![sim(SolverKind::StateSpace), coarse], Signal::PAPER, 0);
        assert!(e.is_err());
        let mut c = Comparison::new(vec![sim(SolverKind::StateSpace)], Signal::PAPER, 0).unwrap();
        c.advance(0.5).unwrap();
        assert!(c.advance(0.2).is_err());
        assert!(c.advance(f64::NAN).is_err());
        assert_eq!(c.simulators()[0].grid_steps(), 500);
    }
}
