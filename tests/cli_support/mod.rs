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

/// A fresh temporary directory for test `group`/`name` (removed first if left over).
pub fn temp_dir(group: &str, name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("fullcar-{group}-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A CSV the command wrote, as text cells: the header and the rows.
pub fn text_table(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| l.split(',').map(String::from).collect())
        .collect();
    (header, rows)
}

/// `fullcar sweep` on the sweep file `body` written to `d/out.toml`, results in `d/out`;
/// `Err` is its stderr.
pub fn sweep_in(d: &Path, body: &str, out: &str) -> Result<std::path::PathBuf, String> {
    let file = d.join(format!("{out}.toml"));
    std::fs::write(&file, body).unwrap();
    let o = d.join(out);
    let (ok, _, err) = fullcar(&[
        "sweep",
        file.to_str().unwrap(),
        "--out",
        o.to_str().unwrap(),
        "-q",
    ]);
    if ok {
        Ok(o)
    } else {
        Err(err)
    }
}
