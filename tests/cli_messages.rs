//! Error messages name what the user typed, where, and the fix.

mod cli_support;
use cli_support::fullcar;

fn dir(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("fullcar-msg-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn an_unknown_set_name_gets_a_did_you_mean() {
    for (typed, meant) in [
        ("seat.K", "seat.k"),
        ("geometry.Lf", "geometry.lf"),
        ("seat.kk", "seat.k"),
    ] {
        let set = format!("{typed}=1");
        let (ok, _, err) = fullcar(&["modes", "--set", &set]);
        assert!(!ok);
        assert!(
            err.contains(&format!("did you mean '{meant}'?")),
            "{typed}: {err}"
        );
    }
    let (_, _, err) = fullcar(&["modes", "--set", "nothing.like.it=1"]);
    assert!(!err.contains("did you mean"), "{err}");
}

#[test]
fn a_sweep_key_typo_is_reported_as_a_key_of_the_file() {
    let d = dir("sweep");
    let file = d.join("typo.toml");
    std::fs::write(&file, "duration = 1\n[axes]\nroads = [\"C\"]\n").unwrap();
    let out = d.join("out");
    let (ok, _, err) = fullcar(&[
        "sweep",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(!ok);
    assert!(
        err.contains("typo.toml") && err.contains("sweep key 'roads'"),
        "{err}"
    );
    assert!(
        err.contains("did you mean 'road'?") && !err.contains("--set"),
        "{err}"
    );
}

#[test]
fn a_cycle_file_given_to_sweep_is_recognised() {
    let cycle = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/cycles/paper_day.toml"
    );
    let out = dir("cycle").join("out");
    let (ok, _, err) = fullcar(&["sweep", cycle, "--out", out.to_str().unwrap()]);
    assert!(!ok);
    assert!(
        err.contains("duty-cycle file") && err.contains("exposure --cycle"),
        "{err}"
    );
    assert!(!err.contains("unknown field"), "{err}");
}
