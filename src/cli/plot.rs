//! Small SVG line plots for the CLI (plotters' SVG backend): named series, optional log-x axis,
//! panels stacked vertically. Shared by the `frf`, `simulate` and `exposure` commands.

use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// DejaVu Sans (Debian fonts-dejavu-core; Bitstream Vera licence, free to embed), embedded at
/// build time (build.rs), so figures need no font installed where they are drawn.
static FONT: &[u8] = include_bytes!(env!("FULLCAR_FONT_FILE"));

/// Registers [`FONT`] as plotters' "sans-serif" (text layout and the PNG's glyphs), once.
fn register_font() -> Result<(), String> {
    static DONE: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    let ok = *DONE.get_or_init(|| {
        plotters::style::register_font("sans-serif", FontStyle::Normal, FONT).is_ok()
    });
    ok.then_some(())
        .ok_or_else(|| "the embedded figure font cannot be read".to_string())
}

/// One named curve.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend text.
    pub name: String,
    /// (x, y) points in drawing order; non-finite points are skipped.
    pub points: Vec<(f64, f64)>,
    /// Draw dashed (e.g. single-wheel inputs in Figure 3) rather than solid.
    pub dashed: bool,
    /// How the points are drawn.
    pub kind: Kind,
    /// The colour; the palette's colour for the series' position when none.
    pub color: Option<RGBColor>,
}

/// How a series' points are drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// A line through the points.
    Line,
    /// A ring at each point (e.g. runs with tire lift-off).
    Markers,
    /// A filled area: the points are its outline (lower edge forward, upper edge back).
    Band,
}

/// The colour of NHO-09 / EU limit lines.
pub const LIMIT_COLOR: RGBColor = RGBColor(200, 0, 0);
/// The colour of the action-value lines.
pub const ACTION_COLOR: RGBColor = RGBColor(230, 140, 0);

/// The `k`-th colour of the palette the series use by default.
pub fn palette(k: usize) -> RGBColor {
    PALETTE[k % PALETTE.len()]
}

impl Series {
    /// A solid series.
    pub fn solid(name: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Self {
            name: name.into(),
            points,
            dashed: false,
            kind: Kind::Line,
            color: None,
        }
    }

    /// Rings at `points`.
    pub fn markers(name: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Self {
            kind: Kind::Markers,
            ..Self::solid(name, points)
        }
    }

    /// The area between `lower` and `upper` (the same x, in order), e.g. mean ± 1 sd.
    pub fn band(name: impl Into<String>, lower: &[(f64, f64)], upper: &[(f64, f64)]) -> Self {
        let mut outline = lower.to_vec();
        outline.extend(upper.iter().rev());
        Self {
            kind: Kind::Band,
            ..Self::solid(name, outline)
        }
    }

    /// This series in `color`.
    pub fn with_color(mut self, color: RGBColor) -> Self {
        self.color = Some(color);
        self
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
    render_svg_with_notes(panels, size, &[])
}

/// [`render_svg`] with lines of text at the top of the figure (e.g. which methods were refused).
pub fn render_svg_with_notes(
    panels: &[Panel],
    size: (u32, u32),
    notes: &[String],
) -> Result<String, String> {
    register_font()?;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        draw_figure(&root, panels, notes)?;
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(svg)
}

/// Height of one line of figure notes (px).
const NOTE_LINE: u32 = 20;

fn draw_figure<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    panels: &[Panel],
    notes: &[String],
) -> Result<(), String> {
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let top = if notes.is_empty() {
        0
    } else {
        NOTE_LINE * notes.len() as u32 + 10
    };
    let (note_area, body) = root.split_vertically(top);
    for (i, n) in notes.iter().enumerate() {
        note_area
            .draw(&Text::new(
                n.clone(),
                (10, 6 + (i as u32 * NOTE_LINE) as i32),
                ("sans-serif", 15).into_font().color(&RGBColor(160, 0, 0)),
            ))
            .map_err(|e| e.to_string())?;
    }
    // One legend column width for the whole figure, so stacked panels share their x axis.
    let lw = panels.iter().map(legend_width).max().unwrap_or(0);
    let areas = body.split_evenly((panels.len().max(1), 1));
    for (panel, area) in panels.iter().zip(areas.iter()) {
        draw_panel(area, panel, lw)?;
    }
    Ok(())
}

/// Renders and writes the SVG to `path`.
pub fn write_svg(path: &std::path::Path, panels: &[Panel], size: (u32, u32)) -> Result<(), String> {
    write_svg_with_notes(path, panels, size, &[])
}

/// Renders and writes the SVG with figure notes to `path`.
pub fn write_svg_with_notes(
    path: &std::path::Path,
    panels: &[Panel],
    size: (u32, u32),
    notes: &[String],
) -> Result<(), String> {
    let svg = render_svg_with_notes(panels, size, notes)?;
    std::fs::write(path, svg).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    write_png(&path.with_extension("png"), panels, size, notes)
}

/// Renders the same figure into a PNG (RGB, 8 bit) at `path`.
pub fn write_png(
    path: &Path,
    panels: &[Panel],
    size: (u32, u32),
    notes: &[String],
) -> Result<(), String> {
    register_font()?;
    let mut rgb = vec![0u8; size.0 as usize * size.1 as usize * 3];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, size).into_drawing_area();
        draw_figure(&root, panels, notes)?;
        root.present().map_err(|e| e.to_string())?;
    }
    let err = |e: &dyn std::fmt::Display| format!("cannot write {}: {e}", path.display());
    let file = std::fs::File::create(path).map_err(|e| err(&e))?;
    let mut enc = png::Encoder::new(std::io::BufWriter::new(file), size.0, size.1);
    enc.set_color(png::ColorType::Rgb);
    enc.set_depth(png::BitDepth::Eight);
    let mut w = enc.write_header().map_err(|e| err(&e))?;
    w.write_image_data(&rgb).map_err(|e| err(&e))?;
    w.finish().map_err(|e| err(&e))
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

/// The points a line through `points` needs at `columns` pixel columns over [x0, x1]: where a
/// column holds more than four points, its first, smallest, largest and last (in their order),
/// so the envelope and the joins to the next columns are exact and the file is bounded by the
/// width, not the length of the trace. `log_x`: columns are equal in log x.
pub fn decimate(
    points: &[(f64, f64)],
    x0: f64,
    x1: f64,
    columns: usize,
    log_x: bool,
) -> Vec<(f64, f64)> {
    if points.len() <= 4 * columns.max(1)
        || x1.partial_cmp(&x0) != Some(std::cmp::Ordering::Greater)
    {
        return points.to_vec();
    }
    let map = |x: f64| if log_x { x.ln() } else { x };
    let (a, b) = (map(x0), map(x1));
    let col = |x: f64| (((map(x) - a) / (b - a)) * columns as f64).floor() as i64;
    let mut out = Vec::with_capacity(4 * columns + 4);
    let mut i = 0;
    while i < points.len() {
        let c = col(points[i].0);
        let mut j = i;
        let (mut lo, mut hi) = (i, i);
        while j < points.len() && col(points[j].0) == c {
            if points[j].1 < points[lo].1 {
                lo = j;
            }
            if points[j].1 > points[hi].1 {
                hi = j;
            }
            j += 1;
        }
        let mut keep = [i, lo, hi, j - 1];
        keep.sort_unstable();
        let mut last = usize::MAX;
        for k in keep {
            if k != last {
                out.push(points[k]);
                last = k;
            }
        }
        i = j;
    }
    out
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

/// The drawable runs of a series: finite points (x > 0 on a log axis), split where a point is not
/// finite (a wrapped phase, a gap), each decimated to the plot's width.
fn segments(s: &Series, panel: &Panel, x: (f64, f64), columns: usize) -> Vec<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    let mut cur = Vec::new();
    for &(px, py) in &s.points {
        if px.is_finite() && py.is_finite() && (!panel.log_x || px > 0.0) {
            cur.push((px, py));
        } else if !cur.is_empty() {
            out.push(std::mem::take(&mut cur));
        }
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out.into_iter()
        .map(|seg| decimate(&seg, x.0, x.1, columns, panel.log_x))
        .collect()
}

/// Tick values 1, 2, 5 times the powers of ten inside [x0, x1] (readable log-axis labels).
pub fn log_ticks(x0: f64, x1: f64) -> Vec<f64> {
    let mut t = Vec::new();
    if !(x0 > 0.0 && x1 >= x0 && x1.is_finite()) {
        return t;
    }
    for k in (x0.log10().floor() as i32 - 1)..=(x1.log10().ceil() as i32) {
        for m in [1.0, 2.0, 5.0] {
            // m / 10^-k rather than m * 10^k: 0.1, 0.2, 0.5 come out as their shortest decimals.
            let v = if k < 0 {
                m / 10f64.powi(-k)
            } else {
                m * 10f64.powi(k)
            };
            if v >= x0 * (1.0 - 1e-9) && v <= x1 * (1.0 + 1e-9) {
                t.push(v);
            }
        }
    }
    t
}

/// A tick label of a 1-2-5 log axis: 0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50.
fn log_label(v: f64) -> String {
    let s = format!("{:.6}", v);
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// Legend column width (px) for a panel's names.
fn legend_width(panel: &Panel) -> u32 {
    let longest = panel
        .series
        .iter()
        .map(|s| s.name.chars().count())
        .max()
        .unwrap_or(0);
    if longest == 0 {
        0
    } else {
        (longest as u32 * 7 + 45).min(260)
    }
}

/// Draws one panel; the x coordinate type differs between linear and log axes, hence the macro.
macro_rules! draw_with_x {
    ($area:expr, $panel:expr, $xrange:expr, $yrange:expr, $x:expr, $fmt:expr, $yscale:expr) => {{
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
            .x_label_formatter($fmt)
            .y_label_formatter(&|v| tick_label(*v, $yscale))
            .draw()
            .map_err(|e| e.to_string())?;
        let columns = chart.plotting_area().dim_in_pixel().0.max(1) as usize;
        for (i, s) in $panel.series.iter().enumerate() {
            let color = s.color.unwrap_or(PALETTE[i % PALETTE.len()]);
            let finite = |p: &&(f64, f64)| {
                p.0.is_finite() && p.1.is_finite() && (!$panel.log_x || p.0 > 0.0)
            };
            match s.kind {
                Kind::Line => {}
                Kind::Markers => {
                    let style = ShapeStyle::from(&color).stroke_width(2);
                    chart
                        .draw_series(
                            s.points
                                .iter()
                                .filter(finite)
                                .map(|&p| Circle::new(p, 6, style)),
                        )
                        .map_err(|e| e.to_string())?;
                    continue;
                }
                Kind::Band => {
                    let pts: Vec<(f64, f64)> = s.points.iter().filter(finite).copied().collect();
                    chart
                        .draw_series(std::iter::once(Polygon::new(pts, color.mix(0.2).filled())))
                        .map_err(|e| e.to_string())?;
                    continue;
                }
            }
            // Dense traces (more points than pixel columns) at 1 px: a thick line through
            // near-vertical envelope segments gets miter spikes in the bitmap backend.
            let dense = s.points.len() > columns;
            let width = if s.dashed || dense { 1 } else { 2 };
            let style = ShapeStyle::from(&color).stroke_width(width);
            for seg in segments(s, $panel, $x, columns) {
                if s.dashed {
                    chart
                        .draw_series(DashedLineSeries::new(seg, 6, 4, style))
                        .map_err(|e| e.to_string())?;
                } else {
                    chart
                        .draw_series(LineSeries::new(seg, style))
                        .map_err(|e| e.to_string())?;
                }
            }
        }
    }};
}

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    panel: &Panel,
    legend: u32,
) -> Result<(), String> {
    let Some(((x0, x1), (y0, y1))) = bounds(panel) else {
        return Ok(());
    };
    // The legend has its own column right of the axes, so it never covers a curve.
    let (w, _) = area.dim_in_pixel();
    let lw = legend.min(w / 2);
    let (plot_area, legend_area) = area.split_horizontally(w - lw);
    let yscale = y0.abs().max(y1.abs());
    if panel.log_x {
        let ticks = log_ticks(x0, x1);
        let fmt = |v: &f64| log_label(*v);
        draw_with_x!(
            &plot_area,
            panel,
            (x0..x1).log_scale().with_key_points(ticks),
            y0..y1,
            (x0, x1),
            &fmt,
            yscale
        );
    } else {
        let xscale = x0.abs().max(x1.abs());
        let fmt = |v: &f64| tick_label(*v, xscale);
        draw_with_x!(&plot_area, panel, x0..x1, y0..y1, (x0, x1), &fmt, yscale);
    }
    // A nameless series (e.g. the second edge of a band) has no legend entry and no row.
    let named = panel
        .series
        .iter()
        .enumerate()
        .filter(|(_, s)| !s.name.is_empty());
    for (row, (i, s)) in named.enumerate() {
        let color = s.color.unwrap_or(PALETTE[i % PALETTE.len()]);
        let style = ShapeStyle::from(&color).stroke_width(if s.dashed { 1 } else { 2 });
        let y = 40 + 18 * row as i32;
        match s.kind {
            Kind::Line if s.dashed => {
                for (a, b) in [(4, 10), (14, 20), (24, 28)] {
                    legend_area
                        .draw(&PathElement::new(vec![(a, y), (b, y)], style))
                        .map_err(|e| e.to_string())?;
                }
            }
            Kind::Line => legend_area
                .draw(&PathElement::new(vec![(4, y), (26, y)], style))
                .map_err(|e| e.to_string())?,
            Kind::Markers => legend_area
                .draw(&Circle::new((15, y), 5, style))
                .map_err(|e| e.to_string())?,
            Kind::Band => legend_area
                .draw(&Rectangle::new(
                    [(4, y - 5), (26, y + 5)],
                    color.mix(0.2).filled(),
                ))
                .map_err(|e| e.to_string())?,
        }
        legend_area
            .draw(&Text::new(
                s.name.clone(),
                (32, y - 7),
                ("sans-serif", 13).into_font(),
            ))
            .map_err(|e| e.to_string())?;
    }
    Ok(())
}

/// A tick label in the axis' one format, chosen from `scale` (the largest |value| on the axis):
/// plain decimals with three significant digits' worth of places for 0.01 <= scale < 10^4, else
/// one power of ten for the whole axis (`-8e-3`, `10e-3`), so an axis never mixes `0.01` with
/// `-1.0e-2`.
fn tick_label(v: f64, scale: f64) -> String {
    let trim = |s: String| {
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        }
    };
    if v.abs() < 1e-12 * scale.max(1e-300) || v == 0.0 {
        // Rounding noise of a zero tick (plotters steps ticks by repeated addition).
        return "0".to_string();
    }
    if (1e-2..1e4).contains(&scale) {
        let places = (2 - scale.log10().floor() as i32).clamp(0, 4) as usize;
        trim(format!("{v:.places$}"))
    } else {
        let e = scale.log10().floor() as i32;
        let m = trim(format!("{:.2}", v / 10f64.powi(e)));
        if m == "0" || m == "-0" {
            "0".to_string()
        } else {
            format!("{m}e{e}")
        }
    }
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
    fn decimation_keeps_the_envelope_and_bounds_the_size() {
        let pts: Vec<(f64, f64)> = (0..100_000)
            .map(|i| (i as f64 * 1e-3, (i as f64 * 0.37).sin()))
            .collect();
        let d = decimate(&pts, 0.0, 100.0, 800, false);
        assert!(d.len() <= 4 * 800 + 4, "{}", d.len());
        let max = |v: &[(f64, f64)]| v.iter().map(|p| p.1).fold(f64::MIN, f64::max);
        let min = |v: &[(f64, f64)]| v.iter().map(|p| p.1).fold(f64::MAX, f64::min);
        assert_eq!(max(&d), max(&pts));
        assert_eq!(min(&d), min(&pts));
        assert_eq!(d.first(), pts.first());
        assert_eq!(d.last(), pts.last());
        // Short traces are drawn as they are.
        assert_eq!(
            decimate(&pts[..100], 0.0, 1.0, 800, false),
            pts[..100].to_vec()
        );
    }

    #[test]
    fn an_axis_has_one_tick_format() {
        // Differences of 1e-3 size: one power of ten, never "0.01" beside "-1.0e-2".
        let small: Vec<String> = [-0.01, -0.008, 0.0, 0.004, 0.006]
            .iter()
            .map(|&v| tick_label(v, 0.0095))
            .collect();
        assert_eq!(small, ["-10e-3", "-8e-3", "0", "4e-3", "6e-3"]);
        let plain: Vec<String> = [-15.0, -2.5, 0.0, 10.0]
            .iter()
            .map(|&v| tick_label(v, 15.0))
            .collect();
        assert_eq!(plain, ["-15", "-2.5", "0", "10"]);
        assert_eq!(tick_label(0.05, 0.12), "0.05");
        assert_eq!(tick_label(20000.0, 25000.0), "2e4");
    }

    #[test]
    fn log_axis_ticks_are_one_two_five() {
        assert_eq!(
            log_ticks(0.1, 50.0),
            vec![0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0]
        );
        let labels: Vec<String> = log_ticks(0.1, 30.0).iter().map(|v| log_label(*v)).collect();
        assert_eq!(labels, ["0.1", "0.2", "0.5", "1", "2", "5", "10", "20"]);
    }

    #[test]
    fn a_nameless_series_is_drawn_without_a_legend_entry() {
        let line = vec![(0.0, 0.0), (1.0, 1.0)];
        let panel = |second: &str| Panel {
            series: vec![
                Series::solid("band", line.clone()),
                Series::dashed(second, line.clone()),
            ],
            ..Panel::default()
        };
        let named = render_svg(&[panel("edge")], (400, 300)).unwrap();
        let nameless = render_svg(&[panel("")], (400, 300)).unwrap();
        let texts = |svg: &str| svg.matches("<text").count();
        assert_eq!(texts(&named), texts(&nameless) + 1);
        assert!(!nameless.contains("></text>"));
    }

    #[test]
    fn an_empty_panel_is_not_an_error() {
        assert!(render_svg(&[Panel::default()], (200, 100)).is_ok());
    }
}
