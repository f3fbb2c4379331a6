//! `fullcar frf`. To be written.
use super::common::Common;
/// Arguments of `frf`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    /// Shared options.
    pub common: Common,
}
/// Runs `frf`.
pub fn run(_a: &Args) -> Result<(), String> {
    Err("not yet implemented".into())
}
