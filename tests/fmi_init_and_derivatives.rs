//! Values read in Initialization Mode, parameter-dependent input starts, and the input / output
//! derivatives the FMU accepts and gives (FMI 2.0 sections 4.2.1-4.2.2).

mod fmi_support;
use fmi_support::*;

const WHEELS: [&str; 4] = ["fr", "fl", "rr", "rl"];

fn names(pattern: &str) -> Vec<Vr> {
    WHEELS
        .iter()
        .map(|w| vr(&pattern.replace("XX", w)))
        .collect()
}

/// In Initialization Mode the outputs are those the FMU will start from: on an external road set
/// to a warped surface the car sits in the static equilibrium K q = Kr zr of the parameters set so
/// far (a stiffness set afterwards moves it), before and after fmi2ExitInitializationMode alike.
#[test]
fn initialization_mode_outputs_reflect_the_inputs_set_so_far() {
    let fmi = Fmi::load();
    let i = fmi.instantiate("init");
    assert_eq!(i.set_integer(&[vr("road.source")], &[0]), OK);
    assert_eq!(i.setup(0.0, None), OK);
    assert_eq!(i.enter(), OK);
    let road = [0.02, 0.01, 0.0, 0.005];
    assert_eq!(i.set_real(&names("road.z_XX"), &road), OK);
    let watch = [
        names("wheel_XX.road_z"),
        names("wheel_XX.z"),
        vec![
            vr("body.z"),
            vr("body.pitch"),
            vr("body.roll"),
            vr("seat.z"),
        ],
    ]
    .concat();
    let soft = i.get_real(&watch).unwrap();
    assert_eq!(soft[..4], road);
    // Warped: the body pitches and rolls; the wheels sit between road and body.
    assert!(soft[9].abs() > 1e-4 && soft[10].abs() > 1e-4, "{soft:?}");
    for w in 0..4 {
        assert!(soft[4 + w] != 0.0 && soft[4 + w] != road[w], "{soft:?}");
    }
    // A parameter set later rebuilds the model; the inputs still apply, in the new equilibrium.
    assert_eq!(i.set_real(&[vr("front.k_susp")], &[200000.0]), OK);
    let stiff = i.get_real(&watch).unwrap();
    assert_eq!(stiff[..4], road);
    assert!((stiff[10] - soft[10]).abs() > 1e-4, "{soft:?} vs {stiff:?}");
    assert_eq!(i.exit(), OK);
    assert_eq!(stiff, i.get_real(&watch).unwrap());
}

/// Parameters and inputs stay readable in Initialization Mode while the values set so far do not
/// form a valid model yet (here Newmark gamma = 0.6 before beta is raised to match it); only the
/// computed values report why they cannot be computed.
#[test]
fn parameters_stay_readable_while_the_model_is_incomplete() {
    let fmi = Fmi::load();
    let i = fmi.instantiate("partial");
    assert_eq!(i.setup(0.0, None), OK);
    assert_eq!(i.enter(), OK);
    assert_eq!(i.set_real(&[vr("newmark.gamma")], &[0.6]), OK);
    assert_eq!(
        i.get_real(&[vr("newmark.gamma"), vr("speed")]).unwrap(),
        [0.6, 10.0]
    );
    assert_eq!(i.get_real(&[vr("seat.z")]), Err(ERROR));
    assert!(i.last_error().contains("seat.z"), "{}", i.last_error());
    assert_eq!(i.set_real(&[vr("newmark.beta")], &[0.31]), OK);
    assert!(i.get_real(&[vr("seat.z")]).is_ok(), "{}", i.last_error());
    assert_eq!(i.exit(), OK);
}

/// With external tires an unconnected car stays where it is: the tire force inputs it has not been
/// given follow the static loads of the vehicle as parameterised (the declared start is the
/// default vehicle's), are readable as such, and give a zero dynamic tire force from
/// Initialization Mode on; a value the host sets is kept.
#[test]
fn external_tire_forces_default_to_the_static_loads_of_the_parameters_set() {
    let fmi = Fmi::load();
    let i = fmi.instantiate("tires");
    assert_eq!(
        i.set_integer(&[vr("tire.coupling"), vr("road.source")], &[1, 0]),
        OK
    );
    assert_eq!(i.setup(0.0, None), OK);
    assert_eq!(i.enter(), OK);
    let declared = i.get_real(&names("wheel_XX.f_z")).unwrap();
    assert_eq!(
        i.set_real(&[vr("body.m"), vr("geometry.lf")], &[1800.0, 1.3]),
        OK
    );
    let f_static = i.get_real(&names("tire_XX.f_static")).unwrap();
    let f_in = i.get_real(&names("wheel_XX.f_z")).unwrap();
    assert_eq!(f_in, f_static);
    for w in 0..4 {
        assert!(
            (f_in[w] - declared[w]).abs() > 100.0,
            "{}: {} vs the default vehicle's {}",
            WHEELS[w],
            f_in[w],
            declared[w]
        );
    }
    let dynamic = i.get_real(&names("tire_XX.force")).unwrap();
    assert!(dynamic.iter().all(|f| f.abs() < 1e-9), "{dynamic:?}");
    assert_eq!(i.exit(), OK);
    for n in 0..100 {
        assert_eq!(i.do_step(n as f64 * 0.01, 0.01), OK);
    }
    let y = i
        .get_real(&[
            vr("body.z"),
            vr("body.pitch"),
            vr("body.roll"),
            vr("seat.z"),
        ])
        .unwrap();
    assert!(y.iter().all(|x| x.abs() < 1e-9), "drifted: {y:?}");

    // Set by the host: kept when the parameters change afterwards.
    let j = fmi.instantiate("tires2");
    assert_eq!(i.terminate(), OK);
    assert_eq!(j.set_integer(&[vr("tire.coupling")], &[1]), OK);
    assert_eq!(j.setup(0.0, None), OK);
    assert_eq!(j.enter(), OK);
    assert_eq!(j.set_real(&[vr("wheel_fr.f_z")], &[5000.0]), OK);
    assert_eq!(j.set_real(&[vr("body.m")], &[1800.0]), OK);
    assert_eq!(j.get_real(&[vr("wheel_fr.f_z")]).unwrap()[0], 5000.0);
    assert_eq!(j.exit(), OK);
    assert_eq!(j.get_real(&[vr("wheel_fr.f_z")]).unwrap()[0], 5000.0);
}

/// Input derivatives the configuration would ignore are not stored, and the host is told why in a
/// note at fmi2OK in the category logInfo (the model holds those inputs, as documented: no result
/// that may be wrong, so no warning); those it uses are accepted. The ignored ones change
/// nothing: the next step equals one without them.
#[test]
fn input_derivatives_are_used_or_ignored_with_a_note() {
    let fmi = Fmi::load();
    let builtin = fmi.instantiate("builtin");
    let reference = fmi.instantiate("reference");
    builtin.init();
    reference.init();
    assert_eq!(builtin.debug_logging(true, &["logInfo"]), OK);
    for (name, why) in [
        ("speed", "held"),
        ("road.z_fr", "road.source = 1"),
        ("seat_mount.f_z", "seat.coupling = 0"),
        ("wheel_rl.f_z", "tire.coupling = 0"),
    ] {
        assert_eq!(
            builtin.set_input_derivatives(&[vr(name)], &[1], &[0.1]),
            OK,
            "{name}"
        );
        let note = builtin.messages().pop().unwrap_or_default();
        assert!(
            note.starts_with("0|logInfo|")
                && note.contains(name)
                && note.contains(why)
                && note.contains("ignored"),
            "{note}"
        );
    }
    assert_eq!(builtin.do_step(0.0, 0.5), OK);
    assert_eq!(reference.do_step(0.0, 0.5), OK);
    assert_eq!(
        builtin.get_real(&outputs()).unwrap(),
        reference.get_real(&outputs()).unwrap()
    );

    let coupled = fmi.instantiate("coupled");
    assert_eq!(
        coupled.set_integer(
            &[vr("road.source"), vr("seat.coupling"), vr("tire.coupling")],
            &[0, 1, 1]
        ),
        OK
    );
    coupled.init();
    let used = [
        names("road.z_XX"),
        names("wheel_XX.f_z"),
        vec![vr("seat_mount.f_z")],
    ]
    .concat();
    assert_eq!(
        coupled.set_input_derivatives(&used, &vec![1; used.len()], &vec![0.1; used.len()]),
        OK,
        "{:?}",
        coupled.messages()
    );
}

/// fmi2GetRealOutputDerivatives gives the rates the model knows, and each agrees with the
/// output's own change over a short step; for an output whose rate it does not know it says so
/// (fmi2Warning naming it) rather than pass off 0 as a rate.
#[test]
fn output_derivatives_are_the_known_rates_and_only_those() {
    let fmi = Fmi::load();
    let i = fmi.instantiate("rates");
    assert_eq!(i.set_real(&[vr("solver.step")], &[1e-4]), OK);
    i.init();
    assert_eq!(i.do_step(0.0, 0.5), OK);
    let known = [
        vec![
            vr("seat.z"),
            vr("body.v"),
            vr("body.pitch"),
            vr("body.roll_rate"),
        ],
        names("wheel_XX.z"),
        names("wheel_XX.road_z"),
        names("suspension_XX.deflection"),
        names("wheel_XX.v_z"),
        names("wheel_XX.road_v"),
        names("tire_XX.force"),
    ]
    .concat();
    let d = i.output_derivatives(&known, &vec![1; known.len()]).unwrap();
    let y0 = i.get_real(&known).unwrap();
    let h = 1e-4;
    assert_eq!(i.do_step(0.5, h), OK);
    let y1 = i.get_real(&known).unwrap();
    let d1 = i.output_derivatives(&known, &vec![1; known.len()]).unwrap();
    for k in 0..known.len() {
        // The change over one internal step against the trapezoidal mean of the rates at both
        // ends: second-order accurate, O(h² y''') ≈ 1e-8 relative here.
        let fd = (y1[k] - y0[k]) / h;
        let mean = 0.5 * (d[k] + d1[k]);
        let scale = mean.abs().max(fd.abs()).max(1e-6);
        assert!(
            (fd - mean).abs() < 1e-3 * scale,
            "vr {}: derivative {mean} vs finite difference {fd}",
            known[k]
        );
    }
    // Rates it does not know come as 0 with fmi2Warning naming them; the known ones asked in the
    // same call are still given.
    for name in [
        "seat.a",
        "body.a",
        "body.roll_acc",
        "comfort.aw",
        "comfort.vdv",
    ] {
        let (s, v) = i.output_derivatives_status(&[vr(name), vr("seat.z")], &[1, 1]);
        assert_eq!(s, WARNING, "{name}");
        assert_eq!(v[0], 0.0);
        assert_eq!(v[1], i.get_real(&[vr("seat.v")]).unwrap()[0]);
        let w = i.last_warning();
        assert!(
            w.contains(name) && w.contains("not known") && !w.contains("seat.z"),
            "{w}"
        );
    }
}

/// On an external road (heights linear between communication points) the tire force rate is
/// known too, and matches the force's own change.
#[test]
fn tire_force_rate_on_an_external_road() {
    let fmi = Fmi::load();
    let i = fmi.instantiate("ext");
    assert_eq!(i.set_integer(&[vr("road.source")], &[0]), OK);
    assert_eq!(i.set_real(&[vr("solver.step")], &[1e-4]), OK);
    i.init();
    let z = names("road.z_XX");
    assert_eq!(
        i.set_input_derivatives(&z, &[1; 4], &[0.05, -0.02, 0.0, 0.03]),
        OK
    );
    assert_eq!(i.do_step(0.0, 0.2), OK);
    let f = names("tire_XX.force");
    let d = i.output_derivatives(&f, &[1; 4]).unwrap();
    let y0 = i.get_real(&f).unwrap();
    assert_eq!(i.do_step(0.2, 1e-4), OK);
    let y1 = i.get_real(&f).unwrap();
    let d1 = i.output_derivatives(&f, &[1; 4]).unwrap();
    for w in 0..4 {
        let fd = (y1[w] - y0[w]) / 1e-4;
        let mean = 0.5 * (d[w] + d1[w]);
        assert!(
            (fd - mean).abs() < 1e-3 * fd.abs().max(mean.abs()),
            "{}: {mean} vs {fd}",
            WHEELS[w]
        );
    }
}

/// Which inputs the host set travels with the FMU state: restored (here after serializing, into a
/// second instance) a set tire force stays set and an unset one keeps following the parameters.
/// A state of the older layout is refused by name.
#[test]
fn host_set_inputs_survive_state_round_trips() {
    let fmi = Fmi::load();
    let a = fmi.instantiate("a");
    let b = fmi.instantiate("b");
    for i in [&a, &b] {
        assert_eq!(i.set_integer(&[vr("tire.coupling")], &[1]), OK);
        assert_eq!(i.setup(0.0, None), OK);
        assert_eq!(i.enter(), OK);
    }
    assert_eq!(a.set_real(&[vr("wheel_fr.f_z")], &[5000.0]), OK);
    let s = a.get_state();
    let bytes = a.serialize(s);
    a.free_state(s);
    let t = b.deserialize(&bytes).unwrap();
    assert_eq!(b.set_state(t), OK);
    b.free_state(t);
    assert_eq!(b.set_real(&[vr("body.m")], &[1800.0]), OK);
    let f = b.get_real(&names("wheel_XX.f_z")).unwrap();
    let f_static = b.get_real(&names("tire_XX.f_static")).unwrap();
    assert_eq!(f[0], 5000.0);
    assert_eq!(f[1..], f_static[1..]);
    let mut old = bytes.clone();
    old[..8].copy_from_slice(b"FMI2STAT");
    assert_eq!(b.deserialize(&old).err(), Some(ERROR));
    assert!(b.last_error().contains("layout 1"), "{}", b.last_error());
}
