//! `fullcar frf`: seat transmissibility like paper Figure 3 — CSV, two-panel SVG and the peaks.

use super::common::Common;
use super::frf_channels::phase_deg;
use super::plot::{write_svg, Panel, Series};
use crate::model::frf::{
    db, log_frequencies, rear_delay, seat_peak, sweep, Excitation, FrfPoint, Peak, SeatQuantity,
};
use crate::model::Matrices;
use serde_json::json;
use std::fmt::Write as _;
use std::path::PathBuf;

/// Arguments of `frf`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    /// Shared options.
    pub common: Common,
    /// Vehicle speed (m/s): sets the rear-wheel delay wheelbase / speed; negative drives
    /// backwards (the rear wheels lead).
    #[arg(long, default_value_t = 10.0, allow_hyphen_values = true)]
    pub speed: f64,
    /// Lowest frequency (Hz), at least 0.001.
    #[arg(long, default_value_t = 0.1, allow_hyphen_values = true)]
    pub fmin: f64,
    /// Highest frequency (Hz), at most 1000.
    #[arg(long, default_value_t = 30.0, allow_hyphen_values = true)]
    pub fmax: f64,
    /// Number of log-spaced frequencies.
    #[arg(long, default_value_t = 600, allow_hyphen_values = true, value_parser = super::limits::points)]
    pub points: usize,
    /// Directory for frf.csv, frf.svg and frf.png (created if missing); nothing is written
    /// without it.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Other responses to tabulate and plot (frf_channels.csv/.svg/.png): `all` or a list of
    /// seat, body, pitch, roll, wheel_fr .. wheel_rl, suspension_fr .. suspension_rl.
    #[arg(long)]
    pub channels: Option<String>,
}

/// The curves drawn and tabulated: Figure 3's six plus both tracks in phase.
const CURVES: [Excitation; 7] = {
    let f = Excitation::FIGURE3;
    [f[0], f[1], f[2], f[3], f[4], f[5], Excitation::BothTracks]
};

fn check(a: &Args) -> Result<(), String> {
    if let Some(c) = &a.channels {
        super::frf_channels::parse(c)?;
    }
    let vmax = crate::sim::MAX_SPEED;
    if !(a.speed.is_finite() && a.speed != 0.0 && a.speed.abs() <= vmax) {
        return Err(format!(
            "--speed {} is invalid: must be non-zero and within -{vmax} .. {vmax} m/s (negative \
             drives backwards); a standing car has no road input",
            a.speed
        ));
    }
    let (lo, hi) = (super::limits::MIN_FRF_HZ, super::limits::MAX_FRF_HZ);
    if !(a.fmin.is_finite()
        && a.fmax.is_finite()
        && lo <= a.fmin
        && a.fmin < a.fmax
        && a.fmax <= hi)
    {
        return Err(format!(
            "--fmin {} --fmax {} are invalid: need {lo} <= fmin < fmax <= {hi} Hz (the lumped \
             model's wheel hop is near 13 Hz; ISO 2631-1 weights up to 80 Hz)",
            a.fmin, a.fmax
        ));
    }
    if a.points < 2 {
        return Err(format!("--points {} is invalid: must be >= 2", a.points));
    }
    Ok(())
}

/// Runs `frf`.
pub fn run(a: &Args) -> Result<(), String> {
    check(a)?;
    let p = a.common.vehicle("frf")?;
    let mats = Matrices::assemble(&p);
    let delay = rear_delay(p.wheelbase(), a.speed);
    let freqs = log_frequencies(a.fmin, a.fmax, a.points);
    let curves: Vec<Vec<FrfPoint>> = CURVES
        .iter()
        .map(|&e| sweep(&mats, e, delay, &freqs))
        .collect();
    let band = (a.fmin, a.fmax);
    let n_search = a.points.max(400);
    let peaks: Vec<(Peak, Peak)> = CURVES
        .iter()
        .map(|&e| {
            (
                seat_peak(&mats, e, delay, SeatQuantity::Displacement, band, n_search),
                seat_peak(&mats, e, delay, SeatQuantity::Acceleration, band, n_search),
            )
        })
        .collect();
    // Same-track notches: ω|T| an odd multiple of π (driving backwards the rear leads by |T|).
    let notches: Vec<f64> = (0..)
        .map(|k| (2 * k + 1) as f64 / (2.0 * delay.abs()))
        .take_while(|&f| f <= a.fmax)
        .filter(|&f| f >= a.fmin)
        .collect();

    let mut files = Vec::new();
    if let Some(out) = &a.out {
        std::fs::create_dir_all(out)
            .map_err(|e| format!("cannot create {}: {e}", out.display()))?;
        let csv_path = out.join("frf.csv");
        let svg_path = out.join("frf.svg");
        std::fs::write(&csv_path, csv(&freqs, &curves))
            .map_err(|e| format!("cannot write {}: {e}", csv_path.display()))?;
        write_svg(&svg_path, &panels(&curves, a.speed, &freqs), (900, 1900))?;
        let png_path = svg_path.with_extension("png");
        files.extend([csv_path, svg_path, png_path]);
    }
    let channels = match &a.channels {
        Some(list) => {
            let (json, written) = channels(a, &p, &mats, delay, &freqs, list)?;
            files.extend(written);
            Some(json)
        }
        None => None,
    };

    if a.common.json {
        // One value of every point of every curve, keyed by the curve's label.
        let by_curve = |value: fn(&FrfPoint) -> f64| {
            CURVES
                .iter()
                .zip(&curves)
                .map(|(e, c)| (e.label(), json!(c.iter().map(value).collect::<Vec<_>>())))
                .collect::<serde_json::Map<_, _>>()
        };
        let mut out = json!({
            "speed_m_s": a.speed,
            "lf_m": p.lf,
            "rear_delay_s": delay,
            "files": files,
            "channels": channels,
            "same_track_notches_hz": notches,
            "peaks": CURVES.iter().zip(&peaks).map(|(e, (d, acc))| json!({
                "excitation": e.label(),
                "displacement": { "f_hz": d.f_hz, "gain_db": d.gain_db },
                "acceleration": { "f_hz": acc.f_hz, "gain_db": acc.gain_db },
            })).collect::<Vec<_>>(),
            "curves": {
                "f_hz": freqs,
                "seat_displacement_db": by_curve(|q| db(q.seat_disp)),
                "seat_acceleration_db": by_curve(|q| db(q.seat_acc)),
                "seat_displacement_phase_deg": by_curve(|q| phase_deg(q.seat_disp)),
                "seat_acceleration_phase_deg": by_curve(|q| phase_deg(q.seat_acc)),
            },
        });
        super::linearised::add_json(&p, &mut out);
        return super::json::emit(&out);
    }

    super::linearised::print(&p);
    if a.speed > 0.0 {
        println!(
            "Seat transmissibility at {} m/s (rear delay {:.4} s, lf = {} m)",
            a.speed, delay, p.lf
        );
    } else {
        println!(
            "Seat transmissibility driving backwards at {} m/s (the rear wheels lead by {:.4} s, \
             lf = {} m)",
            -a.speed, -delay, p.lf
        );
    }
    println!(
        "{:>12} {:>14} {:>12} {:>14} {:>12}",
        "input", "disp peak Hz", "dB (m/m)", "acc peak Hz", "dB ((m/s2)/m)"
    );
    for (e, (d, acc)) in CURVES.iter().zip(&peaks) {
        println!(
            "{:>12} {:>14.4} {:>12.2} {:>14.4} {:>12.2}",
            e.label(),
            d.f_hz,
            d.gain_db,
            acc.f_hz,
            acc.gain_db
        );
    }
    let list: Vec<String> = notches.iter().map(|f| format!("{f:.3}")).collect();
    println!("same-track notches (2k+1) |v| / 2L: {} Hz", list.join(", "));
    if files.is_empty() {
        println!("no files written (--out DIR writes frf.csv, frf.svg and frf.png there)");
    } else {
        let list: Vec<String> = files.iter().map(|f| f.display().to_string()).collect();
        println!("wrote {}", list.join(", "));
    }
    Ok(())
}

fn csv(freqs: &[f64], curves: &[Vec<FrfPoint>]) -> String {
    let mut s = String::from("f_hz");
    for e in CURVES {
        let _ = write!(s, ",disp_db_{0},acc_db_{0}", e.label());
    }
    for e in CURVES {
        let _ = write!(s, ",disp_phase_deg_{0},acc_phase_deg_{0}", e.label());
    }
    s.push('\n');
    for (i, f) in freqs.iter().enumerate() {
        let _ = write!(s, "{f:.6}");
        for c in curves {
            let _ = write!(s, ",{:.6},{:.6}", db(c[i].seat_disp), db(c[i].seat_acc));
        }
        for c in curves {
            let _ = write!(
                s,
                ",{:.4},{:.4}",
                phase_deg(c[i].seat_disp),
                phase_deg(c[i].seat_acc)
            );
        }
        s.push('\n');
    }
    s
}

/// `--channels`: frf_channels.csv (dB and phase per channel and excitation) and one panel of
/// magnitudes per channel; returns the JSON member and the files written.
fn channels(
    a: &Args,
    p: &crate::model::VehicleParams,
    mats: &Matrices,
    delay: f64,
    freqs: &[f64],
    list: &str,
) -> Result<(serde_json::Value, Vec<PathBuf>), String> {
    use super::frf_channels::{db_curve, parse, value};
    let chans = parse(list)?;
    let mut csv = String::from("f_hz");
    let mut table: Vec<Vec<nalgebra::Complex<f64>>> = Vec::new();
    let mut json = serde_json::Map::new();
    let mut panels = Vec::new();
    for &ch in &chans {
        let mut member = serde_json::Map::new();
        let mut series = Vec::new();
        for e in CURVES {
            let z: Vec<_> = freqs
                .iter()
                .map(|&f| value(mats, p, ch, e, delay, f))
                .collect();
            let _ = write!(csv, ",{0}_db_{1},{0}_phase_deg_{1}", ch.name(), e.label());
            member.insert(
                e.label(),
                json!({ "db": db_curve(&z), "phase_deg": z.iter().map(|&v| phase_deg(v)).collect::<Vec<_>>() }),
            );
            let pts: Vec<(f64, f64)> = freqs.iter().copied().zip(db_curve(&z)).collect();
            series.push(match e {
                Excitation::Wheel(_) => Series::dashed(e.label(), pts),
                _ => Series::solid(e.label(), pts),
            });
            table.push(z);
        }
        json.insert(
            ch.name().to_string(),
            json!({ "unit": ch.unit(), "by_excitation": member }),
        );
        panels.push(Panel {
            title: format!("{} displacement per road input, {} m/s", ch.name(), a.speed),
            x_label: "frequency (Hz)".into(),
            y_label: format!("magnitude (dB, {})", ch.unit()),
            log_x: true,
            series,
        });
    }
    csv.push('\n');
    for (i, f) in freqs.iter().enumerate() {
        let _ = write!(csv, "{f:.6}");
        for z in &table {
            let _ = write!(csv, ",{:.6},{:.4}", db(z[i]), phase_deg(z[i]));
        }
        csv.push('\n');
    }
    let Some(out) = &a.out else {
        return Ok((serde_json::Value::Object(json), Vec::new()));
    };
    let csv_path = out.join("frf_channels.csv");
    let svg_path = out.join("frf_channels.svg");
    std::fs::write(&csv_path, csv)
        .map_err(|e| format!("cannot write {}: {e}", csv_path.display()))?;
    write_svg(&svg_path, &panels, (900, 420 * panels.len() as u32))?;
    let png = svg_path.with_extension("png");
    Ok((
        serde_json::Value::Object(json),
        vec![csv_path, svg_path, png],
    ))
}

/// Figure 3's panels: single wheels dashed, same-track and both-tracks solid; phases in
/// (-180, 180] with a break where they wrap.
fn panels(curves: &[Vec<FrfPoint>], speed: f64, freqs: &[f64]) -> [Panel; 4] {
    // Each Figure 3 curve as `points` draws it.
    type Points<'a> = dyn Fn(&[FrfPoint]) -> Vec<(f64, f64)> + 'a;
    let drawn = |points: &Points| -> Vec<Series> {
        CURVES
            .iter()
            .zip(curves)
            .map(|(e, c)| {
                let pts = points(c);
                match e {
                    Excitation::Wheel(_) => Series::dashed(e.label(), pts),
                    _ => Series::solid(e.label(), pts),
                }
            })
            .collect()
    };
    let seat = |q: &FrfPoint, acc: bool| if acc { q.seat_acc } else { q.seat_disp };
    let phase = |acc: bool| {
        drawn(&|c| {
            let z: Vec<_> = c.iter().map(|q| seat(q, acc)).collect();
            super::frf_channels::phase_curve(freqs, &z)
        })
    };
    let series = |acc: bool| drawn(&|c| c.iter().map(|q| (q.f_hz, db(seat(q, acc)))).collect());
    [
        Panel {
            title: format!("(a) Seat displacement, {speed} m/s"),
            x_label: "frequency (Hz)".into(),
            y_label: "magnitude (dB, m/m)".into(),
            log_x: true,
            series: series(false),
        },
        Panel {
            title: format!("(b) Seat vertical acceleration, {speed} m/s"),
            x_label: "frequency (Hz)".into(),
            y_label: "magnitude (dB, (m/s2)/m)".into(),
            log_x: true,
            series: series(true),
        },
        Panel {
            title: format!("(c) Seat displacement phase, {speed} m/s"),
            x_label: "frequency (Hz)".into(),
            y_label: "phase (degrees)".into(),
            log_x: true,
            series: phase(false),
        },
        Panel {
            title: format!("(d) Seat vertical acceleration phase, {speed} m/s"),
            x_label: "frequency (Hz)".into(),
            y_label: "phase (degrees)".into(),
            log_x: true,
            series: phase(true),
        },
    ]
}
