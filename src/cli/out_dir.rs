//! An `--out` folder shared with the user's own files: a command overwrites only the files it
//! wrote there itself, listed in the folder's manifest `.fullcar-files` (per line a name and a
//! check of the content written, FNV-1a 64), and refuses, naming the file, to overwrite any other
//! (or one changed since) unless given `--force`.
//!
//! Every file a command may write is claimed before anything is computed, so a refusal comes at
//! once, not after an hour of simulation; a claimed name is in the manifest (without a check)
//! before its file is written, and [`record`] adds the check once it is.

use std::path::Path;

/// The manifest's file name in an `--out` folder.
pub const MANIFEST: &str = ".fullcar-files";

/// FNV-1a (64 bit) of `bytes` as 16 hex digits.
pub fn fnv(bytes: &[u8]) -> String {
    let h = bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    });
    format!("{h:016x}")
}

/// The manifest: (name, check of the content written, or "" while being written).
fn read(dir: &Path) -> Result<Vec<(String, String)>, String> {
    let manifest = dir.join(MANIFEST);
    if !manifest.exists() {
        return Ok(Vec::new());
    }
    Ok(super::limits::read_text(&manifest, "--out", 1 << 20)?
        .lines()
        .map(|l| {
            let (n, c) = l.split_once('\t').unwrap_or((l, ""));
            (n.to_string(), c.to_string())
        })
        .collect())
}

fn write(dir: &Path, listed: &[(String, String)]) -> Result<(), String> {
    let manifest = dir.join(MANIFEST);
    let text: String = listed.iter().map(|(n, c)| format!("{n}\t{c}\n")).collect();
    std::fs::write(&manifest, text).map_err(|e| format!("{}: {e}", manifest.display()))
}

fn content_check(path: &Path) -> Option<String> {
    std::fs::metadata(path)
        .ok()
        .filter(|m| m.is_file())
        .and_then(|_| std::fs::read(path).ok())
        .map(|b| fnv(&b))
}

/// Claims the files `names` in folder `dir` (created if missing) for `command`: each either does
/// not exist, is the file fullcar wrote there (its check in the manifest matches, or it was being
/// written), or `force` is given; then lists them all. A listed file in `resumable` is ours
/// whatever its content (a sweep's table, whose rows the sweep checks one by one).
pub fn claim(
    dir: &Path,
    names: &[&str],
    resumable: &[&str],
    command: &str,
    force: bool,
) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("--out {}: {e}", dir.display()))?;
    let mut listed = read(dir)?;
    for name in names {
        let path = dir.join(name);
        if force || std::fs::symlink_metadata(&path).is_err() {
            continue;
        }
        let ours = match listed.iter().find(|(n, _)| n == name) {
            Some((_, c)) if c.is_empty() || resumable.contains(name) => true,
            Some((_, c)) => content_check(&path).as_ref() == Some(c),
            None => false,
        };
        if !ours {
            return Err(format!(
                "--out {}: {} exists and is not a file fullcar wrote there (or it changed since); \
                 `{command}` would overwrite it: move it, choose another --out, or pass --force",
                dir.display(),
                path.display()
            ));
        }
    }
    for name in names {
        match listed.iter_mut().find(|(n, _)| n == name) {
            Some(entry) => entry.1.clear(),
            None => listed.push((name.to_string(), String::new())),
        }
    }
    write(dir, &listed)
}

/// Records the checks of the claimed files `names` of `dir` that now exist (after writing them).
pub fn record(dir: &Path, names: &[&str]) -> Result<(), String> {
    let mut listed = read(dir)?;
    for (n, c) in listed.iter_mut() {
        if names.contains(&n.as_str()) {
            if let Some(check) = content_check(&dir.join(n.as_str())) {
                *c = check;
            }
        }
    }
    write(dir, &listed)
}
