//! A measured road: heights of the two wheel tracks sampled along the distance, e.g. a profilometer
//! survey, instead of the synthetic ISO 8608 profile.
//!
//! Between samples the height is linear in the distance, so the rate under a wheel is the
//! segment's slope times the speed (what the tire damper sees, paper eq. 6) and the road
//! acceleration is zero within a segment (the slope jumps at the samples). The profile is placed so
//! that the car starts with its rear axle on the first sample: a front-axle distance x (the
//! simulator's, 0 at the start) reads the profile at `first + wheelbase + x`, the rear axle at
//! `first + x`. Outside the samples the end heights are held (zero slope); a run that needs them
//! is refused by its driver ([`MeasuredRoad::check_covers`]) instead of silently driving on a flat
//! road.

use super::Road;
use std::fmt;
use std::sync::Arc;

/// The road a simulator drives on: the streamed ISO 8608 profile or a measured one (shared, the
/// samples are read-only). The synthetic road stays inline (no `Box`): it is sampled every step.
#[allow(clippy::large_enum_variant)]
#[derive(Clone)]
pub enum Terrain {
    /// The synthetic two-track profile.
    Synthetic(Road),
    /// Measured samples.
    Measured(Arc<MeasuredRoad>),
}

impl Terrain {
    /// See [`Road::wheels`] and [`MeasuredRoad::wheels`].
    #[inline]
    pub fn wheels(&mut self, x_front: f64, wheelbase: f64, speed: f64) -> ([f64; 4], [f64; 4]) {
        match self {
            Self::Synthetic(r) => r.wheels(x_front, wheelbase, speed),
            Self::Measured(m) => m.wheels(x_front, wheelbase, speed),
        }
    }

    /// Road accelerations under the wheels at constant speed: v² z'' for the synthetic road,
    /// zero within the segments of a measured one.
    pub fn wheel_accelerations(&mut self, x_front: f64, wheelbase: f64, speed: f64) -> [f64; 4] {
        match self {
            Self::Synthetic(r) => r.wheel_accelerations(x_front, wheelbase, speed),
            Self::Measured(_) => [0.0; 4],
        }
    }
}

/// A defect of a measured profile: the sample (0-based) and column (0 distance, 1 left, 2 right
/// height) at fault.
#[derive(Debug, Clone, PartialEq)]
pub struct MeasuredError {
    /// Sample index, 0-based.
    pub index: usize,
    /// Column: 0 distance, 1 left height, 2 right height.
    pub column: usize,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for MeasuredError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "sample {}, column {}: {}",
            self.index + 1,
            self.column + 1,
            self.message
        )
    }
}

impl std::error::Error for MeasuredError {}

/// Two-track heights (m) at increasing distances (m).
#[derive(Debug, Clone, PartialEq)]
pub struct MeasuredRoad {
    x: Vec<f64>,
    /// [right, left] per sample, the order of the synthetic road's tracks (FR, FL wheels).
    z: Vec<[f64; 2]>,
}

impl MeasuredRoad {
    /// Builds the profile from samples `(distance, left height, right height)`; distances must be
    /// finite and strictly increasing, heights finite, and there must be at least two samples.
    pub fn new(samples: &[(f64, f64, f64)]) -> Result<Self, MeasuredError> {
        let bad = |index, column, message: String| MeasuredError {
            index,
            column,
            message,
        };
        if samples.len() < 2 {
            return Err(bad(
                samples.len(),
                0,
                format!("a road needs at least two samples, {} given", samples.len()),
            ));
        }
        for (i, &(x, l, r)) in samples.iter().enumerate() {
            if !x.is_finite() {
                return Err(bad(i, 0, format!("distance {x} is not finite")));
            }
            if i > 0 && x <= samples[i - 1].0 {
                return Err(bad(
                    i,
                    0,
                    format!(
                        "distance {x} m does not increase (previous sample: {} m)",
                        samples[i - 1].0
                    ),
                ));
            }
            for (c, z) in [(1, l), (2, r)] {
                if !z.is_finite() {
                    return Err(bad(i, c, format!("height {z} is not finite")));
                }
            }
        }
        Ok(Self {
            x: samples.iter().map(|s| s.0).collect(),
            z: samples.iter().map(|s| [s.2, s.1]).collect(),
        })
    }

    /// First and last sample distance (m).
    pub fn span(&self) -> (f64, f64) {
        (self.x[0], self.x[self.x.len() - 1])
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.x.len()
    }

    /// Always false: a profile has at least two samples.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// The largest front-axle distance (m) the samples cover for `wheelbase` (m).
    pub fn front_axle_limit(&self, wheelbase: f64) -> f64 {
        let (first, last) = self.span();
        last - first - wheelbase
    }

    /// Checks that the samples cover a drive of `distance` (m, front axle) with `wheelbase` (m);
    /// the error gives both lengths.
    pub fn check_covers(&self, distance: f64, wheelbase: f64) -> Result<(), String> {
        let (first, last) = self.span();
        let needed = distance + wheelbase;
        if needed <= last - first {
            Ok(())
        } else {
            Err(format!(
                "the road covers {:.3} m ({first} m to {last} m) but the run needs {needed:.3} m \
                 (distance driven {distance:.3} m + wheelbase {wheelbase:.3} m, rear axle starting on the first sample)",
                last - first
            ))
        }
    }

    /// Heights [right, left] and slopes d z/dx at profile distance `d` (m): linear between samples
    /// (at a sample, the slope of the segment that starts there, so the rear axle on the first
    /// sample already sees the first segment), end heights held outside.
    #[inline]
    fn eval(&self, d: f64) -> ([f64; 2], [f64; 2]) {
        let n = self.x.len();
        if d.is_nan() || d < self.x[0] {
            return (self.z[0], [0.0; 2]);
        }
        if d >= self.x[n - 1] {
            return (self.z[n - 1], [0.0; 2]);
        }
        // Largest i with x[i] <= d (0 <= i <= n - 2).
        let i = self.x.partition_point(|&x| x <= d) - 1;
        let (x0, x1) = (self.x[i], self.x[i + 1]);
        let (z0, z1) = (self.z[i], self.z[i + 1]);
        let w = 1.0 / (x1 - x0);
        let s = [(z1[0] - z0[0]) * w, (z1[1] - z0[1]) * w];
        let t = d - x0;
        ([z0[0] + s[0] * t, z0[1] + s[1] * t], s)
    }

    /// Heights and vertical rates under FR, FL, RR, RL for the front axle at `x_front` (m from the
    /// start) moving at `speed`: rate = slope × speed, the rear axle `wheelbase` behind.
    #[inline]
    pub fn wheels(&self, x_front: f64, wheelbase: f64, speed: f64) -> ([f64; 4], [f64; 4]) {
        let rear = self.x[0] + x_front;
        let (zf, sf) = self.eval(rear + wheelbase);
        let (zr, sr) = self.eval(rear);
        (
            [zf[0], zf[1], zr[0], zr[1]],
            [sf[0] * speed, sf[1] * speed, sr[0] * speed, sr[1] * speed],
        )
    }

    /// A deterministic digest of the samples (for snapshot fingerprints): FNV-1a over the bits.
    pub fn digest(&self) -> u64 {
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        let all = self.x.iter().chain(self.z.iter().flatten());
        for v in all {
            for b in v.to_bits().to_le_bytes() {
                h ^= u64::from(b);
                h = h.wrapping_mul(0x0100_0000_01b3);
            }
        }
        h
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linear_between_samples_with_the_slope_as_rate() {
        // Left rises 1 cm per m, right falls 2 cm per m, from x = 10 m.
        let r =
            MeasuredRoad::new(&[(10.0, 0.0, 0.0), (12.0, 0.02, -0.04), (20.0, 0.02, 0.0)]).unwrap();
        // Front axle 0.5 m from the start, wheelbase 1 m: front at 11.5 m, rear at 10.5 m.
        let (z, zd) = r.wheels(0.5, 1.0, 10.0);
        let close = |a: f64, b: f64| (a - b).abs() < 1e-15;
        assert!(close(z[0], -0.03) && close(z[1], 0.015), "{z:?}");
        assert!(close(z[2], -0.01) && close(z[3], 0.005), "{z:?}");
        assert!(close(zd[0], -0.2) && close(zd[1], 0.1), "{zd:?}");
        // In the second segment: right slope +0.04/8 m, left flat.
        let (z, zd) = r.wheels(3.0, 1.0, 2.0);
        assert!(
            close(z[0], -0.04 + 0.005 * 2.0) && close(z[1], 0.02),
            "{z:?}"
        );
        assert!(close(zd[0], 0.01) && close(zd[1], 0.0), "{zd:?}");
        // At a sample the height is the sample's.
        let (z, _) = r.wheels(1.0, 1.0, 1.0);
        assert_eq!([z[0], z[1]], [-0.04, 0.02]);
        // Beyond the end: held, no slope.
        let (z, zd) = r.wheels(100.0, 1.0, 10.0);
        assert_eq!((z[0], zd[0]), (0.0, 0.0));
        assert_eq!(r.front_axle_limit(1.0), 9.0);
        assert!(r.check_covers(9.0, 1.0).is_ok());
        let e = r.check_covers(9.5, 1.0).unwrap_err();
        assert!(
            e.contains("covers 10.000 m") && e.contains("needs 10.500 m"),
            "{e}"
        );
    }

    #[test]
    fn malformed_profiles_name_sample_and_column() {
        let e = MeasuredRoad::new(&[(0.0, 0.0, 0.0)]).unwrap_err();
        assert_eq!(e.index, 1);
        let e =
            MeasuredRoad::new(&[(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (1.0, 0.0, 0.0)]).unwrap_err();
        assert_eq!((e.index, e.column), (2, 0));
        assert!(e.message.contains("does not increase"), "{e}");
        let e = MeasuredRoad::new(&[(0.0, 0.0, 0.0), (1.0, 0.0, f64::NAN)]).unwrap_err();
        assert_eq!((e.index, e.column), (1, 2));
    }
}
