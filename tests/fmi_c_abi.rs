//! The FMU through its C ABI, loaded with dlopen like a host.

mod fmi_support;
use fmi_support::*;

const H: f64 = 0.01;

#[test]
fn full_lifecycle_with_variable_steps() {
    let fmi = Fmi::load();
    let i = fmi.instantiate("car");
    assert_eq!(i.setup(0.0, Some(1.0)), OK);
    assert_eq!(i.enter(), OK);
    // Calculated parameters are available in initialization mode.
    let f = i
        .get_real(&[vr("modal.f1"), vr("modal.f8"), vr("solver.cfd_max_step")])
        .unwrap();
    assert!(f[0] > 0.0 && f[1] > f[0] && f[2] > 0.0, "{f:?}");
    assert_eq!(i.exit(), OK);
    // Steps that are not multiples of solver.step, of varying size, accumulated as t += h.
    let mut t = 0.0;
    for h in [0.0037, 0.01, 0.0251, 0.001, 0.3] {
        assert_eq!(i.do_step(t, h), OK, "{:?}", i.messages());
        t += h;
    }
    let (s, last) = i.real_status(2);
    assert_eq!(s, OK);
    assert!((last - t).abs() < 1e-12, "{last} vs {t}");
    let y = i.get_real(&outputs()).unwrap();
    assert!(y.iter().all(|v| v.is_finite()));
    assert_ne!(y[0], 0.0, "the built-in road moves the seat");
    // A step past stopTime is refused.
    assert_eq!(i.do_step(t, 1.0), ERROR);
    assert!(i.last_error().contains("stopTime"), "{}", i.last_error());
    // Never asynchronous: status queries say so, cancel is illegal.
    assert_eq!(i.status(0), DISCARD);
    assert_eq!(i.cancel(), ERROR);
    assert_eq!(i.terminate(), OK);
    assert!(
        i.get_real(&outputs()).is_ok(),
        "values stay readable after fmi2Terminate"
    );
    assert_eq!(i.do_step(t, H), ERROR);
}

#[test]
fn wrong_guid_is_refused_with_a_logged_reason() {
    let fmi = Fmi::load();
    let log = fmi
        .instantiate_with("x", "{00000000-0000-0000-0000-000000000000}", None)
        .err()
        .expect("NULL");
    let msgs = log.0.lock().unwrap().clone();
    assert!(
        msgs.iter()
            .any(|m| m.starts_with("3|logStatusError|") && m.contains("GUID")),
        "{msgs:?}"
    );
}

#[test]
fn illegal_call_order_is_an_error_not_a_crash() {
    let fmi = Fmi::load();
    let i = fmi.instantiate("order");
    assert_eq!(i.do_step(0.0, H), ERROR);
    assert!(
        i.last_error().contains("DoStep") && i.last_error().contains("Instantiated"),
        "{}",
        i.last_error()
    );
    assert_eq!(i.exit(), ERROR);
    assert!(i.get_real(&[vr("seat.z")]).is_err());
    assert_eq!(i.enter(), OK);
    assert_eq!(
        i.setup(0.0, None),
        ERROR,
        "fmi2SetupExperiment only before initialization"
    );
    assert_eq!(i.exit(), OK);
    assert_eq!(
        i.do_step(0.5, H),
        ERROR,
        "communication point must match the FMU's time"
    );
    assert!(i.last_error().contains("differs"), "{}", i.last_error());
    assert_eq!(i.do_step(0.0, -H), ERROR);
    assert_eq!(i.do_step(0.0, H), OK);
}

#[test]
fn bad_values_are_rejected_and_leave_the_instance_unchanged() {
    let fmi = Fmi::load();
    let i = fmi.instantiate("bad");
    for (name, v) in [
        ("seat.m", -1.0),
        ("seat.k", 0.0),
        ("body.m", f64::NAN),
        ("solver.step", 0.0),
        ("speed", -300.0),
    ] {
        assert_eq!(i.set_real(&[vr(name)], &[v]), ERROR, "{name} = {v}");
        let e = i.last_error();
        assert!(e.contains(name) && e.contains(&v.to_string()), "{e}");
    }
    // All or nothing: a good value in the same call is not stored either.
    assert_eq!(
        i.set_real(&[vr("seat.c"), vr("seat.m")], &[700.0, -5.0]),
        ERROR
    );
    for (name, v) in [
        ("solver", 7),
        ("road.class", 9),
        ("road.source", 2),
        ("road.seed", -1),
    ] {
        assert_eq!(i.set_integer(&[vr(name)], &[v]), ERROR, "{name} = {v}");
        assert!(i.last_error().contains(name), "{}", i.last_error());
    }
    assert_eq!(
        i.set_real(&[12345], &[1.0]),
        ERROR,
        "unknown value reference"
    );
    i.init();
    let v = i
        .get_real(&[vr("seat.m"), vr("seat.c"), vr("speed")])
        .unwrap();
    assert_eq!(v, vec![100.0, 615.0, 10.0]);
    assert_eq!(
        i.get_integer(&[vr("solver"), vr("road.class")]).unwrap(),
        vec![1, 5]
    );
    // Fixed parameters cannot change after initialization; outputs can never be set.
    assert_eq!(i.set_real(&[vr("seat.m")], &[90.0]), ERROR);
    assert!(
        i.last_error().contains("fixed parameter"),
        "{}",
        i.last_error()
    );
    assert_eq!(i.set_real(&[vr("seat.z")], &[1.0]), ERROR);
    assert_eq!(i.set_real(&[vr("speed")], &[20.0]), OK);
}

#[test]
fn inconsistent_parameters_are_reported_at_exit_initialization_at_the_latest() {
    let fmi = Fmi::load();
    let i = fmi.instantiate("late");
    // Out of its declared range, gamma is refused at once.
    assert_eq!(i.set_real(&[vr("newmark.gamma")], &[0.1]), ERROR);
    // Each value in its own range, but beta = 1/4 with gamma = 0.9 is not unconditionally stable
    // (beta >= (gamma + 1/2)^2 / 4): only the pair can tell, at exit of initialization.
    assert_eq!(i.set_real(&[vr("newmark.gamma")], &[0.9]), OK);
    assert_eq!(i.setup(0.0, None), OK);
    assert_eq!(i.enter(), OK);
    assert_eq!(i.exit(), ERROR);
    assert!(
        i.last_error().contains("newmark.beta"),
        "{}",
        i.last_error()
    );
    // The host can fix it and continue.
    assert_eq!(i.set_real(&[vr("newmark.gamma")], &[0.5]), OK);
    assert_eq!(i.exit(), OK);
}

#[test]
fn rollback_is_bit_exact() {
    let fmi = Fmi::load();
    let i = fmi.instantiate("rollback");
    i.init();
    run(&i, 0.0, H, 20);
    let s = i.get_state();
    let first = run(&i, 0.2, H, 30);
    assert_eq!(i.set_state(s), OK);
    let again = run(&i, 0.2, H, 30);
    assert_eq!(bits(&first), bits(&again));
    // Reusing the state handle overwrites it with the current state.
    let s2 = i.get_state();
    assert_eq!(i.set_state(s2), OK);
    i.free_state(s2);
}

fn bits(v: &[Vec<f64>]) -> Vec<Vec<u64>> {
    v.iter()
        .map(|r| r.iter().map(|x| x.to_bits()).collect())
        .collect()
}

#[test]
fn serialized_state_moves_to_another_instance() {
    let fmi = Fmi::load();
    let a = fmi.instantiate("a");
    a.set_integer(&[vr("road.seed")], &[7]);
    a.init();
    run(&a, 0.0, H, 25);
    let s = a.get_state();
    let bytes = a.serialize(s);
    a.free_state(s);
    let b = fmi.instantiate("b");
    b.init();
    let sb = b.deserialize(&bytes).unwrap();
    assert_eq!(b.set_state(sb), OK);
    b.free_state(sb);
    assert_eq!(b.get_integer(&[vr("road.seed")]).unwrap(), vec![7]);
    assert_eq!(bits(&run(&a, 0.25, H, 20)), bits(&run(&b, 0.25, H, 20)));
    // Corrupt or truncated bytes are refused.
    assert_eq!(b.deserialize(&bytes[..bytes.len() - 8]).err(), Some(ERROR));
    let mut bad = bytes.clone();
    bad[9] ^= 1;
    assert_eq!(b.deserialize(&bad).err(), Some(ERROR));
    assert!(b.last_error().contains("interface"), "{}", b.last_error());
}

#[test]
fn two_instances_are_independent() {
    let fmi = Fmi::load();
    let solo = fmi.instantiate("solo");
    solo.init();
    let reference = run(&solo, 0.0, H, 30);
    let a = fmi.instantiate("a");
    let b = fmi.instantiate("b");
    assert_eq!(b.set_real(&[vr("geometry.lf")], &[1.5]), OK);
    a.init();
    b.init();
    let fa = a.get_real(&[vr("modal.f2")]).unwrap()[0];
    let fb = b.get_real(&[vr("modal.f2")]).unwrap()[0];
    assert_ne!(fa, fb);
    let mut ra = Vec::new();
    for k in 0..30 {
        ra.extend(run(&a, k as f64 * H, H, 1));
        run(&b, k as f64 * H, H, 1);
    }
    assert_eq!(bits(&ra), bits(&reference));
}

#[test]
fn reset_returns_to_start_values() {
    let fmi = Fmi::load();
    let fresh = fmi.instantiate("fresh");
    fresh.init();
    let reference = run(&fresh, 0.0, H, 10);
    let i = fmi.instantiate("reset");
    assert_eq!(i.set_real(&[vr("seat.m")], &[80.0]), OK);
    i.init();
    run(&i, 0.0, H, 15);
    assert_eq!(i.reset(), OK);
    assert_eq!(i.do_step(0.15, H), ERROR, "back in Instantiated");
    i.init();
    assert_eq!(i.get_real(&[vr("seat.m")]).unwrap(), vec![100.0]);
    assert_eq!(bits(&run(&i, 0.0, H, 10)), bits(&reference));
}

#[test]
fn input_derivatives_extrapolate_and_output_derivatives_are_consistent() {
    let fmi = Fmi::load();
    let road: Vec<Vr> = ["road.z_fr", "road.z_fl", "road.z_rr", "road.z_rl"]
        .iter()
        .map(|n| vr(n))
        .collect();
    let mk = |name: &str| {
        let i = fmi.instantiate(name);
        assert_eq!(i.set_integer(&[vr("road.source")], &[0]), OK);
        i.init();
        i
    };
    let held = mk("held");
    let ramp = mk("ramp");
    for k in 0..20 {
        let t = k as f64 * H;
        let z = [0.05 * t; 4];
        assert_eq!(held.set_real(&road, &z), OK);
        assert_eq!(ramp.set_real(&road, &z), OK);
        assert_eq!(ramp.set_input_derivatives(&road, &[1; 4], &[0.05; 4]), OK);
        assert_eq!(held.do_step(t, H), OK);
        assert_eq!(ramp.do_step(t, H), OK);
    }
    let zr = vr("wheel_fr.road_z");
    let (zh, zx) = (
        held.get_real(&[zr]).unwrap()[0],
        ramp.get_real(&[zr]).unwrap()[0],
    );
    // At t = 0.2 the ramp is 0.01 m; extrapolation reaches it, holding stays one step behind.
    assert!((zx - 0.01).abs() < 1e-12, "extrapolated road {zx}");
    assert!((zh - 0.0095).abs() < 1e-12, "held road {zh}");
    assert_eq!(
        ramp.set_input_derivatives(&road[..1], &[2], &[0.0]),
        ERROR,
        "order 2 is not provided"
    );
    assert_eq!(
        ramp.set_input_derivatives(&[vr("seat.m")], &[1], &[0.0]),
        ERROR,
        "not an input"
    );
    // d/dt seat.z is seat.v, d/dt seat.v is seat.a.
    let d = ramp
        .output_derivatives(&[vr("seat.z"), vr("seat.v")], &[1, 1])
        .unwrap();
    let y = ramp.get_real(&[vr("seat.v"), vr("seat.a")]).unwrap();
    assert_eq!(d, y);
    assert_eq!(
        ramp.output_derivatives(&[vr("seat.z")], &[2]).err(),
        Some(ERROR)
    );
}

#[test]
fn logger_escapes_percent_and_obeys_categories() {
    let fmi = Fmi::load();
    let i = fmi.instantiate("log");
    assert_eq!(i.debug_logging(true, &["50%"]), ERROR);
    assert!(i.last_error().contains("'50%%'"), "{}", i.last_error());
    i.init();
    let before = i.messages().len();
    assert_eq!(i.do_step(0.0, H), OK);
    assert_eq!(
        i.messages().len(),
        before,
        "debug categories are off by default"
    );
    assert_eq!(i.debug_logging(true, &["logSolver"]), OK);
    assert_eq!(i.do_step(H, H), OK);
    assert!(
        i.messages().iter().any(|m| m.starts_with("0|logSolver|")),
        "{:?}",
        i.messages()
    );
}

/// Under Co-Simulation fmi2GetDirectionalDerivative gives ∂ output / ∂ input at the
/// communication point: 1 for a tire force on its external wheel force, 0 where an output
/// changes only in fmi2DoStep; a known that is not an input is refused with the reason.
#[test]
fn directional_derivatives_under_co_simulation_are_the_feedthrough() {
    use fullcar::fmi::FULLCAR_INFO;
    const { assert!(FULLCAR_INFO.capabilities.provides_directional_derivative) };
    let fmi = Fmi::load();
    type Dd =
        unsafe extern "C" fn(Comp, *const Vr, usize, *const Vr, usize, *const f64, *mut f64) -> i32;
    // SAFETY: the fmi2GetDirectionalDerivative signature.
    let f: libloading::Symbol<Dd> =
        unsafe { fmi_support_lib(&fmi).get(b"fmi2GetDirectionalDerivative") }.unwrap();
    let dd = |i: &fmi_support::Instance<'_>, u: &[Vr], k: &[Vr], dk: &[f64]| {
        let mut du = vec![f64::NAN; u.len()];
        // SAFETY: arrays of the lengths passed.
        let s = unsafe {
            f(
                i.c,
                u.as_ptr(),
                u.len(),
                k.as_ptr(),
                k.len(),
                dk.as_ptr(),
                du.as_mut_ptr(),
            )
        };
        (s, du)
    };
    let i = fmi.instantiate("dd");
    i.init();
    let (s, du) = dd(
        &i,
        &[vr("seat.a"), vr("tire_fr.force")],
        &[vr("road.z_fr")],
        &[1.0],
    );
    assert_eq!((s, du), (OK, vec![0.0, 0.0]));
    let (s, _) = dd(&i, &[vr("seat.a")], &[vr("seat.m")], &[1.0]);
    assert_eq!(s, ERROR);
    assert!(
        i.last_error().contains("not an input"),
        "{}",
        i.last_error()
    );
    let e = fmi.instantiate("dd_tires");
    assert_eq!(e.setup(0.0, None), OK);
    assert_eq!(e.set_integer(&[vr("tire.coupling")], &[1]), OK);
    assert_eq!(e.enter(), OK);
    assert_eq!(e.exit(), OK);
    let (s, du) = dd(
        &e,
        &[vr("tire_fr.force"), vr("tire_fl.force"), vr("seat.a")],
        &[vr("wheel_fr.f_z")],
        &[2.0],
    );
    assert_eq!((s, du), (OK, vec![2.0, 0.0, 0.0]));
    // A sensitivity that overflows (the largest seeds, the known twice) is fmi2Error naming the
    // output, never fmi2OK with inf.
    let (s, _) = dd(
        &e,
        &[vr("tire_fr.force")],
        &[vr("wheel_fr.f_z"), vr("wheel_fr.f_z")],
        &[f64::MAX, f64::MAX],
    );
    assert_eq!(s, ERROR);
    assert!(
        e.last_error().contains("tire_fr.force") && e.last_error().contains("not finite"),
        "{}",
        e.last_error()
    );
}

fn fmi_support_lib(f: &Fmi) -> &libloading::Library {
    f.library()
}

/// A Co-Simulation instance returns the Model Exchange states and derivatives with fmi2OK (strict
/// hosts read every declared variable and stop on anything else): the solver's own quantities, so
/// at a communication point on the internal grid state.seat.z is seat.z and its derivative is
/// seat.v; other reads in the same call are unaffected.
#[test]
fn model_exchange_states_read_the_solver_state_under_co_simulation() {
    let fmi = Fmi::load();
    let i = fmi.instantiate("locals");
    i.init();
    assert_eq!(i.do_step(0.0, 0.5), OK);
    let v = i
        .get_real(&[
            vr("state.seat.z"),
            vr("seat.z"),
            vr("der(state.seat.z)"),
            vr("seat.v"),
            vr("state.body.z"),
            vr("body.z"),
            vr("state.wk[3]"),
            vr("state.aw2_integral"),
            vr("comfort.aw"),
        ])
        .unwrap();
    assert_eq!(v[0], v[1]);
    assert_eq!(v[2], v[3]);
    assert_eq!(v[4], v[5]);
    assert!(v[0] != 0.0 && v[2] != 0.0 && v[6] != 0.0);
    // E = aw² T at T = 0.5 s.
    assert!(
        (v[7] - v[8] * v[8] * 0.5).abs() <= 1e-12 * v[7],
        "{} vs {}",
        v[7],
        v[8]
    );
}

/// A read that fails on an unknown value reference returns fmi2Error only; the next reads of
/// the Model Exchange variables return OK.
#[test]
fn a_failed_read_leaves_later_reads_ok() {
    let fmi = Fmi::load();
    let i = fmi.instantiate("locals_err");
    i.init();
    assert_eq!(i.get_real(&[vr("state.seat.z"), 9999]), Err(ERROR));
    assert!(i.get_real(&[vr("seat.z")]).is_ok());
    assert!(i.get_real(&[vr("state.body.z")]).is_ok());
}
