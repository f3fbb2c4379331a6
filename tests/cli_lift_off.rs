//! `fullcar simulate` and `fullcar exposure` report wheel lift-off of the linear tires (total tire
//! force below zero), as a separate `tire_lift_off` member and line.

use serde_json::Value;
use std::process::Command;

fn fullcar(args: &[&str]) -> (String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_fullcar"))
        .args(args)
        .output()
        .expect("run fullcar");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    (
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn simulate_reports_lift_off_on_class_h_at_30_m_s_and_none_on_class_e_at_10() {
    let base = ["simulate", "--solver", "all", "--duration", "5"];
    let (out, _) = fullcar(&[&base[..], &["--road", "H", "--speed", "30", "--json"]].concat());
    let v: Value = serde_json::from_str(&out).unwrap();
    let l = v["tire_lift_off"].as_array().unwrap();
    // At h = 1 ms all three integrators run.
    assert_eq!(l.len(), 3);
    for m in l {
        assert!(m["events"].as_u64().unwrap() > 0, "{m}");
        assert!(m["time_s"].as_f64().unwrap() > 0.0, "{m}");
        assert!(m["min_total_force_n"].as_f64().unwrap() < 0.0, "{m}");
    }
    let (text, _) = fullcar(&[&base[..], &["--road", "H", "--speed", "30"]].concat());
    assert!(
        text.contains("outside its range on this road/speed") && text.contains("Tire.fmu"),
        "{text}"
    );

    let (out, _) = fullcar(&[&base[..], &["--road", "E", "--speed", "10", "--json"]].concat());
    let v: Value = serde_json::from_str(&out).unwrap();
    for m in v["tire_lift_off"].as_array().unwrap() {
        assert_eq!(m["events"].as_u64(), Some(0), "{m}");
        assert_eq!(m["time_s"].as_f64(), Some(0.0), "{m}");
        assert!(m["min_total_force_n"].as_f64().unwrap() > 0.0, "{m}");
    }
}

#[test]
fn exposure_reports_lift_off() {
    let args = ["exposure", "--duration", "5", "--seeds", "1"];
    let (out, _) = fullcar(&[&args[..], &["--road", "H", "--speed", "30", "--json"]].concat());
    let v: Value = serde_json::from_str(&out).unwrap();
    assert!(v["tire_lift_off"]["events"].as_u64().unwrap() > 0, "{v}");
    let (text, _) = fullcar(&[&args[..], &["--road", "H", "--speed", "30"]].concat());
    assert!(
        text.contains("tire lift-off") && text.contains("outside its range"),
        "{text}"
    );
    let (out, _) = fullcar(&[&args[..], &["--road", "E", "--speed", "10", "--json"]].concat());
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["tire_lift_off"]["events"].as_u64(), Some(0), "{v}");
}
