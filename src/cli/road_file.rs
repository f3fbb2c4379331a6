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
//!   `distance,speed` (m travelled by the front axle since the start, m/s); unit suffixes such
//!   as `time [s]` are allowed.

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

/// One content line: its 1-based number and its fields.
struct Line<'a> {
    number: usize,
    fields: Vec<&'a str>,
}

fn lines(text: &str) -> impl Iterator<Item = Line<'_>> {
    text.lines().enumerate().filter_map(|(i, l)| {
        let t = l.trim();
        (!t.is_empty() && !t.starts_with('#')).then(|| Line {
            number: i + 1,
            fields: t.split(',').map(str::trim).collect(),
        })
    })
}

fn read(path: &Path, flag: &str) -> Result<String, String> {
    std::fs::read_to_string(path).map_err(|e| format!("{flag} {}: {e}", path.display()))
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

/// Numeric fields of the data lines, all with the same count (one of `counts`).
fn numbers(
    path: &Path,
    flag: &str,
    data: &[Line<'_>],
    counts: &[usize],
) -> Result<Vec<Vec<f64>>, String> {
    let at = |l: &Line<'_>, c: usize| format!("{flag} {}:{}:{c}", path.display(), l.number);
    let Some(first) = data.first() else {
        return Err(format!("{flag} {}: no samples", path.display()));
    };
    let n = first.fields.len();
    if !counts.contains(&n) {
        return Err(format!(
            "{}: {n} columns; expected {}",
            at(first, 1),
            counts
                .iter()
                .map(|c| c.to_string())
                .collect::<Vec<_>>()
                .join(" or ")
        ));
    }
    data.iter()
        .map(|l| {
            if l.fields.len() != n {
                return Err(format!(
                    "{}: {} columns, the first sample has {n}",
                    at(l, 1),
                    l.fields.len()
                ));
            }
            l.fields
                .iter()
                .enumerate()
                .map(|(c, f)| match f.parse::<f64>() {
                    Ok(v) if v.is_finite() => Ok(v),
                    _ => Err(format!("{}: '{f}' is not a finite number", at(l, c + 1))),
                })
                .collect()
        })
        .collect()
}

/// Maps a library error (sample index, column) back to the file's line and column.
fn located(path: &Path, flag: &str, data: &[Line<'_>], e: MeasuredError, col: usize) -> String {
    let line = data.get(e.index).or(data.last()).map_or(0, |l| l.number);
    format!(
        "{flag} {}:{line}:{}: {}",
        path.display(),
        col.min(e.column) + 1,
        e.message
    )
}

/// Reads a measured road (see the module docs).
pub fn read_road(path: &Path) -> Result<MeasuredRoad, String> {
    const FLAG: &str = "--road-file";
    let text = read(path, FLAG)?;
    let mut data: Vec<Line<'_>> = lines(&text).collect();
    if data
        .first()
        .is_some_and(|l| name_of(l.fields[0]).starts_with("distance"))
    {
        data.remove(0);
    }
    let rows = numbers(path, FLAG, &data, &[2, 3])?;
    let samples: Vec<(f64, f64, f64)> = rows
        .iter()
        .map(|r| match r[..] {
            [x, z] => (x, z, z),
            [x, l, r] => (x, l, r),
            _ => unreachable!("column counts checked"),
        })
        .collect();
    let single = rows.first().is_some_and(|r| r.len() == 2);
    MeasuredRoad::new(&samples)
        .map_err(|e| located(path, FLAG, &data, e, if single { 1 } else { 2 }))
}

/// Reads a speed profile (see the module docs).
pub fn read_speed(path: &Path) -> Result<SpeedProfile, String> {
    const FLAG: &str = "--speed-file";
    let text = read(path, FLAG)?;
    let mut data: Vec<Line<'_>> = lines(&text).collect();
    let header = |why: &str| {
        format!(
            "{FLAG} {}:{}:1: {why}; the first line must be `time,speed` (s, m/s) or \
             `distance,speed` (m, m/s)",
            path.display(),
            data.first().map_or(1, |l| l.number)
        )
    };
    let first = data.first().ok_or_else(|| header("empty file"))?;
    let axis = match name_of(first.fields[0]).as_str() {
        "time" | "t" => SpeedAxis::Time,
        "distance" | "x" => SpeedAxis::Distance,
        other => return Err(header(&format!("'{other}' is not time or distance"))),
    };
    if first.fields.len() != 2 || !name_of(first.fields[1]).starts_with("speed") {
        return Err(header("the second column must be speed"));
    }
    data.remove(0);
    let rows = numbers(path, FLAG, &data, &[2])?;
    let samples: Vec<(f64, f64)> = rows.iter().map(|r| (r[0], r[1])).collect();
    SpeedProfile::new(axis, &samples).map_err(|e| located(path, FLAG, &data, e, 1))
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
}
