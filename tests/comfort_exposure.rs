//! Daily exposure arithmetic (EU 2002/44/EC, NHO-09) on hand-computed cases.

use fullcar::comfort::exposure::{
    a8, aren, assess, paper_periods, vdvr, Limits, Period, Verdict, EU_A8, EU_VDV, NHO09_AREN,
    NHO09_VDVR,
};

fn period(aw: f64, vdv: f64, measured_s: f64, exposure_s: f64) -> Period {
    Period {
        name: "p".into(),
        aw,
        vdv,
        measured_s,
        exposure_s,
    }
}

#[test]
fn a8_scales_with_the_square_root_of_time() {
    // 1 m/s2 for 2 h: A(8) = 1 sqrt(2/8) = 0.5; for 8 h: 1; 2 m/s2 for 8 h: 2.
    assert!((a8(1.0, 2.0 * 3600.0) - 0.5).abs() < 1e-15);
    assert!((a8(1.0, 8.0 * 3600.0) - 1.0).abs() < 1e-15);
    assert_eq!(EU_A8.verdict(a8(1.0, 2.0 * 3600.0)), Verdict::BelowAction);
    assert_eq!(
        EU_A8.verdict(a8(1.0, 8.0 * 3600.0)),
        Verdict::ActionExceeded
    );
    assert_eq!(EU_A8.verdict(a8(2.0, 8.0 * 3600.0)), Verdict::LimitExceeded);
}

#[test]
fn aren_sums_energy_over_the_day() {
    // 2 m/s2 for 1 h and 1 m/s2 for 4 h: sqrt((4 * 1 + 1 * 4) / 8) = 1.
    let day = [
        period(2.0, 0.0, 60.0, 3600.0),
        period(1.0, 0.0, 60.0, 4.0 * 3600.0),
    ];
    assert!((aren(&day) - 1.0).abs() < 1e-15);
    // The paper's four 1-h periods: aren = aw sqrt(4/8) = aw / sqrt2; its aren of 1.3 m/s2
    // (section 3.3) then means aw = 1.3 sqrt2 = 1.84 m/s2 and exceeds the NHO-09 limit of 1.1.
    let aw = 1.3 * 2f64.sqrt();
    let paper = paper_periods(aw, 0.0, 600.0);
    assert_eq!(paper.len(), 4);
    assert!(paper.iter().all(|p| p.exposure_s == 3600.0));
    assert!((aren(&paper) - 1.3).abs() < 1e-12);
    assert_eq!(NHO09_AREN.verdict(aren(&paper)), Verdict::LimitExceeded);
}

#[test]
fn vdvr_extrapolates_with_the_fourth_root_of_time() {
    // VDV 10 measured over 10 min, exposed 1 h: 10 * 6^(1/4). Four such hours: 10 * 24^(1/4).
    let p = period(0.0, 10.0, 600.0, 3600.0);
    assert!((p.vdv_exposure() - 10.0 * 6f64.powf(0.25)).abs() < 1e-12);
    let day = vec![p; 4];
    let v = vdvr(&day);
    assert!((v - 10.0 * 24f64.powf(0.25)).abs() < 1e-12);
    assert_eq!(NHO09_VDVR.verdict(v), Verdict::LimitExceeded); // 22.1 > 21
                                                               // Two periods of VDV 8 and 6 measured over their whole exposure: (8^4 + 6^4)^(1/4) = 8.57.
    let v = vdvr(&[
        period(0.0, 8.0, 3600.0, 3600.0),
        period(0.0, 6.0, 60.0, 60.0),
    ]);
    assert!((v - (4096.0f64 + 1296.0).powf(0.25)).abs() < 1e-12);
    assert_eq!(EU_VDV.verdict(v), Verdict::BelowAction);
}

#[test]
fn verdict_boundaries_are_strict() {
    let l = Limits {
        action: 0.5,
        limit: 1.1,
    };
    assert_eq!(l.verdict(0.5), Verdict::BelowAction);
    assert_eq!(l.verdict(0.5000001), Verdict::ActionExceeded);
    assert_eq!(l.verdict(1.1), Verdict::ActionExceeded);
    assert_eq!(l.verdict(1.1000001), Verdict::LimitExceeded);
    assert_eq!((EU_A8.action, EU_A8.limit), (0.5, 1.15));
    assert_eq!((EU_VDV.action, EU_VDV.limit), (9.1, 21.0));
    assert_eq!((NHO09_AREN.action, NHO09_AREN.limit), (0.5, 1.1));
    assert_eq!((NHO09_VDVR.action, NHO09_VDVR.limit), (9.1, 21.0));
}

#[test]
fn assessment_reports_both_regulations_and_serialises() {
    // aw 1.2 over four hours: aren = 1.2 sqrt(4/8) = 0.849: above both action levels, below both
    // limits; VDV 5 over 10 min per hour: 5 24^(1/4) = 11.07, above action 9.1, below 21.
    let day = paper_periods(1.2, 5.0, 600.0);
    let r = assess(&day);
    assert!((r.nho09_aren.value - 1.2 * 0.5f64.sqrt()).abs() < 1e-12);
    assert_eq!(r.nho09_aren.value, r.eu_a8.value);
    assert_eq!(r.eu_a8.verdict, Verdict::ActionExceeded);
    assert_eq!(r.nho09_aren.verdict, Verdict::ActionExceeded);
    assert_eq!(r.nho09_vdvr.verdict, Verdict::ActionExceeded);
    assert_eq!(r.exposure_s, 4.0 * 3600.0);
    let json = serde_json::to_value(&r).unwrap();
    assert_eq!(json["nho09_aren"]["verdict"], "ActionExceeded");
    assert_eq!(json["periods"].as_array().unwrap().len(), 4);
}

#[test]
fn one_long_period_equals_the_papers_four_hours() {
    // Same vibration for four 1-h periods or one 4-h period: aren and VDVR agree, because both
    // scale the measurement linearly in time (energy, fourth-power dose).
    use fullcar::comfort::{AxisMeter, MeterAxis};
    let fs = 1000.0;
    let mut seat = AxisMeter::new(MeterAxis::SEAT_Z, fs, 4.0 * 3600.0).unwrap();
    for n in 0..(5.0 * fs) as usize {
        let t = n as f64 / fs;
        seat.push(
            (2.0 * std::f64::consts::PI * 5.0 * t).sin()
                + 0.5 * (2.0 * std::f64::consts::PI * 1.3 * t).cos(),
        );
    }
    let one = [seat.period("drive", 4.0 * 3600.0)];
    let m = seat.meter();
    let four = paper_periods(m.aw(), m.vdv(), m.duration());
    assert!((aren(&one) / aren(&four) - 1.0).abs() < 1e-12);
    assert!((vdvr(&one) / vdvr(&four) - 1.0).abs() < 1e-12);
    assert!((aren(&one) - m.aw() * 0.5f64.sqrt()).abs() < 1e-12);
    assert!((vdvr(&one) - m.vdv() * (4.0 * 3600.0 / 5.0f64).powf(0.25)).abs() < 1e-9);
}

#[test]
fn nothing_measured_gives_zero_dose() {
    let p = period(0.0, 0.0, 0.0, 3600.0);
    assert_eq!(p.vdv_exposure(), 0.0);
    assert_eq!(vdvr(&[p]), 0.0);
}
