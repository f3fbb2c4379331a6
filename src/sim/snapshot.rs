//! Bit-exact snapshots of a [`Simulator`]'s dynamic state (FMU get/set/serialize state).
//!
//! The configuration is saved too, as a fingerprint, so that a snapshot cannot be loaded into a
//! simulator built for another vehicle, solver, step or road.

use super::{Dynamic, RoadSource, Simulator};
use crate::model::{Vec4, PARAMETERS};
use crate::num::Num;
use crate::snapshot::{take, Snapshot, SnapshotError};
use crate::solver::{Integrator, RoadSample};

/// Format version of the snapshot layout.
/// 2: the external forces carry the extrapolation history (23 values, 11 before).
/// 3: the external road heights as set at the current grid point (4 values) follow the road.
/// 4: the tire lift-off statistics follow (9 values).
/// 5: the fingerprint says whether the seat's x, y, roll and pitch meters run; their state ends it.
/// 6: a coupled run has one solver with its generalised forces (no seat solver after the forces).
const VERSION: f64 = 6.0;

impl Simulator {
    /// The configuration as a flat list of numbers (what a snapshot must match).
    fn fingerprint(&self) -> Vec<f64> {
        let c = &self.cfg;
        let mut f: Vec<f64> = PARAMETERS
            .iter()
            .map(|p| c.vehicle.get(p.name).unwrap_or(f64::NAN))
            .collect();
        f.push(c.solver.code() as f64);
        f.extend((c.solver.info().values)(c.solver));
        f.extend([c.step, c.exposure_duration]);
        // Whether the seat's x/y meters run (their state follows in the snapshot).
        f.push(f64::from(u8::from(self.axes.is_some())));
        match &c.road {
            RoadSource::External => f.push(0.0),
            RoadSource::Builtin(s) => f.extend([
                1.0,
                s.gd_n0,
                s.waviness,
                s.n_min,
                s.n_max,
                s.coherence_cutoff,
                f64::from_bits(s.seed),
                s.coherence_model.code() as f64,
            ]),
            RoadSource::Measured(m) => f.extend([
                3.0,
                m.len() as f64,
                m.span().0,
                m.span().1,
                f64::from_bits(m.digest()),
            ]),
        }
        if let Some(c) = &self.coupled {
            f.extend([
                2.0,
                c.coupling.seat.code() as f64,
                c.coupling.tires.code() as f64,
            ]);
        }
        f
    }
}

/// 2^53: counts above it are not exact in f64.
const MAX_COUNT: f64 = 9_007_199_254_740_992.0;

/// A snapshot is untrusted input (a host may hand over any bytes): the time and road state must
/// satisfy what a live run keeps true, or the next step would run for minutes or silently give
/// wrong outputs. `v` = [t0, n, t_comm, speed, x_base, n_base, ext_t, a_w]; `h` the step.
fn check_dynamic(v: &[f64], h: f64) -> Result<(), SnapshotError> {
    let bad = |m: String| Err(SnapshotError(m));
    let names = [
        "grid origin t0",
        "step count n",
        "communication time",
        "speed",
        "distance at the last speed change",
        "step of the last speed change",
        "external road time",
        "weighted seat acceleration",
    ];
    if let Some(i) = v.iter().position(|x| !x.is_finite()) {
        return bad(format!("{} = {} is not finite", names[i], Num(v[i])));
    }
    let [t0, n, t_comm, speed, _x_base, n_base, ext_t, _a_w] = v.try_into().expect("8 values");
    for (what, x) in [
        ("step count n", n),
        ("step of the last speed change", n_base),
    ] {
        if !((0.0..=MAX_COUNT).contains(&x) && x.fract() == 0.0) {
            return bad(format!(
                "{what} = {} is not a whole number in [0, 2^53]",
                Num(x)
            ));
        }
    }
    if n_base > n {
        return bad(format!(
            "the speed changed at step {}, after the current step {}",
            Num(n_base),
            Num(n)
        ));
    }
    // The same check as Simulator::set_speed.
    if speed.abs() > super::MAX_SPEED {
        return bad(format!(
            "speed = {} m/s is outside [-{m}, {m}] m/s",
            Num(speed),
            m = super::MAX_SPEED
        ));
    }
    // The communication point lies on or after the current grid point, less than a step later
    // (Simulator::advance), up to rounding of t0 + n h.
    let grid = t0 + n * h;
    let tol = 1e-9 * h + 4.0 * f64::EPSILON * t0.abs().max(t_comm.abs()).max(grid.abs());
    if !(t_comm >= grid - tol - GRID_SLACK * h && t_comm <= grid + h + tol) {
        return bad(format!(
            "communication time {} s is not within one step of {} s of the grid time t0 + n h = {} s (t0 = {} s, n = {})",
            Num(t_comm),
            Num(h),
            Num(grid),
            Num(t0),
            Num(n)
        ));
    }
    if !(ext_t >= t0 - tol && ext_t <= t_comm + tol) {
        return bad(format!(
            "external road time {} s is outside the run [{} s, {} s]",
            Num(ext_t),
            Num(t0),
            Num(t_comm)
        ));
    }
    Ok(())
}

/// Simulator::advance lands a grid point up to GRID_TOL (1e-9) of a step past the target.
const GRID_SLACK: f64 = 1e-6;

fn push4(out: &mut Vec<f64>, v: &Vec4) {
    out.extend(v.iter());
}

fn read4(input: &mut &[f64], what: &str) -> Result<Vec4, SnapshotError> {
    Ok(Vec4::from_column_slice(take(input, 4, what)?))
}

impl Snapshot for Simulator {
    fn save(&self, out: &mut Vec<f64>) {
        let fp = self.fingerprint();
        out.push(VERSION);
        out.push(fp.len() as f64);
        out.extend(&fp);
        let s = &self.state;
        out.extend([
            s.t0,
            s.n as f64,
            s.t_comm,
            self.car.speed,
            s.x_base,
            s.n_base as f64,
            s.ext_t,
            s.a_w,
        ]);
        push4(out, &self.car.ext_z);
        push4(out, &self.car.ext_zdot);
        push4(out, &s.road.z);
        push4(out, &s.road.zdot);
        push4(out, &s.ext_raw);
        self.solver.save(out);
        if let Some(c) = &self.comfort {
            c.comfort().save(out);
        }
        if let Some(c) = &self.coupled {
            out.extend(c.forces.to_vec());
        }
        out.extend(self.car.lift_off.to_vec());
        if let Some(m) = &self.axes {
            m.save(out);
        }
    }

    fn load(&mut self, input: &mut &[f64]) -> Result<(), SnapshotError> {
        let mut cursor = *input;
        let head = take(&mut cursor, 2, "header")?;
        if head[0] != VERSION {
            return Err(SnapshotError(format!(
                "version {} (this build reads {VERSION})",
                head[0]
            )));
        }
        let fp = take(&mut cursor, head[1] as usize, "configuration")?;
        let own = self.fingerprint();
        if fp.len() != own.len() || fp.iter().zip(&own).any(|(a, b)| a.to_bits() != b.to_bits()) {
            return Err(SnapshotError(
                "it was taken with other parameters, solver, step or road".to_string(),
            ));
        }
        let v = take(&mut cursor, 8, "time and road state")?;
        check_dynamic(v, self.cfg.step)?;
        let (speed, ext_z) = (v[3], read4(&mut cursor, "external road")?);
        let ext_zdot = read4(&mut cursor, "external road rate")?;
        let dynamic = Dynamic {
            t0: v[0],
            n: v[1] as u64,
            t_comm: v[2],
            x_base: v[4],
            n_base: v[5] as u64,
            ext_t: v[6],
            a_w: v[7],
            road: RoadSample {
                z: read4(&mut cursor, "road")?,
                zdot: read4(&mut cursor, "road rate")?,
            },
            ext_raw: read4(&mut cursor, "external road heights")?,
        };
        for (what, x) in [
            ("external road", &ext_z),
            ("external road rate", &ext_zdot),
            ("road", &dynamic.road.z),
            ("road rate", &dynamic.road.zdot),
        ] {
            if let Some(bad) = x.iter().find(|x| !x.is_finite()) {
                return Err(SnapshotError(format!("{what} {} is not finite", Num(*bad))));
            }
        }
        // Load into copies first so that a failure leaves `self` untouched.
        let mut solver = self.solver.clone();
        let solver_state = cursor;
        solver.load(&mut cursor)?;
        let used = solver_state.len() - cursor.len();
        if let Some(bad) = solver_state[..used].iter().find(|x| !x.is_finite()) {
            return Err(SnapshotError(format!(
                "integrator state {} is not finite",
                Num(*bad)
            )));
        }
        let mut comfort = self.comfort.clone();
        if let Some(c) = comfort.as_mut() {
            c.comfort_mut().load(&mut cursor)?;
        }
        let mut coupled = self.coupled.clone();
        if let Some(c) = coupled.as_mut() {
            let forces = take(&mut cursor, 23, "external forces")?;
            if let Some(bad) = forces.iter().find(|x| !x.is_finite()) {
                return Err(SnapshotError(format!(
                    "external force state {bad} is not finite"
                )));
            }
            c.forces = super::coupling::ForceInputs::from_slice(forces);
        }
        let lift_off = super::LiftOff::from_slice(take(&mut cursor, 9, "tire lift-off")?)
            .ok_or_else(|| SnapshotError("tire lift-off statistics are invalid".to_string()))?;
        let mut axes = self.axes.clone();
        if let Some(m) = axes.as_mut() {
            m.load(&mut cursor)?;
        }
        self.axes = axes;
        // The trade-offs are not in the snapshot: their measurement restarts at the restored
        // state rather than mixing two histories.
        if let Some(t) = self.trade.as_mut() {
            t.reset();
        }
        self.car.lift_off = lift_off;
        (self.car.speed, self.car.ext_z, self.car.ext_zdot) = (speed, ext_z, ext_zdot);
        self.solver = solver;
        self.comfort = comfort;
        self.coupled = coupled;
        self.state = dynamic;
        // A standing car's solver has not moved since its reset: its q is the equilibrium.
        self.rest = crate::solver::Kinematics {
            q: self.solver.kinematics().q,
            ..Default::default()
        };
        *input = cursor;
        Ok(())
    }
}
