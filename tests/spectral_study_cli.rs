//! Duty cycles and sweeps by the stationary method, through the binary: `exposure --cycle
//! --method spectral` against the time-domain cycle over seeds, the day's spread against a hand
//! computation, `sweep --method spectral` refusing seeds and agreeing with `exposure --method
//! spectral` at the same point.

mod cli_support;

use cli_support::fullcar;
use serde_json::Value;
use std::path::{Path, PathBuf};

fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("fullcar-study27-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A two-period cycle (class C at 15 m/s for 1 h, class D at 6 m/s for 2 h), each period
/// measured for 120 s, with the seeds `seeds` and an optional extra line in the second period.
fn cycle_file(d: &Path, name: &str, seeds: [u64; 2], extra: &str) -> PathBuf {
    let path = d.join(format!("{name}.toml"));
    std::fs::write(
        &path,
        format!(
            "measure = \"120s\"\n\n[[period]]\nname = \"road\"\nduration = \"1h\"\nroad = \"C\"\n\
             speed = 15.0\nseed = {}\n\n[[period]]\nname = \"track\"\nduration = \"2h\"\n\
             road = \"D\"\nspeed = 6.0\nseed = {}\n{extra}",
            seeds[0], seeds[1]
        ),
    )
    .unwrap();
    path
}

fn json(args: &[&str]) -> Value {
    let (ok, out, err) = fullcar(args);
    assert!(ok, "{args:?}: {err}");
    serde_json::from_str(&out).unwrap()
}

fn num(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

/// `exposure --method spectral --cycle PATH --json`: (success, stdout, stderr).
fn run_spectral_cycle(path: &Path) -> (bool, String, String) {
    let p = path.to_str().unwrap();
    fullcar(&["exposure", "--method", "spectral", "--cycle", p, "--json"])
}

fn spectral_cycle(path: &Path) -> Value {
    let (ok, out, err) = run_spectral_cycle(path);
    assert!(ok, "{}: {err}", path.display());
    serde_json::from_str(&out).unwrap()
}

#[test]
fn the_cycle_mean_over_seeds_lies_within_the_predicted_spread() {
    let d = dir("cycle");
    let s = spectral_cycle(&cycle_file(&d, "c", [1, 2], ""));
    let day = &s["day_spread"];
    let (a8, a8_std) = (num(&day["a8_expected_m_s2"]), num(&day["a8_std_m_s2"]));
    assert_eq!(num(&s["daily"]["nho09_aren"]["value"]), a8);
    // A(8)² is unbiased: its mean over n independent days has sd sqrt(V / n), with
    // sqrt(V) = 2 A(8) sd(A(8)) (first order, as the report gives it).
    let n = 6;
    let mut squares = Vec::new();
    for k in 0..n {
        let t = json(&[
            "exposure",
            "--cycle",
            cycle_file(&d, &format!("t{k}"), [2 * k + 1, 2 * k + 2], "")
                .to_str()
                .unwrap(),
            "--json",
        ]);
        let aren = num(&t["daily"]["nho09_aren"]["value"]);
        assert!(
            aren > num(&day["a8_p05_m_s2"]) * 0.9 && aren < num(&day["a8_p95_m_s2"]) * 1.1,
            "seed pair {k}: aren {aren} far outside the 5 % .. 95 % band"
        );
        squares.push(aren * aren);
    }
    let mean = squares.iter().sum::<f64>() / n as f64;
    let sd_mean = 2.0 * a8 * a8_std / (n as f64).sqrt();
    assert!(
        (mean - a8 * a8).abs() < 3.0 * sd_mean,
        "time-domain mean A(8)² {mean} vs spectral {} (3 sd = {})",
        a8 * a8,
        3.0 * sd_mean
    );
    // The spread is a real one: the seeds scatter.
    let (lo, hi) = squares
        .iter()
        .fold((f64::INFINITY, 0f64), |(l, h), &x| (l.min(x), h.max(x)));
    assert!(hi > lo, "{squares:?}");
}

#[test]
fn the_days_spread_is_the_sum_of_the_periods_by_hand() {
    let d = dir("hand");
    let s = spectral_cycle(&cycle_file(&d, "c", [1, 2], ""));
    // Period i: mean square σ_i² = aw_i², Var(ms_i) = 2 σ_i⁴ / ν_i; weight w_i = T_i / 8 h.
    let (mut m, mut v) = (0.0, 0.0);
    for p in s["periods"].as_array().unwrap() {
        let (aw, nu) = (num(&p["aw_m_s2"]), num(&p["spread"]["dof"]));
        let w = num(&p["duration_s"]) / 28_800.0;
        m += w * aw * aw;
        v += w * w * 2.0 * aw.powi(4) / nu;
    }
    let day = &s["day_spread"];
    let close = |key: &str, want: f64| {
        let got = num(&day[key]);
        assert!((got - want).abs() <= 1e-12 * want, "{key}: {got} vs {want}");
    };
    close("a8_expected_m_s2", m.sqrt());
    close("a8_std_m_s2", v.sqrt() / (2.0 * m.sqrt()));
    let nu = 2.0 * m * m / v;
    close("dof", nu);
    // Wilson-Hilferty: (A(8)² / M)^(1/3) normal, mean 1 − c, variance c = 2 / (9 ν);
    // z(0.95) = 1.644854 (Abramowitz and Stegun Table 26.5).
    let c = 2.0 / (9.0 * nu);
    let p95 = (m * (1.0 - c + 1.644_853_6 * c.sqrt()).powi(3)).sqrt();
    let got = num(&day["a8_p95_m_s2"]);
    assert!((got - p95).abs() < 1e-7 * p95, "{got} vs {p95}");
    // This day straddles NHO-09's limit 1.1 m/s² inside its 5 % .. 95 % band, and is above the
    // action value 0.5 m/s² in 95 % of days and more: the probabilities must say the same.
    let (p05, limit) = (num(&day["a8_p05_m_s2"]), 1.1);
    assert!(p05 < limit && limit < got && p05 > 0.5, "{p05} {got}");
    let above = num(&day["p_nho09_aren_above_limit"]);
    assert!(above > 0.05 && above < 0.95, "{above}");
    assert!(num(&day["p_nho09_aren_above_action"]) > 0.95);
    assert!(s["periods"][0]["comfort_band"].is_string());
}

#[test]
fn a_period_without_a_stationary_spectrum_is_refused_by_name() {
    let d = dir("refuse");
    let survey = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/data/survey.csv");
    let p = d.join("measured.toml");
    std::fs::write(
        &p,
        format!(
            "[[period]]\nname = \"yard\"\nduration = \"1h\"\nroad_file = \"{}\"\nspeed = 5.0\n",
            survey.display()
        ),
    )
    .unwrap();
    let (ok, _, err) = run_spectral_cycle(&p);
    assert!(
        !ok && err.contains("period 'yard'") && err.contains("road_file"),
        "{err}"
    );
    let standing = cycle_file(&d, "standing", [1, 2], "").with_extension("toml");
    let text = std::fs::read_to_string(&standing)
        .unwrap()
        .replace("speed = 6.0", "speed = 0.0");
    std::fs::write(&standing, text).unwrap();
    let (ok, _, err) = run_spectral_cycle(&standing);
    assert!(
        !ok && err.contains("period 'track'") && err.contains("speed = 0") && err.contains("m/s"),
        "{err}"
    );
}

/// `sweep FILE --method spectral --out OUT` and `extra`: (success, stdout, stderr).
fn sweep_spectral(file: &Path, out: &Path, extra: &[&str]) -> (bool, String, String) {
    let (f, o) = (file.to_str().unwrap(), out.to_str().unwrap());
    let mut args = vec!["sweep", f, "--method", "spectral", "--out", o];
    args.extend(extra);
    fullcar(&args)
}

#[test]
fn sweep_spectral_refuses_seeds() {
    let d = dir("seeds");
    for (name, text, key) in [
        ("count", "seeds = 3\n[axes]\nspeed = [5, 10]\n", "seeds"),
        ("axis", "[axes]\n\"road.seed\" = [1, 2]\n", "road.seed"),
        ("list", "mode = \"list\"\n[[run]]\nseed = 4\n", "seed"),
    ] {
        let f = d.join(format!("{name}.toml"));
        std::fs::write(&f, text).unwrap();
        let out = d.join(format!("out-{name}"));
        let (ok, _, err) = sweep_spectral(&f, &out, &[]);
        assert!(
            !ok && err.contains(key) && err.contains("seeds mean nothing"),
            "{name}: {err}"
        );
        assert!(!out.join("summary.csv").exists(), "{name}");
    }
}

#[test]
fn sweep_spectral_gives_exposure_spectral_at_the_same_point() {
    let d = dir("point");
    let f = d.join("point.toml");
    std::fs::write(
        &f,
        "duration = 300\nexposure = \"4h\"\n[axes]\nroad = [\"D\"]\nspeed = [12, 4]\n\
         \"seat.k\" = [40000]\n",
    )
    .unwrap();
    let out = d.join("out");
    let (ok, text, err) = sweep_spectral(&f, &out, &["--json"]);
    assert!(ok, "{err}");
    let s: Value = serde_json::from_str(&text).unwrap();
    let rows = s["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 2);
    for (row, speed) in rows.iter().zip(["12", "4"]) {
        let line = format!(
            "exposure --method spectral --road D --speed {speed} --duration 300 --periods 4h \
             --set seat.k=40000 --json"
        );
        let e = json(&line.split_whitespace().collect::<Vec<_>>());
        assert_eq!(row["inputs"]["speed_m_s"], speed);
        assert_eq!(num(&row["aw_m_s2"]), num(&e["expected"]["aw_m_s2"]));
        assert_eq!(
            num(&row["aren_m_s2"]),
            num(&e["daily"]["nho09_aren"]["value"])
        );
        for (k, want) in [
            ("aw_p05_m_s2", &e["spread"]["aw_p05_m_s2"]),
            ("aw_p95_m_s2", &e["spread"]["aw_p95_m_s2"]),
            (
                "p_nho09_aren_above_limit",
                &e["spread"]["p_nho09_aren_above_limit"],
            ),
            ("p_eu_a8_above_action", &e["spread"]["p_eu_a8_above_action"]),
        ] {
            let (got, want) = (num(&row[k]), num(want));
            assert!(
                (got - want).abs() <= 1e-12 * want.max(1e-300),
                "{speed} m/s {k}: {got} vs {want}"
            );
        }
    }
    // A directory with a time-domain table is not mixed with spectral summaries.
    let mixed = d.join("mixed");
    std::fs::create_dir_all(&mixed).unwrap();
    std::fs::write(mixed.join("results.csv"), "run\n").unwrap();
    let (ok, _, err) = sweep_spectral(&f, &mixed, &[]);
    assert!(!ok && err.contains("results.csv"), "{err}");
    assert!(!mixed.join("summary.csv").exists());
    // summary.csv holds the same numbers as the JSON.
    let text = std::fs::read_to_string(out.join("summary.csv")).unwrap();
    let lines: Vec<Vec<&str>> = text.lines().map(|l| l.split(',').collect()).collect();
    let c = lines[0].iter().position(|h| *h == "aw_p95_m_s2").unwrap();
    assert_eq!(
        lines[1][c].parse::<f64>().unwrap(),
        num(&rows[0]["aw_p95_m_s2"])
    );
}

/// README "The tractor driver's day": the table of both methods and the spectral day's figures
/// are what the commands print.
#[test]
fn the_readme_tractor_study_is_what_the_sweeps_give() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let readme = std::fs::read_to_string(root.join("README.md")).unwrap();
    let d = dir("readme");
    let design = |file: &str, extra: &[&str]| -> Vec<Vec<String>> {
        let out = d.join(file.replace('/', "-"));
        let f = root.join(file);
        let mut args = vec!["sweep", f.to_str().unwrap(), "--out", out.to_str().unwrap()];
        args.extend(extra);
        args.push("--quiet");
        let (ok, _, err) = fullcar(&args);
        assert!(ok, "{file}: {err}");
        std::fs::read_to_string(out.join("design.csv"))
            .unwrap()
            .lines()
            .skip(1)
            .map(|l| l.split(',').map(String::from).collect())
            .collect()
    };
    let time = design("examples/sweeps/tractor_seat.toml", &[]);
    let spectral = design(
        "examples/sweeps/tractor_seat_spectral.toml",
        &["--method", "spectral"],
    );
    let table = readme
        .split("<!-- tractor-spectral-table")
        .nth(1)
        .expect("the README marks the table");
    let rows: Vec<&str> = table.lines().skip(3).take(4).collect();
    let v = |x: &str| x.parse::<f64>().unwrap();
    for (t, s) in time.iter().zip(&spectral) {
        // design.csv: seat.k, seat.c, count, then (time) mean, p95 / (spectral) max, p95 max.
        assert_eq!((&t[0], &t[1]), (&s[0], &s[1]));
        let cell = format!("{:.2} / {:.2} ({:.2})", v(&t[4]), v(&s[4]), v(&s[3]));
        let cell = if v(&s[4]) < 1.1 {
            format!("**{cell}**")
        } else {
            cell
        };
        let row = rows
            .iter()
            .find(|r| r.starts_with(&format!("   | {} |", t[0])))
            .unwrap_or_else(|| panic!("no README row for seat.k = {}", t[0]));
        assert!(
            row.contains(&cell),
            "seat {} {}: '{cell}' not in {row}",
            t[0],
            t[1]
        );
    }
    // The marginal seat's probability.
    let marginal = spectral
        .iter()
        .find(|s| s[0] == "60000" && s[1] == "1200")
        .unwrap();
    assert!(readme.contains(&format!("probability {:.2}", v(&marginal[5]))));
    // The two spectral days.
    let cycle = root.join("examples/cycles/tractor_day.toml");
    for (sets, text) in [
        (
            vec![],
            "aren = {a} m/s² (5 % .. 95 % of\n   one realisation of 3 x 300 s: {lo} .. {hi})",
        ),
        (
            vec!["--set", "seat.k=40000", "--set", "seat.c=1200"],
            "Spectral: aren = {a} m/s²\n   ({lo} .. {hi})",
        ),
    ] {
        let mut args = vec![
            "exposure",
            "--method",
            "spectral",
            "--json",
            "--cycle",
            cycle.to_str().unwrap(),
        ];
        args.extend(sets);
        let j = json(&args);
        let f = |x: &Value| format!("{:.3}", num(x));
        let want = text
            .replace("{a}", &f(&j["daily"]["nho09_aren"]["value"]))
            .replace("{lo}", &f(&j["day_spread"]["a8_p05_m_s2"]))
            .replace("{hi}", &f(&j["day_spread"]["a8_p95_m_s2"]));
        assert!(readme.contains(&want), "README lacks '{want}'");
    }
}
