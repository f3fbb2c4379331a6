//! The paper's Figure 2 (by default seat and body displacement and acceleration; any `--outputs`
//! columns): the methods overlaid, and each method's difference from the reference.

use super::plot::{write_svg_with_notes, Panel, Series};
use std::path::Path;

/// At most this many columns are drawn (two panels each with a reference); the CSV has all.
pub const MAX_COLUMNS: usize = 8;

/// What the figure shows: the runs' rows on a common time axis and what to say about them.
pub struct Figure<'a> {
    /// The road and speed, for the panel titles (e.g. "class E road, 20 m/s").
    pub road: &'a str,
    /// The reference run's name, if the runs are compared.
    pub reference: Option<&'a str>,
    /// Solvers that did not run and why (named in the figure, so that it cannot be read as
    /// "all three agree").
    pub refused: &'a [(&'a str, &'a str)],
    /// Names of the runs, in the order of `rows`.
    pub names: &'a [&'a str],
    /// The drawn columns: (FMU output name, unit, description), in the order of a row's values.
    pub columns: &'a [(&'a str, &'a str, &'a str)],
    /// How many columns simulate.csv has (a note says when the figure shows fewer).
    pub csv_columns: usize,
    /// Row times (s).
    pub times: &'a [f64],
    /// Per run, per row: the values of `columns`.
    pub rows: &'a [Vec<Vec<f64>>],
    /// The driven speed (m/s) at each row time, when it follows a speed profile.
    pub speed: Option<&'a [f64]>,
}

/// Writes the figure: one panel per column with the methods overlaid, then one panel of
/// differences from the reference per column, and the speed trace of a speed profile.
pub fn plot(path: &Path, fig: &Figure) -> Result<(), String> {
    let (names, times, rows) = (fig.names, fig.times, fig.rows);
    let reference = fig
        .reference
        .and_then(|r| names.iter().position(|n| *n == r));
    let curve = |i: usize, s: usize, minus: Option<usize>| -> Vec<(f64, f64)> {
        times
            .iter()
            .enumerate()
            .map(|(k, &t)| (t, rows[i][k][s] - minus.map_or(0.0, |r| rows[r][k][s])))
            .collect()
    };
    let unit = |u: &str| {
        if u.is_empty() {
            "-".to_string()
        } else {
            u.to_string()
        }
    };
    // The methods agree to the line width: the figure says where their differences are drawn.
    let overlap = reference.is_some() && names.len() > 1;
    // A description's first clause ("Seat vertical acceleration (unweighted)" -> "Seat vertical
    // acceleration"), so that the title fits the width.
    let short_description = |d: &str| d.split(" (").next().unwrap_or(d).to_string();
    let mut panels = Vec::new();
    if let Some(v) = fig.speed {
        panels.push(Panel {
            title: format!("Speed (speed profile; {})", fig.road),
            x_label: "time (s)".into(),
            y_label: "m/s".into(),
            log_x: false,
            series: vec![Series::solid(
                "speed",
                times.iter().copied().zip(v.iter().copied()).collect(),
            )],
        });
    }
    for (s, (name, u, description)) in fig.columns.iter().enumerate() {
        panels.push(Panel {
            title: format!("{name}: {}, {}", short_description(description), fig.road),
            x_label: "time (s)".into(),
            y_label: unit(u),
            log_x: false,
            series: (0..names.len())
                .map(|i| Series::solid(names[i], curve(i, s, None)))
                .collect(),
        });
    }
    if let Some(r) = reference {
        for (s, (name, u, _)) in fig.columns.iter().enumerate() {
            let series: Vec<Series> = (0..names.len())
                .filter(|&i| i != r)
                .map(|i| {
                    Series::solid(format!("{} - {}", names[i], names[r]), curve(i, s, Some(r)))
                })
                .collect();
            if !series.is_empty() {
                panels.push(Panel {
                    title: format!("{name}: difference from {}", names[r]),
                    x_label: "time (s)".into(),
                    y_label: unit(u),
                    log_x: false,
                    series,
                });
            }
        }
    }
    // Say in the figure which methods are missing and why (e.g. central differences above their
    // stability limit at the paper's step), so the figure cannot be read as "all three agree".
    let mut notes: Vec<String> = fig
        .refused
        .iter()
        .map(|(solver, why)| format!("{solver} refused, not drawn: {}", short(why)))
        .collect();
    if overlap {
        notes.push(format!(
            "the methods' lines overlap to the line width: their differences from {} are the \
             lower panels",
            fig.reference.unwrap_or("the reference")
        ));
    }
    if fig.csv_columns > fig.columns.len() {
        notes.push(format!(
            "the figure shows the first {} of the {} selected outputs; simulate.csv has all",
            fig.columns.len(),
            fig.csv_columns
        ));
    }
    write_svg_with_notes(
        path,
        &panels,
        (1000, 260 * panels.len() as u32 + 20 * notes.len() as u32),
        &notes,
    )
}

/// The first clause of a refusal (the figure's width holds about 130 characters).
fn short(why: &str) -> String {
    let first = why.split(';').next().unwrap_or(why);
    let first = match first.find(" (") {
        Some(i) => &first[..i],
        None => first,
    };
    if first.chars().count() > 120 {
        first.chars().take(117).collect::<String>() + "..."
    } else {
        first.to_string()
    }
}
