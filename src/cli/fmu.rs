//! `fullcar fmu`: packages each model as `<modelIdentifier>.fmu` (FMI 2.0 section 2.3): the
//! generated modelDescription.xml, the shared library as binaries/linux64/<id>.so, an HTML page of
//! the interface and a reference result of the default experiment. Packaging every model also
//! writes the coupled systems as SSP archives ([`super::ssp`]).

use crate::fmi2::instance::Component;
use crate::fmi2::logger::Logger;
use crate::fmi2::registry::{self, Packaged};
use crate::fmi2::schema::{Causality, ModelInfo, Start, VarType};
use clap::Args as ClapArgs;
use std::io::Write;
use std::path::{Path, PathBuf};

/// Options of `fullcar fmu`.
#[derive(Debug, Clone, ClapArgs)]
pub struct Args {
    /// Output directory.
    #[arg(long, default_value = "target/fmu")]
    pub out: PathBuf,
    /// The cdylib to ship (default: libfullcar.so next to this executable, i.e. target/release).
    #[arg(long)]
    pub lib: Option<PathBuf>,
    /// Only this model (default: every model, and the coupled systems as .ssp files).
    #[arg(long)]
    pub model: Option<String>,
    /// Communication step of the .ssp files' default experiment (s).
    #[arg(long, default_value_t = 1e-3)]
    pub ssp_step: f64,
    /// Stop time of the .ssp files' default experiment (s).
    #[arg(long, default_value_t = 2.0)]
    pub ssp_stop: f64,
}

/// Whether `needle` occurs in `haystack` (the cdylib embeds its modelDescription.xml verbatim).
fn contains(haystack: &[u8], needle: &[u8]) -> bool {
    let Some((&first, rest)) = needle.split_first() else {
        return true;
    };
    haystack
        .iter()
        .enumerate()
        .filter(|&(_, &b)| b == first)
        .any(|(i, _)| haystack.get(i + 1..i + 1 + rest.len()) == Some(rest))
}

/// Runs the subcommand.
pub fn run(a: &Args) -> Result<(), String> {
    let lib = match &a.lib {
        Some(l) => l.clone(),
        None => std::env::current_exe()
            .map_err(|e| format!("cannot locate the executable: {e}"))?
            .with_file_name("libfullcar.so"),
    };
    let so = std::fs::read(&lib).map_err(|e| {
        format!(
            "cannot read the FMU binary {}: {e} (run `cargo build --release` first)",
            lib.display()
        )
    })?;
    std::fs::create_dir_all(&a.out).map_err(|e| format!("{}: {e}", a.out.display()))?;
    for p in registry::MODELS {
        if a.model
            .as_deref()
            .is_some_and(|m| m != p.info.model_identifier)
        {
            continue;
        }
        if !contains(&so, p.model_description.as_bytes()) {
            return Err(format!(
                "{} was built from another interface than this executable's {} (stale: `cargo run` \
                 does not relink the cdylib); run `cargo build --release` first",
                lib.display(),
                p.info.model_identifier
            ));
        }
        let path = a.out.join(format!("{}.fmu", p.info.model_identifier));
        write_fmu(p, &so, &path)?;
        println!("wrote {} ({})", path.display(), p.info.guid());
        let osp = a.out.join(format!(
            "{}_OspModelDescription.xml",
            p.info.model_identifier
        ));
        std::fs::write(&osp, crate::fmi2::osp::osp_model_description(p.info))
            .map_err(|e| format!("{}: {e}", osp.display()))?;
    }
    if a.model.is_none() {
        super::ssp::write_all(&a.out, &a.out, a.ssp_step, a.ssp_stop)?;
    }
    Ok(())
}

/// Writes one .fmu archive.
pub fn write_fmu(p: &Packaged, so: &[u8], path: &Path) -> Result<(), String> {
    use zip::write::SimpleFileOptions;
    let id = p.info.model_identifier;
    let file = std::fs::File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut z = zip::ZipWriter::new(file);
    let opts = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    let csv = reference_csv(p.info)?;
    let files: [(String, &[u8]); 4] = [
        (
            "modelDescription.xml".into(),
            p.model_description.as_bytes(),
        ),
        (format!("binaries/linux64/{id}.so"), so),
        ("documentation/index.html".into(), &[]),
        ("resources/reference.csv".into(), csv.as_bytes()),
    ];
    let html = documentation(p.info);
    let err = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
    for (name, data) in files {
        let data = if name.ends_with("index.html") {
            html.as_bytes()
        } else {
            data
        };
        let o = if name.ends_with(".so") {
            opts.unix_permissions(0o755)
        } else {
            opts
        };
        z.start_file(name, o).map_err(|e| err(&e))?;
        z.write_all(data).map_err(|e| err(&e))?;
    }
    z.finish().map_err(|e| err(&e))?;
    Ok(())
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The interface page (fmu/documentation/index.html.in filled from the variable table).
pub fn documentation(info: &ModelInfo) -> String {
    let rows: String = info
        .variables
        .iter()
        .map(|v| {
            let start = match v.start {
                Start::None => String::new(),
                Start::Real(x) => x.to_string(),
                Start::Integer(x) => x.to_string(),
                Start::Boolean(x) => x.to_string(),
                Start::String(x) => x.to_string(),
            };
            let range = match (v.min, v.max) {
                (Some(a), Some(b)) => format!("[{a}, {b}]"),
                (Some(a), None) => format!("&ge; {a}"),
                (None, Some(b)) => format!("&le; {b}"),
                (None, None) => String::new(),
            };
            format!(
                "<tr><td><code>{}</code></td><td>{:?}</td><td>{:?}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                esc(v.name),
                v.causality,
                v.ty,
                start,
                esc(v.unit),
                range,
                esc(v.description)
            )
        })
        .collect();
    let [t0, t1, _, h] = info.default_experiment;
    include_str!("../../fmu/documentation/index.html.in")
        .replace("{{MODEL}}", info.model_identifier)
        .replace("{{DESCRIPTION}}", &esc(info.description))
        .replace("{{GUID}}", &info.guid())
        .replace(
            "{{EXPERIMENT}}",
            &format!("From {t0} s to {t1} s with communication step {h} s, default parameters."),
        )
        .replace("{{ROWS}}", &rows)
        .replace(
            "{{FEEDTHROUGH}}",
            &esc(&super::fmudoc::feedthrough_sentence(info)),
        )
}

/// The default experiment run through the FMI layer (same code path as a host, minus the C ABI):
/// time and every output at each communication point.
pub fn reference_csv(info: &'static ModelInfo) -> Result<String, String> {
    let log = Logger::new(
        None,
        std::ptr::null_mut(),
        "reference",
        info.log_categories,
        false,
    );
    let mut c: Box<dyn Component> =
        registry::instantiate(info, log, None).ok_or("model not registered")?;
    let [t0, t1, _, h] = info.default_experiment;
    let outs: Vec<_> = info
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output && v.ty == VarType::Real)
        .collect();
    let vrs: Vec<u32> = outs.iter().map(|v| v.vr).collect();
    let mut csv = String::from("time");
    for v in &outs {
        csv.push_str(&format!(",{}", v.name));
    }
    csv.push('\n');
    c.setup_experiment(t0, Some(t1))?;
    c.enter_initialization_mode()?;
    c.exit_initialization_mode()?;
    let n = ((t1 - t0) / h).round() as u64;
    let mut y = vec![0.0; vrs.len()];
    for k in 0..=n {
        let t = t0 + k as f64 * h;
        if k > 0 {
            c.do_step(t0 + (k - 1) as f64 * h, h)?;
        }
        c.get_reals(&vrs, &mut y)?;
        csv.push_str(&format!("{t}"));
        for x in &y {
            csv.push_str(&format!(",{x:e}"));
        }
        csv.push('\n');
    }
    Ok(csv)
}
