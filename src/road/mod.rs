//! TEMPORARY stand-in (fmi branch only): the real module comes from main.

/// ISO 8608 class.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RoadClass(pub u8);

impl RoadClass {
    /// 1..8 = A..H.
    pub fn from_index(i: i64) -> Option<Self> {
        (1..=8).contains(&i).then_some(Self(i as u8))
    }
}

/// Road description.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RoadSpec {
    /// Gd(n0), m3.
    pub gd_n0: f64,
    /// Waviness.
    pub waviness: f64,
    /// n_min.
    pub n_min: f64,
    /// n_max.
    pub n_max: f64,
    /// Coherence cutoff.
    pub coherence_cutoff: f64,
    /// Seed.
    pub seed: u64,
}

impl RoadSpec {
    /// ISO 8608 class road.
    pub fn iso8608(class: RoadClass, seed: u64) -> Self {
        Self {
            gd_n0: 1e-6 * 4f64.powi(class.0 as i32 - 1) * 16.0,
            waviness: 2.0,
            n_min: 0.011,
            n_max: 2.83,
            coherence_cutoff: 0.2,
            seed,
        }
    }
}
