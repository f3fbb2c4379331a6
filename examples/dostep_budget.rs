//! Drives FullCar.fmu's fmi2DoStep through the C API for the instruction-count guard
//! (tests/loop_budget.rs) and scripts/bench_loop.sh:
//! `dostep_budget SOLVER SECONDS [COMM_STEP]` instantiates FullCar (Co-Simulation, built-in class
//! E road at 10 m/s, h = 1 ms), sets `solver` (1 Newmark, 2 central differences, 3 state space),
//! initializes and calls fmi2DoStep every COMM_STEP seconds (default 0.01, ten internal steps)
//! up to SECONDS, reading no output in between (the host's own work is not the FMU's). Two runs
//! of different lengths under callgrind give the instructions per internal step of DoStep.

#[path = "../tests/fmi_support/mod.rs"]
mod fmi_support;

use fmi_support::*;
use std::ffi::c_int;

fn main() {
    let mut args = std::env::args().skip(1);
    let solver: c_int = args.next().map_or(3, |a| a.parse().expect("SOLVER"));
    let seconds: f64 = args.next().map_or(1.0, |a| a.parse().expect("SECONDS"));
    let h: f64 = args.next().map_or(0.01, |a| a.parse().expect("COMM_STEP"));
    let fmi = Fmi::load();
    let i = fmi.instantiate("budget");
    assert_eq!(i.set_integer(&[vr("solver")], &[solver]), OK);
    i.init();
    // SAFETY: the library is already loaded (this returns the same handle); fmi2DoStep has this
    // signature (fmi2FunctionTypes.h). Resolved once, so the loop measures the FMU, not dlsym.
    let lib = unsafe { libloading::Library::new(lib_path()) }.expect("dlopen libfullcar.so");
    // SAFETY: as above.
    let do_step: libloading::Symbol<unsafe extern "C" fn(Comp, f64, f64, c_int) -> c_int> =
        unsafe { lib.get(b"fmi2DoStep") }.expect("fmi2DoStep");
    let n = (seconds / h).round() as u64;
    for k in 0..n {
        // SAFETY: a live, initialized instance.
        let s = unsafe { do_step(i.c, k as f64 * h, h, 1) };
        assert!(
            s == OK || s == WARNING,
            "fmi2DoStep returned {s}: {:?}",
            i.messages()
        );
    }
    println!("{n} DoSteps of {h} s, solver {solver}");
}
