//! The instance's life: creating and freeing it, debug logging, the experiment and the
//! initialization, termination and reset (FMI 2.0 sections 2.1.5 and 4.2.4).

use super::{guard, slice, string};
use crate::fmi::boundary::{self, Handle, HANDLE_MAGIC_FMI2};
use crate::fmi::fmi2::types::*;
use crate::fmi::instantiate::{instantiate, Interface, Request};
use crate::fmi::logger::Logger;
use crate::fmi::registry;
use crate::fmi::resources::resource_dir;
use crate::fmi::state::Func;
use std::ffi::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// `"default"`.
#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// `"2.0"`.
#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// Creates an instance of the model whose GUID is `guid`; NULL (with a logged reason) on error.
///
/// # Safety
/// Strings NULL or NUL-terminated; `functions` NULL or valid for the instance's life.
#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    if functions.is_null() || !functions.is_aligned() {
        return std::ptr::null_mut();
    }
    // SAFETY: non-null and aligned; the host keeps the callbacks valid (FMI 2.0 section 2.1.5).
    let cb = unsafe { *functions };
    let r = catch_unwind(AssertUnwindSafe(|| {
        let interface = match fmu_type {
            FMI2_COSIMULATION => Ok(Interface::CoSimulation),
            FMI2_MODEL_EXCHANGE => Ok(Interface::ModelExchange),
            t => Err(format!(
                "fmuType = {t} is invalid: must be 0 (fmi2ModelExchange) or 1 (fmi2CoSimulation)"
            )),
        };
        let req = Request {
            func: "fmi2Instantiate",
            // SAFETY: NUL-terminated strings by the FMI contract (NULL is rejected).
            name: unsafe { string(instance_name, "instanceName") },
            interface,
            logging_on: logging_on != 0,
        };
        let model = || {
            // SAFETY: as above.
            let guid = unsafe { string(guid, "fmuGUID") }?;
            registry::model_by_guid(&guid).ok_or_else(|| {
                format!(
                    "fmuGUID {guid} matches no model in this binary (expected one of {}): the \
                     modelDescription.xml does not belong to it",
                    registry::guids().join(", ")
                )
            })
        };
        let logger = |name: &str, categories, on| {
            Logger::new(cb.logger, cb.component_environment, name, categories, on)
        };
        let resources = |log: &Logger| {
            // SAFETY: as above; a NULL location is allowed (the model needs no resources).
            let uri = unsafe { string(resource_location, "fmuResourceLocation") }.ok();
            let dir = uri.as_deref().and_then(resource_dir);
            if let (Some(uri), None) = (&uri, &dir) {
                log.status(
                    FMI2_WARNING,
                    &format!("fmuResourceLocation '{uri}' is not a file: URI; ignored"),
                );
            }
            dir
        };
        let inner = instantiate(req, model, logger, resources)?;
        Some(Handle::into_raw(
            HANDLE_MAGIC_FMI2,
            inner,
            fmu_type == FMI2_MODEL_EXCHANGE,
        ))
    }));
    match r {
        Ok(Some(h)) => h,
        _ => std::ptr::null_mut(),
    }
}

/// Frees the instance.
///
/// # Safety
/// `c` from fmi2Instantiate, not yet freed.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    // SAFETY: the FMI contract on `c`, which free_instance checks.
    unsafe { boundary::free_instance(c, HANDLE_MAGIC_FMI2, Func::FREE_INSTANCE) }
}

/// Switches debug log categories.
///
/// # Safety
/// `categories` holds `n` C strings.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    guard(c, Func::SET_DEBUG_LOGGING, |h| {
        // SAFETY: n C strings by the FMI contract.
        let cats = unsafe { slice(categories, n, "categories") }?;
        let names = cats
            .iter()
            // SAFETY: each element is a C string.
            .map(|&p| unsafe { string(p, "category") })
            .collect::<Result<Vec<_>, _>>()?;
        h.inner.set_debug_logging(logging_on != 0, &names)
    })
}

/// Sets start (and optional stop) time; the tolerance is unused (fixed-step integrators).
///
/// # Safety
/// `c` a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    _tolerance_defined: fmi2Boolean,
    _tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    guard(c, Func::SETUP_EXPERIMENT, |h| {
        h.inner
            .setup_experiment(start_time, (stop_time_defined != 0).then_some(stop_time))
    })
}

/// Enters initialization mode.
///
/// # Safety
/// `c` a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    guard(c, Func::ENTER_INITIALIZATION_MODE, |h| {
        h.inner.enter_initialization_mode()
    })
}

/// Builds the model from the parameters (bad values are reported here at the latest).
///
/// # Safety
/// `c` a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    guard(c, Func::EXIT_INITIALIZATION_MODE, |h| {
        h.inner.exit_initialization_mode()
    })
}

/// Ends the simulation (values stay readable).
///
/// # Safety
/// `c` a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    guard(c, Func::TERMINATE, |h| h.inner.terminate())
}

/// Back to the state after fmi2Instantiate, with the start values.
///
/// # Safety
/// `c` a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    guard(c, Func::RESET, |h| h.inner.reset())
}
