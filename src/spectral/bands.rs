//! The stationary PSD integrated over one-third-octave bands ([`super::octave`]): per band the
//! mean square ∫ S df and the ISO 2631-1 weighted mean square ∫ |W|² S df over its edges, by the
//! same adaptive quadrature and starting partition as the whole band ([`super::response`]), so
//! the bands' mean squares add up to the mean square of the range they cover.

use super::octave::Band;
use super::output::Output;
use super::quadrature;
use super::response::{check, evaluator, Drive, COMPONENTS, MAX_INTERVALS};
use super::SpectralError;

/// One band's stationary values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BandValue {
    /// The band.
    pub band: Band,
    /// ∫ S df over the band (unit²).
    pub mean_square: f64,
    /// ∫ |W|² S df over the band (unit², axis factor not applied; 0 without a weighting).
    pub weighted_mean_square: f64,
}

/// The band values of `output` on `drive` for `bands`, each integral to `rel_tol`; a band
/// outside the road's band is 0, one straddling its edge is integrated over the part inside.
pub fn band_mean_squares(
    drive: &Drive,
    output: Output,
    bands: &[Band],
    rel_tol: f64,
) -> Result<Vec<BandValue>, SpectralError> {
    check(drive, &[output], rel_tol)?;
    let ev = evaluator(drive, &[output]);
    let partition = ev.partition()?;
    let (f1, f2) = ev.input.band_hz();
    let mut buf = [0.0; COMPONENTS];
    bands
        .iter()
        .map(|&band| {
            let (lo, hi) = (band.lower_hz.max(f1).ln(), band.upper_hz.min(f2).ln());
            if lo >= hi {
                return Ok(BandValue {
                    band,
                    mean_square: 0.0,
                    weighted_mean_square: 0.0,
                });
            }
            let mut breaks = vec![lo];
            breaks.extend(partition.iter().copied().filter(|x| *x > lo && *x < hi));
            breaks.push(hi);
            let budget = MAX_INTERVALS.max(4 * breaks.len());
            let q = quadrature::integrate(&breaks, 2, rel_tol, budget, |x, out| {
                let f = x.exp();
                ev.densities(f, &mut buf);
                out[0] = buf[0] * f;
                out[1] = buf[2] * f;
            })
            .map_err(|u| SpectralError::Unconverged {
                output: format!("{} in the {} Hz band", output.name(), band.nominal_hz),
                relative_error: u.partial.relative_error(),
                tolerance: rel_tol,
                intervals: u.partial.intervals,
            })?;
            if !q.values.iter().all(|v| v.is_finite()) {
                return Err(SpectralError::Output(format!(
                    "{}: the response density is not finite in the {} Hz band",
                    output.name(),
                    band.nominal_hz
                )));
            }
            Ok(BandValue {
                band,
                mean_square: q.values[0],
                weighted_mean_square: q.values[1],
            })
        })
        .collect()
}
