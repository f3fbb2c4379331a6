//! Bit-exact snapshots of a [`Simulator`]'s dynamic state (FMU get/set/serialize state).
//!
//! The configuration is saved too, as a fingerprint, so that a snapshot cannot be loaded into a
//! simulator built for another vehicle, solver, step or road.

use super::{Dynamic, RoadSource, Simulator};
use crate::model::{Vec4, PARAMETERS};
use crate::snapshot::{take, Snapshot, SnapshotError};
use crate::solver::{Integrator, RoadSample};

/// Format version of the snapshot layout.
/// 2: the external forces carry the extrapolation history (23 values, 11 before).
/// 3: the tire lift-off statistics follow (9 values).
const VERSION: f64 = 3.0;

impl Simulator {
    /// The configuration as a flat list of numbers (what a snapshot must match).
    fn fingerprint(&self) -> Vec<f64> {
        let c = &self.cfg;
        let mut f: Vec<f64> = PARAMETERS
            .iter()
            .map(|p| c.vehicle.get(p.name).unwrap_or(f64::NAN))
            .collect();
        f.push(c.solver.code() as f64);
        if let crate::solver::SolverKind::Newmark { beta, gamma } = c.solver {
            f.extend([beta, gamma]);
        }
        f.extend([c.step, c.exposure_duration]);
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
            s.speed,
            s.x_base,
            s.n_base as f64,
            s.ext_t,
            s.a_w,
        ]);
        push4(out, &s.ext_z);
        push4(out, &s.ext_zdot);
        push4(out, &s.road.z);
        push4(out, &s.road.zdot);
        self.solver.save(out);
        if let Some(c) = &self.comfort {
            c.save(out);
        }
        if let Some(c) = &self.coupled {
            out.extend(c.forces.to_vec());
            if let Some(s) = &c.seat_solver {
                s.save(out);
            }
        }
        out.extend(self.lift_off.to_vec());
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
        let dynamic = Dynamic {
            t0: v[0],
            n: v[1] as u64,
            t_comm: v[2],
            speed: v[3],
            x_base: v[4],
            n_base: v[5] as u64,
            ext_t: v[6],
            a_w: v[7],
            ext_z: read4(&mut cursor, "external road")?,
            ext_zdot: read4(&mut cursor, "external road rate")?,
            road: RoadSample {
                z: read4(&mut cursor, "road")?,
                zdot: read4(&mut cursor, "road rate")?,
            },
        };
        // Load into copies first so that a failure leaves `self` untouched.
        let mut solver = self.solver.clone();
        solver.load(&mut cursor)?;
        let mut comfort = self.comfort.clone();
        if let Some(c) = comfort.as_mut() {
            c.load(&mut cursor)?;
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
            if let Some(s) = c.seat_solver.as_mut() {
                s.load(&mut cursor)?;
            }
            c.combine(solver.kinematics());
        }
        let lift_off = super::LiftOff::from_slice(take(&mut cursor, 9, "tire lift-off")?)
            .ok_or_else(|| SnapshotError("tire lift-off statistics are invalid".to_string()))?;
        self.lift_off = lift_off;
        self.solver = solver;
        self.comfort = comfort;
        self.coupled = coupled;
        self.state = dynamic;
        *input = cursor;
        Ok(())
    }
}
