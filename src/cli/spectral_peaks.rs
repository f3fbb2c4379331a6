//! `exposure --method spectral`: the Gaussian estimates of the seat z's crest factor and MTVV
//! over one drive of `--duration` (`spectral::daily`), labelled with their assumption.

use crate::spectral::{self, daily, Drive, Output, Weighted};
use serde::Serialize;

/// What the estimates assume.
const METHOD: &str = "Gaussian estimates: crest factor by Davenport's largest peak of 2 nu0 T \
                      crossings, nu0 = sqrt(m2/m0) of the Wk-weighted PSD; MTVV as the largest of \
                      T / 1 s independent 1-s running mean squares, each a scaled chi-square with \
                      the window's exact variance";

/// The seat z's peak estimates for one drive.
#[derive(Debug, Serialize)]
pub struct PeakEstimates {
    /// Drive duration T (s).
    pub duration_s: f64,
    /// Rice's zero up-crossing rate of the weighted z (Hz).
    pub zero_upcrossing_rate_hz: f64,
    /// Estimated crest factor max |a_w| / aw (null when 2 nu0 T <= e).
    pub crest_factor: Option<f64>,
    /// Estimated MTVV (m/s²; null for T <= e s).
    pub mtvv_m_s2: Option<f64>,
    /// How they were obtained.
    pub method: &'static str,
}

/// The estimates for the weighted seat z `z` of `drive` over `duration_s`.
pub fn estimate(drive: &Drive, z: &Weighted, duration_s: f64) -> Result<PeakEstimates, String> {
    let mtvv = daily::gaussian_mtvv(drive, Output::SeatZ, duration_s)
        .map_err(|e: spectral::SpectralError| e.to_string())?;
    Ok(PeakEstimates {
        duration_s,
        zero_upcrossing_rate_hz: daily::zero_upcrossing_rate_hz(z),
        crest_factor: daily::gaussian_crest_factor(z, duration_s),
        mtvv_m_s2: mtvv.map(|m| m.mtvv),
        method: METHOD,
    })
}

/// The text lines.
pub fn print(p: &PeakEstimates) {
    let opt = |v: Option<f64>, digits: usize| {
        v.map_or("- (drive too short)".to_string(), |v| {
            format!("{v:.digits$}")
        })
    };
    println!(
        "  estimates for one drive of {} s (Gaussian, z): MTVV {} m/s2, crest factor {} \
         (zero up-crossing rate {:.3} Hz)",
        p.duration_s,
        opt(p.mtvv_m_s2, 3),
        opt(p.crest_factor, 2),
        p.zero_upcrossing_rate_hz
    );
}
