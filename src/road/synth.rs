//! Synthesis of one overlapped segment of both tracks by inverse FFT (paper eq. 5).
//!
//! Segment `s` covers grid samples `[s H, s H + H + T)`, `M = H + T` samples, `T = H / 4`. Its spectral
//! lines sit on the FFT grid `n_k = k dn`, `dn = 1 / (M dx)`; line `k` has the one-sided amplitude
//! `A_k = sqrt(2 Gd(n_k) dn)` of eq. 5, with `Gd(n_k) dn` taken as the exact integral of Gd over
//! the line's bin `[n_k - dn/2, n_k + dn/2]` clipped to the band (equal to `Gd(n_k) dn` up to
//! O(dn^2) inside the band, exact at its edges), so the variance is exactly the band integral.

use rand_chacha::rand_core::{Rng, SeedableRng};
use rand_chacha::ChaCha20Rng;
use rustfft::num_complex::Complex;
use rustfft::{Fft, FftPlannerScalar};
use std::sync::Arc;

use super::spec::RoadSpec;

/// One spectral line: FFT bin, amplitude, and the left/right mixing of the right track.
#[derive(Clone, Debug)]
struct Line {
    bin: usize,
    amp: f64,
    /// Weight of the left line in the right one ([`RoadSpec::track_mixing`]).
    gamma: f64,
    /// Weight of the independent line.
    indep: f64,
}

/// Precomputed lines and the inverse FFT plan for one spec (shared by clones; the scratch
/// buffer is each clone's own and made on first use).
pub(super) struct Synth {
    seed: u64,
    m: usize,
    lines: Arc<[Line]>,
    ifft: Arc<dyn Fft<f64>>,
    scratch: Vec<Complex<f64>>,
}

impl Clone for Synth {
    fn clone(&self) -> Self {
        Synth {
            seed: self.seed,
            m: self.m,
            lines: Arc::clone(&self.lines),
            ifft: Arc::clone(&self.ifft),
            scratch: Vec::new(),
        }
    }
}

/// Smallest block length H in samples.
const MIN_BLOCK: usize = 1 << 14;

/// Block length H (a power of two) for a spec: at least [`MIN_BLOCK`] and long enough that the
/// segment M = 5H/4 has n_min / dn >= 8 lines below the band, with dn = 8 n_max / M.
pub(super) fn block_len(spec: &RoadSpec) -> usize {
    let need = (64.0 * spec.n_max / spec.n_min / 1.25).ceil() as usize;
    need.next_power_of_two().max(MIN_BLOCK)
}

/// Segment length M = H + T for block length H, with the crossfade T = H / 4.
pub(super) fn segment_len(h: usize) -> usize {
    h + h / 4
}

impl Synth {
    /// Lines for `spec` on a grid of spacing `dx` with segments of `m` samples.
    pub(super) fn new(spec: &RoadSpec, dx: f64, m: usize) -> Self {
        let dn = 1.0 / (m as f64 * dx);
        let lines = (1..m / 2)
            .filter_map(|bin| {
                let n = bin as f64 * dn;
                let power = spec.band_power(n - 0.5 * dn, n + 0.5 * dn);
                (power > 0.0).then(|| {
                    let (gamma, indep) = spec.track_mixing(n);
                    Line {
                        bin,
                        amp: (2.0 * power).sqrt(),
                        gamma,
                        indep,
                    }
                })
            })
            .collect::<Vec<_>>()
            .into();
        let ifft = FftPlannerScalar::new().plan_fft_inverse(m);
        let scratch = vec![Complex::default(); ifft.get_inplace_scratch_len()];
        Synth {
            seed: spec.seed,
            m,
            lines,
            ifft,
            scratch,
        }
    }

    /// Number of spectral lines per segment.
    pub(super) fn line_count(&self) -> usize {
        self.lines.len()
    }

    /// Heap bytes held (line table and FFT scratch; the plan's twiddles are counted by the caller).
    pub(super) fn heap_bytes(&self) -> usize {
        self.lines.len() * std::mem::size_of::<Line>()
            + self.scratch.capacity() * std::mem::size_of::<Complex<f64>>()
    }

    /// Writes segment `s` into `out` (length M): `re` = right track, `im` = left track.
    ///
    /// Phases come from ChaCha20 seeded by `seed_from_u64(seed)` on stream `s` (two's complement
    /// of the signed index), so each segment is independent, reproducible and order-free. Per line
    /// two unit phasors are drawn (left, then the independent one) by rejection from the square,
    /// using only IEEE-exact operations so the phases are bit-identical on every platform.
    pub(super) fn segment(&mut self, s: i64, out: &mut [Complex<f64>]) {
        debug_assert_eq!(out.len(), self.m);
        let mut rng = ChaCha20Rng::seed_from_u64(self.seed);
        rng.set_stream(s as u64);
        out.fill(Complex::default());
        let m = self.m;
        let i = Complex::new(0.0, 1.0);
        for line in self.lines.iter() {
            let left = unit_phasor(&mut rng) * line.amp;
            let right = left * line.gamma + unit_phasor(&mut rng) * (line.amp * line.indep);
            // Hermitian halves of two real spectra packed as X_right + i X_left: one inverse FFT
            // gives both tracks, right in the real part and left in the imaginary part.
            out[line.bin] = (right + i * left) * 0.5;
            out[m - line.bin] = (right.conj() + i * left.conj()) * 0.5;
        }
        let need = self.ifft.get_inplace_scratch_len();
        if self.scratch.len() < need {
            self.scratch.resize(need, Complex::default());
        }
        self.ifft
            .process_with_scratch(out, &mut self.scratch[..need]);
    }
}

/// A uniformly distributed point on the unit circle, e^{i psi} with psi ~ U(0, 2 pi).
fn unit_phasor(rng: &mut ChaCha20Rng) -> Complex<f64> {
    loop {
        let u = 2.0 * unit_interval(rng) - 1.0;
        let v = 2.0 * unit_interval(rng) - 1.0;
        let r2 = u * u + v * v;
        if r2 > 1e-12 && r2 <= 1.0 {
            let r = r2.sqrt();
            return Complex::new(u / r, v / r);
        }
    }
}

/// Uniform in [0, 1) from the top 53 bits of one ChaCha word.
fn unit_interval(rng: &mut ChaCha20Rng) -> f64 {
    (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}
