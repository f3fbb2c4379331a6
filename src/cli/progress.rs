//! A progress bar that appears only when a run lasts longer than a second.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::time::{Duration, Instant};

/// Progress over a known number of ticks, drawn on stderr after one second.
pub struct Progress {
    bar: ProgressBar,
    start: Instant,
    shown: std::cell::Cell<bool>,
}

impl Progress {
    /// A hidden bar of `total` ticks.
    pub fn new(total: u64) -> Self {
        let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::hidden());
        if let Ok(style) = ProgressStyle::with_template("{bar:40} {percent:>3}% eta {eta}") {
            bar.set_style(style);
        }
        Self {
            bar,
            start: Instant::now(),
            shown: std::cell::Cell::new(false),
        }
    }

    /// Records progress; cheap enough to call every step (checks the clock every 4096 ticks).
    pub fn tick(&self, done: u64) {
        if done % 4096 != 0 {
            return;
        }
        if !self.shown.get() && self.start.elapsed() > Duration::from_secs(1) {
            self.bar.set_draw_target(ProgressDrawTarget::stderr());
            self.shown.set(true);
        }
        self.bar.set_position(done);
    }

    /// Removes the bar.
    pub fn finish(&self) {
        self.bar.finish_and_clear();
    }
}
