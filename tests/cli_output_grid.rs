//! `simulate`'s rows and JSON through the built binary: an exact time grid with a t = 0 row, units
//! in the CSV header, a refused interval that is not a multiple of the step, the files listed.

mod cli_support;
use cli_support::fullcar;

use serde_json::Value;

#[test]
fn rows_lie_on_an_exact_grid_from_zero_to_the_full_duration() {
    let dir = std::env::temp_dir().join(format!("fullcar-grid-{}", std::process::id()));
    let d = dir.to_str().unwrap();
    let (ok, out, err) = fullcar(&[
        "simulate",
        "--duration",
        "5",
        "--step",
        "0.001",
        "--output-interval",
        "0.003",
        "--solver",
        "state-space",
        "--out",
        d,
        "--json",
    ]);
    assert!(ok, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    let csv = std::fs::read_to_string(dir.join("simulate.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next().unwrap(),
        "time [s],state-space.seat.z [m],state-space.body.z [m],state-space.seat.a [m/s2],state-space.body.a [m/s2]"
    );
    let times: Vec<&str> = lines.map(|l| l.split(',').next().unwrap()).collect();
    // 5 / 0.003 = 1666.7: rows 0 .. 1667, the last at or after the duration.
    assert_eq!(times.len(), 1668);
    for (k, t) in times.iter().enumerate() {
        assert_eq!(*t, format!("{:.3}", k as f64 * 0.003), "row {k}");
    }
    assert_eq!(times[0], "0.000");
    assert!(v["end_s"].as_f64().unwrap() >= 5.0);
    // The files written are listed.
    let files: Vec<&str> = v["files"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f.as_str().unwrap())
        .collect();
    assert!(
        files.iter().any(|f| f.ends_with("simulate.csv")),
        "{files:?}"
    );
    assert!(
        files.iter().any(|f| f.ends_with("simulate.svg")),
        "{files:?}"
    );

    // A duration that is a multiple of the interval ends exactly there.
    let (ok, _, err) = fullcar(&[
        "simulate",
        "--duration",
        "5",
        "--output-interval",
        "0.01",
        "--solver",
        "newmark",
        "--out",
        d,
    ]);
    assert!(ok, "{err}");
    let csv = std::fs::read_to_string(dir.join("simulate.csv")).unwrap();
    assert!(csv.lines().nth(1).unwrap().starts_with("0.00,"));
    assert!(csv.lines().last().unwrap().starts_with("5.00,"));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn an_interval_that_is_not_a_multiple_of_the_step_is_refused_naming_both() {
    let (ok, _, err) = fullcar(&[
        "simulate",
        "--output-interval",
        "0.0015",
        "--step",
        "0.001",
        "--duration",
        "1",
    ]);
    assert!(!ok);
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(
        err.contains("--output-interval 0.0015") && err.contains("--step 0.001"),
        "{err}"
    );
}

#[test]
fn modes_json_says_how_mode_shapes_are_laid_out() {
    let (ok, out, err) = fullcar(&["modes", "--json"]);
    assert!(ok, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    let layout = v["mode_shapes_layout"].as_str().unwrap();
    assert!(layout.starts_with("rows are modes"), "{layout}");
    // Row 0 is mode 1 (1.21 Hz, seat and body bounce): its largest entry is the seat's.
    let row: Vec<f64> = v["mode_shapes"][0]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap().abs())
        .collect();
    let imax = (0..8).max_by(|&a, &b| row[a].total_cmp(&row[b])).unwrap();
    assert_eq!(v["dof_names"][imax], "seat");
}
