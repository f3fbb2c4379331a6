//! `fullcar simulate`: statistics over every internal step and the CSV's choice of FMU outputs,
//! through the built binary.

mod cli_support;
use cli_support::fullcar;

use serde_json::Value;
use std::path::PathBuf;

fn json(args: &[&str]) -> Value {
    let (ok, out, err) = fullcar(args);
    assert!(ok, "{args:?}: {err}");
    serde_json::from_str(&out).unwrap()
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("fullcar-{name}-{}", std::process::id()));
    std::fs::remove_dir_all(&d).ok();
    d
}

/// The r.m.s. values and deviations describe the signals, not the CSV's decimation: the same run
/// reported every 0.5 s gives the statistics of every 1 ms step.
#[test]
fn statistics_do_not_depend_on_the_output_interval() {
    let every = json(&["simulate", "--duration", "3", "--json"]);
    let coarse = json(&[
        "simulate",
        "--duration",
        "3",
        "--output-interval",
        "0.5",
        "--json",
    ]);
    assert_eq!(every["steps"], 3000);
    for (m, n) in every["methods"]
        .as_array()
        .unwrap()
        .iter()
        .zip(coarse["methods"].as_array().unwrap())
    {
        for key in ["rms", "max_abs_deviation", "relative_deviation"] {
            if m[key].is_null() {
                continue;
            }
            let (a, b) = (m[key].as_object().unwrap(), n[key].as_object().unwrap());
            assert_eq!(a.len(), 4, "{key}");
            for (x, y) in a.values().zip(b.values()) {
                let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
                assert!(x > 0.0, "{key} of {} is {x}", m["solver"]);
                assert!(
                    (x - y).abs() <= 1e-12 * x,
                    "{key} of {}: {x} vs {y}",
                    m["solver"]
                );
            }
        }
    }
    assert_eq!(
        every["largest_relative_deviation"],
        coarse["largest_relative_deviation"]
    );
}

fn csv(dir: &std::path::Path) -> (Vec<String>, Vec<Vec<f64>>) {
    cli_support::csv(&dir.join("simulate.csv"))
}

/// `--outputs all` writes every output of the FMU's table, named as in modelDescription.xml; the
/// default stays the paper's four signals; the values are the run's (tire forces balance the
/// body's motion: a moving car has non-zero forces and suspension deflections).
#[test]
fn outputs_all_writes_every_fmu_output_and_the_default_is_the_papers_four() {
    let dir = tmp("outputs-all");
    let d = dir.to_str().unwrap();
    let common = [
        "simulate",
        "--solver",
        "state-space",
        "--duration",
        "1",
        "--output-interval",
        "0.1",
        "--out",
        d,
    ];
    let (ok, _, err) = fullcar(&[&common[..], &["--outputs", "all"]].concat());
    assert!(ok, "{err}");
    let (header, rows) = csv(&dir);
    let md = std::fs::read_to_string(
        PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("modelDescription/FullCar/modelDescription.xml"),
    )
    .unwrap();
    let outputs: Vec<&str> = md
        .split("<ScalarVariable")
        .filter(|v| v.contains("causality=\"output\""))
        .map(|v| {
            v.split("name=\"")
                .nth(1)
                .unwrap()
                .split('"')
                .next()
                .unwrap()
        })
        .collect();
    assert!(
        outputs.contains(&"tire.lift_off_count"),
        "the Integer output is a column too"
    );
    assert_eq!(header.len(), 1 + outputs.len());
    for (h, o) in header[1..].iter().zip(&outputs) {
        assert_eq!(h, &format!("state-space.{o}"));
    }
    assert_eq!(rows.len(), 11, "t = 0 and ten rows");
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    let last = &rows[10];
    assert!((last[0] - 1.0).abs() < 1e-12);
    for name in [
        "tire_fl.force",
        "suspension_rr.deflection",
        "wheel_fr.road_z",
        "comfort.aw",
    ] {
        let v = last[col(&format!("state-space.{name}"))];
        assert!(v.is_finite() && v != 0.0, "{name} = {v}");
    }

    let (ok, _, err) = fullcar(&common);
    assert!(ok, "{err}");
    let (header, _) = csv(&dir);
    assert_eq!(
        header,
        [
            "time",
            "state-space.seat.z",
            "state-space.body.z",
            "state-space.seat.a",
            "state-space.body.a"
        ]
    );

    let (ok, _, err) =
        fullcar(&[&common[..], &["--outputs", "body.pitch, tire_fl.force"]].concat());
    assert!(ok, "{err}");
    let (header, rows) = csv(&dir);
    assert_eq!(
        header,
        [
            "time",
            "state-space.body.pitch",
            "state-space.tire_fl.force"
        ]
    );
    assert!(rows[9][2] != 0.0);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn unknown_output_names_are_refused_with_the_valid_ones() {
    let (ok, _, err) = fullcar(&[
        "simulate",
        "--duration",
        "1",
        "--outputs",
        "seat.z,seat_acc",
    ]);
    assert!(!ok);
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(err.contains("'seat_acc'"), "{err}");
    assert!(
        err.contains("comfort.vdv") && err.contains("tire_rl.force"),
        "{err}"
    );
}

/// A run shorter than one internal step has no samples: refused, not reported as zeros.
#[test]
fn a_run_without_a_step_is_refused() {
    let (ok, out, err) = fullcar(&[
        "simulate",
        "--duration",
        "0.0004",
        "--step",
        "0.001",
        "--json",
    ]);
    assert!(!ok, "{out}");
    assert!(
        err.contains("--duration 0.0004") && err.contains("one internal step"),
        "{err}"
    );
}

/// The figure draws the columns chosen with --outputs (not the default four), and with a speed
/// profile a speed trace panel.
#[test]
fn the_figure_shows_the_chosen_outputs_and_the_speed_profile() {
    let dir = tmp("figure-outputs");
    let out = dir.to_str().unwrap();
    let (ok, _, err) = fullcar(&[
        "simulate",
        "--duration",
        "1",
        "--outputs",
        "tire_fl.force,body.pitch",
        "--out",
        out,
        "--quiet",
    ]);
    assert!(ok, "{err}");
    let svg = std::fs::read_to_string(dir.join("simulate.svg")).unwrap();
    assert!(
        svg.contains("tire_fl.force: Front-left dynamic tire force, class E road"),
        "no tire panel"
    );
    assert!(svg.contains("body.pitch: difference from state-space"));
    assert!(
        !svg.contains("seat.z:") && !svg.contains("Seat vertical"),
        "default panels drawn"
    );
    assert!(
        !svg.contains("Speed ("),
        "a speed panel without a speed profile"
    );
    std::fs::remove_dir_all(&dir).ok();

    std::fs::create_dir_all(&dir).unwrap();
    let ramp = dir.join("ramp.csv");
    std::fs::write(&ramp, "time [s],speed [m/s]\n0,2\n1,10\n").unwrap();
    let fig = dir.join("fig");
    let (ok, _, err) = fullcar(&[
        "simulate",
        "--duration",
        "1",
        "--solver",
        "state-space",
        "--speed-file",
        ramp.to_str().unwrap(),
        "--out",
        fig.to_str().unwrap(),
        "--quiet",
    ]);
    assert!(ok, "{err}");
    let svg = std::fs::read_to_string(fig.join("simulate.svg")).unwrap();
    assert!(svg.contains("Speed (speed profile"), "no speed panel");
    assert!(svg.contains("seat.a: Seat vertical acceleration"));
    std::fs::remove_dir_all(&dir).ok();
}
