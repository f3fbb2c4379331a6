//! The paper's Figure 2: seat and body displacement and acceleration, the methods overlaid, and each
//! method's difference from the reference.

use super::plot::{write_svg_with_notes, Panel, Series};
use std::path::Path;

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
    /// Row times (s).
    pub times: &'a [f64],
    /// Per run, per row: seat z, body z, seat a, body a.
    pub rows: &'a [Vec<[f64; 4]>],
}

/// Writes the figure: four panels of the signals, then one panel of differences per signal.
pub fn plot(path: &Path, fig: &Figure) -> Result<(), String> {
    let (names, times, rows) = (fig.names, fig.times, fig.rows);
    const TITLES: [(&str, &str); 4] = [
        ("Seat vertical displacement", "m"),
        ("Body vertical displacement", "m"),
        ("Seat vertical acceleration", "m/s2"),
        ("Body vertical acceleration", "m/s2"),
    ];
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
    let mut panels = Vec::new();
    for (s, (title, unit)) in TITLES.iter().enumerate() {
        panels.push(Panel {
            title: format!("{title} ({})", fig.road),
            x_label: "time (s)".into(),
            y_label: unit.to_string(),
            log_x: false,
            series: (0..names.len())
                .map(|i| Series::solid(names[i], curve(i, s, None)))
                .collect(),
        });
    }
    if let Some(r) = reference {
        for (s, (title, unit)) in TITLES.iter().enumerate() {
            let series: Vec<Series> = (0..names.len())
                .filter(|&i| i != r)
                .map(|i| {
                    Series::solid(format!("{} - {}", names[i], names[r]), curve(i, s, Some(r)))
                })
                .collect();
            if !series.is_empty() {
                panels.push(Panel {
                    title: format!("{title}: difference from {}", names[r]),
                    x_label: "time (s)".into(),
                    y_label: unit.to_string(),
                    log_x: false,
                    series,
                });
            }
        }
    }
    // Say in the figure which methods are missing and why (e.g. central differences above their
    // stability limit at the paper's step), so the figure cannot be read as "all three agree".
    let notes: Vec<String> = fig
        .refused
        .iter()
        .map(|(solver, why)| format!("{solver} refused, not drawn: {}", short(why)))
        .collect();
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
