//! Stability limit of the central-difference recursion (paper eq. 8) for a given model.
//!
//! One step maps [q_n; q_{n−1}] to [q_{n+1}; q_n] through the 16×16 amplification matrix
//! T(h) = [P1 P2; I 0] with P1 = Â⁻¹(2M/h² − K), P2 = −Â⁻¹(M/h² − C/2h), Â = M/h² + C/2h. The
//! free response stays bounded while the spectral radius ρ(T(h)) ≤ 1. Undamped, the limit is
//! h = 2/ω_max. For a 1-DOF oscillator eq. 8 (damping force from the *central* velocity) has the
//! characteristic polynomial (1+ζΩ)λ² − (2−Ω²)λ + (1−ζΩ), Ω = ωh, whose root λ = −1 sits at Ω = 2
//! whatever ζ: modal damping leaves 2/ω_max unchanged (unlike schemes with a lagging velocity,
//! where it drops to (2/ω)(√(1+ζ²) − ζ)). The car's damping is not modal (it couples the undamped
//! modes), so the limit is found from ρ of the full 16×16 map, which accounts for it exactly.

use crate::model::matrices::{Matrices, NDOF};
use crate::model::state_space::Mat16;
use crate::model::Modes;

/// ρ(T(h)) may exceed 1 by rounding alone on the unit circle (undamped modes); beyond this it is
/// growth.
const RHO_TOL: f64 = 1e-9;

/// Eigenvalues this close to +1 belong to rigid-body or very slow modes (λ = e^{sh} ≈ 1 + sh): they
/// are stable at any step unless the model itself is (s with Re s > 0, which the model's positive
/// matrices exclude), and eq. 8 goes unstable through λ = −1, at the fast end. They are left out of
/// ρ because a rigid-body mode (K and C singular, e.g. the car with its tires replaced by external
/// ones) is a double, defective λ = 1 that rounding splits by about √ε ≈ 1e-8, past [`RHO_TOL`].
const SLOW_MODE_RADIUS: f64 = 1e-6;

/// Spectral radius of the one-step amplification matrix of eq. 8 at step `h` (∞ if singular),
/// over the modes that can go unstable (see [`SLOW_MODE_RADIUS`]).
pub fn cfd_spectral_radius(mats: &Matrices, h: f64) -> f64 {
    let m_h2 = mats.m / (h * h);
    let c_2h = mats.c / (2.0 * h);
    let Some(lhs_inv) = (m_h2 + c_2h).try_inverse() else {
        return f64::INFINITY;
    };
    let mut t = Mat16::zeros();
    t.fixed_view_mut::<NDOF, NDOF>(0, 0)
        .copy_from(&(lhs_inv * (m_h2 * 2.0 - mats.k)));
    t.fixed_view_mut::<NDOF, NDOF>(0, NDOF)
        .copy_from(&(-(lhs_inv * (m_h2 - c_2h))));
    for i in 0..NDOF {
        t[(NDOF + i, i)] = 1.0;
    }
    let Some(eig) = crate::model::eigen::eigenvalues(&t) else {
        return f64::INFINITY;
    };
    eig.iter()
        .filter(|l| (*l - 1.0).norm() > SLOW_MODE_RADIUS)
        .map(|l| l.norm())
        .fold(0.0, f64::max)
}

/// Largest step for which the central-difference recursion of eq. 8 is stable for this model.
///
/// Bisection on h of ρ(T(h)) ≤ 1, bracketed from the undamped estimate 2/ω_max (damping lowers
/// the limit; the bracket is widened if it did not). Returns the stable end of the final
/// bracket, to about 1e-12 relative.
pub fn cfd_max_step(mats: &Matrices) -> f64 {
    let stable = |h: f64| cfd_spectral_radius(mats, h) <= 1.0 + RHO_TOL;
    let h_undamped = 2.0 / Modes::compute(mats).omega_max();
    let mut hi = h_undamped * 1.01;
    // Bounded: a model whose modes all sit at +1 (see SLOW_MODE_RADIUS) is stable at every step
    // tried; 64 doublings (a factor 1.8e19) is then the answer, not an endless search.
    for _ in 0..64 {
        if !stable(hi) {
            break;
        }
        hi *= 2.0;
    }
    let mut lo = 0.0;
    // 64 halvings reach 1e-12 relative from any finite bracket; the bound also ends the search
    // for a non-finite one (an eigenvalue search that does not converge counts as unstable).
    for _ in 0..64 {
        if (hi - lo) <= 1e-12 * hi {
            break;
        }
        let mid = 0.5 * (lo + hi);
        if stable(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::matrices::{Mat8, Mat8x4};

    /// Eight independent 1-DOF oscillators (m = 1), damping ratios ζ_i.
    fn oscillators(omega: &[f64; 8], zeta: &[f64; 8]) -> Matrices {
        let mut k = Mat8::zeros();
        let mut c = Mat8::zeros();
        for i in 0..8 {
            k[(i, i)] = omega[i] * omega[i];
            c[(i, i)] = 2.0 * zeta[i] * omega[i];
        }
        Matrices {
            m: Mat8::identity(),
            c,
            k,
            kr: Mat8x4::zeros(),
            cr: Mat8x4::zeros(),
        }
    }

    #[test]
    fn limit_is_two_over_omega_max_for_modal_damping() {
        let omega = [3.0, 10.0, 20.0, 50.0, 80.0, 60.0, 40.0, 30.0];
        for zeta in [0.0, 0.05, 0.3] {
            let h = cfd_max_step(&oscillators(&omega, &[zeta; 8]));
            assert!((h - 2.0 / 80.0).abs() < 1e-9 * h, "zeta {zeta}: {h}");
            // Just above the limit the recursion grows.
            assert!(cfd_spectral_radius(&oscillators(&omega, &[zeta; 8]), h * 1.001) > 1.0);
        }
    }

    /// A free mass (no spring, no damper: q_{n+1} = 2 q_n − q_{n−1}, a defective λ = 1) beside
    /// an oscillator: the limit is the oscillator's 2/ω, not 0.
    #[test]
    fn rigid_body_mode_does_not_limit_the_step() {
        let omega = [0.0, 10.0, 20.0, 50.0, 80.0, 60.0, 40.0, 30.0];
        let h = cfd_max_step(&oscillators(
            &omega,
            &[0.0, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1],
        ));
        assert!((h - 2.0 / 80.0).abs() < 1e-9 * h, "{h}");
    }
}
