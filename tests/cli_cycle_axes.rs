//! `fullcar exposure --cycle`'s three-axis day, through the built binary, against the rules
//! computed here from the per-period values it reports: Directive 2002/44/EC Annex part B
//! point 1 (each axis's A(8) = sqrt(Σ aw_i² T_i / 8 h) with 1.4 on x and y, the highest axis is
//! the day's, the same for the fourth-power VDV) and NHO-09 (aren of the resultant
//! sqrt(Σ (awx² + awy² + awz²)_i T_i / 8 h), VDVR = (Σ over axes and periods VDV_exp⁴)^(1/4));
//! its z axis is the z-only day exactly.

mod cli_support;
use cli_support::fullcar;

use serde_json::Value;

const EIGHT_HOURS: f64 = 8.0 * 3600.0;

fn num(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

fn close(what: &str, got: f64, want: f64) {
    // The report's numbers are the library's sums in another order: round-off only.
    assert!(
        (got - want).abs() <= 1e-12 * want.abs(),
        "{what}: {got} against {want}"
    );
}

#[test]
fn the_cycle_day_on_three_axes_follows_the_rules_from_its_periods() {
    let cycle = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/cycles/tractor_day.toml"
    );
    let (ok, out, err) = fullcar(&["exposure", "--cycle", cycle, "--json"]);
    assert!(ok, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    let t = &v["three_axis"];
    let periods = t["periods"].as_array().unwrap();
    assert_eq!(periods.len(), 3);
    let axes = ["x", "y", "z"];
    let mut energy = [0.0; 3];
    let mut dose = [0.0; 3];
    for (i, p) in periods.iter().enumerate() {
        let z_only = &v["periods"][i];
        assert_eq!(p["name"], z_only["name"]);
        // z is the z-only period's measurement.
        assert_eq!(num(&p["aw_m_s2"]["z"]), num(&z_only["aw_m_s2"]));
        assert_eq!(
            num(&p["vdv_exposure_m_s1_75"]["z"]),
            num(&z_only["vdv_exposure_m_s1_75"])
        );
        let dt = num(&p["duration_s"]);
        for (k, a) in axes.iter().enumerate() {
            let aw = num(&p["aw_m_s2"][a]);
            assert!(aw > 0.0, "period {i} axis {a}: {p}");
            energy[k] += aw * aw * dt;
            dose[k] += num(&p["vdv_exposure_m_s1_75"][a]).powi(4);
        }
    }
    let a8: Vec<f64> = energy.iter().map(|e| (e / EIGHT_HOURS).sqrt()).collect();
    let vdv: Vec<f64> = dose.iter().map(|d| d.powf(0.25)).collect();
    for (k, a) in axes.iter().enumerate() {
        close(&format!("A(8) {a}"), num(&t["a8_m_s2"][a]), a8[k]);
        close(&format!("VDV {a}"), num(&t["vdv_m_s1_75"][a]), vdv[k]);
    }
    let top = |v: &[f64]| (0..3).fold(0, |b, k| if v[k] > v[b] { k } else { b });
    let (ka, kv) = (top(&a8), top(&vdv));
    close("EU A(8)", num(&t["eu_a8"]["value"]), a8[ka]);
    assert_eq!(t["eu_a8"]["axis"], axes[ka]);
    close("EU VDV", num(&t["eu_vdv"]["value"]), vdv[kv]);
    assert_eq!(t["eu_vdv"]["axis"], axes[kv]);
    let aren = (energy.iter().sum::<f64>() / EIGHT_HOURS).sqrt();
    close("NHO-09 aren", num(&t["nho09_aren"]["value"]), aren);
    assert!(
        t["nho09_aren"].get("axis").is_none(),
        "a resultant has no axis"
    );
    let vdvr = dose.iter().sum::<f64>().powf(0.25);
    close("NHO-09 VDVR", num(&t["nho09_vdvr"]["value"]), vdvr);
    // The z-only day is the z axis of this one.
    close("z-only A(8)", num(&v["daily"]["eu_a8"]["value"]), a8[2]);
    close("z-only VDV", num(&v["daily"]["eu_vdv"]["value"]), vdv[2]);
    // The resultant adds the horizontal axes: above z alone on this day (x, y > 0 above).
    assert!(aren > a8[2] && vdvr > vdv[2]);

    let (ok, text, err) = fullcar(&["exposure", "--cycle", cycle]);
    assert!(ok, "{err}");
    for line in [
        "the values above are the z axis only",
        "[highest axis: ",
        "[resultant]",
        "Not in the model:",
    ] {
        assert!(text.contains(line), "missing {line:?} in\n{text}");
    }
}
