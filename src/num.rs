//! One way to print a number in a message: plain decimals for ordinary magnitudes, scientific
//! notation for very large or very small ones (Rust's `{}` writes 1e300 as 301 digits).

use std::fmt;

/// Displays `self.0` as `{}` when 1e-4 <= |x| < 1e6 (or x = 0, or not finite), else as `{:e}`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Num(pub f64);

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        let a = x.abs();
        if !x.is_finite() || x == 0.0 || (1e-4..1e6).contains(&a) {
            write!(f, "{x}")
        } else {
            write!(f, "{x:e}")
        }
    }
}

/// Displays a simulated time (s) for a message: rounded to 1 ns (times summed step by step carry
/// noise such as 0.009000000000000001), then as [`Num`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Time(pub f64);

impl fmt::Display for Time {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let t = self.0;
        let r = (t * 1e9).round() / 1e9;
        // Beyond 2^53 ns (104 days) the rounding is below f64's resolution anyway.
        let shown = if r.is_finite() && t.abs() < 9.0e6 {
            r
        } else {
            t
        };
        Num(shown).fmt(f)
    }
}

#[cfg(test)]
mod tests {
    use super::{Num, Time};

    #[test]
    fn times_are_rounded_to_a_nanosecond() {
        assert_eq!(Time(0.009000000000000001).to_string(), "0.009");
        assert_eq!(Time(32.455000000000005).to_string(), "32.455");
        assert_eq!(Time(0.0).to_string(), "0");
        assert_eq!(Time(86400.0).to_string(), "86400");
        assert_eq!(Time(f64::NAN).to_string(), "NaN");
    }

    #[test]
    fn large_and_small_values_are_scientific() {
        assert_eq!(Num(1e300).to_string(), "1e300");
        assert_eq!(Num(-1e-300).to_string(), "-1e-300");
        assert_eq!(Num(1e-6).to_string(), "1e-6");
        assert_eq!(Num(2.5e6).to_string(), "2.5e6");
        assert_eq!(Num(0.001).to_string(), "0.001");
        assert_eq!(Num(98935.0).to_string(), "98935");
        assert_eq!(Num(-1.0).to_string(), "-1");
        assert_eq!(Num(0.0).to_string(), "0");
        assert_eq!(Num(f64::NAN).to_string(), "NaN");
        assert_eq!(Num(f64::NEG_INFINITY).to_string(), "-inf");
    }
}
