//! `frf --channels`: the response of other coordinates than the seat (body bounce, pitch, roll,
//! wheels, suspension deflections) to the same road inputs, and the phases of the FRF.

use crate::model::frf::{db, response, Excitation};
use crate::model::matrices::{body_point, wheel_positions, DOF_NAMES};
use crate::model::{Matrices, VehicleParams, NDOF};
use nalgebra::Complex;

/// The suspension deflections' names (body attachment point minus wheel, FR FL RR RL).
pub const SUSPENSIONS: [&str; 4] = [
    "suspension_fr",
    "suspension_fl",
    "suspension_rr",
    "suspension_rl",
];

/// One response channel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Channel {
    /// A coordinate of q (index into [`DOF_NAMES`]).
    Dof(usize),
    /// A suspension deflection (wheel index FR FL RR RL).
    Suspension(usize),
}

impl Channel {
    /// Its name on the command line and in the files.
    pub fn name(self) -> &'static str {
        match self {
            Channel::Dof(i) => DOF_NAMES[i],
            Channel::Suspension(w) => SUSPENSIONS[w],
        }
    }

    /// Unit of its displacement per metre of road.
    pub fn unit(self) -> &'static str {
        match self {
            Channel::Dof(2) | Channel::Dof(3) => "rad/m",
            _ => "m/m",
        }
    }
}

/// Parses `--channels body,pitch,suspension_fr` (or `all`); the error lists the names.
pub fn parse(list: &str) -> Result<Vec<Channel>, String> {
    let all: Vec<Channel> = (0..NDOF)
        .map(Channel::Dof)
        .chain((0..4).map(Channel::Suspension))
        .collect();
    if list.trim() == "all" {
        return Ok(all);
    }
    list.split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(|s| {
            all.iter().copied().find(|c| c.name() == s).ok_or_else(|| {
                let names: Vec<&str> = all.iter().map(|c| c.name()).collect();
                format!(
                    "--channels: unknown channel '{s}' (expected all or a list of {})",
                    names.join(", ")
                )
            })
        })
        .collect()
}

/// Displacement of `ch` per metre of road for excitation `e` at `f`.
pub fn value(
    mats: &Matrices,
    p: &VehicleParams,
    ch: Channel,
    e: Excitation,
    delay: f64,
    f: f64,
) -> Complex<f64> {
    let (disp, _) = response(mats, e, delay, f);
    match ch {
        Channel::Dof(i) => disp[i],
        Channel::Suspension(w) => {
            let (x, y) = wheel_positions(p)[w];
            let b = body_point(x, y);
            let body: Complex<f64> = (0..NDOF).map(|i| disp[i] * b[i]).sum();
            body - disp[crate::model::Dof::WheelFr as usize + w]
        }
    }
}

/// Phase in degrees in (-180, 180].
pub fn phase_deg(z: Complex<f64>) -> f64 {
    z.arg().to_degrees()
}

/// A phase curve with a break (NaN) where it wraps, so a plot does not draw the jump.
pub fn phase_curve(f: &[f64], z: &[Complex<f64>]) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(f.len() + 8);
    let mut last: Option<f64> = None;
    for (&x, &v) in f.iter().zip(z) {
        let p = phase_deg(v);
        if last.is_some_and(|l| (p - l).abs() > 180.0) {
            out.push((x, f64::NAN));
        }
        out.push((x, p));
        last = Some(p);
    }
    out
}

/// Magnitude in dB of `ch` for each frequency.
pub fn db_curve(values: &[Complex<f64>]) -> Vec<f64> {
    values.iter().map(|&z| db(z)).collect()
}
