//! `fullcar simulate` and `fullcar exposure` through the built binary.

mod cli_support;
use cli_support::fullcar;

use serde_json::Value;

#[test]
fn simulate_json_reports_three_agreeing_methods_and_writes_csv_and_svg() {
    let dir = std::env::temp_dir().join(format!("fullcar-sim-{}", std::process::id()));
    let d = dir.to_str().unwrap();
    let (ok, out, err) = fullcar(&[
        "simulate",
        "--duration",
        "5",
        "--output-interval",
        "0.01",
        "--json",
        "--out",
        d,
    ]);
    assert!(ok, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    let methods = v["methods"].as_array().unwrap();
    assert_eq!(methods.len(), 3);
    assert_eq!(v["reference"], "state-space");
    let largest = v["largest_relative_deviation"].as_f64().unwrap();
    assert!(largest > 0.0 && largest < 0.01, "{largest}");
    let csv = std::fs::read_to_string(dir.join("simulate.csv")).unwrap();
    assert_eq!(
        csv.lines().count(),
        502,
        "header + t = 0 + 500 rows at 10 ms"
    );
    assert!(csv.starts_with(
        "time [s],newmark.seat.z [m],newmark.body.z [m],newmark.seat.a [m/s2],newmark.body.a [m/s2],cfd.seat.z [m]"
    ));
    assert!(std::fs::read_to_string(dir.join("simulate.svg"))
        .unwrap()
        .contains("<svg"));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn simulate_at_the_paper_step_refuses_central_differences_and_reports_newmark_error() {
    let (ok, out, err) = fullcar(&[
        "simulate",
        "--step",
        "0.08825",
        "--duration",
        "20",
        "--json",
    ]);
    assert!(ok, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    let cfd = v["methods"]
        .as_array()
        .unwrap()
        .iter()
        .find(|m| m["solver"] == "cfd")
        .unwrap();
    let why = cfd["refused"].as_str().unwrap();
    assert!(
        why.contains("solver.step = 0.08825") && why.contains("stability limit"),
        "{why}"
    );
    // Newmark at this step is far from the exact state-space solution.
    assert!(v["largest_relative_deviation"].as_f64().unwrap() > 0.5);
}

#[test]
fn simulate_rejects_bad_arguments_in_one_line() {
    for args in [
        &["simulate", "--solver", "rk4"][..],
        &["simulate", "--road", "Z"],
        &["simulate", "--set", "seat.k=-1"],
        &["simulate", "--step", "0"],
    ] {
        let (ok, _, err) = fullcar(args);
        assert!(!ok, "{args:?} accepted");
        assert_eq!(err.trim().lines().count(), 1, "{args:?}: {err}");
    }
}

#[test]
fn exposure_json_gives_the_daily_verdicts_and_the_spread_over_bounds() {
    let (ok, out, err) = fullcar(&["exposure", "--duration", "60", "--seeds", "2", "--json"]);
    assert!(ok, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    let aw = v["run"]["aw_m_s2"].as_f64().unwrap();
    let aren = v["run"]["daily"]["nho09_aren"]["value"].as_f64().unwrap();
    // Four periods of 1 h: aren = aw sqrt(4 h / 8 h).
    assert!((aren - aw * 0.5f64.sqrt()).abs() < 1e-9 * aw);
    assert_eq!(v["run"]["daily"]["nho09_aren"]["verdict"], "LimitExceeded");
    let spread = v["spread"].as_array().unwrap();
    assert_eq!(spread.len(), 3);
    let means: Vec<f64> = spread
        .iter()
        .map(|s| s["aren_mean_m_s2"].as_f64().unwrap())
        .collect();
    // Gd doubles from bound to bound and aren scales with sqrt(Gd) in a linear model.
    assert!(
        (means[1] / means[0] - 2f64.sqrt()).abs() < 0.02,
        "{means:?}"
    );
    assert!(
        (means[2] / means[1] - 2f64.sqrt()).abs() < 0.02,
        "{means:?}"
    );
    assert_eq!(v["paper"]["equivalent_class"], "D");
}

#[test]
fn exposure_parses_periods_and_rejects_bad_ones() {
    let (ok, out, _) = fullcar(&[
        "exposure",
        "--duration",
        "20",
        "--seeds",
        "1",
        "--periods",
        "2h,30min,1800s",
        "--json",
    ]);
    assert!(ok);
    let v: Value = serde_json::from_str(&out).unwrap();
    let p: Vec<f64> = v["periods_s"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert_eq!(p, vec![7200.0, 1800.0, 1800.0]);
    for bad in ["0x1h", "1x-1h", "abc", "4xh"] {
        let (ok, _, err) = fullcar(&["exposure", "--duration", "10", "--periods", bad]);
        assert!(!ok && err.contains("--periods"), "{bad}: {err}");
    }
}
