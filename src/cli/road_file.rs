//! `--road-file` and `--speed-file`: a measured road and a speed profile read from CSV files for
//! `simulate` and `exposure`. Only parsing lives here; placement, interpolation and driving are
//! the library's ([`MeasuredRoad`], [`SpeedProfile`]).
//!
//! Both files: comma-separated, one sample per line, `#` starts a comment line, blank lines are
//! skipped. Errors name the file, the line and the column (1-based).
//!
//! * Road: `distance,left,right` (m, m, m) or `distance,height` (m, m: both tracks), distances
//!   strictly increasing; an optional first line of column names starting with `distance`.
//! * Speed: a header is required and says what the first column is: `time,speed` (s, m/s) or
//!   `distance,speed` (m travelled by the front axle since the start, m/s).
//! * A header's unit suffixes (`time [s]`, `speed [km/h]`, `left [mm]`) are converted to SI; an
//!   unknown unit is refused naming the accepted ones ([`super::limits::Kind`]). Files are bounded
//!   by [`super::limits`]; a road implausible in metres gets a warning naming the likely unit.

use super::limits::Kind;
use crate::road::{MeasuredError, MeasuredRoad};
use crate::sim::{SpeedAxis, SpeedProfile};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The measured-road and speed-profile options.
#[derive(Debug, Clone, Default, clap::Args)]
pub struct DriveFiles {
    /// Measured road, CSV: distance (m), left and right track heights (m), or one height for
    /// both tracks; replaces --road and --seed. The rear axle starts on the first sample.
    #[arg(long, value_name = "FILE", conflicts_with_all = ["road", "seed"])]
    pub road_file: Option<PathBuf>,
    /// Speed profile, CSV with a header `time,speed` (s, m/s) or `distance,speed` (m, m/s),
    /// linear between samples; replaces --speed.
    #[arg(long, value_name = "FILE", conflicts_with = "speed")]
    pub speed_file: Option<PathBuf>,
}

/// The drive a `simulate` or `exposure` report opens with; flattened into the report, so its
/// members stand in the report's JSON object itself.
#[derive(Debug, serde::Serialize)]
pub struct DriveReport {
    /// The ISO 8608 class whose band holds the road's Gd(n0); none with a road file or outside
    /// A-H.
    pub road: Option<char>,
    /// The built-in road's Gd(n0) (m³); none with a road file.
    #[serde(rename = "gd_n0_m3")]
    pub gd_n0: Option<f64>,
    /// The measured road driven instead of the class, if any.
    pub road_file: Option<String>,
    /// Speed (m/s); with a speed file, the mean speed over the run.
    #[serde(rename = "speed_m_s")]
    pub speed: f64,
    /// The speed profile driven, if any.
    pub speed_file: Option<String>,
    /// Simulated time (of each run) (s).
    #[serde(rename = "duration_s")]
    pub duration: f64,
}

impl DriveReport {
    /// The road for the text report: the measured road's file, or the built-in road by its class
    /// or Gd(n0) with its `seed`.
    pub fn road_text(&self, seed: Option<u64>) -> String {
        match (&self.road_file, self.gd_n0) {
            (Some(f), _) => format!("measured road {f}"),
            (None, Some(gd)) => format!(
                "{} road (seed {})",
                super::common::road_words(gd),
                seed.map_or("-".into(), |s| s.to_string())
            ),
            (None, None) => "road".into(),
        }
    }

    /// The speed for the text report: the profile with its mean speed, or the `--speed`.
    pub fn speed_text(&self) -> String {
        match &self.speed_file {
            Some(f) => format!("speed profile {f} (mean {:.3} m/s)", self.speed),
            None => format!("{} m/s", self.speed),
        }
    }
}

/// What the files give, checked against the run.
pub struct Drive {
    /// The measured road, if any.
    pub road: Option<Arc<MeasuredRoad>>,
    /// The speed profile, if any.
    pub speed: Option<SpeedProfile>,
    /// Front-axle distance the run drives (m).
    pub distance: f64,
}

impl DriveFiles {
    /// The report's drive on the built-in road of `gd_n0` (m³) or this road file, at `speed` (the
    /// `--speed`, or the mean speed of the profile) for `duration` (s).
    pub fn report(&self, gd_n0: f64, speed: f64, duration: f64) -> DriveReport {
        let name = |p: &Option<PathBuf>| p.as_ref().map(|p| p.display().to_string());
        let gd_n0 = self.road_file.is_none().then_some(gd_n0);
        DriveReport {
            road: gd_n0.and_then(super::common::class_of).map(|c| c.letter()),
            gd_n0,
            road_file: name(&self.road_file),
            speed,
            speed_file: name(&self.speed_file),
            duration,
        }
    }

    /// Refuses a `--set road.*` beside `--road-file`: a measured road has no ISO 8608 spectrum,
    /// so the setting would be silently ignored (the same refusal as clap's for `--road`).
    pub fn refuse_road_sets(&self, set: &[String]) -> Result<(), String> {
        if self.road_file.is_none() {
            return Ok(());
        }
        match set.iter().find(|s| s.trim_start().starts_with("road.")) {
            Some(s) => Err(format!(
                "the argument '--road-file <FILE>' cannot be used with '--set {s}': a measured \
                 road has no ISO 8608 spectrum; remove one of them"
            )),
            None => Ok(()),
        }
    }

    /// Reads the files and checks that the road covers the run of `duration` (s) at `speed`
    /// (m/s, without a speed file) with internal step `step` (s) for a car of `wheelbase` (m).
    pub fn load(
        &self,
        speed: f64,
        duration: f64,
        step: f64,
        wheelbase: f64,
    ) -> Result<Drive, String> {
        let road = self.road_file.as_deref().map(read_road).transpose()?;
        let profile = self.speed_file.as_deref().map(read_speed).transpose()?;
        let distance = match &profile {
            Some(p) => p.distance_after(duration, step),
            None => speed * (duration / step).round() * step,
        };
        if let (Some(r), Some(path)) = (&road, &self.road_file) {
            r.check_covers(distance, wheelbase).map_err(|e| {
                let how = match &self.speed_file {
                    Some(s) => format!("the speed profile {}", s.display()),
                    None => format!("{speed} m/s"),
                };
                format!(
                    "--road-file {}: too short for {duration} s at {how}: {e}",
                    path.display()
                )
            })?;
        }
        Ok(Drive {
            road: road.map(Arc::new),
            speed: profile,
            distance,
        })
    }
}

/// The data of a CSV file: per sample its 1-based line number and its numbers (in the SI unit of
/// its column), all samples with the same number of columns.
struct Table {
    lines: Vec<usize>,
    rows: Vec<[f64; 3]>,
    width: usize,
}

/// The content lines (not blank, not a `#` comment): 1-based number and trimmed text.
fn content(text: &str) -> impl Iterator<Item = (usize, &str)> {
    text.lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim()))
        .filter(|(_, t)| !t.is_empty() && !t.starts_with('#'))
}

/// Reads `path` within the bounds of [`super::limits`]: a regular file of at most
/// [`MAX_CSV_BYTES`](super::limits::MAX_CSV_BYTES) and
/// [`MAX_CSV_LINES`](super::limits::MAX_CSV_LINES) lines.
fn read(path: &Path, flag: &str) -> Result<String, String> {
    use super::limits::{MAX_CSV_BYTES, MAX_CSV_LINES};
    let text = super::limits::read_text(path, flag, MAX_CSV_BYTES)?;
    let lines = text.lines().count();
    if lines > MAX_CSV_LINES {
        return Err(format!(
            "{flag} {}: {lines} lines, more than the {MAX_CSV_LINES} a file here may have",
            path.display()
        ));
    }
    Ok(text)
}

/// The column name without a unit suffix, lower case.
fn name_of(field: &str) -> String {
    field
        .split(['[', '('])
        .next()
        .unwrap_or("")
        .trim()
        .to_ascii_lowercase()
}

/// The unit in a column name's suffix, `time [s]` or `speed (km/h)`, if any.
fn unit_of(field: &str) -> Option<&str> {
    let open = field.find(['[', '('])?;
    let rest = &field[open + 1..];
    Some(rest[..rest.find([']', ')']).unwrap_or(rest.len())].trim())
}

/// The factors to SI of a header's columns, of `kinds`; a unit not of its kind is refused naming
/// the accepted ones. Without a unit a column is in the SI unit.
fn factors(
    path: &Path,
    flag: &str,
    line: usize,
    header: &str,
    kinds: &[Kind],
) -> Result<[f64; 3], String> {
    let mut f = [1.0; 3];
    for (c, field) in header.split(',').map(str::trim).enumerate().take(3) {
        let kind = kinds[c.min(kinds.len() - 1)];
        if let Some(u) = unit_of(field) {
            f[c] = kind.factor(u).map_err(|e| {
                format!(
                    "{flag} {}:{line}:{}: column '{field}': {e}",
                    path.display(),
                    c + 1
                )
            })?;
        }
    }
    Ok(f)
}

/// Numeric fields of the data lines (after `skip` header lines), all with the same count (one
/// of `counts`), each multiplied by its column's `scale`.
fn numbers(
    path: &Path,
    flag: &str,
    text: &str,
    skip: usize,
    counts: &[usize],
    scale: [f64; 3],
) -> Result<Table, String> {
    let at = |line: usize, c: usize| format!("{flag} {}:{line}:{c}", path.display());
    let mut t = Table {
        lines: Vec::new(),
        rows: Vec::new(),
        width: 0,
    };
    for (number, line) in content(text).skip(skip) {
        let n = line.split(',').count();
        if t.width == 0 {
            if !counts.contains(&n) {
                return Err(format!(
                    "{}: {n} columns; expected {}",
                    at(number, 1),
                    counts
                        .iter()
                        .map(|c| c.to_string())
                        .collect::<Vec<_>>()
                        .join(" or ")
                ));
            }
            t.width = n;
        } else if n != t.width {
            return Err(format!(
                "{}: {n} columns, the first sample has {}",
                at(number, 1),
                t.width
            ));
        }
        let mut row = [0.0; 3];
        for (c, f) in line.split(',').map(str::trim).enumerate() {
            row[c] = match f.parse::<f64>() {
                Ok(v) if v.is_finite() && (v * scale[c]).is_finite() => v * scale[c],
                _ => {
                    return Err(format!(
                        "{}: '{f}' is not a finite number",
                        at(number, c + 1)
                    ))
                }
            };
        }
        t.lines.push(number);
        t.rows.push(row);
    }
    if t.rows.is_empty() {
        return Err(format!("{flag} {}: no samples", path.display()));
    }
    Ok(t)
}

/// Maps a library error (sample index, column) back to the file's line and column.
fn located(path: &Path, flag: &str, t: &Table, e: MeasuredError, col: usize) -> String {
    let line = t
        .lines
        .get(e.index)
        .or(t.lines.last())
        .copied()
        .unwrap_or(0);
    format!(
        "{flag} {}:{line}:{}: {}",
        path.display(),
        col.min(e.column) + 1,
        e.message
    )
}

/// R.m.s. height (m) above which a road is not plausibly in metres: twice the r.m.s. of ISO 8608's
/// roughest class (H, upper bound Gd(n0) = 0.524 m³) over the classification band
/// n = 0.011 .. 2.83 cycles/m, sigma² = Gd(n0) n0² (1/n_min - 1/n_max) with n0 = 0.1 cycles/m
/// (ISO 8608:2016 eq. for w = 2): about 1.4 m. A profile in millimetres is 1000 times too high.
fn implausible_rms_m() -> f64 {
    use crate::road::{Bound, RoadClass};
    use crate::road::{DEFAULT_N_MAX, DEFAULT_N_MIN};
    let gd = RoadClass::H.gd_n0(Bound::Upper);
    2.0 * (gd * 0.01 * (1.0 / DEFAULT_N_MIN - 1.0 / DEFAULT_N_MAX)).sqrt()
}

/// Warns once per file (a sweep loads a cycle's road for every run).
fn warn_once(path: &Path, message: String) {
    static WARNED: std::sync::Mutex<Vec<PathBuf>> = std::sync::Mutex::new(Vec::new());
    let mut w = WARNED.lock().unwrap_or_else(|e| e.into_inner());
    if !w.iter().any(|p| p == path) {
        w.push(path.to_path_buf());
        eprintln!("warning: {message}");
    }
}

/// Refuses heights beyond [`MAX_ROAD_HEIGHT_M`](super::limits::MAX_ROAD_HEIGHT_M) and samples
/// closer than [`MIN_ROAD_SPACING_M`](super::limits::MIN_ROAD_SPACING_M); warns when the heights'
/// r.m.s. is far above the roughest ISO 8608 class (the likely unit named).
fn check_road(path: &Path, t: &Table, unit_given: bool) -> Result<(), String> {
    use super::limits::{MAX_ROAD_HEIGHT_M, MIN_ROAD_SPACING_M};
    const FLAG: &str = "--road-file";
    let hint = "if the heights are in millimetres, say so in a first line such as \
                `distance [m],left [mm],right [mm]` (m, mm, cm and km are read)";
    for (k, r) in t.rows.iter().enumerate() {
        for (c, &z) in r.iter().enumerate().take(t.width).skip(1) {
            if z.abs() > MAX_ROAD_HEIGHT_M {
                return Err(format!(
                    "{FLAG} {}:{}:{}: height {} m is beyond the +-{MAX_ROAD_HEIGHT_M} m a road \
                     may have; {hint}",
                    path.display(),
                    t.lines[k],
                    c + 1,
                    crate::num::Num(z)
                ));
            }
        }
        if k > 0 {
            let gap = r[0] - t.rows[k - 1][0];
            if gap > 0.0 && gap < MIN_ROAD_SPACING_M {
                return Err(format!(
                    "{FLAG} {}:{}:1: distance {} m is only {} m after the previous sample, \
                     closer than the {MIN_ROAD_SPACING_M} m a road may be sampled at",
                    path.display(),
                    t.lines[k],
                    r[0],
                    crate::num::Num(gap)
                ));
            }
        }
    }
    let n = t.rows.len() as f64;
    let rms = (1..t.width)
        .map(|c| {
            let mean = t.rows.iter().map(|r| r[c]).sum::<f64>() / n;
            (t.rows.iter().map(|r| (r[c] - mean).powi(2)).sum::<f64>() / n).sqrt()
        })
        .fold(0.0, f64::max);
    let limit = implausible_rms_m();
    if rms > limit {
        let likely = if unit_given {
            "check the unit in the header".to_string()
        } else {
            format!(
                "the file is likely in millimetres (r.m.s. {:.1} mm); {hint}",
                rms
            )
        };
        warn_once(
            path,
            format!(
                "{FLAG} {}: the heights have an r.m.s. of {:.3} m, more than twice that of ISO \
                 8608's roughest class (H: {:.2} m), so the results are not those of a road: {likely}",
                path.display(),
                rms,
                limit / 2.0
            ),
        );
    }
    Ok(())
}

/// Reads a measured road (see the module docs).
pub fn read_road(path: &Path) -> Result<MeasuredRoad, String> {
    const FLAG: &str = "--road-file";
    let text = read(path, FLAG)?;
    let header = content(&text)
        .next()
        .filter(|(_, l)| name_of(l.split(',').next().unwrap_or("")).starts_with("distance"));
    let scale = match header {
        Some((line, h)) => factors(path, FLAG, line, h, &[Kind::Length])?,
        None => [1.0; 3],
    };
    let unit_given =
        header.is_some_and(|(_, h)| h.split(',').skip(1).any(|f| unit_of(f).is_some()));
    let t = numbers(
        path,
        FLAG,
        &text,
        usize::from(header.is_some()),
        &[2, 3],
        scale,
    )?;
    check_road(path, &t, unit_given)?;
    let single = t.width == 2;
    let samples: Vec<(f64, f64, f64)> = t
        .rows
        .iter()
        .map(|r| {
            if single {
                (r[0], r[1], r[1])
            } else {
                (r[0], r[1], r[2])
            }
        })
        .collect();
    MeasuredRoad::new(&samples).map_err(|e| located(path, FLAG, &t, e, if single { 1 } else { 2 }))
}

/// Reads a speed profile (see the module docs).
pub fn read_speed(path: &Path) -> Result<SpeedProfile, String> {
    const FLAG: &str = "--speed-file";
    let text = read(path, FLAG)?;
    let first = content(&text).next();
    let header = |why: &str| {
        format!(
            "{FLAG} {}:{}:1: {why}; the first line must be `time,speed` (s, m/s) or \
             `distance,speed` (m, m/s)",
            path.display(),
            first.map_or(1, |(n, _)| n)
        )
    };
    let (line, h) = first.ok_or_else(|| header("empty file"))?;
    let fields: Vec<&str> = h.split(',').map(str::trim).collect();
    let (axis, kind) = match name_of(fields[0]).as_str() {
        "time" | "t" => (SpeedAxis::Time, Kind::Time),
        "distance" | "x" => (SpeedAxis::Distance, Kind::Length),
        other => return Err(header(&format!("'{other}' is not time or distance"))),
    };
    if fields.len() != 2 || !name_of(fields[1]).starts_with("speed") {
        return Err(header("the second column must be speed"));
    }
    let scale = factors(path, FLAG, line, h, &[kind, Kind::Speed])?;
    let t = numbers(path, FLAG, &text, 1, &[2], scale)?;
    let samples: Vec<(f64, f64)> = t.rows.iter().map(|r| (r[0], r[1])).collect();
    SpeedProfile::new(axis, &samples).map_err(|e| located(path, FLAG, &t, e, 1))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn file(name: &str, text: &str) -> PathBuf {
        let p = std::env::temp_dir().join(format!("fullcar-rf-{}-{name}", std::process::id()));
        std::fs::write(&p, text).unwrap();
        p
    }

    #[test]
    fn roads_with_one_or_two_tracks_and_an_optional_header() {
        let p = file(
            "two.csv",
            "# survey\ndistance [m],left [m],right [m]\n0,0,0\n1,0.01,-0.01\n\n2,0,0\n",
        );
        let r = read_road(&p).unwrap();
        assert_eq!((r.len(), r.span()), (3, (0.0, 2.0)));
        let (z, _) = r.wheels(0.5 - 0.0, 0.5, 1.0); // front at 1.0 m: right -0.01, left 0.01
        assert_eq!([z[0], z[1]], [-0.01, 0.01]);
        let p1 = file("one.csv", "0,0\n1,0.02\n");
        let (z, _) = read_road(&p1).unwrap().wheels(0.0, 1.0, 1.0);
        assert_eq!([z[0], z[1]], [0.02, 0.02]);
        std::fs::remove_file(p).ok();
        std::fs::remove_file(p1).ok();
    }

    #[test]
    fn malformed_roads_name_file_line_and_column() {
        let cases = [
            (
                "a.csv",
                "0,0,0\n1,x,0\n",
                ":2:2: 'x' is not a finite number",
            ),
            (
                "b.csv",
                "0,0,0\n1,0,0\n1,0,0\n",
                ":3:1: distance 1 m does not increase",
            ),
            (
                "c.csv",
                "0,0,0\n1,0\n",
                ":2:1: 2 columns, the first sample has 3",
            ),
            ("d.csv", "0,0,0,0\n", ":1:1: 4 columns; expected 2 or 3"),
            (
                "e.csv",
                "# only\n0,0\n",
                ":2:1: a road needs at least two samples",
            ),
            (
                "f.csv",
                "0,0,0\n1,0,inf\n",
                ":2:3: 'inf' is not a finite number",
            ),
        ];
        for (name, text, want) in cases {
            let p = file(name, text);
            let e = read_road(&p).unwrap_err();
            assert!(e.starts_with("--road-file ") && e.contains(name), "{e}");
            assert!(e.contains(want), "{name}: {e}");
            std::fs::remove_file(p).ok();
        }
        let e = read_road(Path::new("/nonexistent/road.csv")).unwrap_err();
        assert!(e.contains("/nonexistent/road.csv"), "{e}");
    }

    #[test]
    fn speed_files_need_a_header_naming_the_axis() {
        let p = file("t.csv", "time [s],speed [m/s]\n0,0\n10,20\n");
        let s = read_speed(&p).unwrap();
        assert_eq!((s.axis(), s.speed(5.0, 0.0)), (SpeedAxis::Time, 10.0));
        let q = file("x.csv", "distance,speed\n0,5\n100,15\n");
        assert_eq!(read_speed(&q).unwrap().speed(0.0, 50.0), 10.0);
        let bad = file("n.csv", "0,0\n10,20\n");
        let e = read_speed(&bad).unwrap_err();
        assert!(e.contains(":1:1: '0' is not time or distance"), "{e}");
        let neg = file("neg.csv", "time,speed\n0,1\n# pause\n1,-2\n");
        let e = read_speed(&neg).unwrap_err();
        assert!(e.contains(":4:2: speed -2 is invalid"), "{e}");
        for p in [p, q, bad, neg] {
            std::fs::remove_file(p).ok();
        }
    }

    #[test]
    fn a_road_too_short_for_the_run_gives_both_lengths() {
        let p = file("short.csv", "0,0\n50,0\n");
        let files = DriveFiles {
            road_file: Some(p.clone()),
            speed_file: None,
        };
        assert!(files.load(10.0, 4.0, 1e-3, 2.5).is_ok());
        let e = files.load(10.0, 5.0, 1e-3, 2.5).err().unwrap();
        assert!(
            e.contains("covers 50.000 m") && e.contains("needs 52.500 m"),
            "{e}"
        );
        assert!(
            e.contains("short.csv") && e.contains("5 s at 10 m/s"),
            "{e}"
        );
        std::fs::remove_file(p).ok();
    }

    /// A property loop with a seeded generator (no extra crate): random text, headers and units
    /// never panic the road and speed readers, and what they accept is a finite, ordered profile
    /// whose heights and speeds are finite at every point of it.
    #[test]
    fn the_file_readers_accept_only_finite_ordered_profiles_of_any_text() {
        use rand_chacha::rand_core::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(8608);
        let mut below = |n: usize| (rng.next_u64() % n as u64) as usize;
        let heads = [
            "",
            "distance,left,right\n",
            "distance [m],height [mm]\n",
            "distance [km],z [m],z [m]\n",
            "time [s],speed [km/h]\n",
            "distance [m],speed [m/s]\n",
            "time [min],speed [furlong]\n",
        ];
        let cells = [
            "0", "1", "-2.5", "1e-3", "1e308", "-1e308", "NaN", "inf", "", " 3 ", "x",
        ];
        let p = file("prop.csv", "");
        let (mut roads, mut speeds) = (0, 0);
        for _ in 0..3000 {
            let mut text = heads[below(heads.len())].to_string();
            // Half the files are noise; the other half ordered rows of one width whose values
            // are mostly plain numbers, so that the accepting paths are reached too.
            let ordered = below(2) == 0;
            let width = 2 + below(2);
            for i in 0..below(8) {
                let row: Vec<String> = (0..if ordered { width } else { 1 + below(4) })
                    .map(|c| match (ordered, c) {
                        (true, 0) => format!("{}", i * (1 + below(3))),
                        (true, _) if below(8) > 0 => format!("0.0{}", below(10)),
                        _ => cells[below(cells.len())].to_string(),
                    })
                    .collect();
                text.push_str(&row.join(","));
                text.push('\n');
            }
            std::fs::write(&p, &text).unwrap();
            if let Ok(r) = read_road(&p) {
                roads += 1;
                let (a, b) = r.span();
                assert!(
                    a.is_finite() && b.is_finite() && a < b && r.len() >= 2,
                    "{text:?}"
                );
                for k in 0..=10 {
                    // Offset of both axles (wheelbase 0) from the road's start.
                    let x = (b - a) * f64::from(k) / 10.0;
                    let (z, v) = r.wheels(x, 0.0, 1.0);
                    assert!(z.iter().chain(&v).all(|q| q.is_finite()), "{text:?} at {x}");
                }
            }
            if let Ok(s) = read_speed(&p) {
                speeds += 1;
                for k in 0..=10 {
                    let q = f64::from(k);
                    assert!(s.speed(q, q).is_finite(), "{text:?} at {q}");
                }
            }
        }
        std::fs::remove_file(p).ok();
        // The loop reaches the accepting paths too, not only refusals.
        assert!(
            roads > 0 && speeds > 0,
            "{roads} roads, {speeds} speed profiles accepted"
        );
    }
}
