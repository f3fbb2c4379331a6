//! `fullcar`: the command-line front end of the library.

use clap::Parser;

fn main() {
    fullcar::cli::stdout::install();
    fullcar::cli::interrupt::install();
    let cli = fullcar::cli::Cli::parse();
    if let Err(e) = fullcar::cli::run(cli) {
        eprintln!("error: {e}");
        let interrupted = fullcar::cli::interrupt::requested();
        std::process::exit(if interrupted {
            fullcar::cli::interrupt::EXIT_CODE
        } else {
            1
        });
    }
}
