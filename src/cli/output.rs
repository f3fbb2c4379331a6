//! The rows `simulate` writes: an exact time grid, a t = 0 row, and CSV headers with units.
//!
//! The output interval must be an integer multiple m of the internal step h (the rows are then the
//! integrator's own states, no interpolation); row k is at t = k m h, printed with the interval's
//! decimals so the column reads 0, 0.01, 0.02 ... without float noise. The last row is the first at
//! or after the duration, so the run covers all of it (exactly, when the duration is a multiple of
//! the interval).

use std::fmt::Write as _;

/// Relative tolerance when checking that a decimal interval is a multiple of a decimal step
/// (0.01 / 0.001 is 10.000000000000002 in binary floating point).
const MULTIPLE_TOL: f64 = 1e-9;

/// The output rows of a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid {
    /// Internal step h (s).
    pub step: f64,
    /// Internal steps per row (m).
    pub every: u64,
    /// Rows after t = 0 (the t = 0 row is extra).
    pub rows: u64,
    decimals: usize,
}

impl Grid {
    /// The grid for `duration` at `interval` (default: every step); the message names both flags.
    pub fn new(duration: f64, step: f64, interval: Option<f64>) -> Result<Self, String> {
        let i = interval.unwrap_or(step);
        if !(i.is_finite() && i > 0.0) {
            return Err(format!(
                "--output-interval {i} is invalid: must be finite and > 0 s"
            ));
        }
        let m = i / step;
        let every = m.round();
        if every < 1.0 || (m - every).abs() > MULTIPLE_TOL * m {
            return Err(format!(
                "--output-interval {i} is not an integer multiple of --step {step}: rows are the \
                 integrator's own steps (use e.g. --output-interval {})",
                step * every.max(1.0)
            ));
        }
        let every = every as u64;
        let n = duration / (every as f64 * step);
        let rows = if (n - n.round()).abs() <= MULTIPLE_TOL * n {
            n.round()
        } else {
            n.ceil()
        } as u64;
        Ok(Self {
            step,
            every,
            rows: rows.max(1),
            decimals: decimals(i),
        })
    }

    /// Internal steps up to row `k`.
    pub fn steps(&self, k: u64) -> u64 {
        k * self.every
    }

    /// Time of row `k` (s).
    pub fn time(&self, k: u64) -> f64 {
        self.steps(k) as f64 * self.step
    }

    /// Time of row `k` as printed: the interval's decimals, no float noise.
    pub fn label(&self, k: u64) -> String {
        format!("{:.*}", self.decimals, self.time(k))
    }

    /// Time of the last row (s): the end of the run.
    pub fn end(&self) -> f64 {
        self.time(self.rows)
    }
}

/// Decimals of the shortest decimal form of `x` (Rust prints f64 without an exponent).
fn decimals(x: f64) -> usize {
    let s = format!("{x}");
    s.split_once('.').map_or(0, |(_, f)| f.len()).min(17)
}

/// A CSV header: `time [s]` then each column as `name [unit]` (`name` alone when dimensionless).
pub fn header(columns: &[(String, &str)]) -> String {
    let mut h = String::from("time [s]");
    for (name, unit) in columns {
        if unit.is_empty() {
            let _ = write!(h, ",{name}");
        } else {
            let _ = write!(h, ",{name} [{unit}]");
        }
    }
    h
}

/// A number in a CSV file: the shortest text that reads back as the same f64 (Rust's `{}`), in
/// exponent form outside 1e-4 <= |x| < 1e15, so rounding noise such as 3.4e-15 is not written as
/// `0.0000000000000034106051316484808`.
pub fn csv_number(x: f64) -> String {
    let a = x.abs();
    if x == 0.0 || !x.is_finite() || (1e-4..1e15).contains(&a) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// A time span for a sentence (`t` in s): seconds under a minute, minutes under an hour, else
/// hours ("action reached after 1.2 min" rather than "after 0.02 h").
pub fn duration_words(t: f64) -> String {
    if t < 60.0 {
        format!("{t:.0} s")
    } else if t < 3600.0 {
        format!("{:.1} min", t / 60.0)
    } else {
        format!("{:.2} h", t / 3600.0)
    }
}

/// `n` with its noun in the right number: "1 period", "4 periods".
pub fn count(n: usize, one: &str, many: &str) -> String {
    format!("{n} {}", if n == 1 { one } else { many })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_numbers_read_back_exactly_and_noise_is_in_exponent_form() {
        assert_eq!(csv_number(3.4106051316484808e-15), "3.4106051316484808e-15");
        assert_eq!(csv_number(0.0), "0");
        assert_eq!(csv_number(-1.25), "-1.25");
        assert_eq!(csv_number(98935.0), "98935");
        assert_eq!(csv_number(2.5e-5), "2.5e-5");
        for x in [1.0 / 3.0, -7.1e-9, 6.17e-4, 1.0e20, 0.1 + 0.2] {
            assert_eq!(csv_number(x).parse::<f64>().unwrap(), x);
        }
    }

    #[test]
    fn durations_are_in_words_of_their_size() {
        assert_eq!(duration_words(42.0), "42 s");
        assert_eq!(duration_words(72.0), "1.2 min");
        assert_eq!(duration_words(7200.0), "2.00 h");
    }

    #[test]
    fn rows_are_exact_multiples_printed_without_noise() {
        let g = Grid::new(5.0, 0.001, Some(0.01)).unwrap();
        assert_eq!((g.every, g.rows), (10, 500));
        assert_eq!(g.label(0), "0.00");
        assert_eq!(g.label(3), "0.03");
        assert_eq!(g.label(500), "5.00");
        assert_eq!(g.end(), 5.0);
        let g = Grid::new(20.0, 0.08825, None).unwrap();
        assert_eq!(g.label(1), "0.08825");
        assert!(g.end() >= 20.0 && g.end() < 20.0 + 0.08825);
    }

    #[test]
    fn an_interval_that_is_not_a_multiple_of_the_step_is_refused() {
        let e = Grid::new(5.0, 0.001, Some(0.0015)).unwrap_err();
        assert!(
            e.contains("--output-interval 0.0015") && e.contains("--step 0.001"),
            "{e}"
        );
        assert!(Grid::new(5.0, 0.001, Some(0.0005)).is_err());
        assert!(Grid::new(5.0, 0.001, Some(0.0)).is_err());
    }
}
