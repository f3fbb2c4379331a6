//! The C boundary every FMI version's exports share: the instance handle, the [`guard`] that
//! checks the handle and the function's descriptor and never lets a panic unwind into the host,
//! the pointer and string helpers, and the FMU-state box. The FMI 2.0 and 3.0 exports are thin
//! wrappers that convert their C types and call these.
//!
//! Status codes are numerically the same in FMI 2.0 and 3.0 (OK 0, Warning 1, Discard 2,
//! Error 3, Fatal 4: FMI 2.0.4 section 2.1.3, FMI 3.0.1 section 2.2.3), so [`Status`] serves both.

use super::instance::Component;
use super::model::{Value, INFO_CATEGORY};
use super::state::Func;
use std::any::Any;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// The status a function returns, the same numbers in FMI 2.0 and 3.0.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[allow(missing_docs)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
}

impl Status {
    /// The C enum value (`fmi2Status` / `fmi3Status`).
    pub const fn code(self) -> c_int {
        self as c_int
    }
}

/// Magic word of an instance created by fmi2Instantiate ("FULLCAR1").
pub const HANDLE_MAGIC_FMI2: u64 = 0x4655_4c4c_4341_5231;
/// Magic word of an instance created by fmi3Instantiate* ("FULLCAR3"): an FMI 2.0 instance
/// passed to an FMI 3.0 function (or the other way round) is refused as foreign.
pub const HANDLE_MAGIC_FMI3: u64 = 0x4655_4c4c_4341_5233;

/// The instance handle given to the host: `repr(C)` so `magic` sits at offset 0 and can be
/// checked before a reference is formed.
#[repr(C)]
pub struct Handle {
    magic: u64,
    /// The instance.
    pub inner: Box<dyn Component>,
    /// Strings returned by fmi2GetString / fmi3GetString, valid until the next call (FMI 2.0
    /// section 2.1.7, FMI 3.0.1 section 2.2.6.1).
    pub strings: Vec<CString>,
    /// Whether the instance was created for Model Exchange (its functions say so when a
    /// Co-Simulation instance calls them).
    pub model_exchange: bool,
}

impl Handle {
    /// Keeps `vals` (String values; a NUL inside becomes a space) as C strings until the next
    /// call and points `out` at them: what fmi2GetString and fmi3GetString return.
    pub fn hand_out_strings(&mut self, vals: Vec<Value>, out: &mut [*const c_char]) {
        self.strings = vals
            .into_iter()
            .map(|v| match v {
                Value::String(s) => CString::new(s.replace('\0', " ")).expect("NUL removed"),
                _ => unreachable!("String variables hold Strings"),
            })
            .collect();
        for (o, s) in out.iter_mut().zip(&self.strings) {
            *o = s.as_ptr();
        }
    }

    /// A new handle with `magic` (one of the `HANDLE_MAGIC_*`) around `inner`, as a raw pointer
    /// owned by the host until [`free_instance`].
    pub fn into_raw(magic: u64, inner: Box<dyn Component>, model_exchange: bool) -> *mut c_void {
        Box::into_raw(Box::new(Handle {
            magic,
            inner,
            strings: Vec::new(),
            model_exchange,
        }))
        .cast()
    }
}

/// What a body returns: `Err(reason)` becomes fmi*Error with the reason logged.
pub type Res = Result<(), String>;

/// A slice from a C array; `n == 0` accepts NULL.
///
/// # Safety
/// `p` must point to `n` valid `T` or be NULL.
pub unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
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
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], String> {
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
pub unsafe fn string(p: *const c_char, what: &str) -> Result<String, String> {
    if p.is_null() {
        return Err(format!("{what} is NULL"));
    }
    // SAFETY: non-null and NUL-terminated by the caller's contract.
    let s = unsafe { CStr::from_ptr(p) };
    s.to_str()
        .map(str::to_owned)
        .map_err(|_| format!("{what} is not UTF-8"))
}

/// The text of a caught panic.
pub fn panic_text(p: &(dyn Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// The live handle behind `c` if it carries `magic`, else `None` (NULL, misaligned, foreign,
/// freed, or of the other FMI version).
///
/// # Safety
/// `c` NULL or a pointer the host got from an instantiate function (not yet freed), or any
/// aligned readable pointer (its first word is read, nothing else).
unsafe fn handle<'a>(c: *mut c_void, magic: u64) -> Option<&'a mut Handle> {
    if c.is_null() || !(c as usize).is_multiple_of(std::mem::align_of::<Handle>()) {
        return None;
    }
    let p = c.cast::<Handle>();
    // SAFETY: non-null and aligned; by the FMI contract a pointer an instantiate function
    // returned and the free function has not freed. The magic word (offset 0, repr(C)) is read
    // through the raw pointer first, so a foreign pointer is refused before a reference exists.
    if unsafe { std::ptr::addr_of!((*p).magic).read() } != magic {
        return None;
    }
    // SAFETY: as above, and the magic matched.
    Some(unsafe { &mut *p })
}

/// Runs `body` on the instance behind `c` (which must carry `magic`) if `func`'s descriptor
/// allows it in the instance's state and the model declares the capability it needs; never
/// unwinds. Afterwards it logs, prefixed with `func.name`, the warnings the call queued and its
/// error, and returns Warning when the call succeeded with warnings (the computation can go on:
/// FMI 2.0 section 2.1.3, FMI 3.0.1 section 2.2.3).
pub(crate) fn guard(
    c: *mut c_void,
    magic: u64,
    func: Func,
    body: impl FnOnce(&mut Handle) -> Res,
) -> Status {
    // SAFETY: the FMI contract on `c`; checked for NULL, alignment and magic.
    let Some(h) = (unsafe { handle(c, magic) }) else {
        return Status::Error;
    };
    let result = catch_unwind(AssertUnwindSafe(|| {
        let info = h.inner.info();
        func.check(h.inner.state(), &h.inner.capabilities(), info.model_name)?;
        h.inner.logger().debug("logCalls", || func.name.to_string());
        body(h)
    }));
    for n in h.inner.take_notes() {
        h.inner
            .logger()
            .debug(INFO_CATEGORY, || format!("{}: {n}", func.name));
    }
    let warnings = h.inner.take_warnings();
    for w in &warnings {
        h.inner
            .logger()
            .status(Status::Warning.code(), &format!("{}: {w}", func.name));
    }
    match result {
        Ok(Ok(())) if warnings.is_empty() => Status::Ok,
        Ok(Ok(())) => Status::Warning,
        Ok(Err(msg)) => {
            h.inner
                .logger()
                .status(Status::Error.code(), &format!("{}: {msg}", func.name));
            Status::Error
        }
        Err(p) => {
            h.inner.fail();
            let msg = format!(
                "{}: internal error (panic: {}); instance is now in the Error state",
                func.name,
                panic_text(&*p)
            );
            h.inner.logger().status(Status::Error.code(), &msg);
            Status::Error
        }
    }
}

/// The free function (fmi2FreeInstance, fmi3FreeInstance): frees the instance behind `c` if it
/// is a live one carrying `magic`; anything else is ignored (the function returns nothing).
///
/// # Safety
/// `c` as for [`guard`].
pub unsafe fn free_instance(c: *mut c_void, magic: u64, func: Func) {
    if guard(c, magic, func, |_| Ok(())) == Status::Ok {
        // SAFETY: guard checked it is a live handle from Box::into_raw; the host gives up ownership.
        let mut h = unsafe { Box::from_raw(c.cast::<Handle>()) };
        h.magic = 0;
        drop(h);
    }
}

const STATE_MAGIC: u64 = 0x4655_4c4c_5354_4131;

/// An FMU state (FMI 2.0 section 2.1.8, FMI 3.0.1 section 2.2.11): a `Box<StateBox>` owned by
/// the host from fmi*GetFMUState or fmi*DeserializeFMUState until fmi*FreeFMUState. `repr(C)` so
/// `magic` sits at offset 0 and can be checked before a reference is formed.
#[repr(C)]
pub struct StateBox {
    magic: u64,
    saved: Box<dyn Any + Send>,
}

/// The live state behind `s`, or `None` for NULL or a pointer that is not one of ours.
///
/// # Safety
/// `s` NULL or a pointer this library returned and not yet freed.
unsafe fn state_box<'a>(s: *mut c_void) -> Option<&'a mut StateBox> {
    if s.is_null() || !(s as usize).is_multiple_of(std::mem::align_of::<StateBox>()) {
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

/// The saved state behind `s`, or the reason it is refused.
///
/// # Safety
/// As [`state_box`].
pub unsafe fn saved<'a>(s: *mut c_void) -> Result<&'a (dyn Any + Send), String> {
    // SAFETY: the caller's contract is state_box's.
    let b = unsafe { state_box(s) }.ok_or("FMUstate is NULL or not a state of this FMU")?;
    Ok(&*b.saved)
}

/// Stores the state `make` gives through the host's slot `state`: into the state `*state` names
/// (reused), or a new one when `*state` is NULL (FMI 2.0 section 2.1.8, FMI 3.0.1 section
/// 2.2.11: get and deserialize both fill the slot this way). The slot is checked before `make`
/// runs.
///
/// # Safety
/// `state` NULL or one writable pointer that is NULL or a live state of this library.
pub unsafe fn store(
    state: *mut *mut c_void,
    make: impl FnOnce() -> Result<Box<dyn Any + Send>, String>,
) -> Res {
    // SAFETY: a single writable pointer by the caller's contract (checked for NULL).
    let slot = unsafe { slice_mut(state, 1, "FMUstate") }?;
    let saved = make()?;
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
}

/// Frees the state `*state` names and sets `*state` to NULL; NULL (either) is a no-op.
///
/// # Safety
/// `state` NULL or one writable pointer that is NULL or a live state of this library.
pub unsafe fn free_state(state: *mut *mut c_void) -> Res {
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
}

/// The byte form of the state behind `s` written into `bytes` (`size` bytes available).
///
/// # Safety
/// `s` as for [`saved`]; `bytes` holds `size` writable bytes.
pub unsafe fn serialize_into(h: &Handle, s: *mut c_void, bytes: *mut u8, size: usize) -> Res {
    // SAFETY: the FMI contract; checked.
    let data = h.inner.serialize(unsafe { saved(s) }?)?;
    if size < data.len() {
        return Err(format!(
            "buffer of {size} bytes is smaller than the state ({} bytes)",
            data.len()
        ));
    }
    // SAFETY: size writable bytes by the FMI contract.
    let out = unsafe { slice_mut(bytes, data.len(), "serializedState") }?;
    out.copy_from_slice(&data);
    Ok(())
}
