//! `fullcar`: the command-line front end of the library.

use clap::Parser;

fn main() {
    fullcar::cli::stdout::install();
    let cli = fullcar::cli::Cli::parse();
    if let Err(e) = fullcar::cli::run(cli) {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
}
