//! The nonlinear elements' parameters through the binary: every one a `--set` and an SSP
//! parameter, the curves checked as a whole, the linear analyses on their linearisation.

mod cli_support;
use cli_support::fullcar;

fn refused(args: &[&str], want: &[&str]) {
    let (ok, out, err) = fullcar(args);
    assert!(!ok, "{args:?} passed: {out}");
    for w in want {
        assert!(err.contains(w), "{args:?}: want '{w}' in {err}");
    }
}

/// The undamped natural frequencies `modes --json` gives (Hz).
fn frequencies(args: &[&str]) -> Vec<f64> {
    let mut all = vec!["modes", "--json"];
    all.extend_from_slice(args);
    let (ok, out, err) = fullcar(&all);
    assert!(ok, "{all:?}: {err}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("stdout is JSON");
    let f: Vec<f64> = v["natural_frequencies_hz"]
        .as_array()
        .expect("natural_frequencies_hz")
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert_eq!(f.len(), 8, "{out}");
    f
}

#[test]
fn a_spring_curve_enters_the_modes_by_its_slope_at_the_equilibrium() {
    // A progressive front spring, 2 x 96 861 N/m through the static position (20 % softer
    // below, twice as stiff above): the linear analysis sees 193 722 N/m.
    let curve = [
        "--set",
        "front.spring_points=3",
        "--set",
        "front.spring_x1=-0.1",
        "--set",
        "front.spring_f1=-15497.76",
        "--set",
        "front.spring_x2=0",
        "--set",
        "front.spring_f2=0",
        "--set",
        "front.spring_x3=0.1",
        "--set",
        "front.spring_f3=23246.64",
    ];
    let tabulated = frequencies(&curve);
    let linear = frequencies(&["--set", "front.k_susp=193722"]);
    let paper = frequencies(&[]);
    for i in 0..8 {
        assert!(
            (tabulated[i] - linear[i]).abs() < 1e-9 * linear[i],
            "mode {i}: {tabulated:?} vs {linear:?}"
        );
    }
    assert!(tabulated[7] > paper[7] * 1.05, "{tabulated:?} vs {paper:?}");
    // Stops and an asymmetric damper leave the undamped frequencies as they are.
    let stops = frequencies(&[
        "--set",
        "rear.bump_stop_k=5e5",
        "--set",
        "rear.rebound_stop_k=5e5",
        "--set",
        "seat.rebound_ratio=3",
    ]);
    assert_eq!(stops, paper);
}

#[test]
fn a_curve_is_one_list_under_its_array_name() {
    let one_by_one = frequencies(&[
        "--set",
        "rear.spring_points=2",
        "--set",
        "rear.spring_x1=-0.1",
        "--set",
        "rear.spring_x2=0.1",
        "--set",
        "rear.spring_f1=-8000",
        "--set",
        "rear.spring_f2=8000",
    ]);
    let listed = frequencies(&[
        "--set",
        "rear.spring_points=2",
        "--set",
        "rear.spring_x=-0.1, 0.1",
        "--set",
        "rear.spring_f=-8000,8000",
    ]);
    assert_eq!(one_by_one, listed);
    refused(
        &["modes", "--set", "rear.spring_x=1,2,3,4,5,6,7,8,9,10,11"],
        &["rear.spring_x", "11 values", "at most 10"],
    );
    refused(
        &["modes", "--set", "rear.spring_x=0,x"],
        &["rear.spring_x2", "'x' is not a number"],
    );
}

#[test]
fn curves_are_refused_as_a_whole_with_the_point_at_fault() {
    refused(
        &[
            "modes",
            "--set",
            "rear.spring_points=2",
            "--set",
            "rear.spring_x1=0.1",
        ],
        &[
            "rear.spring_x2 = 0",
            "must increase",
            "rear.spring_x1 = 0.1",
        ],
    );
    refused(
        &[
            "modes",
            "--set",
            "seat.damper_points=2",
            "--set",
            "seat.damper_v1=-1",
            "--set",
            "seat.damper_v2=1",
            "--set",
            "seat.damper_f1=200",
            "--set",
            "seat.damper_f2=100",
        ],
        &["seat.damper_f2", "passive"],
    );
    refused(
        &["modes", "--set", "front.damper_points=1"],
        &["front.damper_points = 1", "0 (no curve) or 2..10"],
    );
    refused(
        &["modes", "--set", "front.damper_points=11"],
        &["front.damper_points = 11", "[0, 10]"],
    );
    refused(
        &["modes", "--set", "front.bump_stop_gap=0"],
        &["front.bump_stop_gap = 0", "[0.001, 1]"],
    );
    refused(
        &["modes", "--set", "rear.rebound_ratio=20"],
        &["rear.rebound_ratio = 20", "[0.1, 10]"],
    );
}

#[test]
fn an_ssp_parameter_set_carries_the_elements() {
    let d = std::env::temp_dir().join(format!("fullcar-elements-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    let ssv = d.join("p.ssv");
    let (ok, _, err) = fullcar(&["params", "--out", ssv.to_str().unwrap()]);
    assert!(ok, "{err}");
    let text = std::fs::read_to_string(&ssv).unwrap();
    for name in [
        "front.rebound_ratio",
        "seat.damper_v10",
        "rear.rebound_stop_c",
    ] {
        assert!(
            text.contains(&format!("name=\"{name}\"")),
            "{name} not in the .ssv"
        );
    }
    // A value edited in the file reaches the checks: 0.05 is below the ratio's range.
    let start = text.find("name=\"front.rebound_ratio\"").unwrap();
    let value = start + text[start..].find("value=\"1\"").unwrap();
    let edited = format!("{}value=\"0.05\"{}", &text[..value], &text[value + 9..]);
    let bad = d.join("bad.ssv");
    std::fs::write(&bad, edited).unwrap();
    refused(
        &["modes", "--params", bad.to_str().unwrap()],
        &["front.rebound_ratio", "0.05", "[0.1, 10]"],
    );
    std::fs::remove_dir_all(&d).ok();
}

#[test]
fn export_system_refuses_a_nonlinear_car() {
    let d = std::env::temp_dir().join(format!("fullcar-elements-x-{}", std::process::id()));
    refused(
        &[
            "export-system",
            "--set",
            "rear.bump_stop_k=1e5",
            "--out",
            d.to_str().unwrap(),
        ],
        &[
            "export-system",
            "rear suspension",
            "nonlinear",
            "linearisation",
        ],
    );
    assert!(!d.join("system.json").exists());
}

#[test]
fn sweep_axes_and_cycle_periods_take_the_elements() {
    let d = std::env::temp_dir().join(format!("fullcar-elements-s-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    let sweep = d.join("s.toml");
    std::fs::write(
        &sweep,
        "duration = 5\nexposure = \"8h\"\n[axes]\n\"front.rebound_ratio\" = [1, 3]\nspeed = [5]\n",
    )
    .unwrap();
    let out = d.join("out");
    let (ok, _, err) = fullcar(&[
        "sweep",
        sweep.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    let csv = std::fs::read_to_string(out.join("results.csv")).unwrap();
    let rows: Vec<Vec<&str>> = csv.lines().map(|l| l.split(',').collect()).collect();
    let col = |name: &str| rows[0].iter().position(|h| *h == name).unwrap();
    let aw = |r: usize| rows[r][col("aw_m_s2")].parse::<f64>().unwrap();
    // A rebound damper three times as stiff makes the body ride harder on class E.
    assert!(aw(2) > aw(1) * 1.05, "{csv}");
    // The plan a host runs: state space for the linear car, Newmark for the nonlinear one.
    let (ok, plan, err) = fullcar(&["sweep", sweep.to_str().unwrap(), "--plan"]);
    assert!(ok, "{err}");
    let plan: serde_json::Value = serde_json::from_str(&plan).unwrap();
    let solvers: Vec<String> = plan["runs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| {
            let starts = r["drives"][0]["starts"].as_array().unwrap();
            let s = starts.iter().find(|kv| kv[0] == "solver").unwrap();
            s[1].as_str().unwrap().to_string()
        })
        .collect();
    assert_eq!(solvers, ["3", "1"]);
    // A duty-cycle period with a bump stop runs (Newmark) and differs from the linear day.
    let cycle = |set: &str| {
        let f = d.join("c.toml");
        std::fs::write(
            &f,
            format!(
                "measure = \"20s\"\n[[period]]\nname = \"field\"\nduration = \"1h\"\nroad = \"E\"\nspeed = 3.0\n{set}"
            ),
        )
        .unwrap();
        let (ok, out, err) = fullcar(&["exposure", "--cycle", f.to_str().unwrap(), "--json"]);
        assert!(ok, "{err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        v["periods"][0]["aw_m_s2"].as_f64().unwrap()
    };
    let linear = cycle("");
    let stop =
        cycle("[period.set]\n\"front.bump_stop_k\" = 2e5\n\"front.bump_stop_gap\" = 0.005\n");
    assert!(stop > linear * 1.01, "{stop} vs {linear}");
    std::fs::remove_dir_all(&d).ok();
}

/// README's worked example ("Nonlinear dampers, springs and stops"): on a class F field at
/// 3 m/s a rebound damper three times the bump one and bump stops 20 mm from the static position
/// each raise aw, VDV and the lift-offs, and together most.
#[test]
fn the_readme_field_example_goes_the_way_it_says() {
    let run = |extra: &[&str]| {
        let mut args = vec![
            "exposure",
            "--road",
            "F",
            "--speed",
            "3",
            "--duration",
            "600",
            "--no-spread",
            "--trade-offs",
            "--json",
        ];
        args.extend_from_slice(extra);
        let (ok, out, err) = fullcar(&args);
        assert!(ok, "{args:?}: {err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        let f = |p: &str| v.pointer(p).and_then(|x| x.as_f64()).unwrap();
        (
            f("/run/aw_m_s2"),
            f("/run/vdv_m_s1_75"),
            f("/tire_lift_off/events"),
            f("/run/trade_offs/seat_travel_rms_m"),
        )
    };
    let rebound = [
        "--set",
        "front.rebound_ratio=3",
        "--set",
        "rear.rebound_ratio=3",
    ];
    let stops = [
        "--set",
        "front.bump_stop_k=2e5",
        "--set",
        "front.bump_stop_gap=0.02",
        "--set",
        "rear.bump_stop_k=2e5",
        "--set",
        "rear.bump_stop_gap=0.02",
    ];
    let linear = run(&[]);
    let r = run(&rebound);
    let s = run(&stops);
    let both = run(&[&rebound[..], &stops[..]].concat());
    for (name, x) in [("rebound", r), ("stops", s)] {
        assert!(x.0 > 1.2 * linear.0, "{name} aw {x:?} vs {linear:?}");
        assert!(x.1 > 1.2 * linear.1, "{name} VDV {x:?} vs {linear:?}");
        assert!(x.2 > 4.0 * linear.2, "{name} lift-offs {x:?} vs {linear:?}");
        assert!(x.3 > linear.3, "{name} seat travel {x:?} vs {linear:?}");
        assert!(
            both.0 > x.0 && both.1 > x.1 && both.2 > x.2,
            "{both:?} vs {name} {x:?}"
        );
    }
}
