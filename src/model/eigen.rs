//! Eigenvalues of the 16×16 real matrices (state matrix A, one-step maps Φ, eq. 8's T) with a
//! bounded Schur iteration.
//!
//! nalgebra's `complex_eigenvalues` iterates until convergence with no limit: a non-finite or badly
//! scaled matrix (parameters whose products overflow, e.g. a mass of 1e-300 kg, or a one-step map
//! of an extreme model) can keep it from ever converging, and an FMU call must return. Converging
//! cases give the same eigenvalues (Q is only accumulated beside T).

use super::state_space::Mat16;
use nalgebra::Complex;

/// Iteration bound of the Schur decomposition (a converging one takes a few dozen).
pub const SCHUR_MAX_ITERATIONS: usize = 10_000;

/// The 16 eigenvalues of `m`, or `None` if it is not finite or the iteration does not converge.
pub fn eigenvalues(m: &Mat16) -> Option<Vec<Complex<f64>>> {
    if !m.iter().all(|x| x.is_finite()) {
        return None;
    }
    let schur = nalgebra::Schur::try_new(*m, f64::EPSILON, SCHUR_MAX_ITERATIONS)?;
    Some(schur.complex_eigenvalues().iter().copied().collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gives_the_eigenvalues_and_refuses_non_finite_matrices() {
        let mut m = Mat16::zeros();
        for i in 0..16 {
            m[(i, i)] = i as f64 - 3.0;
        }
        let mut e: Vec<f64> = eigenvalues(&m).unwrap().iter().map(|l| l.re).collect();
        e.sort_by(f64::total_cmp);
        assert_eq!(e, (0..16).map(|i| i as f64 - 3.0).collect::<Vec<_>>());
        m[(2, 5)] = f64::INFINITY;
        assert!(eigenvalues(&m).is_none());
    }
}
