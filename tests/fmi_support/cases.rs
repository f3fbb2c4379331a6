//! Hardening cases for every model in the library, each a short sequence of C calls on fresh
//! instances that returns `Err(what went wrong)` instead of panicking, so that one harness can run
//! them with a per-case deadline (a hang is reported, never waited for) and the bad-input tests
//! can assert on them. A model is one entry of [`MODELS`]: a fourth model is one more line there
//! plus its rows.
#![allow(dead_code)]

use super::raw::{api, Api, Env, St};
use super::raw3::Api3;
use super::version::Version;
use super::{Comp, Vr, ERROR, OK, WARNING};
use fullcar::fmi::companion_tables::{COMFORT_INFO, SEAT_INFO, TIRE_INFO};
use fullcar::fmi::schema::{Causality, ModelInfo, VarType};
use fullcar::fmi::FULLCAR_INFO;
use fullcar::num::Num;
use std::ffi::{c_int, CString};
use std::ptr::null;
use std::sync::mpsc;
use std::time::{Duration, Instant};

/// Every model of the library.
pub const MODELS: &[&ModelInfo] = &[&FULLCAR_INFO, &SEAT_INFO, &TIRE_INFO, &COMFORT_INFO];

/// What a case returns: `Err` names the broken expectation.
pub type Outcome = Result<(), String>;

/// One named case.
pub struct Case {
    /// Model and what is done.
    pub name: String,
    /// The sequence of calls and its checks.
    pub run: Box<dyn FnOnce() -> Outcome + Send>,
    /// Why the case does not apply (a call with no counterpart in the version at hand).
    pub skip: Option<&'static str>,
}

impl Case {
    pub fn new(name: impl Into<String>, run: impl FnOnce() -> Outcome + Send + 'static) -> Self {
        Case {
            name: name.into(),
            run: Box::new(run),
            skip: None,
        }
    }

    /// The case `name`, skipped under `v` for `reason` when `skip` holds.
    pub fn unless(
        v: Version,
        skip: Option<(Version, &'static str)>,
        name: impl Into<String>,
        run: impl FnOnce() -> Outcome + Send + 'static,
    ) -> Self {
        let mut c = Case::new(name, run);
        if let Some((sv, reason)) = skip {
            if sv == v {
                c.skip = Some(reason);
                c.run = Box::new(|| Ok(()));
            }
        }
        c
    }
}

/// Value reference of `name` in `info`.
pub fn vr_of(info: &ModelInfo, name: &str) -> Vr {
    info.variable(name)
        .unwrap_or_else(|| panic!("{}: no variable {name}", info.model_name))
        .vr
}

/// The Real outputs of `info`.
pub fn outputs_of(info: &ModelInfo) -> Vec<Vr> {
    info.variables
        .iter()
        .filter(|v| v.causality == Causality::Output && v.ty == VarType::Real)
        .map(|v| v.vr)
        .collect()
}

/// One Co-Simulation instance of any model through the raw C API of either FMI version: every
/// method calls the fmi2 or the fmi3 function that does the same, so a case is written once.
pub struct Unit {
    pub api: Api,
    /// The fmi3 functions (FMI 3.0 units only).
    pub api3: Option<Api3>,
    pub v: Version,
    pub info: &'static ModelInfo,
    pub c: Comp,
    pub env: Env,
    pub t: f64,
}

macro_rules! ensure {
    ($cond:expr, $($fmt:tt)+) => {
        if !$cond {
            return Err(format!($($fmt)+));
        }
    };
}

/// Instantiates `info` as Co-Simulation under `v` with `name` and `token`; NULL if refused.
///
/// # Safety
/// `name`, `token` and `res` are NULL or NUL-terminated; `env` outlives the instance.
pub unsafe fn instantiate_raw(
    v: Version,
    name: *const std::ffi::c_char,
    token: *const std::ffi::c_char,
    res: *const std::ffi::c_char,
    env: &Env,
) -> Comp {
    // SAFETY: as the caller guarantees.
    unsafe {
        match v.api3() {
            None => (api().instantiate)(name, 1, token, res, env.callbacks(), 0, 0),
            Some(a) => (a.instantiate_cs)(
                name,
                token,
                res,
                false,
                false,
                false,
                false,
                null(),
                0,
                env.instance_env(),
                env.logger3(),
                None,
            ),
        }
    }
}

impl Unit {
    /// An FMI 2.0 instance (panics only if the FMU refuses valid arguments).
    pub fn new(info: &'static ModelInfo) -> Unit {
        Self::new_in(info, Version::V2)
    }

    /// An instance under `v`.
    pub fn new_in(info: &'static ModelInfo, v: Version) -> Unit {
        let env = Env::new();
        let (n, g) = (
            CString::new(info.model_name).unwrap(),
            CString::new(v.token(info)).unwrap(),
        );
        // SAFETY: valid strings; the callbacks live in `env`, owned by the Unit.
        let c = unsafe { instantiate_raw(v, n.as_ptr(), g.as_ptr(), null(), &env) };
        assert!(!c.is_null(), "{}: {:?}", info.model_name, env.since(0));
        Unit {
            api: api(),
            api3: v.api3(),
            v,
            info,
            c,
            env,
            t: 0.0,
        }
    }

    /// The fmi3 functions (panics for an FMI 2.0 unit).
    pub fn a3(&self) -> &Api3 {
        self.api3.as_ref().expect("an FMI 3.0 unit")
    }

    /// The C name of FMI 2.0's function `f` in this unit's version.
    pub fn fname(&self, f: &str) -> String {
        self.v.name(f)
    }

    pub fn vr(&self, name: &str) -> Vr {
        vr_of(self.info, name)
    }

    /// fmi2SetReal / fmi3SetFloat64 of `n` scalars.
    ///
    /// # Safety
    /// `vrs` and `x` are NULL or hold `n` elements.
    pub unsafe fn set_real_raw(&self, vrs: *const Vr, n: usize, x: *const f64) -> c_int {
        // SAFETY: as the caller guarantees.
        unsafe {
            match self.v {
                Version::V2 => (self.api.set_real)(self.c, vrs, n, x),
                Version::V3 => (self.a3().set_float64)(self.c, vrs, n, x, n),
            }
        }
    }

    /// fmi2GetReal / fmi3GetFloat64 of `n` scalars.
    ///
    /// # Safety
    /// `vrs` and `y` are NULL or hold `n` elements.
    pub unsafe fn get_real_raw(&self, vrs: *const Vr, n: usize, y: *mut f64) -> c_int {
        // SAFETY: as the caller guarantees.
        unsafe {
            match self.v {
                Version::V2 => (self.api.get_real)(self.c, vrs, n, y),
                Version::V3 => (self.a3().get_float64)(self.c, vrs, n, y, n),
            }
        }
    }

    /// fmi2SetInteger / fmi3SetInt32 of `n` scalars.
    ///
    /// # Safety
    /// `vrs` and `x` are NULL or hold `n` elements.
    pub unsafe fn set_int_raw(&self, vrs: *const Vr, n: usize, x: *const i32) -> c_int {
        // SAFETY: as the caller guarantees.
        unsafe {
            match self.v {
                Version::V2 => (self.api.set_integer)(self.c, vrs, n, x),
                Version::V3 => (self.a3().set_int32)(self.c, vrs, n, x, n),
            }
        }
    }

    /// fmi2GetInteger / fmi3GetInt32 of `n` scalars.
    ///
    /// # Safety
    /// `vrs` and `y` are NULL or hold `n` elements.
    pub unsafe fn get_int_raw(&self, vrs: *const Vr, n: usize, y: *mut i32) -> c_int {
        // SAFETY: as the caller guarantees.
        unsafe {
            match self.v {
                Version::V2 => (self.api.get_integer)(self.c, vrs, n, y),
                Version::V3 => (self.a3().get_int32)(self.c, vrs, n, y, n),
            }
        }
    }

    /// fmiXSetBoolean of `vrs`, every value true.
    pub fn set_bool(&self, vrs: &[Vr]) -> c_int {
        // SAFETY: arrays of vrs.len().
        unsafe {
            match self.v {
                Version::V2 => (self.api.set_boolean)(
                    self.c,
                    vrs.as_ptr(),
                    vrs.len(),
                    vec![1; vrs.len()].as_ptr(),
                ),
                Version::V3 => (self.a3().set_boolean)(
                    self.c,
                    vrs.as_ptr(),
                    vrs.len(),
                    vec![true; vrs.len()].as_ptr(),
                    vrs.len(),
                ),
            }
        }
    }

    /// fmiXGetBoolean of `vrs`.
    pub fn get_bool(&self, vrs: &[Vr]) -> c_int {
        // SAFETY: arrays of vrs.len().
        unsafe {
            match self.v {
                Version::V2 => (self.api.get_boolean)(
                    self.c,
                    vrs.as_ptr(),
                    vrs.len(),
                    vec![0; vrs.len()].as_mut_ptr(),
                ),
                Version::V3 => (self.a3().get_boolean)(
                    self.c,
                    vrs.as_ptr(),
                    vrs.len(),
                    vec![false; vrs.len()].as_mut_ptr(),
                    vrs.len(),
                ),
            }
        }
    }

    /// fmiXSetString of `vrs` to the C strings `x` (one each).
    ///
    /// # Safety
    /// `x` holds vrs.len() NUL-terminated strings.
    pub unsafe fn set_string(&self, vrs: &[Vr], x: &[*const std::ffi::c_char]) -> c_int {
        // SAFETY: arrays of vrs.len().
        unsafe {
            match self.v {
                Version::V2 => (self.api.set_string)(self.c, vrs.as_ptr(), vrs.len(), x.as_ptr()),
                Version::V3 => {
                    (self.a3().set_string)(self.c, vrs.as_ptr(), vrs.len(), x.as_ptr(), vrs.len())
                }
            }
        }
    }

    /// fmiXGetString of `vrs`.
    pub fn get_string(&self, vrs: &[Vr]) -> c_int {
        let mut out = vec![null(); vrs.len()];
        // SAFETY: arrays of vrs.len().
        unsafe {
            match self.v {
                Version::V2 => {
                    (self.api.get_string)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
                }
                Version::V3 => (self.a3().get_string)(
                    self.c,
                    vrs.as_ptr(),
                    vrs.len(),
                    out.as_mut_ptr(),
                    vrs.len(),
                ),
            }
        }
    }

    pub fn set(&self, name: &str, v: f64) -> c_int {
        // SAFETY: one vr, one value, a live instance.
        unsafe { self.set_real_raw(&self.vr(name), 1, &v) }
    }

    pub fn set_int(&self, name: &str, v: i32) -> c_int {
        self.set_int_vr(self.vr(name), v)
    }

    pub fn set_int_vr(&self, vr: Vr, v: i32) -> c_int {
        // SAFETY: one vr, one value, a live instance.
        unsafe { self.set_int_raw(&vr, 1, &v) }
    }

    pub fn get(&self, name: &str) -> Result<f64, c_int> {
        self.get_vr(self.vr(name))
    }

    pub fn get_vr(&self, vr: Vr) -> Result<f64, c_int> {
        let mut v = f64::NAN;
        // SAFETY: one vr, one slot.
        match unsafe { self.get_real_raw(&vr, 1, &mut v) } {
            OK => Ok(v),
            s => Err(s),
        }
    }

    /// Enter initialization mode with the experiment starting at `t0` (no stop time): under 2.0
    /// fmi2SetupExperiment then fmi2EnterInitializationMode, under 3.0 one call.
    pub fn enter(&mut self, t0: f64) -> Outcome {
        ensure!(
            self.enter_with(t0, None) == OK,
            "enter: {:?}",
            self.env.since(0)
        );
        self.t = t0;
        Ok(())
    }

    /// The status of entering initialization with start `t0` and stop `stop`.
    pub fn enter_with(&self, t0: f64, stop: Option<f64>) -> c_int {
        let (has, stop) = (stop.is_some(), stop.unwrap_or(0.0));
        // SAFETY: a live instance.
        unsafe {
            match self.v {
                Version::V2 => {
                    match (self.api.setup_experiment)(self.c, 0, 0.0, t0, has as c_int, stop) {
                        OK => (self.api.enter_init)(self.c),
                        s => s,
                    }
                }
                Version::V3 => (self.a3().enter_init)(self.c, false, 0.0, t0, has, stop),
            }
        }
    }

    /// The status of fmiXEnterInitializationMode alone (under 3.0 with the experiment from 0, no
    /// stop time).
    pub fn enter_init_raw(&self) -> c_int {
        // SAFETY: a live instance.
        unsafe {
            match self.v {
                Version::V2 => (self.api.enter_init)(self.c),
                Version::V3 => (self.a3().enter_init)(self.c, false, 0.0, 0.0, false, 0.0),
            }
        }
    }

    /// The status of fmiXExitInitializationMode.
    pub fn exit(&self) -> c_int {
        // SAFETY: a live instance.
        unsafe {
            match self.v {
                Version::V2 => (self.api.exit_init)(self.c),
                Version::V3 => (self.a3().exit_init)(self.c),
            }
        }
    }

    /// The status of fmiXTerminate.
    pub fn terminate(&self) -> c_int {
        // SAFETY: a live instance.
        unsafe {
            match self.v {
                Version::V2 => (self.api.terminate)(self.c),
                Version::V3 => (self.a3().terminate)(self.c),
            }
        }
    }

    /// The status of fmiXReset.
    pub fn reset(&self) -> c_int {
        // SAFETY: a live instance.
        unsafe {
            match self.v {
                Version::V2 => (self.api.reset)(self.c),
                Version::V3 => (self.a3().reset)(self.c),
            }
        }
    }

    /// enter + exit, which must succeed.
    pub fn init(&mut self, t0: f64) -> Outcome {
        self.enter(t0)?;
        ensure!(self.exit() == OK, "exit: {:?}", self.env.since(0));
        Ok(())
    }

    /// fmiXDoStep from `t` over `h` (the unit's time is not touched). Under 3.0 the out
    /// arguments must come back false (no event mode, no early return: contract) and
    /// lastSuccessfulTime must be where an OK step ended ([`super::version::step_end_ok`]); a
    /// violation is a panic.
    pub fn step_at(&self, t: f64, h: f64) -> c_int {
        // SAFETY: a live instance; the out arguments are writable.
        unsafe {
            match self.v {
                Version::V2 => (self.api.do_step)(self.c, t, h, 1),
                Version::V3 => {
                    let (mut ev, mut term, mut early, mut last) = (true, true, true, f64::NAN);
                    let s = (self.a3().do_step)(
                        self.c, t, h, true, &mut ev, &mut term, &mut early, &mut last,
                    );
                    if s == OK {
                        let mut now = f64::NAN;
                        (self.a3().get_float64)(self.c, &0, 1, &mut now, 1);
                        assert!(
                            !ev && !term && !early && super::version::step_end_ok(t, h, last, now),
                            "fmi3DoStep OK with eventHandlingNeeded {ev}, terminateSimulation \
                             {term}, earlyReturn {early}, lastSuccessfulTime {last}, time {now} \
                             (t + h = {})",
                            t + h
                        );
                    }
                    s
                }
            }
        }
    }

    /// fmiXDoStep from the unit's time; on OK the time advances.
    pub fn step(&mut self, h: f64) -> c_int {
        let s = self.step_at(self.t, h);
        if s == OK {
            self.t += h;
        }
        s
    }

    /// The FMU's current time: fmi2GetRealStatus(fmi2LastSuccessfulTime) or fmi3GetFloat64 of
    /// the independent variable (vr 0).
    pub fn time(&self) -> Option<f64> {
        let mut t = f64::NAN;
        // SAFETY: one writable value.
        let s = unsafe {
            match self.v {
                Version::V2 => (self.api.get_real_status)(self.c, 2, &mut t),
                Version::V3 => (self.a3().get_float64)(self.c, &0, 1, &mut t, 1),
            }
        };
        (s == OK).then_some(t)
    }

    /// Every Real output (Err: the status).
    pub fn outputs(&self) -> Result<Vec<f64>, c_int> {
        let outs = outputs_of(self.info);
        let mut y = vec![f64::NAN; outs.len()];
        // SAFETY: arrays of outs.len().
        match unsafe { self.get_real_raw(outs.as_ptr(), outs.len(), y.as_mut_ptr()) } {
            OK => Ok(y),
            s => Err(s),
        }
    }

    /// Checks the contract after an OK step: every output finite.
    pub fn outputs_finite(&self) -> Outcome {
        let y = self
            .outputs()
            .map_err(|s| format!("GetReal of the outputs: {s}"))?;
        ensure!(y.iter().all(|v| v.is_finite()), "outputs not finite: {y:?}");
        Ok(())
    }

    /// fmiXGetFMUState into `slot`.
    ///
    /// # Safety
    /// `slot` is NULL or any pointer the FMU must check before writing.
    pub unsafe fn get_state_raw(&self, slot: *mut St) -> c_int {
        // SAFETY: as the caller guarantees.
        unsafe {
            match self.v {
                Version::V2 => (self.api.get_state)(self.c, slot),
                Version::V3 => (self.a3().get_state)(self.c, slot),
            }
        }
    }

    /// fmiXFreeFMUState of `slot`.
    ///
    /// # Safety
    /// As [`Unit::get_state_raw`].
    pub unsafe fn free_state_raw(&self, slot: *mut St) -> c_int {
        // SAFETY: as the caller guarantees.
        unsafe {
            match self.v {
                Version::V2 => (self.api.free_state)(self.c, slot),
                Version::V3 => (self.a3().free_state)(self.c, slot),
            }
        }
    }

    /// fmiXSerializedFMUStateSize.
    ///
    /// # Safety
    /// `size` NULL or writable; `s` a state of this instance, NULL or foreign.
    pub unsafe fn state_size_raw(&self, s: St, size: *mut usize) -> c_int {
        // SAFETY: as the caller guarantees.
        unsafe {
            match self.v {
                Version::V2 => (self.api.state_size)(self.c, s, size),
                Version::V3 => (self.a3().state_size)(self.c, s, size),
            }
        }
    }

    /// fmiXSerializeFMUState.
    ///
    /// # Safety
    /// `b` NULL or `n` writable bytes; `s` as [`Unit::state_size_raw`].
    pub unsafe fn serialize_raw(&self, s: St, b: *mut u8, n: usize) -> c_int {
        // SAFETY: as the caller guarantees.
        unsafe {
            match self.v {
                Version::V2 => (self.api.serialize)(self.c, s, b, n),
                Version::V3 => (self.a3().serialize)(self.c, s, b, n),
            }
        }
    }

    /// fmiXDeserializeFMUState.
    ///
    /// # Safety
    /// `b` NULL or `n` readable bytes; `slot` NULL or writable.
    pub unsafe fn deserialize_raw(&self, b: *const u8, n: usize, slot: *mut St) -> c_int {
        // SAFETY: as the caller guarantees.
        unsafe {
            match self.v {
                Version::V2 => (self.api.deserialize)(self.c, b, n, slot),
                Version::V3 => (self.a3().deserialize)(self.c, b, n, slot),
            }
        }
    }

    /// fmiXGetDirectionalDerivative (under 3.0 nSeed = nKnowns and nSensitivity = nUnknowns).
    ///
    /// # Safety
    /// Arrays NULL or of the counts given.
    pub unsafe fn directional_raw(
        &self,
        u: *const Vr,
        nu: usize,
        k: *const Vr,
        nk: usize,
        seed: *const f64,
        out: *mut f64,
    ) -> c_int {
        // SAFETY: as the caller guarantees.
        unsafe {
            match self.v {
                Version::V2 => (self.api.directional)(self.c, u, nu, k, nk, seed, out),
                Version::V3 => (self.a3().directional)(self.c, u, nu, k, nk, seed, nk, out, nu),
            }
        }
    }

    /// fmiXSetDebugLogging.
    ///
    /// # Safety
    /// `cats` NULL or `n` pointers, each NULL or a C string.
    pub unsafe fn debug_logging_raw(
        &self,
        on: bool,
        n: usize,
        cats: *const *const std::ffi::c_char,
    ) -> c_int {
        // SAFETY: as the caller guarantees.
        unsafe {
            match self.v {
                Version::V2 => (self.api.set_debug_logging)(self.c, on as c_int, n, cats),
                Version::V3 => (self.a3().set_debug_logging)(self.c, on, n, cats),
            }
        }
    }

    /// fmi2GetRealOutputDerivatives / fmi3GetOutputDerivatives of `n` scalars.
    ///
    /// # Safety
    /// Arrays NULL or of `n`.
    pub unsafe fn output_derivatives_raw(
        &self,
        vrs: *const Vr,
        n: usize,
        orders: *const c_int,
        out: *mut f64,
    ) -> c_int {
        // SAFETY: as the caller guarantees.
        unsafe {
            match self.v {
                Version::V2 => (self.api.get_output_derivatives)(self.c, vrs, n, orders, out),
                Version::V3 => (self.a3().get_output_derivatives)(self.c, vrs, n, orders, out, n),
            }
        }
    }

    pub fn state(&self) -> Result<St, c_int> {
        let mut s = std::ptr::null_mut();
        // SAFETY: one writable slot.
        match unsafe { self.get_state_raw(&mut s) } {
            OK => Ok(s),
            e => Err(e),
        }
    }

    pub fn set_state(&self, s: St) -> c_int {
        // SAFETY: a state of this instance (or one it deserialized), NULL or foreign memory the
        // FMU checks before use.
        unsafe {
            match self.v {
                Version::V2 => (self.api.set_state)(self.c, s),
                Version::V3 => (self.a3().set_state)(self.c, s),
            }
        }
    }

    pub fn free_state(&self, mut s: St) -> c_int {
        // SAFETY: a state of this instance.
        unsafe { self.free_state_raw(&mut s) }
    }

    /// The serialized state `s`.
    pub fn bytes(&self, s: St) -> Vec<u8> {
        let mut n = 0;
        // SAFETY: a live state, then a buffer of the size asked for.
        unsafe {
            assert_eq!(self.state_size_raw(s, &mut n), OK);
            let mut b = vec![0u8; n];
            assert_eq!(self.serialize_raw(s, b.as_mut_ptr(), n), OK);
            b
        }
    }

    /// The serialized current state.
    pub fn blob(&self) -> Vec<u8> {
        let s = self.state().expect("GetFMUstate");
        let b = self.bytes(s);
        assert_eq!(self.free_state(s), OK);
        b
    }

    /// Deserializes `b`: the state, or the status.
    pub fn deserialize(&self, b: &[u8]) -> Result<St, c_int> {
        let mut s = std::ptr::null_mut();
        // SAFETY: a byte buffer and one writable slot.
        match unsafe { self.deserialize_raw(b.as_ptr(), b.len(), &mut s) } {
            OK => Ok(s),
            e => Err(e),
        }
    }

    /// The error messages logged since message `from`.
    pub fn errors_since(&self, from: usize) -> Vec<String> {
        self.env
            .since(from)
            .into_iter()
            .filter(|m| m.starts_with("3|"))
            .collect()
    }

    /// `f`'s status, which must be `want`, with an error (or warning) message containing every
    /// one of `names` when `want` is not OK.
    pub fn expect(
        &mut self,
        what: &str,
        want: c_int,
        names: &[&str],
        f: impl FnOnce(&mut Self) -> c_int,
    ) -> Outcome {
        let before = self.env.count();
        let s = f(self);
        let log = self.env.since(before);
        ensure!(
            s == want,
            "{what}: status {s}, expected {want}; log {log:?}"
        );
        if want != OK {
            let tag = format!("{want}|");
            ensure!(
                log.iter()
                    .any(|m| m.starts_with(&tag) && names.iter().all(|n| m.contains(n))),
                "{what}: no message with {names:?}: {log:?}"
            );
        }
        Ok(())
    }
}

impl Drop for Unit {
    fn drop(&mut self) {
        // SAFETY: live, freed once.
        unsafe {
            match self.v {
                Version::V2 => (self.api.free_instance)(self.c),
                Version::V3 => (self.a3().free_instance)(self.c),
            }
        }
    }
}

/// Layout of a serialized state (fmu_state.rs): 24-byte header, then f64 words: state code,
/// communication time, start, stop, stop flag, inputs flag, model flag, the variables' values in
/// table order, their derivatives, their host-set flags, then the model's snapshot.
pub const WORDS: usize = 24;
/// Word index of the model's snapshot for `info`.
pub fn model_word(info: &ModelInfo) -> usize {
    7 + 3 * info.variables.len()
}

/// Reads word `k` (f64) of a blob.
pub fn word(b: &[u8], k: usize) -> f64 {
    f64::from_le_bytes(b[WORDS + 8 * k..WORDS + 8 * k + 8].try_into().unwrap())
}

/// Writes word `k` of a blob.
pub fn set_word(b: &mut [u8], k: usize, x: f64) {
    b[WORDS + 8 * k..WORDS + 8 * k + 8].copy_from_slice(&x.to_le_bytes());
}

/// Flips the bits `mask` of word `k`.
pub fn flip(b: &mut [u8], k: usize, mask: u64) {
    let x = f64::from_bits(word(b, k).to_bits() ^ mask);
    set_word(b, k, x);
}

/// Word of the Real value of variable `name` in a blob.
pub fn value_word(info: &ModelInfo, name: &str) -> usize {
    7 + info.variables.iter().position(|v| v.name == name).unwrap()
}

/// After a blob was accepted: it must be settable (or refused with a message), and a step from
/// it must return within the deadline with finite outputs if OK; the instance must then still be
/// freeable. Used for every mutated blob.
pub fn use_blob(u: &mut Unit, b: &[u8], h: f64) -> Outcome {
    let Ok(s) = u.deserialize(b) else {
        return Ok(());
    };
    let set = u.set_state(s);
    ensure!(
        u.free_state(s) == OK,
        "FreeFMUstate of a deserialized state refused"
    );
    if set != OK {
        return Ok(());
    }
    if let Some(t) = u.time() {
        u.t = t;
    }
    if u.step(h) == OK {
        u.outputs_finite()?;
    }
    Ok(())
}

/// Runs `cases` on a worker thread, each with `deadline`; returns the failures. A case that
/// misses its deadline is a hang: it is reported and the run stops there (the stuck thread
/// cannot be stopped, so the caller should fail at once).
pub fn run_with_deadline(
    cases: Vec<Case>,
    deadline: Duration,
) -> (usize, Vec<String>, Option<String>) {
    let (to_worker, cases_rx) = mpsc::channel::<Case>();
    let (done_tx, done_rx) = mpsc::channel::<(String, Outcome)>();
    std::thread::spawn(move || {
        for case in cases_rx {
            let name = case.name.clone();
            let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(case.run))
                .unwrap_or_else(|p| {
                    Err(format!(
                        "panicked: {}",
                        p.downcast_ref::<String>()
                            .cloned()
                            .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
                            .unwrap_or_default()
                    ))
                });
            if done_tx.send((name, r)).is_err() {
                return;
            }
        }
    });
    let mut failures = Vec::new();
    let mut ran = 0;
    for case in cases {
        let name = case.name.clone();
        if let Some(reason) = case.skip {
            eprintln!("skipped: {name}: {reason}");
            continue;
        }
        to_worker.send(case).expect("worker alive");
        let t0 = Instant::now();
        match done_rx.recv_timeout(deadline) {
            Ok((n, Ok(()))) => {
                debug_assert_eq!(n, name);
                ran += 1;
            }
            Ok((n, Err(e))) => {
                ran += 1;
                failures.push(format!("{n}: {e}"));
            }
            Err(_) => {
                return (
                    ran,
                    failures,
                    Some(format!(
                        "{name}: no return within {:?} (hang)",
                        t0.elapsed()
                    )),
                );
            }
        }
    }
    (ran, failures, None)
}

/// The cases of the issue that found hangs, unbounded work, unfreeable instances and non-finite
/// outputs with fmi2OK, one row each (all three models). Each fails or hangs on the code before
/// the fixes.
pub fn issue_cases(ver: Version) -> Vec<Case> {
    let fc = &FULLCAR_INFO;
    let seat = &SEAT_INFO;
    let tire = &TIRE_INFO;
    let mut v: Vec<Case> = Vec::new();
    // Physical ranges, refused at the set call with the range (the exponential of the state
    // space form squared 1.8e19 times with these).
    for (name, x) in [
        ("front.k_tire", 1e150),
        ("seat.k", 1e100),
        ("seat.k", 1e300),
        ("geometry.br", 9.75e23),
        ("rear.c_susp", 8.4e28),
        ("geometry.bl", 1.7e16),
        ("exposure.duration", 1e308),
    ] {
        v.push(Case::new(
            format!("FullCar {name} = {x:e} refused at set"),
            move || {
                let mut u = Unit::new_in(fc, ver);
                u.set_int("solver", 3);
                u.enter(0.0)?;
                let xs = Num(x).to_string();
                u.expect("set", ERROR, &[name, &xs, "in ["], |u| u.set(name, x))?;
                ensure!(!xs.contains("000000"), "{xs}: not scientific");
                ensure!(u.exit() == OK, "exit with the old value");
                Ok(())
            },
        ));
    }
    v.push(Case::new(
        "FullCar solver 3: extreme but accepted values exit initialization",
        move || {
            let mut u = Unit::new_in(fc, ver);
            u.set_int("solver", 3);
            for (n, x) in [
                ("front.k_tire", 1e9),
                ("wheel.m", 0.1),
                ("rear.c_susp", 1e7),
                ("geometry.bl", 50.0),
                ("seat.k", 1e9),
                ("seat.m", 1.0),
            ] {
                ensure!(u.set(n, x) == OK, "{n} = {x} in range refused");
            }
            u.enter(0.0)?;
            let _ = u.get("seat.z");
            let s = u.exit();
            // A warning (the step cannot resolve such stiff modes) still initializes.
            if s == OK || s == WARNING {
                if u.step(0.01) == OK {
                    u.outputs_finite()?;
                }
            } else {
                ensure!(!u.errors_since(0).is_empty(), "refused without a message");
            }
            Ok(())
        },
    ));
    v.push(Case::new(
        "FullCar solver 3 blob with front.k_tire 2e5 -> 2.7e159 refused",
        move || {
            let mut u = Unit::new_in(fc, ver);
            u.set_int("solver", 3);
            u.init(0.0)?;
            ensure!(u.step(0.01) == OK, "step");
            let mut b = u.blob();
            let k = value_word(fc, "front.k_tire");
            flip(&mut b, k, 1 << 61);
            u.expect("deserialize", ERROR, &["front.k_tire", "in ["], |u| {
                u.deserialize(&b).err().unwrap_or(OK)
            })
        },
    ));
    // Seat time arithmetic, step floor, step bound, corrupted communication time.
    v.push(Case::new(
        "Seat at t = 1e13 steps 0.01 s and integrates",
        move || {
            let mut u = Unit::new_in(seat, ver);
            u.init(1e13)?;
            ensure!(u.set("base.v_z", 0.1) == OK, "set base");
            for _ in 0..3 {
                ensure!(u.step(0.01) == OK, "step: {:?}", u.env.since(0));
            }
            u.outputs_finite()?;
            let z = u.get("seat.z").map_err(|s| format!("{s}"))?;
            ensure!(z != 0.0, "no integration at t = 1e13 (seat.z = {z})");
            Ok(())
        },
    ));
    for h in [1e-12, 1e-9, 1e-16] {
        v.push(Case::new(
            format!("Seat seat.step = {h:e} refused at set"),
            move || {
                let mut u = Unit::new_in(seat, ver);
                u.enter(0.0)?;
                u.expect("set", ERROR, &["seat.step", "[1e-6, 1]"], |u| {
                    u.set("seat.step", h)
                })
            },
        ));
    }
    v.push(Case::new(
        "Seat DoStep(0, 1e300) refused with the per-call limit",
        move || {
            let mut u = Unit::new_in(seat, ver);
            u.init(0.0)?;
            u.expect("step", ERROR, &["1e7", "substeps"], |u| u.step(1e300))?;
            ensure!(u.step(0.01) == OK, "usable after a refused step");
            Ok(())
        },
    ));
    v.push(Case::new(
        "Seat blob with the communication time bit-flipped refused",
        move || {
            let mut u = Unit::new_in(seat, ver);
            u.init(0.0)?;
            for _ in 0..6 {
                ensure!(u.step(0.01) == OK, "step");
            }
            let mut b = u.blob();
            // 0.06 -> 1.08e307: the top exponent bit.
            flip(&mut b, 1, 1 << 62);
            u.expect("deserialize", ERROR, &["rejected"], |u| {
                u.deserialize(&b).err().unwrap_or(OK)
            })
        },
    ));
    v.push(Case::new(
        "Seat blob with the seat time bit-flipped refused",
        move || {
            let mut u = Unit::new_in(seat, ver);
            u.init(0.0)?;
            ensure!(u.step(0.06) == OK, "step");
            let mut b = u.blob();
            let k = model_word(seat);
            flip(&mut b, k, 1 << 62);
            u.expect("deserialize", ERROR, &["rejected"], |u| {
                u.deserialize(&b).err().unwrap_or(OK)
            })
        },
    ));
    // Companions' discipline.
    v.push(Case::new(
        "Seat seat.step = 0.1 above the RK4 limit refused with the limit",
        move || {
            let mut u = Unit::new_in(seat, ver);
            ensure!(u.set("seat.step", 0.1) == OK, "0.1 is in the table range");
            u.enter(0.0)?;
            u.expect(
                "exit",
                ERROR,
                &["seat.step = 0.1", "stability limit 0.09"],
                |u| u.exit(),
            )
        },
    ));
    v.push(Case::new(
        "Seat end-stop k = 1e15 refused at set",
        move || {
            let mut u = Unit::new_in(seat, ver);
            u.enter(0.0)?;
            u.expect("set", ERROR, &["seat.stop_k", "1e15", "in ["], |u| {
                u.set("seat.stop_k", 1e15)
            })
        },
    ));
    v.push(Case::new(
        "Seat: no stable step for these parameters says so",
        move || {
            let mut u = Unit::new_in(seat, ver);
            ensure!(
                u.set("seat.m", 1.0) == OK && u.set("seat.c", 1e7) == OK,
                "in range"
            );
            u.enter(0.0)?;
            u.expect("exit", ERROR, &["no seat.step is stable"], |u| u.exit())?;
            let log = u.errors_since(0).join(" ");
            ensure!(
                !log.contains("<= seat.step <="),
                "impossible range offered: {log}"
            );
            Ok(())
        },
    ));
    v.push(Case::new(
        "Seat huge base motion: fmi2Error, never non-finite with OK",
        move || {
            let mut u = Unit::new_in(seat, ver);
            u.init(0.0)?;
            let s = u.set("base.z", 1e300);
            if s == OK {
                let s = u.step(0.01);
                if s == OK {
                    u.outputs_finite()?;
                }
            }
            ensure!(
                u.outputs()
                    .map_or(true, |y| y.iter().all(|x| x.is_finite())),
                "outputs"
            );
            Ok(())
        },
    ));
    for (name, x) in [("seat.m", 0.0), ("seat.k", 0.0), ("seat.step", 0.0)] {
        v.push(Case::new(
            format!("Seat {name} = 0 refused at set with the range"),
            move || {
                let mut u = Unit::new_in(seat, ver);
                u.enter(0.0)?;
                u.expect("set", ERROR, &[name, "in ["], |u| u.set(name, x))
            },
        ));
    }
    v.push(Case::new("Tire k = 1e308 refused at set", move || {
        let mut u = Unit::new_in(tire, ver);
        u.enter(0.0)?;
        u.expect("set", ERROR, &["tire.k", "1e308", "in ["], |u| {
            u.set("tire.k", 1e308)
        })
    }));
    v.push(Case::new(
        "Tire k = 0 refused at set with the range",
        move || {
            let mut u = Unit::new_in(tire, ver);
            u.enter(0.0)?;
            u.expect("set", ERROR, &["tire.k", "in [1, 1e9]"], |u| {
                u.set("tire.k", 0.0)
            })
        },
    ));
    v.push(Case::new(
        "Tire huge inputs: fmi2Error, never inf force with OK",
        move || {
            let mut u = Unit::new_in(tire, ver);
            ensure!(u.set("tire.k", 1e9) == OK, "k");
            u.init(0.0)?;
            let s = u.set("hub.z", -1e300);
            let r = u.get("hub.f_z");
            ensure!(
                r.map_or(true, |f| f.is_finite()),
                "hub.f_z {r:?} with OK (set {s})"
            );
            if s == OK && u.step(0.01) == OK {
                u.outputs_finite()?;
            }
            Ok(())
        },
    ));
    v.push(Case::unless(
        ver,
        Some((
            Version::V3,
            "FMI 3.0 has no input derivatives (no fmi3SetRealInputDerivatives)",
        )),
        "Tire hub.z / road.z derivatives: ignored at fmi2OK (a note) like FullCar",
        move || {
            let mut u = Unit::new_in(tire, ver);
            u.init(0.0)?;
            for name in ["hub.z", "road.z"] {
                let r = u.vr(name);
                // SAFETY: one vr, order and value.
                let s = unsafe { (u.api.set_input_derivatives)(u.c, &r, 1, &1, &0.5) };
                ensure!(s == OK, "{name} derivative: {s}");
            }
            let r = u.vr("hub.v_z");
            // SAFETY: as above.
            let s = unsafe { (u.api.set_input_derivatives)(u.c, &r, 1, &1, &0.5) };
            ensure!(s == OK, "hub.v_z derivative used: {s}");
            Ok(())
        },
    ));
    // FullCar time arithmetic and blobs.
    let fullcar_blob = move |steps: usize, t0: f64| -> Result<(Unit, Vec<u8>), String> {
        let mut u = Unit::new_in(&FULLCAR_INFO, ver);
        u.init(t0)?;
        for _ in 0..steps {
            ensure!(u.step(0.01) == OK, "step: {:?}", u.env.since(0));
        }
        let b = u.blob();
        Ok((u, b))
    };
    for (what, patch) in [
        ("t0 sign-flipped", (|x: f64| -x) as fn(f64) -> f64),
        ("t0 NaN", |_| f64::NAN),
        ("t0 inf", |_| f64::INFINITY),
        ("t0 1e300", |_| 1e300),
    ] {
        v.push(Case::new(
            format!("FullCar blob with the grid origin {what} refused"),
            move || {
                let (mut u, mut b) = fullcar_blob(3, 1e6)?;
                // Model snapshot: version, fingerprint length, fingerprint, then t0.
                let m = model_word(&FULLCAR_INFO);
                let k = m + 2 + word(&b, m + 1) as usize;
                ensure!(word(&b, k) == 1e6, "t0 at word {k}: {}", word(&b, k));
                let x = patch(word(&b, k));
                set_word(&mut b, k, x);
                u.expect("deserialize", ERROR, &["rejected"], |u| {
                    u.deserialize(&b).err().unwrap_or(OK)
                })
            },
        ));
    }
    for (what, off, x) in [
        ("speed beyond -277 m/s", 3usize, -300.0),
        ("n_base > n", 5, 1e6),
    ] {
        v.push(Case::new(
            format!("FullCar blob with {what} refused"),
            move || {
                let (mut u, mut b) = fullcar_blob(3, 0.0)?;
                let m = model_word(&FULLCAR_INFO);
                let k = m + 2 + word(&b, m + 1) as usize + off;
                set_word(&mut b, k, x);
                u.expect("deserialize", ERROR, &["rejected"], |u| {
                    u.deserialize(&b).err().unwrap_or(OK)
                })
            },
        ));
    }
    for model in MODELS {
        let model: &'static ModelInfo = model;
        for code in [8.0, 16.0, 32.0, 3.0, 4.5] {
            v.push(Case::new(
                format!(
                    "{} blob with FMI state code {code} refused, instance freeable",
                    model.model_name
                ),
                move || {
                    let mut u = Unit::new_in(model, ver);
                    u.init(0.0)?;
                    ensure!(u.step(0.01) == OK, "step");
                    let mut b = u.blob();
                    set_word(&mut b, 0, code);
                    u.expect("deserialize", ERROR, &["state code"], |u| {
                        u.deserialize(&b).err().unwrap_or(OK)
                    })?;
                    ensure!(u.reset() == OK, "Reset");
                    Ok(())
                },
            ));
        }
        v.push(Case::new(
            format!(
                "{} 9 ms early point at t0 = 1e6 is the FMU's point",
                model.model_name
            ),
            move || {
                let mut u = Unit::new_in(model, ver);
                u.init(1e6)?;
                ensure!(u.step(0.01) == OK, "step");
                u.t -= 0.009;
                ensure!(
                    u.step(0.005) == OK,
                    "early point within tolerance: {:?}",
                    u.errors_since(0)
                );
                u.t += 0.009;
                ensure!(
                    u.step(0.01) == OK,
                    "instance still usable: {:?}",
                    u.errors_since(0)
                );
                u.outputs_finite()
            },
        ));
        v.push(Case::new(
            format!(
                "{} step below the time resolution at t = 1e14 refused",
                model.model_name
            ),
            move || {
                let mut u = Unit::new_in(model, ver);
                u.init(1e14)?;
                u.expect("step", ERROR, &["resolution"], |u| u.step(1e-3))?;
                ensure!(
                    u.step(0.0625) == OK,
                    "a representable step works: {:?}",
                    u.errors_since(0)
                );
                u.outputs_finite()
            },
        ));
    }
    v.push(Case::new(
        "FullCar DoStep of 1e7 s at h = 1 ms refused with the per-call limit",
        move || {
            let mut u = Unit::new_in(fc, ver);
            u.init(0.0)?;
            u.expect(
                "step",
                ERROR,
                &["1e7", "internal steps", &ver.name("DoStep")],
                |u| u.step(1e7),
            )?;
            ensure!(u.step(0.01) == OK, "usable after a refused step");
            Ok(())
        },
    ));
    v.push(Case::new(
        "FullCar: flipped comfort accumulator bits never give inf/NaN with OK",
        move || {
            let (mut u, b) = fullcar_blob(50, 0.0)?;
            let m = model_word(&FULLCAR_INFO);
            for k in (m..b.len() / 8 - 3).step_by(5) {
                for bit in [62, 63] {
                    let mut c = b.clone();
                    flip(&mut c, k, 1 << bit);
                    use_blob(&mut u, &c, 0.01)?;
                }
            }
            Ok(())
        },
    ));
    // Messages.
    v.push(Case::new(
        "FullCar: the real FMI function names in messages",
        move || {
            let mut u = Unit::new_in(fc, ver);
            u.init(0.0)?;
            let set_state = ver.name("SetFMUstate");
            u.expect("SetFMUstate(NULL)", ERROR, &[&set_state], |u| {
                u.set_state(std::ptr::null_mut())
            })?;
            // A bad value reference for each of the eight get/set functions: exactly one message,
            // an error that begins with the function's own C name (neither API has a
            // GetVariable / SetVariable function).
            let bad: Vr = 999_999;
            let text = c"x";
            type Call<'a> = &'a dyn Fn(&Unit) -> c_int;
            let calls: [(&str, Call); 8] = [
                ("GetReal", &|u| u.get_vr(bad).err().unwrap_or(OK)),
                ("GetInteger", &|u| {
                    // SAFETY: one value reference and one slot.
                    unsafe { u.get_int_raw(&bad, 1, &mut 0) }
                }),
                ("GetBoolean", &|u| u.get_bool(&[bad])),
                ("GetString", &|u| u.get_string(&[bad])),
                ("SetReal", &|u| {
                    // SAFETY: one value reference and one value.
                    unsafe { u.set_real_raw(&bad, 1, &0.0) }
                }),
                ("SetInteger", &|u| u.set_int_vr(bad, 0)),
                ("SetBoolean", &|u| u.set_bool(&[bad])),
                ("SetString", &|u| {
                    // SAFETY: one value reference and one C string.
                    unsafe { u.set_string(&[bad], &[text.as_ptr()]) }
                }),
            ];
            for (name, call) in calls {
                let name = ver.name(name);
                let before = u.env.count();
                let s = call(&u);
                let log = u.env.since(before);
                let head = format!("{ERROR}|logStatusError|{name}: ");
                ensure!(
                    s == ERROR && log.len() == 1 && log[0].starts_with(&head),
                    "{name}: status {s}, log {log:?}"
                );
            }
            // The warning path names the function too (a road height under the built-in road).
            let set_real = format!("{}: road.z_", ver.name("SetReal"));
            u.expect("SetReal ignored", WARNING, &[&set_real], |u| {
                u.set("road.z_fl", 0.01)
            })?;
            // And the state table (a step after fmi2Terminate).
            ensure!(u.terminate() == OK, "terminate");
            u.expect(
                "DoStep after Terminate",
                ERROR,
                &[&format!(
                    "|{}: not allowed in state Terminated",
                    ver.name("DoStep")
                )],
                |u| u.step(0.01),
            )?;
            let log = u.env.since(0).join("\n");
            ensure!(
                !log.contains("GetVariable")
                    && !log.contains("SetVariable")
                    && !log.contains("FmuState"),
                "{log}"
            );
            Ok(())
        },
    ));
    v.push(Case::new(
        "FullCar: a warning is its own fmi2Warning message naming the function; an external seat is a note, no warning",
        move || {
            let mut u = Unit::new_in(fc, ver);
            // The paper's coarse step (too coarse for the comfort meter) warns; an external seat
            // (FullCar's comfort outputs stay 0, documented) is a note at OK, not a warning.
            ensure!(u.set("solver.step", 0.08825) == OK, "solver.step");
            ensure!(u.set_int("seat.coupling", 1) == OK, "seat.coupling");
            u.enter(0.0)?;
            let before = u.env.count();
            let s = u.exit();
            let log = u.env.since(before);
            let head = format!(
                "{WARNING}|logStatusWarning|{}: ",
                ver.name("ExitInitializationMode")
            );
            let ok = s == WARNING
                && log.len() == 1
                && log.iter().all(|m| m.starts_with(&head))
                && log[0].contains("solver.step = 0.08825");
            ensure!(ok, "status {s}, log {log:?}");
            // Taken once: the first step does not repeat them.
            let before = u.env.count();
            let s = u.step(0.01);
            ensure!(
                s == OK && u.env.since(before).is_empty(),
                "step: {s}, {:?}",
                u.env.since(before)
            );
            Ok(())
        },
    ));
    v.push(Case::new(
        "Seat: a capability declared false is refused by name",
        move || {
            let mut u = Unit::new_in(&SEAT_INFO, ver);
            u.init(0.0)?;
            let vr = SEAT_INFO
                .variables
                .iter()
                .find(|v| v.causality == Causality::Input && v.ty == VarType::Real)
                .ok_or("Seat has a Real input")?
                .vr;
            if ver == Version::V2 {
                // FMI 3.0 has no input derivatives: the directional derivative alone below.
                u.expect(
                    "SetRealInputDerivatives",
                    ERROR,
                    &["|fmi2SetRealInputDerivatives: not provided by Seat (canInterpolateInputs = false"],
                    // SAFETY: one value reference, order and value each.
                    |u| unsafe { (u.api.set_input_derivatives)(u.c, &vr, 1, &1, &0.0) },
                )?;
            }
            // FMI 3.0 spells the attribute in the plural (providesDirectionalDerivatives).
            let head = format!(
                "|{}: not provided by Seat (providesDirectionalDerivative{} = false",
                ver.name("GetDirectionalDerivative"),
                if ver == Version::V3 { "s" } else { "" }
            );
            u.expect(
                "GetDirectionalDerivative",
                ERROR,
                &[&head],
                // SAFETY: no unknowns or knowns: nothing is read or written.
                |u| unsafe {
                    u.directional_raw(null(), 0, null(), 0, null(), std::ptr::null_mut())
                },
            )?;
            Ok(())
        },
    ));
    v.push(Case::new(
        "FullCar: central differences above the limit offer a possible range",
        move || {
            let mut u = Unit::new_in(fc, ver);
            u.set_int("solver", 2);
            for (n, x) in [
                ("wheel.m", 0.1),
                ("front.k_tire", 1e9),
                ("rear.k_tire", 1e9),
                ("front.c_tire", 1e7),
                ("rear.c_tire", 1e7),
            ] {
                ensure!(u.set(n, x) == OK, "{n}");
            }
            u.enter(0.0)?;
            u.expect(
                "exit",
                ERROR,
                &["stability limit", "allowed: 1e-6 s <= solver.step <= 1.99"],
                |u| u.exit(),
            )
        },
    ));
    v.push(Case::new(
        "Non-UTF-8 instance name and string value are named",
        move || {
            let env = Env::new();
            let g = CString::new(ver.token(&FULLCAR_INFO)).unwrap();
            let name = b"car\xff\0";
            // SAFETY: NUL-terminated bytes, valid token, callbacks in env.
            let c = unsafe { instantiate_raw(ver, name.as_ptr().cast(), g.as_ptr(), null(), &env) };
            let log = env.since(0).join(" ");
            ensure!(
                c.is_null() && log.contains("not UTF-8") && !log.contains("NULL or empty"),
                "{log}"
            );
            let u = Unit::new_in(fc, ver);
            let bad = b"x\xfe\0";
            let p = bad.as_ptr().cast::<std::ffi::c_char>();
            // SAFETY: one vr, one C string.
            let s = unsafe { u.set_string(&[7], &[p]) };
            let log = u.env.since(0).join(" ");
            // No model has a String variable: FMI 2.0 reads the text first (and names it), FMI
            // 3.0 checks the type first and names that.
            let reason = match ver {
                Version::V2 => "not UTF-8",
                Version::V3 => "no String variable",
            };
            ensure!(
                s == ERROR && log.contains(reason) && log.contains("value reference 7"),
                "{s} {log}"
            );
            Ok(())
        },
    ));
    v
}

/// Bad values of every settable Real of every model: outside the table's [min, max] (or not
/// finite) refused at the set call with the variable, the value and the range; the bounds
/// themselves accepted. One case per variable.
pub fn range_cases(ver: Version) -> Vec<Case> {
    let mut v = Vec::new();
    for model in MODELS {
        let model: &'static ModelInfo = model;
        for var in model
            .variables
            .iter()
            .filter(|v| v.ty == VarType::Real && v.causality == Causality::Parameter)
        {
            v.push(Case::new(
                format!("{} {} bounds", model.model_name, var.name),
                move || {
                    let mut u = Unit::new_in(model, ver);
                    u.enter(0.0)?;
                    let mut probes = vec![
                        (f64::NAN, false),
                        (f64::INFINITY, false),
                        (1e300, var.max.is_none()),
                        (-1e300, var.min.is_none()),
                    ];
                    for b in [var.min, var.max].into_iter().flatten() {
                        probes.push((b, true));
                    }
                    if let Some(lo) = var.min {
                        probes.push((lo - lo.abs().max(1e-300) * 1e-6, false));
                    }
                    if let Some(hi) = var.max {
                        probes.push((hi + hi.abs().max(1e-300) * 1e-6, false));
                    }
                    for (x, ok) in probes {
                        let xs = Num(x).to_string();
                        if ok {
                            ensure!(
                                u.set(var.name, x) == OK,
                                "{} = {xs} refused: {:?}",
                                var.name,
                                u.errors_since(0)
                            );
                        } else {
                            u.expect(
                                &format!("{} = {xs}", var.name),
                                ERROR,
                                &[var.name, &xs],
                                |u| u.set(var.name, x),
                            )?;
                        }
                    }
                    Ok(())
                },
            ));
        }
    }
    v
}

/// Extreme and in-range values of every Real parameter, per model (and per solver for the
/// FullCar): set, initialize, step, read, save and restore; every call returns within the
/// deadline and an fmi2OK step has finite outputs.
pub fn sweep_cases(ver: Version, values: &[f64]) -> Vec<Case> {
    let mut v = Vec::new();
    for model in MODELS {
        let model: &'static ModelInfo = model;
        let solvers: &[i32] = if model.model_name == "FullCar" {
            &[1, 2, 3]
        } else {
            &[0]
        };
        for var in model.variables.iter().filter(|v| {
            v.ty == VarType::Real
                && v.causality != Causality::Output
                && v.causality != Causality::CalculatedParameter
        }) {
            for &x in values {
                for &solver in solvers {
                    v.push(Case::new(
                        format!(
                            "{} solver {solver} {} = {}",
                            model.model_name,
                            var.name,
                            Num(x)
                        ),
                        move || {
                            let mut u = Unit::new_in(model, ver);
                            if solver > 0 {
                                u.set_int("solver", solver);
                            }
                            let _ = u.set(var.name, x);
                            u.enter(0.0)?;
                            let _ = u.outputs();
                            if u.exit() != OK {
                                return Ok(());
                            }
                            let _ = u.set(var.name, x);
                            for h in [0.01, 0.013] {
                                if u.step(h) == OK {
                                    u.outputs_finite()?;
                                }
                            }
                            let b = u.blob();
                            use_blob(&mut u, &b, 0.01)
                        },
                    ));
                }
            }
        }
    }
    v
}

/// A model's blob mutated field by field (each word replaced by special values) and bit by bit
/// (`bits` of every word), each mutation deserialized, set and stepped. Words are grouped so that a
/// case stays short.
///
/// `stride` > 1 samples every stride-th word of a model whose blob has more than 200 words (the
/// FullCar's: its header and its first 64 dynamic words are always all taken).
pub fn blob_cases(ver: Version, bits: &[u32], words_per_case: usize, stride: usize) -> Vec<Case> {
    let mut v = Vec::new();
    for model in MODELS {
        let model: &'static ModelInfo = model;
        let n = {
            let mut u = Unit::new_in(model, ver);
            u.init(0.0).expect("init");
            u.blob().len() / 8 - 3
        };
        let bits = bits.to_vec();
        let m = model_word(model);
        let words: Vec<usize> = (0..n)
            .filter(|&k| n <= 200 || k < m + 64 || k % stride.max(1) == 0)
            .collect();
        for chunk in words.chunks(words_per_case) {
            let chunk = chunk.to_vec();
            let (first, last) = (chunk[0], chunk[chunk.len() - 1]);
            let bits = bits.clone();
            v.push(Case::new(
                format!("{} blob words {first}..={last}", model.model_name),
                move || {
                    let mut u = Unit::new_in(model, ver);
                    u.init(0.0)?;
                    for _ in 0..5 {
                        ensure!(u.step(0.01) == OK, "step");
                    }
                    let b = u.blob();
                    for &k in &chunk {
                        let x = word(&b, k);
                        let mut patches = vec![
                            f64::NAN,
                            f64::INFINITY,
                            -x,
                            2.0 * x,
                            x * 2f64.powi(40),
                            x * 2f64.powi(-40),
                            1e300,
                            0.0,
                            x + 1.0,
                            8.0,
                        ];
                        patches.extend(
                            bits.iter()
                                .map(|&bit| f64::from_bits(x.to_bits() ^ (1u64 << bit))),
                        );
                        for p in patches {
                            let mut c = b.clone();
                            set_word(&mut c, k, p);
                            use_blob(&mut u, &c, 0.01)
                                .map_err(|e| format!("word {k} = {}: {e}", Num(p)))?;
                        }
                    }
                    Ok(())
                },
            ));
        }
    }
    v
}
