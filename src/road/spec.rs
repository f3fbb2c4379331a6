//! The road's spectral description: ISO 8608 displacement PSD, band, left/right coherence, seed.

use super::class::{Bound, RoadClass, N0};

/// Default lower band edge, cycles/m (wavelength 91 m).
pub const DEFAULT_N_MIN: f64 = 0.011;
/// Default upper band edge, cycles/m (wavelength 0.35 m).
pub const DEFAULT_N_MAX: f64 = 2.83;
/// Default coherence cut-off nl of paper eq. 2 (after Fossati et al.), cycles/m.
pub const DEFAULT_COHERENCE_CUTOFF: f64 = 0.2;
/// Largest accepted band ratio n_max / n_min: it sets the synthesis block size.
pub const MAX_BAND_RATIO: f64 = 4096.0;
/// Largest accepted n_max, cycles/m (1 cm wavelength): it sets the sample spacing.
pub const MAX_N_MAX: f64 = 100.0;
/// Smallest accepted spatial frequency bound, cycles/m (a 1000 km wavelength): the FMU's
/// modelDescription min of road.n_min and road.n_max.
pub const MIN_N: f64 = 1e-6;

/// How the paper's left/right coherence gamma(n) (eq. 2) is read; a modelling assumption, since
/// the paper's eq. 3 admits both (`road.coherence_model`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum CoherenceModel {
    /// gamma is the ordinary coherence |Gxy| / sqrt(Gxx Gyy): the cross-spectrum is gamma Gd, and
    /// per line right = gamma left + sqrt(1 − gamma²) independent (code 0, the default).
    #[default]
    Ordinary,
    /// gamma is the squared coherence |Gxy|² / (Gxx Gyy), as several road generators use: the
    /// cross-spectrum is sqrt(gamma) Gd, and right = sqrt(gamma) left + sqrt(1 − gamma)
    /// independent. The tracks are more alike, the car rolls less (code 1).
    Squared,
}

impl CoherenceModel {
    /// The FMU/CLI code: 0 ordinary, 1 squared.
    pub fn code(self) -> i64 {
        match self {
            Self::Ordinary => 0,
            Self::Squared => 1,
        }
    }

    /// Inverse of [`Self::code`]; the error names `road.coherence_model` and the allowed codes.
    pub fn from_code(code: i64) -> Result<Self, RoadError> {
        match code {
            0 => Ok(Self::Ordinary),
            1 => Ok(Self::Squared),
            _ => Err(RoadError::new(
                "road.coherence_model",
                code as f64,
                "0 (ordinary coherence: cross-spectrum gamma Gd) or 1 (squared coherence: sqrt(gamma) Gd)",
            )),
        }
    }
}

/// Everything that defines a road: same spec, same profile, bit for bit.
#[derive(Clone, Debug, PartialEq)]
pub struct RoadSpec {
    /// Gd(n0) in m^3 at n0 = 0.1 cycles/m (`road.Gd_n0`).
    pub gd_n0: f64,
    /// PSD exponent w of Gd(n) = Gd(n0) (n / n0)^-w (`road.waviness`), ISO 8608: 2.
    pub waviness: f64,
    /// Lower edge of the spatial band, cycles/m (`road.n_min`).
    pub n_min: f64,
    /// Upper edge of the spatial band, cycles/m (`road.n_max`).
    pub n_max: f64,
    /// nl of paper eq. 2, cycles/m (`road.coherence_cutoff`); 0 gives independent tracks.
    pub coherence_cutoff: f64,
    /// Seed of the ChaCha20 phase streams (`road.seed`).
    pub seed: u64,
    /// How gamma(n) is read (`road.coherence_model`).
    pub coherence_model: CoherenceModel,
}

/// A road spec value outside its allowed range, named by its FMU variable.
#[derive(Clone, Debug, PartialEq)]
pub struct RoadError {
    field: &'static str,
    value: f64,
    allowed: String,
}

impl RoadError {
    fn new(field: &'static str, value: f64, allowed: impl Into<String>) -> Self {
        RoadError {
            field,
            value,
            allowed: allowed.into(),
        }
    }

    /// FMU variable name of the offending field, e.g. `road.n_min`.
    pub fn field(&self) -> &'static str {
        self.field
    }

    /// The rejected value.
    pub fn value(&self) -> f64 {
        self.value
    }
}

impl std::fmt::Display for RoadError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} = {} is invalid: must be {}",
            self.field, self.value, self.allowed
        )
    }
}

impl std::error::Error for RoadError {}

impl RoadSpec {
    /// Class value (geometric mean) of `class`, waviness 2, band 0.011-2.83 cycles/m, nl = 0.2.
    pub fn iso8608(class: RoadClass, seed: u64) -> Self {
        RoadSpec {
            gd_n0: class.gd_n0(Bound::Mean),
            waviness: 2.0,
            n_min: DEFAULT_N_MIN,
            n_max: DEFAULT_N_MAX,
            coherence_cutoff: DEFAULT_COHERENCE_CUTOFF,
            seed,
            coherence_model: CoherenceModel::Ordinary,
        }
    }

    /// Checks every field; the error names the first bad one, its value and its allowed range.
    pub fn validate(&self) -> Result<(), RoadError> {
        let ok = |v: f64, lo: f64, hi: f64| v.is_finite() && v > lo && v <= hi;
        // ISO 8608 class H spans 0.131-0.524 m^3 (geometric mean 0.262 m^3 = 262144e-6).
        if !ok(self.gd_n0, 0.0, 1.0) {
            return Err(RoadError::new(
                "road.Gd_n0",
                self.gd_n0,
                "finite, > 0 and <= 1 m^3 (ISO 8608 class H is 0.262)",
            ));
        }
        if !(self.waviness.is_finite() && (0.5..=5.0).contains(&self.waviness)) {
            return Err(RoadError::new(
                "road.waviness",
                self.waviness,
                "finite and in [0.5, 5] (ISO 8608: 2)",
            ));
        }
        if !(self.n_max.is_finite() && (MIN_N..=MAX_N_MAX).contains(&self.n_max)) {
            return Err(RoadError::new(
                "road.n_max",
                self.n_max,
                format!("finite, >= {MIN_N:e} and <= {MAX_N_MAX} cycles/m"),
            ));
        }
        if !(self.n_min.is_finite() && self.n_min >= MIN_N && self.n_min < self.n_max) {
            return Err(RoadError::new(
                "road.n_min",
                self.n_min,
                format!("finite, >= {MIN_N:e} and < road.n_max (= {})", self.n_max),
            ));
        }
        if self.n_max / self.n_min > MAX_BAND_RATIO {
            return Err(RoadError::new(
                "road.n_min",
                self.n_min,
                format!(
                    ">= road.n_max / {MAX_BAND_RATIO} (= {}) so that the band spans at most 12 octaves",
                    self.n_max / MAX_BAND_RATIO
                ),
            ));
        }
        if !(self.coherence_cutoff.is_finite() && (0.0..=100.0).contains(&self.coherence_cutoff)) {
            return Err(RoadError::new(
                "road.coherence_cutoff",
                self.coherence_cutoff,
                "finite and in [0, 100] cycles/m",
            ));
        }
        Ok(())
    }

    /// One-sided displacement PSD Gd(n) = Gd(n0) (n / n0)^-w in m^3 inside the band, 0 outside
    /// (ISO 8608; paper eq. 1 in spatial form).
    pub fn psd(&self, n: f64) -> f64 {
        if n < self.n_min || n > self.n_max {
            0.0
        } else {
            self.gd_n0 * (n / N0).powf(-self.waviness)
        }
    }

    /// Left/right coherence gamma(n) = nl^2 / (nl^2 + n^2) (paper eq. 2 in spatial form), read as
    /// the ordinary coherence |Gxy| / sqrt(Gxx Gyy) (see the module docs).
    pub fn coherence(&self, n: f64) -> f64 {
        let nl2 = self.coherence_cutoff * self.coherence_cutoff;
        if nl2 == 0.0 {
            0.0
        } else {
            nl2 / (nl2 + n * n)
        }
    }

    /// Per spectral line at `n`, the weights (a, b) of right = a left + b independent (equal
    /// amplitudes, independent phases, a² + b² = 1 so the right track keeps Gd): the magnitude
    /// coherence of the tracks is a, which is gamma (ordinary) or sqrt(gamma) (squared).
    pub fn track_mixing(&self, n: f64) -> (f64, f64) {
        let gamma = self.coherence(n);
        match self.coherence_model {
            CoherenceModel::Ordinary => (gamma, (1.0 - gamma * gamma).sqrt()),
            CoherenceModel::Squared => (gamma.sqrt(), (1.0 - gamma).sqrt()),
        }
    }

    /// Profile variance in m^2: the integral of Gd over the band.
    pub fn variance(&self) -> f64 {
        self.band_power(self.n_min, self.n_max)
    }

    /// Integral of Gd(n) over [a, b] clipped to the band, in m^2 (closed form).
    pub fn band_power(&self, a: f64, b: f64) -> f64 {
        let (a, b) = (a.max(self.n_min), b.min(self.n_max));
        if b <= a {
            return 0.0;
        }
        let w = self.waviness;
        let scale = self.gd_n0 * N0.powf(w);
        if (w - 1.0).abs() < 1e-12 {
            scale * (b / a).ln()
        } else {
            scale * (b.powf(1.0 - w) - a.powf(1.0 - w)) / (1.0 - w)
        }
    }
}
