//! One rule for where commands write: nothing without `--out` (in the current folder or
//! anywhere), and with it the command says what it wrote.

use std::process::Command;

fn in_empty_dir(tag: &str, args: &[&str]) -> (std::path::PathBuf, String) {
    let d = std::env::temp_dir().join(format!("fullcar-rule-{}-{tag}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_fullcar"))
        .args(args)
        .current_dir(&d)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    (d, String::from_utf8(out.stdout).unwrap())
}

#[test]
fn without_out_nothing_is_written() {
    for (tag, args) in [
        ("frf", &["frf", "--points", "50"][..]),
        ("frf-json", &["frf", "--points", "50", "--json"][..]),
        (
            "frf-ch",
            &["frf", "--points", "50", "--channels", "body"][..],
        ),
        ("sim", &["simulate", "--duration", "1"][..]),
    ] {
        let (d, stdout) = in_empty_dir(tag, args);
        let left: Vec<_> = std::fs::read_dir(&d).unwrap().collect();
        assert!(left.is_empty(), "{args:?} wrote {left:?}");
        if args.contains(&"--json") {
            let v: serde_json::Value = serde_json::from_str(&stdout).unwrap();
            assert_eq!(v["files"].as_array().map(Vec::len), Some(0), "{v}");
        }
    }
    let (_, text) = in_empty_dir("frf-text", &["frf", "--points", "50"]);
    assert!(text.contains("no files written (--out DIR"), "{text}");
}

#[test]
fn with_out_the_command_says_what_it_wrote() {
    let (d, text) = in_empty_dir("frf-out", &["frf", "--points", "50", "--out", "o"]);
    for f in ["frf.csv", "frf.svg", "frf.png"] {
        assert!(d.join("o").join(f).exists(), "{f}");
        assert!(text.contains(f), "{text}");
    }
    let (d, text) = in_empty_dir("sim-out", &["simulate", "--duration", "1", "--out", "o"]);
    for f in ["simulate.csv", "simulate.svg", "simulate.png"] {
        assert!(d.join("o").join(f).exists(), "{f}");
        assert!(text.contains(f), "{text}");
    }
}
