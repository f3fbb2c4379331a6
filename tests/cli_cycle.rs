//! `fullcar exposure --cycle`: a duty cycle's daily values from partial exposures.

mod cli_support;
use cli_support::fullcar;
use serde_json::Value;

fn json(args: &[&str]) -> Value {
    let (ok, out, err) = fullcar(args);
    assert!(ok, "{err}");
    serde_json::from_str(&out).unwrap()
}

fn write(name: &str, text: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("fullcar-cycle-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// The paper's working day (section 3.3: class E, 10 m/s, four periods of about 1 h) as one
/// period of 4 h gives the aren and VDVR of `fullcar exposure` on the same road.
#[test]
fn the_papers_case_as_a_one_period_cycle_gives_the_aren_of_exposure() {
    let cycle = json(&[
        "exposure",
        "--json",
        "--cycle",
        concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/examples/cycles/paper_day.toml"
        ),
    ]);
    let plain = json(&[
        "exposure",
        "--json",
        "--road",
        "E",
        "--speed",
        "10",
        "--duration",
        "600",
        "--periods",
        "4x1h",
        "--seeds",
        "1",
    ]);
    let aren = |d: &Value| d["nho09_aren"]["value"].as_f64().unwrap();
    let vdvr = |d: &Value| d["nho09_vdvr"]["value"].as_f64().unwrap();
    let (c, p) = (&cycle["daily"], &plain["run"]["daily"]);
    assert!(
        (aren(c) / aren(p) - 1.0).abs() < 1e-12,
        "{} {}",
        aren(c),
        aren(p)
    );
    assert!(
        (vdvr(c) / vdvr(p) - 1.0).abs() < 1e-12,
        "{} {}",
        vdvr(c),
        vdvr(p)
    );
    // The same simulation: the measured aw is the same number.
    assert_eq!(cycle["periods"][0]["aw_m_s2"], plain["run"]["aw_m_s2"]);
    assert_eq!(cycle["periods"][0]["energy_share"], 1.0);
}

/// Two periods: the day combines them by the formulas of Directive 2002/44/EC Annex A and
/// ISO 2631-1 6.3.2, the shares and the times to the levels follow from the same numbers.
#[test]
fn a_two_period_day_combines_energy_and_dose() {
    let path = write(
        "two.toml",
        r#"
measure = 20
[[period]]
name = "track"
duration = "3h"
road = "D"
speed = 8.0
[[period]]
name = "road"
duration = 3600
gd_n0 = 2e-5
seed = 7
speed = 15
set = { "seat.k" = 80000 }
"#,
    );
    let r = json(&["exposure", "--json", "--cycle", path.to_str().unwrap()]);
    let p = r["periods"].as_array().unwrap();
    let f = |v: &Value, k: &str| v[k].as_f64().unwrap();
    let energy: Vec<f64> = p
        .iter()
        .map(|q| f(q, "aw_m_s2").powi(2) * f(q, "duration_s"))
        .collect();
    let aren = ((energy[0] + energy[1]) / 28800.0).sqrt();
    assert!((f(&r["daily"]["nho09_aren"], "value") / aren - 1.0).abs() < 1e-12);
    let dose: Vec<f64> = p
        .iter()
        .map(|q| f(q, "vdv_m_s1_75").powi(4) * f(q, "duration_s") / f(q, "measured_s"))
        .collect();
    let vdvr = (dose[0] + dose[1]).powf(0.25);
    assert!((f(&r["daily"]["nho09_vdvr"], "value") / vdvr - 1.0).abs() < 1e-12);
    assert!((f(&p[0], "energy_share") - energy[0] / (energy[0] + energy[1])).abs() < 1e-12);
    assert_eq!(p[1]["seed"], 7);
    assert_eq!(p[0]["seed"], 1);
    assert_eq!(p[1]["gd_n0_m3"], 2e-5);
    assert_eq!(p[1]["set"][0], "seat.k=80000");
    let t = f(&r["time_to"]["nho09_aren"], "limit_s");
    assert!((aren * (t / 14400.0).sqrt() / 1.1 - 1.0).abs() < 1e-12);
    let dominant = if energy[0] > energy[1] {
        "track"
    } else {
        "road"
    };
    assert_eq!(r["dominant"]["energy"], dominant);
}

#[test]
fn bad_cycle_files_are_refused_naming_the_key() {
    for (text, needle) in [
        (
            "[[period]]\nduration = 10\nroad = \"E\"\nsped = 3\n",
            "sped",
        ),
        (
            "[[period]]\nduration = -1\nroad = \"E\"\nspeed = 3\n",
            "duration",
        ),
        (
            "[[period]]\nduration = 10\nroad = \"Q\"\nspeed = 3\n",
            "road = 'Q'",
        ),
        (
            "[[period]]\nduration = 10\nroad = \"E\"\ngd_n0 = 1e-4\nspeed = 3\n",
            "one of road",
        ),
        (
            "[[period]]\nduration = 10\nspeed = 3\nset = { \"seat.k\" = -5 }\n",
            "seat.k",
        ),
        (
            "[[period]]\nduration = 10\nspeed = 3\nset = { \"solver.step\" = 1e-3 }\n",
            "solver.step",
        ),
        ("name = \"x\"\nperiod = []\n", "at least one period"),
    ] {
        let path = write("bad.toml", text);
        let (ok, _, err) = fullcar(&["exposure", "--cycle", path.to_str().unwrap()]);
        assert!(!ok, "{text}");
        assert!(err.contains(needle), "{text}: {err}");
    }
    let (ok, _, err) = fullcar(&[
        "exposure",
        "--speed",
        "5",
        "--cycle",
        concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/examples/cycles/paper_day.toml"
        ),
    ]);
    assert!(!ok && err.contains("--speed"), "{err}");
}
