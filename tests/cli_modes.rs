//! `fullcar modes` through the built binary: JSON keys and values, the text report, bad `--set`.

use serde_json::Value;
use std::process::{Command, Output};

fn fullcar(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_fullcar"))
        .args(args)
        .output()
        .expect("run fullcar")
}

fn json(args: &[&str]) -> Value {
    let out = fullcar(args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("stdout is JSON")
}

fn floats(v: &Value) -> Vec<f64> {
    v.as_array()
        .expect("array")
        .iter()
        .map(|x| x.as_f64().expect("number"))
        .collect()
}

#[test]
fn modes_json_with_lf_1_5_reproduces_table2() {
    let v = json(&["modes", "--json", "--set", "geometry.lf=1.5"]);
    let f = floats(&v["natural_frequencies_hz"]);
    let paper = floats(&v["paper"]["natural_frequencies_hz"]);
    assert_eq!(f.len(), 8);
    assert!(f.windows(2).all(|w| w[0] < w[1]), "ascending: {f:?}");
    // Table 2 (Mondin et al. 2024) to its printing resolution.
    assert_eq!(paper[1], 1.9389);
    for (a, b) in f.iter().zip(&paper) {
        assert!((a - b).abs() < 1e-4, "{a} vs {b}");
    }
    let shapes = v["mode_shapes"].as_array().unwrap();
    assert_eq!(shapes.len(), 8);
    for (j, col) in shapes.iter().enumerate() {
        let col = floats(col);
        assert_eq!(col.len(), 8);
        let norm = col.iter().map(|x| x * x).sum::<f64>().sqrt();
        assert!((norm - 1.0).abs() < 1e-9, "mode {j} norm {norm}");
    }
    // Mode 1 is seat + body heave: seat entry 0.6793 in Table 2.
    assert!((floats(&shapes[0])[0].abs() - 0.6793).abs() < 2e-3);
    let damped = v["damped_modes"].as_array().unwrap();
    assert_eq!(damped.len(), 8);
    for d in damped {
        let z = d["damping_ratio"].as_f64().unwrap();
        assert!(z > 0.0 && z < 1.0);
        assert!(
            d["damped_frequency_hz"].as_f64().unwrap()
                <= d["natural_frequency_hz"].as_f64().unwrap()
        );
    }
    assert_eq!(v["paper"]["misprints"].as_array().unwrap().len(), 4);
}

#[test]
fn modes_default_is_table1_as_printed_and_says_how_to_get_table2() {
    let v = json(&["modes", "--json"]);
    assert_eq!(v["lf_m"].as_f64(), Some(1.55));
    let f2 = floats(&v["natural_frequencies_hz"])[1];
    assert!(
        (f2 - 1.971).abs() < 5e-4,
        "docs/domain.md section 1: lf = 1.55 m gives f2 = 1.971 Hz, got {f2}"
    );

    let out = fullcar(&["modes"]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("--set geometry.lf=1.5"), "{text}");
    assert!(text.contains("1.9389") && text.contains("Damped modes"));
}

#[test]
fn bad_set_fails_with_one_line_naming_parameter_value_and_range() {
    let out = fullcar(&["modes", "--set", "seat.k=-5"]);
    assert!(!out.status.success());
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(
        err.contains("seat.k") && err.contains("-5") && err.contains("in [1, 1e9]"),
        "{err}"
    );

    let out = fullcar(&["modes", "--set", "seat.nope=1"]);
    assert!(!out.status.success());
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(
        err.contains("seat.nope") && err.contains("unknown"),
        "{err}"
    );

    let out = fullcar(&["modes", "--set", "seat.c=abc"]);
    assert!(!out.status.success());
    assert!(String::from_utf8(out.stderr)
        .unwrap()
        .contains("not a number"));
}
