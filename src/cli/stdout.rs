//! Standard output as Unix tools treat it: when the reader goes away (`fullcar frf --json | head
//! -1`), the command stops quietly instead of panicking with "failed printing to stdout".
//!
//! Rust ignores SIGPIPE, so a write to a closed pipe returns `BrokenPipe` and `println!` panics
//! with it. [`install`] adds a panic hook that turns exactly that panic into a clean exit (status
//! 0, nothing on stderr), so every `println!` of every command is covered; [`write_all`] is the
//! explicit form for large outputs.

use std::io::{ErrorKind, Write};

/// Installs the hook; any other panic keeps the default report.
pub fn install() {
    let default = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let p = info.payload();
        let msg = p
            .downcast_ref::<String>()
            .map(String::as_str)
            .or_else(|| p.downcast_ref::<&str>().copied())
            .unwrap_or("");
        if is_broken_pipe(msg) {
            std::process::exit(0);
        }
        default(info);
    }));
}

/// Whether a panic message is std's "failed printing to stdout" for a closed pipe.
fn is_broken_pipe(msg: &str) -> bool {
    msg.starts_with("failed printing to stdout") && msg.contains("Broken pipe")
}

/// Writes `text` to stdout; a closed pipe ends the process quietly, another error is returned.
pub fn write_all(text: &str) -> Result<(), String> {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == ErrorKind::BrokenPipe => std::process::exit(0),
        Err(e) => Err(format!("stdout: {e}")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_the_stdout_broken_pipe_panic_is_quiet() {
        assert!(is_broken_pipe(
            "failed printing to stdout: Broken pipe (os error 32)"
        ));
        assert!(!is_broken_pipe("failed printing to stdout: No space left"));
        assert!(!is_broken_pipe("index out of bounds"));
    }
}
