//! The paper's Figure 2: seat and body displacement and acceleration, the methods overlaid, and each
//! method's difference from the reference.

use super::plot::{write_svg_with_notes, Panel, Series};
use super::simulate::Report;
use std::path::Path;

/// Writes the figure: four panels of the signals, then one panel of differences per signal.
pub fn plot(
    path: &Path,
    report: &Report,
    names: &[&str],
    times: &[f64],
    rows: &[Vec<[f64; 4]>],
) -> Result<(), String> {
    const TITLES: [(&str, &str); 4] = [
        ("Seat vertical displacement", "m"),
        ("Body vertical displacement", "m"),
        ("Seat vertical acceleration", "m/s2"),
        ("Body vertical acceleration", "m/s2"),
    ];
    let reference = report
        .reference
        .as_deref()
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
            title: match &report.road_file {
                Some(_) => format!("{title} (measured road, {:.3} m/s)", report.speed),
                None => format!("{title} (class {} road, {} m/s)", report.road, report.speed),
            },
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
    let notes: Vec<String> = report
        .methods
        .iter()
        .filter_map(|m| {
            m.refused
                .as_ref()
                .map(|why| format!("{} refused, not drawn: {}", m.solver, short(why)))
        })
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
