//! Bit-exact save and restore of dynamic state, for FMU get/set/serialize state.
//!
//! Every stateful component writes its dynamic state as a flat list of f64 (exact round trip) and
//! reads it back in the same order; structure (matrices, parameters) is rebuilt, not saved.

/// A component whose dynamic state can be saved and restored exactly.
pub trait Snapshot {
    /// Appends the dynamic state to `out`.
    fn save(&self, out: &mut Vec<f64>);
    /// Restores the state from the front of `input`, advancing it; `Err` if it is too short or
    /// inconsistent, in which case `self` is unchanged.
    fn load(&mut self, input: &mut &[f64]) -> Result<(), SnapshotError>;
}

/// A snapshot that does not fit the component.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SnapshotError(pub String);

impl std::fmt::Display for SnapshotError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "invalid state snapshot: {}", self.0)
    }
}

impl std::error::Error for SnapshotError {}

/// Takes `n` values from the front of `input`.
pub fn take<'a>(input: &mut &'a [f64], n: usize, what: &str) -> Result<&'a [f64], SnapshotError> {
    if input.len() < n {
        return Err(SnapshotError(format!(
            "{what}: needs {n} values, {} left",
            input.len()
        )));
    }
    let (head, tail) = input.split_at(n);
    *input = tail;
    Ok(head)
}
