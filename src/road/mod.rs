//! ISO 8608 random road profiles for two wheel tracks (paper section 2.1).
//!
//! **Spectrum.** The displacement PSD is the one-sided ISO 8608 form
//! Gd(n) = Gd(n0) (n / n0)^-w, n0 = 0.1 cycles/m, over the band [n_min, n_max] (default
//! 0.011-2.83 cycles/m), so the variance is the integral of Gd over the band
//! ([`RoadSpec::variance`]). Class values are the geometric means of ISO 8608 ([`RoadClass`]).
//!
//! **Harmonics.** Paper eq. 5 (Shinozuka and Jan): z(x) = sum A_k cos(2 pi n_k x + psi_k) with the
//! one-sided amplitude A_k = sqrt(2 Gd(n_k) dn) and psi_k uniform random phases. Some public
//! generators use sqrt(Gd dn) and so halve the variance; this one does not.
//!
//! **Two tracks.** Paper eq. 3 is read as the cross-spectral density of the tracks,
//! Gxy = gamma Gd, so gamma(n) = nl^2 / (nl^2 + n^2) (eq. 2, nl = 0.2 cycles/m) is the ordinary,
//! non-squared coherence |Gxy| / sqrt(Gxx Gyy). Per spectral line,
//! right_k = gamma_k left_k + sqrt(1 - gamma_k^2) independent_k, with left_k and independent_k of
//! equal amplitude A_k and independent phases: both tracks keep the PSD Gd (the right one in
//! expectation) and their coherence is gamma, near 1 for long waves, near 0 for short ones.
//! That reading is a modelling assumption: [`CoherenceModel::Squared`] (`road.coherence_model = 1`)
//! reads gamma as the squared coherence instead, right_k = sqrt(gamma_k) left_k +
//! sqrt(1 - gamma_k) independent_k, so the tracks are more alike (on the paper's case, class E at
//! 10 m/s, aw drops from about 4.7 to 4.15 m/s²).
//!
//! **Streaming.** The profile lives on a grid dx = 1 / (8 n_max) (0.044 m by default) and is a
//! function of any real x, negative included (rear wheels start behind x = 0). Grid samples are
//! grouped in blocks of H = M / 2 samples (H >= 2^14, L = H dx = 724 m by default, >> 1/n_min).
//! Segment s is one inverse FFT (rustfft) of M = 5H/4 samples, the lines k dn, dn = 1 / (M dx),
//! with phases from its own ChaCha20 stream. Block b is segment b, except that its first
//! T = H/4 samples (181 m) crossfade from the last T samples of segment b - 1 with cos / sin
//! weights whose squares sum to one: variance and PSD hold across every join, each segment is
//! used once over one full period of its lines (so each block carries almost exactly the class
//! power per line, unlike a 50 % overlap of independent segments), and since segments are
//! independent nothing ever repeats however long the drive. Between grid points a Catmull-Rom cubic gives height and slope
//! (amplitude error < 1 % at n_max). The cost of a sample is O(1), independent of the number of
//! harmonics (2560 lines per segment by default); one FFT of M points is paid per block of distance.
//!
//! **Reproducibility.** The phases of segment s come from `ChaCha20Rng::seed_from_u64(seed)` with
//! `set_stream(s as u64)` (rand_chacha: a specified, portable stream), turned into unit phasors
//! with IEEE-exact arithmetic only. The FFT uses rustfft's scalar planner, so no run-time SIMD
//! choice changes the rounding: the same seed gives bit-identical profiles on every run and CPU
//! of a target; across targets only libm's sin/cos (FFT twiddles, crossfade) could differ in the
//! last bit. [`Road::sample`] is a pure function of (spec, track, x): blocks are synthesised from
//! (seed, index) alone and a small LRU cache (4 blocks, 2 segments) only saves work, which is
//! what the FMU's state rollback needs (it stores only the distance travelled). Memory is bounded
//! whatever the distance: [`Road::memory_bytes`], 2.52e6 B (2.4 MiB) for the default band, for a 1 h
//! drive as for any other.

mod class;
mod measured;
mod profile;
pub mod psd;
mod spec;
mod synth;

pub use class::{Bound, RoadClass, N0};
pub use measured::{MeasuredError, MeasuredRoad, Terrain};
pub use profile::{Road, Track};
pub use spec::{
    CoherenceModel, RoadError, RoadSpec, DEFAULT_COHERENCE_CUTOFF, DEFAULT_N_MAX, DEFAULT_N_MIN,
    MAX_BAND_RATIO, MAX_N_MAX,
};
