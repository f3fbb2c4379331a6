//! The stationary PSD in one-third-octave bands: each band against a direct quadrature of the
//! public PSD over its edges, and the bands together against the mean square of the range they
//! cover.

use fullcar::model::VehicleParams;
use fullcar::road::{RoadClass, RoadSpec};
use fullcar::spectral::{self, bands, octave, Drive, Output};

fn drive() -> Drive {
    Drive {
        vehicle: VehicleParams::default(),
        road: RoadSpec::iso8608(RoadClass::E, 1),
        speed_m_s: 10.0,
    }
}

/// Composite Simpson in ln f over [lo, hi] with `n` (even) intervals of the public PSD:
/// (∫ S df, ∫ |W|² S df), independent of the adaptive quadrature.
fn simpson(d: &Drive, o: Output, lo: f64, hi: f64, n: usize) -> (f64, f64) {
    let (a, b) = (lo.ln(), hi.ln());
    let h = (b - a) / n as f64;
    let (mut s, mut sw) = (0.0, 0.0);
    for i in 0..=n {
        let x = a + i as f64 * h;
        let w = if i == 0 || i == n {
            1.0
        } else if i % 2 == 1 {
            4.0
        } else {
            2.0
        };
        let (p, pw) = spectral::psd(d, o, x.exp()).unwrap();
        s += w * p * x.exp();
        sw += w * pw * x.exp();
    }
    (s * h / 3.0, sw * h / 3.0)
}

#[test]
fn each_band_is_the_psd_integrated_over_its_edges() {
    let d = drive();
    // The PSD is 0 outside the road's band [n_min |v|, n_max |v|]: Simpson's rule runs over the
    // part inside (it would not resolve the step).
    let road = RoadSpec::iso8608(RoadClass::E, 1);
    let (f1, f2) = (road.n_min * 10.0, road.n_max * 10.0);
    let list = octave::third_octave_bands(0.5, 80.0).unwrap();
    for o in [Output::SeatZ, Output::SeatX, Output::Pitch] {
        let v = bands::band_mean_squares(&d, o, &list, 1e-9).unwrap();
        for b in &v {
            let (lo, hi) = (b.band.lower_hz.max(f1), b.band.upper_hz.min(f2));
            let (s, sw) = if lo < hi {
                simpson(&d, o, lo, hi, 400)
            } else {
                (0.0, 0.0)
            };
            let rel = |x: f64, y: f64| {
                if y == 0.0 {
                    x.abs()
                } else {
                    (x / y - 1.0).abs()
                }
            };
            assert!(
                rel(b.mean_square, s) < 1e-6 && rel(b.weighted_mean_square, sw) < 1e-6,
                "{o:?} {} Hz: {} {} against {s} {sw}",
                b.band.nominal_hz,
                b.mean_square,
                b.weighted_mean_square
            );
        }
    }
}

#[test]
fn the_bands_add_up_to_the_mean_square_of_the_range_they_cover() {
    let d = drive();
    // The road's band at 10 m/s is inside 0.1 .. 400 Hz, whose bands cover it whole.
    let list = octave::third_octave_bands(0.1, 400.0).unwrap();
    let s = spectral::stationary(&d, &Output::SEAT, 1e-9).unwrap();
    for r in &s.responses {
        let v = bands::band_mean_squares(&d, r.output, &list, 1e-9).unwrap();
        let ms: f64 = v.iter().map(|b| b.mean_square).sum();
        let wms: f64 = v.iter().map(|b| b.weighted_mean_square).sum();
        let w = r.weighted.unwrap();
        assert!(
            (ms / r.mean_square - 1.0).abs() < 1e-7,
            "{:?}: {ms} {}",
            r.output,
            r.mean_square
        );
        assert!(
            (wms / w.mean_square - 1.0).abs() < 1e-7,
            "{:?}: {wms} {}",
            r.output,
            w.mean_square
        );
    }
    // A narrower range holds less: the band values are not the whole response's.
    let part = octave::third_octave_bands(1.0, 2.0).unwrap();
    let v = bands::band_mean_squares(&d, Output::SeatZ, &part, 1e-9).unwrap();
    let ms: f64 = v.iter().map(|b| b.mean_square).sum();
    assert!(ms < 0.9 * s.responses[0].mean_square, "{ms}");
}
