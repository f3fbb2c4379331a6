//! `fullcar spectrum` as a user runs it: out-of-range flags refused with their range, the files
//! only with --out, and what the files hold (the bands add up, Welch's columns beside the
//! stationary ones).

mod cli_support;

use cli_support::{csv, fullcar};

#[test]
fn out_of_range_flags_are_refused_with_the_range() {
    for (args, want) in [
        (&["--fmin", "0.05"][..], "0.1 <= fmin < fmax <= 400 Hz"),
        (&["--fmax", "500"][..], "0.1 <= fmin < fmax <= 400 Hz"),
        (&["--fmin", "10", "--fmax", "5"][..], "fmin < fmax"),
        (&["--fmin", "nan"][..], "--fmin NaN"),
        (&["--segment", "0.5"][..], "[1, 1000] s"),
        (&["--segment", "2000"][..], "[1, 1000] s"),
        (&["--speed", "0"][..], "[0.01, 277] m/s"),
        (&["--speed", "-1e3"][..], "[0.01, 277] m/s"),
        (
            &["--duration", "10", "--segment", "20"][..],
            "shorter than --segment 20 s",
        ),
        (&["--duration", "2d"][..], "--duration"),
        (&["--fmax", "300"][..], "1 / (4 --step) = 250 Hz"),
        (&["--step", "0.01", "--fmax", "80"][..], "25 Hz"),
        (&["--no-welch", "--seed", "2"][..], "cannot be used with"),
        (&["--set", "road.Gd_n0=-1", "--no-welch"][..], "road.Gd_n0"),
    ] {
        let mut all = vec!["spectrum"];
        all.extend_from_slice(args);
        let (ok, _, err) = fullcar(&all);
        assert!(!ok, "{args:?} was accepted");
        assert!(err.contains(want), "{args:?}: {err}");
    }
}

#[test]
fn without_out_nothing_is_written_and_the_text_says_so() {
    let d = std::env::temp_dir().join(format!("fullcar-spectrum-none-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_fullcar"))
        .args(["spectrum", "--duration", "60"])
        .current_dir(&d)
        .output()
        .unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("no files written (--out DIR"), "{text}");
    assert_eq!(std::fs::read_dir(&d).unwrap().count(), 0);
    let (ok, json, _) = fullcar(&["spectrum", "--no-welch", "--json"]);
    assert!(ok);
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(v["files"].as_array().map(Vec::len), Some(0), "{v}");
    assert!(v["welch"].is_null());
}

#[test]
fn with_out_it_writes_the_spectra_the_bands_and_the_figure() {
    let d = std::env::temp_dir().join(format!("fullcar-spectrum-out-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    let dir = d.to_str().unwrap();
    let (ok, text, err) = fullcar(&["spectrum", "--duration", "300", "--out", dir]);
    assert!(ok, "{err}");
    for f in ["psd.csv", "bands.csv", "spectrum.svg", "spectrum.png"] {
        assert!(d.join(f).exists(), "{f}");
        assert!(text.contains(f), "{text}");
    }
    let (h, rows) = csv(&d.join("psd.csv"));
    assert_eq!(h.len(), 1 + 2 * 5, "{h:?}");
    assert_eq!(h[1], "seat.a spectral");
    assert_eq!(h[2], "seat.a welch");
    // Spacing 1 / 20 s from 0.5 Hz to 80 Hz.
    assert_eq!(rows.len(), 1591);
    assert!((rows[1][0] - rows[0][0] - 0.05).abs() < 1e-12);
    let (h, rows) = csv(&d.join("bands.csv"));
    assert_eq!(rows.len(), 23);
    assert_eq!(rows[0][1], 0.5);
    assert_eq!(rows[22][1], 80.0);
    let col = |name: &str| h.iter().position(|c| c == name).unwrap();
    // The weighted bands of seat z add up (in squares) to the whole aw of the stationary method,
    // as exposure --method spectral gives it: the road's band at 10 m/s lies inside 0.5..80 Hz
    // except its lowest 0.1..0.45 Hz, where Wk and the road leave almost nothing.
    let total: f64 = rows
        .iter()
        .map(|r| r[col("seat.a weighted rms spectral")].powi(2))
        .sum::<f64>()
        .sqrt();
    let (ok, json, _) = fullcar(&["exposure", "--method", "spectral", "--json"]);
    assert!(ok);
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    let aw = v["expected"]["aw_m_s2"].as_f64().unwrap();
    assert!((total / aw - 1.0).abs() < 2e-3, "{total} {aw}");
    // Welch's bands of a 300 s drive within 10 % of the stationary ones where the seat moves.
    let (s, w) = (
        col("seat.a weighted rms spectral"),
        col("seat.a weighted rms welch"),
    );
    for r in rows.iter().filter(|r| r[1] >= 2.0 && r[1] <= 10.0) {
        assert!((r[w] / r[s] - 1.0).abs() < 0.10, "{} Hz: {r:?}", r[1]);
    }
    // The same --out again is ours to overwrite.
    let (ok, _, err) = fullcar(&["spectrum", "--no-welch", "--out", dir]);
    assert!(ok, "{err}");
    let (h, _) = csv(&d.join("psd.csv"));
    assert_eq!(h.len(), 1 + 5, "{h:?}");
}
