//! One-third-octave bands in base 10 (IEC 61260-1:2014 5.2 and 5.4; the bands of ISO 2631-1
//! Table 3): band x has the exact mid-band frequency f_m = f_r G^(x/3) with G = 10^(3/10) and
//! f_r = 1 Hz here (1000 Hz is band 30), i.e. f_m = 10^(x/10), and the edges
//! f_m G^(±1/6) = f_m 10^(±1/20), so the bands tile the axis without gap or overlap. The nominal
//! mid-band frequencies are the ISO 266 R10 preferred numbers (1, 1.25, 1.6, 2, 2.5, 3.15, 4, 5,
//! 6.3, 8 in each decade; IEC 61260-1 Annex E), the names on a band table.

/// ISO 266 R10 mantissas: the nominal mid-band frequencies of one decade (IEC 61260-1 Annex E).
const R10: [f64; 10] = [1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0];
/// Lowest nominal band centre accepted (Hz): band −10, the first of ISO 2631-1 Table 3 for Wk,
/// Wd and We.
pub const MIN_BAND_HZ: f64 = 0.1;
/// Highest nominal band centre accepted (Hz): band 26, the last of ISO 2631-1 Table 3.
pub const MAX_BAND_HZ: f64 = 400.0;

/// One one-third-octave band.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Band {
    /// Band number x (0 is 1 Hz, 10 is 10 Hz).
    pub index: i32,
    /// Nominal mid-band frequency (Hz), ISO 266 R10.
    pub nominal_hz: f64,
    /// Exact mid-band frequency 10^(x/10) (Hz).
    pub centre_hz: f64,
    /// Lower edge 10^((x − 1/2)/10) (Hz).
    pub lower_hz: f64,
    /// Upper edge 10^((x + 1/2)/10) (Hz).
    pub upper_hz: f64,
}

impl Band {
    /// Band number `x`.
    pub fn new(x: i32) -> Self {
        let decade = x.div_euclid(10);
        let nominal = R10[x.rem_euclid(10) as usize] * 10f64.powi(decade);
        let edge = |h: f64| 10f64.powf((f64::from(x) + h) / 10.0);
        Band {
            index: x,
            nominal_hz: nominal,
            centre_hz: edge(0.0),
            lower_hz: edge(-0.5),
            upper_hz: edge(0.5),
        }
    }
}

/// The bands whose nominal centres lie in [`f_lo`, `f_hi`] (Hz), in ascending order; `None`
/// unless MIN_BAND_HZ <= f_lo <= f_hi <= MAX_BAND_HZ.
pub fn third_octave_bands(f_lo: f64, f_hi: f64) -> Option<Vec<Band>> {
    if !(MIN_BAND_HZ..=MAX_BAND_HZ).contains(&f_lo)
        || !(MIN_BAND_HZ..=MAX_BAND_HZ).contains(&f_hi)
        || f_lo > f_hi
    {
        return None;
    }
    // Nominal values are within 1.3 % of the exact ones (3.15 against 3.162): one band's slack.
    let x = |f: f64| (10.0 * f.log10()).round() as i32;
    Some(
        (x(f_lo) - 1..=x(f_hi) + 1)
            .map(Band::new)
            .filter(|b| {
                b.nominal_hz >= f_lo * (1.0 - 1e-12) && b.nominal_hz <= f_hi * (1.0 + 1e-12)
            })
            .collect(),
    )
}

/// ∫ g(f) P(f) df over `band` of a PSD `psd` sampled at the equally spaced `freqs_hz` (a Welch
/// estimate): the bins with f_k in [lower, upper) times the spacing (rectangle rule; a band a few
/// bins wide is a coarse value). `g` is 1 or a weighting's |W(f)|².
pub fn sampled_band_mean_square(
    freqs_hz: &[f64],
    psd: &[f64],
    band: &Band,
    g: impl Fn(f64) -> f64,
) -> f64 {
    let df = match freqs_hz {
        [a, b, ..] => b - a,
        _ => return 0.0,
    };
    freqs_hz
        .iter()
        .zip(psd)
        .filter(|(f, _)| **f >= band.lower_hz && **f < band.upper_hz)
        .map(|(f, p)| g(*f) * p * df)
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nominal_centres_are_iso_266_and_the_edges_tile() {
        // IEC 61260-1:2014 Table E.1 / ISO 2631-1 Table 3 nominal mid-band frequencies.
        let nominal = [
            0.1, 0.125, 0.16, 0.2, 0.25, 0.315, 0.4, 0.5, 0.63, 0.8, 1.0, 1.25, 1.6, 2.0, 2.5,
            3.15, 4.0, 5.0, 6.3, 8.0, 10.0, 12.5, 16.0, 20.0, 25.0, 31.5, 40.0, 50.0, 63.0, 80.0,
            100.0, 125.0, 160.0, 200.0, 250.0, 315.0, 400.0,
        ];
        let b = third_octave_bands(0.1, 400.0).unwrap();
        let got: Vec<f64> = b.iter().map(|b| b.nominal_hz).collect();
        assert_eq!(got.len(), nominal.len());
        for (g, n) in got.iter().zip(nominal) {
            assert!((g / n - 1.0).abs() < 1e-12, "{g} {n}");
        }
        for w in b.windows(2) {
            assert!((w[0].upper_hz / w[1].lower_hz - 1.0).abs() < 1e-14);
        }
        for b in &b {
            // IEC 61260-1: the exact mid-band frequency is the geometric mean of the edges, and
            // the nominal value within the R10 rounding of it.
            assert!(((b.lower_hz * b.upper_hz).sqrt() / b.centre_hz - 1.0).abs() < 1e-14);
            assert!((b.nominal_hz / b.centre_hz - 1.0).abs() < 0.013, "{b:?}");
        }
        assert_eq!(Band::new(0).centre_hz, 1.0);
        assert!((Band::new(30).centre_hz - 1000.0).abs() < 1e-9);
    }

    #[test]
    fn out_of_range_is_refused() {
        assert!(third_octave_bands(0.05, 10.0).is_none());
        assert!(third_octave_bands(1.0, 500.0).is_none());
        assert!(third_octave_bands(10.0, 1.0).is_none());
        assert!(third_octave_bands(f64::NAN, 1.0).is_none());
        assert_eq!(third_octave_bands(0.5, 80.0).unwrap().len(), 23);
    }

    #[test]
    fn a_sampled_flat_psd_gives_its_level_times_the_bins_inside() {
        let f: Vec<f64> = (0..1000).map(|k| k as f64 * 0.01).collect();
        let p = vec![2.0; f.len()];
        let b = Band::new(0);
        let n = f
            .iter()
            .filter(|x| **x >= b.lower_hz && **x < b.upper_hz)
            .count();
        assert_eq!(n, 23);
        let ms = sampled_band_mean_square(&f, &p, &b, |_| 1.0);
        assert!((ms - 2.0 * 0.01 * n as f64).abs() < 1e-12);
    }
}
