//! Build script: writes each FMU's modelDescription.xml (quick-xml) from the variable tables the
//! crate also uses for get/set, and the C header of the exports (cbindgen), both into OUT_DIR. The
//! crate embeds the XML; tests compare both with the committed copies (modelDescription/, include/).

use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::Writer;
use std::io;
use std::path::PathBuf;

#[allow(dead_code)]
mod schema {
    include!("src/fmi2/schema.rs");
    include!("src/fmi2/fullcar_table.rs");
    include!("src/fmi2/companion_tables.rs");
    include!("src/fmi2/comfort_table.rs");
}
use schema::*;

type W = Writer<Vec<u8>>;

fn start(w: &mut W, name: &str, attrs: &[(&str, String)]) -> io::Result<()> {
    let mut e = BytesStart::new(name);
    for (k, v) in attrs {
        e.push_attribute((*k, v.as_str()));
    }
    w.write_event(Event::Start(e))
}

fn empty(w: &mut W, name: &str, attrs: &[(&str, String)]) -> io::Result<()> {
    let mut e = BytesStart::new(name);
    for (k, v) in attrs {
        e.push_attribute((*k, v.as_str()));
    }
    w.write_event(Event::Empty(e))
}

fn end(w: &mut W, name: &str) -> io::Result<()> {
    w.write_event(Event::End(BytesEnd::new(name)))
}

fn flag(b: bool) -> String {
    b.to_string()
}

/// 1-based index of each variable in ModelVariables, as ModelStructure refers to them.
fn index_of(info: &ModelInfo, name: &str) -> usize {
    1 + info
        .variables
        .iter()
        .position(|v| v.name == name)
        .unwrap_or_else(|| panic!("{}: dependency on unknown variable {name}", info.model_name))
}

fn deps_attr(info: &ModelInfo, d: Deps) -> Vec<(&'static str, String)> {
    match d {
        Deps::All => vec![],
        Deps::None => vec![("dependencies", String::new())],
        Deps::On(names) => {
            let idx: Vec<String> = names
                .iter()
                .map(|n| index_of(info, n).to_string())
                .collect();
            vec![("dependencies", idx.join(" "))]
        }
        Deps::ParametersAnd(names) => {
            let mut idx: Vec<usize> = info
                .variables
                .iter()
                .enumerate()
                .filter(|(_, v)| v.causality == Causality::Parameter)
                .map(|(i, _)| i + 1)
                .chain(names.iter().map(|n| index_of(info, n)))
                .collect();
            idx.sort_unstable();
            idx.dedup();
            let idx: Vec<String> = idx.iter().map(|i| i.to_string()).collect();
            vec![("dependencies", idx.join(" "))]
        }
    }
}

fn check(info: &ModelInfo) {
    for (i, v) in info.variables.iter().enumerate() {
        assert!(
            v.unit.is_empty() || info.units.iter().any(|u| u.name == v.unit),
            "{}: unit {} undeclared",
            v.name,
            v.unit
        );
        assert!(
            info.variables[i + 1..]
                .iter()
                .all(|o| o.name != v.name && (o.vr != v.vr || o.ty != v.ty)),
            "{}: duplicate name or value reference",
            v.name
        );
        let calculated = v.initial == Initial::Calculated;
        assert_eq!(
            calculated,
            v.start == Start::None,
            "{}: start iff not calculated",
            v.name
        );
    }
}

/// `numberOfEventIndicators` on the root element, for a model with Model Exchange.
fn event_indicators_attr(info: &ModelInfo) -> Option<(&'static str, String)> {
    info.model_exchange.map(|me| {
        (
            "numberOfEventIndicators",
            me.number_of_event_indicators.to_string(),
        )
    })
}

/// The `<ModelExchange>` element (before `<CoSimulation>`, as the FMI 2.0 schema orders them).
fn model_exchange(w: &mut W, info: &ModelInfo) -> io::Result<()> {
    let Some(me) = info.model_exchange else {
        return Ok(());
    };
    empty(
        w,
        "ModelExchange",
        &[
            ("modelIdentifier", info.model_identifier.into()),
            ("needsExecutionTool", flag(false)),
            (
                "completedIntegratorStepNotNeeded",
                flag(me.completed_integrator_step_not_needed),
            ),
            ("canBeInstantiatedOnlyOncePerProcess", flag(false)),
            ("canNotUseMemoryManagementFunctions", flag(true)),
            ("canGetAndSetFMUstate", flag(me.can_get_and_set_fmu_state)),
            ("canSerializeFMUstate", flag(me.can_serialize_fmu_state)),
            (
                "providesDirectionalDerivative",
                flag(me.provides_directional_derivative),
            ),
        ],
    )
}

/// An output's dependencies: at communication points (Co-Simulation) the inputs it declares; with
/// Model Exchange also the knowns of continuous-time mode every output may depend on
/// ([`MeCapabilities::output_knowns`]: the states and the road and speed inputs), since one
/// ModelStructure serves both interfaces.
fn output_deps_attr(info: &ModelInfo, v: &Variable) -> Vec<(&'static str, String)> {
    let Some(me) = info.model_exchange else {
        return deps_attr(info, v.output_deps);
    };
    let declared: &[&str] = match v.output_deps {
        Deps::All => return vec![],
        Deps::None => &[],
        Deps::On(names) | Deps::ParametersAnd(names) => names,
    };
    let mut idx: Vec<usize> = declared
        .iter()
        .chain(me.output_knowns)
        .map(|n| index_of(info, n))
        .collect();
    idx.sort_unstable();
    idx.dedup();
    let idx: Vec<String> = idx.iter().map(|i| i.to_string()).collect();
    vec![("dependencies", idx.join(" "))]
}

/// The `derivative` attribute (of the `<Real>` element) of a state derivative: the 1-based index
/// of its state.
fn derivative_attr(info: &ModelInfo, v: &Variable) -> Option<(&'static str, String)> {
    v.derivative_of
        .map(|state| ("derivative", index_of(info, state).to_string()))
}

/// ModelStructure/Derivatives: every state derivative with its dependencies, in index order.
fn derivatives(w: &mut W, info: &ModelInfo) -> io::Result<()> {
    let ders: Vec<(usize, &Variable)> = info
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.derivative_of.is_some())
        .collect();
    if ders.is_empty() {
        return Ok(());
    }
    start(w, "Derivatives", &[])?;
    for (i, v) in ders {
        let mut a = vec![("index", (i + 1).to_string())];
        a.extend(deps_attr(info, v.output_deps));
        empty(w, "Unknown", &a)?;
    }
    end(w, "Derivatives")
}

fn model_description(info: &ModelInfo) -> io::Result<String> {
    check(info);
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let caps = &info.capabilities;
    start(
        &mut w,
        "fmiModelDescription",
        &[
            ("fmiVersion", "2.0".into()),
            ("modelName", info.model_name.into()),
            ("guid", info.guid()),
            ("description", info.description.into()),
            ("version", info.version.into()),
            ("generationTool", "fullcar build.rs (quick-xml)".into()),
            ("variableNamingConvention", "structured".into()),
        ]
        .into_iter()
        .chain(event_indicators_attr(info))
        .collect::<Vec<_>>(),
    )?;
    model_exchange(&mut w, info)?;
    empty(
        &mut w,
        "CoSimulation",
        &[
            ("modelIdentifier", info.model_identifier.into()),
            ("needsExecutionTool", flag(false)),
            (
                "canHandleVariableCommunicationStepSize",
                flag(caps.can_handle_variable_communication_step_size),
            ),
            ("canInterpolateInputs", flag(caps.can_interpolate_inputs)),
            (
                "maxOutputDerivativeOrder",
                caps.max_output_derivative_order.to_string(),
            ),
            ("canRunAsynchronuously", flag(false)),
            ("canBeInstantiatedOnlyOncePerProcess", flag(false)),
            ("canNotUseMemoryManagementFunctions", flag(true)),
            ("canGetAndSetFMUstate", flag(caps.can_get_and_set_fmu_state)),
            ("canSerializeFMUstate", flag(caps.can_serialize_fmu_state)),
            (
                "providesDirectionalDerivative",
                flag(caps.provides_directional_derivative),
            ),
        ],
    )?;
    start(&mut w, "UnitDefinitions", &[])?;
    for u in info.units {
        match u.base {
            None => empty(&mut w, "Unit", &[("name", u.name.into())])?,
            Some(b) => {
                start(&mut w, "Unit", &[("name", u.name.into())])?;
                let names = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];
                let attrs: Vec<(&str, String)> = names
                    .iter()
                    .zip(b)
                    .filter(|(_, e)| *e != 0)
                    .map(|(n, e)| (*n, e.to_string()))
                    .collect();
                empty(&mut w, "BaseUnit", &attrs)?;
                end(&mut w, "Unit")?;
            }
        }
    }
    end(&mut w, "UnitDefinitions")?;
    start(&mut w, "LogCategories", &[])?;
    for (name, desc) in info.log_categories {
        empty(
            &mut w,
            "Category",
            &[("name", (*name).into()), ("description", (*desc).into())],
        )?;
    }
    end(&mut w, "LogCategories")?;
    let [t0, t1, tol, step] = info.default_experiment;
    empty(
        &mut w,
        "DefaultExperiment",
        &[
            ("startTime", t0.to_string()),
            ("stopTime", t1.to_string()),
            ("tolerance", tol.to_string()),
            ("stepSize", step.to_string()),
        ],
    )?;
    start(&mut w, "ModelVariables", &[])?;
    for (i, v) in info.variables.iter().enumerate() {
        w.write_event(Event::Comment(quick_xml::events::BytesText::new(&format!(
            " index {} ",
            i + 1
        ))))?;
        let mut attrs = vec![
            ("name", v.name.to_string()),
            ("valueReference", v.vr.to_string()),
            ("description", v.description.to_string()),
            (
                "causality",
                match v.causality {
                    Causality::Parameter => "parameter",
                    Causality::CalculatedParameter => "calculatedParameter",
                    Causality::Input => "input",
                    Causality::Output => "output",
                    Causality::Local => "local",
                }
                .into(),
            ),
            (
                "variability",
                match v.variability {
                    Variability::Fixed => "fixed",
                    Variability::Discrete => "discrete",
                    Variability::Continuous => "continuous",
                }
                .into(),
            ),
        ];
        match v.initial {
            Initial::Omitted => {}
            Initial::Exact => attrs.push(("initial", "exact".into())),
            Initial::Calculated => attrs.push(("initial", "calculated".into())),
        }
        start(&mut w, "ScalarVariable", &attrs)?;
        let mut t: Vec<(&str, String)> = Vec::new();
        if !v.unit.is_empty() {
            t.push(("unit", v.unit.into()));
        }
        let num = |x: f64, int: bool| {
            if int {
                (x as i64).to_string()
            } else {
                x.to_string()
            }
        };
        let int = v.ty == VarType::Integer;
        if let Some(m) = v.min {
            t.push(("min", num(m, int)));
        }
        if let Some(m) = v.max {
            t.push(("max", num(m, int)));
        }
        match v.start {
            Start::None => {}
            Start::Real(x) => t.push(("start", x.to_string())),
            Start::Integer(x) => t.push(("start", x.to_string())),
            Start::Boolean(x) => t.push(("start", x.to_string())),
            Start::String(x) => t.push(("start", x.to_string())),
        }
        t.extend(derivative_attr(info, v));
        let tag = match v.ty {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
        };
        empty(&mut w, tag, &t)?;
        end(&mut w, "ScalarVariable")?;
    }
    end(&mut w, "ModelVariables")?;
    start(&mut w, "ModelStructure", &[])?;
    let outputs: Vec<(usize, &Variable)> = info
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .collect();
    if !outputs.is_empty() {
        start(&mut w, "Outputs", &[])?;
        for (i, v) in &outputs {
            let mut a = vec![("index", (i + 1).to_string())];
            a.extend(output_deps_attr(info, v));
            empty(&mut w, "Unknown", &a)?;
        }
        end(&mut w, "Outputs")?;
    }
    derivatives(&mut w, info)?;
    // Initial unknowns: outputs, calculated parameters and (Model Exchange) states and
    // derivatives (all initial="calculated"), in index order.
    start(&mut w, "InitialUnknowns", &[])?;
    for (i, v) in info.variables.iter().enumerate() {
        if v.initial == Initial::Calculated {
            let mut a = vec![("index", (i + 1).to_string())];
            a.extend(deps_attr(info, v.initial_deps));
            empty(&mut w, "Unknown", &a)?;
        }
    }
    end(&mut w, "InitialUnknowns")?;
    end(&mut w, "ModelStructure")?;
    end(&mut w, "fmiModelDescription")?;
    let mut s = String::from_utf8(w.into_inner()).expect("UTF-8 XML");
    s.push('\n');
    Ok(s)
}

/// The font the CLI's figures embed (PNG text needs the glyphs; SVG layout measures with them).
/// DejaVu Sans from Debian's fonts-dejavu-core, or the file FULLCAR_FONT names.
fn figure_font() {
    println!("cargo:rerun-if-env-changed=FULLCAR_FONT");
    let candidates = [
        std::env::var("FULLCAR_FONT").unwrap_or_default(),
        "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf".to_string(),
    ];
    let font = candidates
        .iter()
        .find(|p| !p.is_empty() && std::path::Path::new(p).is_file())
        .unwrap_or_else(|| {
            panic!(
                "no font for the CLI's figures: install Debian's fonts-dejavu-core \
                 (apt-get install fonts-dejavu-core) or set FULLCAR_FONT to a .ttf file"
            )
        });
    println!("cargo:rerun-if-changed={font}");
    println!("cargo:rustc-env=FULLCAR_FONT_FILE={font}");
}

fn main() {
    figure_font();
    let out = PathBuf::from(std::env::var_os("OUT_DIR").expect("OUT_DIR"));
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-changed=src/fmi2/schema.rs");
    println!("cargo:rerun-if-changed=src/fmi2/fullcar_table.rs");
    println!("cargo:rerun-if-changed=src/fmi2/companion_tables.rs");
    println!("cargo:rerun-if-changed=src/fmi2/comfort_table.rs");
    println!("cargo:rerun-if-changed=src/fmi2/exports.rs");
    println!("cargo:rerun-if-changed=src/fmi2/exports_me.rs");
    println!("cargo:rerun-if-changed=cbindgen.toml");

    // One entry per packaged model (the Seat and Tire companions join here).
    const MODELS: &[&ModelInfo] = &[&FULLCAR_INFO, &SEAT_INFO, &TIRE_INFO, &COMFORT_INFO];
    for info in MODELS {
        let xml = model_description(info).expect("writing modelDescription.xml");
        std::fs::write(out.join(format!("{}.xml", info.model_identifier)), xml).expect("write XML");
    }

    let config = cbindgen::Config::from_file("cbindgen.toml").expect("cbindgen.toml");
    cbindgen::Builder::new()
        .with_config(config)
        .with_src("src/fmi2/exports.rs")
        .with_src("src/fmi2/exports_me.rs")
        .generate()
        .expect("cbindgen: generating the header")
        .write_to_file(out.join("fullcar_fmi2.h"));
}
