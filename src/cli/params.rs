//! The FMU's parameters on the command line: `--set NAME=VALUE`, `--params FILE.ssv` and
//! `fullcar params --out FILE.ssv`.
//!
//! There is one list of parameters, the library's (`study::PARAMETERS`, `src/study/params.rs`),
//! from which the FMU's parameter rows are made, and one check, the parameter's own (its type and
//! range); the values then go through the library's `ParameterSet::config` to the simulator
//! configuration, as the FMU's do. So a name, a range and a message are the same on the command
//! line, in an SSP and in fmpy, and a parameter added to the list is settable here and on the FMU
//! without a second list. This file only parses text and says which command takes what.
//!
//! Which parameters a command takes: the vehicle (`modes`, `frf`, every command), the Newmark
//! parameters (`simulate`, the only command running Newmark), the built-in road's spectrum
//! (`simulate`, `exposure`, `export-system`). The parameters a command has its own flag for
//! (`solver.step` = `--step`, `road.class` = `--road`, `road.seed` = `--seed`, `solver` =
//! `--solver`, `exposure.duration` = `--periods`) are set with that flag. Co-simulation settings
//! (`road.source`, the couplings) have no meaning for the whole car the CLI simulates.
//!
//! A parameter file may hold every parameter (the file `fullcar params --out` writes does): a
//! command applies the values it uses, checks the others and ignores them, and refuses a file whose
//! value for a flag's parameter differs from the flag (say which one wins) or that sets a
//! co-simulation setting away from its default.

use crate::model::VehicleParams;
use crate::road::RoadClass;
use crate::sim::SimConfig;
use crate::study::{Group, Kind, Parameter, ParameterSet, PARAMETERS};
use std::path::Path;

/// A group of parameters a command may take.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Uses {
    /// The 21 vehicle parameters of paper Table 1.
    Vehicle,
    /// `newmark.beta`, `newmark.gamma`.
    Newmark,
    /// The built-in road's spectrum and coherence (`road.*` but class, seed and source).
    RoadSpectrum,
}

/// What `modes` and `frf` take.
pub const VEHICLE: &[Uses] = &[Uses::Vehicle];
/// What `simulate` takes.
pub const SIMULATE: &[Uses] = &[Uses::Vehicle, Uses::Newmark, Uses::RoadSpectrum];
/// What `exposure` and `export-system` take (they run the exact state-space solution).
pub const DRIVE: &[Uses] = &[Uses::Vehicle, Uses::RoadSpectrum];
/// What `paper` takes: everything any of its sections takes (each section gets its part).
pub const PAPER: &[Uses] = SIMULATE;

/// How the command line treats one FMU parameter.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Role {
    /// Settable with `--set` by the commands that use the group.
    Used(Uses),
    /// Set by this command-line flag instead.
    Flag(&'static str),
    /// Not meaningful on the command line, for this reason.
    NotCli(&'static str),
}

fn role(name: &str) -> Role {
    let Some(p) = crate::study::params::parameter(name) else {
        return Role::NotCli("not used by the command line");
    };
    match (p.group, name) {
        (Group::Vehicle | Group::Element, _) => Role::Used(Uses::Vehicle),
        (Group::SolverParameter, _) => Role::Used(Uses::Newmark),
        (Group::RoadSpectrum, _) => Role::Used(Uses::RoadSpectrum),
        (_, "solver") => Role::Flag("--solver"),
        (_, "solver.step") => Role::Flag("--step"),
        (_, "road.class") => Role::Flag("--road"),
        (_, "road.seed") => Role::Flag("--seed"),
        (_, "seat.axes") => Role::NotCli(
            "the FMU's opt-in meters: `exposure` measures every seat axis where the step allows",
        ),
        (_, "seat.trade_offs") => Role::Flag("--trade-offs"),
        (_, "seat.end_stop_gap") => Role::Flag("--end-stop-gap"),
        (Group::Exposure, _) => Role::Flag("--periods"),
        (Group::Road, _) => Role::NotCli("the command line drives the car over the built-in road"),
        (Group::Coupling, _) => Role::NotCli(
            "a co-simulation setting: the command line simulates the whole car with its own seat and tires",
        ),
        (Group::Solver, _) => Role::NotCli("not used by the command line"),
    }
}

/// The command-line flag that sets the FMU parameter `name` instead of `--set`, if any.
pub fn own_flag(name: &str) -> Option<&'static str> {
    match role(name) {
        Role::Flag(f) => Some(f),
        _ => None,
    }
}

/// Whether `text` is the FMU's start value of parameter `name` (a parameter file written by
/// `fullcar params --out` lists every parameter, most at their defaults).
pub fn is_start_value(name: &str, text: &str) -> bool {
    find(name)
        .and_then(|p| checked(p, text).ok().map(|v| v == p.default))
        .unwrap_or(false)
}

/// Whether a command taking `uses` accepts the `--set` entry `assignment` (`NAME=VALUE`).
pub fn takes(uses: &[Uses], assignment: &str) -> bool {
    let name = assignment
        .split_once('=')
        .map_or(assignment, |(n, _)| n)
        .trim();
    match role(name) {
        Role::Used(g) => uses.contains(&g),
        _ => true,
    }
}

fn group_text(g: Uses) -> &'static str {
    match g {
        Uses::Vehicle => "the vehicle parameters",
        Uses::Newmark => "the Newmark parameters",
        Uses::RoadSpectrum => "the road spectrum parameters",
    }
}

/// The settable parameters, in the FMU table's order.
pub fn table() -> impl Iterator<Item = &'static Parameter> {
    PARAMETERS.iter()
}

/// Whether `name` is a settable FullCar parameter.
pub fn exists(name: &str) -> bool {
    find(name).is_some()
}

/// "; did you mean 'seat.k'?" for an unknown parameter `name`: the parameter that differs only
/// in case, else the closest within two edits; empty when none is that close.
pub fn did_you_mean(name: &str) -> String {
    let lower = name.to_ascii_lowercase();
    let best = table()
        .map(|p| p.name)
        .map(|n| {
            let d = if n.to_ascii_lowercase() == lower {
                0
            } else {
                edit_distance(&lower, &n.to_ascii_lowercase())
            };
            (d, n)
        })
        .min();
    match best {
        Some((d, n)) if d <= 2 => format!("; did you mean '{n}'?"),
        _ => String::new(),
    }
}

/// Levenshtein distance (insertions, deletions, substitutions) between `a` and `b`.
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut diag = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let up = row[j + 1];
            row[j + 1] = (diag + usize::from(ca != cb)).min(row[j] + 1).min(up + 1);
            diag = up;
        }
    }
    row[b.len()]
}

fn find(name: &str) -> Option<&'static Parameter> {
    crate::study::params::parameter(name)
}

/// `--set` entries with an element curve given whole under its FMI 3.0 array's name
/// (`front.damper_v=-1,0,1`) as one entry per point (`front.damper_v1=-1`, ...); the others as
/// they are.
fn expand_curves(set: &[String]) -> Result<Vec<String>, String> {
    use crate::model::elements::{row, CURVE_POINTS};
    let mut out = Vec::new();
    for s in set {
        let curve = s.split_once('=').filter(|(name, _)| {
            let name = name.trim();
            find(name).is_none() && row(&format!("{name}1")).is_some()
        });
        let Some((name, text)) = curve else {
            out.push(s.clone());
            continue;
        };
        let name = name.trim();
        let values: Vec<&str> = text.split(',').collect();
        if values.len() > CURVE_POINTS {
            return Err(format!(
                "--set {name}: {} values given, a curve has at most {CURVE_POINTS} points",
                values.len()
            ));
        }
        for (i, v) in values.iter().enumerate() {
            out.push(format!("{name}{}={}", i + 1, v.trim()));
        }
    }
    Ok(out)
}

/// Parses `text` as a value of `p`'s type (an Integer as the FMU's 32-bit one) and checks it
/// against the parameter's range.
fn checked(p: &Parameter, text: &str) -> Result<f64, String> {
    let t = text.trim();
    let value = match p.kind {
        Kind::Real => t
            .parse()
            .map_err(|_| format!("{}: '{t}' is not a number", p.name))?,
        Kind::Integer => f64::from(
            t.parse::<i32>()
                .map_err(|_| format!("{}: '{t}' is not an integer", p.name))?,
        ),
    };
    p.check(value).map_err(|e| e.to_string())?;
    Ok(value)
}

/// `x` as a value of `p` is printed (an Integer without a fraction).
fn shown(p: &Parameter, x: f64) -> String {
    match p.kind {
        Kind::Integer => format!("{}", x as i64),
        Kind::Real => crate::num::Num(x).to_string(),
    }
}

/// The parameter values of one command run: defaults, then the `--params` file, then `--set`.
#[derive(Clone, Debug)]
pub struct Parameters {
    values: ParameterSet,
}

impl Parameters {
    /// Resolves the `--params` file `params` and the `--set` entries `set` for a command named
    /// `command` taking `uses`; `flags` are the values of the command's own flags for the
    /// parameters they set (name, value, flag).
    pub fn resolve(
        params: Option<&Path>,
        set: &[String],
        command: &str,
        uses: &[Uses],
        flags: &[(&str, f64, &str)],
    ) -> Result<Self, String> {
        let mut values = ParameterSet::default();
        if let Some(file) = params {
            for (name, text) in read_ssv(file)? {
                let at = |msg: String| format!("{}: {msg}", file.display());
                let var = find(&name).ok_or_else(|| {
                    at(format!(
                        "unknown parameter '{name}'{} (`fullcar params` lists the FullCar parameters)",
                        did_you_mean(&name)
                    ))
                })?;
                let value = checked(var, &text).map_err(at)?;
                match role(&name) {
                    Role::Used(g) if uses.contains(&g) => {
                        values.set(var.name, value).map_err(|e| at(e.to_string()))?
                    }
                    Role::Used(_) => {}
                    // A file lists every parameter, most at their start values: only a value
                    // the file changes can disagree with the command's flag.
                    Role::Flag(_) if value == var.default => {}
                    Role::Flag(_) => {
                        if let Some((_, v, f)) = flags.iter().find(|(n, _, _)| *n == name) {
                            if value != *v {
                                let value = shown(var, value);
                                return Err(at(format!(
                                    "{name} = {value} but {f} is {v}: the flag decides; pass {f} {value} or remove {name} from the file"
                                )));
                            }
                        }
                    }
                    Role::NotCli(why) => {
                        if value != var.default {
                            return Err(at(format!(
                                "{name} = {}: {why} (only the default {} is accepted)",
                                shown(var, value),
                                shown(var, var.default)
                            )));
                        }
                    }
                }
            }
        }
        for s in &expand_curves(set)? {
            let (name, text) = s
                .split_once('=')
                .ok_or_else(|| format!("--set expects NAME=VALUE, got '{s}'"))?;
            let name = name.trim();
            let var = find(name).ok_or_else(|| {
                format!(
                    "--set {name}: unknown parameter '{name}'{} (`fullcar params` lists the FullCar parameters)",
                    did_you_mean(name)
                )
            })?;
            match role(name) {
                Role::Used(g) if uses.contains(&g) => {}
                Role::Used(g) => {
                    let takes: Vec<&str> = uses.iter().map(|&u| group_text(u)).collect();
                    return Err(format!(
                        "--set {name}: `{command}` does not use {} (it takes {})",
                        group_text(g),
                        takes.join(", ")
                    ));
                }
                Role::Flag(flag) => {
                    return Err(format!(
                        "--set {name}: set it with `{command} {flag}` (the command's own option)"
                    ))
                }
                Role::NotCli(why) => return Err(format!("--set {name}: {why}")),
            }
            let value = checked(var, text).map_err(|e| format!("--set {e}"))?;
            values
                .set(var.name, value)
                .map_err(|e| format!("--set {e}"))?;
        }
        let p = Self { values };
        // Combinations (e.g. Newmark beta with gamma) and the vehicle as a whole, as the FMU
        // checks them at fmi2ExitInitializationMode.
        p.config_unchecked()?;
        Ok(p)
    }

    fn config_unchecked(&self) -> Result<SimConfig, String> {
        self.values.config().map_err(|e| e.to_string())
    }

    /// The vehicle (Table 1 with the values set).
    pub fn vehicle(&self) -> VehicleParams {
        self.config_unchecked().expect("checked in resolve").vehicle
    }

    /// The simulator configuration for a drive over the built-in road of `class` with `seed` and
    /// internal step `step` (flags of the command), the Newmark solver unless the caller replaces
    /// it.
    pub fn config(&self, class: RoadClass, seed: u64, step: f64) -> Result<SimConfig, String> {
        let mut v = self.values.clone();
        if seed > crate::study::params::MAX_SEED {
            return Err(format!(
                "--seed {seed} is invalid: must be in [0, {}]",
                i32::MAX
            ));
        }
        let put =
            |v: &mut ParameterSet, name: &str, x: f64| v.set(name, x).map_err(|e| e.to_string());
        put(&mut v, "road.class", class.index() as f64)?;
        put(&mut v, "road.seed", seed as f64)?;
        put(&mut v, "solver.step", step)?;
        v.config().map_err(|e| e.to_string())
    }
}

/// Checks `--step` against the FMU's `solver.step` range, naming the flag.
pub fn check_step(step: f64) -> Result<(), String> {
    let var = find("solver.step").expect("solver.step is in the table");
    var.check(step).map_err(|_| {
        format!(
            "--step {step} is invalid: must be finite and >= {} s",
            var.range.min
        )
    })
}

/// Reads the parameters of an SSP 1.0 parameter set (`ssv:ParameterSet`) as (name, value text);
/// the value's element must match the variable's type.
pub fn read_ssv(path: &Path) -> Result<Vec<(String, String)>, String> {
    use super::limits::{MAX_SSV_BYTES, MAX_SSV_DEPTH};
    use quick_xml::events::Event;
    use quick_xml::name::ResolveResult;
    let at = |m: String| format!("{}: {m}", path.display());
    let text = super::limits::read_text(path, "--params", MAX_SSV_BYTES)?;
    let mut reader = quick_xml::NsReader::from_str(&text);
    let mut out = Vec::new();
    let mut current: Option<String> = None;
    let mut root_seen = false;
    // Line numbers counted as the reader moves on (linear in the file), and the nesting depth
    // bounded, so that no file costs more than its length.
    let (mut line, mut counted) = (1usize, 0usize);
    let mut depth = 0usize;
    loop {
        let pos = (reader.buffer_position() as usize).min(text.len());
        line += text.as_bytes()[counted..pos.max(counted)]
            .iter()
            .filter(|&&b| b == b'\n')
            .count();
        counted = counted.max(pos);
        let (ns, ev) = reader
            .read_resolved_event()
            .map_err(|e| at(format!("line {line}: not well-formed XML: {e}")))?;
        let in_ssv = matches!(ns, ResolveResult::Bound(n) if n.0 == SSV_NAMESPACE);
        let ns_text = match ns {
            ResolveResult::Bound(n) => format!("namespace {}", n.0),
            ResolveResult::Unbound => "no namespace".to_string(),
            ResolveResult::Unknown(p) => format!("an undeclared prefix '{p}'"),
        };
        let (e, empty) = match &ev {
            Event::Start(e) => {
                depth += 1;
                if depth > MAX_SSV_DEPTH {
                    return Err(at(format!(
                        "line {line}: elements nested more than {MAX_SSV_DEPTH} deep; an SSP \
                         parameter set needs 5"
                    )));
                }
                (e, false)
            }
            Event::Empty(e) => (e, true),
            Event::End(e) => {
                depth = depth.saturating_sub(1);
                if AsRef::<str>::as_ref(&e.local_name()) == "Parameter" {
                    current = None;
                }
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        if !in_ssv {
            if !root_seen {
                return Err(at(format!(
                    "line {line}: the root element <{}> is in {ns_text}, not an SSP 1.0 parameter \
                     set <ssv:ParameterSet xmlns:ssv=\"{SSV_NAMESPACE}\">",
                    AsRef::<str>::as_ref(&e.name())
                )));
            }
            // Annotations and other vendors' elements are not parameters.
            continue;
        }
        let local = AsRef::<str>::as_ref(&e.local_name()).to_string();
        let attr = |key: &str| -> Result<Option<String>, String> {
            for a in e.attributes() {
                let a = a.map_err(|e| at(format!("line {line}: {e}")))?;
                if AsRef::<str>::as_ref(&a.key) == key {
                    let v = a
                        .normalized_value(quick_xml::XmlVersion::Implicit1_0)
                        .map_err(|e| at(format!("line {line}: {e}")))?;
                    return Ok(Some(v.into_owned()));
                }
            }
            Ok(None)
        };
        if !root_seen {
            if local != "ParameterSet" {
                return Err(at(format!(
                    "line {line}: the root element is <{local}>, not an SSP parameter set <ssv:ParameterSet>"
                )));
            }
            root_seen = true;
            continue;
        }
        match local.as_str() {
            "Parameter" => {
                let name = attr("name")?
                    .ok_or_else(|| at(format!("line {line}: <ssv:Parameter> without a name")))?;
                if !empty {
                    current = Some(name);
                }
            }
            "Real" | "Integer" | "Boolean" | "String" | "Enumeration" | "Binary" => {
                let Some(name) = current.clone() else {
                    continue;
                };
                let value = attr("value")?.ok_or_else(|| {
                    at(format!(
                        "line {line}: {name}: <ssv:{local}> without a value"
                    ))
                })?;
                let var = find(&name);
                let expected = var.map(|v| format!("{:?}", v.kind));
                if let Some(ty) = expected.filter(|ty| *ty != local) {
                    return Err(at(format!(
                        "line {line}: {name} is a FullCar {ty}, the file gives <ssv:{local}>"
                    )));
                }
                if local == "Real" {
                    if let (Some(unit), Some(v)) = (attr("unit")?, var) {
                        if unit != v.unit {
                            return Err(at(format!(
                                "line {line}: {name} is in {}, the file gives unit=\"{unit}\" (no conversion is done)",
                                if v.unit.is_empty() { "no unit" } else { v.unit }
                            )));
                        }
                    }
                }
                if out.iter().any(|(n, _): &(String, String)| *n == name) {
                    return Err(at(format!("line {line}: {name} is given twice")));
                }
                out.push((name, value));
            }
            _ => {}
        }
    }
    if !root_seen {
        return Err(at(not_xml(&text)));
    }
    Ok(out)
}

/// What a file without any XML element is, for the message: empty, or text that is not XML (the
/// first line quoted; a CSV table is named as one, since roads and speeds come as CSV).
fn not_xml(text: &str) -> String {
    const FIX: &str =
        "--params takes an SSP parameter set (.ssv), e.g. from `fullcar params --out car.ssv`";
    let Some(first) = text.lines().map(str::trim).find(|l| !l.is_empty()) else {
        return format!("empty file; {FIX}");
    };
    let shown: String = first.chars().take(60).collect();
    let ellipsis = if first.chars().count() > 60 {
        "..."
    } else {
        ""
    };
    let head: Vec<&str> = text
        .lines()
        .filter(|l| !l.trim().is_empty())
        .take(5)
        .collect();
    let what = if head.iter().all(|l| l.contains(',') || l.starts_with('#')) {
        "a CSV table, not XML (a measured road or speed profile goes to --road-file or --speed-file)"
    } else {
        "text without any XML element"
    };
    format!("line 1 '{shown}{ellipsis}': {what}; {FIX}")
}

/// The namespace of SSP 1.0 parameter sets (SSP 1.0 section 7).
const SSV_NAMESPACE: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";

/// Arguments of `params`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Write every parameter's default, unit and description as an SSP parameter set (.ssv).
    #[arg(long)]
    pub out: Option<std::path::PathBuf>,
    /// Print the table as JSON.
    #[arg(long)]
    pub json: bool,
}

/// One row of `fullcar params`.
#[derive(serde::Serialize)]
struct Row {
    name: &'static str,
    #[serde(rename = "type")]
    ty: String,
    default: serde_json::Value,
    unit: &'static str,
    min: Option<f64>,
    max: Option<f64>,
    /// How the command line sets it: `--set` (with the commands) or the flag.
    cli: String,
    description: &'static str,
}

fn cli_text(name: &str) -> String {
    match role(name) {
        Role::Used(Uses::Vehicle) => "--set (every command)".into(),
        Role::Used(Uses::Newmark) => "--set (simulate, paper)".into(),
        Role::Used(Uses::RoadSpectrum) => "--set (simulate, exposure, export-system, paper)".into(),
        Role::Flag(f) => f.to_string(),
        Role::NotCli(_) => "FMU only".into(),
    }
}

/// Runs `params`: the table on stdout, the .ssv file with `--out`.
pub fn run(a: &Args) -> Result<(), String> {
    if let Some(path) = &a.out {
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        }
        std::fs::write(path, crate::package::ssv::default_parameter_set())
            .map_err(|e| format!("{}: {e}", path.display()))?;
    }
    let rows: Vec<Row> = table()
        .map(|v| Row {
            name: v.name,
            ty: format!("{:?}", v.kind),
            default: match v.kind {
                Kind::Real => serde_json::json!(v.default),
                Kind::Integer => serde_json::json!(v.default as i32),
            },
            unit: v.unit,
            min: Some(v.range.min),
            max: Some(v.range.max),
            cli: cli_text(v.name),
            description: v.description,
        })
        .collect();
    if a.json {
        return super::json::emit(&serde_json::json!({
            "parameters": rows,
            "file": a.out,
        }));
    }
    let cells: Vec<[String; 5]> = rows
        .iter()
        .map(|r| {
            let unit = if r.unit.is_empty() { "-" } else { r.unit };
            [
                r.name.into(),
                r.default.to_string(),
                unit.into(),
                r.cli.clone(),
                r.description.into(),
            ]
        })
        .collect();
    let mut text = aligned(
        &["parameter", "default", "unit", "set by", "description"],
        &cells,
    );
    if let Some(p) = &a.out {
        text.push_str(&format!("wrote {}\n", p.display()));
    }
    super::stdout::write_all(&text)
}

/// The table in columns as wide as their widest cell (the last column runs free), under a header:
/// `serde_json::Value`'s Display ignores width and alignment, so every cell is a string first.
fn aligned(header: &[&str; 5], cells: &[[String; 5]]) -> String {
    let mut width = header.map(|h| h.chars().count());
    for row in cells {
        for (w, c) in width.iter_mut().zip(row) {
            *w = (*w).max(c.chars().count());
        }
    }
    let line = |row: [&str; 5]| {
        let mut l = String::new();
        for (i, c) in row.iter().enumerate() {
            if i + 1 == row.len() {
                l.push_str(c);
            } else {
                // The default is a number: right-aligned; the rest left-aligned.
                let pad = " ".repeat(width[i] - c.chars().count());
                if i == 1 {
                    l.push_str(&format!("{pad}{c}  "));
                } else {
                    l.push_str(&format!("{c}{pad}  "));
                }
            }
        }
        l.push('\n');
        l
    };
    let mut text = line(*header);
    for row in cells {
        text.push_str(&line([&row[0], &row[1], &row[2], &row[3], &row[4]]));
    }
    text
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_s_columns_line_up_whatever_the_cell_widths() {
        let cells = [
            [
                "seat.m".to_string(),
                "100.0".into(),
                "kg".into(),
                "--set".into(),
                "Mass".into(),
            ],
            [
                "front.k_tire".into(),
                "200000.0".into(),
                "N.s/m".into(),
                "--solver".into(),
                "x".into(),
            ],
        ];
        let text = aligned(
            &["parameter", "default", "unit", "set by", "description"],
            &cells,
        );
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), 3);
        // Each column starts at the same character in every line: the unit column after the
        // right-aligned default, the description after the set-by column.
        let at = |l: &str, s: &str| l.find(s).unwrap();
        assert_eq!(at(lines[1], "kg"), at(lines[2], "N.s/m"));
        assert_eq!(at(lines[1], "kg"), at(lines[0], "unit"));
        assert_eq!(at(lines[1], "Mass"), at(lines[2], "x"));
        assert_eq!(at(lines[1], "100.0") + 5, at(lines[2], "200000.0") + 8);
    }

    #[test]
    fn every_table_parameter_has_a_role_and_the_written_file_reads_back() {
        let dir = std::env::temp_dir().join(format!("fullcar-ssv-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("car.ssv");
        std::fs::write(&path, crate::package::ssv::default_parameter_set()).unwrap();
        let read = read_ssv(&path).unwrap();
        assert_eq!(read.len(), table().count());
        for (name, text) in &read {
            let var = find(name).unwrap();
            assert_eq!(checked(var, text).unwrap(), var.default, "{name}");
        }
        std::fs::remove_dir_all(&dir).ok();
    }
}
