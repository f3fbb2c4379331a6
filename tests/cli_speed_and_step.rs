//! `fullcar simulate`, `exposure` and `paper` off the paper's path, through the built binary: a
//! standing car, driving backwards, coarse internal steps, and the coherence model figure.

mod cli_support;
use cli_support::fullcar;

use serde_json::Value;

fn simulate_json(extra: &[&str]) -> Value {
    let mut args = vec!["simulate", "--duration", "3", "--json"];
    args.extend_from_slice(extra);
    let (ok, out, err) = fullcar(&args);
    assert!(ok, "{err}");
    serde_json::from_str(&out).unwrap()
}

/// `--speed 0` once printed seat r.m.s. deviations of 1e9 (a start-up transient of the road rate
/// at the default speed, divided by the standing car's zero r.m.s.): now the car stands exactly,
/// every method gives the same static equilibrium, accelerations 0 and deviations 0.
#[test]
fn a_standing_car_prints_its_static_equilibrium() {
    let v = simulate_json(&["--speed", "0"]);
    for m in v["methods"].as_array().unwrap() {
        let rms: Vec<f64> = ["seat_z_m", "body_z_m", "seat_a_m_s2", "body_a_m_s2"]
            .iter()
            .map(|k| m["rms"][k].as_f64().unwrap())
            .collect();
        assert!(
            rms[0] > 1e-3 && rms[1] > 1e-3,
            "static displacement on the road: {rms:?}"
        );
        assert_eq!((rms[2], rms[3]), (0.0, 0.0), "{}", m["solver"]);
        if let Some(rel) = m["relative_deviation"].as_object() {
            assert!(rel.values().all(|x| x.as_f64() == Some(0.0)), "{rel:?}");
        }
    }
    assert_eq!(v["largest_relative_deviation"].as_f64(), Some(0.0));
    let (ok, text, _) = fullcar(&["simulate", "--speed", "0", "--duration", "1"]);
    assert!(ok && text.contains("the car stands"), "{text}");
}

/// A negative speed drives backwards along the road: the same vibration level as forwards, the
/// three methods agree as they do forwards; beyond the range the error names `speed`.
#[test]
fn a_negative_speed_drives_backwards() {
    let back = simulate_json(&["--speed", "-10"]);
    let fwd = simulate_json(&["--speed", "10"]);
    let seat_a = |v: &Value| v["methods"][2]["rms"]["seat_a_m_s2"].as_f64().unwrap();
    let ratio = seat_a(&back) / seat_a(&fwd);
    assert!(ratio > 0.5 && ratio < 2.0, "{ratio}");
    let largest = back["largest_relative_deviation"].as_f64().unwrap();
    assert!(largest > 0.0 && largest < 0.02, "{largest}");
    let (ok, _, err) = fullcar(&["simulate", "--speed", "-300", "--duration", "1"]);
    assert!(
        !ok && err.contains("speed = -300") && err.contains("277"),
        "{err}"
    );
}

/// At the paper's h = 0.08825 s the CLI warns, naming solver.step, the value and the limit.
#[test]
fn a_coarse_step_is_warned_about() {
    let (ok, _, err) = fullcar(&["simulate", "--step", "0.08825", "--duration", "5"]);
    assert!(ok, "{err}");
    assert!(
        err.contains("warning: solver.step = 0.08825 s is too coarse") && err.contains("<="),
        "{err}"
    );
    let (ok, _, err) = fullcar(&["simulate", "--duration", "1"]);
    assert!(ok && !err.contains("warning"), "{err}");
}

/// `exposure` at a coarse step now gives the verdict (the meter samples the seat at >= 1 kHz
/// between the grid points) instead of refusing, and aw is close to the 1 ms value.
#[test]
fn exposure_at_a_coarse_step_gives_comfort_metrics() {
    let aw = |step: &str| {
        let (ok, out, err) = fullcar(&[
            "exposure",
            "--duration",
            "60",
            "--seeds",
            "1",
            "--step",
            step,
            "--json",
        ]);
        assert!(ok, "{err}");
        let v: Value = serde_json::from_str(&out).unwrap();
        v["run"]["aw_m_s2"].as_f64().unwrap()
    };
    let (fine, coarse) = (aw("0.001"), aw("0.005"));
    assert!(
        coarse > 0.0 && (coarse / fine - 1.0).abs() < 0.005,
        "{coarse} vs {fine}"
    );
}

/// `paper` reports aw for both readings of the left/right coherence.
#[test]
fn paper_reports_both_coherence_models() {
    let dir = std::env::temp_dir().join(format!("fullcar-paper-coh-{}", std::process::id()));
    let (ok, out, err) = fullcar(&["paper", "--out", dir.to_str().unwrap()]);
    assert!(ok, "{err}");
    let line = out
        .lines()
        .find(|l| l.contains("road.coherence_model = 0"))
        .unwrap_or_else(|| panic!("{out}"));
    let nums: Vec<f64> = line
        .split_whitespace()
        .filter_map(|w| w.parse().ok())
        .collect();
    // "class E, 10 m/s, 600 s: aw = 4.770 ... vs 4.208 ...": aw ordinary, then squared.
    let (ordinary, squared) = (nums[nums.len() - 2], nums[nums.len() - 1]);
    assert!(ordinary > 4.3 && ordinary < 5.2, "{line}");
    assert!(
        squared / ordinary > 0.82 && squared / ordinary < 0.94,
        "{line}"
    );
    let _ = std::fs::remove_dir_all(dir);
}
