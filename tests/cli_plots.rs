//! The figures through the built binary: file sizes bounded by the plot's width (long traces
//! decimated), a PNG beside every SVG, readable log-axis ticks and the FRF's phase, extra
//! channels on request, and the paper-step figure saying that central differences were refused.
//! Sizes and presence only, not pixels.

use std::path::{Path, PathBuf};
use std::process::Command;

fn fullcar(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_fullcar"))
        .args(args)
        .output()
        .expect("run fullcar");
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

struct Dir(PathBuf);
impl Dir {
    fn new(tag: &str) -> Self {
        Self(std::env::temp_dir().join(format!("fullcar-plot-{tag}-{}", std::process::id())))
    }
    fn s(&self) -> &str {
        self.0.to_str().unwrap()
    }
}
impl Drop for Dir {
    fn drop(&mut self) {
        std::fs::remove_dir_all(&self.0).ok();
    }
}

fn size(p: &Path) -> u64 {
    std::fs::metadata(p)
        .unwrap_or_else(|e| panic!("{}: {e}", p.display()))
        .len()
}

/// A PNG file of about the figure's size (the signature and the IHDR width and height).
fn assert_png(p: &Path, w: u32, h: u32) {
    let b = std::fs::read(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    assert_eq!(&b[..8], b"\x89PNG\r\n\x1a\n", "{}", p.display());
    let be = |i: usize| u32::from_be_bytes([b[i], b[i + 1], b[i + 2], b[i + 3]]);
    assert_eq!((be(16), be(20)), (w, h), "{}", p.display());
    assert!(
        b.len() > 10_000,
        "{}: {} bytes is an empty figure",
        p.display(),
        b.len()
    );
}

#[test]
fn a_long_simulation_draws_a_bounded_svg_and_a_png() {
    let d = Dir::new("sim");
    fullcar(&["simulate", "--duration", "60", "--out", d.s()]);
    // 60 000 rows of 3 methods: the undecimated SVG was 10 MB; the envelope is bounded by the
    // 8 panels' pixel columns.
    let svg = size(&d.0.join("simulate.svg"));
    assert!(svg < 1_500_000, "simulate.svg is {svg} bytes");
    // Eight panels and one note line (the methods overlap; differences below).
    assert_png(&d.0.join("simulate.png"), 1000, 260 * 8 + 20);
}

#[test]
fn the_frf_figure_has_readable_log_ticks_phase_and_a_png() {
    let d = Dir::new("frf");
    fullcar(&["frf", "--out", d.s()]);
    let svg = std::fs::read_to_string(d.0.join("frf.svg")).unwrap();
    for tick in ["0.1", "0.2", "0.5", "1", "2", "5", "10", "20"] {
        assert!(
            svg.contains(&format!(">\n{tick}\n</text>")),
            "tick {tick} missing"
        );
    }
    assert!(svg.contains("Seat displacement phase") && svg.contains("phase (degrees)"));
    assert_png(&d.0.join("frf.png"), 900, 1900);
    let csv = std::fs::read_to_string(d.0.join("frf.csv")).unwrap();
    assert!(csv
        .lines()
        .next()
        .unwrap()
        .contains(",disp_phase_deg_fr,acc_phase_deg_fr"));
}

#[test]
fn frf_channels_on_request() {
    let d = Dir::new("chan");
    let out = fullcar(&[
        "frf",
        "--channels",
        "body,suspension_fr",
        "--json",
        "--out",
        d.s(),
    ]);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["channels"]["body"]["unit"], "m/m");
    let db = v["channels"]["suspension_fr"]["by_excitation"]["both_tracks"]["db"]
        .as_array()
        .unwrap();
    assert_eq!(db.len(), 600);
    let csv = std::fs::read_to_string(d.0.join("frf_channels.csv")).unwrap();
    assert!(csv.starts_with("f_hz,body_db_fr,body_phase_deg_fr"));
    assert_png(&d.0.join("frf_channels.png"), 900, 840);
    // Quasi-static: a slow road under all four wheels lifts the body with them, the suspension
    // hardly deflects.
    let low = db[0].as_f64().unwrap();
    let body = v["channels"]["body"]["by_excitation"]["both_tracks"]["db"][0]
        .as_f64()
        .unwrap();
    assert!(
        body.abs() < 0.5 && low < -40.0,
        "body {body} dB, suspension {low} dB"
    );
}

#[test]
fn the_paper_step_figure_says_central_differences_were_refused() {
    let d = Dir::new("step");
    fullcar(&[
        "simulate",
        "--step",
        "0.08825",
        "--duration",
        "20",
        "--out",
        d.s(),
    ]);
    let svg = std::fs::read_to_string(d.0.join("simulate.svg")).unwrap();
    assert!(
        svg.contains("cfd refused, not drawn"),
        "no note in the figure"
    );
    assert!(svg.contains("stability limit"));
    assert!(d.0.join("simulate.png").exists());
}
