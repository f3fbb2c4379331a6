//! `fullcar paper`: the whole paper on the built-in defaults, one section after another —
//! Table 2 (as printed and with the erratum lf = 1.50 m), Figure 3, Figure 2 at h = 1 ms and at the
//! paper's h = 0.08825 s, and the section 3.3 exposure verdict.

use super::common::{Common, Drive};
use super::{exposure, frf, modes, simulate};
use std::path::PathBuf;

/// Arguments of `paper`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Shared options (applied to every section).
    #[command(flatten)]
    pub common: Common,
    /// Directory for the figures and CSV files.
    #[arg(long, default_value = "out/paper")]
    pub out: PathBuf,
    /// Road seed.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
}

fn section(title: &str) {
    println!("\n=== {title} ===\n");
}

/// Runs every section; the first error stops the run.
pub fn run(a: &Args) -> Result<(), String> {
    let common = |extra: &[&str]| {
        let mut c = a.common.clone();
        c.set.extend(extra.iter().map(|s| s.to_string()));
        c
    };
    section("Table 2: natural frequencies and mode shapes, Table 1 as printed (lf = 1.55 m)");
    modes::run(&modes::Args {
        common: common(&[]),
    })?;
    section("Table 2 with lf = 1.50 m (the value the paper's Table 2 was computed with)");
    modes::run(&modes::Args {
        common: common(&["geometry.lf=1.5"]),
    })?;
    section("Figure 3: seat transmissibility at 10 m/s");
    frf::run(&frf::Args {
        common: common(&[]),
        speed: 10.0,
        fmin: 0.1,
        fmax: 30.0,
        points: 600,
        out: a.out.join("figure3"),
    })?;
    // The paper's drive: class E at 10 m/s.
    let drive = |step: f64| Drive {
        road: "E".into(),
        speed: 10.0,
        step,
        seed: a.seed,
    };
    let sim = |step: f64, duration: f64, dir: &str| simulate::Args {
        common: common(&[]),
        solver: "all".into(),
        drive: drive(step),
        duration,
        out: Some(a.out.join(dir)),
        output_interval: Some(if step < 0.01 { 0.01 } else { step }),
        outputs: None,
        files: Default::default(),
    };
    section("Figure 2: the three integrators, class E road, 10 m/s, h = 1 ms");
    simulate::run(&sim(1e-3, 20.0, "figure2"))?;
    section("Figure 2 at the paper's step h = 0.08825 s");
    simulate::run(&sim(0.08825, 20.0, "figure2_paper_step"))?;
    section("Section 3.3: whole-body vibration exposure (four periods of 1 h)");
    exposure::run(&exposure::Args {
        common: common(&[]),
        drive: drive(1e-3),
        duration: 600.0,
        periods: "4x1h".into(),
        seeds: 8,
        files: Default::default(),
    })?;
    println!("\nFigures and CSV files are in {}", a.out.display());
    Ok(())
}
