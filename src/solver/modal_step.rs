//! Real modal (block-diagonal) form of the exact state-space step.
//!
//! With the eigenvectors v_k = r_k + i s_k of A for λ_k = σ_k + i ω_k (ω_k > 0, k = 1..8), the real
//! basis T = [r_1 … r_8, s_1 … s_8] gives A T = T Λ, where Λ couples coordinate k only with 8 + k
//! through the 2×2 block [[σ, ω], [−ω, σ]]. Φ = e^{Ah} has the same pattern in this basis, so with
//! ξ = T⁻¹ x the step ξ_{n+1} = (T⁻¹ΦT) ξ_n + T⁻¹G0 zr_n + T⁻¹G1 zr_{n+1} costs 32 + 128
//! multiply-adds instead of the dense 384, and the loop-carried dependency is one multiply and two
//! adds per coordinate. Used only when it is safe: eight complex pairs (no overdamped mode), a
//! well-conditioned T, and T⁻¹ΦT block-diagonal to round-off; otherwise the solver stays dense.

use super::kernel::Map;
use crate::model::state_space::{Mat16, Mat16x4, NSTATE};
use nalgebra::{Complex, SMatrix, SVector};

const NMODE: usize = NSTATE / 2;

/// Largest accepted condition number ‖T‖ ‖T⁻¹‖ (Frobenius) of the modal basis: round-off in the
/// modal coordinates is amplified by at most this factor in x.
const MAX_CONDITION: f64 = 1e6;

/// Largest accepted off-block entry of T⁻¹ΦT relative to its largest entry (dropped as round-off).
const MAX_OFF_BLOCK: f64 = 1e-12;

/// The real modal basis T and its inverse.
#[derive(Clone, Debug)]
pub(crate) struct ModalBasis {
    /// x = T ξ.
    pub(crate) t: Mat16,
    /// ξ = T⁻¹ x.
    pub(crate) t_inv: Mat16,
}

/// The modal basis of `a`, or `None` if A has a real eigenvalue or the basis is ill-conditioned.
pub(crate) fn modal_basis(a: &Mat16) -> Option<ModalBasis> {
    let eig = a.complex_eigenvalues();
    let scale = eig.iter().map(|l| l.norm()).fold(0.0, f64::max);
    let mut upper: Vec<Complex<f64>> = eig.iter().copied().filter(|l| l.im > 0.0).collect();
    if upper.len() != NMODE || upper.iter().any(|l| l.im <= 1e-9 * scale) {
        return None;
    }
    upper.sort_by(|p, q| p.norm().total_cmp(&q.norm()));
    let ac: SMatrix<Complex<f64>, NSTATE, NSTATE> = a.map(|v| Complex::new(v, 0.0));
    let mut t = Mat16::zeros();
    for (k, lambda) in upper.iter().enumerate() {
        let v = eigenvector(&ac, *lambda)?;
        // Phase with v^T v real and positive: r ⟂ s and |r| >= |s|, the best-conditioned pair.
        let vtv: Complex<f64> = v.iter().map(|c| c * c).sum();
        let v = v * Complex::from_polar(1.0, -0.5 * vtv.arg());
        for i in 0..NSTATE {
            t[(i, k)] = v[i].re;
            t[(i, NMODE + k)] = v[i].im;
        }
    }
    let t_inv = t.try_inverse()?;
    let condition = t.norm() * t_inv.norm();
    (condition.is_finite() && condition <= MAX_CONDITION).then_some(ModalBasis { t, t_inv })
}

/// Unit eigenvector of `a` for the eigenvalue `lambda` by inverse iteration with a shift 1e-10
/// relative off the eigenvalue (three iterations converge to round-off for well-separated modes).
fn eigenvector(
    a: &SMatrix<Complex<f64>, NSTATE, NSTATE>,
    lambda: Complex<f64>,
) -> Option<SVector<Complex<f64>, NSTATE>> {
    let shift = lambda + Complex::new(1e-10 * lambda.norm(), 0.0);
    let lu = (a - SMatrix::<Complex<f64>, NSTATE, NSTATE>::identity() * shift).lu();
    let mut v = SVector::<Complex<f64>, NSTATE>::from_fn(|i, _| {
        Complex::new(1.0 + 0.1 * i as f64, 0.3 - 0.05 * i as f64)
    });
    for _ in 0..3 {
        v = lu.solve(&v)?;
        let n = v.norm();
        if !(n.is_finite() && n > 0.0) {
            return None;
        }
        v /= Complex::new(n, 0.0);
    }
    Some(v)
}

/// ξ_{n+1} from [zr_n; zr_{n+1}; ξ_n] in the modal basis.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct ModalStep {
    /// [T⁻¹G0 T⁻¹G1] acting on [zr_n; zr_{n+1}].
    input: Map<NSTATE, 8>,
    /// Diagonal blocks of T⁻¹ΦT: (k, k), (k, 8 + k), (8 + k, k), (8 + k, 8 + k).
    d: [f64; NMODE],
    o: [f64; NMODE],
    p: [f64; NMODE],
    e: [f64; NMODE],
}

impl ModalStep {
    /// The modal step for Φ, G0, G1 in `basis`, or `None` if T⁻¹ΦT is not block-diagonal.
    pub(crate) fn new(basis: &ModalBasis, phi: &Mat16, g0: &Mat16x4, g1: &Mat16x4) -> Option<Self> {
        let pm = basis.t_inv * phi * basis.t;
        let biggest = pm.amax();
        for i in 0..NSTATE {
            for j in 0..NSTATE {
                let in_block = i % NMODE == j % NMODE;
                if !in_block && pm[(i, j)].abs() > MAX_OFF_BLOCK * biggest {
                    return None;
                }
            }
        }
        let mut input = SMatrix::<f64, NSTATE, 8>::zeros();
        input
            .fixed_view_mut::<NSTATE, 4>(0, 0)
            .copy_from(&(basis.t_inv * g0));
        input
            .fixed_view_mut::<NSTATE, 4>(0, 4)
            .copy_from(&(basis.t_inv * g1));
        Some(Self {
            input: Map::from_matrix(&input),
            d: std::array::from_fn(|k| pm[(k, k)]),
            o: std::array::from_fn(|k| pm[(k, NMODE + k)]),
            p: std::array::from_fn(|k| pm[(NMODE + k, k)]),
            e: std::array::from_fn(|k| pm[(NMODE + k, NMODE + k)]),
        })
    }

    /// ξ_{n+1} for u = [zr_n; zr_{n+1}; ξ_n].
    #[inline(always)]
    pub(crate) fn apply(&self, u: &[f64; 24]) -> [f64; NSTATE] {
        let (road, xi) = u.split_at(8);
        let road: &[f64; 8] = road.try_into().expect("8 road values");
        let mut y = self.input.apply(road);
        let (re, im) = xi.split_at(NMODE);
        let (y_re, y_im) = y.split_at_mut(NMODE);
        for k in 0..NMODE {
            y_re[k] += self.d[k] * re[k] + self.o[k] * im[k];
            y_im[k] += self.p[k] * re[k] + self.e[k] * im[k];
        }
        y
    }
}
