//! The `fullcar` binary run as a user runs it, for the CLI tests: one helper, not one per file.

#![allow(dead_code)]

use std::path::Path;
use std::process::Command;

/// Runs `fullcar ARGS`: (exit status success, stdout, stderr).
pub fn fullcar(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_fullcar"))
        .args(args)
        .output()
        .expect("run fullcar");
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// A CSV the command wrote: column names without their unit suffix (`seat.z [m]` -> `seat.z`)
/// and the rows as numbers.
pub fn csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header = lines
        .next()
        .unwrap()
        .split(',')
        .map(|h| h.split(" [").next().unwrap().to_string())
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    (header, rows)
}
