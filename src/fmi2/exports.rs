//! The FMI 2.0 Co-Simulation C functions. Each one checks its pointers, checks the state table,
//! runs inside a panic boundary and reports failures through the host's logger with fmi2Error.
//! The instance handle is a `Box<Handle>` owned by the host between fmi2Instantiate and
//! fmi2FreeInstance; FMU states are `Box<StateBox>` owned by the host until fmi2FreeFMUstate.

use super::instance::Component;
use super::logger::Logger;
use super::model::Value;
use super::registry;
use super::resources::resource_dir;
use super::schema::VarType;
use super::state::{self, Func};
use super::types::*;
use std::any::Any;
use std::ffi::{c_char, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

const HANDLE_MAGIC: u64 = 0x4655_4c4c_4341_5231; // "FULLCAR1"
const STATE_MAGIC: u64 = 0x4655_4c4c_5354_4131;

/// `repr(C)` so `magic` sits at offset 0 and can be checked before a reference is formed.
#[repr(C)]
pub(super) struct Handle {
    magic: u64,
    pub(super) inner: Box<dyn Component>,
    /// Strings returned by fmi2GetString, valid until the next call (FMI 2.0 section 2.1.7).
    strings: Vec<CString>,
}

#[repr(C)]
struct StateBox {
    magic: u64,
    saved: Box<dyn Any + Send>,
}

type Res = Result<(), String>;

/// A slice from a C array; `n == 0` accepts NULL.
///
/// # Safety
/// `p` must point to `n` valid `T` or be NULL.
pub(super) unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() || !p.is_aligned() {
        return Err(format!("{what} is NULL or misaligned (n = {n})"));
    }
    // SAFETY: non-null and aligned; the caller guarantees n elements.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// A mutable slice from a C array; `n == 0` accepts NULL.
///
/// # Safety
/// `p` must point to `n` writable `T` or be NULL.
pub(super) unsafe fn slice_mut<'a, T>(
    p: *mut T,
    n: usize,
    what: &str,
) -> Result<&'a mut [T], String> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() || !p.is_aligned() {
        return Err(format!("{what} is NULL or misaligned (n = {n})"));
    }
    // SAFETY: non-null and aligned; the caller guarantees n writable elements.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// A Rust string from a C string.
///
/// # Safety
/// `p` must be NULL or a NUL-terminated string.
unsafe fn string(p: *const c_char, what: &str) -> Result<String, String> {
    if p.is_null() {
        return Err(format!("{what} is NULL"));
    }
    // SAFETY: non-null and NUL-terminated by the caller's contract.
    let s = unsafe { CStr::from_ptr(p) };
    s.to_str()
        .map(str::to_owned)
        .map_err(|_| format!("{what} is not UTF-8"))
}

fn panic_text(p: &(dyn Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// Runs `body` on the instance behind `c` if `func` is allowed in its state; never unwinds.
pub(super) fn guard(
    c: fmi2Component,
    func: Func,
    body: impl FnOnce(&mut Handle) -> Res,
) -> fmi2Status {
    if c.is_null() || (c as usize) % std::mem::align_of::<Handle>() != 0 {
        return FMI2_ERROR;
    }
    let p = c.cast::<Handle>();
    // SAFETY: non-null and aligned; by the FMI contract a pointer fmi2Instantiate returned and
    // fmi2FreeInstance has not freed. The magic word (offset 0, repr(C)) is read through the raw
    // pointer first, so a foreign pointer is refused before a reference to it exists.
    if unsafe { std::ptr::addr_of!((*p).magic).read() } != HANDLE_MAGIC {
        return FMI2_ERROR;
    }
    // SAFETY: as above, and the magic matched.
    let h = unsafe { &mut *p };
    let result = catch_unwind(AssertUnwindSafe(|| {
        state::check(func, h.inner.state())?;
        h.inner
            .logger()
            .debug("logCalls", || format!("fmi2{func:?}"));
        body(h)
    }));
    match result {
        Ok(Ok(())) => FMI2_OK,
        Ok(Err(msg)) => {
            h.inner
                .logger()
                .status(FMI2_ERROR, &format!("fmi2{func:?}: {msg}"));
            FMI2_ERROR
        }
        Err(p) => {
            h.inner.fail();
            let msg = format!(
                "fmi2{func:?}: internal error (panic: {}); instance is now in the Error state",
                panic_text(&*p)
            );
            h.inner.logger().status(FMI2_ERROR, &msg);
            FMI2_ERROR
        }
    }
}

/// [`guard`] for functions that may succeed with a warning (`Ok(Some(reason))`): the reason is
/// logged and fmi2Warning returned (FMI 2.0 section 2.1.3: the computation can go on).
pub(super) fn guard_warn(
    c: fmi2Component,
    func: Func,
    body: impl FnOnce(&mut Handle) -> Result<Option<String>, String>,
) -> fmi2Status {
    let mut warned = false;
    let status = guard(c, func, |h| {
        if let Some(w) = body(h)? {
            h.inner
                .logger()
                .status(FMI2_WARNING, &format!("fmi2{func:?}: {w}"));
            warned = true;
        }
        Ok(())
    });
    if status == FMI2_OK && warned {
        FMI2_WARNING
    } else {
        status
    }
}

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
        // SAFETY: NUL-terminated strings by the FMI contract (NULL is rejected).
        let named = unsafe { string(instance_name, "instanceName") };
        let name = named.clone().unwrap_or_default();
        let early = Logger::new(cb.logger, cb.component_environment, &name, &[], false);
        let fail = |m: String| {
            early.status(FMI2_ERROR, &format!("fmi2Instantiate: {m}"));
            None
        };
        match named {
            Err(e) => return fail(e),
            Ok(n) if n.is_empty() => return fail("instanceName is empty".into()),
            Ok(_) => {}
        }
        if fmu_type != FMI2_COSIMULATION && fmu_type != FMI2_MODEL_EXCHANGE {
            return fail(format!(
                "fmuType = {fmu_type} is invalid: must be 0 (fmi2ModelExchange) or 1 \
                 (fmi2CoSimulation)"
            ));
        }
        // SAFETY: as above.
        let guid = match unsafe { string(guid, "fmuGUID") } {
            Ok(g) => g,
            Err(e) => return fail(e),
        };
        let Some(info) = registry::model_by_guid(&guid) else {
            return fail(format!(
                "fmuGUID {guid} matches no model in this binary (expected one of {}): the modelDescription.xml does not belong to it",
                registry::guids().join(", ")
            ));
        };
        // SAFETY: as above; a NULL location is allowed (the model needs no resources).
        let resources = unsafe { string(resource_location, "fmuResourceLocation") }.ok();
        let dir = resources.as_deref().and_then(resource_dir);
        let log = Logger::new(
            cb.logger,
            cb.component_environment,
            &name,
            info.log_categories,
            logging_on != 0,
        );
        if let (Some(uri), None) = (&resources, &dir) {
            log.status(
                FMI2_WARNING,
                &format!("fmuResourceLocation '{uri}' is not a file: URI; ignored"),
            );
        }
        let inner = if fmu_type == FMI2_MODEL_EXCHANGE {
            match registry::instantiate_model_exchange(info, log.clone(), dir) {
                Some(i) => i,
                None => {
                    log.status(
                        FMI2_ERROR,
                        &format!(
                            "fmi2Instantiate: {} provides Co-Simulation only (no <ModelExchange> \
                             in its modelDescription.xml)",
                            info.model_name
                        ),
                    );
                    return None;
                }
            }
        } else {
            registry::instantiate(info, log, dir)?
        };
        Some(Box::new(Handle {
            magic: HANDLE_MAGIC,
            inner,
            strings: Vec::new(),
        }))
    }));
    match r {
        Ok(Some(h)) => Box::into_raw(h).cast(),
        _ => std::ptr::null_mut(),
    }
}

/// Frees the instance.
///
/// # Safety
/// `c` from fmi2Instantiate, not yet freed.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    let ok = guard(c, Func::FreeInstance, |_| Ok(()));
    if ok == FMI2_OK {
        // SAFETY: guard checked it is a live handle from Box::into_raw; the host gives up ownership.
        let mut h = unsafe { Box::from_raw(c.cast::<Handle>()) };
        h.magic = 0;
        drop(h);
    }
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
    guard(c, Func::SetDebugLogging, |h| {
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
    guard(c, Func::SetupExperiment, |h| {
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
    guard(c, Func::EnterInitializationMode, |h| {
        h.inner.enter_initialization_mode()
    })
}

/// Builds the model from the parameters (bad values are reported here at the latest).
///
/// # Safety
/// `c` a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    guard_warn(c, Func::ExitInitializationMode, |h| {
        let w = h.inner.exit_initialization_mode()?;
        Ok(match (w, h.inner.take_warning()) {
            (Some(a), Some(b)) => Some(format!("{a}; {b}")),
            (a, b) => a.or(b),
        })
    })
}

/// Ends the simulation (values stay readable).
///
/// # Safety
/// `c` a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    guard(c, Func::Terminate, |h| h.inner.terminate())
}

/// Back to the state after fmi2Instantiate, with the start values.
///
/// # Safety
/// `c` a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    guard(c, Func::Reset, |h| h.inner.reset())
}

/// Reads Reals.
///
/// # Safety
/// `vr` and `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    guard_warn(c, Func::GetReal, |h| {
        // SAFETY: nvr elements each, by the FMI contract.
        let (vrs, out) = unsafe { (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?) };
        h.inner.get_reals(vrs, out)?;
        Ok(h.inner.take_read_warning())
    })
}

fn get_values<T>(
    c: fmi2Component,
    ty: VarType,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    conv: impl Fn(Value) -> T,
) -> fmi2Status {
    let func = match ty {
        VarType::Real => Func::GetReal,
        VarType::Integer => Func::GetInteger,
        VarType::Boolean => Func::GetBoolean,
        VarType::String => Func::GetString,
    };
    guard(c, func, |h| {
        // SAFETY: nvr elements each, by the FMI contract (checked for NULL).
        let (vrs, out) = unsafe { (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?) };
        let vals = h.inner.get(ty, vrs)?;
        for (o, v) in out.iter_mut().zip(vals) {
            *o = conv(v);
        }
        Ok(())
    })
}

/// Reads Integers.
///
/// # Safety
/// `vr` and `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    get_values(c, VarType::Integer, vr, nvr, value, |v| match v {
        Value::Integer(i) => i,
        _ => unreachable!("Integer variables hold Integers"),
    })
}

/// Reads Booleans.
///
/// # Safety
/// `vr` and `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    get_values(c, VarType::Boolean, vr, nvr, value, |v| match v {
        Value::Boolean(b) => b as fmi2Boolean,
        _ => unreachable!("Boolean variables hold Booleans"),
    })
}

/// Reads Strings (valid until the next call on this instance).
///
/// # Safety
/// `vr` and `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    guard(c, Func::GetString, |h| {
        // SAFETY: nvr elements each, by the FMI contract.
        let (vrs, out) = unsafe { (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?) };
        let vals = h.inner.get(VarType::String, vrs)?;
        h.strings = vals
            .into_iter()
            .map(|v| match v {
                Value::String(s) => CString::new(s.replace('\0', " ")).expect("NUL removed"),
                _ => unreachable!("String variables hold Strings"),
            })
            .collect();
        for (o, s) in out.iter_mut().zip(&h.strings) {
            *o = s.as_ptr();
        }
        Ok(())
    })
}

fn set_values<T: Copy>(
    c: fmi2Component,
    ty: VarType,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
    conv: impl Fn(T) -> Result<Value, String>,
) -> fmi2Status {
    let func = match ty {
        VarType::Real => Func::SetReal,
        VarType::Integer => Func::SetInteger,
        VarType::Boolean => Func::SetBoolean,
        VarType::String => Func::SetString,
    };
    guard_warn(c, func, |h| {
        // SAFETY: nvr elements each, by the FMI contract (checked for NULL).
        let (vrs, vals) = unsafe { (slice(vr, nvr, "vr")?, slice(value, nvr, "value")?) };
        let info = h.inner.info();
        let vals = vals
            .iter()
            .zip(vrs)
            .map(|(&v, &r)| {
                conv(v).map_err(|e| {
                    // Name the variable the bad value was meant for.
                    let name = info
                        .variables
                        .iter()
                        .find(|var| var.vr == r && var.ty == ty)
                        .map_or_else(
                            || format!("value reference {r}"),
                            |var| var.name.to_string(),
                        );
                    format!("{name}: {e}")
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        h.inner.set(ty, vrs, vals)
    })
}

/// Sets Reals (parameters before initialization ends, inputs any time); all or nothing.
///
/// # Safety
/// `vr` and `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    set_values(c, VarType::Real, vr, nvr, value, |v| Ok(Value::Real(v)))
}

/// Sets Integers.
///
/// # Safety
/// `vr` and `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    set_values(c, VarType::Integer, vr, nvr, value, |v| {
        Ok(Value::Integer(v))
    })
}

/// Sets Booleans.
///
/// # Safety
/// `vr` and `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    set_values(c, VarType::Boolean, vr, nvr, value, |v| {
        Ok(Value::Boolean(v != 0))
    })
}

/// Sets Strings.
///
/// # Safety
/// `vr` and `value` hold `nvr` elements, each a C string.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    set_values(c, VarType::String, vr, nvr, value, |p| {
        // SAFETY: each element is a C string by the FMI contract.
        unsafe { string(p, "value") }.map(Value::String)
    })
}

fn capability(h: &Handle, ok: bool, what: &str) -> Res {
    if ok {
        Ok(())
    } else {
        Err(format!(
            "{what} is not provided by {} (see its modelDescription.xml)",
            h.inner.info().model_name
        ))
    }
}

/// Saves the instance state (into `*state`, reusing it when non-NULL).
///
/// # Safety
/// `state` points to NULL or to a state this instance returned.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    guard(c, Func::GetFMUstate, |h| {
        capability(
            h,
            h.inner.info().capabilities.can_get_and_set_fmu_state,
            "fmi2GetFMUstate",
        )?;
        // SAFETY: a single writable pointer by the FMI contract.
        let slot = unsafe { slice_mut(state, 1, "FMUstate") }?;
        let saved = h.inner.save();
        // SAFETY: NULL or a StateBox this library returned (checked by state_box).
        match unsafe { state_box(slot[0]) } {
            Some(b) => b.saved = saved,
            None if slot[0].is_null() => {
                slot[0] = Box::into_raw(Box::new(StateBox {
                    magic: STATE_MAGIC,
                    saved,
                }))
                .cast();
            }
            None => return Err("*FMUstate is neither NULL nor a state of this FMU".into()),
        }
        Ok(())
    })
}

/// # Safety
/// `s` NULL or a pointer this library returned and not yet freed.
unsafe fn state_box<'a>(s: fmi2FMUstate) -> Option<&'a mut StateBox> {
    if s.is_null() || (s as usize) % std::mem::align_of::<StateBox>() != 0 {
        return None;
    }
    let p = s.cast::<StateBox>();
    // SAFETY: by the caller's contract a live StateBox; the magic (offset 0) is read through the
    // raw pointer before a reference is formed.
    if unsafe { std::ptr::addr_of!((*p).magic).read() } != STATE_MAGIC {
        return None;
    }
    // SAFETY: as above, and the magic matched.
    Some(unsafe { &mut *p })
}

/// Restores a saved state (bit-exact).
///
/// # Safety
/// `state` a state returned by fmi2GetFMUstate or fmi2DeSerializeFMUstate.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    guard(c, Func::SetFMUstate, |h| {
        capability(
            h,
            h.inner.info().capabilities.can_get_and_set_fmu_state,
            "fmi2SetFMUstate",
        )?;
        // SAFETY: the FMI contract; checked for NULL and magic.
        let b = unsafe { state_box(state) }.ok_or("FMUstate is NULL or not a state of this FMU")?;
        h.inner.restore(&*b.saved)
    })
}

/// Frees a saved state and sets `*state` to NULL.
///
/// # Safety
/// `state` points to NULL or to a live state.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    guard(c, Func::FreeFMUstate, |_| {
        if state.is_null() {
            return Ok(());
        }
        // SAFETY: a single writable pointer (checked for NULL).
        let slot = unsafe { slice_mut(state, 1, "FMUstate") }?;
        if slot[0].is_null() {
            return Ok(());
        }
        // SAFETY: the FMI contract; checked for magic.
        unsafe { state_box(slot[0]) }.ok_or("*FMUstate is not a state of this FMU")?;
        // SAFETY: a live StateBox created by Box::into_raw; ownership returns to us.
        let mut b = unsafe { Box::from_raw(slot[0].cast::<StateBox>()) };
        b.magic = 0;
        drop(b);
        slot[0] = std::ptr::null_mut();
        Ok(())
    })
}

/// Size of the byte form of `state`.
///
/// # Safety
/// `state` a live state; `size` writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    guard(c, Func::SerializedFMUstateSize, |h| {
        capability(
            h,
            h.inner.info().capabilities.can_serialize_fmu_state,
            "fmi2SerializedFMUstateSize",
        )?;
        // SAFETY: the FMI contract; checked.
        let b = unsafe { state_box(state) }.ok_or("FMUstate is NULL or not a state of this FMU")?;
        // SAFETY: one writable size_t.
        let out = unsafe { slice_mut(size, 1, "size") }?;
        out[0] = h.inner.serialize(&*b.saved)?.len();
        Ok(())
    })
}

/// Writes the byte form of `state` into `bytes` (`size` from fmi2SerializedFMUstateSize).
///
/// # Safety
/// `bytes` holds `size` writable bytes.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    guard(c, Func::SerializeFMUstate, |h| {
        capability(
            h,
            h.inner.info().capabilities.can_serialize_fmu_state,
            "fmi2SerializeFMUstate",
        )?;
        // SAFETY: the FMI contract; checked.
        let b = unsafe { state_box(state) }.ok_or("FMUstate is NULL or not a state of this FMU")?;
        let data = h.inner.serialize(&*b.saved)?;
        if size < data.len() {
            return Err(format!(
                "buffer of {size} bytes is smaller than the state ({} bytes)",
                data.len()
            ));
        }
        // SAFETY: size writable bytes by the FMI contract.
        let out = unsafe { slice_mut(bytes.cast::<u8>(), data.len(), "serializedState") }?;
        out.copy_from_slice(&data);
        Ok(())
    })
}

/// Makes a state from its byte form (possibly written by another instance).
///
/// # Safety
/// `bytes` holds `size` bytes; `state` points to NULL or a live state.
#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    guard(c, Func::DeSerializeFMUstate, |h| {
        capability(
            h,
            h.inner.info().capabilities.can_serialize_fmu_state,
            "fmi2DeSerializeFMUstate",
        )?;
        // SAFETY: size bytes by the FMI contract.
        let data = unsafe { slice(bytes.cast::<u8>(), size, "serializedState") }?;
        // SAFETY: one writable pointer.
        let slot = unsafe { slice_mut(state, 1, "FMUstate") }?;
        let saved = h.inner.deserialize(data)?;
        // SAFETY: NULL or a live StateBox (checked).
        match unsafe { state_box(slot[0]) } {
            Some(b) => b.saved = saved,
            None if slot[0].is_null() => {
                slot[0] = Box::into_raw(Box::new(StateBox {
                    magic: STATE_MAGIC,
                    saved,
                }))
                .cast();
            }
            None => return Err("*FMUstate is neither NULL nor a state of this FMU".into()),
        }
        Ok(())
    })
}

/// Directional derivatives of the state derivatives under Model Exchange (exact, from the
/// model's matrices); a Co-Simulation instance refuses with the reason.
///
/// # Safety
/// `v_unknown` and `dv_unknown` hold `n_unknown` elements, `v_known` and `dv_known` `n_known`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    v_unknown: *const fmi2ValueReference,
    n_unknown: usize,
    v_known: *const fmi2ValueReference,
    n_known: usize,
    dv_known: *const fmi2Real,
    dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    guard(c, Func::GetDirectionalDerivative, |h| {
        // SAFETY: arrays of the given lengths by the FMI contract.
        let (unknowns, knowns, dv, out) = unsafe {
            (
                slice(v_unknown, n_unknown, "vUnknown_ref")?,
                slice(v_known, n_known, "vKnown_ref")?,
                slice(dv_known, n_known, "dvKnown")?,
                slice_mut(dv_unknown, n_unknown, "dvUnknown")?,
            )
        };
        h.inner.directional_derivative(unknowns, knowns, dv, out)
    })
}

/// Time derivatives of Real inputs (order 1), used to extrapolate them linearly over the next step.
///
/// # Safety
/// `vr`, `order`, `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    guard_warn(c, Func::SetRealInputDerivatives, |h| {
        capability(
            h,
            h.inner.info().capabilities.can_interpolate_inputs,
            "fmi2SetRealInputDerivatives",
        )?;
        // SAFETY: nvr elements each by the FMI contract.
        let (vrs, ord, vals) = unsafe {
            (
                slice(vr, nvr, "vr")?,
                slice(order, nvr, "order")?,
                slice(value, nvr, "value")?,
            )
        };
        h.inner.set_real_input_derivatives(vrs, ord, vals)
    })
}

/// First time derivatives of Real outputs at the current communication point.
///
/// # Safety
/// `vr`, `order`, `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    guard_warn(c, Func::GetRealOutputDerivatives, |h| {
        // SAFETY: nvr elements each by the FMI contract.
        let (vrs, ord, out) = unsafe {
            (
                slice(vr, nvr, "vr")?,
                slice(order, nvr, "order")?,
                slice_mut(value, nvr, "value")?,
            )
        };
        h.inner.get_real_output_derivatives(vrs, ord, out)
    })
}

/// Integrates from `current_communication_point` over `communication_step_size` (synchronously).
///
/// # Safety
/// `c` a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    _no_set_fmu_state_prior_to_current_point: fmi2Boolean,
) -> fmi2Status {
    guard_warn(c, Func::DoStep, |h| {
        h.inner
            .do_step(current_communication_point, communication_step_size)?;
        Ok(h.inner.take_warning())
    })
}

/// Steps are synchronous, so there is never one to cancel: the state table rejects the call.
///
/// # Safety
/// `c` a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    guard(c, Func::CancelStep, |_| {
        Err("no asynchronous step in progress".into())
    })
}

fn status_query<T>(
    c: fmi2Component,
    func: Func,
    kind: fmi2StatusKind,
    value: *mut T,
    f: impl FnOnce(&Handle) -> Option<T>,
) -> fmi2Status {
    let mut discard = false;
    let s = guard(c, func, |h| {
        // SAFETY: one writable value by the FMI contract.
        let out = unsafe { slice_mut(value, 1, "value") }?;
        if !(FMI2_DO_STEP_STATUS..=FMI2_TERMINATED).contains(&kind) {
            return Err(format!("fmi2StatusKind {kind} does not exist"));
        }
        match f(h) {
            Some(v) => out[0] = v,
            None => discard = true,
        }
        Ok(())
    });
    if s == FMI2_OK && discard {
        FMI2_DISCARD
    } else {
        s
    }
}

/// fmi2DoStepStatus / fmi2PendingStatus: fmi2Discard, as no step is ever pending.
///
/// # Safety
/// `value` writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    status_query(c, Func::GetStatus, s, value, |_| None)
}

/// fmi2LastSuccessfulTime: the current communication point; other kinds fmi2Discard.
///
/// # Safety
/// `value` writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    status_query(c, Func::GetRealStatus, s, value, |h| {
        (s == FMI2_LAST_SUCCESSFUL_TIME).then(|| h.inner.last_successful_time())
    })
}

/// No Integer status kind exists in FMI 2.0: fmi2Discard.
///
/// # Safety
/// `value` writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    status_query(c, Func::GetIntegerStatus, s, value, |_| None)
}

/// fmi2Terminated: false (the model never asks to stop); other kinds fmi2Discard.
///
/// # Safety
/// `value` writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    status_query(c, Func::GetBooleanStatus, s, value, |_| {
        (s == FMI2_TERMINATED).then_some(FMI2_FALSE)
    })
}

/// fmi2PendingStatus: fmi2Discard (nothing is pending).
///
/// # Safety
/// `value` writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    status_query(c, Func::GetStringStatus, s, value, |_| None)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::fullcar::FullCar;
    use crate::fmi2::instance::Instance;
    use crate::fmi2::state::State;

    /// A panic inside an export becomes fmi2Error and moves the instance to the Error state.
    #[test]
    fn panics_never_cross_the_boundary() {
        let log = Logger::new(None, std::ptr::null_mut(), "p", &[], false);
        let inner: Box<dyn Component> = Box::new(Instance::<FullCar>::new(log, None));
        let h = Box::into_raw(Box::new(Handle {
            magic: HANDLE_MAGIC,
            inner,
            strings: Vec::new(),
        }));
        let c: fmi2Component = h.cast();
        let s = guard(c, Func::SetupExperiment, |_| panic!("boom"));
        assert_eq!(s, FMI2_ERROR);
        // SAFETY: h is the live handle made above.
        assert_eq!(unsafe { (*h).inner.state() }, State::Error);
        // Only what the Error state allows works now.
        assert_eq!(guard(c, Func::SetupExperiment, |_| Ok(())), FMI2_ERROR);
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
            guard(std::ptr::null_mut(), Func::DoStep, |_| Ok(())),
            FMI2_ERROR
        );
        let mut not_a_handle = [0u64; 8];
        let c: fmi2Component = not_a_handle.as_mut_ptr().cast();
        assert_eq!(guard(c, Func::DoStep, |_| Ok(())), FMI2_ERROR);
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
