//! Modal analysis (paper section 3.1, Table 2).
//!
//! Undamped modes solve K φ = ω² M φ. Since M is diagonal and positive, the symmetric problem
//! M^-1/2 K M^-1/2 ψ = ω² ψ is solved instead (real, orthogonal, robust), and φ = M^-1/2 ψ is then
//! an eigenvector of the dynamic matrix M^-1 K, normalised to unit Euclidean length as MATLAB's
//! `eig` does (the convention of Table 2). Damped modes are the eigenvalues of the state matrix.

use super::matrices::{Mat8, Matrices, NDOF};
use super::state_space::StateSpaceModel;

use std::f64::consts::PI;

/// Undamped natural frequencies and mode shapes.
#[derive(Debug, Clone)]
pub struct Modes {
    /// Natural frequencies in Hz, ascending.
    pub natural_frequencies_hz: [f64; NDOF],
    /// Mode shapes: column j belongs to frequency j; unit Euclidean length; the sign is fixed so
    /// that the largest-magnitude entry is positive.
    pub shapes: Mat8,
}

/// One damped mode: a complex-conjugate pair of eigenvalues λ = −ζ ωn ± i ωd of the state matrix.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DampedMode {
    /// Undamped natural frequency |λ| / 2π in Hz.
    pub natural_frequency_hz: f64,
    /// Damped frequency Im(λ) / 2π in Hz.
    pub damped_frequency_hz: f64,
    /// Damping ratio −Re(λ) / |λ|.
    pub damping_ratio: f64,
}

impl Modes {
    /// Solves the undamped eigenproblem for the assembled matrices.
    pub fn compute(mats: &Matrices) -> Self {
        let inv_sqrt_m = mats.mass_diagonal().map(|m| 1.0 / m.sqrt());
        let d = Mat8::from_diagonal(&inv_sqrt_m);
        let sym = d * mats.k * d;
        let sym = (sym + sym.transpose()) * 0.5;
        // Bounded iteration (see `eigen`): parameters whose products overflow give NaN modes
        // instead of a call that never returns.
        let finite = sym.iter().all(|x| x.is_finite());
        let eig = finite
            .then(|| {
                nalgebra::SymmetricEigen::try_new(
                    sym,
                    f64::EPSILON,
                    super::eigen::SCHUR_MAX_ITERATIONS,
                )
            })
            .flatten();
        let Some(eig) = eig else {
            return Self {
                natural_frequencies_hz: [f64::NAN; NDOF],
                shapes: Mat8::identity(),
            };
        };

        let mut order: Vec<usize> = (0..NDOF).collect();
        order.sort_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]));

        let mut natural_frequencies_hz = [0.0; NDOF];
        let mut shapes = Mat8::zeros();
        for (j, &src) in order.iter().enumerate() {
            natural_frequencies_hz[j] = eig.eigenvalues[src].max(0.0).sqrt() / (2.0 * PI);
            let mut phi = d * eig.eigenvectors.column(src);
            phi /= phi.norm();
            let imax = phi.iamax();
            if phi[imax] < 0.0 {
                phi = -phi;
            }
            shapes.set_column(j, &phi);
        }
        Self {
            natural_frequencies_hz,
            shapes,
        }
    }

    /// Highest natural frequency in rad/s (sets explicit solvers' stability limits).
    pub fn omega_max(&self) -> f64 {
        2.0 * PI * self.natural_frequencies_hz[NDOF - 1]
    }
}

/// Damped modes from the eigenvalues of the 16×16 state matrix, ordered by natural frequency.
///
/// Only eigenvalues with positive imaginary part are kept (one per conjugate pair); an
/// overdamped mode (real eigenvalues) would be dropped, which does not occur for Table 1.
pub fn damped_modes(mats: &Matrices) -> Vec<DampedMode> {
    let a = StateSpaceModel::new(mats).a;
    // An unconverged decomposition (extreme parameters) gives no modes.
    let eigenvalues = super::eigen::eigenvalues(&a).unwrap_or_default();
    let mut modes: Vec<DampedMode> = eigenvalues
        .into_iter()
        .filter(|l| l.im > 0.0)
        .map(|l| {
            let wn = l.norm();
            DampedMode {
                natural_frequency_hz: wn / (2.0 * PI),
                damped_frequency_hz: l.im / (2.0 * PI),
                damping_ratio: -l.re / wn,
            }
        })
        .collect();
    modes.sort_by(|a, b| a.natural_frequency_hz.total_cmp(&b.natural_frequency_hz));
    modes
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::VehicleParams;

    #[test]
    fn shapes_are_unit_eigenvectors_of_the_dynamic_matrix() {
        let mats = Matrices::assemble(&VehicleParams::default());
        let modes = Modes::compute(&mats);
        let dynamic = mats.m.try_inverse().unwrap() * mats.k;
        for j in 0..NDOF {
            let phi = modes.shapes.column(j);
            let w2 = (2.0 * PI * modes.natural_frequencies_hz[j]).powi(2);
            assert!((phi.norm() - 1.0).abs() < 1e-12);
            assert!((dynamic * phi - phi * w2).norm() < 1e-8 * w2);
        }
    }
}
