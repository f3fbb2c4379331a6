//! TEMPORARY stand-in (fmi branch only): the real module comes from main.

/// Which integrator.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SolverKind {
    /// Newmark.
    Newmark {
        /// beta
        beta: f64,
        /// gamma
        gamma: f64,
    },
    /// Central differences.
    CentralDifference,
    /// State space.
    StateSpace,
}

/// Stand-in error.
#[derive(Debug, Clone)]
pub struct SolverError(pub String);

impl std::fmt::Display for SolverError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl SolverKind {
    /// Code.
    pub fn code(self) -> i64 {
        match self {
            Self::Newmark { .. } => 1,
            Self::CentralDifference => 2,
            Self::StateSpace => 3,
        }
    }
    /// From code.
    pub fn from_code(code: i64, beta: f64, gamma: f64) -> Result<Self, SolverError> {
        match code {
            1 if beta > 0.0 && gamma >= 0.5 => Ok(Self::Newmark { beta, gamma }),
            1 => Err(SolverError(format!(
                "newmark.beta = {beta} / newmark.gamma = {gamma} invalid"
            ))),
            2 => Ok(Self::CentralDifference),
            3 => Ok(Self::StateSpace),
            _ => Err(SolverError(format!(
                "solver = {code} is not a solver; allowed: 1, 2, 3"
            ))),
        }
    }
}
