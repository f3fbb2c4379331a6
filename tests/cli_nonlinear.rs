//! The nonlinear elements through the `fullcar` binary: the defaults set explicitly change
//! nothing, the state-space solver and a central-difference step above the stiffest limit are
//! refused by name, `exposure` runs Newmark with them and says so, `modes` and `frf` say they
//! are linearised.

mod cli_support;
use cli_support::{fullcar, temp_dir};

use fullcar::model::elements::{Stop, PARAMETERS};
use fullcar::model::{Matrices, VehicleParams};
use fullcar::num::Num;
use fullcar::solver::cfd_max_step;
use serde_json::Value;

/// `--set NAME=DEFAULT` for every element parameter of the table (147 rows).
fn defaults_set_explicitly() -> Vec<String> {
    PARAMETERS
        .iter()
        .flat_map(|r| {
            [
                "--set".to_string(),
                format!("{}={}", r.info.name, r.info.default),
            ]
        })
        .collect()
}

/// The paper's car with every element parameter set to its default gives the plain run's
/// simulate.csv byte for byte (all three solvers, the linear path untouched).
#[test]
fn elements_at_their_defaults_give_the_plain_run_byte_for_byte() {
    let d = temp_dir("nonlinear", "defaults");
    let run = |out: &str, extra: &[String]| {
        let dir = d.join(out);
        let mut args: Vec<String> = ["simulate", "--duration", "3", "--outputs", "all", "--out"]
            .map(String::from)
            .to_vec();
        args.push(dir.to_str().unwrap().to_string());
        args.extend_from_slice(extra);
        let refs: Vec<&str> = args.iter().map(String::as_str).collect();
        let (ok, _, err) = fullcar(&refs);
        assert!(ok, "{err}");
        std::fs::read(dir.join("simulate.csv")).unwrap()
    };
    let extra = defaults_set_explicitly();
    assert_eq!(extra.len(), 2 * 147);
    let plain = run("plain", &[]);
    let set = run("set", &extra);
    assert!(plain.len() > 3000 * 100, "{}", plain.len());
    assert!(
        plain == set,
        "simulate.csv differs with the defaults set explicitly"
    );
    std::fs::remove_dir_all(&d).ok();
}

#[test]
fn state_space_refuses_nonlinear_elements_naming_the_solver_the_sites_and_the_alternatives() {
    let (ok, _, err) = fullcar(&[
        "simulate",
        "--solver",
        "state-space",
        "--duration",
        "1",
        "--set",
        "front.rebound_ratio=3",
        "--set",
        "seat.bump_stop_k=1e5",
    ]);
    assert!(!ok);
    for part in [
        "solver = 3 (state space)",
        "linear car only",
        "seat, front suspension",
        "solver = 1 (Newmark",
        "2 (central differences)",
    ] {
        assert!(err.contains(part), "missing {part:?}: {err}");
    }
}

/// Central differences with a stiff bump stop: a step above the stiffest configuration's limit
/// is refused with that limit (and the linearised car's), one below it runs.
#[test]
fn central_differences_refuse_a_step_above_the_stiffest_limit() {
    let mut p = VehicleParams::default();
    p.elements.front.bump_stop = Stop {
        gap: 0.05,
        k: 1e8,
        c: 0.0,
    };
    let stiff = cfd_max_step(&Matrices::assemble(&fullcar::sim::stiffest_car(&p)));
    let linear = cfd_max_step(&Matrices::assemble(&p));
    assert!(stiff < 0.5 * linear, "{stiff} {linear}");
    let step = format!("{}", 1.5 * stiff);
    let args = |step: &str| {
        fullcar(&[
            "simulate",
            "--solver",
            "cfd",
            "--step",
            step,
            "--duration",
            "1",
            "--set",
            "front.bump_stop_k=1e8",
        ])
    };
    let (ok, _, err) = args(&step);
    assert!(!ok);
    for part in [
        format!("solver.step = {} s", Num(1.5 * stiff)),
        format!("stability limit {} s", Num(stiff)),
        format!("linearised car's limit is {} s", Num(linear)),
        "front suspension at their stiffest".to_string(),
        "solver = 1 (Newmark".to_string(),
    ] {
        assert!(err.contains(&part), "missing {part:?}: {err}");
    }
    let (ok, out, err) = args(&format!("{}", 0.9 * stiff));
    assert!(ok, "{err}");
    assert!(out.contains("cfd "), "{out}");
}

fn exposure(set: &[&str]) -> Value {
    let mut args = vec![
        "exposure",
        "--no-spread",
        "--duration",
        "60",
        "--json",
        "-q",
    ];
    for s in set {
        args.extend(["--set", s]);
    }
    let (ok, out, err) = fullcar(&args);
    assert!(ok, "{err}");
    serde_json::from_str(&out).unwrap()
}

/// `exposure` runs Newmark for nonlinear elements and says so; the rebound damper three times
/// stiffer (a linearised damping twice Table 1's) raises aw on the class E road, and a bump
/// stop 5 mm from the static position raises the peaks (MTVV, VDV) further.
#[test]
fn exposure_runs_newmark_with_the_elements_and_their_effects_have_the_physical_direction() {
    let linear = exposure(&[]);
    assert!(linear.get("nonlinear_elements").is_none(), "{linear}");
    let rebound = exposure(&["front.rebound_ratio=3"]);
    let stop = exposure(&[
        "front.rebound_ratio=3",
        "front.bump_stop_k=2e5",
        "front.bump_stop_gap=0.005",
    ]);
    for v in [&rebound, &stop] {
        let n = &v["nonlinear_elements"];
        assert_eq!(n["solver"], "newmark", "{v}");
        assert_eq!(n["sites"], "front suspension");
        assert_eq!(n["step_s"], 0.001);
    }
    let get = |v: &Value, k: &str| v["run"][k].as_f64().unwrap();
    let (aw0, aw1, aw2) = (
        get(&linear, "aw_m_s2"),
        get(&rebound, "aw_m_s2"),
        get(&stop, "aw_m_s2"),
    );
    eprintln!("aw: linear {aw0:.4}, rebound ratio 3 {aw1:.4}, with the bump stop {aw2:.4} m/s2");
    assert!(aw1 > 1.05 * aw0, "{aw0} {aw1}");
    for k in ["mtvv_m_s2", "vdv_m_s1_75"] {
        assert!(get(&stop, k) > get(&rebound, k), "{k}: {stop} {rebound}");
    }
    let (ok, out, err) = fullcar(&[
        "exposure",
        "--no-spread",
        "--duration",
        "5",
        "-q",
        "--set",
        "front.rebound_ratio=3",
    ]);
    assert!(ok, "{err}");
    assert!(
        out.contains("Nonlinear elements of the front suspension: integrated by Newmark"),
        "{out}"
    );
}

/// `modes` and `frf` say the elements are linearised (text line, JSON field), and only then.
#[test]
fn modes_and_frf_say_the_elements_are_linearised() {
    for cmd in [&["modes"][..], &["frf", "--points", "20"][..]] {
        let with = |set: &[&str], json: bool| {
            let mut a = cmd.to_vec();
            a.extend_from_slice(set);
            if json {
                a.push("--json");
            }
            let (ok, out, err) = fullcar(&a);
            assert!(ok, "{err}");
            out
        };
        let set = ["--set", "rear.rebound_ratio=2"];
        let text = with(&set, false);
        assert!(
            text.contains(
                "the nonlinear elements of the rear suspension are linearised about the static equilibrium"
            ),
            "{text}"
        );
        assert!(!with(&[], false).contains("linearised"));
        let v: Value = serde_json::from_str(&with(&set, true)).unwrap();
        assert_eq!(v["nonlinear_elements"]["sites"], "rear suspension", "{v}");
        assert_eq!(
            v["nonlinear_elements"]["treatment"],
            "linearised about the static equilibrium"
        );
        let v: Value = serde_json::from_str(&with(&[], true)).unwrap();
        assert!(v.get("nonlinear_elements").is_none());
    }
}

/// The stationary method has no answer for nonlinear elements and refuses them by site.
#[test]
fn the_spectral_method_refuses_nonlinear_elements() {
    let (ok, _, err) = fullcar(&[
        "exposure",
        "--method",
        "spectral",
        "--set",
        "rear.bump_stop_k=1e5",
    ]);
    assert!(!ok);
    assert!(
        err.contains("linear car only") && err.contains("elements of the rear"),
        "{err}"
    );
}
