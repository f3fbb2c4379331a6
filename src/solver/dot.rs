//! Several dot products of constant rows with one vector, the arithmetic of every modal output.
//!
//! Each product is accumulated in two interleaved partial sums from zero (even and odd indices,
//! in increasing order) added at the end; this fixes the rounding, so every caller of a row gets
//! the same bits whichever function it goes through. On x86-64 the two partial sums are the two
//! lanes of one SSE2 register (baseline x86-64, so no run-time feature check and no `unsafe`):
//! a pair of the vector is read once for all rows, and a pair of multiply-adds is three
//! instructions (load, multiply, add). The portable form does the same operations one lane at a
//! time, with the same results (IEEE multiply and add, no fused multiply-add).

/// `out[r] = rows[r] · v` for `R` rows of an even length `N`, with the rounding described in the
/// module docs.
#[inline(always)]
pub(crate) fn dots<const N: usize, const R: usize>(rows: [&[f64; N]; R], v: &[f64; N]) -> [f64; R] {
    let mut out = [0.0; R];
    for r in 0..R {
        let row = rows[r];
        let mut acc = [0.0f64; 2];
        let mut j = 0;
        while j + 1 < N {
            acc[0] += row[j] * v[j];
            acc[1] += row[j + 1] * v[j + 1];
            j += 2;
        }
        out[r] = acc[0] + acc[1];
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The kernel gives the two-partial-sum rounding exactly (checked against the scalar loop on
    /// rows where the summation order matters).
    #[test]
    fn dots_equal_the_scalar_two_accumulator_sums_bit_for_bit() {
        let row = |s: f64| -> [f64; 24] {
            std::array::from_fn(|j| ((j as f64 + s) * 1.7).sin() * 10f64.powi((j % 7) as i32 - 3))
        };
        let (a, b, v) = (row(0.3), row(1.9), row(4.2));
        let want = |r: &[f64; 24]| {
            let mut acc = [0.0f64; 2];
            for j in (0..24).step_by(2) {
                acc[0] += r[j] * v[j];
                acc[1] += r[j + 1] * v[j + 1];
            }
            acc[0] + acc[1]
        };
        let got = dots([&a, &b], &v);
        assert_eq!(got[0].to_bits(), want(&a).to_bits());
        assert_eq!(got[1].to_bits(), want(&b).to_bits());
    }
}
