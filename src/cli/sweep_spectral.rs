//! `sweep FILE --method spectral`: every condition of the sweep plan by the stationary method
//! (a plain run as a one-period day of `exposure`, a duty cycle as `exposure --cycle --method
//! spectral` does it, [`super::cycle_spectral::evaluate`]). There is no road realisation, so seeds
//! mean nothing and are refused; the table gives each condition's expected values and the
//! percentiles over roads of what one realisation of the day measures (each drive measured for
//! `duration`, a cycle's periods for their `measure`): summary.csv (and design.csv when seat.k and
//! seat.c are axes), the console and `--json`.

use super::cycle_spectral::{self, CycleValues};
use super::sweep::{Args, Plan};
use crate::comfort::exposure::EIGHT_HOURS_S;
use crate::study::cycle::{Cycle, CyclePeriod};
use crate::study::sweep::RunDrives;
use serde::Serialize;
use std::path::Path;

/// The files `sweep --method spectral` writes in `--out`.
const OUT_FILES: [&str; 2] = ["summary.csv", "design.csv"];

/// The columns after the inputs.
const METRICS: [&str; 12] = [
    "aw_m_s2",
    "aw_p05_m_s2",
    "aw_p95_m_s2",
    "a8_m_s2",
    "aren_m_s2",
    "aren_p05_m_s2",
    "aren_p95_m_s2",
    "vdvr_m_s1_75",
    "p_eu_a8_above_action",
    "p_eu_a8_above_limit",
    "p_nho09_aren_above_action",
    "p_nho09_aren_above_limit",
];

/// The input columns of the time-domain table that mean nothing here.
const NOT_INPUTS: [&str; 3] = ["run", "seed", "step_s"];

/// Keys of a sweep file that configure time-domain runs, with the reason.
fn refuse_time_domain_keys(path: &Path) -> Result<(), String> {
    let t: toml::Table = super::cycle::read_toml(path)?;
    let at = |k: &str, why: &str| {
        Err(format!(
            "{}: {k} has no meaning with --method spectral: {why}; remove it or use --method \
             time-domain",
            path.display()
        ))
    };
    const SEEDS: &str = "seeds mean nothing there, the method averages over all road \
                         realisations and computes the spread over them";
    if t.contains_key("seeds") {
        return at("seeds", SEEDS);
    }
    if t.contains_key("step") {
        return at("step", "there is no time step");
    }
    if t.contains_key("three_axis") {
        return at(
            "three_axis",
            "its table is the z axis (expectations and percentiles); `fullcar exposure --cycle \
             FILE --method spectral` gives one condition's three-axis day",
        );
    }
    for k in ["trade_offs", "end_stop_gap"] {
        if t.contains_key(k) {
            return at(
                k,
                "the seat's travel peaks and end-stop share are time-domain figures; run the \
                 sweep without --method spectral",
            );
        }
    }
    let tables = t
        .get("axes")
        .and_then(toml::Value::as_table)
        .into_iter()
        .chain(
            t.get("run")
                .and_then(toml::Value::as_array)
                .into_iter()
                .flat_map(|r| r.iter().filter_map(toml::Value::as_table)),
        );
    for table in tables {
        for k in ["seed", "road.seed"] {
            if table.contains_key(k) {
                return at(&format!("a {k} axis"), SEEDS);
            }
        }
    }
    Ok(())
}

/// One condition's metrics: the expected values, then the percentiles and probabilities (None
/// when a drive is too short for the spread's large-T formula).
fn metrics(v: &CycleValues, exposure_s: f64) -> [Option<f64>; 12] {
    let z = &v.day.z;
    // The day's energy-equivalent aw, sqrt(Σ aw_i² T_i / Σ T_i): a single drive's own aw.
    let to_aw = (EIGHT_HOURS_S / exposure_s).sqrt();
    let aw = match z.periods.as_slice() {
        [one] => one.aw,
        _ => z.eu_a8.value * to_aw,
    };
    let s = v.spread.as_ref().ok();
    let q = |p: f64, k: f64| s.map(|d| k * d.quantile(p));
    let p = s.map(|d| d.exceedances());
    [
        Some(aw),
        q(0.05, to_aw),
        q(0.95, to_aw),
        Some(z.eu_a8.value),
        Some(z.nho09_aren.value),
        q(0.05, 1.0),
        q(0.95, 1.0),
        Some(z.nho09_vdvr.value),
        p.map(|p| p.eu_a8_action),
        p.map(|p| p.eu_a8_limit),
        p.map(|p| p.nho09_aren_action),
        p.map(|p| p.nho09_aren_limit),
    ]
}

/// The day of condition `ci` as a duty cycle: a plain run is one period of the plan's exposure.
fn day_of(plan: &Plan, run: usize, file: &Path) -> Cycle {
    match plan.drives(run) {
        RunDrives::Cycle(cy) => cy,
        RunDrives::Single(drive) => Cycle {
            name: "run".into(),
            file: file.to_path_buf(),
            periods: vec![CyclePeriod {
                name: "drive".into(),
                duration_s: plan.exposure,
                drive,
            }],
        },
    }
}

/// One condition: its input cells, its metrics and why there is no spread.
type Line = (Vec<String>, [Option<f64>; 12], Option<String>);

/// One seat of design.csv: (seat.k, seat.c), the largest values, the conditions.
type Seat = ((String, String), [Option<f64>; 3], usize);

/// One condition in the `--json` report.
#[derive(Serialize)]
struct Row {
    /// The condition's inputs as the table writes them (column name to text).
    inputs: serde_json::Map<String, serde_json::Value>,
    /// Metrics by column name (null: no spread).
    #[serde(flatten)]
    values: serde_json::Map<String, serde_json::Value>,
    /// Why the percentiles are null.
    #[serde(skip_serializing_if = "Option::is_none")]
    spread_unavailable: Option<String>,
}

/// The `sweep --method spectral --json` document.
#[derive(Serialize)]
struct Report {
    method: &'static str,
    file: String,
    out: String,
    conditions: usize,
    threads: usize,
    rows: Vec<Row>,
    files: Vec<String>,
}

fn cell(x: Option<f64>) -> String {
    x.map_or(String::new(), super::output::csv_number)
}

/// Runs `sweep --method spectral`.
pub fn run(a: &Args) -> Result<(), String> {
    if a.plan || a.combine.is_some() {
        return Err(
            "--plan and --combine hand time-domain runs to an FMU host: they have no \
                    meaning with --method spectral"
                .into(),
        );
    }
    refuse_time_domain_keys(&a.file)?;
    let plan = Plan::load(&a.file)?;
    let out = a.out.as_ref().ok_or("--out is required")?;
    super::sweep::check_base(&a.common)?;
    // Seeds are refused, so each condition is one run.
    let header = plan.header();
    let keep: Vec<usize> = (0..header.len() - 11)
        .filter(|&c| !NOT_INPUTS.contains(&header[c].as_str()))
        .collect();
    let n = plan.runs.len();
    let threads = a
        .threads
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
        .clamp(1, n.max(1));
    let next = std::sync::atomic::AtomicUsize::new(0);
    let results: Vec<std::sync::Mutex<Option<Result<CycleValues, String>>>> =
        (0..n).map(|_| std::sync::Mutex::new(None)).collect();
    std::thread::scope(|s| {
        for _ in 0..threads {
            s.spawn(|| loop {
                let i = next.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
                if i >= n {
                    break;
                }
                let cy = day_of(&plan, i, &a.file);
                let r =
                    cycle_spectral::evaluate(&cy, &a.common).map_err(|e| format!("run {i}: {e}"));
                *results[i].lock().expect("no thread panics holding it") = Some(r);
            });
        }
    });
    let mut table: Vec<Line> = Vec::with_capacity(n);
    for (i, r) in results.into_iter().enumerate() {
        let v = r
            .into_inner()
            .expect("no thread panics holding it")
            .expect("every condition was evaluated")?;
        let exposure_s = day_of(&plan, i, &a.file).exposure_s();
        let inputs = plan.inputs(i);
        table.push((
            keep.iter().map(|&c| inputs[c].clone()).collect(),
            metrics(&v, exposure_s),
            v.spread.err(),
        ));
    }
    // A time-domain sweep's table beside these summaries would contradict them.
    let table_path = out.join("results.csv");
    if table_path.exists() {
        return Err(format!(
            "--out {}: {} holds a time-domain sweep's runs; --method spectral writes its own              summary.csv and design.csv: choose another --out",
            out.display(),
            table_path.display()
        ));
    }
    super::out_dir::claim(out, &OUT_FILES, &[], "sweep", a.force)?;
    let names: Vec<&str> = keep.iter().map(|&c| header[c].as_str()).collect();
    let mut csv = names.join(",");
    for m in METRICS {
        csv.push(',');
        csv.push_str(m);
    }
    csv.push('\n');
    for (inputs, m, _) in &table {
        let cells: Vec<String> = inputs
            .iter()
            .cloned()
            .chain(m.iter().map(|&x| cell(x)))
            .collect();
        csv.push_str(&cells.join(","));
        csv.push('\n');
    }
    let summary = out.join("summary.csv");
    std::fs::write(&summary, csv).map_err(|e| format!("{}: {e}", summary.display()))?;
    let mut files = vec![summary.display().to_string()];
    if let Some(path) = design(&names, &table, out)? {
        files.push(path);
    }
    super::out_dir::record(out, &OUT_FILES)?;
    let report = Report {
        method: "spectral",
        file: a.file.display().to_string(),
        out: out.display().to_string(),
        conditions: n,
        threads,
        rows: table
            .iter()
            .map(|(inputs, m, why)| Row {
                inputs: names
                    .iter()
                    .zip(inputs)
                    .map(|(k, v)| (k.to_string(), v.clone().into()))
                    .collect(),
                values: METRICS
                    .iter()
                    .zip(m)
                    .map(|(k, v)| (k.to_string(), (*v).into()))
                    .collect(),
                spread_unavailable: why.clone(),
            })
            .collect(),
        files,
    };
    a.common.emit(&report, || print(&report, &names, &table))
}

/// design.csv when seat.k and seat.c are inputs: per seat (by seat.k, then seat.c), over everything else (occupants,
/// roads, cycles), the largest expected aren, the largest 95th percentile and the largest
/// probability above the NHO-09 limit. Returns the file written.
fn design(names: &[&str], table: &[Line], out: &Path) -> Result<Option<String>, String> {
    let (Some(k), Some(c)) = (
        names.iter().position(|&n| n == "seat.k"),
        names.iter().position(|&n| n == "seat.c"),
    ) else {
        return Ok(None);
    };
    let col = |m: &str| METRICS.iter().position(|&x| x == m).expect("metric");
    let (aren, p95, above) = (
        col("aren_m_s2"),
        col("aren_p95_m_s2"),
        col("p_nho09_aren_above_limit"),
    );
    let mut seats: Vec<Seat> = Vec::new();
    for (inputs, m, _) in table {
        let key = (inputs[k].clone(), inputs[c].clone());
        let i = match seats.iter().position(|(s, _, _)| *s == key) {
            Some(i) => i,
            None => {
                seats.push((key, [Some(f64::NEG_INFINITY); 3], 0));
                seats.len() - 1
            }
        };
        let s = &mut seats[i];
        for (j, &mc) in [aren, p95, above].iter().enumerate() {
            // A missing value (no spread) leaves the seat's value missing.
            s.1[j] = s.1[j].zip(m[mc]).map(|(a, b)| a.max(b));
        }
        s.2 += 1;
    }
    // By stiffness, then damping, as the time-domain design.csv.
    let key = |t: &str| t.parse::<f64>().unwrap_or(f64::NAN);
    seats.sort_by(|((k1, c1), ..), ((k2, c2), ..)| {
        key(k1)
            .total_cmp(&key(k2))
            .then(key(c1).total_cmp(&key(c2)))
    });
    let mut text = String::from(
        "seat.k,seat.c,conditions,aren_max_m_s2,aren_p95_max_m_s2,p_nho09_aren_above_limit_max\n",
    );
    for ((sk, sc), v, count) in &seats {
        text.push_str(&format!(
            "{sk},{sc},{count},{},{},{}\n",
            cell(v[0]),
            cell(v[1]),
            cell(v[2])
        ));
    }
    let path = out.join("design.csv");
    std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(Some(path.display().to_string()))
}

fn print(r: &Report, names: &[&str], table: &[Line]) {
    println!(
        "sweep {} by the stationary (spectral) method: {}, expected values and percentiles over \
         all road realisations ({}), {}",
        r.file,
        super::output::count(r.conditions, "condition", "conditions"),
        super::exposure_spectral::ASSUMPTIONS,
        super::output::count(r.threads, "thread", "threads")
    );
    let f = |x: Option<f64>| x.map_or("-".to_string(), |x| format!("{x:.3}"));
    // The input columns that some condition fills (a cycle leaves road and speed empty).
    let shown: Vec<usize> = (0..names.len())
        .filter(|&c| table.iter().any(|(i, _, _)| !i[c].is_empty()))
        .collect();
    let pick = |v: &[String]| {
        shown
            .iter()
            .map(|&c| v[c].as_str())
            .collect::<Vec<_>>()
            .join(" ")
    };
    let named: Vec<String> = names.iter().map(|n| n.to_string()).collect();
    println!(
        "  {}  aw (5 % .. 95 %)  aren (5 % .. 95 %)  VDVR  P(aren > action, > limit)",
        pick(&named)
    );
    for (inputs, m, why) in table {
        println!(
            "  {}  {} ({} .. {})  {} ({} .. {})  {:.2}  {}, {}{}",
            pick(inputs),
            f(m[0]),
            f(m[1]),
            f(m[2]),
            f(m[4]),
            f(m[5]),
            f(m[6]),
            m[7].unwrap_or(f64::NAN),
            f(m[10]),
            f(m[11]),
            why.as_ref()
                .map_or(String::new(), |w| format!("  (no spread: {w})"))
        );
    }
    for file in &r.files {
        println!("wrote {file}");
    }
}
