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

#[test]
fn modes_are_named_from_their_shapes_and_signed() {
    let v = json(&["modes", "--set", "geometry.lf=1.5", "--json"]);
    let names: Vec<&str> = v["mode_names"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| n.as_str().unwrap())
        .collect();
    // Table 2's modes in order: bounce 1.22, pitch 1.94, roll 2.79, seat 5.22, then the four
    // wheel-hop modes (paper section 3.1 describes them so).
    assert_eq!(
        &names[..4],
        ["bounce", "pitch", "roll", "seat"],
        "{names:?}"
    );
    for n in &names[4..] {
        assert!(n.starts_with("wheel hop"), "{names:?}");
    }
    let hop: std::collections::BTreeSet<&str> = names[4..].iter().copied().collect();
    assert_eq!(hop.len(), 4, "four distinct wheel-hop modes: {names:?}");
    let out = fullcar(&["modes", "--set", "geometry.lf=1.5"]);
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("bounce") && text.contains("wheel hop rear"),
        "{text}"
    );
    // Signed shapes: in the pitch mode the front wheels move against the rear ones (Table 2:
    // -0.3636 front right, +0.2868 rear right).
    assert!(
        text.contains("-0.3636") && text.contains("+0.2868"),
        "{text}"
    );
}

#[test]
fn modes_of_a_modified_car_have_no_paper_columns() {
    let out = fullcar(&["modes", "--set", "seat.k=50000"]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    for paper in [
        "computed / paper",
        "deviation",
        "misprint",
        "lf = 1.50",
        "1.9389",
    ] {
        assert!(!text.contains(paper), "'{paper}' in\n{text}");
    }
    assert!(text.contains("seat") && text.contains("bounce"), "{text}");
    let v = json(&["modes", "--set", "seat.k=50000", "--json"]);
    assert!(v.get("paper").is_none());
    // The seat mode of a softer seat: 3.77 Hz (the seat frequency falls with sqrt(k)).
    let names = v["mode_names"].as_array().unwrap();
    let seat = names.iter().position(|n| n == "seat").unwrap();
    let f = v["natural_frequencies_hz"][seat].as_f64().unwrap();
    assert!((f - 3.77).abs() < 0.01, "{f}");
}
