//! `--road-file` and `--speed-file` for `simulate` and `exposure`, through the built binary, on
//! small generated files.

mod cli_support;
use cli_support::{csv, fullcar};

use serde_json::Value;
use std::path::{Path, PathBuf};

/// Table 1: lf + lr (m).
const WHEELBASE: f64 = 1.55 + 1.98;

struct Tmp(PathBuf);

impl Tmp {
    fn new(name: &str) -> Self {
        let d =
            std::env::temp_dir().join(format!("fullcar-roadfile-{name}-{}", std::process::id()));
        std::fs::remove_dir_all(&d).ok();
        std::fs::create_dir_all(&d).unwrap();
        Self(d)
    }
    fn file(&self, name: &str, text: &str) -> String {
        let p = self.0.join(name);
        std::fs::write(&p, text).unwrap();
        p.to_str().unwrap().to_string()
    }
    fn path(&self) -> &Path {
        &self.0
    }
}

impl Drop for Tmp {
    fn drop(&mut self) {
        std::fs::remove_dir_all(&self.0).ok();
    }
}

/// Right track: a triangle 0 → 5 cm over 10-20 m and back to 0 at 30 m (samples every 5 m, so
/// the linear interpolation between samples is exercised); left track flat. 200 m long.
fn triangle(x: f64) -> f64 {
    if (10.0..=20.0).contains(&x) {
        0.005 * (x - 10.0)
    } else if (20.0..=30.0).contains(&x) {
        0.005 * (30.0 - x)
    } else {
        0.0
    }
}

fn triangle_file(t: &Tmp) -> String {
    let mut text = String::from("# generated\ndistance,left,right\n");
    for i in 0..=40 {
        let x = 5.0 * i as f64;
        text += &format!("{x},0,{}\n", triangle(x));
    }
    t.file("road.csv", &text)
}

/// The heights and rates under the wheels are the file's, linearly interpolated, with the rear
/// axle starting on the first sample and the front one a wheelbase ahead; rate = slope × speed.
#[test]
fn simulate_drives_the_measured_road_under_each_axle() {
    let t = Tmp::new("axles");
    let road = triangle_file(&t);
    let out = t.path().join("out");
    let (ok, _, err) = fullcar(&[
        "simulate",
        "--solver",
        "state-space",
        "--road-file",
        &road,
        "--speed",
        "8",
        "--duration",
        "4",
        "--output-interval",
        "0.05",
        "--out",
        out.to_str().unwrap(),
        "--outputs",
        "wheel_fr.road_z,wheel_fl.road_z,wheel_rr.road_z,wheel_fr.road_v,seat.z",
    ]);
    assert!(ok, "{err}");
    let (header, rows) = csv(&out.join("simulate.csv"));
    assert_eq!(header[1], "state-space.wheel_fr.road_z");
    let mut moved = 0.0f64;
    for r in &rows {
        let x = 8.0 * r[0];
        let front = x + WHEELBASE;
        assert!(
            (r[1] - triangle(front)).abs() < 1e-12,
            "FR at {front} m: {}",
            r[1]
        );
        assert_eq!(r[2], 0.0, "left track is flat");
        assert!((r[3] - triangle(x)).abs() < 1e-12, "RR at {x} m: {}", r[3]);
        let slope = if (10.0..20.0).contains(&front) {
            0.005
        } else if (20.0..30.0).contains(&front) {
            -0.005
        } else {
            0.0
        };
        assert!(
            (r[4] - 8.0 * slope).abs() < 1e-12,
            "FR rate at {front} m: {}",
            r[4]
        );
        moved = moved.max(r[5].abs());
    }
    assert!(
        moved > 1e-3,
        "the seat did not move over a 5 cm triangle: {moved}"
    );
}

/// A speed profile against time drives the car: on a constant 1 % grade the road rate is
/// 0.01 × the speed held over each step (the profile's value at the step's start); against
/// distance, dx/dt = 5 + 0.1 x gives x(t) = 50 (e^{0.1 t} − 1), 85.91 m after 10 s.
#[test]
fn speed_files_drive_the_car_by_time_and_by_distance() {
    let t = Tmp::new("speed");
    let grade = t.file("grade.csv", "0,0\n1000,10\n");
    let ramp = t.file("ramp.csv", "time [s],speed [m/s]\n0,2\n4,10\n");
    let out = t.path().join("out");
    let (ok, stdout, err) = fullcar(&[
        "simulate",
        "--solver",
        "state-space",
        "--road-file",
        &grade,
        "--speed-file",
        &ramp,
        "--duration",
        "5",
        "--output-interval",
        "0.1",
        "--out",
        out.to_str().unwrap(),
        "--outputs",
        "wheel_fr.road_v,wheel_rl.road_v",
        "--json",
    ]);
    assert!(ok, "{err}");
    let (_, rows) = csv(&out.join("simulate.csv"));
    let h = 1e-3;
    for r in &rows {
        // Each step runs at the speed of its start; the t = 0 row at the first sample's.
        let ts = (r[0] - h).max(0.0);
        let v = if ts < 4.0 { 2.0 + 2.0 * ts } else { 10.0 };
        assert!(
            (r[1] - 0.01 * v).abs() < 1e-9,
            "t = {}: {} vs {}",
            r[0],
            r[1],
            0.01 * v
        );
        assert!((r[2] - r[1]).abs() < 1e-15);
    }
    let v: Value = serde_json::from_str(&stdout).unwrap();
    // Distance: 4 s of ramp (24 m) + 1 s at 10 m/s, within 2 cm (speed held over each 1 ms step).
    let mean = v["speed_m_s"].as_f64().unwrap();
    assert!((mean * 5.0 - 34.0).abs() < 0.02, "{mean}");
    assert!(v["speed_file"].as_str().unwrap().ends_with("ramp.csv"));

    let by_x = t.file("byx.csv", "distance,speed\n0,5\n1000,105\n");
    let (ok, stdout, err) = fullcar(&[
        "simulate",
        "--solver",
        "state-space",
        "--road-file",
        &grade,
        "--speed-file",
        &by_x,
        "--duration",
        "10",
        "--json",
    ]);
    assert!(ok, "{err}");
    let v: Value = serde_json::from_str(&stdout).unwrap();
    let x = v["speed_m_s"].as_f64().unwrap() * 10.0;
    let exact = 50.0 * (1f64.exp() - 1.0);
    assert!((x - exact).abs() < 1e-3 * exact, "{x} vs {exact}");
}

#[test]
fn malformed_files_are_refused_naming_file_line_and_column() {
    let t = Tmp::new("bad");
    let cases = [
        (
            "nonnum.csv",
            "distance,left,right\n0,0,0\n1,0.01,abc\n",
            ":3:3: 'abc' is not a finite number",
        ),
        (
            "order.csv",
            "0,0\n2,0\n# dip\n1.5,0\n",
            ":4:1: distance 1.5 m does not increase (previous sample: 2 m)",
        ),
        (
            "cols.csv",
            "0,0,0\n1,0\n",
            ":2:1: 2 columns, the first sample has 3",
        ),
    ];
    for cmd in ["simulate", "exposure"] {
        for (name, text, want) in cases {
            let f = t.file(name, text);
            let (ok, _, err) = fullcar(&[cmd, "--road-file", &f, "--duration", "1"]);
            assert!(!ok, "{cmd} {name} accepted");
            assert_eq!(err.trim().lines().count(), 1, "{err}");
            assert!(
                err.contains(&format!("--road-file {f}{want}")),
                "{cmd} {name}: {err}"
            );
        }
    }
    let short = t.file("short.csv", "0,0\n100,0\n");
    let (ok, _, err) = fullcar(&[
        "simulate",
        "--road-file",
        &short,
        "--speed",
        "10",
        "--duration",
        "10",
    ]);
    assert!(!ok);
    assert!(
        err.contains("short.csv") && err.contains("covers 100.000 m"),
        "{err}"
    );
    assert!(
        err.contains("needs 103.530 m") && err.contains("10 s at 10 m/s"),
        "{err}"
    );
    let noheader = t.file("speed.csv", "0,10\n5,10\n");
    let (ok, _, err) = fullcar(&["exposure", "--speed-file", &noheader, "--duration", "1"]);
    assert!(!ok);
    assert!(
        err.contains("speed.csv:1:1:") && err.contains("time,speed"),
        "{err}"
    );
}

/// exposure on a measured road: one road, so one run and no class spread or paper equivalent;
/// the road is rougher than flat, so the weighted acceleration is positive.
#[test]
fn exposure_on_a_measured_road_reports_that_road_only() {
    let t = Tmp::new("exposure");
    let road = triangle_file(&t);
    let (ok, stdout, err) = fullcar(&[
        "exposure",
        "--road-file",
        &road,
        "--speed",
        "5",
        "--duration",
        "30",
        "--json",
    ]);
    assert!(ok, "{err}");
    let v: Value = serde_json::from_str(&stdout).unwrap();
    assert!(v["road_file"].as_str().unwrap().ends_with("road.csv"));
    assert!(v["spread"].as_array().unwrap().is_empty());
    assert!(
        v.get("paper").is_none(),
        "no paper comparison on a measured road"
    );
    assert!(v["road"].is_null() && v["gd_n0_m3"].is_null(), "{v}");
    assert!(v["run"]["seed"].is_null());
    assert!(v["run"]["aw_m_s2"].as_f64().unwrap() > 0.01);
}
