//! The FMI 2.0 state machines of Co-Simulation (FMI 2.0.4 section 4.2.4) and Model Exchange
//! (section 3.2.3) as one table: which function may be called in which state. The two share
//! Instantiated, InitializationMode, Terminated and Error; a Co-Simulation instance never enters
//! EventMode or ContinuousTimeMode and a Model Exchange instance never enters the step states, so
//! one mask per function serves both.

/// Instance states (the "start and end" state has no instance, so no entry).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum State {
    /// After fmi2Instantiate / fmi2Reset.
    Instantiated = 1,
    /// Between fmi2EnterInitializationMode and fmi2ExitInitializationMode.
    InitializationMode = 2,
    /// At a communication point, ready for fmi2DoStep.
    StepComplete = 4,
    /// An asynchronous fmi2DoStep is running (never entered: steps are synchronous).
    StepInProgress = 8,
    /// fmi2DoStep returned fmi2Discard (never entered: a step either succeeds or fails with fmi2Error).
    StepFailed = 16,
    /// fmi2CancelStep was called (never entered, see StepInProgress).
    StepCanceled = 32,
    /// After fmi2Terminate.
    Terminated = 64,
    /// After fmi2Error from fmi2DoStep, a panic, or a failed restore.
    Error = 128,
    /// Model Exchange: after fmi2ExitInitializationMode or fmi2EnterEventMode.
    EventMode = 256,
    /// Model Exchange: after fmi2EnterContinuousTimeMode, while the host integrates.
    ContinuousTimeMode = 512,
}

impl State {
    /// Stable code used in serialized FMU states.
    pub fn code(self) -> u32 {
        self as u32
    }

    /// The state with code `c` among those an instance can be in (a saved state can hold): this
    /// FMU never enters StepInProgress, StepFailed or StepCanceled (steps are synchronous and
    /// never discarded), so a state blob claiming one is corrupt.
    pub fn reachable_from_code(c: u32) -> Option<Self> {
        Self::from_code(c).filter(|s| {
            !matches!(
                s,
                State::StepInProgress
                    | State::StepFailed
                    | State::StepCanceled
                    | State::EventMode
                    | State::ContinuousTimeMode
            )
        })
    }

    /// Inverse of [`State::code`].
    pub fn from_code(c: u32) -> Option<Self> {
        use State::*;
        [
            Instantiated,
            InitializationMode,
            StepComplete,
            StepInProgress,
            StepFailed,
            StepCanceled,
            Terminated,
            Error,
            EventMode,
            ContinuousTimeMode,
        ]
        .into_iter()
        .find(|s| s.code() == c)
    }
}

/// The FMI functions that take an instance, named as in the standard (`fmi2` + the variant's
/// name is the C function's name, used in every message).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[allow(missing_docs, non_camel_case_types)]
pub enum Func {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetEventIndicators,
    GetContinuousStates,
    GetDerivatives,
    GetNominalsOfContinuousStates,
}

const INST: u32 = State::Instantiated as u32;
const INIT: u32 = State::InitializationMode as u32;
const DONE: u32 = State::StepComplete as u32;
const BUSY: u32 = State::StepInProgress as u32;
const FAIL: u32 = State::StepFailed as u32;
const CANC: u32 = State::StepCanceled as u32;
const TERM: u32 = State::Terminated as u32;
const ERR: u32 = State::Error as u32;
const EVENT: u32 = State::EventMode as u32;
const CONT: u32 = State::ContinuousTimeMode as u32;

/// Bit mask of the states in which `f` may be called (FMI 2.0.4 tables in sections 4.2.4 and
/// 3.2.3).
pub const fn allowed(f: Func) -> u32 {
    match f {
        // Freeing is always possible: an instance the host can no longer free is a leak.
        Func::SetDebugLogging | Func::FreeInstance => {
            INST | INIT | DONE | BUSY | FAIL | CANC | TERM | ERR | EVENT | CONT
        }
        Func::Reset => INST | INIT | DONE | FAIL | CANC | TERM | ERR | EVENT | CONT,
        Func::SetupExperiment | Func::EnterInitializationMode => INST,
        Func::ExitInitializationMode => INIT,
        Func::Terminate => DONE | FAIL | EVENT | CONT,
        Func::GetReal | Func::GetInteger | Func::GetBoolean | Func::GetString => {
            INIT | DONE | FAIL | CANC | TERM | ERR | EVENT | CONT
        }
        Func::GetDirectionalDerivative => INIT | DONE | FAIL | CANC | TERM | ERR | EVENT | CONT,
        Func::SetReal | Func::SetInteger | Func::SetBoolean | Func::SetString => {
            INST | INIT | DONE | EVENT | CONT
        }
        Func::SetRealInputDerivatives => INST | INIT | DONE,
        Func::GetFMUstate
        | Func::SetFMUstate
        | Func::FreeFMUstate
        | Func::SerializedFMUstateSize
        | Func::SerializeFMUstate
        | Func::DeSerializeFMUstate => INST | INIT | DONE | FAIL | CANC | TERM | ERR | EVENT | CONT,
        Func::GetRealOutputDerivatives => DONE | FAIL | CANC | TERM | ERR,
        Func::DoStep => DONE,
        Func::CancelStep => BUSY,
        Func::GetStatus
        | Func::GetRealStatus
        | Func::GetIntegerStatus
        | Func::GetBooleanStatus
        | Func::GetStringStatus => DONE | BUSY | FAIL | TERM,
        Func::EnterEventMode => EVENT | CONT,
        Func::NewDiscreteStates | Func::EnterContinuousTimeMode => EVENT,
        Func::CompletedIntegratorStep | Func::SetContinuousStates => CONT,
        Func::SetTime => EVENT | CONT,
        Func::GetEventIndicators | Func::GetContinuousStates => INIT | EVENT | CONT | TERM | ERR,
        Func::GetDerivatives => EVENT | CONT | TERM | ERR,
        Func::GetNominalsOfContinuousStates => INST | EVENT | CONT | TERM | ERR,
    }
}

/// `Ok` if `f` may be called in state `s`, else the reason.
pub fn check(f: Func, s: State) -> Result<(), String> {
    if allowed(f) & (s as u32) != 0 {
        Ok(())
    } else {
        Err(format!(
            "fmi2{f:?} is not allowed in state {s:?} (FMI 2.0 sections 3.2.3 and 4.2.4)"
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lifecycle_order_is_enforced() {
        assert!(check(Func::DoStep, State::StepComplete).is_ok());
        assert!(check(Func::DoStep, State::Instantiated).is_err());
        assert!(check(Func::DoStep, State::InitializationMode).is_err());
        assert!(check(Func::ExitInitializationMode, State::Instantiated).is_err());
        assert!(check(Func::SetupExperiment, State::InitializationMode).is_err());
        assert!(check(Func::GetReal, State::Instantiated).is_err());
        assert!(check(Func::FreeInstance, State::StepInProgress).is_ok());
        assert!(check(Func::SetFMUstate, State::Error)
            .is_ok_and(|()| format!("fmi2{:?}", Func::SetFMUstate) == "fmi2SetFMUstate"));
        assert!(check(Func::CancelStep, State::StepComplete).is_err());
        assert!(check(Func::Reset, State::Error).is_ok());
        let msg = check(Func::DoStep, State::Terminated).unwrap_err();
        assert!(
            msg.contains("DoStep") && msg.contains("Terminated"),
            "{msg}"
        );
    }

    #[test]
    fn state_codes_round_trip() {
        for c in 0..=1024 {
            if let Some(s) = State::from_code(c) {
                assert_eq!(s.code(), c);
            }
        }
        assert_eq!(State::from_code(4), Some(State::StepComplete));
        assert_eq!(State::from_code(3), None);
    }
}
