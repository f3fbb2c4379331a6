//! The paper's three time integrators (sections 2.3-2.5, eqs. 7-10) behind one trait.
//!
//! * [`Newmark`]: average acceleration (β = 1/4, γ = 1/2 by default, paper section 2.4), with the
//!   effective-stiffness inverse folded into precomputed 8×8 and 8×4 maps.
//! * [`CentralDifference`]: the explicit recursion of paper eq. 8, conditionally stable; see
//!   [`cfd_max_step`].
//! * [`StateSpace`]: x' = A x + B zr (paper eq. 10, state of [`crate::model::state_space`])
//!   discretised exactly with the matrix exponential for a road that is linear within each step
//!   (first-order hold), so its only error is the road's interpolation.
//!
//! Every solver precomputes its matrices once in `new`; `step` works on fixed-size nalgebra types
//! only and allocates nothing. [`Solver`] dispatches by `match` (no `Box`) and is `Clone`, so the
//! FMU can keep copies in state snapshots.
//!
//! # Cost per step (full car, multiply-adds; 1 MAC = 2 flops)
//!
//! Each solver's step is a linear map on a 16-vector s with road inputs at t_n and t_{n+1}; when
//! its transition matrix Φ has a safe real modal basis (Table 1 does, for all three at h = 1 ms)
//! the solver carries modal coordinates η in which Φ is eight 2×2 blocks and the input at t_{n+1}
//! is folded away (`modal_step.rs`); otherwise it runs the dense form (`kernel::Map`, column-major
//! fixed arrays) with the same results to round-off. Kinematics are built only when asked for; after
//! each step the simulator asks for the seat's q'', the four tire forces of the lift-off check and
//! any statistics signals together ([`TireRows::outputs_and_tire_forces`]: one 24-term row each,
//! one pass over the carried vector).
//!
//! | solver | modal step + seat q'' | MAC | dense fallback | MAC |
//! | --- | --- | --- | --- | --- |
//! | Newmark | 16×8 on (zr, zr')_n + blocks + 24-term row | 184 | 8×32 on [q; q'; q''; zr; zr']_{n+1} + 40 vector | ≈ 300 |
//! | central difference | 16×8 on (zr, zr')_n + blocks + 32-term row | 192 | 8×24 (eq. 8) + 24-term row + 24 vector | ≈ 240 |
//! | state space | 16×4 on zr_n + blocks + 24-term row | 120 | 16×24 (x_{n+1}) + 24-term row | ≈ 408 |
//!
//! Measured instruction counts and times per step, which depend on the machine, are in
//! docs/performance.md, written by scripts/bench_loop.py; tests/loop_budget.rs guards the counts.

/// The [`Integrator`] methods every solver implements alike from its lazily built kinematics
/// (a field `kin: OnceCell<Kinematics>`), its step (a field `h`) and its modal form, reached
/// through the solver's methods `modal_ref()` / `modal_ref_mut()` (`None` in dense form).
macro_rules! lazy_modal_integrator_methods {
    () => {
        #[inline]
        fn kinematic(&self, i: usize) -> f64 {
            super::lazy_kinematic(self.kin.get(), self.modal_ref(), i, || {
                self.kinematics().element(i)
            })
        }

        #[inline]
        fn kinematic_set<const K: usize>(&self, idx: [usize; K]) -> [f64; K] {
            super::lazy_kinematic_set(self.kin.get(), self.modal_ref(), idx, |i| self.kinematic(i))
        }

        fn step_size(&self) -> f64 {
            self.h
        }
    };
}

/// The [`TireRows`] methods every solver implements alike from its modal form (see
/// `lazy_modal_integrator_methods`).
macro_rules! modal_tire_rows {
    () => {
        fn set_tires(&mut self, kt: [f64; 4], ct: [f64; 4]) {
            if let Some(m) = self.modal_ref_mut() {
                m.set_tires(kt, ct);
            }
        }

        #[inline]
        fn tire_forces(&self) -> Option<[f64; 4]> {
            self.modal_ref()?.tire_forces()
        }

        #[inline(always)]
        fn outputs_and_tire_forces<const K: usize>(
            &self,
            idx: [usize; K],
        ) -> Option<([f64; K], [f64; 4])> {
            self.modal_ref()?.outputs_and_tire_forces(idx)
        }

        #[inline(always)]
        fn probe_values<const K: usize>(
            &self,
            plan: &super::Probes<K>,
        ) -> Option<([f64; K], [f64; 4])> {
            self.modal_ref()?.probe_values(plan)
        }
    };
}

/// The accessors of a solver that keeps its modal form in a field `modal:
/// Option<ModalRecursion<NW, NO>>` and its dense-form road in a field `road` (central differences
/// and Newmark alike).
macro_rules! modal_field_accessors {
    ($nw:literal, $no:literal) => {
        /// The road at the current time (kept in the carried vector by the modal form).
        fn current_road(&self) -> RoadSample {
            self.modal.as_ref().map_or(self.road, |m| m.road())
        }

        /// Whether the solver steps in modal coordinates (see the module docs).
        pub fn is_modal(&self) -> bool {
            self.modal.is_some()
        }

        /// The modal form, if the solver steps in it.
        fn modal_ref(&self) -> Option<&ModalRecursion<$nw, $no>> {
            self.modal.as_ref()
        }

        /// The modal form, mutable.
        fn modal_ref_mut(&mut self) -> Option<&mut ModalRecursion<$nw, $no>> {
            self.modal.as_mut()
        }
    };
}

mod central_difference;
mod dot;
mod kernel;
pub mod list;
mod modal_step;
mod newmark;
pub mod nonlinear;
mod stability;
mod state_space;

pub use central_difference::CentralDifference;
pub use list::{SolverInfo, SolverParam, SOLVERS};
pub use newmark::Newmark;
pub use nonlinear::Nonlinear;
pub use stability::{cfd_max_step, cfd_spectral_radius};
pub use state_space::StateSpace;

use crate::model::matrices::{Matrices, Vec4, Vec8, NDOF};
use crate::snapshot::{take, Snapshot, SnapshotError};

/// Road height and rate under the four wheels (FR, FL, RR, RL) at one instant.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct RoadSample {
    /// Road height zr, m.
    pub z: Vec4,
    /// Road rate zr', m/s (height rate in time, i.e. slope times speed).
    pub zdot: Vec4,
}

/// What drives one step: the road under the wheels and, optionally, generalised forces on the 8
/// DoFs (the right-hand side of eq. 6 becomes Kr zr + Cr zr' + f).
///
/// The forces are the value at the instant of the road sample; like the road they are linear in
/// time over a step (between the value stored at t_n and the one given for t_{n+1}), and every
/// solver maps them exactly as it maps the road's Kr zr + Cr zr' terms: Newmark adds f_{n+1} to
/// its effective load, central differences f_n to eq. 8's F_n, and the state-space step has the
/// input matrix extended by [0; M⁻¹] with the same first-order hold. A nonlinear force element
/// (an external tire or seat, a nonlinear damper) enters through them; linear elements stay in
/// the matrices. Without forces (`force: None`) a step is the road step alone, at its cost.
#[derive(Clone, Copy, Debug)]
pub struct Load<'a> {
    /// The road at the step's instant.
    pub road: &'a RoadSample,
    /// Generalised forces f at that instant (N, or N m for pitch and roll), or none.
    pub force: Option<&'a Vec8>,
}

impl<'a> Load<'a> {
    /// The road alone.
    #[inline(always)]
    pub fn road(road: &'a RoadSample) -> Self {
        Self { road, force: None }
    }

    /// The road and generalised forces `force` (the solver must be built by
    /// [`Solver::with_forces`]).
    #[inline(always)]
    pub fn with_force(road: &'a RoadSample, force: &'a Vec8) -> Self {
        Self {
            road,
            force: Some(force),
        }
    }
}

/// Displacement, velocity and acceleration of the 8 DoFs at one instant.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Kinematics {
    /// Generalised displacements q.
    pub q: Vec8,
    /// Generalised velocities q'.
    pub qd: Vec8,
    /// Generalised accelerations q''.
    pub qdd: Vec8,
}

impl Kinematics {
    /// Σ q² + q'² + q''² (see [`Integrator::state_norm2`]).
    pub fn norm2(&self) -> f64 {
        self.q.norm_squared() + self.qd.norm_squared() + self.qdd.norm_squared()
    }

    /// Element `i` of [q; q'; q''] (0..24).
    #[inline]
    pub fn element(&self, i: usize) -> f64 {
        match i / NDOF {
            0 => self.q[i],
            1 => self.qd[i - NDOF],
            _ => self.qdd[i - 2 * NDOF],
        }
    }
}

/// Which integrator, with its parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SolverKind {
    /// Newmark's method (paper eq. 9) with parameters β and γ.
    Newmark {
        /// β: weight of q''_{n+1} in the displacement update.
        beta: f64,
        /// γ: weight of q''_{n+1} in the velocity update.
        gamma: f64,
    },
    /// Central differences (paper eqs. 7-8).
    CentralDifference,
    /// Exact discretisation of the state-space form (paper eq. 10), first-order-hold road.
    StateSpace,
}

impl SolverKind {
    /// This solver's row of the list ([`SOLVERS`]).
    pub fn info(self) -> &'static SolverInfo {
        match self {
            Self::Newmark { .. } => &newmark::INFO,
            Self::CentralDifference => &central_difference::INFO,
            Self::StateSpace => &state_space::INFO,
        }
    }

    /// Integer code used by the FMU and CLI: 1 Newmark, 2 central difference, 3 state space.
    pub fn code(self) -> i64 {
        self.info().code
    }

    /// Short name: "newmark", "cfd" or "state-space".
    pub fn name(self) -> &'static str {
        self.info().name
    }

    /// The value of the parameter `name` of this kind (e.g. `newmark.beta`), `None` if it has none
    /// of that name.
    pub fn parameter(self, name: &str) -> Option<f64> {
        let info = self.info();
        let i = info.params.iter().position(|p| p.name == name)?;
        (info.values)(self).get(i).copied()
    }

    /// Newmark average acceleration (β = 1/4, γ = 1/2), the paper's choice after Bathe.
    pub fn newmark_default() -> Self {
        newmark::INFO.default_kind()
    }
}

/// A time integrator of paper eq. 6 driven by a [`Load`]: the road under the wheels and,
/// for a solver built by [`Solver::with_forces`], generalised forces.
///
/// # Panics
///
/// A load with forces given to a solver built without them (by [`Solver::new`], which may step
/// in modal coordinates where forces have no place) panics: the caller chose the wrong
/// constructor, and silently dropping the forces would be a wrong answer.
pub trait Integrator: Snapshot {
    /// Sets the initial conditions q, q' and the load at the current time (q'' follows from
    /// eq. 6).
    fn reset(&mut self, q: &Vec8, qd: &Vec8, load: &Load);
    /// Advances by one step h; `load` is the load at t + h (the one at t was stored).
    fn step(&mut self, load: &Load);
    /// q, q', q'' at the current time (after the last step).
    fn kinematics(&self) -> &Kinematics;
    /// `q''[dof]` at the current time, equal to `kinematics().qdd[dof]`; solvers that build their
    /// kinematics lazily (state space) compute just this one value.
    #[inline]
    fn dof_acceleration(&self, dof: usize) -> f64 {
        self.kinematics().qdd[dof]
    }
    /// Element `i` of [q; q'; q''] (0..24) at the current time, equal to
    /// `kinematics().element(i)` bit for bit; the modal forms compute just this one row (24
    /// multiply-adds instead of 576 for all 24), so a caller reporting a few signals stays cheap.
    #[inline]
    fn kinematic(&self, i: usize) -> f64 {
        self.kinematics().element(i)
    }
    /// Elements `idx` of [q; q'; q''], each equal to [`Integrator::kinematic`]; the modal forms
    /// read their carried vector once for all of them.
    #[inline]
    fn kinematic_set<const K: usize>(&self, idx: [usize; K]) -> [f64; K] {
        idx.map(|i| self.kinematic(i))
    }
    /// The fixed step h, s.
    fn step_size(&self) -> f64;
    /// The sum of the squares of the values the state is held in (a modal form's carried vector,
    /// else q, q', q''): finite exactly when each is finite and below 1.3e154 in magnitude, so
    /// that the kinematics and every output linear in them are finite. The divergence check
    /// after a step, without building the kinematics a modal form computes only on request.
    #[inline]
    fn state_norm2(&self) -> f64 {
        self.kinematics().norm2()
    }
}

/// Output probes a solver keeps next to its state: the dynamic forces of the linear tires (the
/// lift-off check reads them at every step) as rows on the modal form's carried vector. Not part
/// of [`Integrator`]: stepping needs none of it, and a solver without rows keeps the defaults
/// (the caller computes the forces from the kinematics).
pub trait TireRows {
    /// Prepares [`TireRows::tire_forces`] for tires of stiffness `kt` and damping `ct` (FR, FL,
    /// RR, RL); solvers without a modal form ignore it.
    fn set_tires(&mut self, kt: [f64; 4], ct: [f64; 4]) {
        let _ = (kt, ct);
    }
    /// The dynamic tire forces kt (zr − zw) + ct (zr' − zw') at the current time, one dot product
    /// per wheel, when the modal form has them ([`TireRows::set_tires`]); else `None`.
    #[inline]
    fn tire_forces(&self) -> Option<[f64; 4]> {
        None
    }
    /// Right after a step: elements `idx` of [q; q'; q''] and [`TireRows::tire_forces`]
    /// together, each bit for bit the value [`Integrator::kinematic`] and
    /// [`TireRows::tire_forces`] give, in one pass over the modal form's carried vector; `None`
    /// without a modal form with tire rows (then the caller asks for each separately).
    #[inline]
    fn outputs_and_tire_forces<const K: usize>(
        &self,
        idx: [usize; K],
    ) -> Option<([f64; K], [f64; 4])> {
        let _ = idx;
        None
    }
    /// [`TireRows::outputs_and_tire_forces`] for the signals of `plan` (the same values bit for
    /// bit), the modal forms reading the probe rows two per 4-lane operation ([`PROBE_ROWS`]).
    #[inline]
    fn probe_values<const K: usize>(&self, plan: &Probes<K>) -> Option<([f64; K], [f64; 4])> {
        self.outputs_and_tire_forces(plan.idx)
    }
}

/// The rows read after every step on the default path, in the order the modal forms keep them
/// two by two ([`Probes`]): the seat's q'' (the meter), the four tire forces FR, FL, RR, RL (the
/// lift-off check; rows 24..28 after the 24 kinematic rows), then the other statistics signals of
/// `simulate` (seat and body displacement, body q''), then pitch, roll and their q'' (the seat's
/// three-axis meters). The first five always go together; a plan reads the pairs up to its last
/// row, so a row added at the end (e.g. a further meter's input) costs nothing to the plans
/// before it and half a 4-lane multiply-add per carried entry to the plans that read it.
pub(crate) const PROBE_ROWS: [usize; 12] = [
    2 * NDOF,
    24,
    25,
    26,
    27,
    0,
    1,
    2 * NDOF + 1,
    2,
    3,
    2 * NDOF + 2,
    2 * NDOF + 3,
];

/// Pairs of [`PROBE_ROWS`] (the last one padded with a zero row when their count is odd).
pub(crate) const PROBE_QUADS: usize = PROBE_ROWS.len().div_ceil(2);

/// Where the signals `idx` (elements of [q; q'; q'']) are among [`PROBE_ROWS`] and how many pairs
/// of them a step reads: planned once before a loop of steps, so that a step only indexes.
#[derive(Clone, Copy, Debug)]
pub struct Probes<const K: usize> {
    /// The signals.
    pub(crate) idx: [usize; K],
    /// Position of each among [`PROBE_ROWS`].
    pub(crate) pos: [usize; K],
    /// Pairs read: 3 (the seat and the tires), 4 (with `simulate`'s signals), or all; 0 when a
    /// signal is not a probe row.
    pub(crate) quads: usize,
}

impl<const K: usize> Probes<K> {
    /// The plan for signals `idx`.
    pub(crate) const fn new(idx: [usize; K]) -> Self {
        let mut pos = [0; K];
        let mut quads = 3;
        let mut k = 0;
        while k < K {
            let mut p = 0;
            while p < PROBE_ROWS.len() && PROBE_ROWS[p] != idx[k] {
                p += 1;
            }
            if p == PROBE_ROWS.len() || idx[k] >= 3 * NDOF {
                return Self { idx, pos, quads: 0 };
            }
            pos[k] = p;
            if p / 2 + 1 > quads {
                quads = p / 2 + 1;
            }
            k += 1;
        }
        if quads > 4 {
            quads = PROBE_QUADS;
        }
        Self { idx, pos, quads }
    }
}

/// Any of the three integrators; dispatch by `match`, cloneable for FMU state snapshots.
///
/// The variants hold their precomputed maps inline (5-10 KiB): no `Box`, so a step is one
/// predictable branch and the maps sit next to the state in memory.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug)]
pub enum Solver {
    /// See [`Newmark`].
    Newmark(Newmark),
    /// See [`CentralDifference`].
    CentralDifference(CentralDifference),
    /// See [`StateSpace`].
    StateSpace(StateSpace),
    /// Newmark or central differences with the nonlinear elements ([`Nonlinear`]; the
    /// simulator builds it when the car has them).
    Nonlinear(Box<Nonlinear>),
}

impl Solver {
    /// Builds the chosen integrator for the model and step `h` (validated), at rest on a flat road,
    /// driven by the road alone (in modal coordinates when safe, see the module docs).
    pub fn new(kind: SolverKind, mats: &Matrices, h: f64) -> Result<Self, SolverError> {
        Ok(match kind {
            SolverKind::Newmark { beta, gamma } => {
                Self::Newmark(Newmark::new(mats, h, beta, gamma)?)
            }
            SolverKind::CentralDifference => {
                Self::CentralDifference(CentralDifference::new(mats, h)?)
            }
            SolverKind::StateSpace => Self::StateSpace(StateSpace::new(mats, h)?),
        })
    }

    /// Like [`Solver::new`], for loads with generalised forces ([`Load::with_force`]): the dense
    /// form with each solver's force maps (the modal form folds the road into its carried vector,
    /// which has no room for forces). A step without forces is the same step with f = 0.
    pub fn with_forces(kind: SolverKind, mats: &Matrices, h: f64) -> Result<Self, SolverError> {
        Ok(match kind {
            SolverKind::Newmark { beta, gamma } => {
                Self::Newmark(Newmark::with_forces(mats, h, beta, gamma)?)
            }
            SolverKind::CentralDifference => {
                Self::CentralDifference(CentralDifference::with_forces(mats, h)?)
            }
            SolverKind::StateSpace => Self::StateSpace(StateSpace::with_forces(mats, h)?),
        })
    }

    /// The kind (and parameters) of this solver.
    pub fn kind(&self) -> SolverKind {
        match self {
            Self::Newmark(s) => s.kind(),
            Self::CentralDifference(_) => SolverKind::CentralDifference,
            Self::StateSpace(_) => SolverKind::StateSpace,
            Self::Nonlinear(s) => s.kind(),
        }
    }

    /// The nonlinear integrator, if this is one.
    pub fn nonlinear(&self) -> Option<&Nonlinear> {
        match self {
            Self::Nonlinear(s) => Some(s),
            _ => None,
        }
    }
}

macro_rules! dispatch {
    ($self:expr, $s:ident => $e:expr) => {
        match $self {
            Solver::Newmark($s) => $e,
            Solver::CentralDifference($s) => $e,
            Solver::StateSpace($s) => $e,
            Solver::Nonlinear($s) => $e,
        }
    };
}

impl Integrator for Solver {
    fn reset(&mut self, q: &Vec8, qd: &Vec8, load: &Load) {
        dispatch!(self, s => s.reset(q, qd, load))
    }
    #[inline(always)]
    fn step(&mut self, load: &Load) {
        dispatch!(self, s => s.step(load))
    }
    #[inline]
    fn kinematics(&self) -> &Kinematics {
        dispatch!(self, s => s.kinematics())
    }
    #[inline]
    fn dof_acceleration(&self, dof: usize) -> f64 {
        dispatch!(self, s => s.dof_acceleration(dof))
    }
    #[inline]
    fn kinematic(&self, i: usize) -> f64 {
        dispatch!(self, s => s.kinematic(i))
    }
    #[inline]
    fn kinematic_set<const K: usize>(&self, idx: [usize; K]) -> [f64; K] {
        dispatch!(self, s => s.kinematic_set(idx))
    }
    fn step_size(&self) -> f64 {
        dispatch!(self, s => s.step_size())
    }
    #[inline]
    fn state_norm2(&self) -> f64 {
        dispatch!(self, s => s.state_norm2())
    }
}

impl TireRows for Solver {
    fn set_tires(&mut self, kt: [f64; 4], ct: [f64; 4]) {
        dispatch!(self, s => s.set_tires(kt, ct))
    }
    #[inline]
    fn tire_forces(&self) -> Option<[f64; 4]> {
        dispatch!(self, s => s.tire_forces())
    }
    #[inline(always)]
    fn outputs_and_tire_forces<const K: usize>(
        &self,
        idx: [usize; K],
    ) -> Option<([f64; K], [f64; 4])> {
        dispatch!(self, s => s.outputs_and_tire_forces(idx))
    }
    #[inline(always)]
    fn probe_values<const K: usize>(&self, plan: &Probes<K>) -> Option<([f64; K], [f64; 4])> {
        dispatch!(self, s => s.probe_values(plan))
    }
}

/// The solver's snapshot starts with its kind code and step, so a snapshot taken from another
/// solver configuration is refused instead of silently misread.
impl Snapshot for Solver {
    fn save(&self, out: &mut Vec<f64>) {
        out.push(self.kind().code() as f64);
        out.push(self.step_size());
        dispatch!(self, s => s.save(out))
    }

    fn load(&mut self, input: &mut &[f64]) -> Result<(), SnapshotError> {
        let mut rest = *input;
        let head = take(&mut rest, 2, "solver header")?;
        let (code, h) = (self.kind().code(), self.step_size());
        if head[0] != code as f64 || head[1].to_bits() != h.to_bits() {
            return Err(SnapshotError(format!(
                "solver snapshot is for kind {} with step {} s, this solver is kind {code} with step {h} s",
                head[0], head[1]
            )));
        }
        dispatch!(self, s => s.load(&mut rest))?;
        *input = rest;
        Ok(())
    }
}

/// An invalid solver setting; the message names the variable, its value and the allowed range.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SolverError(String);

impl SolverError {
    pub(crate) fn new(msg: String) -> Self {
        Self(msg)
    }

    /// The message (also given by `Display`).
    pub fn message(&self) -> &str {
        &self.0
    }
}

impl std::fmt::Display for SolverError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for SolverError {}

/// Smallest internal step (s): 1 µs resolves the fastest mode (13 Hz wheel hop) 76 000 times
/// over and the Wk filter's 80 Hz band 12 500 times; below it a single communication step of 1 s
/// would already take millions of internal steps, so a smaller value is a mistake (or a corrupted
/// FMU state) that would freeze the host, not a finer result.
pub const MIN_STEP: f64 = 1e-6;

/// Largest internal step (s): 1 s is 11 times the paper's coarsest (0.08825 s) and already far
/// beyond what resolves the body modes (~1-2 Hz); it also bounds A h in the state-space
/// exponential for every vehicle in the parameter ranges.
pub const MAX_STEP: f64 = 1.0;

/// Checks that the step is finite and in [`MIN_STEP`, `MAX_STEP`] (common to all solvers).
pub(crate) fn validate_step(h: f64) -> Result<(), SolverError> {
    if (MIN_STEP..=MAX_STEP).contains(&h) {
        Ok(())
    } else {
        use crate::num::Num;
        Err(SolverError::new(format!(
            "solver.step = {} s is not allowed; it must be in [{}, {}] s",
            Num(h),
            Num(MIN_STEP),
            Num(MAX_STEP)
        )))
    }
}

/// q'' of eq. 6 for the load: M⁻¹ (Kr zr + Cr zr' + f − C q' − K q), with f = 0 (the same
/// arithmetic as [`crate::model::state_space::acceleration`]) when the load has no forces.
#[inline]
pub(crate) fn load_acceleration(mats: &Matrices, q: &Vec8, qd: &Vec8, load: &Load) -> Vec8 {
    let road = load.road;
    match load.force {
        None => crate::model::state_space::acceleration(mats, q, qd, &road.z, &road.zdot),
        Some(f) => {
            let rhs = mats.kr * road.z + mats.cr * road.zdot - mats.c * qd - mats.k * q + f;
            rhs.component_div(&mats.mass_diagonal())
        }
    }
}

/// A load with forces reached a solver built without force maps (see [`Integrator`]).
#[cold]
#[inline(never)]
pub(crate) fn forces_not_built(solver: &str) -> ! {
    panic!("{solver}: a load with generalised forces needs a solver built by Solver::with_forces")
}

/// One element of [q; q'; q''] from whatever is at hand, cheapest first: the kinematics if
/// built, else the modal form's output row, else `dense` (the dense form builds them all). Each
/// path gives the same value bit for bit ([`Integrator::kinematic`]).
#[inline]
pub(crate) fn lazy_kinematic<const NW: usize, const NO: usize>(
    kin: Option<&Kinematics>,
    modal: Option<&modal_step::ModalRecursion<NW, NO>>,
    i: usize,
    dense: impl FnOnce() -> f64,
) -> f64 {
    match (kin, modal) {
        (Some(k), _) => k.element(i),
        (None, Some(m)) => m.output(i),
        (None, None) => dense(),
    }
}

/// Elements `idx` of [q; q'; q'']: one pass over the modal output rows when the kinematics are
/// not built, else `one` per element ([`Integrator::kinematic_set`]).
#[inline]
pub(crate) fn lazy_kinematic_set<const NW: usize, const NO: usize, const K: usize>(
    kin: Option<&Kinematics>,
    modal: Option<&modal_step::ModalRecursion<NW, NO>>,
    idx: [usize; K],
    one: impl Fn(usize) -> f64,
) -> [f64; K] {
    match (kin, modal) {
        (None, Some(m)) => m.outputs(idx),
        _ => idx.map(one),
    }
}

/// Reads a solver snapshot: the kinematics and road of [`save_kinematics_road`], then the
/// solver's own part through `tail` (given the road and the rest of the input). `input` moves
/// past the snapshot only when both parts were read.
pub(crate) fn load_solver_snapshot<T>(
    input: &mut &[f64],
    tail: impl FnOnce(&RoadSample, &mut &[f64]) -> Result<T, SnapshotError>,
) -> Result<(Kinematics, RoadSample, T), SnapshotError> {
    let mut rest = *input;
    let (kin, road) = load_kinematics_road(&mut rest)?;
    let t = tail(&road, &mut rest)?;
    *input = rest;
    Ok((kin, road, t))
}

/// Writes kinematics and a road sample (32 values) for a snapshot.
pub(crate) fn save_kinematics_road(k: &Kinematics, road: &RoadSample, out: &mut Vec<f64>) {
    out.extend_from_slice(k.q.as_slice());
    out.extend_from_slice(k.qd.as_slice());
    out.extend_from_slice(k.qdd.as_slice());
    out.extend_from_slice(road.z.as_slice());
    out.extend_from_slice(road.zdot.as_slice());
}

/// Reads what [`save_kinematics_road`] wrote.
pub(crate) fn load_kinematics_road(
    input: &mut &[f64],
) -> Result<(Kinematics, RoadSample), SnapshotError> {
    let v = take(input, 32, "solver kinematics and road")?;
    Ok((
        Kinematics {
            q: Vec8::from_column_slice(&v[0..8]),
            qd: Vec8::from_column_slice(&v[8..16]),
            qdd: Vec8::from_column_slice(&v[16..24]),
        },
        RoadSample {
            z: Vec4::from_column_slice(&v[24..28]),
            zdot: Vec4::from_column_slice(&v[28..32]),
        },
    ))
}

/// A smooth four-wheel test road at step n of 1 ms: sines of 1.1, 2.3, 5.7 and 11 Hz, 1 cm.
#[cfg(test)]
pub(crate) fn sine_road(n: usize) -> RoadSample {
    let t = n as f64 * 1e-3;
    let w = |k: f64| 2.0 * std::f64::consts::PI * k;
    let f = |k: f64| 0.01 * (w(k) * t + k).sin();
    let fd = |k: f64| 0.01 * w(k) * (w(k) * t + k).cos();
    RoadSample {
        z: Vec4::new(f(1.1), f(2.3), f(5.7), f(11.0)),
        zdot: Vec4::new(fd(1.1), fd(2.3), fd(5.7), fd(11.0)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::VehicleParams;

    /// The modal forms' tire-force rows give kt (zr − zw) + ct (zr' − zw') of the kinematics, to
    /// round-off, for every solver (the lift-off check relies on them at every step).
    #[test]
    fn tire_force_rows_are_the_tire_elements_of_the_kinematics() {
        let p = VehicleParams::default();
        let mats = Matrices::assemble(&p);
        let (_, _, kt, ct) = crate::model::matrices::corner_constants(&p);
        for kind in [
            SolverKind::newmark_default(),
            SolverKind::CentralDifference,
            SolverKind::StateSpace,
        ] {
            let mut s = Solver::new(kind, &mats, 1e-3).unwrap();
            assert!(
                s.tire_forces().is_none(),
                "{kind:?}: no rows before set_tires"
            );
            s.set_tires(kt, ct);
            s.reset(&Vec8::zeros(), &Vec8::zeros(), &Load::road(&sine_road(0)));
            for n in 1..300 {
                let road = sine_road(n);
                s.step(&Load::road(&road));
                let f = s.tire_forces().expect("Table 1 has modal forms at 1 ms");
                let k = *s.kinematics();
                for w in 0..4 {
                    let want =
                        kt[w] * (road.z[w] - k.q[4 + w]) + ct[w] * (road.zdot[w] - k.qd[4 + w]);
                    let scale = kt[w] * road.z[w].abs().max(1e-3);
                    assert!(
                        (f[w] - want).abs() <= 1e-9 * scale,
                        "{kind:?} step {n} wheel {w}: {} vs {want}",
                        f[w]
                    );
                }
            }
        }
    }

    /// Generalised forces are mapped over a step exactly as each solver maps the road's input
    /// columns: a solver built with forces, on the road plus forces f = X w (X: the seat mount row
    /// and the four wheel unit columns), follows the sum of two road-driven solvers, one on the
    /// road and one with Kr = X, Cr = 0 on "road" w (the superposition coupled runs used before),
    /// to 1e-9 of each signal's peak over 3 s; a snapshot taken mid-run continues bit for bit.
    #[test]
    fn forces_map_like_road_columns_and_snapshots_continue() {
        let p = VehicleParams::default();
        let mats = Matrices::assemble(&p);
        let mut x = crate::model::matrices::Mat8x4::zeros();
        x.set_column(0, &crate::model::matrices::body_point(p.seat_x, p.seat_y));
        for w in 1..4 {
            x[(4 + w, w)] = 1.0;
        }
        let by_columns = Matrices {
            kr: x,
            cr: crate::model::matrices::Mat8x4::zeros(),
            ..mats.clone()
        };
        // Force samples w (N): a few hundred newtons at 1.7-9 Hz.
        let w = |n: usize| {
            let t = n as f64 * 1e-3;
            let s = |f: f64, a: f64| a * (2.0 * std::f64::consts::PI * f * t + f).sin();
            RoadSample {
                z: Vec4::new(s(1.7, 300.0), s(3.1, 200.0), s(6.3, 150.0), s(9.0, 250.0)),
                zdot: Vec4::zeros(),
            }
        };
        for kind in [
            SolverKind::newmark_default(),
            SolverKind::CentralDifference,
            SolverKind::StateSpace,
        ] {
            let mut road = Solver::new(kind, &mats, 1e-3).unwrap();
            let mut columns = Solver::new(kind, &by_columns, 1e-3).unwrap();
            let mut forced = Solver::with_forces(kind, &mats, 1e-3).unwrap();
            let q0 = Vec8::from_fn(|i, _| 1e-3 * i as f64);
            road.reset(&q0, &Vec8::zeros(), &Load::road(&sine_road(0)));
            columns.reset(&Vec8::zeros(), &Vec8::zeros(), &Load::road(&w(0)));
            let f0 = x * w(0).z;
            forced.reset(&q0, &Vec8::zeros(), &Load::with_force(&sine_road(0), &f0));
            let (mut dev, mut peak) = ([0.0f64; 3], [0.0f64; 3]);
            let mut snapshot = None;
            for n in 1..=3000 {
                road.step(&Load::road(&sine_road(n)));
                columns.step(&Load::road(&w(n)));
                let f = x * w(n).z;
                forced.step(&Load::with_force(&sine_road(n), &f));
                let (a, b, c) = (road.kinematics(), columns.kinematics(), forced.kinematics());
                for (k, (want, got)) in [
                    (a.q + b.q, c.q),
                    (a.qd + b.qd, c.qd),
                    (a.qdd + b.qdd, c.qdd),
                ]
                .iter()
                .enumerate()
                {
                    peak[k] = peak[k].max(want.amax());
                    dev[k] = dev[k].max((want - got).amax());
                }
                if n == 1500 {
                    let mut v = Vec::new();
                    forced.save(&mut v);
                    snapshot = Some(v);
                }
            }
            for k in 0..3 {
                assert!(peak[k] > 0.0, "{kind:?}: signal {k} never moved");
                assert!(
                    dev[k] <= 1e-9 * peak[k],
                    "{kind:?}: signal {k} deviates {} with peak {}",
                    dev[k],
                    peak[k]
                );
            }
            let mut restored = Solver::with_forces(kind, &mats, 1e-3).unwrap();
            restored.load(&mut snapshot.unwrap().as_slice()).unwrap();
            let mut again = Solver::with_forces(kind, &mats, 1e-3).unwrap();
            again.reset(&q0, &Vec8::zeros(), &Load::with_force(&sine_road(0), &f0));
            for n in 1..=3000 {
                let f = x * w(n).z;
                again.step(&Load::with_force(&sine_road(n), &f));
                if n > 1500 {
                    restored.step(&Load::with_force(&sine_road(n), &f));
                }
            }
            assert_eq!(again.kinematics(), restored.kinematics(), "{kind:?}");
        }
    }

    /// A load with forces on a solver built without force maps is refused loudly, not dropped.
    #[test]
    #[should_panic(expected = "Solver::with_forces")]
    fn forces_on_a_road_only_solver_panic() {
        let mats = Matrices::assemble(&VehicleParams::default());
        let mut s = Solver::new(SolverKind::StateSpace, &mats, 1e-3).unwrap();
        s.reset(&Vec8::zeros(), &Vec8::zeros(), &Load::road(&sine_road(0)));
        s.step(&Load::with_force(&sine_road(1), &Vec8::repeat(1.0)));
    }

    /// The probe rows read two per lane quad give the values of the single rows bit for bit: the
    /// statistics signals, the seat's q'' and the tire forces, for every solver and plan.
    #[test]
    fn probe_values_equal_the_single_rows_bit_for_bit() {
        let p = VehicleParams::default();
        let mats = Matrices::assemble(&p);
        let (_, _, kt, ct) = crate::model::matrices::corner_constants(&p);
        let paper = Probes::new([0, 1, 16, 17]);
        let seat = Probes::new([16]);
        let other = Probes::new([4, 16]);
        // The seat's three-axis meters: pitch, roll and their q''.
        let axes = Probes::new([16, 2, 3, 18, 19]);
        assert_eq!(
            (paper.quads, seat.quads, other.quads, axes.quads),
            (4, 3, 0, PROBE_QUADS)
        );
        for kind in [
            SolverKind::newmark_default(),
            SolverKind::CentralDifference,
            SolverKind::StateSpace,
        ] {
            let mut s = Solver::new(kind, &mats, 1e-3).unwrap();
            s.set_tires(kt, ct);
            s.reset(&Vec8::zeros(), &Vec8::zeros(), &Load::road(&sine_road(0)));
            for n in 1..200 {
                s.step(&Load::road(&sine_road(n)));
                let bits = |x: &[f64]| x.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
                let f = s.tire_forces().unwrap();
                for (plan, want) in [
                    (&paper.idx[..], s.probe_values(&paper).unwrap()),
                    (&other.idx[..], {
                        let (v, t) = s.probe_values(&other).unwrap();
                        ([v[0], v[1], 0.0, 0.0], t)
                    }),
                ] {
                    let single: Vec<f64> = plan.iter().map(|&i| s.kinematic(i)).collect();
                    assert_eq!(bits(&want.0[..plan.len()]), bits(&single), "{kind:?} {n}");
                    assert_eq!(bits(&want.1), bits(&f), "{kind:?} {n}");
                }
                let (v, t) = s.probe_values(&seat).unwrap();
                assert_eq!(v[0].to_bits(), s.kinematic(16).to_bits());
                assert_eq!(bits(&t), bits(&f));
                let (v, t) = s.probe_values(&axes).unwrap();
                let single: Vec<f64> = axes.idx.iter().map(|&i| s.kinematic(i)).collect();
                assert_eq!(bits(&v), bits(&single), "{kind:?} {n}");
                assert_eq!(bits(&t), bits(&f));
                let k = s.kinematics();
                assert_eq!(k.qdd[1].to_bits(), s.kinematic(17).to_bits());
            }
        }
    }

    #[test]
    fn codes_and_names_round_trip() {
        for kind in [
            SolverKind::newmark_default(),
            SolverKind::CentralDifference,
            SolverKind::StateSpace,
        ] {
            let params = |n: &str| if n == "newmark.beta" { 0.25 } else { 0.5 };
            let info = list::by_code(kind.code()).unwrap();
            assert_eq!(info.kind_with(params), Ok(kind));
        }
        assert_eq!(SolverKind::StateSpace.name(), "state-space");
        assert!(list::by_code(4).is_err());
    }

    #[test]
    fn invalid_steps_are_refused_with_the_variable_name() {
        let mats = Matrices::assemble(&VehicleParams::default());
        for kind in [
            SolverKind::newmark_default(),
            SolverKind::CentralDifference,
            SolverKind::StateSpace,
        ] {
            for h in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
                let e = Solver::new(kind, &mats, h).unwrap_err();
                assert!(e.to_string().contains("solver.step"), "{e}");
            }
        }
    }

    #[test]
    fn snapshot_of_another_solver_is_refused_and_leaves_state_unchanged() {
        let mats = Matrices::assemble(&VehicleParams::default());
        let a = Solver::new(SolverKind::StateSpace, &mats, 1e-3).unwrap();
        let mut b = Solver::new(SolverKind::newmark_default(), &mats, 1e-3).unwrap();
        let mut snap = Vec::new();
        a.save(&mut snap);
        let before = *b.kinematics();
        assert!(b.load(&mut snap.as_slice()).is_err());
        assert_eq!(*b.kinematics(), before);
    }

    /// 3 s of an ISO 8608 class E road at 10 m/s (paper section 2.1), sampled at h = 1 ms.
    fn iso_road() -> Vec<RoadSample> {
        iso_road_at(1e-3, 3000)
    }

    /// `n + 1` samples h apart of the class E road at 10 m/s.
    fn iso_road_at(h: f64, n: usize) -> Vec<RoadSample> {
        let p = VehicleParams::default();
        let mut road =
            crate::road::Road::new(crate::road::RoadSpec::iso8608(crate::road::RoadClass::E, 1))
                .unwrap();
        (0..=n)
            .map(|k| {
                let (z, zdot) = road.wheels(10.0 * k as f64 * h, p.wheelbase(), 10.0);
                RoadSample {
                    z: Vec4::from(z),
                    zdot: Vec4::from(zdot),
                }
            })
            .collect()
    }

    /// Largest |a − b| over all kinematics, and the peak |b|, per signal (q, q', q'').
    fn run_pair(a: &mut Solver, b: &mut Solver, road: &[RoadSample]) -> ([f64; 3], [f64; 3]) {
        let q0 = Vec8::from_fn(|i, _| 1e-3 * i as f64);
        a.reset(&q0, &Vec8::zeros(), &Load::road(&road[0]));
        b.reset(&q0, &Vec8::zeros(), &Load::road(&road[0]));
        let (mut dev, mut peak) = ([0.0f64; 3], [0.0f64; 3]);
        for r in &road[1..] {
            a.step(&Load::road(r));
            b.step(&Load::road(r));
            let seat = a.dof_acceleration(0);
            let lazy: [f64; 24] = std::array::from_fn(|i| a.kinematic(i));
            let set = a.kinematic_set([2, 16, 0, 9]);
            let (ka, kb) = (a.kinematics(), b.kinematics());
            assert_eq!(
                seat, ka.qdd[0],
                "lazy seat q'' differs from the full kinematics"
            );
            for (i, v) in lazy.iter().enumerate() {
                assert_eq!(
                    v.to_bits(),
                    ka.element(i).to_bits(),
                    "lazy kinematic {i} differs from the full kinematics"
                );
            }
            assert_eq!(
                set.map(f64::to_bits),
                [2, 16, 0, 9].map(|i| lazy[i].to_bits())
            );
            for (k, (x, y)) in [(&ka.q, &kb.q), (&ka.qd, &kb.qd), (&ka.qdd, &kb.qdd)]
                .iter()
                .enumerate()
            {
                peak[k] = peak[k].max(y.amax());
                dev[k] = dev[k].max((*x - *y).amax());
            }
        }
        (dev, peak)
    }

    /// Each solver's modal form is chosen for Table 1 at h = 1 ms and follows its dense form
    /// (the effective-stiffness Newmark, eq. 8, the dense exact step) to round-off: 1e-9 of each
    /// signal's peak over 3 s of class E road.
    #[test]
    fn modal_forms_follow_the_dense_forms_on_an_iso_road() {
        let mats = Matrices::assemble(&VehicleParams::default());
        let h = 1e-3;
        let road = iso_road();
        let pairs = [
            (
                Solver::new(SolverKind::newmark_default(), &mats, h).unwrap(),
                Solver::Newmark(Newmark::dense(&mats, h, 0.25, 0.5).unwrap()),
            ),
            (
                Solver::new(SolverKind::CentralDifference, &mats, h).unwrap(),
                Solver::CentralDifference(CentralDifference::dense(&mats, h).unwrap()),
            ),
            (
                Solver::new(SolverKind::StateSpace, &mats, h).unwrap(),
                Solver::StateSpace(StateSpace::build(&mats, h, false).unwrap()),
            ),
        ];
        for (mut modal, mut dense) in pairs {
            let name = modal.kind().name();
            let is_modal = match &modal {
                Solver::Newmark(s) => s.is_modal(),
                Solver::CentralDifference(s) => s.is_modal(),
                Solver::StateSpace(s) => s.is_modal(),
                Solver::Nonlinear(_) => false,
            };
            assert!(is_modal, "{name}: modal form not chosen");
            let (dev, peak) = run_pair(&mut modal, &mut dense, &road);
            for k in 0..3 {
                assert!(peak[k] > 0.0, "{name}: signal {k} never moved");
                assert!(
                    dev[k] <= 1e-9 * peak[k],
                    "{name}: signal {k} deviates {} with peak {}",
                    dev[k],
                    peak[k]
                );
            }
        }
    }

    /// A snapshot taken mid-run (q'' not yet built) restores a solver that continues bit for bit.
    #[test]
    fn modal_snapshots_continue_bit_for_bit() {
        let mats = Matrices::assemble(&VehicleParams::default());
        let road = iso_road();
        for kind in [
            SolverKind::newmark_default(),
            SolverKind::CentralDifference,
            SolverKind::StateSpace,
        ] {
            let mut a = Solver::new(kind, &mats, 1e-3).unwrap();
            a.reset(&Vec8::zeros(), &Vec8::zeros(), &Load::road(&road[0]));
            for r in &road[1..500] {
                a.step(&Load::road(r));
                a.dof_acceleration(0);
            }
            let mut snap = Vec::new();
            a.save(&mut snap);
            let mut b = Solver::new(kind, &mats, 1e-3).unwrap();
            b.load(&mut snap.as_slice()).unwrap();
            for r in &road[500..] {
                a.step(&Load::road(r));
                b.step(&Load::road(r));
                assert_eq!(
                    a.dof_acceleration(0).to_bits(),
                    b.dof_acceleration(0).to_bits()
                );
            }
            assert_eq!(a.kinematics(), b.kinematics(), "{}", kind.name());
        }
    }

    /// The safety checks keep the modal forms exact at coarse steps too: the paper's h = 0.08825 s
    /// (Newmark, state space) and central differences just below their stability limit, where the
    /// highest mode's eigenvalues approach -1 (1e-9 of peak, or the dense form is used).
    #[test]
    fn modal_forms_follow_the_dense_forms_at_coarse_steps() {
        let mats = Matrices::assemble(&VehicleParams::default());
        let paper = 0.08825;
        let near_limit = 0.999 * cfd_max_step(&mats);
        let cases = [
            (
                Solver::new(SolverKind::newmark_default(), &mats, paper).unwrap(),
                Solver::Newmark(Newmark::dense(&mats, paper, 0.25, 0.5).unwrap()),
                paper,
            ),
            (
                Solver::new(SolverKind::StateSpace, &mats, paper).unwrap(),
                Solver::StateSpace(StateSpace::build(&mats, paper, false).unwrap()),
                paper,
            ),
            (
                Solver::new(SolverKind::CentralDifference, &mats, near_limit).unwrap(),
                Solver::CentralDifference(CentralDifference::dense(&mats, near_limit).unwrap()),
                near_limit,
            ),
        ];
        for (mut a, mut b, h) in cases {
            let road = iso_road_at(h, (10.0 / h) as usize);
            let (dev, peak) = run_pair(&mut a, &mut b, &road);
            for k in 0..3 {
                assert!(
                    dev[k] <= 1e-9 * peak[k],
                    "{} at h = {h}: signal {k} deviates {} with peak {}",
                    a.kind().name(),
                    dev[k],
                    peak[k]
                );
            }
        }
    }
}
