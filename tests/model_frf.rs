//! Frequency response (paper section 3.2, Figure 3): the two formulations agree, and the paper's
//! observations about the seat transmissibility at 10 m/s hold.

use fullcar::model::frf::{
    accelerance, accelerance_state_space, db, log_frequencies, rear_delay, receptance,
    receptance_state_space, seat_peak, seat_response, Excitation, SeatQuantity,
};
use fullcar::model::{Matrices, StateSpaceModel, VehicleParams};

const SPEED: f64 = 10.0;
const BAND: (f64, f64) = (0.1, 30.0);

fn paper_car() -> (VehicleParams, Matrices) {
    let p = VehicleParams::paper_table2();
    (p, Matrices::assemble(&p))
}

#[test]
fn matrix_and_state_space_formulations_agree() {
    for p in [VehicleParams::default(), VehicleParams::paper_table2()] {
        let mats = Matrices::assemble(&p);
        let ssm = StateSpaceModel::new(&mats);
        for f in log_frequencies(BAND.0, BAND.1, 150) {
            let (h, hs) = (receptance(&mats, f), receptance_state_space(&ssm, f));
            let (a, as_) = (accelerance(&mats, f), accelerance_state_space(&ssm, f));
            let rd = (h - hs).norm() / h.norm();
            let ra = (a - as_).norm() / a.norm();
            assert!(
                rd < 1e-9,
                "displacement at {f} Hz: relative difference {rd}"
            );
            assert!(
                ra < 1e-9,
                "acceleration at {f} Hz: relative difference {ra}"
            );
            // Column by column too, so a small wheel's column cannot hide behind a large one.
            for w in 0..4 {
                let rc = (h.column(w) - hs.column(w)).norm() / h.column(w).norm();
                assert!(rc < 1e-9, "wheel {w} at {f} Hz: {rc}");
            }
        }
    }
}

#[test]
fn single_wheel_seat_displacement_peaks_at_the_first_mode() {
    // Paper Figure 3(a): "a peak in magnitude around 1.22 Hz ... for individual wheel inputs,
    // corresponding to the system's first natural frequency" (1.2152 Hz, Table 2).
    let (p, mats) = paper_car();
    let t = rear_delay(p.wheelbase(), SPEED);
    for w in 0..4 {
        let pk = seat_peak(
            &mats,
            Excitation::Wheel(w),
            t,
            SeatQuantity::Displacement,
            BAND,
            400,
        );
        assert!((pk.f_hz - 1.22).abs() < 0.03, "wheel {w}: {pk:?}");
        // A resonance, not a plateau: above the static value of this wheel's share.
        let (d0, _) = seat_response(&mats, Excitation::Wheel(w), t, 0.1);
        assert!(
            pk.gain_db > db(d0) + 3.0,
            "wheel {w}: {pk:?} vs {} dB at 0.1 Hz",
            db(d0)
        );
    }
}

#[test]
fn seat_acceleration_peaks_near_5_2_hz_at_50_to_60_db() {
    // Paper Figure 3(b): both single-wheel and same-track excitations peak "around 5.17 Hz, with an
    // acceleration gain of approximately 60 decibels". We find single wheels at 5.13-5.18 Hz,
    // 49.4-55.7 dB (the left wheels, on the seat's side, highest) and same-track inputs at
    // 5.35-5.40 Hz, 54.5-58.8 dB: the rear's delayed contribution shifts the combined maximum up.
    let (p, mats) = paper_car();
    let t = rear_delay(p.wheelbase(), SPEED);
    let mut loudest = f64::MIN;
    for exc in Excitation::FIGURE3 {
        let pk = seat_peak(&mats, exc, t, SeatQuantity::Acceleration, BAND, 400);
        let window = match exc {
            Excitation::Wheel(_) => 5.05..5.25,
            _ => 5.05..5.5,
        };
        assert!(window.contains(&pk.f_hz), "{}: {pk:?}", exc.label());
        assert!(
            pk.gain_db > 45.0 && pk.gain_db < 62.0,
            "{}: {pk:?}",
            exc.label()
        );
        loudest = loudest.max(pk.gain_db);
    }
    assert!(
        (50.0..=60.0).contains(&loudest),
        "largest seat acceleration gain {loudest} dB"
    );
}

#[test]
fn same_track_inputs_have_notches_where_the_delay_is_an_odd_half_period() {
    // Front + rear delayed by T = L / v: |H_f + H_r e^{-iωT}| dips where ωT = (2k+1)π, i.e.
    // f = (2k+1) v / (2L) (paper section 3.2's "lobes"). Between consecutive in-phase frequencies
    // k v/L and (k+1) v/L the minimum must sit near the predicted notch. k = 0 (1.44 Hz) is left
    // out: it lies between the first two body modes (1.22 and 1.94 Hz), whose phase swing moves
    // the dip to about 1.35 Hz.
    let (p, mats) = paper_car();
    let l = p.wheelbase();
    let t = rear_delay(l, SPEED);
    for left in [false, true] {
        let exc = Excitation::SameTrack { left };
        for k in 1..=9 {
            let (lo, hi) = (k as f64 * SPEED / l, (k + 1) as f64 * SPEED / l);
            let freqs = log_frequencies(lo, hi, 400);
            let gains: Vec<f64> = freqs
                .iter()
                .map(|&f| db(seat_response(&mats, exc, t, f).0))
                .collect();
            let (imin, gmin) = gains
                .iter()
                .copied()
                .enumerate()
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .unwrap();
            let gmax = gains.iter().copied().fold(f64::MIN, f64::max);
            let notch = (2 * k + 1) as f64 * SPEED / (2.0 * l);
            let rel = (freqs[imin] - notch).abs() / notch;
            assert!(
                rel < 0.04,
                "{} k={k}: minimum at {} Hz, predicted {notch}",
                exc.label(),
                freqs[imin]
            );
            assert!(
                gmax - gmin > 6.0,
                "{} k={k}: lobe depth {} dB",
                exc.label(),
                gmax - gmin
            );
        }
    }
}

#[test]
fn delay_free_inputs_add_up_and_the_car_follows_slow_road_lifts() {
    let (_, mats) = paper_car();
    let f = 2.5;
    let single: Vec<_> = (0..4)
        .map(|w| seat_response(&mats, Excitation::Wheel(w), 0.0, f).0)
        .collect();
    let (right, _) = seat_response(&mats, Excitation::SameTrack { left: false }, 0.0, f);
    assert!((right - single[0] - single[2]).norm() < 1e-12);
    let (both, _) = seat_response(&mats, Excitation::BothTracks, 0.0, f);
    let sum: nalgebra::Complex<f64> = single.iter().sum();
    assert!((both - sum).norm() < 1e-12);
    // Far below the first mode the whole car rides a uniform lift: 0 dB.
    let (slow, acc) = seat_response(&mats, Excitation::BothTracks, 0.0, 0.01);
    assert!(db(slow).abs() < 0.01, "{} dB", db(slow));
    assert!(acc.norm() < 0.01);
}
