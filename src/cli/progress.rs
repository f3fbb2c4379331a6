//! A progress bar on stderr for runs that last longer than a second: only when stderr is a
//! terminal (a log file or a pipe gets nothing) and not with `--quiet`.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::time::{Duration, Instant};

/// Progress over a known number of ticks, drawn on stderr after one second.
pub struct Progress {
    bar: ProgressBar,
    start: Instant,
    shown: std::cell::Cell<bool>,
    enabled: bool,
}

impl Progress {
    /// A hidden bar of `total` ticks; it appears after a second if stderr is a terminal.
    pub fn new(total: u64) -> Self {
        let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::hidden());
        if let Ok(style) =
            ProgressStyle::with_template("{msg}{bar:40} {percent:>3}% elapsed {elapsed} eta {eta}")
        {
            bar.set_style(style);
        }
        Self {
            bar,
            start: Instant::now(),
            shown: std::cell::Cell::new(false),
            enabled: std::io::stderr().is_terminal(),
        }
    }

    /// The same bar, never drawn when `quiet` (`--quiet`).
    pub fn quiet(mut self, quiet: bool) -> Self {
        self.enabled &= !quiet;
        self
    }

    /// A label before the bar (e.g. which run of several).
    pub fn message(&self, msg: impl Into<String>) {
        self.bar.set_message(msg.into());
    }

    /// Records progress; cheap enough to call every step (checks the clock every 4096 ticks).
    pub fn tick(&self, done: u64) {
        if done.is_multiple_of(4096) {
            self.set(done);
        }
    }

    /// Records progress now.
    pub fn set(&self, done: u64) {
        if !self.enabled {
            return;
        }
        if !self.shown.get() && self.start.elapsed() > Duration::from_secs(1) {
            self.bar.set_draw_target(ProgressDrawTarget::stderr());
            self.shown.set(true);
        }
        self.bar.set_position(done);
    }

    /// One tick more, now.
    pub fn inc_set(&self) {
        self.set(self.bar.position() + 1);
    }

    /// Removes the bar.
    pub fn finish(&self) {
        self.bar.finish_and_clear();
    }
}

/// Advances `sim` by `duration` seconds in one-second slices, one bar tick per simulated second
/// (the slices end on the simulator's own grid, so the result is that of one `advance`). At the
/// end of every slice the state and the meter are checked finite ([`crate::finite::simulator`])
/// and Ctrl-C is read ([`super::interrupt`]): a diverged or interrupted run is an error.
pub fn advance(
    sim: &mut crate::sim::Simulator,
    duration: f64,
    profile: Option<&crate::sim::SpeedProfile>,
    bar: &Progress,
) -> Result<(), String> {
    let t0 = sim.time();
    let whole = duration.floor() as u64;
    let slice = |sim: &mut crate::sim::Simulator, t: f64| -> Result<(), String> {
        sim.advance_driven(t, profile).map_err(|e| e.to_string())?;
        crate::finite::simulator(sim).map_err(|e| e.to_string())?;
        super::interrupt::check()
    };
    for s in 1..=whole {
        slice(sim, t0 + s as f64)?;
        bar.inc_set();
    }
    slice(sim, t0 + duration)?;
    if duration > whole as f64 {
        bar.inc_set();
    }
    Ok(())
}
