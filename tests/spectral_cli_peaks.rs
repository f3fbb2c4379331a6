//! `exposure --method spectral` shows the Gaussian crest factor and MTVV estimates, labelled,
//! in the text and the JSON, and leaves an estimate out (null, saying why) where its formula
//! means nothing.

mod cli_support;

use cli_support::fullcar;

#[test]
fn the_peak_estimates_are_shown_and_labelled() {
    let (ok, json, err) = fullcar(&["exposure", "--method", "spectral", "--json"]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    let p = &v["peak_estimates"];
    assert!(
        p["method"]
            .as_str()
            .unwrap()
            .starts_with("Gaussian estimates"),
        "{p}"
    );
    assert_eq!(p["duration_s"].as_f64(), Some(600.0));
    let (crest, mtvv) = (
        p["crest_factor"].as_f64().unwrap(),
        p["mtvv_m_s2"].as_f64().unwrap(),
    );
    let aw = v["expected"]["aw_m_s2"].as_f64().unwrap();
    // A Gaussian's largest of thousands of peaks is 4 to 5 sigma; the largest 1-s r.m.s. of 600
    // windows lies above aw.
    assert!((4.0..5.0).contains(&crest), "{crest}");
    assert!(mtvv > aw && mtvv < 3.0 * aw, "{mtvv} {aw}");
    let (ok, text, _) = fullcar(&["exposure", "--method", "spectral"]);
    assert!(ok);
    assert!(
        text.contains("estimates for one drive of 600 s (Gaussian, z): MTVV"),
        "{text}"
    );
    // 2 s are two 1-s windows: no largest-of-N formula for the MTVV; the crest factor's
    // 2 nu0 T crossings are still many.
    let (ok, json, err) = fullcar(&[
        "exposure",
        "--method",
        "spectral",
        "--json",
        "--duration",
        "2",
    ]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert!(v["peak_estimates"]["mtvv_m_s2"].is_null(), "{v}");
    assert!(v["peak_estimates"]["crest_factor"].as_f64().is_some());
    let (_, text, _) = fullcar(&["exposure", "--method", "spectral", "--duration", "2"]);
    assert!(text.contains("MTVV - (drive too short)"), "{text}");
}
