//! The FMI 3.0 functions through the C ABI, loaded with dlopen like a host: every symbol of the
//! standard's fmi3Functions.h resolves, the header compiles after it, FullCar's Co-Simulation
//! outputs are bit-identical to the same run through the FMI 2.0 functions, arrays and time,
//! FMU states across instances, a Model Exchange lifecycle, adjoint = transpose of directional,
//! bad calls named in the log, and NULL / foreign / FMI 2.0 instance pointers refused by every
//! function.
#![allow(clippy::missing_safety_doc)]

mod fmi_support;
use fullcar::fmi::schema::Causality;
use fullcar::fmi::{vr as table_vr, FULLCAR_INFO};
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

type Inst = *mut c_void;
type LogCb = unsafe extern "C" fn(*mut c_void, c_int, *const c_char, *const c_char);

const OK: c_int = 0;
const ERROR: c_int = 3;

fn c_code() -> Option<PathBuf> {
    let lib = Path::new(env!("CARGO_MANIFEST_DIR")).join(".venv/lib");
    std::fs::read_dir(lib)
        .ok()?
        .flatten()
        .map(|e| e.path().join("site-packages/fmpy/c-code"))
        .find(|p| p.join("fmi3Functions.h").exists())
}

/// The function names of the standard's fmi3Functions.h (fmpy's copy).
fn standard_names() -> Option<Vec<String>> {
    let h = std::fs::read_to_string(c_code()?.join("fmi3Functions.h")).ok()?;
    Some(
        h.lines()
            .filter_map(|l| l.trim().strip_prefix("FMI3_Export "))
            .filter_map(|l| l.split_whitespace().nth(1))
            .map(|n| n.trim_end_matches(';').to_string())
            .collect(),
    )
}

fn no_headers() {
    assert!(
        std::env::var_os("CI").is_none(),
        "fmpy's fmi3 headers are missing: run scripts/setup_python.sh"
    );
    eprintln!("SKIPPED: no fmi3 headers (run scripts/setup_python.sh)");
}

struct Lib(libloading::Library);

impl Lib {
    fn load() -> Self {
        // SAFETY: loading our own library; its initialisers are Rust's (none with side effects).
        Self(unsafe { libloading::Library::new(fmi_support::lib_path()) }.expect("dlopen"))
    }
    /// The function `name` as type `T` (a fn pointer of its fmi3FunctionTypes.h signature).
    fn f<T: Copy>(&self, name: &str) -> T {
        // SAFETY: the caller names the symbol's C signature as T.
        unsafe {
            *self
                .0
                .get::<T>(name.as_bytes())
                .unwrap_or_else(|_| panic!("{name}"))
        }
    }
}

struct Log(Mutex<Vec<String>>);

unsafe extern "C" fn log_cb(
    env: *mut c_void,
    status: c_int,
    cat: *const c_char,
    msg: *const c_char,
) {
    // SAFETY: env is the &Log given at instantiation; the strings are valid C strings.
    let (log, c, m) = unsafe {
        (
            &*(env as *const Log),
            CStr::from_ptr(cat).to_string_lossy(),
            CStr::from_ptr(msg).to_string_lossy(),
        )
    };
    log.0.lock().unwrap().push(format!("{status}|{c}|{m}"));
}

struct I<'a> {
    lib: &'a Lib,
    c: Inst,
    log: Box<Log>,
}

type InstCs = unsafe extern "C" fn(
    *const c_char,
    *const c_char,
    *const c_char,
    bool,
    bool,
    bool,
    bool,
    *const u32,
    usize,
    *mut c_void,
    Option<LogCb>,
    *const c_void,
) -> Inst;
type InstMe = unsafe extern "C" fn(
    *const c_char,
    *const c_char,
    *const c_char,
    bool,
    bool,
    *mut c_void,
    Option<LogCb>,
) -> Inst;
type F0 = unsafe extern "C" fn(Inst) -> c_int;
type GetF64 = unsafe extern "C" fn(Inst, *const u32, usize, *mut f64, usize) -> c_int;
type SetF64 = unsafe extern "C" fn(Inst, *const u32, usize, *const f64, usize) -> c_int;
type Deriv = unsafe extern "C" fn(
    Inst,
    *const u32,
    usize,
    *const u32,
    usize,
    *const f64,
    usize,
    *mut f64,
    usize,
) -> c_int;

fn token() -> String {
    FULLCAR_INFO.instantiation_token()
}

fn instantiate<'a>(lib: &'a Lib, me: bool, token: &str) -> Result<I<'a>, Box<Log>> {
    let log = Box::new(Log(Mutex::new(Vec::new())));
    let env = &*log as *const Log as *mut c_void;
    let (n, t) = (CString::new("car").unwrap(), CString::new(token).unwrap());
    // A native path, as FMI 3.0 passes it (not a URI).
    let res = CString::new("/tmp/fullcar resources/").unwrap();
    // SAFETY: valid C strings, a logger whose environment outlives the instance.
    let c = unsafe {
        if me {
            lib.f::<InstMe>("fmi3InstantiateModelExchange")(
                n.as_ptr(),
                t.as_ptr(),
                res.as_ptr(),
                false,
                false,
                env,
                Some(log_cb),
            )
        } else {
            lib.f::<InstCs>("fmi3InstantiateCoSimulation")(
                n.as_ptr(),
                t.as_ptr(),
                res.as_ptr(),
                false,
                false,
                true,
                true,
                std::ptr::null(),
                0,
                env,
                Some(log_cb),
                std::ptr::null(),
            )
        }
    };
    if c.is_null() {
        Err(log)
    } else {
        Ok(I { lib, c, log })
    }
}

impl I<'_> {
    fn messages(&self) -> Vec<String> {
        self.log.0.lock().unwrap().clone()
    }
    fn last_error(&self) -> String {
        self.messages()
            .into_iter()
            .rev()
            .find(|m| m.starts_with("3|"))
            .unwrap_or_default()
    }
    fn call0(&self, name: &str) -> c_int {
        // SAFETY: a live instance; the function takes only the instance.
        unsafe { self.lib.f::<F0>(name)(self.c) }
    }
    fn enter(&self, start: f64, stop: Option<f64>) -> c_int {
        type F = unsafe extern "C" fn(Inst, bool, f64, f64, bool, f64) -> c_int;
        // SAFETY: a live instance.
        unsafe {
            self.lib.f::<F>("fmi3EnterInitializationMode")(
                self.c,
                false,
                0.0,
                start,
                stop.is_some(),
                stop.unwrap_or(0.0),
            )
        }
    }
    fn init(&self) {
        assert_eq!(self.enter(0.0, None), OK, "{:?}", self.messages());
        assert_eq!(
            self.call0("fmi3ExitInitializationMode"),
            OK,
            "{:?}",
            self.messages()
        );
    }
    fn get(&self, vrs: &[u32], n: usize) -> Result<Vec<f64>, c_int> {
        let mut out = vec![f64::NAN; n];
        // SAFETY: the arrays have the lengths given.
        let s = unsafe {
            self.lib.f::<GetF64>("fmi3GetFloat64")(
                self.c,
                vrs.as_ptr(),
                vrs.len(),
                out.as_mut_ptr(),
                n,
            )
        };
        if s == OK {
            Ok(out)
        } else {
            Err(s)
        }
    }
    fn set(&self, vrs: &[u32], v: &[f64]) -> c_int {
        // SAFETY: the arrays have the lengths given.
        unsafe {
            self.lib.f::<SetF64>("fmi3SetFloat64")(
                self.c,
                vrs.as_ptr(),
                vrs.len(),
                v.as_ptr(),
                v.len(),
            )
        }
    }
    /// fmi3DoStep; the flags and lastSuccessfulTime it reports.
    fn step(&self, t: f64, h: f64) -> (c_int, [bool; 3], f64) {
        type F = unsafe extern "C" fn(
            Inst,
            f64,
            f64,
            bool,
            *mut bool,
            *mut bool,
            *mut bool,
            *mut f64,
        ) -> c_int;
        let (mut a, mut b, mut c, mut last) = (true, true, true, f64::NAN);
        // SAFETY: a live instance and four writable values.
        let s = unsafe {
            self.lib.f::<F>("fmi3DoStep")(self.c, t, h, false, &mut a, &mut b, &mut c, &mut last)
        };
        (s, [a, b, c], last)
    }
    fn get_state(&self) -> *mut c_void {
        type F = unsafe extern "C" fn(Inst, *mut *mut c_void) -> c_int;
        let mut s = std::ptr::null_mut();
        // SAFETY: a live instance and a writable slot.
        assert_eq!(
            unsafe { self.lib.f::<F>("fmi3GetFMUState")(self.c, &mut s) },
            OK
        );
        s
    }
    fn set_state(&self, s: *mut c_void) -> c_int {
        type F = unsafe extern "C" fn(Inst, *mut c_void) -> c_int;
        // SAFETY: a live instance and a state it returned.
        unsafe { self.lib.f::<F>("fmi3SetFMUState")(self.c, s) }
    }
    fn free_state(&self, mut s: *mut c_void) {
        type F = unsafe extern "C" fn(Inst, *mut *mut c_void) -> c_int;
        // SAFETY: a live instance and a state it returned.
        assert_eq!(
            unsafe { self.lib.f::<F>("fmi3FreeFMUState")(self.c, &mut s) },
            OK
        );
        assert!(s.is_null());
    }
    fn serialize(&self, s: *mut c_void) -> Vec<u8> {
        type Size = unsafe extern "C" fn(Inst, *mut c_void, *mut usize) -> c_int;
        type Ser = unsafe extern "C" fn(Inst, *mut c_void, *mut u8, usize) -> c_int;
        let mut n = 0;
        // SAFETY: a live instance and state, writable outputs of the sizes given.
        unsafe {
            assert_eq!(
                self.lib.f::<Size>("fmi3SerializedFMUStateSize")(self.c, s, &mut n),
                OK
            );
            let mut b = vec![0u8; n];
            assert_eq!(
                self.lib.f::<Ser>("fmi3SerializeFMUState")(self.c, s, b.as_mut_ptr(), n),
                OK
            );
            b
        }
    }
    fn deserialize(&self, b: &[u8]) -> *mut c_void {
        type F = unsafe extern "C" fn(Inst, *const u8, usize, *mut *mut c_void) -> c_int;
        let mut s = std::ptr::null_mut();
        // SAFETY: a live instance, b.len() bytes and a writable slot.
        let r = unsafe {
            self.lib.f::<F>("fmi3DeserializeFMUState")(self.c, b.as_ptr(), b.len(), &mut s)
        };
        assert_eq!(r, OK, "{:?}", self.messages());
        s
    }
    fn derivative(
        &self,
        name: &str,
        u: &[u32],
        k: &[u32],
        seed: &[f64],
        n_out: usize,
    ) -> Result<Vec<f64>, c_int> {
        let mut out = vec![f64::NAN; n_out];
        // SAFETY: the arrays have the lengths given.
        let s = unsafe {
            self.lib.f::<Deriv>(name)(
                self.c,
                u.as_ptr(),
                u.len(),
                k.as_ptr(),
                k.len(),
                seed.as_ptr(),
                seed.len(),
                out.as_mut_ptr(),
                n_out,
            )
        };
        if s == OK {
            Ok(out)
        } else {
            Err(s)
        }
    }
}

impl Drop for I<'_> {
    fn drop(&mut self) {
        type F = unsafe extern "C" fn(Inst);
        // SAFETY: a live instance, freed once.
        unsafe { self.lib.f::<F>("fmi3FreeInstance")(self.c) }
    }
}

fn vr(name: &str) -> u32 {
    fmi_support::vr(name)
}

/// Every Real output, as scalars (FMI 2.0 and 3.0 share the numbers).
fn outputs() -> Vec<u32> {
    fmi_support::outputs()
}

#[test]
fn every_symbol_of_fmi3functions_h_resolves() {
    let Some(names) = standard_names() else {
        return no_headers();
    };
    assert!(names.len() > 70, "{names:?}");
    let lib = Lib::load();
    for n in &names {
        // SAFETY: only resolving the symbol.
        assert!(
            unsafe { lib.0.get::<*const c_void>(n.as_bytes()) }.is_ok(),
            "{n} not exported"
        );
    }
    type V = unsafe extern "C" fn() -> *const c_char;
    // SAFETY: fmi3GetVersion returns a static C string.
    let v = unsafe { CStr::from_ptr(lib.f::<V>("fmi3GetVersion")()) };
    assert_eq!(v.to_str().unwrap(), "3.0");
}

/// The committed header compiles after the standard's fmi3Functions.h (its declarations agree
/// with the standard's function types, or cc refuses the redeclaration).
#[test]
fn header_compiles_after_fmi3functions_h() {
    let Some(headers) = c_code() else {
        return no_headers();
    };
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = std::env::temp_dir().join(format!("fullcar_fmi3_h_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let src = dir.join("t.c");
    std::fs::write(&src, "#include \"fmi3Functions.h\"\n#include \"fullcar_fmi3.h\"\nint main(void) { return fmi3GetVersion() == 0; }\n").unwrap();
    let out = std::process::Command::new("cc")
        .args(["-std=c99", "-Wall", "-Wextra", "-Werror", "-c", "-o"])
        .arg(dir.join("t.o"))
        .arg("-I")
        .arg(&headers)
        .arg("-I")
        .arg(root.join("include"))
        .arg(&src)
        .output()
        .expect("run cc");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// The same Co-Simulation run through fmi3 and fmi2: every output after every step bit-equal
/// (one instance type behind both), and fmi3DoStep's flags false with lastSuccessfulTime the
/// end of the step.
#[test]
fn cs_outputs_are_bit_identical_to_fmi2() {
    let lib = Lib::load();
    let i3 =
        instantiate(&lib, false, &token()).unwrap_or_else(|l| panic!("{:?}", l.0.lock().unwrap()));
    let fmi2 = fmi_support::Fmi::load();
    let i2 = fmi2.instantiate("car2");
    let outs = outputs();
    let speed = vr("speed");
    assert_eq!(i3.set(&[speed], &[25.0]), OK);
    assert_eq!(i2.set_real(&[speed], &[25.0]), OK);
    assert_eq!(i3.enter(0.0, Some(2.0)), OK, "{:?}", i3.messages());
    assert_eq!(
        i3.call0("fmi3ExitInitializationMode"),
        OK,
        "{:?}",
        i3.messages()
    );
    assert_eq!(i2.setup(0.0, Some(2.0)), OK);
    assert_eq!(i2.enter(), OK);
    assert_eq!(i2.exit(), OK);
    let h = 0.01;
    let mut moved = false;
    for k in 0..100 {
        let t = k as f64 * h;
        let (s, flags, last) = i3.step(t, h);
        // fmi3Warning where the tire lifts off at this speed, the same as fmi2's.
        assert!(s == OK || s == 1, "{:?}", i3.messages());
        assert_eq!(flags, [false; 3]);
        assert_eq!(last, t + h);
        assert_eq!(i2.do_step(t, h), s);
        let (a, b) = (
            i3.get(&outs, outs.len()).unwrap(),
            i2.get_real(&outs).unwrap(),
        );
        assert_eq!(
            a.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
            b.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
            "step {k}"
        );
        moved |= a.iter().any(|&x| x != 0.0);
        assert_eq!(i3.get(&[0], 1).unwrap(), vec![t + h], "time is vr 0");
    }
    assert!(moved, "the built-in road moves the car");
    // Output derivatives: the same numbers and status as fmi2GetRealOutputDerivatives.
    type OD = unsafe extern "C" fn(Inst, *const u32, usize, *const i32, *mut f64, usize) -> c_int;
    let orders = vec![1; outs.len()];
    let mut d3 = vec![f64::NAN; outs.len()];
    // SAFETY: a live instance and arrays of the lengths given.
    let s3 = unsafe {
        lib.f::<OD>("fmi3GetOutputDerivatives")(
            i3.c,
            outs.as_ptr(),
            outs.len(),
            orders.as_ptr(),
            d3.as_mut_ptr(),
            outs.len(),
        )
    };
    let (s2, d2) = i2.output_derivatives_status(&outs, &orders);
    assert_eq!(s3, s2, "{:?}", i3.messages());
    assert_eq!(
        d3.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
        d2.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
    );
    // An array output counts its elements; its one order applies to each.
    let wz = FULLCAR_INFO
        .arrays
        .iter()
        .find(|a| a.name == "wheel.z")
        .unwrap();
    let els: Vec<u32> = FULLCAR_INFO.elements(wz).iter().map(|v| v.vr).collect();
    let mut da = vec![f64::NAN; 4];
    // SAFETY: as above.
    let sa = unsafe {
        lib.f::<OD>("fmi3GetOutputDerivatives")(
            i3.c,
            [wz.vr].as_ptr(),
            1,
            [1].as_ptr(),
            da.as_mut_ptr(),
            4,
        )
    };
    let (se, de) = i2.output_derivatives_status(&els, &[1; 4]);
    assert_eq!((sa, da), (se, de), "{:?}", i3.messages());
    assert_eq!(i3.call0("fmi3Terminate"), OK);
    assert!(
        i3.get(&outs, outs.len()).is_ok(),
        "readable after fmi3Terminate"
    );
}

/// An array reads as its elements in order and sets them; nValues counts elements; time is
/// readable and not settable.
#[test]
fn arrays_and_time() {
    let lib = Lib::load();
    let i = instantiate(&lib, false, &token()).unwrap_or_else(|_| panic!());
    let road = FULLCAR_INFO
        .arrays
        .iter()
        .find(|a| a.name == "road.z")
        .unwrap();
    let els: Vec<u32> = FULLCAR_INFO.elements(road).iter().map(|v| v.vr).collect();
    assert_eq!(
        i.set(&[vr("road.source")], &[0.0]),
        ERROR,
        "road.source is an Int32"
    );
    assert!(
        i.last_error().contains("road.source") && i.last_error().contains("Int32"),
        "{}",
        i.last_error()
    );
    type SetI32 = unsafe extern "C" fn(Inst, *const u32, usize, *const i32, usize) -> c_int;
    // SAFETY: a live instance and arrays of the lengths given.
    let s = unsafe {
        lib.f::<SetI32>("fmi3SetInt32")(i.c, [vr("road.source")].as_ptr(), 1, [0].as_ptr(), 1)
    };
    assert_eq!(s, OK, "{:?}", i.messages());
    assert_eq!(
        i.set(&[road.vr], &[0.01, 0.02, 0.03, 0.04]),
        OK,
        "{:?}",
        i.messages()
    );
    assert_eq!(i.enter(0.0, None), OK);
    assert_eq!(i.get(&els, 4).unwrap(), vec![0.01, 0.02, 0.03, 0.04]);
    assert_eq!(
        i.get(&[road.vr, 0], 5).unwrap(),
        vec![0.01, 0.02, 0.03, 0.04, 0.0]
    );
    // nValues must count the elements.
    assert_eq!(i.get(&[road.vr], 1), Err(ERROR));
    let e = i.last_error();
    assert!(
        e.contains("fmi3GetFloat64") && e.contains("nValues = 1") && e.contains("hold 4"),
        "{e}"
    );
    assert_eq!(i.set(&[road.vr], &[0.0; 3]), ERROR);
    assert_eq!(
        i.get(&els, 4).unwrap(),
        vec![0.01, 0.02, 0.03, 0.04],
        "unchanged"
    );
    assert_eq!(i.call0("fmi3ExitInitializationMode"), OK);
    let outs: Vec<u32> = FULLCAR_INFO
        .arrays
        .iter()
        .filter(|a| FULLCAR_INFO.elements(a)[0].causality == Causality::Output)
        .map(|a| a.vr)
        .collect();
    assert!(!outs.is_empty());
    assert_eq!(i.step(0.0, 0.05).0, OK);
    for a in outs {
        let arr = FULLCAR_INFO.array(a).unwrap();
        let e: Vec<u32> = FULLCAR_INFO.elements(arr).iter().map(|v| v.vr).collect();
        assert_eq!(
            i.get(&[a], e.len()).unwrap(),
            i.get(&e, e.len()).unwrap(),
            "{}",
            arr.name
        );
    }
    assert_eq!(i.get(&[0], 1).unwrap(), vec![0.05]);
    assert_eq!(i.set(&[0], &[1.0]), ERROR);
    assert!(
        i.last_error().contains("time (value reference 0)"),
        "{}",
        i.last_error()
    );
}

/// A state saved in one instance and restored (through its byte form) in another continues
/// bit-identically; restoring in the first replays its own run bit-identically.
#[test]
fn fmu_states_are_bit_exact_across_instances() {
    let lib = Lib::load();
    let a = instantiate(&lib, false, &token()).unwrap_or_else(|_| panic!());
    let b = instantiate(&lib, false, &token()).unwrap_or_else(|_| panic!());
    a.init();
    b.init();
    let outs = outputs();
    let h = 0.01;
    for k in 0..20 {
        assert_eq!(a.step(k as f64 * h, h).0, OK);
    }
    let s = a.get_state();
    let bytes = a.serialize(s);
    let run = |i: &I, from: usize| -> Vec<u64> {
        (from..from + 20)
            .flat_map(|k| {
                assert_eq!(i.step(k as f64 * h, h).0, OK, "{:?}", i.messages());
                i.get(&outs, outs.len()).unwrap()
            })
            .map(f64::to_bits)
            .collect()
    };
    let first = run(&a, 20);
    assert_eq!(a.set_state(s), OK);
    assert_eq!(run(&a, 20), first, "restored in the same instance");
    let sb = b.deserialize(&bytes);
    assert_eq!(b.set_state(sb), OK, "{:?}", b.messages());
    assert_eq!(b.get(&[0], 1).unwrap(), vec![20.0 * h]);
    assert_eq!(run(&b, 20), first, "restored in another instance");
    a.free_state(s);
    b.free_state(sb);
}

/// FullCar as an FMI 3.0 Model Exchange FMU: Event Mode after initialization, no discrete
/// update needed, continuous-time integration with the state and derivative functions.
#[test]
fn model_exchange_lifecycle() {
    let lib = Lib::load();
    let i =
        instantiate(&lib, true, &token()).unwrap_or_else(|l| panic!("{:?}", l.0.lock().unwrap()));
    type N = unsafe extern "C" fn(Inst, *mut usize) -> c_int;
    type X = unsafe extern "C" fn(Inst, *mut f64, usize) -> c_int;
    type SX = unsafe extern "C" fn(Inst, *const f64, usize) -> c_int;
    type T = unsafe extern "C" fn(Inst, f64) -> c_int;
    type U = unsafe extern "C" fn(
        Inst,
        *mut bool,
        *mut bool,
        *mut bool,
        *mut bool,
        *mut bool,
        *mut f64,
    ) -> c_int;
    type C = unsafe extern "C" fn(Inst, bool, *mut bool, *mut bool) -> c_int;
    let (mut nx, mut ni) = (0usize, 7usize);
    // SAFETY: a live instance and writable outputs of the lengths given throughout.
    unsafe {
        assert_eq!(
            lib.f::<N>("fmi3GetNumberOfContinuousStates")(i.c, &mut nx),
            OK
        );
        assert_eq!(
            lib.f::<N>("fmi3GetNumberOfEventIndicators")(i.c, &mut ni),
            OK
        );
    }
    assert!(nx > 8, "{nx}");
    assert_eq!(ni, fullcar::sim::continuous::elements::N_ELEMENT_INDICATORS);
    i.init();
    let mut flags = [true; 5];
    let mut next = f64::NAN;
    // SAFETY: as above.
    unsafe {
        let [a, b, c, d, e] = &mut flags;
        assert_eq!(
            lib.f::<U>("fmi3UpdateDiscreteStates")(i.c, a, b, c, d, e, &mut next),
            OK,
            "{:?}",
            i.messages()
        );
    }
    assert_eq!(flags, [false; 5]);
    assert_eq!(i.call0("fmi3EnterContinuousTimeMode"), OK);
    let mut x = vec![0.0; nx];
    let mut dx = vec![0.0; nx];
    let h = 1e-3;
    for k in 0..50 {
        let t = k as f64 * h;
        // SAFETY: as above.
        unsafe {
            assert_eq!(lib.f::<T>("fmi3SetTime")(i.c, t), OK);
            assert_eq!(
                lib.f::<X>("fmi3GetContinuousStates")(i.c, x.as_mut_ptr(), nx),
                OK
            );
            assert_eq!(
                lib.f::<X>("fmi3GetContinuousStateDerivatives")(i.c, dx.as_mut_ptr(), nx),
                OK,
                "{:?}",
                i.messages()
            );
            for (xi, di) in x.iter_mut().zip(&dx) {
                *xi += h * di;
            }
            assert_eq!(lib.f::<T>("fmi3SetTime")(i.c, t + h), OK);
            assert_eq!(
                lib.f::<SX>("fmi3SetContinuousStates")(i.c, x.as_ptr(), nx),
                OK
            );
            let (mut e, mut s) = (true, true);
            assert_eq!(
                lib.f::<C>("fmi3CompletedIntegratorStep")(i.c, true, &mut e, &mut s),
                OK
            );
            assert!(!e && !s);
        }
    }
    let states: Vec<u32> = (0..nx).map(table_vr::state).collect();
    assert_eq!(
        i.get(&states, nx).unwrap(),
        x,
        "the states read back by value reference"
    );
    assert_eq!(i.get(&[0], 1).unwrap(), vec![50.0 * h]);
    assert!(
        x.iter().all(|v| v.is_finite()) && x.iter().any(|&v| v != 0.0),
        "{x:?}"
    );
    // The wrong number of states is refused, naming both.
    // SAFETY: as above.
    assert_eq!(
        unsafe { lib.f::<X>("fmi3GetContinuousStates")(i.c, x.as_mut_ptr(), nx - 1) },
        ERROR
    );
    assert!(
        i.last_error().contains(&format!("{}", nx - 1)),
        "{}",
        i.last_error()
    );
    // Co-Simulation functions are refused by the state table.
    assert_eq!(i.step(0.05, h).0, ERROR);
    assert!(
        i.last_error().contains("ContinuousTimeMode"),
        "{}",
        i.last_error()
    );
    // An FMU state of the Model Exchange instance restores states and time bit-exactly.
    let saved = i.get_state();
    let at_save = i.get(&states, nx).unwrap();
    // SAFETY: as above.
    unsafe {
        assert_eq!(lib.f::<T>("fmi3SetTime")(i.c, 1.0), OK);
        assert_eq!(
            lib.f::<SX>("fmi3SetContinuousStates")(i.c, vec![0.0; nx].as_ptr(), nx),
            OK
        );
    }
    assert_eq!(i.set_state(saved), OK);
    assert_eq!(i.get(&states, nx).unwrap(), at_save);
    assert_eq!(i.get(&[0], 1).unwrap(), vec![50.0 * h]);
    i.free_state(saved);
    assert_eq!(i.call0("fmi3EnterEventMode"), OK);
    assert_eq!(i.call0("fmi3Terminate"), OK);
}

/// fmi3GetAdjointDerivative is the transpose of fmi3GetDirectionalDerivative: with unit seeds
/// each entry of one equals the mirrored entry of the other, and for a general seed the adjoint
/// equals J^T * seed (FMI 3.0.1 section 2.2.12).
#[test]
fn adjoint_is_the_transpose_of_directional() {
    let lib = Lib::load();
    let i = instantiate(&lib, true, &token()).unwrap_or_else(|_| panic!());
    i.init();
    assert_eq!(i.call0("fmi3EnterContinuousTimeMode"), OK);
    let nx = fullcar::sim::continuous::N_STATES;
    let unknowns: Vec<u32> = (0..nx).map(table_vr::derivative).collect();
    let mut knowns: Vec<u32> = (0..nx).map(table_vr::state).collect();
    let road = FULLCAR_INFO
        .arrays
        .iter()
        .find(|a| a.name == "road.z")
        .unwrap();
    knowns.push(road.vr); // an array known: four values
    let nk = nx + 4;
    // J column by column from the directional derivative.
    let mut j = vec![vec![0.0; nk]; nx];
    for k in 0..nk {
        let mut seed = vec![0.0; nk];
        seed[k] = 1.0;
        let col = i
            .derivative(
                "fmi3GetDirectionalDerivative",
                &unknowns,
                &knowns,
                &seed,
                nx,
            )
            .unwrap_or_else(|_| panic!("{:?}", i.messages()));
        for u in 0..nx {
            j[u][k] = col[u];
        }
    }
    assert!(j.iter().flatten().any(|&v| v != 0.0));
    for u in 0..nx {
        let mut seed = vec![0.0; nx];
        seed[u] = 1.0;
        let row = i
            .derivative("fmi3GetAdjointDerivative", &unknowns, &knowns, &seed, nk)
            .unwrap_or_else(|_| panic!("{:?}", i.messages()));
        assert_eq!(row, j[u], "row {u}");
    }
    let seed: Vec<f64> = (0..nx).map(|u| 0.3 + u as f64).collect();
    let adj = i
        .derivative("fmi3GetAdjointDerivative", &unknowns, &knowns, &seed, nk)
        .unwrap();
    for k in 0..nk {
        let want: f64 = (0..nx).map(|u| seed[u] * j[u][k]).sum();
        assert!(
            (adj[k] - want).abs() <= 1e-12 * want.abs().max(1.0),
            "{k}: {} vs {want}",
            adj[k]
        );
    }
    // nSeed / nSensitivity count array elements.
    assert_eq!(
        i.derivative(
            "fmi3GetAdjointDerivative",
            &unknowns,
            &knowns,
            &seed,
            nx + 1
        ),
        Err(ERROR)
    );
    assert!(
        i.last_error().contains("nSensitivity"),
        "{}",
        i.last_error()
    );
}

/// Partial derivatives are outputs too: a finite seed of 1e308 whose sensitivity overflows gives
/// fmi3Error naming the variable, not fmi3OK with inf entries, and leaves the host's buffer as
/// it was; the instance goes on with ordinary seeds.
#[test]
fn sensitivities_that_overflow_are_refused_naming_the_variable() {
    let lib = Lib::load();
    let i = instantiate(&lib, true, &token()).unwrap_or_else(|_| panic!());
    i.init();
    assert_eq!(i.call0("fmi3EnterContinuousTimeMode"), OK);
    let nx = fullcar::sim::continuous::N_STATES;
    let unknowns: Vec<u32> = (0..nx).map(table_vr::derivative).collect();
    let knowns: Vec<u32> = (0..nx).map(table_vr::state).collect();
    let huge = vec![1e308; nx];
    for f in ["fmi3GetDirectionalDerivative", "fmi3GetAdjointDerivative"] {
        assert_eq!(
            i.derivative(f, &unknowns, &knowns, &huge, nx),
            Err(ERROR),
            "{f}"
        );
        let e = i.last_error();
        assert!(e.contains(f) && e.contains("is not finite"), "{e}");
        assert!(e.contains("(for "), "{e}");
        let ones = vec![1.0; nx];
        let ok = i.derivative(f, &unknowns, &knowns, &ones, nx);
        assert!(ok.is_ok_and(|v| v.iter().all(|x| x.is_finite())), "{f}");
    }
}

/// Bad calls fail with fmi3Error and a message naming the function and what was wrong.
#[test]
fn bad_calls_are_named_in_the_log() {
    let lib = Lib::load();
    // A 2.0 GUID and an unknown token: NULL, with the reason.
    let log = instantiate(&lib, false, &FULLCAR_INFO.guid())
        .err()
        .expect("NULL");
    let msgs = log.0.lock().unwrap().clone();
    assert!(
        msgs.iter()
            .any(|m| m.starts_with("3|") && m.contains("FMI 2.0 GUID")),
        "{msgs:?}"
    );
    let log = instantiate(&lib, true, "{nope}").err().expect("NULL");
    let msgs = log.0.lock().unwrap().clone();
    assert!(
        msgs.iter()
            .any(|m| m.contains("{nope}") && m.contains("matches no model")),
        "{msgs:?}"
    );
    let i = instantiate(&lib, false, &token()).unwrap_or_else(|_| panic!());
    // A bad value: the variable, the value and the range; nothing changes.
    let m = vr("seat.m");
    let before = i.get(&[m], 1);
    assert_eq!(i.set(&[m], &[-1.0]), ERROR);
    let e = i.last_error();
    assert!(
        e.starts_with("3|logStatusError|fmi3SetFloat64: ")
            && e.contains("seat.m")
            && e.contains("-1"),
        "{e}"
    );
    // The FMI 3.0 logger is not printf-style: no '%' doubling (the FMI 2.0 one doubles it).
    assert!(!e.contains("%%"), "{e}");
    // The call order, with FMI 3.0's state names.
    assert_eq!(i.step(0.0, 0.01).0, ERROR);
    assert!(
        i.last_error()
            .contains("fmi3DoStep: not allowed in state Instantiated"),
        "{}",
        i.last_error()
    );
    i.init();
    assert!(before.is_err() || i.get(&[m], 1) == before);
    assert_eq!(i.enter(0.0, None), ERROR);
    assert!(
        i.last_error().contains("state StepMode"),
        "{}",
        i.last_error()
    );
    // Types the model has none of: OK for none, else the value reference.
    type G32 = unsafe extern "C" fn(Inst, *const u32, usize, *mut f32, usize) -> c_int;
    let mut v = [0f32; 1];
    // SAFETY: a live instance and arrays of the lengths given.
    unsafe {
        assert_eq!(
            lib.f::<G32>("fmi3GetFloat32")(i.c, [7u32].as_ptr(), 0, v.as_mut_ptr(), 0),
            OK
        );
        assert_eq!(
            lib.f::<G32>("fmi3GetFloat32")(i.c, [7u32].as_ptr(), 1, v.as_mut_ptr(), 1),
            ERROR
        );
    }
    assert!(
        i.last_error()
            .contains("FullCar has no Float32 variable with value reference 7"),
        "{}",
        i.last_error()
    );
    // What the FMU does not have is refused with the reason.
    for (f, why) in [
        ("fmi3EnterConfigurationMode", "structural parameters"),
        ("fmi3EnterStepMode", "not allowed in state StepMode"),
        ("fmi3EnterEventMode", "hasEventMode = false"),
        (
            "fmi3EvaluateDiscreteStates",
            "providesEvaluateDiscreteStates = false",
        ),
        ("fmi3ExitConfigurationMode", "never enters"),
        (
            "fmi3EnterContinuousTimeMode",
            "not allowed in state StepMode",
        ),
    ] {
        assert_eq!(i.call0(f), ERROR, "{f}");
        assert!(
            i.last_error().contains(f) && i.last_error().contains(why),
            "{f}: {}",
            i.last_error()
        );
    }
    // The instance is still usable.
    assert_eq!(i.step(0.0, 0.01).0, OK, "{:?}", i.messages());
    // Scheduled Execution: NULL with the reason.
    type Se = unsafe extern "C" fn(
        *const c_char,
        *const c_char,
        *const c_char,
        bool,
        bool,
        *mut c_void,
        Option<LogCb>,
        *const c_void,
        *const c_void,
        *const c_void,
    ) -> Inst;
    let log = Log(Mutex::new(Vec::new()));
    let (n, t) = (CString::new("se").unwrap(), CString::new(token()).unwrap());
    // SAFETY: valid strings and a logger whose environment outlives the call.
    let c = unsafe {
        lib.f::<Se>("fmi3InstantiateScheduledExecution")(
            n.as_ptr(),
            t.as_ptr(),
            std::ptr::null(),
            false,
            false,
            &log as *const Log as *mut c_void,
            Some(log_cb),
            std::ptr::null(),
            std::ptr::null(),
            std::ptr::null(),
        )
    };
    assert!(c.is_null());
    assert!(log
        .0
        .lock()
        .unwrap()
        .iter()
        .any(|m| m.contains("Scheduled Execution is not provided")));
}

/// Every function that takes an instance refuses NULL, a pointer that is not an instance, and
/// an FMI 2.0 instance, with fmi3Error and without touching anything else (the instance is
/// checked first). The functions are called through one fn-pointer type with the instance
/// first and zeros for the rest: on x86_64 System V every argument goes in a register of its
/// class or in a caller-cleaned stack slot, so a callee with fewer or different arguments
/// reads only what the call provided, and the refusal happens before any other argument is
/// read.
#[cfg(all(target_arch = "x86_64", target_os = "linux"))]
#[test]
fn null_and_foreign_instances_are_refused_by_every_function() {
    let Some(names) = standard_names() else {
        return no_headers();
    };
    let lib = Lib::load();
    type Any9 =
        unsafe extern "C" fn(Inst, usize, usize, usize, usize, usize, usize, usize, usize) -> c_int;
    let fmi2 = fmi_support::Fmi::load();
    let i2 = fmi2.instantiate("fmi2");
    let fmi2_handle = i2.c;
    let mut foreign = [0u64; 16];
    let takes_instance = |n: &str| !n.starts_with("fmi3Instantiate") && n != "fmi3GetVersion";
    let mut checked = 0;
    for n in names.iter().filter(|n| takes_instance(n)) {
        for c in [
            std::ptr::null_mut(),
            foreign.as_mut_ptr().cast(),
            fmi2_handle,
        ] {
            let f = lib.f::<Any9>(n);
            // SAFETY: see the test's documentation; the instance is refused before any other
            // argument is read.
            let s = unsafe { f(c, 0, 0, 0, 0, 0, 0, 0, 0) };
            if n != "fmi3FreeInstance" {
                assert_eq!(s, ERROR, "{n}");
            }
        }
        checked += 1;
    }
    assert_eq!(checked, names.len() - 4);
    assert_eq!(foreign, [0u64; 16], "the foreign memory is untouched");
    // The FMI 2.0 instance survived every call, fmi3FreeInstance included.
    i2.init();
    assert_eq!(i2.do_step(0.0, 0.01), fmi_support::OK);
}

/// seat.axes = 1 under Co-Simulation: the x and y meters are the simulator's (bit for bit), the
/// rules follow from them, and the z-only comfort.aren of the paper does not move; Model Exchange
/// initializes with them (its axis meters are continuous states; tests/hosts compares the runs).
#[test]
fn seat_axes_measure_the_simulator_and_initialize_under_model_exchange() {
    use fullcar::sim::{SimConfig, Simulator};
    type SetI32 = unsafe extern "C" fn(Inst, *const u32, usize, *const i32, usize) -> c_int;
    let lib = Lib::load();
    let set_axes = |i: &I| {
        // SAFETY: a live instance and arrays of the lengths given.
        unsafe {
            lib.f::<SetI32>("fmi3SetInt32")(i.c, [vr("seat.axes")].as_ptr(), 1, [1].as_ptr(), 1)
        }
    };
    let on = instantiate(&lib, false, &token()).unwrap_or_else(|_| panic!());
    let off = instantiate(&lib, false, &token()).unwrap_or_else(|_| panic!());
    assert_eq!(set_axes(&on), OK, "{:?}", on.messages());
    on.init();
    off.init();
    let h = 0.01;
    for k in 0..500 {
        let t = k as f64 * h;
        assert!(matches!(on.step(t, h).0, OK | 1), "{:?}", on.messages());
        assert!(matches!(off.step(t, h).0, OK | 1));
    }
    let names = [
        "comfort.aren",
        "comfort_x.aw",
        "comfort_y.vdv",
        "comfort.A8_highest",
        "comfort.A8_axis",
        "comfort.aren_resultant",
        "comfort.vdvr_resultant",
        "comfort.point_vibration_total",
    ];
    let vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
    let a = on.get(&vrs, vrs.len()).unwrap();
    let b = off.get(&vrs, vrs.len()).unwrap();
    assert_eq!(a[0].to_bits(), b[0].to_bits(), "z-only aren unchanged");
    assert_eq!(
        b[1..],
        [0.0; 7],
        "seat.axes = 0: the three-axis outputs are 0"
    );
    let mut sim = Simulator::new(SimConfig::default()).unwrap();
    sim.set_speed(10.0).unwrap();
    sim.enable_seat_axes().unwrap();
    sim.advance(5.0).unwrap();
    let m = sim.outputs().axes;
    assert_eq!(a[1], m.x.aw);
    assert_eq!(a[2], m.y.vdv);
    let hi = m.directive_a8();
    assert_eq!(a[3], hi.value);
    assert_eq!(a[4], 1.0 + hi.axis as u8 as f64);
    assert_eq!(a[5], m.nho09_aren());
    assert_eq!(a[6], m.nho09_vdvr());
    assert_eq!(a[7], m.point_vibration_total());
    assert!(a[1] > 0.0 && a[5] > a[0], "{a:?}");
    let me = instantiate(&lib, true, &token()).unwrap_or_else(|_| panic!());
    assert_eq!(set_axes(&me), OK, "{:?}", me.messages());
    let s = match me.enter(0.0, None) {
        OK => me.call0("fmi3ExitInitializationMode"),
        s => s,
    };
    assert_eq!(s, OK, "{:?}", me.messages());
    assert_eq!(
        me.get(&vrs, vrs.len()).unwrap()[1],
        0.0,
        "no exposure at the start"
    );
}
