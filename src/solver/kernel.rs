//! Fixed-size dense map y = A u for the step loops.
//!
//! Column-major `[[f64; R]; C]` with compile-time sizes: the loop `y += a_j u_j` is fully unrolled
//! and vectorised over the rows, with R independent accumulators and no bounds checks. (Splitting
//! the columns over two accumulator sets to shorten the add-latency chain was measured: no gain.) This is
//! several times faster than nalgebra's generic static matrix-vector products chained per block,
//! and it lets each solver fold its block products (e.g. Φ x + G0 zr_n + G1 zr_{n+1}) into one map.

use nalgebra::SMatrix;

/// A constant R×C matrix stored by columns, 16-byte aligned (with R even every column is), so
/// that SSE2 multiplies read the matrix straight from memory instead of through a separate load.
#[derive(Clone, Debug, PartialEq)]
#[repr(align(16))]
pub(crate) struct Map<const R: usize, const C: usize> {
    cols: [[f64; R]; C],
}

impl<const R: usize, const C: usize> Map<R, C> {
    /// Copies a nalgebra matrix.
    pub(crate) fn from_matrix(m: &SMatrix<f64, R, C>) -> Self {
        let mut cols = [[0.0; R]; C];
        for (j, col) in cols.iter_mut().enumerate() {
            for (i, v) in col.iter_mut().enumerate() {
                *v = m[(i, j)];
            }
        }
        Self { cols }
    }

    /// Entry (i, j).
    pub(crate) fn entry(&self, i: usize, j: usize) -> f64 {
        self.cols[j][i]
    }

    /// y = A u.
    #[inline(always)]
    pub(crate) fn apply(&self, u: &[f64; C]) -> [f64; R] {
        // Starting from the first column's products instead of zeros saves R adds; it equals
        // 0 + a u bit for bit (up to the sign of an exact zero).
        let Some((first, rest)) = self.cols.split_first() else {
            return [0.0; R];
        };
        let mut y: [f64; R] = std::array::from_fn(|i| first[i] * u[0]);
        for (col, &uj) in rest.iter().zip(u[1..].iter()) {
            for (yi, &a) in y.iter_mut().zip(col.iter()) {
                *yi += a * uj;
            }
        }
        y
    }
}

/// A value stored 16-byte aligned (SSE2 memory operands; see [`Map`]).
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(align(16))]
pub(crate) struct Aligned<T>(pub(crate) T);

/// Concatenates slices into a fixed array (sizes checked at compile time by the caller's types).
#[inline(always)]
pub(crate) fn stack<const N: usize>(parts: &[&[f64]]) -> [f64; N] {
    let mut out = [0.0; N];
    let mut k = 0;
    for p in parts {
        out[k..k + p.len()].copy_from_slice(p);
        k += p.len();
    }
    debug_assert_eq!(k, N);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn apply_equals_the_nalgebra_product() {
        let m = SMatrix::<f64, 3, 5>::from_fn(|i, j| (i * 7 + j * 3) as f64 - 4.5);
        let u = [1.0, -2.0, 0.5, 3.0, -1.5];
        let want = m * nalgebra::SVector::<f64, 5>::from_column_slice(&u);
        let got = Map::from_matrix(&m).apply(&u);
        for i in 0..3 {
            assert!((got[i] - want[i]).abs() <= 1e-12 * want[i].abs().max(1.0));
        }
        let tall = SMatrix::<f64, 12, 3>::from_fn(|i, j| (i as f64 - 2.0 * j as f64).sin());
        let want = tall * nalgebra::Vector3::new(0.3, -1.0, 2.0);
        let got = Map::from_matrix(&tall).apply(&[0.3, -1.0, 2.0]);
        for i in 0..12 {
            assert!((got[i] - want[i]).abs() <= 1e-12);
        }
    }
}
