//! SSP 1.0 archives (.ssp) of the coupled systems, FullCar (external seat) + Seat (+ Comfort) and
//! FullCar (external tires) + 4 Tire, for libcosim, ecos, fmpy and OMSimulator; written by
//! `fullcar fmu` beside the FMUs.
//!
//! Each archive holds `SystemStructure.ssd` and the FMUs under `resources/`. Parameter values are
//! inline ParameterBindings (one `ssv:ParameterSet` named [`PARAMETER_SET`] per component), the
//! form libcosim, ecos and fmpy all read; component-relative names. The default experiment carries
//! the OSP `FixedStepAlgorithm` annotation (libcosim's step when the host gives none).
//!
//! For OMSimulator: every component states `type="application/x-fmu-sharedlibrary"` (the SSP 1.0
//! default, which its importer does not assume), the system carries its `org.openmodelica`
//! annotation (a fixed-step master with the same step; other hosts ignore foreign annotations),
//! and no instance name is the first segment of any variable name of the system (OMSimulator
//! strips such a segment: an instance `seat` would make `seat.m` unknown), see
//! the test `instance_names_are_not_variable_prefixes`.

use super::xml::Xml;
use crate::fmi::registry;
use crate::fmi::schema::{Causality, ModelInfo, VarType};
use crate::model::VehicleParams;
use std::io::Write;
use std::path::{Path, PathBuf};

/// Name of the parameter set of every component (ecos: `init(parameter_set=...)`).
pub const PARAMETER_SET: &str = "initialValues";

/// The FullCar settings of the coupled systems (also those of the fmpy master in
/// tests/hosts/test_cosim_coupled.py, so that hosts can be compared): paper road class E at
/// 20 m/s, road seed 3, internal step 0.25 ms (below the smallest communication step tested).
pub const CAR_SETTINGS: [(&str, Value); 5] = [
    ("solver.step", Value::Real(2.5e-4)),
    ("speed", Value::Real(20.0)),
    ("road.class", Value::Integer(5)),
    ("road.seed", Value::Integer(3)),
    // libcosim and ecos pass values only: the FullCar continues the port forces with the slope
    // of the last two exchanges (first-order hold) instead of holding them.
    ("coupling.extrapolation", Value::Integer(1)),
];

/// A parameter (or input start) value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    /// ssv:Real.
    Real(f64),
    /// ssv:Integer.
    Integer(i32),
}

/// One FMU instance of a system.
#[derive(Debug, Clone)]
pub struct Element {
    /// Instance name.
    pub name: String,
    /// modelIdentifier of the FMU (`resources/<id>.fmu`).
    pub model: &'static str,
    /// Parameter values (component-relative names).
    pub parameters: Vec<(String, Value)>,
    /// Outputs declared as connectors without a connection, so that hosts recording connectors
    /// only (fmpy) see them.
    pub observed: Vec<&'static str>,
}

/// A coupled system.
#[derive(Debug, Clone)]
pub struct System {
    /// System (and file) name.
    pub name: &'static str,
    /// One line.
    pub description: &'static str,
    /// The instances.
    pub elements: Vec<Element>,
    /// (start element, output, end element, input).
    pub connections: Vec<(String, String, String, String)>,
}

fn element(name: &str, model: &'static str, parameters: Vec<(String, Value)>) -> Element {
    Element {
        name: name.into(),
        model,
        parameters,
        observed: Vec::new(),
    }
}

fn car(seat: i32, tires: i32) -> Element {
    let mut p = vec![
        ("seat.coupling".to_string(), Value::Integer(seat)),
        ("tire.coupling".to_string(), Value::Integer(tires)),
    ];
    p.extend(CAR_SETTINGS.iter().map(|(n, v)| (n.to_string(), *v)));
    element("car", "FullCar", p)
}

/// Instance name of the Seat (not `seat`: FullCar's and the Seat's `seat.*` variables).
pub const SEAT: &str = "Seat1";
/// Instance name of the Comfort meter (not `comfort`: the `comfort.*` outputs).
pub const COMFORT: &str = "Comfort1";
/// Instance names of the four Tires (not `tire_fr`..: FullCar's `tire_fr.force`..).
pub const TIRES: [&str; 4] = ["TireFR", "TireFL", "TireRR", "TireRL"];

/// The comfort outputs of the Seat and Comfort FMUs (and of the monolithic FullCar).
const COMFORT_OUTPUTS: [&str; 8] = [
    "comfort.a_w",
    "comfort.aw",
    "comfort.mtvv",
    "comfort.vdv",
    "comfort.crest_factor",
    "comfort.A8",
    "comfort.aren",
    "comfort.vdvr",
];

/// The comfort meters' sample rate in these systems: FullCar's own meter rate 1 / solver.step,
/// so that the Seat's and Comfort's metrics compare with the monolithic FullCar's.
fn meter_rate() -> f64 {
    match CAR_SETTINGS[0] {
        (_, Value::Real(h)) => 1.0 / h,
        _ => unreachable!("solver.step is Real"),
    }
}

/// FullCar (seat.coupling = 1) + Seat with Table 1's m1, k1, c1 and no end stops.
pub fn seat_system() -> System {
    let v = VehicleParams::default();
    let mut seat = element(
        SEAT,
        "Seat",
        vec![
            ("seat.m".into(), Value::Real(v.seat_m)),
            ("seat.k".into(), Value::Real(v.seat_k)),
            ("seat.c".into(), Value::Real(v.seat_c)),
            ("comfort.sample_rate".into(), Value::Real(meter_rate())),
        ],
    );
    seat.observed = vec!["seat.a"];
    let c = |a: &str, b: &str, d: &str, e: &str| (a.into(), b.into(), d.into(), e.into());
    System {
        name: "FullCarSeat",
        description: "FullCar (external seat) + Seat: seat_mount port (Mondin et al. Table 1)",
        elements: vec![car(1, 0), seat],
        connections: vec![
            c("car", "seat_mount.z", SEAT, "base.z"),
            c("car", "seat_mount.v_z", SEAT, "base.v_z"),
            c("car", "seat_mount.a_z", SEAT, "base.a_z"),
            c(SEAT, "base.f_z", "car", "seat_mount.f_z"),
        ],
    }
}

/// The seat system + Comfort (Wk, k = 1) fed with the Seat's acceleration (z) and the car's seat
/// mount's horizontal accelerations (x, y): the ISO 2631-1 verdict of an external seat, twice
/// (the Seat's own comfort outputs and Comfort's), and Comfort's three-axis rules.
pub fn seat_comfort_system() -> System {
    let mut sys = seat_system();
    sys.name = "FullCarSeatComfort";
    sys.description =
        "FullCar (external seat) + Seat + Comfort (ISO 2631-1 meter of the seat acceleration)";
    sys.elements[1].observed.extend(COMFORT_OUTPUTS);
    let mut meter = element(
        COMFORT,
        "Comfort",
        vec![
            ("comfort.weighting".into(), Value::Integer(1)),
            ("comfort.k".into(), Value::Real(1.0)),
            ("comfort.sample_rate".into(), Value::Real(meter_rate())),
        ],
    );
    meter.observed = COMFORT_OUTPUTS.to_vec();
    sys.elements.push(meter);
    sys.connections.push((
        SEAT.into(),
        "seat.a".into(),
        COMFORT.into(),
        "acceleration".into(),
    ));
    // The seat is rigid horizontally: the mount's x and y accelerations are the seat surface's
    // (docs/domain.md section 4a), so Comfort's three axes see what a monolithic FullCar's do.
    for (o, i) in [
        ("seat.a_x", "acceleration_x"),
        ("seat.a_y", "acceleration_y"),
    ] {
        sys.connections
            .push(("car".into(), o.into(), COMFORT.into(), i.into()));
    }
    sys
}

/// FullCar (tire.coupling = 1) + 4 Tire with Table 1's k, c per axle and the static loads as
/// preloads; `lift_off` selects the nonlinear tire (0: linear, the monolithic model again).
pub fn tire_system(lift_off: bool) -> System {
    let v = VehicleParams::default();
    let f0 = crate::sim::static_tire_loads(&v);
    let kc = [
        (v.front_k_tire, v.front_c_tire),
        (v.front_k_tire, v.front_c_tire),
        (v.rear_k_tire, v.rear_c_tire),
        (v.rear_k_tire, v.rear_c_tire),
    ];
    let mut car = car(0, 1);
    car.observed = vec!["seat.a"];
    let mut elements = vec![car];
    let mut connections = Vec::new();
    for (w, wheel) in ["fr", "fl", "rr", "rl"].iter().enumerate() {
        let name = TIRES[w].to_string();
        let mut tire = element(
            &name,
            "Tire",
            vec![
                ("tire.k".into(), Value::Real(kc[w].0)),
                ("tire.c".into(), Value::Real(kc[w].1)),
                ("tire.preload".into(), Value::Real(f0[w])),
                ("tire.lift_off".into(), Value::Integer(i32::from(lift_off))),
            ],
        );
        tire.observed = vec!["tire.lift_off_count", "tire.lift_off_time"];
        elements.push(tire);
        for (out, inp) in [("z", "hub.z"), ("v_z", "hub.v_z"), ("road_z", "road.z")]
            .into_iter()
            .chain([("road_v", "road.v_z")])
        {
            connections.push((
                "car".into(),
                format!("wheel_{wheel}.{out}"),
                name.clone(),
                inp.into(),
            ));
        }
        connections.push((
            name.clone(),
            "hub.f_z".into(),
            "car".into(),
            format!("wheel_{wheel}.f_z"),
        ));
    }
    System {
        name: if lift_off {
            "FullCarTiresLiftOff"
        } else {
            "FullCarTires"
        },
        description: if lift_off {
            "FullCar (external tires) + 4 Tire with lift-off"
        } else {
            "FullCar (external tires) + 4 linear Tire (the monolithic FullCar again)"
        },
        elements,
        connections,
    }
}

/// The systems `fullcar fmu` writes.
pub fn systems() -> Vec<System> {
    vec![
        seat_system(),
        seat_comfort_system(),
        tire_system(false),
        tire_system(true),
    ]
}

fn info(model: &str) -> Result<&'static ModelInfo, String> {
    registry::packaged(model)
        .map(|p| p.info)
        .ok_or(format!("no model {model}"))
}

/// Every connector of `e` (connected variables and observed outputs), with kind and type, checked
/// against the FMU's variable table.
fn connectors(sys: &System, e: &Element) -> Result<Vec<(String, &'static str, VarType)>, String> {
    let info = info(e.model)?;
    let mut names: Vec<String> = Vec::new();
    for (a, o, b, i) in &sys.connections {
        for (el, var) in [(a, o), (b, i)] {
            if *el == e.name && !names.contains(var) {
                names.push(var.clone());
            }
        }
    }
    for o in &e.observed {
        if !names.iter().any(|n| n == o) {
            names.push(o.to_string());
        }
    }
    names
        .into_iter()
        .map(|n| {
            let v = info
                .variable(&n)
                .ok_or(format!("{}: {} has no variable {n}", e.name, e.model))?;
            let kind = match v.causality {
                Causality::Input => "input",
                Causality::Output => "output",
                c => return Err(format!("{}.{n}: {c:?} cannot be a connector", e.name)),
            };
            Ok((n, kind, v.ty))
        })
        .collect()
}

/// The namespaces the SystemStructure.ssd uses (SSP 1.0, OSP and OMSimulator annotations).
const NAMESPACES: [(&str, &str); 5] = [
    (
        "xmlns:ssc",
        "http://ssp-standard.org/SSP1/SystemStructureCommon",
    ),
    (
        "xmlns:ssd",
        "http://ssp-standard.org/SSP1/SystemStructureDescription",
    ),
    (
        "xmlns:ssv",
        "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
    ),
    (
        "xmlns:osp",
        "http://opensimulationplatform.com/SSP/OSPAnnotations",
    ),
    (
        "xmlns:oms",
        "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd",
    ),
];

/// The SystemStructure.ssd of `sys` (SSP 1.0), default experiment from 0 to `stop` with
/// communication step `step`.
pub fn ssd_xml(sys: &System, step: f64, stop: f64) -> Result<String, String> {
    let mut x = Xml::new();
    let mut root: Vec<(&str, String)> = NAMESPACES
        .iter()
        .map(|(k, v)| (*k, v.to_string()))
        .collect();
    root.extend([
        ("name", sys.name.to_string()),
        ("version", "1.0".into()),
        (
            "generationTool",
            format!("fullcar {}", env!("CARGO_PKG_VERSION")),
        ),
    ]);
    x.open("ssd:SystemStructureDescription", &root);
    x.open(
        "ssd:System",
        &[
            ("name", sys.name.into()),
            ("description", sys.description.into()),
        ],
    );
    x.open("ssd:Elements", &[]);
    for e in &sys.elements {
        component(&mut x, sys, e)?;
    }
    x.close("ssd:Elements");
    x.open("ssd:Connections", &[]);
    for (a, o, b, i) in &sys.connections {
        x.empty(
            "ssd:Connection",
            &[
                ("startElement", a.clone()),
                ("startConnector", o.clone()),
                ("endElement", b.clone()),
                ("endConnector", i.clone()),
            ],
        );
    }
    x.close("ssd:Connections");
    oms_annotation(&mut x, step);
    x.close("ssd:System");
    x.open(
        "ssd:DefaultExperiment",
        &[("startTime", "0".into()), ("stopTime", stop.to_string())],
    );
    x.open("ssd:Annotations", &[]);
    x.open(
        "ssc:Annotation",
        &[("type", "com.opensimulationplatform".into())],
    );
    x.open("osp:Algorithm", &[]);
    x.empty(
        "osp:FixedStepAlgorithm",
        &[("baseStepSize", step.to_string())],
    );
    x.close("osp:Algorithm");
    x.close("ssc:Annotation");
    x.close("ssd:Annotations");
    x.close("ssd:DefaultExperiment");
    x.close("ssd:SystemStructureDescription");
    Ok(x.finish())
}

/// One `<ssd:Component>`: its connectors and its parameter set.
fn component(x: &mut Xml, sys: &System, e: &Element) -> Result<(), String> {
    x.open(
        "ssd:Component",
        &[
            ("name", e.name.clone()),
            ("type", "application/x-fmu-sharedlibrary".into()),
            ("source", format!("resources/{}.fmu", e.model)),
        ],
    );
    x.open("ssd:Connectors", &[]);
    for (n, kind, ty) in connectors(sys, e)? {
        x.open("ssd:Connector", &[("name", n), ("kind", kind.into())]);
        x.empty(&format!("ssc:{ty:?}"), &[]);
        x.close("ssd:Connector");
    }
    x.close("ssd:Connectors");
    if !e.parameters.is_empty() {
        let table = info(e.model)?;
        x.open("ssd:ParameterBindings", &[]);
        x.open("ssd:ParameterBinding", &[]);
        x.open("ssd:ParameterValues", &[]);
        x.open(
            "ssv:ParameterSet",
            &[("version", "1.0".into()), ("name", PARAMETER_SET.into())],
        );
        x.open("ssv:Parameters", &[]);
        for (n, v) in &e.parameters {
            let var = table
                .variable(n)
                .ok_or(format!("{}: {} has no variable {n}", e.name, e.model))?;
            let (ty, value) = match (v, var.ty) {
                (Value::Real(r), VarType::Real) => ("ssv:Real", r.to_string()),
                (Value::Integer(i), VarType::Integer) => ("ssv:Integer", i.to_string()),
                _ => return Err(format!("{}.{n}: value {v:?} of the wrong type", e.name)),
            };
            x.open("ssv:Parameter", &[("name", n.clone())]);
            x.empty(ty, &[("value", value)]);
            x.close("ssv:Parameter");
        }
        for tag in [
            "ssv:Parameters",
            "ssv:ParameterSet",
            "ssd:ParameterValues",
            "ssd:ParameterBinding",
            "ssd:ParameterBindings",
        ] {
            x.close(tag);
        }
    }
    x.close("ssd:Component");
    Ok(())
}

/// OMSimulator's fixed-step master with the system's step (other hosts ignore the annotation).
fn oms_annotation(x: &mut Xml, step: f64) {
    x.open("ssd:Annotations", &[]);
    x.open("ssc:Annotation", &[("type", "org.openmodelica".into())]);
    x.open("oms:Annotations", &[]);
    x.open("oms:SimulationInformation", &[]);
    x.empty(
        "oms:FixedStepMaster",
        &[
            ("description", "oms-ma".into()),
            ("stepSize", step.to_string()),
            ("absoluteTolerance", "0.0001".into()),
            ("relativeTolerance", "0.0001".into()),
        ],
    );
    x.close("oms:SimulationInformation");
    x.close("oms:Annotations");
    x.close("ssc:Annotation");
    x.close("ssd:Annotations");
}

/// Writes `<out>/<system>.ssp` with the FMUs (and their OSP model descriptions) from `fmus`.
pub fn write_ssp(
    sys: &System,
    fmus: &Path,
    out: &Path,
    step: f64,
    stop: f64,
) -> Result<PathBuf, String> {
    use zip::write::SimpleFileOptions;
    let path = out.join(format!("{}.ssp", sys.name));
    let err = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
    let ssd = ssd_xml(sys, step, stop)?;
    let mut models: Vec<&str> = sys.elements.iter().map(|e| e.model).collect();
    models.sort_unstable();
    models.dedup();
    let mut files = vec![("SystemStructure.ssd".to_string(), ssd.into_bytes())];
    for m in models {
        for name in [format!("{m}.fmu"), format!("{m}_OspModelDescription.xml")] {
            let src = fmus.join(&name);
            let data = std::fs::read(&src)
                .map_err(|e| format!("{}: {e} (run `fullcar fmu` first)", src.display()))?;
            files.push((format!("resources/{name}"), data));
        }
    }
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let file = std::fs::File::create(&path).map_err(|e| err(&e))?;
    let mut z = zip::ZipWriter::new(file);
    let opts = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    for (name, data) in files {
        z.start_file(name, opts).map_err(|e| err(&e))?;
        z.write_all(&data).map_err(|e| err(&e))?;
    }
    z.finish().map_err(|e| err(&e))?;
    Ok(path)
}

/// Writes every system of [`systems`].
pub fn write_all(fmus: &Path, out: &Path, step: f64, stop: f64) -> Result<(), String> {
    if !(step.is_finite() && step > 0.0 && stop.is_finite() && stop > 0.0) {
        return Err(format!(
            "step = {step} s and stop = {stop} s are invalid: must be positive"
        ));
    }
    for sys in systems() {
        let p = write_ssp(&sys, fmus, out, step, stop)?;
        println!("wrote {} ({})", p.display(), sys.description);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every connection joins an output to an input of the same type, every input port of the
    /// coupled FullCar is fed, and parameters exist with their type (checked while writing).
    #[test]
    fn systems_connect_outputs_to_inputs_and_feed_every_port() {
        for sys in systems() {
            let xml = ssd_xml(&sys, 1e-3, 2.0).unwrap();
            for (a, o, b, i) in &sys.connections {
                let ea = sys.elements.iter().find(|e| e.name == *a).unwrap();
                let eb = sys.elements.iter().find(|e| e.name == *b).unwrap();
                let vo = info(ea.model).unwrap().variable(o).unwrap();
                let vi = info(eb.model).unwrap().variable(i).unwrap();
                assert_eq!(vo.causality, Causality::Output, "{a}.{o}");
                assert_eq!(vi.causality, Causality::Input, "{b}.{i}");
                assert_eq!(vo.ty, vi.ty);
                assert!(xml.contains(&format!(
                    "startConnector=\"{o}\" endElement=\"{b}\" endConnector=\"{i}\""
                )));
            }
            // Each input of every companion is connected (no input left at its start value).
            for e in sys.elements.iter().filter(|e| e.model != "FullCar") {
                for v in info(e.model)
                    .unwrap()
                    .variables
                    .iter()
                    .filter(|v| v.causality == Causality::Input)
                {
                    assert!(
                        sys.connections
                            .iter()
                            .any(|(_, _, b, i)| *b == e.name && i == v.name),
                        "{}.{} unconnected",
                        e.name,
                        v.name
                    );
                }
            }
        }
        let tires = tire_system(false);
        assert_eq!(tires.elements.len(), 5);
        assert_eq!(tires.connections.len(), 20);
        // The preloads are the FullCar's static loads (README-cosim: 10215.19 N front right).
        let fr = &tires.elements[1].parameters[2];
        assert_eq!(fr.0, "tire.preload");
        let Value::Real(f) = fr.1 else { panic!() };
        assert!((f - 10215.19).abs() < 0.01, "{f}");
    }

    /// No instance name, compared without case, is the first segment of a variable name of any
    /// FMU of its system (OMSimulator strips such a segment and loses the variable); every
    /// component states its type.
    #[test]
    fn instance_names_are_not_variable_prefixes() {
        for sys in systems() {
            let xml = ssd_xml(&sys, 1e-3, 2.0).unwrap();
            for e in &sys.elements {
                let prefix = format!("{}.", e.name.to_lowercase());
                for other in &sys.elements {
                    for v in info(other.model).unwrap().variables {
                        assert!(
                            !v.name.to_lowercase().starts_with(&prefix),
                            "{}: instance {} prefixes {}.{}",
                            sys.name,
                            e.name,
                            other.name,
                            v.name
                        );
                    }
                }
                assert!(xml.contains(&format!(
                    "<ssd:Component name=\"{}\" type=\"application/x-fmu-sharedlibrary\"",
                    e.name
                )));
            }
            assert!(xml.contains("<ssc:Annotation type=\"org.openmodelica\">"));
        }
    }

    #[test]
    fn a_parameter_of_the_wrong_type_is_refused() {
        let mut sys = seat_system();
        sys.elements[1].parameters[0].1 = Value::Integer(100);
        let e = ssd_xml(&sys, 1e-3, 2.0).unwrap_err();
        assert!(e.contains("Seat1.seat.m"), "{e}");
        let mut sys = seat_system();
        sys.elements[1].observed.push("seat.nope");
        assert!(ssd_xml(&sys, 1e-3, 2.0).unwrap_err().contains("seat.nope"));
    }
}
