//! The JSON every command prints with `--json`, and how `paper --json` gathers them into one
//! document.
//!
//! Key rule (README "Machine-readable output"): a key holding a dimensional number ends in its SI
//! unit, `_` for `/` and the power spelled as a digit (`speed_m_s`, `step_s`, `gd_n0_m3`,
//! `aw_m_s2`, `vdv_m_s1_75`, `f_hz`, `min_total_force_n`); dimensionless numbers, counts, names and objects have no
//! suffix. Each command's document is described by a JSON Schema in docs/schema/.

use serde::Serialize;
use serde_json::Value;
use std::cell::RefCell;

thread_local! {
    /// When set, documents are collected here instead of printed (`paper --json`).
    static CAPTURE: RefCell<Option<Vec<Value>>> = const { RefCell::new(None) };
}

/// Prints `doc` as one pretty JSON document on stdout, or hands it to [`capture`].
pub fn emit<T: Serialize>(doc: &T) -> Result<(), String> {
    let value = serde_json::to_value(doc).map_err(|e| e.to_string())?;
    let captured = CAPTURE.with(|c| match c.borrow_mut().as_mut() {
        Some(list) => {
            list.push(value.clone());
            true
        }
        None => false,
    });
    if captured {
        return Ok(());
    }
    let mut text = serde_json::to_string_pretty(&value).map_err(|e| e.to_string())?;
    text.push('\n');
    super::stdout::write_all(&text)
}

/// Runs `f` with every [`emit`] collected; returns the documents in order (and `f`'s error).
pub fn capture(f: impl FnOnce() -> Result<(), String>) -> Result<Vec<Value>, String> {
    CAPTURE.with(|c| *c.borrow_mut() = Some(Vec::new()));
    let r = f();
    let docs = CAPTURE.with(|c| c.borrow_mut().take()).unwrap_or_default();
    r.map(|()| docs)
}

/// The one document `f` emits (an error if it emitted none or several).
pub fn capture_one(f: impl FnOnce() -> Result<(), String>) -> Result<Value, String> {
    let mut docs = capture(f)?;
    match docs.len() {
        1 => Ok(docs.remove(0)),
        n => Err(format!("internal: expected one JSON document, got {n}")),
    }
}

/// The four compared signals of `simulate` as an object with units in the keys.
pub fn signals<S: serde::Serializer>(v: &Option<[f64; 4]>, s: S) -> Result<S::Ok, S::Error> {
    four(v, ["seat_z_m", "body_z_m", "seat_a_m_s2", "body_a_m_s2"], s)
}

/// The four compared signals' dimensionless ratios.
pub fn ratios<S: serde::Serializer>(v: &Option<[f64; 4]>, s: S) -> Result<S::Ok, S::Error> {
    four(v, ["seat_z", "body_z", "seat_a", "body_a"], s)
}

fn four<S: serde::Serializer>(
    v: &Option<[f64; 4]>,
    keys: [&str; 4],
    s: S,
) -> Result<S::Ok, S::Error> {
    match v {
        None => s.serialize_none(),
        Some(x) => {
            let m: serde_json::Map<String, Value> = keys
                .iter()
                .zip(x)
                .map(|(k, v)| (k.to_string(), serde_json::json!(v)))
                .collect();
            m.serialize(s)
        }
    }
}

/// The daily exposure with the key rule: each judged value carries its `unit` (its value and
/// limits share it), the periods' values have it in their keys.
pub fn daily<S: serde::Serializer>(
    d: &crate::comfort::exposure::DailyExposure,
    s: S,
) -> Result<S::Ok, S::Error> {
    let mut v = serde_json::to_value(d).map_err(serde::ser::Error::custom)?;
    for (key, unit) in [
        ("eu_a8", "m/s2"),
        ("eu_vdv", "m/s1.75"),
        ("nho09_aren", "m/s2"),
        ("nho09_vdvr", "m/s1.75"),
    ] {
        if let Some(o) = v.get_mut(key).and_then(Value::as_object_mut) {
            o.insert("unit".into(), Value::from(unit));
        }
    }
    if let Some(periods) = v.get_mut("periods").and_then(Value::as_array_mut) {
        for p in periods.iter_mut().filter_map(Value::as_object_mut) {
            for (from, to) in [("aw", "aw_m_s2"), ("vdv", "vdv_m_s1_75")] {
                if let Some(x) = p.remove(from) {
                    p.insert(to.into(), x);
                }
            }
        }
    }
    v.serialize(s)
}
