//! The `fullcar` command line: one module per subcommand.

pub mod common;
pub mod cycle;
pub mod cycle_axes;
pub mod cycle_spectral;
pub mod export;
pub mod exposure;
pub mod exposure_spectral;
pub mod figure2;
pub mod fmu;
pub mod frf;
pub mod frf_channels;
pub mod interrupt;
pub mod json;
pub mod lift_off;
pub mod limits;
pub mod linearised;
pub mod modes;
pub mod out_dir;
pub mod output;
pub mod paper;
pub mod params;
pub mod plot;
pub mod progress;
pub mod road_file;
pub mod seat_axes;
pub mod select;
pub mod simulate;
pub mod spectral_peaks;
pub mod spectrum;
pub mod stdout;
pub mod sweep;
pub mod sweep_axes;
pub mod sweep_spectral;
pub mod sweep_trade_offs;
pub mod trade_offs;

use clap::{Parser, Subcommand};

/// Reproduces Mondin et al. (CILAMCE 2024) for the paper's car or your own, and builds the FullCar
/// FMUs (FMI 2.0 and 3.0, Co-Simulation and Model Exchange).
#[derive(Debug, Parser)]
#[command(name = "fullcar", version)]
pub struct Cli {
    /// What to run.
    #[command(subcommand)]
    pub command: Command,
}

/// Subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Natural frequencies and mode shapes (paper Table 2) beside the paper's values.
    Modes(modes::Args),
    /// Seat transmissibility (paper Figure 3): CSV, SVG and PNG figures, and the peaks.
    Frf(frf::Args),
    /// The three integrators on an ISO 8608 road (paper Figure 2): r.m.s. and deviations.
    Simulate(simulate::Args),
    /// ISO 2631-1 / EU / NHO-09 whole-body-vibration exposure (paper section 3.3).
    Exposure(exposure::Args),
    /// The whole paper on the defaults: Table 2, Figures 2 and 3, the exposure verdict.
    Paper(paper::Args),
    /// Package the FMUs: FMI 2.0 archives into target/fmu/<modelIdentifier>.fmu, FMI 3.0 ones
    /// into target/fmu/fmi3/<modelIdentifier>.fmu (the same binary), and the SSP systems.
    Fmu(fmu::Args),
    /// Writes the state-space system (A, B, C, D, named, with units), the road under the wheels
    /// and the seat response, for scipy or python-control.
    ExportSystem(export::Args),
    /// The FMU parameters `--set` and `--params` take; `--out FILE.ssv` writes them as an SSP
    /// parameter set with every default, unit and description.
    Params(params::Args),
    /// Many drives or duty cycles over axes of road, speed, seed, FMU parameters and duty
    /// cycles, on every core: DIR/results.csv (one row per run), summaries and figures.
    Sweep(sweep::Args),
    /// The seat's acceleration PSD (z, x, y, roll, pitch) and its one-third-octave bands by the
    /// stationary method, beside Welch's estimate of a time-domain drive; psd.csv, bands.csv and
    /// a figure with --out.
    Spectrum(spectrum::Args),
}

/// Runs the parsed command; an error is reported by `main` as one line and a non-zero exit.
pub fn run(cli: Cli) -> Result<(), String> {
    match cli.command {
        Command::Modes(a) => modes::run(&a),
        Command::Frf(a) => frf::run(&a),
        Command::Simulate(a) => simulate::run(&a),
        Command::Exposure(a) if a.method == exposure::Method::Spectral => match &a.cycle {
            Some(path) => cycle_spectral::run(path, &a.opts.common),
            None => exposure_spectral::run(&a),
        },
        Command::Exposure(a) => exposure::run(&a),
        Command::Paper(a) => paper::run(&a),
        Command::Fmu(a) => fmu::run(&a),
        Command::ExportSystem(a) => export::run(&a),
        Command::Params(a) => params::run(&a),
        Command::Sweep(a) if a.method == exposure::Method::Spectral => sweep_spectral::run(&a),
        Command::Sweep(a) => sweep::run(&a),
        Command::Spectrum(a) => spectrum::run(&a),
    }
}
