//! Frequency response of the full car to road displacement (paper section 3.2, Figure 3).
//!
//! Two independent formulations of the same transfer functions, kept side by side so each checks
//! the other:
//!
//! * from eq. 6 directly: Q(iω) = (K − ω² M + iω C)⁻¹ (Kr + iω Cr) Zr(iω), the *receptance*;
//! * from the state-space form of eq. 10 ([`StateSpaceModel`]): H(s) = C (sI − A)⁻¹ B + D with
//!   q = x₁ (C = [I 0], D = 0) for displacement and q'' = A₂ x + B₂ zr + M⁻¹Cr zr' (the second
//!   block row of x' = A x + B zr plus the feed-through of the velocity shift) for acceleration.
//!
//! Accelerations are −ω² times displacements (the *accelerance*), in (m/s²)/m. Road inputs follow
//! the wheel order FR, FL, RR, RL; a rear wheel sees its track delayed by T = wheelbase / speed, so a
//! same-track input is [1, 0, e^{−iωT}, 0] (right) and the lobes of Figure 3 have notches where ωT is
//! an odd multiple of π, f = (2k+1) v / (2 L).

use super::matrices::{Dof, Matrices, NDOF, NWHEEL};
use super::state_space::{StateSpaceModel, NSTATE};
use nalgebra::{Complex, SMatrix, SVector};
use std::f64::consts::PI;

/// Complex 8×4 matrix: response of each DoF (rows) to a unit road input under each wheel (columns).
pub type FrfMatrix = SMatrix<Complex<f64>, NDOF, NWHEEL>;
/// Complex road-input vector (FR, FL, RR, RL).
pub type CVec4 = SVector<Complex<f64>, NWHEEL>;
/// Complex response of the 8 DoFs.
pub type CVec8 = SVector<Complex<f64>, NDOF>;

type CMat8 = SMatrix<Complex<f64>, NDOF, NDOF>;
type CMat16 = SMatrix<Complex<f64>, NSTATE, NSTATE>;
type CMat16x4 = SMatrix<Complex<f64>, NSTATE, NWHEEL>;

fn omega(f_hz: f64) -> f64 {
    2.0 * PI * f_hz
}

fn complexify<const R: usize, const C: usize>(
    m: &SMatrix<f64, R, C>,
) -> SMatrix<Complex<f64>, R, C> {
    m.map(|v| Complex::new(v, 0.0))
}

/// Displacement receptance (K − ω² M + iω C)⁻¹ (Kr + iω Cr) at `f_hz` (eq. 6 in the frequency domain).
///
/// Panics only if the dynamic stiffness is singular, which a valid (positive) vehicle never is.
pub fn receptance(mats: &Matrices, f_hz: f64) -> FrfMatrix {
    let w = omega(f_hz);
    let iw = Complex::new(0.0, w);
    let dynamic: CMat8 = complexify(&(mats.k - mats.m * (w * w))) + complexify(&mats.c) * iw;
    let input: FrfMatrix = complexify(&mats.kr) + complexify(&mats.cr) * iw;
    dynamic
        .lu()
        .solve(&input)
        .expect("dynamic stiffness of a valid vehicle is regular")
}

/// Acceleration response −ω² × [`receptance`], in (m/s²)/m.
pub fn accelerance(mats: &Matrices, f_hz: f64) -> FrfMatrix {
    let w = omega(f_hz);
    receptance(mats, f_hz) * Complex::new(-w * w, 0.0)
}

/// (sI − A)⁻¹ B at s = iω: the response of the state x = [q; q' − M⁻¹Cr zr] to unit road inputs.
fn state_response(ssm: &StateSpaceModel, f_hz: f64) -> CMat16x4 {
    let s = Complex::new(0.0, omega(f_hz));
    let resolvent: CMat16 = CMat16::identity() * s - complexify(&ssm.a);
    resolvent
        .lu()
        .solve(&complexify(&ssm.b))
        .expect("iω is not an eigenvalue of a damped vehicle's state matrix")
}

/// Displacement receptance from the state-space form: C (iωI − A)⁻¹ B with C = [I 0] and no D
/// (q = x₁ carries no feed-through of the road).
pub fn receptance_state_space(ssm: &StateSpaceModel, f_hz: f64) -> FrfMatrix {
    state_response(ssm, f_hz).fixed_rows::<NDOF>(0).into_owned()
}

/// Acceleration response from the state-space form: q'' = A₂ x + B₂ zr + M⁻¹Cr zr', where A₂, B₂
/// are the lower block rows of A and B, so C = A₂ and D(iω) = B₂ + iω M⁻¹Cr.
pub fn accelerance_state_space(ssm: &StateSpaceModel, f_hz: f64) -> FrfMatrix {
    let iw = Complex::new(0.0, omega(f_hz));
    let x = state_response(ssm, f_hz);
    let a2 = complexify(&ssm.a.fixed_rows::<NDOF>(NDOF).into_owned());
    let b2 = complexify(&ssm.b.fixed_rows::<NDOF>(NDOF).into_owned());
    a2 * x + b2 + complexify(&ssm.minv_cr) * iw
}

/// Which wheels the road moves (Figure 3's curves).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Excitation {
    /// One wheel alone, by road-input index (0 FR, 1 FL, 2 RR, 3 RL).
    Wheel(usize),
    /// Front and rear wheel of one track, the rear delayed by wheelbase / speed.
    SameTrack {
        /// Left track (FL + RL) if true, right track (FR + RR) otherwise.
        left: bool,
    },
    /// All four wheels, both tracks in phase, rears delayed.
    BothTracks,
}

impl Excitation {
    /// The four single-wheel inputs and the two same-track inputs: Figure 3's curves.
    pub const FIGURE3: [Excitation; 6] = [
        Excitation::Wheel(0),
        Excitation::Wheel(1),
        Excitation::Wheel(2),
        Excitation::Wheel(3),
        Excitation::SameTrack { left: false },
        Excitation::SameTrack { left: true },
    ];

    /// Short label for tables, CSV headers and plot legends.
    pub fn label(&self) -> String {
        match self {
            Excitation::Wheel(w) => super::matrices::WHEEL_NAMES
                .get(*w)
                .map_or_else(|| format!("wheel{w}"), |n| n.to_string()),
            Excitation::SameTrack { left: false } => "right_track".into(),
            Excitation::SameTrack { left: true } => "left_track".into(),
            Excitation::BothTracks => "both_tracks".into(),
        }
    }

    /// Road-input phasors at `f_hz` when the rears trail the fronts by `rear_delay_s` seconds.
    ///
    /// Panics if a `Wheel` index is not below 4.
    pub fn input(&self, rear_delay_s: f64, f_hz: f64) -> CVec4 {
        let delayed = Complex::from_polar(1.0, -omega(f_hz) * rear_delay_s);
        let one = Complex::new(1.0, 0.0);
        let mut u = CVec4::zeros();
        match *self {
            Excitation::Wheel(w) => {
                assert!(w < NWHEEL, "wheel index {w} out of range 0..4");
                u[w] = one;
            }
            Excitation::SameTrack { left } => {
                let (front, rear) = if left { (1, 3) } else { (0, 2) };
                u[front] = one;
                u[rear] = delayed;
            }
            Excitation::BothTracks => {
                u[0] = one;
                u[1] = one;
                u[2] = delayed;
                u[3] = delayed;
            }
        }
        u
    }
}

/// Rear-wheel delay wheelbase / speed (s); the road reaches the rear axle this much later.
pub fn rear_delay(wheelbase_m: f64, speed_m_s: f64) -> f64 {
    wheelbase_m / speed_m_s
}

/// Displacement and acceleration of every DoF for excitation `exc` at `f_hz`.
pub fn response(mats: &Matrices, exc: Excitation, rear_delay_s: f64, f_hz: f64) -> (CVec8, CVec8) {
    let w = omega(f_hz);
    let disp = receptance(mats, f_hz) * exc.input(rear_delay_s, f_hz);
    let acc = disp * Complex::new(-w * w, 0.0);
    (disp, acc)
}

/// Seat displacement (m/m) and acceleration ((m/s²)/m) for excitation `exc` at `f_hz`.
pub fn seat_response(
    mats: &Matrices,
    exc: Excitation,
    rear_delay_s: f64,
    f_hz: f64,
) -> (Complex<f64>, Complex<f64>) {
    let (d, a) = response(mats, exc, rear_delay_s, f_hz);
    (d[Dof::Seat as usize], a[Dof::Seat as usize])
}

/// One frequency of a seat sweep.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrfPoint {
    /// Frequency (Hz).
    pub f_hz: f64,
    /// Seat displacement per metre of road (complex).
    pub seat_disp: Complex<f64>,
    /// Seat acceleration per metre of road, (m/s²)/m (complex).
    pub seat_acc: Complex<f64>,
}

/// Seat response at each frequency of `freqs_hz`.
pub fn sweep(
    mats: &Matrices,
    exc: Excitation,
    rear_delay_s: f64,
    freqs_hz: &[f64],
) -> Vec<FrfPoint> {
    freqs_hz
        .iter()
        .map(|&f| {
            let (seat_disp, seat_acc) = seat_response(mats, exc, rear_delay_s, f);
            FrfPoint {
                f_hz: f,
                seat_disp,
                seat_acc,
            }
        })
        .collect()
}

/// `n` log-spaced frequencies from `fmin` to `fmax` inclusive (n ≥ 2, 0 < fmin < fmax).
pub fn log_frequencies(fmin: f64, fmax: f64, n: usize) -> Vec<f64> {
    let (a, b) = (fmin.ln(), fmax.ln());
    (0..n)
        .map(|i| (a + (b - a) * i as f64 / (n.max(2) - 1) as f64).exp())
        .collect()
}

/// Magnitude in decibels, 20 log10 |x|.
pub fn db(x: Complex<f64>) -> f64 {
    20.0 * x.norm().log10()
}

/// Which seat quantity a peak search looks at.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SeatQuantity {
    /// Seat displacement, m/m.
    Displacement,
    /// Seat acceleration, (m/s²)/m.
    Acceleration,
}

/// A maximum of a seat transfer function's magnitude.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Peak {
    /// Frequency of the maximum (Hz).
    pub f_hz: f64,
    /// Magnitude there (dB).
    pub gain_db: f64,
}

/// Global maximum of |seat quantity| over [fmin, fmax]: the best of `n` log-spaced points, refined
/// by golden-section search on log f between its neighbours (so it is accurate to far below the
/// grid spacing, provided the grid resolves the peak).
pub fn seat_peak(
    mats: &Matrices,
    exc: Excitation,
    rear_delay_s: f64,
    quantity: SeatQuantity,
    (fmin, fmax): (f64, f64),
    n: usize,
) -> Peak {
    let gain = |f: f64| {
        let (d, a) = seat_response(mats, exc, rear_delay_s, f);
        db(match quantity {
            SeatQuantity::Displacement => d,
            SeatQuantity::Acceleration => a,
        })
    };
    let freqs = log_frequencies(fmin, fmax, n);
    let gains: Vec<f64> = freqs.iter().map(|&f| gain(f)).collect();
    let best = (0..gains.len())
        .max_by(|&i, &j| gains[i].total_cmp(&gains[j]))
        .expect("at least one frequency");
    let mut lo = freqs[best.saturating_sub(1)].ln();
    let mut hi = freqs[(best + 1).min(freqs.len() - 1)].ln();
    let g = (5f64.sqrt() - 1.0) / 2.0;
    for _ in 0..60 {
        let x1 = hi - g * (hi - lo);
        let x2 = lo + g * (hi - lo);
        if gain(x1.exp()) < gain(x2.exp()) {
            lo = x1;
        } else {
            hi = x2;
        }
    }
    let f = (0.5 * (lo + hi)).exp();
    let (f, gain_db) = if gain(f) >= gains[best] {
        (f, gain(f))
    } else {
        (freqs[best], gains[best])
    };
    Peak { f_hz: f, gain_db }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::VehicleParams;

    #[test]
    fn static_receptance_is_rigid_lift() {
        // At ω → 0 the car follows a uniform road lift rigidly (K⁻¹ Kr · 1 = heave of 1 m).
        let mats = Matrices::assemble(&VehicleParams::default());
        let h = receptance(&mats, 1e-6);
        for i in 0..NDOF {
            let sum: Complex<f64> = (0..NWHEEL).map(|w| h[(i, w)]).sum();
            let want = if i == 2 || i == 3 { 0.0 } else { 1.0 };
            assert!(
                (sum.re - want).abs() < 1e-6 && sum.im.abs() < 1e-6,
                "dof {i}: {sum}"
            );
        }
    }

    #[test]
    fn same_track_input_is_front_plus_delayed_rear() {
        let mats = Matrices::assemble(&VehicleParams::default());
        let (t, f) = (0.353, 3.3);
        let h = receptance(&mats, f);
        let (d, _) = seat_response(&mats, Excitation::SameTrack { left: true }, t, f);
        let want = h[(0, 1)] + h[(0, 3)] * Complex::from_polar(1.0, -omega(f) * t);
        assert!((d - want).norm() < 1e-15 * want.norm().max(1.0));
    }

    #[test]
    fn peak_search_beats_a_fine_grid_from_a_coarse_one() {
        let mats = Matrices::assemble(&VehicleParams::paper_table2());
        let (exc, t) = (Excitation::Wheel(1), 0.35);
        for q in [SeatQuantity::Displacement, SeatQuantity::Acceleration] {
            let pk = seat_peak(&mats, exc, t, q, (0.5, 20.0), 60);
            let fine = log_frequencies(0.5, 20.0, 3_000); // 0.12 % spacing
            let (fbest, gbest) = fine
                .iter()
                .map(|&f| {
                    let (d, a) = seat_response(&mats, exc, t, f);
                    (
                        f,
                        db(if q == SeatQuantity::Displacement {
                            d
                        } else {
                            a
                        }),
                    )
                })
                .fold((0.0, f64::MIN), |b, x| if x.1 > b.1 { x } else { b });
            assert!(pk.gain_db >= gbest - 1e-6, "{q:?}: {pk:?} vs grid {gbest}");
            assert!(
                (pk.f_hz - fbest).abs() < 1e-3 * fbest,
                "{q:?}: {pk:?} vs {fbest}"
            );
        }
    }

    #[test]
    fn log_frequencies_span_the_band() {
        let f = log_frequencies(0.1, 30.0, 5);
        assert_eq!(f.len(), 5);
        assert!((f[0] - 0.1).abs() < 1e-12 && (f[4] - 30.0).abs() < 1e-9);
        assert!((f[2] - (0.1f64 * 30.0).sqrt()).abs() < 1e-9);
    }
}
