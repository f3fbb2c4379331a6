//! `fullcar exposure --trade-offs` through the built binary: the figures are the library's
//! (`sim::trade_offs`, checked against the frequency response in tests/sim_trade_offs.rs) for the
//! same drive, the text names each, and the flags are bounded and refused where meaningless.

mod cli_support;
use cli_support::fullcar;

use fullcar::road::MeasuredRoad;
use fullcar::sim::{RoadSource, SimConfig, Simulator};
use fullcar::solver::SolverKind;
use serde_json::Value;
use std::sync::Arc;

/// A 3 Hz sine road at 10 m/s (wavelength 10/3 m, amplitude 20 mm), both tracks alike.
fn sine_rows() -> Vec<(f64, f64, f64)> {
    (0..=40_000)
        .map(|i| {
            let x = i as f64 * 0.01;
            let z = 0.02 * (2.0 * std::f64::consts::PI * x * 0.3).sin();
            (x, z, z)
        })
        .collect()
}

#[test]
fn exposure_trade_offs_are_the_library_figures_of_the_same_drive() {
    let dir = std::env::temp_dir().join(format!("fullcar-trade-offs-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("sine.csv");
    let rows = sine_rows();
    let text: String = rows
        .iter()
        .map(|(x, l, r)| format!("{x},{l},{r}\n"))
        .collect();
    std::fs::write(&file, format!("distance,left,right\n{text}")).unwrap();
    let args = [
        "exposure",
        "--road-file",
        file.to_str().unwrap(),
        "--duration",
        "20",
        "--trade-offs",
        "--end-stop-gap",
        "0.002",
    ];
    let (ok, out, err) = fullcar(&[&args[..], &["--json"]].concat());
    assert!(ok, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    let t = &v["run"]["trade_offs"];

    // The CSV's text is what the CLI reads: the library gets the same numbers through it.
    let parsed: Vec<(f64, f64, f64)> = text
        .lines()
        .map(|l| {
            let c: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
            (c[0], c[1], c[2])
        })
        .collect();
    let mut sim = Simulator::new(SimConfig {
        solver: SolverKind::StateSpace,
        road: RoadSource::Measured(Arc::new(MeasuredRoad::new(&parsed).unwrap())),
        exposure_duration: 4.0 * 3600.0,
        ..SimConfig::default()
    })
    .unwrap();
    sim.set_speed(10.0).unwrap();
    // exposure measures the seat's three axes on its main run too.
    sim.enable_seat_axes().unwrap();
    sim.enable_trade_offs(0.002).unwrap();
    sim.advance(20.0).unwrap();
    let lib = sim.trade_offs().unwrap();
    let num = |k: &str| t[k].as_f64().unwrap_or_else(|| panic!("{k}: {t}"));
    let list = |k: &str| -> Vec<f64> {
        t[k].as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect()
    };
    // The same drive up to round-off (the CLI reads the file and advances in chunks itself;
    // measured: 2 units in the last place).
    let same = |k: &str, got: &[f64], want: &[f64]| {
        for (g, w) in got.iter().zip(want) {
            assert!((g - w).abs() <= 1e-12 * w.abs(), "{k}: {g} against {w}");
        }
        assert_eq!(got.len(), want.len());
    };
    same(
        "seat_value_pct",
        &[num("seat_value_pct")],
        &[lib.seat_pct.unwrap()],
    );
    same(
        "seat_travel_rms_m",
        &[num("seat_travel_rms_m")],
        &[lib.travel_rms],
    );
    same(
        "seat_travel_peak_m",
        &[num("seat_travel_peak_m")],
        &[lib.travel_peak],
    );
    same(
        "beyond_end_stop_share",
        &[num("beyond_end_stop_share")],
        &[lib.beyond_gap],
    );
    same(
        "suspension_rms_m",
        &list("suspension_rms_m"),
        &lib.deflection_rms,
    );
    same(
        "suspension_peak_m",
        &list("suspension_peak_m"),
        &lib.deflection_peak,
    );
    same(
        "dynamic_tire_load_ratio",
        &list("dynamic_tire_load_ratio"),
        &lib.tire_load_rms,
    );
    // The seat-surface aw is the run's own (the same Wk samples from the start).
    assert_eq!(num("aw_seat_m_s2"), v["run"]["aw_m_s2"].as_f64().unwrap());
    assert!(lib.beyond_gap > 0.0 && lib.beyond_gap < 1.0, "{lib:?}");

    let (ok, text, err) = fullcar(&args);
    assert!(ok, "{err}");
    for line in [
        "SEAT value (ISO 10326-1) =",
        "seat travel relative to its mount: r.m.s.",
        "beyond the end stops at +-2 mm",
        "suspension working space r.m.s. (mm): FR",
        "dynamic tire load r.m.s. / static load: FR",
    ] {
        assert!(text.contains(line), "missing {line:?} in\n{text}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn trade_off_flags_are_bounded_and_refused_where_meaningless() {
    for gap in ["0", "0.0005", "0.6", "nan", "-0.05", "inf"] {
        let (ok, _, err) = fullcar(&[
            "exposure",
            "--duration",
            "1",
            "--no-spread",
            "--trade-offs",
            "--end-stop-gap",
            gap,
        ]);
        assert!(!ok, "--end-stop-gap {gap} was accepted");
        assert!(
            err.contains("--end-stop-gap") && err.contains("[0.001, 0.5] m"),
            "{gap}: {err}"
        );
    }
    let (ok, _, err) = fullcar(&["exposure", "--duration", "1", "--end-stop-gap", "0.03"]);
    assert!(!ok && err.contains("--trade-offs"), "{err}");
    let (ok, _, err) = fullcar(&["exposure", "--method", "spectral", "--trade-offs"]);
    assert!(!ok && err.contains("--trade-offs has no meaning"), "{err}");
    let (ok, _, err) = fullcar(&[
        "exposure",
        "--trade-offs",
        "--step",
        "0.002",
        "--duration",
        "1",
    ]);
    assert!(!ok && err.contains("1 kHz"), "{err}");
}
