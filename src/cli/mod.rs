//! The `fullcar` command line: one module per subcommand.

pub mod common;
pub mod fmu;
pub mod frf;
pub mod modes;
pub mod plot;

use clap::{Parser, Subcommand};

/// Reproduces Mondin et al. (CILAMCE 2024) and builds the FullCar FMU.
#[derive(Debug, Parser)]
#[command(name = "fullcar", version, about)]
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
    /// Seat transmissibility (paper Figure 3): CSV and SVG plot.
    Frf(frf::Args),
    /// Package the FMI 2.0 Co-Simulation FMU(s) into target/fmu/<modelIdentifier>.fmu.
    Fmu(fmu::Args),
}

/// Runs the parsed command; an error is reported by `main` as one line and a non-zero exit.
pub fn run(cli: Cli) -> Result<(), String> {
    match cli.command {
        Command::Modes(a) => modes::run(&a),
        Command::Frf(a) => frf::run(&a),
        Command::Fmu(a) => fmu::run(&a),
    }
}
