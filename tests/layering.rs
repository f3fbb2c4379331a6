//! The layering rule "physics has no FMI types and no FFI" (CONTRIBUTING.md, "Code layout and
//! rules"), checked on the sources: no file of the physics modules names the FMI layer, declares
//! an `extern` function or uses `unsafe`. Module privacy cannot forbid a sibling module's use of a
//! public one, so the rule is a test.

use std::path::Path;

/// The physics modules (`src/<name>`).
const PHYSICS: [&str; 6] = ["model", "road", "solver", "comfort", "sim", "companion"];

fn rust_files(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

#[test]
fn physics_modules_name_no_fmi_and_no_ffi() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    for m in PHYSICS {
        rust_files(&src.join(m), &mut files);
    }
    assert!(files.len() > 30, "found only {} physics files", files.len());
    let forbidden = [
        "crate::fmi",
        "super::fmi",
        "extern \"C\"",
        "unsafe ",
        "unsafe{",
    ];
    let mut bad = Vec::new();
    for f in &files {
        let text = std::fs::read_to_string(f).unwrap();
        for (n, line) in text.lines().enumerate() {
            let code = line.split("//").next().unwrap_or("");
            for word in forbidden {
                if code.contains(word) {
                    bad.push(format!("{}:{}: {word}", f.display(), n + 1));
                }
            }
        }
    }
    assert!(
        bad.is_empty(),
        "physics names the FMI layer or FFI:\n{}",
        bad.join("\n")
    );
}
