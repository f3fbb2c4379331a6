//! `fullcar spectrum`: the seat's acceleration PSD and its one-third-octave bands by the
//! stationary method (`spectral::psd_curve`, `spectral::bands`), beside Welch's estimate of a
//! time-domain drive of the same car, road and speed (`spectral::welch`, `spectral::time_run`).
//! Files only with `--out`: psd.csv, bands.csv and the figure spectrum.svg / spectrum.png.

use super::common::{check_duration, DriveArgs};
use super::plot::{write_svg, Panel, Series};
use crate::num::Num;
use crate::sim::RoadSource;
use crate::spectral::octave::{self, Band, MAX_BAND_HZ, MIN_BAND_HZ};
use crate::spectral::{self, bands, time_run, welch, Drive, Output};
use serde::Serialize;
use std::fmt::Write as _;
use std::path::PathBuf;

/// Arguments of `spectrum`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Shared options; road, speed, internal step and seed (the step and seed of the time run).
    #[command(flatten)]
    pub opts: DriveArgs,
    /// Simulated time of the time-domain run (after 5 s of settling): seconds or with a unit
    /// (`10min`), at least --segment, at most one day.
    #[arg(long, default_value_t = 600.0, allow_hyphen_values = true, value_parser = super::limits::seconds)]
    pub duration: f64,
    /// Welch segment length (s), 1 to 1000 s: the frequency spacing of psd.csv is 1 / segment.
    #[arg(long, default_value_t = 20.0, allow_hyphen_values = true, value_parser = super::limits::seconds)]
    pub segment: f64,
    /// Lowest frequency and band centre (Hz), 0.1 to 400.
    #[arg(long, default_value_t = 0.5, allow_hyphen_values = true)]
    pub fmin: f64,
    /// Highest frequency and band centre (Hz), 0.1 to 400, above --fmin; with the time run at
    /// most a quarter of the sampling rate 1 / --step.
    #[arg(long, default_value_t = 80.0, allow_hyphen_values = true)]
    pub fmax: f64,
    /// The stationary method only: no time-domain run.
    #[arg(long, conflicts_with_all = ["duration", "seed", "step"])]
    pub no_welch: bool,
    /// Directory for psd.csv, bands.csv, spectrum.svg and spectrum.png; nothing is written
    /// without it.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Overwrite files in --out that fullcar did not write there.
    #[arg(long)]
    pub force: bool,
}

/// Shortest Welch segment (s): a 1 Hz spacing, already wider than every band below 5 Hz.
pub const MIN_SEGMENT_S: f64 = 1.0;
/// Longest Welch segment (s): a resolution of 1 mHz is finer than any band.
pub const MAX_SEGMENT_S: f64 = 1000.0;
/// The files `--out` receives.
const FILES: [&str; 4] = ["psd.csv", "bands.csv", "spectrum.svg", "spectrum.png"];

/// One axis's band values (r.m.s., in `unit`).
#[derive(Debug, Serialize)]
pub struct AxisBand {
    /// The output's name (`seat.a`, ...).
    pub output: String,
    /// Its unit.
    pub unit: &'static str,
    /// Unweighted r.m.s. in the band, stationary method.
    pub rms_spectral: f64,
    /// ISO 2631-1 weighted r.m.s. in the band (axis factor not applied), stationary method.
    pub weighted_rms_spectral: f64,
    /// Unweighted r.m.s. from Welch's estimate (null without the time run).
    pub rms_welch: Option<f64>,
    /// Weighted r.m.s. from Welch's estimate.
    pub weighted_rms_welch: Option<f64>,
}

/// One band.
#[derive(Debug, Serialize)]
pub struct BandRow {
    /// Band number x (f = 10^(x/10) Hz; in bands.csv).
    #[serde(skip)]
    pub band: i32,
    /// Nominal centre (Hz, ISO 266).
    pub nominal_hz: f64,
    /// Exact centre (Hz).
    pub centre_hz: f64,
    /// Lower edge (Hz).
    pub lower_hz: f64,
    /// Upper edge (Hz).
    pub upper_hz: f64,
    /// Per axis, in the order of the seat's outputs (z, x, y, roll, pitch).
    pub axes: Vec<AxisBand>,
}

/// Per axis totals over the bands.
#[derive(Debug, Serialize)]
pub struct AxisTotal {
    /// The output's name (`seat.a`, ...).
    pub output: String,
    /// Its unit.
    pub unit: &'static str,
    /// Weighting (`Wk`, `Wd`, `We`).
    pub weighting: String,
    /// Weighted r.m.s. over the bands, stationary (unit).
    pub weighted_rms_spectral: f64,
    /// Weighted r.m.s. over the bands from Welch's estimate.
    pub weighted_rms_welch: Option<f64>,
}

/// The time-domain run and its Welch estimate.
#[derive(Debug, Serialize)]
pub struct WelchRun {
    /// Simulated time recorded (s), after the settling time.
    pub duration_s: f64,
    /// Settling time dropped before recording (s).
    pub settle_s: f64,
    /// Segment length (s).
    pub segment_s: f64,
    /// Segments averaged (in the text; the JSON's key rule takes counts it lists).
    #[serde(skip)]
    pub segments: usize,
    /// Equivalent degrees of freedom of each estimate.
    pub dof: f64,
    /// Road seed of the run.
    pub seed: u64,
}

/// The report.
#[derive(Debug, Serialize)]
pub struct Report {
    /// Gd(n0) (m³).
    pub gd_n0_m3: f64,
    /// Speed (m/s).
    pub speed_m_s: f64,
    /// Frequency range (Hz).
    pub fmin_hz: f64,
    /// Highest frequency (Hz).
    pub fmax_hz: f64,
    /// Frequency spacing of the PSD (Hz).
    pub resolution_hz: f64,
    /// The time run, null with --no-welch.
    pub welch: Option<WelchRun>,
    /// Totals over the bands.
    pub totals: Vec<AxisTotal>,
    /// The bands.
    pub bands: Vec<BandRow>,
    /// Files written.
    pub files: Vec<PathBuf>,
}

fn check(a: &Args) -> Result<(), String> {
    let ok = |f: f64| f.is_finite() && (MIN_BAND_HZ..=MAX_BAND_HZ).contains(&f);
    if !(ok(a.fmin) && ok(a.fmax) && a.fmin < a.fmax) {
        return Err(format!(
            "--fmin {} --fmax {} are invalid: need {MIN_BAND_HZ} <= fmin < fmax <= {MAX_BAND_HZ} \
             Hz (the one-third-octave bands of ISO 2631-1 Table 3)",
            Num(a.fmin),
            Num(a.fmax)
        ));
    }
    if !(a.segment.is_finite() && (MIN_SEGMENT_S..=MAX_SEGMENT_S).contains(&a.segment)) {
        return Err(format!(
            "--segment {} s is invalid: must be in [{MIN_SEGMENT_S}, {MAX_SEGMENT_S}] s (the \
             PSD's spacing is 1 / segment)",
            Num(a.segment)
        ));
    }
    let v = a.opts.drive.speed;
    if !(v.is_finite() && v.abs() >= spectral::MIN_SPEED && v.abs() <= crate::sim::MAX_SPEED) {
        return Err(format!(
            "--speed {}: |speed| must be in [{}, {}] m/s (a standing car has no road input; \
             negative drives backwards)",
            Num(v),
            spectral::MIN_SPEED,
            crate::sim::MAX_SPEED
        ));
    }
    if a.no_welch {
        return Ok(());
    }
    check_duration(a.duration, a.opts.drive.step)?;
    if a.duration < a.segment {
        return Err(format!(
            "--duration {} s is shorter than --segment {} s: Welch's estimate needs one segment \
             at least (many for a steady estimate)",
            Num(a.duration),
            Num(a.segment)
        ));
    }
    // Welch's estimate near f_s / 2 folds in what lies above it: a quarter of f_s keeps clear.
    let nyquist = 0.25 / a.opts.drive.step;
    if a.fmax > nyquist {
        return Err(format!(
            "--fmax {} Hz is above a quarter of the time run's sampling rate, 1 / (4 --step) = {} \
             Hz: lower --fmax, take a smaller --step, or --no-welch",
            Num(a.fmax),
            Num(nyquist)
        ));
    }
    Ok(())
}

/// The squared weighting |W(f)|² of a seat output (1 without one).
fn weight(o: Output) -> impl Fn(f64) -> f64 {
    let w = o.axis().and_then(|a| a.weighting);
    move |f| w.map_or(1.0, |w| w.analog_response(f).norm_sqr())
}

/// Runs `spectrum`.
pub fn run(a: &Args) -> Result<(), String> {
    check(a)?;
    let cfg = a.opts.config("spectrum", super::params::DRIVE)?;
    let RoadSource::Builtin(road) = cfg.road.clone() else {
        return Err("internal: the drive's road is the built-in one".into());
    };
    if let Some(dir) = &a.out {
        super::out_dir::claim(dir, &FILES, &[], "spectrum", a.force)?;
    }
    let drive = Drive {
        vehicle: cfg.vehicle,
        road: road.clone(),
        speed_m_s: a.opts.drive.speed,
    };
    let err = |e: spectral::SpectralError| e.to_string();
    let list = octave::third_octave_bands(a.fmin, a.fmax).expect("range checked");
    // Samples per segment: even, as Welch's half overlap needs.
    let h = a.opts.drive.step;
    let n = 2 * ((a.segment / h / 2.0).round() as usize).max(welch::MIN_SEGMENT / 2);
    let df = 1.0 / (n as f64 * h);
    let k0 = (a.fmin / df).ceil() as usize;
    let freqs: Vec<f64> = (k0.max(1)..)
        .map(|k| k as f64 * df)
        .take_while(|f| *f <= a.fmax)
        .collect();
    let est = if a.no_welch {
        None
    } else {
        let rec = time_run::seat_signals(&cfg, drive.speed_m_s, a.duration)?;
        let per: Result<Vec<_>, String> = rec
            .signals
            .iter()
            .map(|(_, x)| welch::welch(x, rec.sample_rate_hz, n))
            .collect();
        Some(per?)
    };
    let mut spectral_psd = Vec::new();
    let mut band_values = Vec::new();
    for o in Output::SEAT {
        spectral_psd.push(spectral::psd_curve(&drive, o, &freqs).map_err(err)?);
        band_values.push(
            bands::band_mean_squares(&drive, o, &list, spectral::DEFAULT_TOLERANCE).map_err(err)?,
        );
    }
    // Welch's value at each of `freqs` (its bins are the same frequencies k df).
    let welch_at = |i: usize| -> Option<Vec<f64>> {
        est.as_ref().map(|e| {
            let w = &e[i];
            freqs
                .iter()
                .map(|f| w.psd[(f / df).round() as usize])
                .collect()
        })
    };
    let welch_psd: Vec<Option<Vec<f64>>> = (0..Output::SEAT.len()).map(welch_at).collect();
    let band_welch = |i: usize, b: &Band, g: &dyn Fn(f64) -> f64| {
        est.as_ref()
            .map(|e| octave::sampled_band_mean_square(&e[i].frequencies_hz, &e[i].psd, b, g))
    };
    let rows: Vec<BandRow> = list
        .iter()
        .enumerate()
        .map(|(j, b)| BandRow {
            band: b.index,
            nominal_hz: b.nominal_hz,
            centre_hz: b.centre_hz,
            lower_hz: b.lower_hz,
            upper_hz: b.upper_hz,
            axes: Output::SEAT
                .iter()
                .enumerate()
                .map(|(i, &o)| {
                    let v = &band_values[i][j];
                    let g = weight(o);
                    AxisBand {
                        output: o.name(),
                        unit: o.unit(),
                        rms_spectral: v.mean_square.sqrt(),
                        weighted_rms_spectral: v.weighted_mean_square.sqrt(),
                        rms_welch: band_welch(i, b, &|_| 1.0).map(f64::sqrt),
                        weighted_rms_welch: band_welch(i, b, &g).map(f64::sqrt),
                    }
                })
                .collect(),
        })
        .collect();
    let totals = Output::SEAT
        .iter()
        .enumerate()
        .map(|(i, &o)| {
            let name = o.name();
            let sum = |f: &dyn Fn(&AxisBand) -> Option<f64>| -> Option<f64> {
                rows.iter()
                    .map(|r| f(&r.axes[i]).map(|v| v * v))
                    .sum::<Option<f64>>()
                    .map(f64::sqrt)
            };
            AxisTotal {
                unit: o.unit(),
                weighting: o
                    .axis()
                    .and_then(|a| a.weighting)
                    .map_or("-".into(), |w| format!("{w:?}")),
                weighted_rms_spectral: sum(&|b| Some(b.weighted_rms_spectral)).unwrap_or(0.0),
                weighted_rms_welch: sum(&|b| b.weighted_rms_welch),
                output: name,
            }
        })
        .collect();
    let mut files = Vec::new();
    if let Some(dir) = &a.out {
        let write = |name: &str, text: String| {
            let p = dir.join(name);
            std::fs::write(&p, text).map_err(|e| format!("cannot write {}: {e}", p.display()))
        };
        write("psd.csv", psd_csv(&freqs, &spectral_psd, &welch_psd))?;
        write("bands.csv", bands_csv(&rows, est.is_some()))?;
        let svg = dir.join("spectrum.svg");
        write_svg(
            &svg,
            &panels(&freqs, &spectral_psd, &welch_psd, &band_values),
            (1000, 2400),
        )?;
        super::out_dir::record(dir, &FILES)?;
        files.extend(FILES.iter().map(|f| dir.join(f)));
    }
    let report = Report {
        gd_n0_m3: road.gd_n0,
        speed_m_s: drive.speed_m_s,
        fmin_hz: a.fmin,
        fmax_hz: a.fmax,
        resolution_hz: df,
        welch: est.as_ref().map(|e| WelchRun {
            duration_s: a.duration,
            settle_s: time_run::SETTLE_S,
            segment_s: n as f64 * h,
            segments: e[0].segments,
            dof: e[0].dof,
            seed: a.opts.drive.seed,
        }),
        totals,
        bands: rows,
        files,
    };
    a.opts.common.emit(&report, || print_report(&report))
}

/// psd.csv: `f [Hz]`, then per axis its stationary PSD and (with the time run) Welch's, in
/// unit²/Hz (the unit in brackets).
fn psd_csv(freqs: &[f64], spectral: &[Vec<(f64, f64)>], welch: &[Option<Vec<f64>>]) -> String {
    let mut s = String::from("f [Hz]");
    for (o, w) in Output::SEAT.iter().zip(welch) {
        let (n, u) = (o.name(), o.unit());
        let _ = write!(s, ",{n} spectral [({u})2/Hz]");
        if w.is_some() {
            let _ = write!(s, ",{n} welch [({u})2/Hz]");
        }
    }
    s.push('\n');
    for (k, f) in freqs.iter().enumerate() {
        let _ = write!(s, "{f}");
        for (sp, w) in spectral.iter().zip(welch) {
            let _ = write!(s, ",{:e}", sp[k].0);
            if let Some(w) = w {
                let _ = write!(s, ",{:e}", w[k]);
            }
        }
        s.push('\n');
    }
    s
}

/// bands.csv: the band's number, nominal and exact centre and edges (Hz), then per axis the
/// unweighted and weighted r.m.s. (axis factor not applied), stationary and (with the time run)
/// Welch's.
fn bands_csv(rows: &[BandRow], welch: bool) -> String {
    let mut s = String::from("band,nominal [Hz],centre [Hz],lower [Hz],upper [Hz]");
    for o in Output::SEAT {
        let (n, u) = (o.name(), o.unit());
        let _ = write!(s, ",{n} rms spectral [{u}],{n} weighted rms spectral [{u}]");
        if welch {
            let _ = write!(s, ",{n} rms welch [{u}],{n} weighted rms welch [{u}]");
        }
    }
    s.push('\n');
    for r in rows {
        let _ = write!(
            s,
            "{},{},{},{},{}",
            r.band, r.nominal_hz, r.centre_hz, r.lower_hz, r.upper_hz
        );
        for b in &r.axes {
            let _ = write!(s, ",{:e},{:e}", b.rms_spectral, b.weighted_rms_spectral);
            if let (Some(a), Some(w)) = (b.rms_welch, b.weighted_rms_welch) {
                let _ = write!(s, ",{a:e},{w:e}");
            }
        }
        s.push('\n');
    }
    s
}

/// Decades drawn below a panel's highest value (Welch's leakage outside the road's band lies
/// ten and more below; it would flatten the curves).
const DECADES: f64 = 6.0;

/// One log-log panel per axis (log10 of the PSD on the y axis): the stationary PSD, Welch's
/// estimate and the bands' mean square per hertz as steps, [`DECADES`] deep.
fn panels(
    freqs: &[f64],
    spectral: &[Vec<(f64, f64)>],
    welch: &[Option<Vec<f64>>],
    bands: &[Vec<bands::BandValue>],
) -> Vec<Panel> {
    let log = |v: f64| if v > 0.0 { v.log10() } else { f64::NAN };
    Output::SEAT
        .iter()
        .enumerate()
        .map(|(i, o)| {
            let mut series = vec![Series::solid(
                "stationary (spectral) PSD",
                freqs
                    .iter()
                    .zip(&spectral[i])
                    .map(|(f, p)| (*f, log(p.0)))
                    .collect(),
            )];
            if let Some(w) = &welch[i] {
                series.push(Series::solid(
                    "Welch estimate of the time run",
                    freqs.iter().zip(w).map(|(f, p)| (*f, log(*p))).collect(),
                ));
            }
            let steps = bands[i]
                .iter()
                .flat_map(|b| {
                    let d = log(b.mean_square / (b.band.upper_hz - b.band.lower_hz));
                    [(b.band.lower_hz, d), (b.band.upper_hz, d)]
                })
                .collect();
            series.push(Series::dashed(
                "1/3-octave bands (mean square / width)",
                steps,
            ));
            let top = series
                .iter()
                .flat_map(|s| s.points.iter().map(|p| p.1))
                .filter(|y| y.is_finite())
                .fold(f64::NEG_INFINITY, f64::max);
            for s in &mut series {
                s.points
                    .iter_mut()
                    .filter(|p| p.1 < top - DECADES)
                    .for_each(|p| p.1 = f64::NAN);
            }
            let u = o.unit();
            Panel {
                title: format!("{} PSD (unweighted), 1/3-octave bands dashed", o.name()),
                x_label: "frequency (Hz)".into(),
                y_label: format!("log10 PSD (({u})2/Hz)"),
                log_x: true,
                series,
            }
        })
        .collect()
}

fn print_report(r: &Report) {
    println!(
        "Seat acceleration spectra by the stationary method{}: {}, {} m/s, {} .. {} Hz, spacing {} Hz",
        if r.welch.is_some() {
            " beside Welch's estimate of a time-domain run"
        } else {
            ""
        },
        super::common::road_words(r.gd_n0_m3),
        Num(r.speed_m_s),
        Num(r.fmin_hz),
        Num(r.fmax_hz),
        Num(r.resolution_hz)
    );
    if let Some(w) = &r.welch {
        println!(
            "  time run: seed {}, {} s after {} s settling, {} Hann segments of {} s at 50 % \
             overlap, {:.0} degrees of freedom per estimate",
            w.seed,
            Num(w.duration_s),
            Num(w.settle_s),
            w.segments,
            Num(w.segment_s),
            w.dof
        );
    }
    println!("  weighted r.m.s. over the bands (axis factors not applied):");
    for t in &r.totals {
        let w = t
            .weighted_rms_welch
            .map_or(String::new(), |w| format!(", Welch {w:.4}"));
        println!(
            "    {:<15} {:>3}: spectral {:.4}{w} {}",
            t.output, t.weighting, t.weighted_rms_spectral, t.unit
        );
    }
    println!("  one-third-octave bands, weighted r.m.s. of seat z, x, y (spectral / Welch):");
    println!(
        "    {:>8} {:>19} {:>19} {:>19}",
        "Hz", "seat.a", "seat.a_x", "seat.a_y"
    );
    for b in &r.bands {
        let cell = |i: usize| {
            let v = &b.axes[i];
            match v.weighted_rms_welch {
                Some(w) => format!("{:.4} / {w:.4}", v.weighted_rms_spectral),
                None => format!("{:.4}", v.weighted_rms_spectral),
            }
        };
        println!(
            "    {:>8} {:>19} {:>19} {:>19}",
            Num(b.nominal_hz).to_string(),
            cell(0),
            cell(1),
            cell(2)
        );
    }
    if r.files.is_empty() {
        println!(
            "no files written (--out DIR writes psd.csv, bands.csv, spectrum.svg and spectrum.png there)"
        );
    } else {
        let list: Vec<String> = r.files.iter().map(|f| f.display().to_string()).collect();
        println!("wrote {}", list.join(", "));
    }
}
