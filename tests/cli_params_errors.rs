//! The command line's parameters, errors and stdout through the built binary: `paper --json` is one
//! document, `--set` takes the FMU's parameters with the FMU's checks, `--params` reads an SSP
//! parameter set, errors name the flag the user gave, negative values parse, and a closed pipe
//! ends a command quietly.

mod cli_support;
use cli_support::fullcar;

use serde_json::Value;
use std::io::{BufRead, BufReader};
use std::path::PathBuf;
use std::process::{Command, Stdio};

fn json(args: &[&str]) -> Value {
    let (ok, out, err) = fullcar(args);
    assert!(ok, "{args:?}: {err}");
    serde_json::from_str(&out).unwrap_or_else(|e| panic!("{args:?}: {e}: {out}"))
}

fn error(args: &[&str]) -> String {
    let (ok, _, err) = fullcar(args);
    assert!(!ok, "{args:?} should fail");
    assert_eq!(
        err.trim_end().lines().count(),
        1,
        "{args:?}: one line: {err}"
    );
    err
}

struct TempDir(PathBuf);
impl TempDir {
    fn new(tag: &str) -> Self {
        let d = std::env::temp_dir().join(format!("fullcar-{tag}-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        Self(d)
    }
    fn path(&self, name: &str) -> String {
        self.0.join(name).to_str().unwrap().to_string()
    }
}
impl Drop for TempDir {
    fn drop(&mut self) {
        std::fs::remove_dir_all(&self.0).ok();
    }
}

#[test]
fn paper_json_is_one_document_with_a_member_per_section() {
    let dir = TempDir::new("paper-json");
    let v = json(&["paper", "--json", "--out", &dir.path("p")]);
    for key in [
        "table2",
        "table2_lf_1_50",
        "figure3",
        "figure2",
        "figure2_paper_step",
        "exposure",
    ] {
        assert!(v[key].is_object(), "{key} missing: {v}");
    }
    // The erratum section really has lf = 1.50 m, the first Table 1's 1.55 m.
    assert_eq!(v["table2"]["lf_m"], 1.55);
    assert_eq!(v["table2_lf_1_50"]["lf_m"], 1.5);
}

#[test]
fn paper_with_lf_set_does_not_claim_table_1_as_printed() {
    let dir = TempDir::new("paper-lf");
    let (ok, out, err) = fullcar(&["paper", "--set", "geometry.lf=1.5", "--out", &dir.path("p")]);
    assert!(ok, "{err}");
    assert!(!out.contains("Table 1 as printed"), "{out}");
    assert!(out.contains("the vehicle as set (lf = 1.5 m)"), "{out}");
}

#[test]
fn set_takes_the_fmu_parameters_a_command_uses() {
    // The exposure report's own hypothesis: Gd(n0) = 6.17e-4 m3.
    let v = json(&[
        "exposure",
        "--set",
        "road.Gd_n0=6.17e-4",
        "--duration",
        "20",
        "--seeds",
        "1",
        "--json",
    ]);
    assert_eq!(v["run"]["gd_n0_m3"].as_f64(), Some(6.17e-4), "{v}");

    let rms = |extra: &[&str], solver: &str| -> f64 {
        let mut args = vec!["simulate", "--duration", "2", "--solver", solver, "--json"];
        args.extend_from_slice(extra);
        let v = json(&args);
        v["methods"][0]["rms"]["seat_a_m_s2"].as_f64().unwrap()
    };
    let newmark = rms(&[], "newmark");
    let beta = rms(&["--set", "newmark.beta=0.3"], "newmark");
    assert!(newmark != beta, "newmark.beta reaches the integrator");
    let ss = rms(&[], "state-space");
    let coh = rms(&["--set", "road.coherence_cutoff=0.3"], "state-space");
    assert!(ss != coh, "road.coherence_cutoff reaches the road");

    // The FMU's checks and messages: name, value, range.
    let e = error(&["simulate", "--set", "newmark.beta=0.1"]);
    assert!(
        e.contains("newmark.beta") && e.contains("0.1") && e.contains("[0.25, 1]"),
        "{e}"
    );
    let e = error(&["modes", "--set", "seat.k=-5"]);
    assert!(
        e.contains("seat.k") && e.contains("-5") && e.contains("[1, 1e9]"),
        "{e}"
    );
    // A parameter the command does not use, and one the command has a flag for.
    let e = error(&["modes", "--set", "road.Gd_n0=6e-4"]);
    assert!(
        e.contains("road.Gd_n0") && e.contains("`modes` does not use"),
        "{e}"
    );
    let e = error(&["simulate", "--set", "solver.step=0.01"]);
    assert!(e.contains("--step"), "{e}");
    let e = error(&["simulate", "--set", "seat.coupling=1"]);
    assert!(
        e.contains("seat.coupling") && e.contains("co-simulation"),
        "{e}"
    );
}

#[test]
fn params_writes_an_ssp_parameter_set_that_every_command_reads() {
    let dir = TempDir::new("ssv");
    let file = dir.path("car.ssv");
    let (ok, _, err) = fullcar(&["params", "--out", &file]);
    assert!(ok, "{err}");
    let text = std::fs::read_to_string(&file).unwrap();
    assert!(text.contains("<ssv:ParameterSet"), "{text}");
    assert!(text.contains(
        "<ssv:Parameter name=\"geometry.lf\" description=\"Distance from the CG forward to the front axle (lf)\"><ssv:Real value=\"1.55\" unit=\"m\"/>"
    ));
    assert!(text.contains("name=\"newmark.beta\"") && text.contains("name=\"road.waviness\""));
    // The defaults file gives the default results, in every command.
    let f = |args: &[&str]| json(args)["natural_frequencies_hz"].clone();
    assert_eq!(
        f(&["modes", "--json", "--params", &file]),
        f(&["modes", "--json"])
    );
    let (ok, _, err) = fullcar(&["simulate", "--duration", "0.1", "--params", &file]);
    assert!(ok, "{err}");
    let (ok, _, err) = fullcar(&[
        "exposure",
        "--duration",
        "5",
        "--seeds",
        "1",
        "--params",
        &file,
    ]);
    assert!(ok, "{err}");

    // A changed value is applied; --set overrides the file.
    let edited = dir.path("lf.ssv");
    std::fs::write(
        &edited,
        text.replace(
            "<ssv:Real value=\"1.55\" unit=\"m\"/>",
            "<ssv:Real value=\"1.5\" unit=\"m\"/>",
        ),
    )
    .unwrap();
    let v = json(&["modes", "--json", "--params", &edited]);
    assert_eq!(v["lf_m"], 1.5);
    let v = json(&[
        "modes",
        "--json",
        "--params",
        &edited,
        "--set",
        "geometry.lf=1.6",
    ]);
    assert_eq!(v["lf_m"], 1.6);

    // The file is checked like --set, and a step in the file that the flag contradicts is refused.
    let bad = dir.path("bad.ssv");
    std::fs::write(&bad, text.replace("value=\"98935\"", "value=\"-1\"")).unwrap();
    let e = error(&["modes", "--params", &bad]);
    assert!(
        e.contains("bad.ssv") && e.contains("seat.k") && e.contains("-1"),
        "{e}"
    );
    std::fs::write(
        &bad,
        text.replace("value=\"0.001\" unit=\"s\"", "value=\"0.0005\" unit=\"s\""),
    )
    .unwrap();
    let e = error(&["simulate", "--params", &bad]);
    assert!(e.contains("solver.step") && e.contains("--step"), "{e}");
    std::fs::write(
        &bad,
        text.replace("value=\"1.55\" unit=\"m\"", "value=\"1550\" unit=\"mm\""),
    )
    .unwrap();
    let e = error(&["modes", "--params", &bad]);
    assert!(e.contains("geometry.lf") && e.contains("mm"), "{e}");
}

#[test]
fn errors_name_the_flag_given_once_and_negative_values_parse() {
    let e = error(&["simulate", "--step", "0", "--duration", "1"]);
    assert!(
        e.contains("--step 0") && !e.contains("--output-interval"),
        "{e}"
    );
    let e = error(&["simulate", "--step", "1e-7", "--duration", "1"]);
    assert!(e.contains("--step") && e.contains(">= 0.000001"), "{e}");
    assert_eq!(e.matches("must be").count(), 1, "said once: {e}");
    let e = error(&["simulate", "--set", "road.n_min=3", "--duration", "1"]);
    assert!(e.contains("road.n_min = 3"), "{e}");
    assert_eq!(e.matches("road.n_min = 3").count(), 1, "said once: {e}");
    // A negative number is a value, and reaches the validation that names it.
    for args in [
        &["simulate", "--speed", "-10", "--duration", "1"][..],
        &["exposure", "--speed", "-10", "--duration", "1"][..],
        &["frf", "--speed", "-10"][..],
        &["simulate", "--step", "-0.001", "--duration", "1"][..],
        &["modes", "--set", "seat.y=-0.52", "--json"][..],
    ] {
        let (_, _, err) = fullcar(args);
        assert!(!err.contains("unexpected argument"), "{args:?}: {err}");
    }
    let v = json(&["modes", "--set", "seat.y=-0.52", "--json"]);
    assert!(v["natural_frequencies_hz"].is_array());
}

#[test]
fn a_closed_stdout_ends_the_command_quietly() {
    let dir = TempDir::new("pipe");
    let mut child = Command::new(env!("CARGO_BIN_EXE_fullcar"))
        .args(["frf", "--json", "--points", "4000", "--out", &dir.path("f")])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = String::new();
    BufReader::new(child.stdout.take().unwrap())
        .read_line(&mut first)
        .unwrap();
    // The reader is gone now (like `| head -1`); the JSON is far larger than a pipe buffer.
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(first.trim(), "{");
    assert!(out.status.success(), "{:?}: {err}", out.status);
    assert!(
        !err.contains("panicked") && !err.contains("Broken pipe"),
        "{err}"
    );
}

#[test]
fn paper_refuses_a_step_it_does_not_take_and_names_the_commands_that_do() {
    // `paper` has no --step: pointing to one would send the user to an option that does not exist.
    let dir = TempDir::new("paper-step");
    let (ok, _, err) = fullcar(&[
        "paper",
        "--set",
        "solver.step=0.002",
        "--out",
        &dir.path("p"),
    ]);
    assert!(!ok);
    assert!(err.contains("solver.step"), "{err}");
    assert!(!err.contains("paper --step"), "{err}");
    assert!(err.contains("fullcar simulate"), "{err}");
    // The seed is the one such parameter `paper` takes, with its own flag.
    let (ok, _, err) = fullcar(&["paper", "--set", "road.seed=3", "--out", &dir.path("p")]);
    assert!(!ok);
    assert!(err.contains("paper --seed"), "{err}");
}

#[test]
fn a_parameter_file_at_its_defaults_runs_paper_and_a_changed_step_is_refused() {
    // `fullcar params --out` lists solver.step = 0.001 s; `paper` also runs the paper's 0.08825 s,
    // and a default in the file must not count as a request for 1 ms there.
    let dir = TempDir::new("paper-params");
    let file = dir.path("p.ssv");
    let (ok, _, err) = fullcar(&["params", "--out", &file]);
    assert!(ok, "{err}");
    let (ok, _, err) = fullcar(&["paper", "--params", &file, "--out", &dir.path("p")]);
    assert!(ok, "{err}");
    let text = std::fs::read_to_string(&file).unwrap();
    let changed = text.replacen("value=\"0.001\"", "value=\"0.002\"", 1);
    assert_ne!(text, changed, "the file lists solver.step = 0.001");
    std::fs::write(&file, changed).unwrap();
    let (ok, _, err) = fullcar(&["paper", "--params", &file, "--out", &dir.path("p")]);
    assert!(!ok);
    assert!(
        err.contains("solver.step") && err.contains("fullcar simulate"),
        "{err}"
    );
    // simulate takes the step from its flag and names both when they differ.
    let (ok, _, err) = fullcar(&["simulate", "--params", &file, "--duration", "0.1"]);
    assert!(!ok);
    assert!(err.contains("--step"), "{err}");
}

/// A file that is not XML at all (a CSV survey, plain text) is named for what it is, with the
/// fix; only an empty file is called empty.
#[test]
fn a_params_file_that_is_not_xml_says_what_it_is() {
    let survey = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/data/survey.csv");
    let e = error(&["modes", "--params", survey]);
    assert!(!e.contains("empty file"), "{e}");
    assert!(e.contains("survey.csv: line 1 '# A synthetic"), "{e}");
    assert!(
        e.contains("a CSV table, not XML") && e.contains("--road-file"),
        "{e}"
    );
    assert!(e.contains("fullcar params --out car.ssv"), "{e}");
    let d = TempDir::new("not-xml");
    std::fs::write(d.path("notes.txt"), "seat.k = 90000\n").unwrap();
    let e = error(&["modes", "--params", &d.path("notes.txt")]);
    assert!(
        e.contains("'seat.k = 90000': text without any XML element"),
        "{e}"
    );
    std::fs::write(d.path("empty.ssv"), "\n").unwrap();
    let e = error(&["modes", "--params", &d.path("empty.ssv")]);
    assert!(
        e.contains("empty file; --params takes an SSP parameter set"),
        "{e}"
    );
}

#[test]
fn the_params_table_is_in_columns() {
    // `fullcar params` through the binary: under the header, the unit, set-by and description
    // columns start at the same character on every line (they did not: the default's width
    // was ignored).
    let (ok, out, err) = fullcar(&["params"]);
    assert!(ok, "{err}");
    let lines: Vec<Vec<char>> = out.lines().map(|l| l.chars().collect()).collect();
    let header: String = lines[0].iter().collect();
    assert!(header.starts_with("parameter"), "{header}");
    for title in ["unit", "set by", "description"] {
        let col = header.find(title).unwrap();
        for l in &lines[1..] {
            let text: String = l.iter().collect();
            assert!(
                l.len() > col && l[col] != ' ' && l[col - 1] == ' ',
                "{title} at {col}: {text}"
            );
        }
    }
    assert!(lines.len() > 30, "{out}");
}
