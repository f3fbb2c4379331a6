//! Small SVG line plots for the CLI (plotters' SVG backend): named series, optional log-x axis,
//! panels stacked vertically. Shared by the `frf`, `simulate` and `exposure` commands.

use plotters::coord::Shift;
use plotters::prelude::*;

/// One named curve.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend text.
    pub name: String,
    /// (x, y) points in drawing order; non-finite points are skipped.
    pub points: Vec<(f64, f64)>,
    /// Draw dashed (e.g. single-wheel inputs in Figure 3) rather than solid.
    pub dashed: bool,
}

impl Series {
    /// A solid series.
    pub fn solid(name: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Self {
            name: name.into(),
            points,
            dashed: false,
        }
    }

    /// A dashed series.
    pub fn dashed(name: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Self {
            dashed: true,
            ..Self::solid(name, points)
        }
    }
}

/// One set of axes.
#[derive(Debug, Clone, Default)]
pub struct Panel {
    /// Caption above the axes.
    pub title: String,
    /// x-axis description.
    pub x_label: String,
    /// y-axis description.
    pub y_label: String,
    /// Logarithmic x axis (all x must then be > 0).
    pub log_x: bool,
    /// The curves.
    pub series: Vec<Series>,
}

/// Renders `panels` stacked top to bottom into an SVG document of `size` pixels.
pub fn render_svg(panels: &[Panel], size: (u32, u32)) -> Result<String, String> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let areas = root.split_evenly((panels.len().max(1), 1));
        for (panel, area) in panels.iter().zip(areas.iter()) {
            draw_panel(area, panel)?;
        }
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(svg)
}

/// Renders and writes the SVG to `path`.
pub fn write_svg(path: &std::path::Path, panels: &[Panel], size: (u32, u32)) -> Result<(), String> {
    let svg = render_svg(panels, size)?;
    std::fs::write(path, svg).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

/// Bounds of the finite data, padded a little in y; `None` if there is nothing to draw.
fn bounds(panel: &Panel) -> Option<((f64, f64), (f64, f64))> {
    let pts = panel
        .series
        .iter()
        .flat_map(|s| s.points.iter())
        .filter(|(x, y)| x.is_finite() && y.is_finite() && (!panel.log_x || *x > 0.0));
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for &(x, y) in pts {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(y);
        y1 = y1.max(y);
    }
    if x0 > x1 {
        return None;
    }
    if x0 == x1 {
        x1 = if panel.log_x { x0 * 10.0 } else { x0 + 1.0 };
    }
    let pad = ((y1 - y0) * 0.05).max(1e-9);
    Some(((x0, x1), (y0 - pad, y1 + pad)))
}

const PALETTE: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
];

/// Draws one panel; the x coordinate type differs between linear and log axes, hence the macro.
macro_rules! draw_with_x {
    ($area:expr, $panel:expr, $xrange:expr, $yrange:expr) => {{
        let mut chart = ChartBuilder::on($area)
            .caption(&$panel.title, ("sans-serif", 18))
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d($xrange, $yrange)
            .map_err(|e| e.to_string())?;
        chart
            .configure_mesh()
            .x_desc($panel.x_label.as_str())
            .y_desc($panel.y_label.as_str())
            .draw()
            .map_err(|e| e.to_string())?;
        for (i, s) in $panel.series.iter().enumerate() {
            let color = PALETTE[i % PALETTE.len()];
            let style = ShapeStyle::from(&color).stroke_width(if s.dashed { 1 } else { 2 });
            let pts: Vec<(f64, f64)> = s
                .points
                .iter()
                .copied()
                .filter(|(x, y)| x.is_finite() && y.is_finite() && (!$panel.log_x || *x > 0.0))
                .collect();
            let legend =
                move |(x, y): (i32, i32)| PathElement::new(vec![(x, y), (x + 20, y)], style);
            if s.dashed {
                chart
                    .draw_series(DashedLineSeries::new(pts, 6, 4, style))
                    .map_err(|e| e.to_string())?
                    .label(s.name.as_str())
                    .legend(legend);
            } else {
                chart
                    .draw_series(LineSeries::new(pts, style))
                    .map_err(|e| e.to_string())?
                    .label(s.name.as_str())
                    .legend(legend);
            }
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(|e| e.to_string())?;
    }};
}

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    panel: &Panel,
) -> Result<(), String> {
    let Some(((x0, x1), (y0, y1))) = bounds(panel) else {
        return Ok(());
    };
    if panel.log_x {
        draw_with_x!(area, panel, (x0..x1).log_scale(), y0..y1);
    } else {
        draw_with_x!(area, panel, x0..x1, y0..y1);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn renders_two_panels_with_legends() {
        let curve: Vec<(f64, f64)> = (1..50).map(|i| (i as f64 * 0.1, (i as f64).ln())).collect();
        let panels = [
            Panel {
                title: "top".into(),
                log_x: true,
                series: vec![Series::solid("alpha", curve.clone())],
                ..Panel::default()
            },
            Panel {
                title: "bottom".into(),
                series: vec![
                    Series::dashed("beta", curve),
                    Series::solid("empty", vec![]),
                ],
                ..Panel::default()
            },
        ];
        let svg = render_svg(&panels, (400, 600)).unwrap();
        assert!(svg.starts_with("<svg"));
        for text in ["top", "bottom", "alpha", "beta"] {
            assert!(svg.contains(text), "{text} missing");
        }
    }

    #[test]
    fn an_empty_panel_is_not_an_error() {
        assert!(render_svg(&[Panel::default()], (200, 100)).is_ok());
    }
}
