//! Ctrl-C (SIGINT): the first one sets a flag that the run loops read at every simulated second,
//! every output row and between sweep runs, so the command stops with a one-line message, a
//! non-zero exit (130, the shell's code for SIGINT) and no file that looks complete; a second
//! Ctrl-C exits at once.

use std::sync::atomic::{AtomicBool, Ordering};

static STOP: AtomicBool = AtomicBool::new(false);

/// Exit code of an interrupted command (128 + SIGINT).
pub const EXIT_CODE: i32 = 130;

/// Installs the handler (the binary's `main`; a library user keeps its own).
pub fn install() {
    // Without a handler (e.g. one installed already) Ctrl-C keeps its default: the process ends.
    let _ = ctrlc::set_handler(|| {
        if STOP.swap(true, Ordering::SeqCst) {
            std::process::exit(EXIT_CODE);
        }
    });
}

/// Whether Ctrl-C was pressed.
pub fn requested() -> bool {
    STOP.load(Ordering::Relaxed)
}

/// `Err` once Ctrl-C was pressed.
pub fn check() -> Result<(), String> {
    if requested() {
        Err("interrupted (Ctrl-C): the run is incomplete, no result is reported".into())
    } else {
        Ok(())
    }
}
