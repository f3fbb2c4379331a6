//! The instance's life under FMI 3.0: the version, debug logging, creating an instance (Model
//! Exchange, Co-Simulation; Scheduled Execution is refused), freeing it, initialization (which
//! carries the experiment in FMI 3.0), termination and reset (FMI 3.0.1 sections 2.3.1-2.3.4).

use super::guard;
use crate::fmi::boundary::{self, slice, string, Handle, HANDLE_MAGIC_FMI3};
use crate::fmi::fmi3::types::*;
use crate::fmi::instantiate::{self as shared, Interface, Request};
use crate::fmi::logger::Logger;
use crate::fmi::registry;
use crate::fmi::state::Func;
use std::ffi::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;

/// `"3.0"`.
#[no_mangle]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

/// Switches debug log categories (`nCategories` = 0: all of them).
///
/// # Safety
/// `categories` holds `n_categories` C strings.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    instance: fmi3Instance,
    logging_on: fmi3Boolean,
    n_categories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    guard(instance, Func::FMI3_SET_DEBUG_LOGGING, |h| {
        // SAFETY: n C strings by the FMI contract.
        let cats = unsafe { slice(categories, n_categories, "categories") }?;
        let names = cats
            .iter()
            // SAFETY: each element is a C string.
            .map(|&p| unsafe { string(p, "category") })
            .collect::<Result<Vec<_>, _>>()?;
        h.inner.set_debug_logging(logging_on, &names)
    })
}

/// What fmi3InstantiateModelExchange and fmi3InstantiateCoSimulation share: the name, the model
/// by instantiationToken, the resource path, the logger; NULL with the reason logged on error.
///
/// # Safety
/// Strings NULL or NUL-terminated; `log_message` NULL or valid for the instance's life.
// The C functions' arguments, passed on.
#[allow(clippy::too_many_arguments)]
unsafe fn instantiate(
    func: &str,
    kind: Interface,
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    resource_path: fmi3String,
    logging_on: fmi3Boolean,
    env: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    let r = catch_unwind(AssertUnwindSafe(|| {
        let req = Request {
            func,
            // SAFETY: NUL-terminated strings by the FMI contract (NULL is rejected).
            name: unsafe { string(instance_name, "instanceName") },
            interface: Ok(kind),
            logging_on,
        };
        let model = || {
            // SAFETY: as above.
            let token = unsafe { string(instantiation_token, "instantiationToken") }?;
            registry::model_by_token(&token).ok_or_else(|| match registry::model_by_guid(&token) {
                Some(i) => format!(
                    "instantiationToken {token} is the FMI 2.0 GUID of {}: this \
                     modelDescription.xml is the FMI 2.0 one (use the FMI 3.0 archive, \
                     instantiationToken {})",
                    i.model_name,
                    i.instantiation_token()
                ),
                None => format!(
                    "instantiationToken {token} matches no model in this binary (expected \
                     one of {}): the modelDescription.xml does not belong to it",
                    registry::tokens().join(", ")
                ),
            })
        };
        let logger =
            |name: &str, categories, on| Logger::new_fmi3(log_message, env, name, categories, on);
        // FMI 3.0.1 section 2.3.1: resourcePath is a native path of the resources directory
        // (no URI); no model needs resources, so it is kept as given and never parsed.
        let resources = |_: &Logger| {
            // SAFETY: as above; NULL is allowed (no resources).
            unsafe { string(resource_path, "resourcePath") }
                .ok()
                .filter(|p| !p.is_empty())
                .map(PathBuf::from)
        };
        let inner = shared::instantiate(req, model, logger, resources)?;
        Some(Handle::into_raw(
            HANDLE_MAGIC_FMI3,
            inner,
            kind == Interface::ModelExchange,
        ))
    }));
    match r {
        Ok(Some(h)) => h,
        _ => std::ptr::null_mut(),
    }
}

/// Creates a Model Exchange instance of the model whose instantiationToken is given (FullCar);
/// NULL with the reason logged on error.
///
/// # Safety
/// Strings NULL or NUL-terminated; `log_message` NULL or valid for the instance's life.
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    // SAFETY: the caller's contract is instantiate's.
    unsafe {
        instantiate(
            "fmi3InstantiateModelExchange",
            Interface::ModelExchange,
            instance_name,
            instantiation_token,
            resource_path,
            logging_on,
            instance_environment,
            log_message,
        )
    }
}

/// Creates a Co-Simulation instance of the model whose instantiationToken is given; NULL with
/// the reason logged on error. `eventModeUsed` and `earlyReturnAllowed` are accepted and unused:
/// the FMU has no Event Mode in Co-Simulation (hasEventMode = false) and never returns early
/// (mightReturnEarlyFromDoStep = false); `intermediateUpdate` is never called
/// (providesIntermediateUpdate = false), so the required intermediate variables are unused too.
///
/// # Safety
/// Strings NULL or NUL-terminated; `log_message` NULL or valid for the instance's life.
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    _event_mode_used: fmi3Boolean,
    _early_return_allowed: fmi3Boolean,
    _required_intermediate_variables: *const fmi3ValueReference,
    _n_required_intermediate_variables: usize,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    _intermediate_update: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    // SAFETY: the caller's contract is instantiate's.
    unsafe {
        instantiate(
            "fmi3InstantiateCoSimulation",
            Interface::CoSimulation,
            instance_name,
            instantiation_token,
            resource_path,
            logging_on,
            instance_environment,
            log_message,
        )
    }
}

/// Scheduled Execution is not provided (no `<ScheduledExecution>`): NULL, with the reason logged.
///
/// # Safety
/// `instance_name` NULL or NUL-terminated; `log_message` NULL or a valid callback.
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    instance_name: fmi3String,
    _instantiation_token: fmi3String,
    _resource_path: fmi3String,
    _visible: fmi3Boolean,
    _logging_on: fmi3Boolean,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    _clock_update: fmi3ClockUpdateCallback,
    _lock_preemption: fmi3LockPreemptionCallback,
    _unlock_preemption: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    let _ = catch_unwind(|| {
        // SAFETY: NULL or NUL-terminated by the FMI contract.
        let name = unsafe { string(instance_name, "instanceName") }.unwrap_or_default();
        Logger::new_fmi3(log_message, instance_environment, &name, &[], false).status(
            FMI3_ERROR,
            "fmi3InstantiateScheduledExecution: Scheduled Execution is not provided (no \
             <ScheduledExecution> in the modelDescription.xml): instantiate for Co-Simulation \
             or Model Exchange",
        );
    });
    std::ptr::null_mut()
}

/// Frees the instance (NULL or a foreign pointer is ignored).
///
/// # Safety
/// `instance` from an fmi3Instantiate function, not yet freed.
#[no_mangle]
pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
    // SAFETY: the FMI contract on `instance`, which free_instance checks.
    unsafe { boundary::free_instance(instance, HANDLE_MAGIC_FMI3, Func::FMI3_FREE_INSTANCE) }
}

/// Enters Initialization Mode with the experiment (FMI 3.0 moves fmi2SetupExperiment's
/// arguments here, with the same checks); the tolerance is unused (fixed-step integrators in
/// Co-Simulation, the host's integrator in Model Exchange).
///
/// # Safety
/// `instance` a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    instance: fmi3Instance,
    _tolerance_defined: fmi3Boolean,
    _tolerance: fmi3Float64,
    start_time: fmi3Float64,
    stop_time_defined: fmi3Boolean,
    stop_time: fmi3Float64,
) -> fmi3Status {
    guard(instance, Func::FMI3_ENTER_INITIALIZATION_MODE, |h| {
        h.inner
            .setup_experiment(start_time, stop_time_defined.then_some(stop_time))?;
        h.inner.enter_initialization_mode()
    })
}

/// Builds the model from the parameters (bad values are reported here at the latest); a
/// Co-Simulation instance enters Step Mode, a Model Exchange instance Event Mode.
///
/// # Safety
/// `instance` a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: fmi3Instance) -> fmi3Status {
    guard(instance, Func::FMI3_EXIT_INITIALIZATION_MODE, |h| {
        h.inner.exit_initialization_mode()
    })
}

/// Model Exchange: enters Event Mode. A Co-Simulation instance has no Event Mode
/// (hasEventMode = false).
///
/// # Safety
/// `instance` a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterEventMode(instance: fmi3Instance) -> fmi3Status {
    guard(instance, Func::FMI3_ENTER_EVENT_MODE, |h| {
        if !h.model_exchange {
            return Err(
                "this Co-Simulation instance has no Event Mode (hasEventMode = false; FMI 3.0.1 \
                 section 4.2): it steps with fmi3DoStep only"
                    .into(),
            );
        }
        h.inner.enter_event_mode()
    })
}

/// Ends the simulation (values stay readable).
///
/// # Safety
/// `instance` a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
    guard(instance, Func::FMI3_TERMINATE, |h| h.inner.terminate())
}

/// Back to the state after instantiation, with the start values.
///
/// # Safety
/// `instance` a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
    guard(instance, Func::FMI3_RESET, |h| h.inner.reset())
}
