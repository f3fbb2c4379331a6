//! The Model Exchange part of FullCar's variable table: its states and derivatives are those of
//! `sim::continuous` in order, and ModelStructure/Derivatives declares exactly the Jacobian's
//! pattern (true dependencies), for both road sources and for a vehicle without symmetries, with
//! the seat axes' meters running (seat.axes = 1; without them their derivatives are 0).

use fullcar::fmi::schema::{Causality, Deps};
use fullcar::fmi::{vr, FULLCAR_INFO};
use fullcar::model::matrices::Vec4;
use fullcar::sim::continuous::{ContinuousCar, N_STATES};
use fullcar::sim::{RoadSource, SimConfig};
use std::collections::BTreeSet;

/// The knowns of the derivatives, by name: the states, then speed and the road heights.
fn knowns() -> Vec<&'static str> {
    let mut k: Vec<&str> = (0..N_STATES as u32)
        .map(|i| {
            FULLCAR_INFO
                .variables
                .iter()
                .find(|v| v.vr == vr::state(i as usize) && v.causality == Causality::Local)
                .expect("state variable")
                .name
        })
        .collect();
    k.extend(["speed", "road.z_fr", "road.z_fl", "road.z_rr", "road.z_rl"]);
    k
}

#[test]
fn derivatives_declare_exactly_the_jacobian_pattern() {
    let names = knowns();
    let mut pattern = vec![BTreeSet::new(); N_STATES];
    for (external, asymmetric) in [(false, false), (true, false), (false, true), (true, true)] {
        let mut c = SimConfig::default();
        if external {
            c.road = RoadSource::External;
        }
        if asymmetric {
            let v = &mut c.vehicle;
            (v.bl, v.br, v.lf, v.lr, v.seat_x, v.seat_y) = (0.9, 1.1, 1.3, 2.1, 0.4, 0.3);
            (v.front_c_tire, v.rear_c_tire, v.rear_k_susp) = (700.0, 500.0, 60000.0);
        }
        let mut car = ContinuousCar::new(&c).unwrap();
        car.enable_seat_axes();
        car.set_road_inputs([0.01, 0.02, 0.03, 0.04], [0.0; 4])
            .unwrap();
        let mut x = car.start(0.0);
        for (i, xi) in x.iter_mut().enumerate() {
            *xi += 0.01 * (i as f64 + 1.0);
        }
        for (j, name) in names.iter().enumerate() {
            let mut v = [0.0; N_STATES];
            let (mut ds, mut dr) = (0.0, Vec4::zeros());
            match j {
                j if j < N_STATES => v[j] = 1.0,
                j if j == N_STATES => ds = 1.0,
                j => dr[j - N_STATES - 1] = 1.0,
            }
            let mut out = [0.0; N_STATES];
            car.directional(&x, &v, ds, &dr, &mut out);
            for (i, o) in out.iter().enumerate() {
                if *o != 0.0 {
                    pattern[i].insert(*name);
                }
            }
        }
    }
    for i in 0..N_STATES {
        let der = FULLCAR_INFO
            .variables
            .iter()
            .find(|v| v.vr == vr::derivative(i))
            .expect("derivative variable");
        assert_eq!(der.derivative_of, Some(names[i]), "{}", der.name);
        assert_eq!(der.name, format!("der({})", names[i]));
        let Deps::On(declared) = der.output_deps else {
            panic!("{}: dependencies must be listed", der.name);
        };
        let declared: BTreeSet<&str> = declared.iter().copied().collect();
        assert_eq!(declared, pattern[i], "{}", der.name);
    }
}

/// Without seat.axes the axis meters' derivatives are 0 and so are their directional
/// derivatives, whatever the states hold; the other rows are those of the run with them.
#[test]
fn seat_axes_off_leaves_their_states_still() {
    let c = SimConfig::default();
    let (mut on, mut off) = (
        ContinuousCar::new(&c).unwrap(),
        ContinuousCar::new(&c).unwrap(),
    );
    on.enable_seat_axes();
    let mut x = on.start(0.0);
    off.start(0.0);
    for (i, xi) in x.iter_mut().enumerate() {
        *xi += 0.01 * (i as f64 + 1.0);
    }
    let (mut d_on, mut d_off) = ([0.0; N_STATES], [1.0; N_STATES]);
    on.derivatives(&x, &mut d_on);
    off.derivatives(&x, &mut d_off);
    let axes = fullcar::sim::continuous::AXES;
    assert_eq!(d_on[..axes], d_off[..axes]);
    assert!(d_off[axes..].iter().all(|d| *d == 0.0));
    assert!(d_on[axes..].iter().any(|d| *d != 0.0));
    let mut j = [1.0; N_STATES];
    off.directional(&x, &[1.0; N_STATES], 1.0, &Vec4::zeros(), &mut j);
    assert!(j[axes..].iter().all(|d| *d == 0.0));
}

#[test]
fn model_exchange_variables_use_their_value_reference_range() {
    for v in FULLCAR_INFO.variables {
        if v.causality == Causality::Local || v.name.starts_with("road.v_") {
            assert!(
                (300..400).contains(&v.vr)
                    || vr::AXIS_STATES.contains(&v.vr)
                    || (vr::AXIS_DERIVATIVE_FIRST
                        ..vr::AXIS_DERIVATIVE_FIRST + vr::AXIS_STATES.len() as u32)
                        .contains(&v.vr),
                "{} at {}",
                v.name,
                v.vr
            );
        }
    }
    assert!(FULLCAR_INFO.model_exchange.is_some());
}

/// The Seat's ModelStructure/Derivatives declares exactly the Jacobian's pattern of its
/// continuous form (finite differences at a state with the end stop engaged and with it free,
/// so every entry that can be nonzero is), and its states and derivatives use value references
/// 100..140.
#[test]
fn seat_derivatives_declare_exactly_the_jacobian_pattern() {
    use fullcar::companion::continuous::{ContinuousSeat, SEAT_STATES};
    use fullcar::companion::SeatParams;
    use fullcar::fmi::companion_tables::{seat_vr, SEAT_INFO};
    let name = |vr: u32| {
        SEAT_INFO
            .variables
            .iter()
            .find(|v| v.vr == vr && v.causality == Causality::Local)
            .expect("state variable")
            .name
    };
    let mut names: Vec<&str> = (0..SEAT_STATES as u32)
        .map(|i| name(seat_vr::STATE_FIRST + i))
        .collect();
    names.extend(["base.z", "base.v_z"]);
    let p = SeatParams {
        stop_gap: 0.004,
        stop_k: 1e6,
        ..SeatParams::default()
    };
    let mut pattern = vec![BTreeSet::new(); SEAT_STATES];
    for deflection in [0.001, 0.01] {
        let x0: Vec<f64> = (0..SEAT_STATES)
            .map(|i| {
                if i == 0 {
                    deflection
                } else {
                    0.1 * (i as f64 + 1.0)
                }
            })
            .collect();
        let rate = |x: &[f64], base: [f64; 2]| {
            let mut s = ContinuousSeat::new(p, 3600.0).unwrap();
            s.set_base(base[0], base[1], 0.0).unwrap();
            let mut dx = vec![0.0; SEAT_STATES];
            s.derivatives(x, &mut dx);
            dx
        };
        let f0 = rate(&x0, [0.0, 0.0]);
        for (j, known) in names.iter().enumerate() {
            let (mut x, mut base) = (x0.clone(), [0.0, 0.0]);
            match j {
                j if j < SEAT_STATES => x[j] += 1e-6,
                j => base[j - SEAT_STATES] += 1e-6,
            }
            for (i, (a, b)) in rate(&x, base).iter().zip(&f0).enumerate() {
                if (a - b).abs() > 1e-12 * b.abs().max(1.0) {
                    pattern[i].insert(*known);
                }
            }
        }
    }
    for i in 0..SEAT_STATES {
        let der = SEAT_INFO
            .variables
            .iter()
            .find(|v| v.vr == seat_vr::DERIVATIVE_FIRST + i as u32)
            .expect("derivative variable");
        assert_eq!(der.derivative_of, Some(names[i]), "{}", der.name);
        let Deps::On(declared) = der.output_deps else {
            panic!("{}: dependencies must be listed", der.name);
        };
        let declared: BTreeSet<&str> = declared.iter().copied().collect();
        assert_eq!(declared, pattern[i], "{}", der.name);
    }
    for info in [&SEAT_INFO, &fullcar::fmi::companion_tables::TIRE_INFO] {
        for v in info.variables {
            if v.causality == Causality::Local {
                assert!((100..140).contains(&v.vr), "{} at {}", v.name, v.vr);
            }
        }
    }
}
