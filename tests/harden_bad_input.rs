//! The bad-input table: every bad argument the C API can receive gets fmi2Error
//! (fmi2Discard where FMI 2.0 section 4.2.3 says so) and a logged message naming what was wrong,
//! and a rejected call leaves the instance exactly as it was: the next valid step gives, bit for
//! bit, what an instance that never saw the bad call gives.

mod fmi_support;
use fmi_support::cases::Unit;
use fmi_support::raw::{api, Env, St};
use fmi_support::raw3::api3_or_skip;
use fmi_support::version::Version;
use fmi_support::*;
use fullcar::num::Num;
use std::ffi::{c_int, CString};
use std::ptr::{null, null_mut};

const H: f64 = 0.01;
const WARNING: c_int = 1;

/// One FullCar instance of either FMI version (a [`Unit`] with the bad-input table's helpers).
struct Car {
    u: Unit,
    external: bool,
}

impl std::ops::Deref for Car {
    type Target = Unit;
    fn deref(&self) -> &Unit {
        &self.u
    }
}

impl std::ops::DerefMut for Car {
    fn deref_mut(&mut self) -> &mut Unit {
        &mut self.u
    }
}

impl Car {
    /// Instantiated under `v`, with the Integer parameters `ints` set.
    fn new(v: Version, ints: &[(&str, i32)]) -> Car {
        let u = Unit::new_in(&fullcar::fmi::FULLCAR_INFO, v);
        for &(name, x) in ints {
            assert_eq!(u.set_int(name, x), OK, "{name}");
        }
        Car {
            u,
            external: ints.contains(&("road.source", 0)),
        }
    }

    fn init(&mut self) {
        let r = self.u.init(0.0);
        assert!(r.is_ok(), "{r:?}");
    }

    /// One valid step of H (an external road gets the same sine on both instances first); the bits
    /// of every output after it.
    fn step(&mut self) -> Vec<u64> {
        if self.external {
            let z = [0.01 * (7.0 * self.t).sin(); 4];
            let road: Vec<Vr> = ["road.z_fr", "road.z_fl", "road.z_rr", "road.z_rl"]
                .into_iter()
                .map(vr)
                .collect();
            // SAFETY: four vrs, four values.
            assert_eq!(
                unsafe { self.set_real_raw(road.as_ptr(), 4, z.as_ptr()) },
                OK
            );
        }
        let s = self.u.step_at(self.t, H);
        // A rough road lifts a linear tire: a valid step that warns once.
        let lift_off = s == WARNING
            && self
                .env
                .since(0)
                .last()
                .is_some_and(|m| m.contains("wheel lift-off"));
        assert!(s == OK || lift_off, "{s}: {:?}", self.env.since(0));
        self.u.t += H;
        let y = self.u.outputs().expect("outputs");
        y.iter().map(|v| v.to_bits()).collect()
    }

    fn real(&self, name: &str) -> f64 {
        self.get(name).expect(name)
    }

    fn integer(&self, name: &str) -> i32 {
        let mut v = -7;
        // SAFETY: one vr, one slot.
        assert_eq!(unsafe { self.get_int_raw(&vr(name), 1, &mut v) }, OK);
        v
    }

    /// A state saved now (the caller frees it).
    fn state(&self) -> St {
        self.u.state().expect("GetFMUState")
    }

    fn free(&self, s: St) {
        assert_eq!(self.free_state(s), OK);
    }

    /// Deserializes a blob of the current state with variable `name`'s stored value patched (a
    /// corrupted or hand-made blob); returns the status.
    ///
    /// # Safety
    /// A live instance (the Car guarantees it).
    unsafe fn deserialize_patched(&self, name: &str, patch: impl Fn(f64) -> f64) -> c_int {
        let s = self.state();
        let mut b = self.bytes(s);
        self.free(s);
        let i = fullcar::fmi::FULLCAR_INFO
            .variables
            .iter()
            .position(|v| v.name == name)
            .unwrap();
        // Layout (fmu_state.rs): 24-byte header, 7 header values, then the variables in order.
        let at = 24 + 8 * (7 + i);
        let x = f64::from_le_bytes(b[at..at + 8].try_into().unwrap());
        b[at..at + 8].copy_from_slice(&patch(x).to_le_bytes());
        // SAFETY: a live instance; the blob and the out slot outlive the call.
        unsafe { self.deserialize_raw(b.as_ptr(), b.len(), &mut null_mut()) }
    }
}

/// A bad call during stepping: the status it must return and what its log line must name.
///
/// A name "fmi?F" is the C name of FMI 2.0's function F in the version at hand (fmi3 spellings by
/// [`Version::name`]); "FMUstate" reads "FMUState" under FMI 3.0. A row with `only` applies to
/// that version alone, the reason saying why the other has no such call.
struct Bad {
    what: &'static str,
    expect: c_int,
    names: &'static [&'static str],
    call: fn(&Car) -> c_int,
    only: Option<(Version, &'static str)>,
}

macro_rules! bad {
    ($what:expr, $expect:expr, [$($n:expr),*], |$c:ident| $body:expr) => {
        Bad {
            what: $what,
            expect: $expect,
            names: &[$($n),*],
            // SAFETY (all rows): arrays of the stated length or deliberately NULL, states of
            // this instance or deliberately foreign memory that the FMU must refuse unread.
            call: {
                // (Rows through the safe Unit helpers need no unsafe.)
                #[allow(unused_unsafe)]
                fn call($c: &Car) -> c_int {
                    unsafe { $body }
                }
                call
            },
            only: None,
        }
    };
}

/// A row of FMI 2.0 only, with the reason FMI 3.0 has no counterpart.
const NO_3: fn(Bad, &'static str) -> Bad = |b, why| Bad {
    only: Some((Version::V2, why)),
    ..b
};
/// A row of FMI 3.0 only (a call FMI 2.0 does not have).
const ONLY_3: fn(Bad) -> Bad = |b| Bad {
    only: Some((Version::V3, "FMI 3.0 only")),
    ..b
};

/// The expected text `n` in version `v`.
fn adapt(v: Version, n: &str) -> String {
    match n.strip_prefix("fmi?") {
        Some(f) => v.name(f),
        // FMI 3.0's names: types, the array argument, Step Mode (FMI 3.0.1 section 4.2's name
        // for FMI 2.0's stepComplete).
        None if v == Version::V3 => match n {
            "Integer" => "Int32".into(),
            "Real" => "Float64".into(),
            "vr" => "valueReferences".into(),
            "StepComplete" => "StepMode".into(),
            _ => n.replace("FMUstate", "FMUState"),
        },
        None => n.to_string(),
    }
}

/// Sets one Real.
///
/// # Safety
/// `c` is a live instance (the Car guarantees it; `unsafe` so the table rows read alike).
unsafe fn set1(c: &Car, name: &str, v: f64) -> c_int {
    c.set(name, v)
}

/// Sets one input derivative.
///
/// # Safety
/// As [`set1`].
unsafe fn der1(c: &Car, name: &str, order: c_int, d: f64) -> c_int {
    // SAFETY: one vr, order and value.
    unsafe { (c.api.set_input_derivatives)(c.c, &vr(name), 1, &order, &d) }
}

/// Foreign memory that is no instance and no FMU state (the FMU must check before using it).
static mut FOREIGN: [u64; 16] = [0; 16];

fn foreign() -> *mut std::ffi::c_void {
    std::ptr::addr_of_mut!(FOREIGN).cast()
}

fn stepping_rows() -> Vec<Bad> {
    use std::ffi::c_void;
    let d = DISCARD;
    vec![
        // Inputs: NaN, infinite or out of range.
        bad!("speed = NaN", ERROR, ["speed", "NaN"], |c| set1(
            c,
            "speed",
            f64::NAN
        )),
        bad!("speed = inf", ERROR, ["speed", "inf"], |c| set1(
            c,
            "speed",
            f64::INFINITY
        )),
        bad!("speed = -inf", ERROR, ["speed", "-inf"], |c| set1(
            c,
            "speed",
            f64::NEG_INFINITY
        )),
        bad!("speed = -300", ERROR, ["speed", "-300"], |c| set1(
            c, "speed", -300.0
        )),
        bad!("road.z_fr = NaN", ERROR, ["road.z_fr", "NaN"], |c| set1(
            c,
            "road.z_fr",
            f64::NAN
        )),
        bad!("road.z_rl = inf", ERROR, ["road.z_rl", "inf"], |c| set1(
            c,
            "road.z_rl",
            f64::INFINITY
        )),
        NO_3(
            bad!("d road.z_fl/dt = NaN", ERROR, ["road.z_fl", "NaN"], |c| {
                der1(c, "road.z_fl", 1, f64::NAN)
            }),
            "FMI 3.0 has no input derivatives (inputs are held over a step)",
        ),
        NO_3(
            bad!("d road.z_rr/dt = -inf", ERROR, ["road.z_rr", "-inf"], |c| {
                der1(c, "road.z_rr", 1, f64::NEG_INFINITY)
            }),
            "FMI 3.0 has no input derivatives (inputs are held over a step)",
        ),
        NO_3(
            bad!(
                "input derivative of order 0",
                ERROR,
                ["road.z_fr", "order 0"],
                |c| der1(c, "road.z_fr", 0, 1.0)
            ),
            "FMI 3.0 has no input derivatives (inputs are held over a step)",
        ),
        NO_3(
            bad!(
                "input derivative of order 2",
                ERROR,
                ["road.z_fr", "order 2"],
                |c| der1(c, "road.z_fr", 2, 1.0)
            ),
            "FMI 3.0 has no input derivatives (inputs are held over a step)",
        ),
        NO_3(
            bad!(
                "input derivative of a parameter",
                ERROR,
                ["seat.m", "not an input"],
                |c| der1(c, "seat.m", 1, 1.0)
            ),
            "FMI 3.0 has no input derivatives (inputs are held over a step)",
        ),
        NO_3(
            bad!(
                "input derivative orders NULL",
                ERROR,
                ["order", "NULL"],
                |c| (c.api.set_input_derivatives)(c.c, &vr("speed"), 1, null(), &1.0)
            ),
            "FMI 3.0 has no input derivatives (inputs are held over a step)",
        ),
        // Parameters after initialization, outputs, calculated parameters.
        bad!(
            "fixed Real parameter after init",
            ERROR,
            ["seat.m", "fixed parameter"],
            |c| set1(c, "seat.m", 90.0)
        ),
        bad!(
            "fixed solver.step after init",
            ERROR,
            ["solver.step", "fixed parameter"],
            |c| set1(c, "solver.step", 0.002)
        ),
        bad!(
            "fixed Integer parameter after init",
            ERROR,
            ["road.seed", "fixed parameter"],
            |c| c.set_int_raw(&vr("road.seed"), 1, &3)
        ),
        bad!("set an output", ERROR, ["seat.z", "cannot be set"], |c| {
            set1(c, "seat.z", 1.0)
        }),
        bad!(
            "set a calculated parameter",
            ERROR,
            ["modal.f1", "cannot be set"],
            |c| set1(c, "modal.f1", 1.0)
        ),
        // Unknown value references and types.
        bad!("SetReal unknown vr", ERROR, ["12345"], |c| c
            .set_real_raw(&12345, 1, &1.0)),
        bad!("GetReal unknown vr", ERROR, ["12345"], |c| c
            .get_real_raw(&12345, 1, &mut 0.0)),
        bad!("GetInteger of a Real vr", ERROR, ["Integer", "100"], |c| {
            c.get_int_raw(&100, 1, &mut 0)
        }),
        bad!("SetInteger unknown vr", ERROR, ["Integer", "99"], |c| c
            .set_int_raw(&99, 1, &1)),
        bad!("SetBoolean (no Booleans)", ERROR, ["Boolean", "1"], |c| c
            .set_bool(&[1])),
        bad!("GetBoolean (no Booleans)", ERROR, ["Boolean", "1"], |c| c
            .get_bool(&[1])),
        bad!("SetString (no Strings)", ERROR, ["String", "1"], |c| c
            .set_string(&[1], &[c"x".as_ptr()])),
        bad!("GetString (no Strings)", ERROR, ["String", "1"], |c| c
            .get_string(&[1])),
        // NULL arrays and nvr that does not match the arrays' contents: all or nothing.
        bad!("SetReal vr NULL", ERROR, ["vr", "NULL"], |c| c
            .set_real_raw(null(), 1, &1.0)),
        bad!("SetReal value NULL", ERROR, ["value", "NULL"], |c| c
            .set_real_raw(&vr("speed"), 1, null())),
        bad!("GetReal value NULL", ERROR, ["value", "NULL"], |c| c
            .get_real_raw(&vr("seat.z"), 1, null_mut())),
        bad!("SetInteger value NULL", ERROR, ["value", "NULL"], |c| c
            .set_int_raw(&vr("road.seed"), 1, null())),
        bad!(
            "nvr 2, second vr unknown: speed not stored",
            ERROR,
            ["12345"],
            |c| c.set_real_raw([vr("speed"), 12345].as_ptr(), 2, [5.0, 1.0].as_ptr())
        ),
        bad!(
            "nvr 2, second fixed: speed not stored",
            ERROR,
            ["seat.m"],
            |c| c.set_real_raw(
                [vr("speed"), vr("seat.m")].as_ptr(),
                2,
                [5.0, 90.0].as_ptr()
            )
        ),
        bad!(
            "nvr 2, second NaN: road not stored",
            ERROR,
            ["road.z_rl", "NaN"],
            |c| c.set_real_raw(
                [vr("road.z_fr"), vr("road.z_rl")].as_ptr(),
                2,
                [0.2, f64::NAN].as_ptr()
            )
        ),
        NO_3(
            bad!(
                "nvr 2, second derivative order 3: none stored",
                ERROR,
                ["order 3"],
                |c| (c.api.set_input_derivatives)(
                    c.c,
                    [vr("road.z_fr"), vr("road.z_fl")].as_ptr(),
                    2,
                    [1, 3].as_ptr(),
                    [9.0, 9.0].as_ptr()
                )
            ),
            "FMI 3.0 has no input derivatives (inputs are held over a step)",
        ),
        // Steps.
        bad!("step of 0", ERROR, ["communicationStepSize = 0"], |c| c
            .step_at(c.t, 0.0)),
        bad!(
            "step of -H",
            ERROR,
            ["communicationStepSize = -0.01"],
            |c| c.step_at(c.t, -H)
        ),
        bad!("step of NaN", ERROR, ["communicationStepSize = NaN"], |c| {
            c.step_at(c.t, f64::NAN)
        }),
        bad!("step of inf", ERROR, ["communicationStepSize = inf"], |c| {
            c.step_at(c.t, f64::INFINITY)
        }),
        bad!("step of 1e300 s", ERROR, ["1e7", "internal steps"], |c| c
            .step_at(c.t, 1e300)),
        bad!(
            "communication point ahead",
            ERROR,
            ["currentCommunicationPoint", "differs"],
            |c| c.step_at(c.t + 0.5, H)
        ),
        bad!(
            "communication point behind",
            ERROR,
            ["currentCommunicationPoint", "differs"],
            |c| c.step_at(c.t - H, H)
        ),
        bad!(
            "communication point NaN",
            ERROR,
            ["currentCommunicationPoint = NaN"],
            |c| c.step_at(f64::NAN, H)
        ),
        // Calls the state table forbids now.
        NO_3(
            bad!(
                "SetupExperiment while stepping",
                ERROR,
                ["SetupExperiment", "StepComplete"],
                |c| (c.api.setup_experiment)(c.c, 0, 0.0, 0.0, 0, 0.0)
            ),
            "FMI 3.0 has no SetupExperiment: the experiment is an argument of \
             fmi3EnterInitializationMode",
        ),
        bad!(
            "EnterInitializationMode while stepping",
            ERROR,
            ["EnterInitializationMode", "StepComplete"],
            |c| c.enter_init_raw()
        ),
        bad!(
            "ExitInitializationMode while stepping",
            ERROR,
            ["ExitInitializationMode", "StepComplete"],
            |c| c.exit()
        ),
        NO_3(
            bad!("CancelStep (nothing pending)", ERROR, ["CancelStep"], |c| {
                (c.api.cancel_step)(c.c)
            }),
            "FMI 3.0 has no fmi3CancelStep (no asynchronous steps)",
        ),
        // Capabilities and derivatives.
        bad!(
            "directional derivative",
            ERROR,
            ["fmi?GetDirectionalDerivative", "not an input"],
            |c| c.directional_raw(&102, 1, &1, 1, &1.0, &mut 0.0)
        ),
        bad!(
            "output derivative of order 2",
            ERROR,
            ["seat.z", "order 2"],
            |c| c.output_derivatives_raw(&vr("seat.z"), 1, &2, &mut 0.0)
        ),
        bad!(
            "output derivative of a parameter",
            ERROR,
            ["seat.m", "not an output"],
            |c| c.output_derivatives_raw(&vr("seat.m"), 1, &1, &mut 0.0)
        ),
        // Status queries: fmi2Discard for kinds that have no value here (FMI 2.0 section 4.2.3).
        NO_3(
            bad!(
                "GetStatus(fmi2DoStepStatus)",
                d,
                [],
                |c| (c.api.get_status)(c.c, 0, &mut 0)
            ),
            "FMI 3.0 has no status functions (fmi2Get*Status)",
        ),
        NO_3(
            bad!("GetIntegerStatus (no Integer kind)", d, [], |c| (c
                .api
                .get_integer_status)(
                c.c, 0, &mut 0
            )),
            "FMI 3.0 has no status functions (fmi2Get*Status)",
        ),
        NO_3(
            bad!("GetStringStatus(fmi2PendingStatus)", d, [], |c| (c
                .api
                .get_string_status)(
                c.c,
                1,
                &mut null()
            )),
            "FMI 3.0 has no status functions (fmi2Get*Status)",
        ),
        NO_3(
            bad!("GetRealStatus(fmi2DoStepStatus)", d, [], |c| (c
                .api
                .get_real_status)(
                c.c, 0, &mut 0.0
            )),
            "FMI 3.0 has no status functions (fmi2Get*Status)",
        ),
        NO_3(
            bad!("GetRealStatus unknown kind 99", ERROR, ["99"], |c| (c
                .api
                .get_real_status)(
                c.c, 99, &mut 0.0
            )),
            "FMI 3.0 has no status functions (fmi2Get*Status)",
        ),
        NO_3(
            bad!("GetRealStatus value NULL", ERROR, ["value", "NULL"], |c| {
                (c.api.get_real_status)(c.c, 2, null_mut())
            }),
            "FMI 3.0 has no status functions (fmi2Get*Status)",
        ),
        // FMU states.
        bad!("SetFMUstate(NULL)", ERROR, ["FMUstate"], |c| c
            .set_state(null_mut())),
        bad!("SetFMUstate(foreign)", ERROR, ["not a state"], |c| c
            .set_state(foreign())),
        bad!("FreeFMUstate(foreign)", ERROR, ["not a state"], |c| c
            .free_state_raw(&mut foreign())),
        bad!("GetFMUstate slot NULL", ERROR, ["FMUstate", "NULL"], |c| {
            c.get_state_raw(null_mut())
        }),
        bad!("GetFMUstate slot foreign", ERROR, ["neither NULL"], |c| c
            .get_state_raw(&mut foreign())),
        bad!("SerializedFMUstateSize(NULL)", ERROR, ["FMUstate"], |c| c
            .state_size_raw(null_mut(), &mut 0)),
        bad!(
            "SerializedFMUstateSize size NULL",
            ERROR,
            ["size", "NULL"],
            |c| {
                let s = c.state();
                let r = c.state_size_raw(s, null_mut());
                c.free(s);
                r
            }
        ),
        bad!(
            "SerializeFMUstate buffer too small",
            ERROR,
            ["smaller"],
            |c| {
                let s = c.state();
                let mut b = [0u8; 8];
                let r = c.serialize_raw(s, b.as_mut_ptr(), 8);
                c.free(s);
                r
            }
        ),
        bad!("DeSerializeFMUstate garbage", ERROR, ["rejected"], |c| c
            .deserialize_raw([7u8; 64].as_ptr(), 64, &mut null_mut())),
        bad!("DeSerializeFMUstate bytes NULL", ERROR, ["NULL"], |c| c
            .deserialize_raw(null(), 64, &mut null_mut())),
        bad!(
            "DeSerializeFMUstate truncated",
            ERROR,
            ["rejected", "bytes"],
            |c| {
                let s = c.state();
                let b = c.bytes(s);
                c.free(s);
                c.deserialize_raw(b.as_ptr(), b.len() - 8, &mut null_mut())
            }
        ),
        bad!(
            "DeSerializeFMUstate with seat.m = -1 inside",
            ERROR,
            ["seat.m", "-1"],
            |c| {
                let s = c.state();
                let mut b = c.bytes(s);
                c.free(s);
                // Layout (fmu_state.rs): 24-byte header, 7 header values, then the variables in
                // table order; seat.m is the first variable.
                b[80..88].copy_from_slice(&(-1.0f64).to_le_bytes());
                c.deserialize_raw(b.as_ptr(), b.len(), &mut null_mut())
            }
        ),
        bad!(
            "DeSerializeFMUstate with speed = NaN inside",
            ERROR,
            ["speed", "NaN"],
            |c| c.deserialize_patched("speed", |_| f64::NAN)
        ),
        // One flipped exponent bit made solver.step 2.3e-13 s, and the next 0.01 s step
        // ran 4e10 internal steps (minutes: the host froze). The blob passes the set checks.
        bad!(
            "DeSerializeFMUstate with solver.step = 2^-32 x 0.001 inside",
            ERROR,
            ["solver.step", "[1e-6, 1]"],
            |c| c.deserialize_patched("solver.step", |h| h * 2f64.powi(-32))
        ),
        // Logging.
        bad!("unknown log category", ERROR, ["logNope"], |c| c
            .debug_logging_raw(true, 1, &c"logNope".as_ptr())),
        bad!("log categories NULL", ERROR, ["categories", "NULL"], |c| {
            c.debug_logging_raw(true, 1, null())
        }),
        bad!("log category NULL", ERROR, ["category", "NULL"], |c| c
            .debug_logging_raw(true, 1, &null())),
        // A slot pointer that is not aligned for a pointer.
        bad!("GetFMUstate slot misaligned", ERROR, ["FMUstate"], |c| c
            .get_state_raw(
                (foreign() as *mut u8).add(1).cast::<*mut c_void>()
            )),
    ]
}

/// Value reference of FullCar's array view `name`.
fn avr(name: &str) -> Vr {
    fullcar::fmi::FULLCAR_INFO
        .arrays
        .iter()
        .find(|a| a.name == name)
        .unwrap_or_else(|| panic!("no array {name}"))
        .vr
}

/// A get and a set of FMI 3.0 type `$t` (which FullCar has none of) at value reference 7: each
/// refused naming the type and the reference (the contract's "FullCar has no Float32 variable
/// with value reference 7").
macro_rules! other_type {
    ($t:literal, $get:ident, $set:ident) => {
        [
            ONLY_3(bad!(
                concat!("Get", $t, " of vr 7"),
                ERROR,
                [$t, "value reference 7"],
                |c| (c.a3().$get)(c.c, &7, 1, [0u64; 2].as_mut_ptr().cast(), 1)
            )),
            ONLY_3(bad!(
                concat!("Set", $t, " of vr 7"),
                ERROR,
                [$t, "value reference 7"],
                |c| (c.a3().$set)(c.c, &7, 1, [0u64; 2].as_ptr().cast(), 1)
            )),
        ]
    };
}

/// The calls only FMI 3.0 has: arrays with a wrong nValues, the independent variable, the other
/// types, clocks, configuration / step / event mode, discrete states, the Model Exchange functions
/// on a Co-Simulation instance, the adjoint derivative.
fn rows3() -> Vec<Bad> {
    let mut v = vec![
        ONLY_3(bad!(
            "SetFloat64 road.z with nValues 3 of 4",
            ERROR,
            ["fmi3SetFloat64", "nValues"],
            |c| (c.a3().set_float64)(c.c, &avr("road.z"), 1, [0.0; 3].as_ptr(), 3)
        )),
        ONLY_3(bad!(
            "SetFloat64 road.z with nValues 5 of 4",
            ERROR,
            ["fmi3SetFloat64", "nValues"],
            |c| (c.a3().set_float64)(c.c, &avr("road.z"), 1, [0.0; 5].as_ptr(), 5)
        )),
        ONLY_3(bad!(
            "GetFloat64 road.z with nValues 3 of 4",
            ERROR,
            ["fmi3GetFloat64", "nValues"],
            |c| (c.a3().get_float64)(c.c, &avr("road.z"), 1, [0.0; 3].as_mut_ptr(), 3)
        )),
        ONLY_3(bad!(
            "GetFloat64 of two scalars with nValues 1",
            ERROR,
            ["fmi3GetFloat64", "nValues"],
            |c| (c.a3().get_float64)(
                c.c,
                [vr("seat.z"), vr("speed")].as_ptr(),
                2,
                [0.0; 1].as_mut_ptr(),
                1
            )
        )),
        ONLY_3(bad!(
            "SetFloat64 road.z with a NaN element: none stored",
            ERROR,
            ["road.z", "NaN"],
            |c| (c.a3().set_float64)(
                c.c,
                &avr("road.z"),
                1,
                [0.2, 0.2, 0.2, f64::NAN].as_ptr(),
                4
            )
        )),
        ONLY_3(bad!(
            "SetFloat64 of the independent variable time",
            ERROR,
            ["fmi3SetFloat64", "time"],
            |c| (c.a3().set_float64)(c.c, &0, 1, &1.0, 1)
        )),
        ONLY_3(bad!(
            "SetFloat64 speed and time: speed not stored",
            ERROR,
            ["time"],
            |c| (c.a3().set_float64)(c.c, [vr("speed"), 0].as_ptr(), 2, [5.0, 1.0].as_ptr(), 2)
        )),
        ONLY_3(bad!("GetFloat32 of no variable", OK, [], |c| (c
            .a3()
            .get_float32)(
            c.c,
            null(),
            0,
            null_mut(),
            0
        ))),
        ONLY_3(bad!("SetInt64 of no variable", OK, [], |c| (c
            .a3()
            .set_int64)(
            c.c,
            null(),
            0,
            null(),
            0
        ))),
        ONLY_3(bad!(
            "GetBinary of vr 7",
            ERROR,
            ["Binary", "value reference 7"],
            |c| (c.a3().get_binary)(c.c, &7, 1, &mut 0, &mut null(), 1)
        )),
        ONLY_3(bad!(
            "SetBinary of vr 7",
            ERROR,
            ["Binary", "value reference 7"],
            |c| (c.a3().set_binary)(c.c, &7, 1, &1, &[1u8].as_ptr(), 1)
        )),
        // fmi3GetClock is not allowed in Step Mode at all (the FMI 3.0 Co-Simulation state table).
        ONLY_3(bad!(
            "GetClock of vr 7 in step mode",
            ERROR,
            ["fmi3GetClock", "not allowed in state StepMode"],
            |c| (c.a3().get_clock)(c.c, &7, 1, &mut false)
        )),
        // fmi3SetClock is not allowed in Step Mode at all (the FMI 3.0 Co-Simulation state table).
        ONLY_3(bad!(
            "SetClock of vr 7 in step mode",
            ERROR,
            ["fmi3SetClock", "not allowed in state StepMode"],
            |c| (c.a3().set_clock)(c.c, &7, 1, &true)
        )),
        ONLY_3(bad!(
            "GetIntervalDecimal of vr 7 (no clocks)",
            ERROR,
            ["fmi3GetIntervalDecimal"],
            |c| (c.a3().get_interval_decimal)(c.c, &7, 1, &mut 0.0, &mut 0)
        )),
        ONLY_3(bad!(
            "SetShiftFraction of vr 7 (no clocks)",
            ERROR,
            ["fmi3SetShiftFraction"],
            |c| (c.a3().set_shift_fraction)(c.c, &7, 1, &1, &1)
        )),
        ONLY_3(bad!(
            "ActivateModelPartition (no scheduled execution)",
            ERROR,
            ["fmi3ActivateModelPartition"],
            |c| (c.a3().activate_model_partition)(c.c, 7, c.t)
        )),
        ONLY_3(bad!(
            "EnterConfigurationMode (no structural parameters)",
            ERROR,
            ["fmi3EnterConfigurationMode"],
            |c| (c.a3().enter_configuration_mode)(c.c)
        )),
        ONLY_3(bad!(
            "ExitConfigurationMode (never entered)",
            ERROR,
            ["fmi3ExitConfigurationMode"],
            |c| (c.a3().exit_configuration_mode)(c.c)
        )),
        ONLY_3(bad!(
            "EnterStepMode (hasEventMode = false)",
            ERROR,
            ["fmi3EnterStepMode"],
            |c| (c.a3().enter_step_mode)(c.c)
        )),
        ONLY_3(bad!(
            "EnterEventMode in Co-Simulation (hasEventMode = false)",
            ERROR,
            ["fmi3EnterEventMode"],
            |c| (c.a3().enter_event_mode)(c.c)
        )),
        ONLY_3(bad!(
            "UpdateDiscreteStates in step mode",
            ERROR,
            ["fmi3UpdateDiscreteStates"],
            |c| {
                let mut b = [false; 5];
                let [b0, b1, b2, b3, b4] = &mut b;
                (c.a3().update_discrete_states)(c.c, b0, b1, b2, b3, b4, &mut 0.0)
            }
        )),
        ONLY_3(bad!(
            "EvaluateDiscreteStates (no clocks)",
            ERROR,
            ["fmi3EvaluateDiscreteStates"],
            |c| (c.a3().evaluate_discrete_states)(c.c)
        )),
        ONLY_3(bad!(
            "SetTime on a Co-Simulation instance",
            ERROR,
            ["fmi3SetTime"],
            |c| (c.a3().set_time)(c.c, c.t)
        )),
        ONLY_3(bad!(
            "SetContinuousStates on a Co-Simulation instance",
            ERROR,
            ["fmi3SetContinuousStates"],
            |c| (c.a3().set_continuous_states)(c.c, [0.0; 59].as_ptr(), 59)
        )),
        ONLY_3(bad!(
            "GetContinuousStateDerivatives on a Co-Simulation instance",
            ERROR,
            ["fmi3GetContinuousStateDerivatives"],
            |c| (c.a3().get_derivatives)(c.c, [0.0; 59].as_mut_ptr(), 59)
        )),
        ONLY_3(bad!(
            "CompletedIntegratorStep on a Co-Simulation instance",
            ERROR,
            ["fmi3CompletedIntegratorStep"],
            |c| (c.a3().completed_integrator_step)(c.c, true, &mut false, &mut false)
        )),
        ONLY_3(bad!(
            "EnterContinuousTimeMode on a Co-Simulation instance",
            ERROR,
            ["fmi3EnterContinuousTimeMode"],
            |c| (c.a3().enter_continuous_time_mode)(c.c)
        )),
        ONLY_3(bad!(
            "adjoint derivative",
            ERROR,
            ["fmi3GetAdjointDerivative", "not an input"],
            |c| (c.a3().adjoint)(c.c, &102, 1, &1, 1, &1.0, 1, &mut 0.0, 1)
        )),
        ONLY_3(bad!(
            "directional derivative with nSeed 2 for one known",
            ERROR,
            ["fmi3GetDirectionalDerivative"],
            |c| (c.a3().directional)(
                c.c,
                &vr("seat.z"),
                1,
                &vr("speed"),
                1,
                [1.0; 2].as_ptr(),
                2,
                &mut 0.0,
                1
            )
        )),
    ];
    v.extend(other_type!("Float32", get_float32, set_float32));
    v.extend(other_type!("Int8", get_int8, set_int8));
    v.extend(other_type!("UInt8", get_uint8, set_uint8));
    v.extend(other_type!("Int16", get_int16, set_int16));
    v.extend(other_type!("UInt16", get_uint16, set_uint16));
    v.extend(other_type!("UInt32", get_uint32, set_uint32));
    v.extend(other_type!("Int64", get_int64, set_int64));
    v.extend(other_type!("UInt64", get_uint64, set_uint64));
    v
}

/// Runs every stepping row that applies to `v` between valid steps on `bad` and checks the next
/// valid step against `good`, which never sees a bad call.
fn run_rows(v: Version, ints: &[(&str, i32)]) {
    if v == Version::V3 && api3_or_skip("bad calls while stepping").is_none() {
        return;
    }
    let mut good = Car::new(v, ints);
    let mut bad = Car::new(v, ints);
    good.init();
    bad.init();
    for _ in 0..3 {
        assert_eq!(good.step(), bad.step());
    }
    let mut rows = stepping_rows();
    rows.extend(rows3());
    let mut failures = Vec::new();
    let mut ran = 0;
    for row in &rows {
        if let Some((only, why)) = row.only {
            if only != v {
                eprintln!("skipped under {}: {}: {why}", v.label(), row.what);
                continue;
            }
        }
        ran += 1;
        let names: Vec<String> = row.names.iter().map(|n| adapt(v, n)).collect();
        let before = bad.env.count();
        let status = (row.call)(&bad);
        let log = bad.env.since(before);
        let named = names.is_empty()
            || log
                .iter()
                .any(|m| m.starts_with("3|logStatusError|") && names.iter().all(|n| m.contains(n)));
        let same = good.step() == bad.step();
        if !(status == row.expect && named && same) {
            failures.push(format!(
                "{}: status {status} (want {}), log names {names:?}: {named} {log:?}, next step unchanged: {same}",
                row.what, row.expect
            ));
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {ran} rows failed ({}):\n{}",
        failures.len(),
        v.label(),
        failures.join("\n")
    );
    eprintln!(
        "{ran} bad calls during stepping ({}, {ints:?}): all rejected, state bit-identical",
        v.label()
    );
}

#[test]
fn bad_calls_while_stepping_on_the_builtin_road() {
    run_rows(Version::V2, &[]);
}

#[test]
fn bad_calls_while_stepping_on_an_external_road() {
    run_rows(Version::V2, &[("road.source", 0)]);
}

#[test]
fn fmi3_bad_calls_while_stepping_on_the_builtin_road() {
    run_rows(Version::V3, &[]);
}

#[test]
fn fmi3_bad_calls_while_stepping_on_an_external_road() {
    run_rows(Version::V3, &[("road.source", 0)]);
}

/// Real parameters and inputs by what FMI values they must refuse (from their physical meaning,
/// paper Table 1 and ISO 8608): all refuse NaN and +-inf.
const POSITIVE: &[&str] = &[
    "seat.m",
    "seat.k",
    "body.m",
    "body.I_pitch",
    "body.I_roll",
    "geometry.lf",
    "geometry.lr",
    "geometry.bl",
    "geometry.br",
    "wheel.m",
    "front.k_susp",
    "rear.k_susp",
    "front.k_tire",
    "rear.k_tire",
    "solver.step",
    "newmark.beta",
    "newmark.gamma",
    "road.n_min",
    "road.n_max",
    "road.waviness",
    "exposure.duration",
    "seat.end_stop_gap",
];
/// Zero allowed: no damping, the class's own Gd(n0), independent tracks, standing still.
const NON_NEGATIVE: &[&str] = &[
    "seat.c",
    "front.c_susp",
    "rear.c_susp",
    "front.c_tire",
    "rear.c_tire",
    "road.Gd_n0",
    "road.coherence_cutoff",
];
/// Signed positions, road heights and the coupling ports' forces.
/// Finite within a symmetric range: speed, |speed| <= 277 m/s (negative drives backwards).
const SYMMETRIC: &[&str] = &["speed"];

const ANY_FINITE: &[&str] = &[
    "seat.x",
    "seat.y",
    "seat.h",
    "road.z_fr",
    "road.z_fl",
    "road.z_rr",
    "road.z_rl",
    "road.v_fr",
    "road.v_fl",
    "road.v_rr",
    "road.v_rl",
    "seat_mount.f_z",
    "wheel_fr.f_z",
    "wheel_fl.f_z",
    "wheel_rr.f_z",
    "wheel_rl.f_z",
];

/// The nonlinear elements' Real rows by their meaning: stop gaps and the rebound ratio
/// positive, stop stiffness and damping zero or more (0 = no stop), the curves' points signed
/// (extension positive, compression negative).
fn element_classes() -> (Vec<&'static str>, Vec<&'static str>, Vec<&'static str>) {
    let (mut positive, mut non_negative, mut signed) = (Vec::new(), Vec::new(), Vec::new());
    for r in fullcar::model::elements::PARAMETERS
        .iter()
        .filter(|r| !r.integer)
    {
        let n = r.info.name;
        if n.ends_with("_gap") || n.ends_with(".rebound_ratio") {
            positive.push(n);
        } else if n.ends_with("_stop_k") || n.ends_with("_stop_c") {
            non_negative.push(n);
        } else {
            signed.push(n);
        }
    }
    (positive, non_negative, signed)
}

#[test]
fn every_real_parameter_and_input_refuses_zero_negative_nan_and_inf() {
    parameter_rows(Version::V2);
}

#[test]
fn fmi3_every_real_parameter_and_input_refuses_zero_negative_nan_and_inf() {
    if api3_or_skip("parameter rows").is_some() {
        parameter_rows(Version::V3);
    }
}

fn parameter_rows(v: Version) {
    use fullcar::fmi::schema::{Causality, VarType};
    let settable: Vec<&str> = fullcar::fmi::FULLCAR_INFO
        .variables
        .iter()
        .filter(|v| {
            v.ty == VarType::Real && matches!(v.causality, Causality::Parameter | Causality::Input)
        })
        .map(|v| v.name)
        .collect();
    let (pos, non_neg, sym) = element_classes();
    let positive: Vec<&str> = [POSITIVE, &pos].concat();
    let non_negative: Vec<&str> = [NON_NEGATIVE, &non_neg].concat();
    let mut classified: Vec<&str> =
        [&positive[..], &non_negative, ANY_FINITE, SYMMETRIC, &sym].concat();
    classified.sort();
    let mut all = settable.clone();
    all.sort();
    assert_eq!(classified, all, "every settable Real is classified once");

    let mut car = Car::new(v, &[]);
    // Parameters can be set and read back in initialization mode.
    car.enter(0.0).unwrap();
    let mut rows = 0;
    let mut failures = Vec::new();
    for &name in &settable {
        let start = car.real(name);
        let mut cases = vec![
            (f64::NAN, false),
            (f64::INFINITY, false),
            (f64::NEG_INFINITY, false),
        ];
        // The table's inclusive bounds decide (the physical ranges): the classification above
        // must agree with them, and every bound is probed from both sides.
        let var = fullcar::fmi::FULLCAR_INFO.variable(name).unwrap();
        let (lo, hi) = (var.min, var.max);
        let class_ok = match lo {
            Some(l) if positive.contains(&name) => l > 0.0,
            Some(l) if non_negative.contains(&name) => l == 0.0,
            Some(l) => l < 0.0,
            None => ANY_FINITE.contains(&name),
        };
        assert!(class_ok, "{name}: min {lo:?} disagrees with its class");
        let inside = |v: f64| lo.is_none_or(|l| v >= l) && hi.is_none_or(|h| v <= h);
        let mut probes = vec![0.0, -1.0, -1e-300, -1e300, 1e300, 1e150];
        for b in [lo, hi].into_iter().flatten() {
            probes.extend([b, b * (1.0 + 1e-9) + 1e-300, b * (1.0 - 1e-9) - 1e-300]);
        }
        cases.extend(probes.into_iter().map(|v| (v, inside(v))));
        for (v, accept) in cases {
            rows += 1;
            let before = car.env.count();
            // SAFETY: a live instance.
            let status = unsafe { set1(&car, name, v) };
            let log = car.env.since(before);
            let now = car.real(name);
            // A nonzero road height under the built-in road (road.source = 1) is stored and
            // answered with fmi2Warning naming road.source (once per instance).
            let warned = status == WARNING
                && name.starts_with("road.z_")
                && log.iter().any(|m| m.contains("road.source = 1"));
            let ok = if accept {
                (status == OK || warned) && now.to_bits() == v.to_bits()
            } else {
                status == ERROR
                    && now.to_bits() == start.to_bits()
                    && log.iter().any(|m| {
                        m.starts_with("3|") && m.contains(name) && m.contains(&Num(v).to_string())
                    })
            };
            if !ok {
                failures.push(format!(
                    "{name} = {v}: status {status}, now {now}, log {log:?}"
                ));
            }
            // SAFETY: a live instance.
            assert_eq!(unsafe { set1(&car, name, start) }, OK);
        }
    }
    // Integer selectors outside their declared ranges.
    for (name, bad) in [
        ("solver", [0, 4, -1, i32::MIN, i32::MAX]),
        ("road.source", [-1, 2, 3, i32::MIN, i32::MAX]),
        ("road.class", [0, 9, -5, i32::MIN, i32::MAX]),
        ("road.seed", [-1, -2, i32::MIN, -100, -7]),
    ] {
        let start = car.integer(name);
        for v in bad {
            rows += 1;
            let before = car.env.count();
            let status = car.set_int(name, v);
            let log = car.env.since(before);
            let named = log
                .iter()
                .any(|m| m.contains(name) && m.contains(&v.to_string()));
            if !(status == ERROR && named && car.integer(name) == start) {
                failures.push(format!("{name} = {v}: status {status}, log {log:?}"));
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {rows} rows failed:\n{}",
        failures.len(),
        failures.join("\n")
    );
    // Nothing refused was kept: the run equals a fresh default instance's, bit for bit.
    assert_eq!(car.exit(), OK);
    let mut fresh = Car::new(v, &[]);
    fresh.init();
    for _ in 0..5 {
        assert_eq!(car.step(), fresh.step());
    }
    eprintln!(
        "{rows} bad parameter values refused with the variable and value named ({})",
        v.label()
    );
}

/// A positive but absurdly small internal step is refused when set (with the allowed
/// range), so no fmi2DoStep can turn into billions of internal steps; the smallest allowed works.
#[test]
fn internal_steps_below_a_microsecond_are_refused() {
    tiny_steps(Version::V2);
}

#[test]
fn fmi3_internal_steps_below_a_microsecond_are_refused() {
    if api3_or_skip("tiny steps").is_some() {
        tiny_steps(Version::V3);
    }
}

fn tiny_steps(v: Version) {
    let mut car = Car::new(v, &[]);
    car.enter(0.0).unwrap();
    for h in [2.3e-13, 1e-9, 9.99e-7] {
        let before = car.env.count();
        assert_eq!(car.set("solver.step", h), ERROR, "{h}");
        let log = car.env.since(before);
        assert!(
            log.iter().any(|m| m.starts_with("3|")
                && m.contains("solver.step")
                && m.contains(&Num(h).to_string())
                && m.contains("[1e-6, 1]")),
            "{log:?}"
        );
        assert_eq!(car.real("solver.step"), 0.001);
    }
    assert_eq!(car.set("solver.step", fullcar::solver::MIN_STEP), OK);
    assert_eq!(car.exit(), OK);
    assert_eq!(car.step_at(0.0, 1e-3), OK);
}

#[test]
fn bad_instantiation_arguments_return_null_with_a_reason() {
    let api = api();
    let guid = CString::new(Fmi::guid()).unwrap();
    let wrong = c"{00000000-0000-0000-0000-000000000000}";
    let comfort_guid = CString::new(fullcar::fmi::companion_tables::COMFORT_INFO.guid()).unwrap();
    let rows: [(&str, &std::ffi::CStr, c_int, *const std::ffi::c_char, &str); 7] = [
        ("wrong GUID", c"x", 1, wrong.as_ptr(), "GUID"),
        ("GUID NULL", c"x", 1, null(), "fmuGUID is NULL"),
        (
            "fmuType ModelExchange of the Comfort meter",
            c"x",
            0,
            comfort_guid.as_ptr(),
            "Co-Simulation only",
        ),
        ("fmuType 2", c"x", 2, guid.as_ptr(), "fmuType = 2"),
        ("fmuType -1", c"x", -1, guid.as_ptr(), "fmuType = -1"),
        ("instance name empty", c"", 1, guid.as_ptr(), "instanceName"),
        (
            "GUID of another version",
            c"x",
            1,
            c"{FullCar}".as_ptr(),
            "matches no model",
        ),
    ];
    for (what, name, ty, g, reason) in rows {
        let env = Env::new();
        // SAFETY: NULL or valid strings, callbacks alive during the call.
        let c = unsafe { (api.instantiate)(name.as_ptr(), ty, g, null(), env.callbacks(), 0, 0) };
        let log = env.since(0);
        assert!(
            c.is_null()
                && log
                    .iter()
                    .any(|m| m.starts_with("3|logStatusError|") && m.contains(reason)),
            "{what}: {c:?} {log:?}"
        );
    }
    let env = Env::new();
    // SAFETY: instance name NULL is refused before use.
    let c = unsafe { (api.instantiate)(null(), 1, guid.as_ptr(), null(), env.callbacks(), 0, 0) };
    assert!(
        c.is_null() && env.since(0).iter().any(|m| m.contains("instanceName")),
        "instance name NULL"
    );
    // SAFETY: NULL callbacks are refused before use (nothing to log through).
    let c = unsafe { (api.instantiate)(c"x".as_ptr(), 1, guid.as_ptr(), null(), null(), 0, 0) };
    assert!(c.is_null(), "NULL callbacks");
    // A NULL logger is tolerated: the FMU works and refuses bad calls silently.
    let quiet = Env::with_logger(false);
    // SAFETY: valid strings and callbacks.
    let c = unsafe {
        (api.instantiate)(
            c"q".as_ptr(),
            1,
            guid.as_ptr(),
            null(),
            quiet.callbacks(),
            0,
            1,
        )
    };
    assert!(!c.is_null());
    // SAFETY: a live instance, freed once.
    unsafe {
        assert_eq!(
            (api.do_step)(c, 0.0, H, 1),
            ERROR,
            "NULL logger: still refused"
        );
        assert_eq!(
            (api.setup_experiment)(c, 0, 0.0, 0.0, 0, 0.0),
            OK,
            "NULL logger: usable"
        );
        (api.free_instance)(c);
    }
    // A resource location that is not a file: URI is a warning, not a failure.
    let env = Env::new();
    // SAFETY: valid strings and callbacks.
    let c = unsafe {
        (api.instantiate)(
            c"r".as_ptr(),
            1,
            guid.as_ptr(),
            c"http://x".as_ptr(),
            env.callbacks(),
            0,
            0,
        )
    };
    assert!(
        !c.is_null()
            && env
                .since(0)
                .iter()
                .any(|m| m.starts_with(&format!("{WARNING}|")))
    );
    // SAFETY: live, freed once.
    unsafe { (api.free_instance)(c) };
}

#[test]
fn null_and_foreign_instances_are_refused_by_every_function() {
    let api = api();
    for c in [null_mut(), foreign()] {
        // SAFETY: the FMU checks the instance pointer (NULL, alignment, magic word) first.
        let s = unsafe {
            [
                (api.set_debug_logging)(c, 0, 0, null()),
                (api.setup_experiment)(c, 0, 0.0, 0.0, 0, 0.0),
                (api.enter_init)(c),
                (api.exit_init)(c),
                (api.terminate)(c),
                (api.reset)(c),
                (api.cancel_step)(c),
                (api.get_real)(c, &100, 1, &mut 0.0),
                (api.get_integer)(c, &1, 1, &mut 0),
                (api.get_boolean)(c, &1, 1, &mut 0),
                (api.get_string)(c, &1, 1, &mut null()),
                (api.set_real)(c, &60, 1, &1.0),
                (api.set_integer)(c, &1, 1, &1),
                (api.set_boolean)(c, &1, 1, &1),
                (api.set_string)(c, &1, 1, &c"x".as_ptr()),
                (api.get_state)(c, &mut null_mut()),
                (api.set_state)(c, null_mut()),
                (api.free_state)(c, &mut null_mut()),
                (api.state_size)(c, null_mut(), &mut 0),
                (api.serialize)(c, null_mut(), null_mut(), 0),
                (api.deserialize)(c, null(), 0, &mut null_mut()),
                (api.directional)(c, null(), 0, null(), 0, null(), null_mut()),
                (api.set_input_derivatives)(c, null(), 0, null(), null()),
                (api.get_output_derivatives)(c, null(), 0, null(), null_mut()),
                (api.do_step)(c, 0.0, H, 1),
                (api.get_status)(c, 0, &mut 0),
                (api.get_real_status)(c, 2, &mut 0.0),
                (api.get_integer_status)(c, 0, &mut 0),
                (api.get_boolean_status)(c, 4, &mut 0),
                (api.get_string_status)(c, 1, &mut null()),
            ]
        };
        assert!(s.iter().all(|&s| s == ERROR), "{c:?}: {s:?}");
        // SAFETY: refused like the others (no return value to check; it must not crash).
        unsafe { (api.free_instance)(c) };
    }
}

#[test]
fn bad_experiment_setup_is_refused_and_a_good_one_still_works() {
    experiment_rows(Version::V2);
}

/// Under FMI 3.0 the experiment is an argument of fmi3EnterInitializationMode: the same checks.
#[test]
fn fmi3_bad_experiment_is_refused_and_a_good_one_still_works() {
    if api3_or_skip("experiment rows").is_some() {
        experiment_rows(Version::V3);
    }
}

fn experiment_rows(v: Version) {
    let car = Car::new(v, &[]);
    for (what, t0, stop, names) in [
        ("startTime NaN", f64::NAN, None, ["startTime", "NaN"]),
        ("startTime inf", f64::INFINITY, None, ["startTime", "inf"]),
        (
            "stopTime < startTime",
            1.0,
            Some(0.5),
            ["stopTime = 0.5", "startTime = 1"],
        ),
        ("stopTime NaN", 0.0, Some(f64::NAN), ["stopTime", "NaN"]),
    ] {
        let before = car.env.count();
        let s = car.enter_with(t0, stop);
        let log = car.env.since(before);
        assert!(
            s == ERROR && log.iter().any(|m| names.iter().all(|n| m.contains(n))),
            "{what} ({}): {s} {log:?}",
            v.label()
        );
    }
    assert_eq!(car.exit(), ERROR, "exit before enter");
    assert_eq!(car.enter_with(2.0, Some(2.05)), OK);
    assert_eq!(car.exit(), OK);
    assert_eq!(car.step_at(2.0, 0.03), OK);
    assert_eq!(car.step_at(2.03, 0.03), ERROR, "past stopTime");
    assert_eq!(car.step_at(2.03, 0.02), OK, "up to stopTime");
}

/// A step whose motion stops being finite (here: a road input so high that the tire forces
/// overflow) is an error with the reason, never NaN outputs with OK; the instance is then in the
/// Error state until Reset or a saved state.
#[test]
fn a_step_that_diverges_is_reported_and_recoverable() {
    diverge(Version::V2);
}

#[test]
fn fmi3_a_step_that_diverges_is_reported_and_recoverable() {
    if api3_or_skip("divergence").is_some() {
        diverge(Version::V3);
    }
}

fn diverge(v: Version) {
    let mut car = Car::new(v, &[("road.source", 0)]);
    car.init();
    car.step();
    let saved = car.state();
    assert_eq!(car.set("road.z_fr", 1e307), OK, "finite: accepted when set");
    let before = car.env.count();
    let s = car.step_at(car.t, H);
    let log = car.env.since(before);
    assert!(
        s == ERROR && log.iter().any(|m| m.contains("is not finite")),
        "{s} {log:?}"
    );
    let before = car.env.count();
    assert_eq!(car.step_at(car.t, H), ERROR, "Error state");
    let log = car.env.since(before);
    assert!(
        log.iter().any(|m| m.contains("not allowed in state Error")),
        "{log:?}"
    );
    // Setting a saved state is allowed in the Error state.
    assert_eq!(car.set_state(saved), OK);
    car.free(saved);
    let mut fresh = Car::new(v, &[("road.source", 0)]);
    fresh.init();
    fresh.step();
    assert_eq!(car.step(), fresh.step(), "recovered from the saved state");
}

/// Every declared road.class (1..8 = A..H, ISO 8608) initializes and steps: classes F-H were
/// refused at ExitInitializationMode because road.Gd_n0 was capped at 0.01 m^3 while ISO
/// 8608 class H's geometric mean is 262144e-6 m^3 (found by tests/hosts/test_determinism.py).
#[test]
fn every_iso_8608_class_initializes_and_steps() {
    for class in 1..=8 {
        let mut car = Car::new(Version::V2, &[("road.class", class)]);
        car.init();
        let y = car.step();
        assert!(
            y.iter().all(|b| f64::from_bits(*b).is_finite()),
            "class {class}"
        );
    }
}

/// The bad-call table for every model (FullCar, Seat, Tire; a new model is one more entry of
/// `cases::MODELS`): each bad call returns fmi2Error with a message naming what was wrong, and
/// leaves the instance as it was: the next valid step equals, bit for bit, that of a twin that
/// never saw it.
#[test]
fn every_model_refuses_bad_calls_and_stays_as_it_was() {
    model_rows(Version::V2);
}

#[test]
fn fmi3_every_model_refuses_bad_calls_and_stays_as_it_was() {
    if api3_or_skip("model rows").is_some() {
        model_rows(Version::V3);
    }
}

/// Rows of the table below that FMI 3.0 has no call for.
const MODEL_ROWS_NOT_IN_3: &[(&str, &str)] = &[
    (
        "SetupExperiment while stepping",
        "the experiment is an argument of fmi3EnterInitializationMode",
    ),
    ("CancelStep", "FMI 3.0 has no fmi3CancelStep"),
];

fn model_rows(ver: Version) {
    use fmi_support::cases::{outputs_of, MODELS};
    type Row = (
        &'static str,
        &'static [&'static str],
        fn(&mut Unit) -> c_int,
    );
    let rows: &[Row] = &[
        ("step of 0", &["communicationStepSize = 0"], |u| u.step(0.0)),
        ("step of NaN", &["communicationStepSize = NaN"], |u| {
            u.step(f64::NAN)
        }),
        ("step of -1", &["communicationStepSize = -1"], |u| {
            u.step(-1.0)
        }),
        ("step of 1e300 s", &["1e7", "fmi?DoStep"], |u| u.step(1e300)),
        (
            "communication point ahead",
            &["currentCommunicationPoint", "differs"],
            |u| {
                let t = u.t;
                u.t = t + 0.5;
                let s = u.step(0.01);
                u.t = t;
                s
            },
        ),
        ("GetReal unknown vr", &["fmi?GetReal", "12345"], |u| {
            u.get_vr(12345).err().unwrap_or(OK)
        }),
        ("SetReal vr NULL", &["fmi?SetReal", "vr", "NULL"], |u| {
            // SAFETY: NULL is refused before use.
            unsafe { u.set_real_raw(null(), 1, &1.0) }
        }),
        ("SetReal NaN input", &["NaN"], |u| {
            let input = u
                .info
                .variables
                .iter()
                .find(|v| v.causality == fullcar::fmi::schema::Causality::Input)
                .unwrap();
            u.set(input.name, f64::NAN)
        }),
        (
            "SetReal fixed parameter after init",
            &["fixed parameter"],
            |u| {
                // The first Real parameter (Comfort's first variable is an Integer).
                let p = u
                    .info
                    .variables
                    .iter()
                    .find(|v| {
                        v.ty == fullcar::fmi::schema::VarType::Real
                            && v.causality == fullcar::fmi::schema::Causality::Parameter
                    })
                    .expect("a Real parameter")
                    .name;
                u.set(p, 1.0)
            },
        ),
        ("SetInteger unknown vr", &["fmi?SetInteger", "999"], |u| {
            u.set_int_vr(999, 1)
        }),
        ("SetFMUstate(NULL)", &["fmi?SetFMUstate", "NULL"], |u| {
            u.set_state(null_mut())
        }),
        (
            "FreeFMUstate(foreign)",
            &["fmi?FreeFMUstate", "not a state"],
            |u| {
                // SAFETY: the FMU checks the magic word before use.
                unsafe { u.free_state_raw(&mut foreign()) }
            },
        ),
        (
            "DeSerializeFMUstate garbage",
            &["fmi?DeSerializeFMUstate", "rejected"],
            |u| u.deserialize(&[7u8; 64]).err().unwrap_or(OK),
        ),
        ("DeSerializeFMUstate truncated", &["rejected"], |u| {
            let b = u.blob();
            u.deserialize(&b[..b.len() - 8]).err().unwrap_or(OK)
        }),
        (
            "DeSerializeFMUstate with state code 8",
            &["state code 8"],
            |u| {
                let mut b = u.blob();
                fmi_support::cases::set_word(&mut b, 0, 8.0);
                u.deserialize(&b).err().unwrap_or(OK)
            },
        ),
        ("DeSerializeFMUstate with a time NaN", &["rejected"], |u| {
            let mut b = u.blob();
            fmi_support::cases::set_word(&mut b, 1, f64::NAN);
            u.deserialize(&b).err().unwrap_or(OK)
        }),
        (
            "DeSerializeFMUstate with the model time bit-flipped",
            &["rejected"],
            |u| {
                let mut b = u.blob();
                let k = fmi_support::cases::model_word(u.info);
                fmi_support::cases::flip(&mut b, k, 1 << 62);
                u.deserialize(&b).err().unwrap_or(OK)
            },
        ),
        (
            "SetupExperiment while stepping",
            &["fmi?SetupExperiment", "StepComplete"],
            |u| {
                // SAFETY: a live instance.
                unsafe { (u.api.setup_experiment)(u.c, 0, 0.0, 0.0, 0, 0.0) }
            },
        ),
        ("CancelStep", &["fmi?CancelStep"], |u| {
            // SAFETY: a live instance.
            unsafe { (u.api.cancel_step)(u.c) }
        }),
    ];
    let mut failures = Vec::new();
    let mut n = 0;
    for model in MODELS {
        let (mut good, mut bad) = (Unit::new_in(model, ver), Unit::new_in(model, ver));
        good.init(0.0).unwrap();
        bad.init(0.0).unwrap();
        let outs = outputs_of(model);
        for (what, names, call) in rows {
            // The Tire is algebraic (no internal steps): any finite step is one evaluation.
            if model.model_name == "Tire" && what.starts_with("step of 1e300") {
                continue;
            }
            if ver == Version::V3 {
                if let Some((_, why)) = MODEL_ROWS_NOT_IN_3.iter().find(|r| r.0 == *what) {
                    eprintln!("skipped under FMI 3.0: {what}: {why}");
                    continue;
                }
            }
            n += 1;
            let names: Vec<String> = names.iter().map(|n| adapt(ver, n)).collect();
            let names: Vec<&str> = names.iter().map(String::as_str).collect();
            if let Err(e) = bad.expect(what, ERROR, &names, call) {
                failures.push(format!("{}: {e}", model.model_name));
            }
            assert_eq!(good.step(H), OK);
            assert_eq!(
                bad.step(H),
                OK,
                "{} after {what}: {:?}",
                model.model_name,
                bad.env.since(0)
            );
            let bits = |u: &Unit| {
                u.outputs()
                    .unwrap()
                    .iter()
                    .map(|x| x.to_bits())
                    .collect::<Vec<_>>()
            };
            if bits(&good) != bits(&bad) {
                failures.push(format!(
                    "{} {what}: the next step differs ({} outputs)",
                    model.model_name,
                    outs.len()
                ));
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {n} rows failed ({}):\n{}",
        failures.len(),
        ver.label(),
        failures.join("\n")
    );
}

/// FMI 3.0 instantiation: a wrong, NULL or FMI 2.0 identifier, an empty or NULL name, and
/// scheduled execution (not provided) return NULL with the reason logged; a NULL logger is
/// tolerated; eventModeUsed and earlyReturnAllowed are accepted (unused: no event mode, no early
/// return).
#[test]
fn fmi3_bad_instantiation_arguments_return_null_with_a_reason() {
    let Some(a) = api3_or_skip("fmi3 instantiation") else {
        return;
    };
    let info = &fullcar::fmi::FULLCAR_INFO;
    let token = CString::new(info.instantiation_token()).unwrap();
    let guid = CString::new(info.guid()).unwrap();
    let wrong = c"{00000000-0000-0000-0000-000000000000}";
    let rows: [(&str, *const std::ffi::c_char, *const std::ffi::c_char); 5] = [
        ("wrong token", c"x".as_ptr(), wrong.as_ptr()),
        ("token NULL", c"x".as_ptr(), null()),
        ("the FMI 2.0 GUID", c"x".as_ptr(), guid.as_ptr()),
        ("instance name empty", c"".as_ptr(), token.as_ptr()),
        ("instance name NULL", null(), token.as_ptr()),
    ];
    for (what, name, tok) in rows {
        for me in [false, true] {
            let env = Env::new();
            // SAFETY: NULL or valid strings; the environment outlives the call.
            let c = unsafe {
                if me {
                    (a.instantiate_me)(
                        name,
                        tok,
                        null(),
                        false,
                        false,
                        env.instance_env(),
                        env.logger3(),
                    )
                } else {
                    (a.instantiate_cs)(
                        name,
                        tok,
                        null(),
                        false,
                        false,
                        false,
                        false,
                        null(),
                        0,
                        env.instance_env(),
                        env.logger3(),
                        None,
                    )
                }
            };
            let log = env.since(0);
            assert!(
                c.is_null() && log.iter().any(|m| m.starts_with("3|")),
                "{what} (ME {me}): {c:?} {log:?}"
            );
        }
    }
    let env = Env::new();
    // SAFETY: valid strings; the environment outlives the call.
    let c = unsafe {
        (a.instantiate_se)(
            c"x".as_ptr(),
            token.as_ptr(),
            null(),
            false,
            false,
            env.instance_env(),
            env.logger3(),
            None,
            None,
            None,
        )
    };
    assert!(
        c.is_null()
            && env
                .since(0)
                .iter()
                .any(|m| m.starts_with("3|") && m.contains("fmi3InstantiateScheduledExecution")),
        "scheduled execution: {c:?} {:?}",
        env.since(0)
    );
    // A NULL logger, event mode and early return requested, a native resource path: works, and
    // refuses bad calls silently.
    let quiet = Env::with_logger(false);
    // SAFETY: valid strings; the environment outlives the instance.
    let c = unsafe {
        (a.instantiate_cs)(
            c"q".as_ptr(),
            token.as_ptr(),
            c"/tmp/resources".as_ptr(),
            false,
            true,
            true,
            true,
            null(),
            0,
            quiet.instance_env(),
            None,
            None,
        )
    };
    assert!(!c.is_null());
    let (mut b1, mut b2, mut b3, mut t) = (false, false, false, 0.0);
    // SAFETY: a live instance, freed once.
    unsafe {
        assert_eq!(
            (a.do_step)(c, 0.0, H, true, &mut b1, &mut b2, &mut b3, &mut t),
            ERROR,
            "NULL logger: still refused"
        );
        assert_eq!(
            (a.enter_init)(c, false, 0.0, 0.0, false, 0.0),
            OK,
            "NULL logger: usable"
        );
        (a.free_instance)(c);
    }
}

/// NULL and foreign instance pointers are refused by every fmi3 function that takes an instance
/// (fmi3Error; fmi3FreeInstance returns nothing and must not crash).
#[test]
fn fmi3_null_and_foreign_instances_are_refused_by_every_function() {
    let Some(a) = api3_or_skip("fmi3 foreign instances") else {
        return;
    };
    let (mut b, mut x, mut n, mut p, mut u, mut q) = (
        [false; 5],
        [0.0f64; 4],
        0usize,
        null(),
        [0u64; 2],
        [0 as c_int; 2],
    );
    for c in [null_mut(), foreign()] {
        let mut st = null_mut();
        let vr: Vr = 100;
        // SAFETY: the FMU checks the instance pointer (NULL, alignment, magic word) first.
        let s: Vec<(&str, c_int)> = unsafe {
            let mut d = [false; 5];
            let [b0, b1, b2, b3, b4] = &mut d;
            vec![
                (
                    "SetDebugLogging",
                    (a.set_debug_logging)(c, false, 0, null()),
                ),
                (
                    "EnterInitializationMode",
                    (a.enter_init)(c, false, 0.0, 0.0, false, 0.0),
                ),
                ("ExitInitializationMode", (a.exit_init)(c)),
                ("EnterEventMode", (a.enter_event_mode)(c)),
                ("Terminate", (a.terminate)(c)),
                ("Reset", (a.reset)(c)),
                (
                    "GetFloat32",
                    (a.get_float32)(c, &vr, 1, x.as_mut_ptr().cast(), 1),
                ),
                ("GetFloat64", (a.get_float64)(c, &vr, 1, x.as_mut_ptr(), 1)),
                ("GetInt8", (a.get_int8)(c, &vr, 1, x.as_mut_ptr().cast(), 1)),
                (
                    "GetUInt8",
                    (a.get_uint8)(c, &vr, 1, x.as_mut_ptr().cast(), 1),
                ),
                (
                    "GetInt16",
                    (a.get_int16)(c, &vr, 1, x.as_mut_ptr().cast(), 1),
                ),
                (
                    "GetUInt16",
                    (a.get_uint16)(c, &vr, 1, x.as_mut_ptr().cast(), 1),
                ),
                (
                    "GetInt32",
                    (a.get_int32)(c, &vr, 1, x.as_mut_ptr().cast(), 1),
                ),
                (
                    "GetUInt32",
                    (a.get_uint32)(c, &vr, 1, x.as_mut_ptr().cast(), 1),
                ),
                (
                    "GetInt64",
                    (a.get_int64)(c, &vr, 1, x.as_mut_ptr().cast(), 1),
                ),
                (
                    "GetUInt64",
                    (a.get_uint64)(c, &vr, 1, x.as_mut_ptr().cast(), 1),
                ),
                ("GetBoolean", (a.get_boolean)(c, &vr, 1, b.as_mut_ptr(), 1)),
                ("GetString", (a.get_string)(c, &vr, 1, &mut p, 1)),
                (
                    "GetBinary",
                    (a.get_binary)(c, &vr, 1, &mut n, &mut null(), 1),
                ),
                ("GetClock", (a.get_clock)(c, &vr, 1, b.as_mut_ptr())),
                (
                    "SetFloat32",
                    (a.set_float32)(c, &vr, 1, x.as_ptr().cast(), 1),
                ),
                ("SetFloat64", (a.set_float64)(c, &vr, 1, x.as_ptr(), 1)),
                ("SetInt8", (a.set_int8)(c, &vr, 1, x.as_ptr().cast(), 1)),
                ("SetUInt8", (a.set_uint8)(c, &vr, 1, x.as_ptr().cast(), 1)),
                ("SetInt16", (a.set_int16)(c, &vr, 1, x.as_ptr().cast(), 1)),
                ("SetUInt16", (a.set_uint16)(c, &vr, 1, x.as_ptr().cast(), 1)),
                ("SetInt32", (a.set_int32)(c, &vr, 1, x.as_ptr().cast(), 1)),
                ("SetUInt32", (a.set_uint32)(c, &vr, 1, x.as_ptr().cast(), 1)),
                ("SetInt64", (a.set_int64)(c, &vr, 1, x.as_ptr().cast(), 1)),
                ("SetUInt64", (a.set_uint64)(c, &vr, 1, x.as_ptr().cast(), 1)),
                ("SetBoolean", (a.set_boolean)(c, &vr, 1, b.as_ptr(), 1)),
                ("SetString", (a.set_string)(c, &vr, 1, &c"x".as_ptr(), 1)),
                (
                    "SetBinary",
                    (a.set_binary)(c, &vr, 1, &1, &[1u8].as_ptr(), 1),
                ),
                ("SetClock", (a.set_clock)(c, &vr, 1, b.as_ptr())),
                (
                    "GetNumberOfVariableDependencies",
                    (a.get_number_of_variable_dependencies)(c, vr, &mut n),
                ),
                (
                    "GetVariableDependencies",
                    (a.get_variable_dependencies)(c, vr, &mut n, &mut 0, &mut n, q.as_mut_ptr(), 1),
                ),
                ("GetFMUState", (a.get_state)(c, &mut st)),
                ("SetFMUState", (a.set_state)(c, null_mut())),
                ("FreeFMUState", (a.free_state)(c, &mut st)),
                (
                    "SerializedFMUStateSize",
                    (a.state_size)(c, null_mut(), &mut n),
                ),
                (
                    "SerializeFMUState",
                    (a.serialize)(c, null_mut(), null_mut(), 0),
                ),
                (
                    "DeserializeFMUState",
                    (a.deserialize)(c, null(), 0, &mut st),
                ),
                (
                    "GetDirectionalDerivative",
                    (a.directional)(c, null(), 0, null(), 0, null(), 0, null_mut(), 0),
                ),
                (
                    "GetAdjointDerivative",
                    (a.adjoint)(c, null(), 0, null(), 0, null(), 0, null_mut(), 0),
                ),
                ("EnterConfigurationMode", (a.enter_configuration_mode)(c)),
                ("ExitConfigurationMode", (a.exit_configuration_mode)(c)),
                (
                    "GetIntervalDecimal",
                    (a.get_interval_decimal)(c, &vr, 1, x.as_mut_ptr(), q.as_mut_ptr()),
                ),
                (
                    "GetIntervalFraction",
                    (a.get_interval_fraction)(
                        c,
                        &vr,
                        1,
                        u.as_mut_ptr(),
                        u.as_mut_ptr(),
                        q.as_mut_ptr(),
                    ),
                ),
                (
                    "GetShiftDecimal",
                    (a.get_shift_decimal)(c, &vr, 1, x.as_mut_ptr()),
                ),
                (
                    "GetShiftFraction",
                    (a.get_shift_fraction)(c, &vr, 1, u.as_mut_ptr(), u.as_mut_ptr()),
                ),
                (
                    "SetIntervalDecimal",
                    (a.set_interval_decimal)(c, &vr, 1, x.as_ptr()),
                ),
                (
                    "SetIntervalFraction",
                    (a.set_interval_fraction)(c, &vr, 1, u.as_ptr(), u.as_ptr()),
                ),
                (
                    "SetShiftDecimal",
                    (a.set_shift_decimal)(c, &vr, 1, x.as_ptr()),
                ),
                (
                    "SetShiftFraction",
                    (a.set_shift_fraction)(c, &vr, 1, u.as_ptr(), u.as_ptr()),
                ),
                ("EvaluateDiscreteStates", (a.evaluate_discrete_states)(c)),
                (
                    "UpdateDiscreteStates",
                    (a.update_discrete_states)(c, b0, b1, b2, b3, b4, &mut x[0]),
                ),
                ("EnterContinuousTimeMode", (a.enter_continuous_time_mode)(c)),
                (
                    "CompletedIntegratorStep",
                    (a.completed_integrator_step)(c, true, &mut false, &mut false),
                ),
                ("SetTime", (a.set_time)(c, 0.0)),
                (
                    "SetContinuousStates",
                    (a.set_continuous_states)(c, x.as_ptr(), 1),
                ),
                (
                    "GetContinuousStateDerivatives",
                    (a.get_derivatives)(c, x.as_mut_ptr(), 1),
                ),
                (
                    "GetEventIndicators",
                    (a.get_event_indicators)(c, x.as_mut_ptr(), 0),
                ),
                (
                    "GetContinuousStates",
                    (a.get_continuous_states)(c, x.as_mut_ptr(), 1),
                ),
                (
                    "GetNominalsOfContinuousStates",
                    (a.get_nominals)(c, x.as_mut_ptr(), 1),
                ),
                (
                    "GetNumberOfEventIndicators",
                    (a.get_number_of_event_indicators)(c, &mut n),
                ),
                (
                    "GetNumberOfContinuousStates",
                    (a.get_number_of_continuous_states)(c, &mut n),
                ),
                ("EnterStepMode", (a.enter_step_mode)(c)),
                (
                    "GetOutputDerivatives",
                    (a.get_output_derivatives)(c, &vr, 1, &1, x.as_mut_ptr(), 1),
                ),
                (
                    "DoStep",
                    (a.do_step)(
                        c, 0.0, H, true, &mut false, &mut false, &mut false, &mut 0.0,
                    ),
                ),
                (
                    "ActivateModelPartition",
                    (a.activate_model_partition)(c, 1, 0.0),
                ),
            ]
        };
        // Every function of fmi3Functions.h but fmi3GetVersion, the three instantiations and
        // fmi3FreeInstance.
        assert_eq!(s.len(), fmi_support::raw3::NAMES.len() - 5);
        let wrong: Vec<_> = s.iter().filter(|r| r.1 != ERROR).collect();
        assert!(wrong.is_empty(), "{c:?}: {wrong:?}");
        // SAFETY: refused like the others (no return value to check; it must not crash).
        unsafe { (a.free_instance)(c) };
    }
    // SAFETY: no arguments; a static string.
    let version = unsafe { std::ffi::CStr::from_ptr((a.get_version)()) };
    assert_eq!(version.to_str(), Ok("3.0"));
}
