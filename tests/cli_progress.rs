//! The progress bar of long runs through the built binary: drawn on a terminal (a pseudo-terminal
//! from util-linux `script`), absent with `--quiet` and when stderr is not a terminal.

use std::process::Command;

const RUN: &str = "exposure --duration 3600 --seeds 3"; // ten 1-h drives: a few seconds

fn on_a_terminal(args: &str) -> String {
    let bin = env!("CARGO_BIN_EXE_fullcar");
    let out = Command::new("script")
        .args(["-qec", &format!("{bin} {args} >/dev/null"), "/dev/null"])
        .output()
        .expect("util-linux `script` runs the command on a pseudo-terminal");
    assert!(out.status.success(), "{out:?}");
    String::from_utf8_lossy(&out.stdout).into_owned()
}

#[test]
fn a_long_exposure_run_shows_a_bar_on_a_terminal_and_none_when_quiet() {
    let shown = on_a_terminal(RUN);
    assert!(
        shown.contains("eta") && shown.contains('%'),
        "no bar: {shown:?}"
    );
    let quiet = on_a_terminal(&format!("{RUN} --quiet"));
    assert!(!quiet.contains("eta"), "{quiet:?}");
}

#[test]
fn no_bar_when_stderr_is_not_a_terminal() {
    let out = Command::new(env!("CARGO_BIN_EXE_fullcar"))
        .args(RUN.split(' '))
        .output()
        .unwrap();
    assert!(out.status.success());
    assert!(
        out.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}
