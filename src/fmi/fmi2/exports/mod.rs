//! The FMI 2.0 Co-Simulation C functions, split by domain as the standard groups them: the
//! instance's life ([`lifecycle`]), variable values ([`values`]), FMU states ([`state`]),
//! derivatives ([`derivatives`]), stepping ([`cosim`]) and status queries ([`status`]).
//!
//! What they share with the FMI 3.0 exports lives in [`crate::fmi::boundary`]: the guard, which
//! checks the instance pointer, the function's descriptor ([`Func`]: allowed states and needed
//! capability), runs the body inside a panic boundary and logs what the call raised through the
//! host's logger; the pointer and string helpers; and the FMU-state box. The instance handle is a
//! `Box<Handle>` owned by the host between fmi2Instantiate and fmi2FreeInstance.

// In the order of the standard's header (the generated C header follows it).
pub mod lifecycle;

pub mod values;

pub mod state;

pub mod derivatives;

pub mod model_exchange;

pub mod cosim;

pub mod status;

pub use cosim::*;
pub use derivatives::*;
pub use lifecycle::*;
pub use state::*;
pub use status::*;
pub use values::*;

use super::types::*;
use crate::fmi::boundary::{self, HANDLE_MAGIC_FMI2};
use crate::fmi::state::Func;

pub(crate) use crate::fmi::boundary::{slice, slice_mut, string, Handle, Res};

/// The shared [`boundary::guard`] for FMI 2.0 instances (those fmi2Instantiate made), returning
/// the status as fmi2Status (the same numbers).
fn guard(c: fmi2Component, func: Func, body: impl FnOnce(&mut Handle) -> Res) -> fmi2Status {
    boundary::guard(c, HANDLE_MAGIC_FMI2, func, body).code()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::fullcar::FullCar;
    use crate::fmi::instance::{Component, Instance};
    use crate::fmi::logger::Logger;
    use crate::fmi::state::State;

    /// A panic inside an export becomes fmi2Error and moves the instance to the Error state.
    #[test]
    fn panics_never_cross_the_boundary() {
        let log = Logger::new(None, std::ptr::null_mut(), "p", &[], false);
        let inner: Box<dyn Component> = Box::new(Instance::co_simulation::<FullCar>(log, None));
        let c: fmi2Component = Handle::into_raw(HANDLE_MAGIC_FMI2, inner, false);
        let h = c.cast::<Handle>();
        let s = guard(c, Func::SETUP_EXPERIMENT, |_| panic!("boom"));
        assert_eq!(s, FMI2_ERROR);
        // SAFETY: h is the live handle made above.
        assert_eq!(unsafe { (*h).inner.state() }, State::Error);
        // Only what the Error state allows works now.
        assert_eq!(guard(c, Func::SETUP_EXPERIMENT, |_| Ok(())), FMI2_ERROR);
        // SAFETY: c is live; fmi2Reset is allowed in Error and frees nothing.
        assert_eq!(unsafe { fmi2Reset(c) }, FMI2_OK);
        // SAFETY: h is live.
        assert_eq!(unsafe { (*h).inner.state() }, State::Instantiated);
        // SAFETY: c is live and freed once.
        unsafe { fmi2FreeInstance(c) };
    }

    #[test]
    fn null_and_foreign_pointers_are_refused() {
        assert_eq!(
            guard(std::ptr::null_mut(), Func::DO_STEP, |_| Ok(())),
            FMI2_ERROR
        );
        let mut not_a_handle = [0u64; 8];
        let c: fmi2Component = not_a_handle.as_mut_ptr().cast();
        assert_eq!(guard(c, Func::DO_STEP, |_| Ok(())), FMI2_ERROR);
        // SAFETY: NULL is rejected before any dereference.
        assert!(unsafe {
            fmi2Instantiate(
                std::ptr::null(),
                1,
                std::ptr::null(),
                std::ptr::null(),
                std::ptr::null(),
                0,
                0,
            )
        }
        .is_null());
    }
}
