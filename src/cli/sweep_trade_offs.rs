//! The seat designer's trade-offs in `sweep` (`trade_offs = true` [+ `end_stop_gap = M`] in the
//! sweep file): columns after the z-only and the three-axis ones, each run's
//! `exposure --trade-offs` figures (library `sim::trade_offs`, docs/domain.md section 4c), and
//! their summary over a condition's seeds (mean and worst).

use super::trade_offs::CORNERS;
use crate::sim::trade_offs::{TradeOffs, DEFAULT_END_STOP_GAP, END_STOP_GAP};

/// The columns added at the end of results.csv, in order.
pub fn columns_header() -> Vec<String> {
    let mut h: Vec<String> = [
        "seat_value_pct",
        "seat_travel_rms_m",
        "seat_travel_peak_m",
        "end_stop_gap_m",
        "beyond_end_stop_share",
    ]
    .map(String::from)
    .to_vec();
    for what in ["suspension_rms", "suspension_peak"] {
        h.extend(CORNERS.map(|c| format!("{what}_{}_m", c.to_lowercase())));
    }
    h.extend(CORNERS.map(|c| format!("tire_load_ratio_{}", c.to_lowercase())));
    h
}

/// The end-stop gap of a sweep file's `trade_offs` and `end_stop_gap` keys: `None` when the
/// trade-offs are off; refused: a gap without `trade_offs = true`, a gap outside
/// [`END_STOP_GAP`], duty cycles (as `exposure --trade-offs` refuses `--cycle`: a day of
/// several drives has no one seat travel), or a step above 1 ms (one sample per grid point).
pub fn gap(
    trade_offs: Option<bool>,
    end_stop_gap: Option<f64>,
    cycles: bool,
    step: f64,
) -> Result<Option<f64>, String> {
    if !trade_offs.unwrap_or(false) {
        return match end_stop_gap {
            Some(g) => Err(format!(
                "end_stop_gap = {g} needs trade_offs = true (the gap is the trade-offs' end stop)"
            )),
            None => Ok(None),
        };
    }
    let g = end_stop_gap.unwrap_or(DEFAULT_END_STOP_GAP);
    if !END_STOP_GAP.contains(g) {
        return Err(format!(
            "end_stop_gap = {g} m is invalid: must be {} m",
            END_STOP_GAP.describe()
        ));
    }
    if cycles {
        return Err(
            "trade_offs = true is for plain runs: a duty cycle's day of several drives \
                    has no one seat travel (run a cycle's drives as plain runs)"
                .into(),
        );
    }
    if step > crate::sim::METER_MAX_PERIOD * (1.0 + 1e-9) {
        return Err(format!(
            "trade_offs = true: step = {step} s is too coarse for the floor's Wk meter (one \
             sample per internal step): give step <= {} s",
            crate::sim::METER_MAX_PERIOD
        ));
    }
    Ok(Some(g))
}

/// One run's trade-off columns; the SEAT value's cell is empty when the floor did not move (a
/// standing car has no SEAT value).
pub fn columns(t: Option<&TradeOffs>) -> Result<Vec<String>, String> {
    let t = t.ok_or("trade_offs = true: the drive measured no trade-offs (no internal step)")?;
    let csv = super::output::csv_number;
    let mut v = vec![t.seat_pct.map(csv).unwrap_or_default()];
    let scalars = [t.travel_rms, t.travel_peak, t.end_stop_gap, t.beyond_gap];
    let all = scalars
        .iter()
        .chain(&t.deflection_rms)
        .chain(&t.deflection_peak)
        .chain(&t.tire_load_rms);
    if let Some(bad) = all.clone().find(|x| !x.is_finite()) {
        return Err(format!(
            "a trade-off is not finite ({bad}): the run diverged"
        ));
    }
    v.extend(all.map(|&x| csv(x)));
    Ok(v)
}

/// The summary columns added when results.csv has the trade-offs: over a condition's seeds, the
/// SEAT value's mean and worst (highest), the seat travel peak's worst, the share beyond the end
/// stops' mean and worst, and the worst suspension peak and tire load ratio of any corner.
pub const SUMMARY: &str = ",seat_value_mean_pct,seat_value_worst_pct,seat_travel_peak_worst_m,beyond_end_stop_mean_share,beyond_end_stop_worst_share,suspension_peak_worst_m,tire_load_ratio_worst";

/// The summary cells of one condition from its runs' results.csv rows `rows` (`header` the
/// columns): each a mean or a maximum over the seeds; a SEAT value's mean and worst are empty if
/// any run has none.
pub fn summary(header: &[String], rows: &[&Vec<String>]) -> String {
    let col = |name: &str| header.iter().position(|h| h == name).expect("column");
    let values =
        |c: usize| -> Option<Vec<f64>> { rows.iter().map(|r| r[c].parse::<f64>().ok()).collect() };
    let across = |prefix: &str| -> Vec<f64> {
        header
            .iter()
            .enumerate()
            .filter(|(_, h)| h.starts_with(prefix))
            .flat_map(|(c, _)| values(c).unwrap_or_default())
            .collect()
    };
    let mean = |x: &[f64]| x.iter().sum::<f64>() / x.len() as f64;
    let worst = |x: &[f64]| x.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let csv = super::output::csv_number;
    let seat = values(col("seat_value_pct"));
    let beyond = values(col("beyond_end_stop_share")).unwrap_or_default();
    let cells = [
        seat.as_deref().map(|s| csv(mean(s))).unwrap_or_default(),
        seat.as_deref().map(|s| csv(worst(s))).unwrap_or_default(),
        csv(worst(
            &values(col("seat_travel_peak_m")).unwrap_or_default(),
        )),
        csv(mean(&beyond)),
        csv(worst(&beyond)),
        csv(worst(&across("suspension_peak_"))),
        csv(worst(&across("tire_load_ratio_"))),
    ];
    format!(",{}", cells.join(","))
}

/// The seat design map's travel constraint: over the grid `ks` × `cs` (seat.k, seat.c), the
/// 95th percentile (nearest rank) of each point's runs' seat travel peak, drawn as its contour
/// at the end-stop gap and as markers at the points beyond it. `cols` are the results.csv
/// columns of seat.k, seat.c, the travel peak and the gap; `contour_kn` draws a level of a grid
/// in the map's units.
pub fn map_constraint(
    table: &[Vec<String>],
    cols: (usize, usize, usize, usize),
    ks: &[f64],
    cs: &[f64],
    contour_kn: impl Fn(&[f64], &[f64], &[Vec<f64>], f64) -> Vec<(f64, f64)>,
) -> Vec<super::plot::Series> {
    use super::plot::Series;
    let (kc, cc, peak_c, gap_c) = cols;
    let num = |r: &Vec<String>, c: usize| r[c].parse::<f64>().unwrap_or(f64::NAN);
    let Some(gap) = table.first().map(|r| num(r, gap_c)) else {
        return Vec::new();
    };
    let mut grid = vec![vec![f64::NAN; cs.len()]; ks.len()];
    let mut beyond = Vec::new();
    for (i, &k) in ks.iter().enumerate() {
        for (j, &c) in cs.iter().enumerate() {
            let x: Vec<f64> = table
                .iter()
                .filter(|r| num(r, kc) == k && num(r, cc) == c)
                .map(|r| num(r, peak_c))
                .collect();
            if x.is_empty() {
                continue;
            }
            grid[i][j] = crate::study::sweep::p95(&x);
            if grid[i][j] > gap {
                beyond.push((k / 1000.0, c));
            }
        }
    }
    let travel = plotters::style::RGBColor(120, 60, 160);
    let mut out = vec![Series::solid(
        format!("p95 travel = end stop +-{} mm", 1e3 * gap),
        contour_kn(ks, cs, &grid, gap),
    )
    .with_color(travel)];
    if !beyond.is_empty() {
        out.push(Series::markers("grid point: travel beyond it", beyond).with_color(travel));
    }
    out
}
