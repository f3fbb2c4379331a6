//! `exposure --method spectral`: the expected exposure of the linear car on the ISO 8608 road
//! from the stationary method (`spectral`), with the spread one drive of `--duration` measures.
//! No time-domain run: the seed, the step, road files and the seed spread mean nothing here.

use super::exposure::Args;
use crate::comfort::exposure::DailyExposure;
use crate::comfort::three_axis;
use crate::sim::RoadSource;
use crate::spectral::{self, daily, Drive, Output, Spread};
use serde::Serialize;

/// The flags the spectral method refuses: they configure a time-domain run.
pub const TIME_DOMAIN_ONLY: [(&str, &str); 8] = [
    (
        "--seed",
        "there is no road realisation: the method averages over all of them",
    ),
    ("--seeds", "the spread over roads is computed, not sampled"),
    ("--step", "there is no time step"),
    ("--road-file", "a measured road has no stationary spectrum"),
    ("--speed-file", "the method is for one constant speed"),
    ("--no-spread", "the spread costs nothing here"),
    (
        "--compare-paper",
        "the paper's value is one time-domain realisation",
    ),
    (
        "--trade-offs",
        "the travel's share beyond the end stops and the peaks are measured on a drive",
    ),
];

/// The seat's values, factors applied (x, y: 1.4).
#[derive(Debug, Serialize)]
pub struct Expected {
    /// Wk-weighted r.m.s. of the seat's z (m/s²).
    pub aw_m_s2: f64,
    /// 1.4 times the Wd-weighted r.m.s. of x (m/s²).
    pub awx_m_s2: f64,
    /// 1.4 times the Wd-weighted r.m.s. of y (m/s²).
    pub awy_m_s2: f64,
    /// We-weighted r.m.s. roll acceleration (rad/s²).
    pub aw_roll_rad_s2: f64,
    /// We-weighted r.m.s. pitch acceleration (rad/s²).
    pub aw_pitch_rad_s2: f64,
    /// ISO 2631-1 8.2 point vibration total value (m/s²).
    pub point_vibration_total_m_s2: f64,
    /// Its comfort band (ISO 2631-1 Annex C).
    pub comfort_band: String,
}

/// What one drive of `--duration` measures of the z axis.
#[derive(Debug, Serialize)]
pub struct SpreadReport {
    /// Drive duration (s).
    pub duration_s: f64,
    /// Standard deviation of the measured aw (m/s²).
    pub aw_std_m_s2: f64,
    /// 5th percentile of the measured aw (m/s²).
    pub aw_p05_m_s2: f64,
    /// 95th percentile of the measured aw (m/s²).
    pub aw_p95_m_s2: f64,
    /// Degrees of freedom 2 B_e T.
    pub dof: f64,
    /// Probability that the day's z-only A(8) from one drive exceeds the EU action value.
    pub p_eu_a8_above_action: f64,
    /// ... the EU limit value.
    pub p_eu_a8_above_limit: f64,
    /// Probability that the day's z-only aren exceeds the NHO-09 limit.
    pub p_nho09_aren_above_limit: f64,
}

/// The three-axis day (its VDVs are the Gaussian estimates, `vdv_method`).
pub use super::seat_axes::DayRules as ThreeAxisDay;

/// The report.
#[derive(Debug, Serialize)]
pub struct Report {
    /// "spectral".
    pub method: &'static str,
    /// Road class, Gd(n0), speed and the drive duration the spread is for.
    #[serde(flatten)]
    pub drive: super::road_file::DriveReport,
    /// Exposure periods (s).
    pub periods_s: Vec<f64>,
    /// The stationary values.
    pub expected: Expected,
    /// The day on z only, as the paper (VDV values are Gaussian estimates).
    #[serde(serialize_with = "super::json::daily")]
    pub daily: DailyExposure,
    /// The day on three axes.
    pub three_axis: ThreeAxisDay,
    /// How the VDV values were obtained.
    pub vdv_method: &'static str,
    /// The spread of one drive; null when `--duration` is too short for its large-T formula.
    pub spread: Option<SpreadReport>,
    /// Why the spread is null.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub spread_unavailable: Option<String>,
    /// The crest factor and MTVV of one drive of `--duration`, Gaussian estimates.
    pub peak_estimates: super::spectral_peaks::PeakEstimates,
    /// Largest relative error estimate of the integrals.
    pub relative_error: f64,
    /// Frequencies evaluated.
    pub evaluations: usize,
    /// What the method assumes.
    pub assumptions: &'static str,
}

/// How the stationary method gets a VDV.
pub const VDV_METHOD: &str = "Gaussian estimate VDV^4 = 3 sigma^4 T";
/// What the stationary method assumes.
pub const ASSUMPTIONS: &str =
    "linear model (no tire lift-off), stationary Gaussian road, constant speed";

/// The three-axis day of `day`.
pub fn three_axis_day(day: &daily::SpectralDay) -> ThreeAxisDay {
    ThreeAxisDay::of(&day.three_axis)
}

/// Whether the command line names `flag` (clap's derive does not say whether a value is a
/// default or typed).
pub fn given(flag: &str) -> bool {
    std::env::args().any(|a| a == flag || a.starts_with(&format!("{flag}=")))
}

/// Runs `exposure --method spectral`.
pub fn run(a: &Args) -> Result<(), String> {
    if let Some((flag, why)) = TIME_DOMAIN_ONLY.iter().find(|(f, _)| given(f)) {
        return Err(format!(
            "{flag} has no meaning with --method spectral: {why}; remove {flag} or use \
             --method time-domain"
        ));
    }
    if a.cycle.is_some() {
        return Err("internal: --cycle --method spectral runs cycle_spectral::run".into());
    }
    let periods = super::exposure::parse_periods(&a.periods)?;
    let base = a.opts.config("exposure", super::params::DRIVE)?;
    let RoadSource::Builtin(road) = base.road.clone() else {
        return Err("internal: the drive's road is the built-in one".into());
    };
    let drive = Drive {
        vehicle: base.vehicle,
        road: road.clone(),
        speed_m_s: a.opts.drive.speed,
    };
    let err = |e: spectral::SpectralError| match e {
        spectral::SpectralError::Speed(v) => format!(
            "--speed {}: |speed| must be in [{lo}, {m}] m/s for the spectral method (a \
             standing car has no road input; negative drives backwards)",
            crate::num::Num(v),
            lo = spectral::MIN_SPEED,
            m = crate::sim::MAX_SPEED
        ),
        spectral::SpectralError::Duration { value, min } => format!(
            "--duration {}: {}",
            crate::num::Num(value),
            spectral::SpectralError::Duration { value, min }
        ),
        e => e.to_string(),
    };
    let s =
        spectral::stationary(&drive, &Output::SEAT, spectral::DEFAULT_TOLERANCE).map_err(err)?;
    let day = daily::day(&s, &periods).map_err(err)?;
    let weighted = |o: Output| {
        s.get(o)
            .and_then(|r| r.weighted)
            .expect("the seat outputs are weighted")
    };
    let (z, x, y) = (
        weighted(Output::SeatZ),
        weighted(Output::SeatX),
        weighted(Output::SeatY),
    );
    let (roll, pitch) = (weighted(Output::Roll).rms, weighted(Output::Pitch).rms);
    // A duration outside (0, 1 day] is refused; one too short for the large-T formula leaves
    // the expected values standing and the spread out, saying why.
    let (spread, spread_unavailable) = match Spread::of(&z, a.duration) {
        Ok(sp) => (Some(spread_report(&sp, periods.iter().sum())), None),
        Err(e @ spectral::SpectralError::Duration { min, .. }) if min > 0.0 => (None, Some(err(e))),
        Err(e) => return Err(err(e)),
    };
    let pvt = three_axis::point_vibration_total(x.rms, y.rms, z.rms, roll, pitch);
    let report = Report {
        method: "spectral",
        drive: a.files.report(road.gd_n0, a.opts.drive.speed, a.duration),
        periods_s: periods,
        expected: Expected {
            aw_m_s2: z.rms,
            awx_m_s2: x.axis.factor * x.rms,
            awy_m_s2: y.axis.factor * y.rms,
            aw_roll_rad_s2: roll,
            aw_pitch_rad_s2: pitch,
            point_vibration_total_m_s2: pvt,
            comfort_band: three_axis::comfort_band(pvt),
        },
        three_axis: three_axis_day(&day),
        daily: day.z,
        vdv_method: VDV_METHOD,
        spread,
        spread_unavailable,
        peak_estimates: super::spectral_peaks::estimate(&drive, &z, a.duration)?,
        relative_error: s.relative_error,
        evaluations: s.evaluations,
        assumptions: ASSUMPTIONS,
    };
    a.opts.common.emit(&report, || print_report(&report))
}

/// What one drive of the spread's duration measures, for a day of `total_s` seconds made of it.
fn spread_report(sp: &Spread, total_s: f64) -> SpreadReport {
    let p = daily::DaySpread::of(&[(*sp, total_s)]).exceedances();
    SpreadReport {
        duration_s: sp.duration_s,
        aw_std_m_s2: sp.aw_std(),
        aw_p05_m_s2: sp.aw_quantile(0.05),
        aw_p95_m_s2: sp.aw_quantile(0.95),
        dof: sp.dof,
        p_eu_a8_above_action: p.eu_a8_action,
        p_eu_a8_above_limit: p.eu_a8_limit,
        p_nho09_aren_above_limit: p.nho09_aren_limit,
    }
}

fn print_report(r: &Report) {
    let e = &r.expected;
    println!(
        "Whole-body vibration at the seat by the stationary (spectral) method: {} road, {}, \
         expected over all road realisations ({})",
        super::common::road_words(r.drive.gd_n0.unwrap_or(0.0)),
        r.drive.speed_text(),
        r.assumptions
    );
    println!(
        "  aw    = {:.3} m/s2 (z, Wk)   1.4 awx = {:.3}   1.4 awy = {:.3} m/s2   integration error estimate {:.1e}",
        e.aw_m_s2, e.awx_m_s2, e.awy_m_s2, r.relative_error
    );
    match (&r.spread, &r.spread_unavailable) {
        (Some(sp), _) => println!(
            "  one drive of {} s measures aw = {:.3} +- {:.3} m/s2 (5 % .. 95 %: {:.3} .. {:.3} m/s2)",
            sp.duration_s, e.aw_m_s2, sp.aw_std_m_s2, sp.aw_p05_m_s2, sp.aw_p95_m_s2
        ),
        (None, why) => println!(
            "  spread of one drive not computed: {}",
            why.as_deref().unwrap_or("-")
        ),
    }
    super::spectral_peaks::print(&r.peak_estimates);
    println!(
        "Daily exposure, z axis only: {}, {:.2} h in all (VDV: {})",
        super::output::count(r.periods_s.len(), "period", "periods"),
        r.periods_s.iter().sum::<f64>() / 3600.0,
        r.vdv_method
    );
    super::exposure::print_daily(&r.daily);
    if let Some(sp) = &r.spread {
        println!(
            "  probability that one drive's day exceeds: EU action {:.3}, EU limit {:.3}, NHO-09 limit {:.3}",
            sp.p_eu_a8_above_action, sp.p_eu_a8_above_limit, sp.p_nho09_aren_above_limit
        );
    }
    let t = &r.three_axis;
    println!("Three axes at the seat surface (x, y: Wd, k = 1.4; z: Wk, k = 1):");
    super::seat_axes::print_rules([&t.eu_a8, &t.eu_vdv, &t.nho09_aren, &t.nho09_vdvr]);
    println!(
        "  comfort (ISO 2631-1 8.2): point vibration total value {:.3} m/s2: {}",
        e.point_vibration_total_m_s2, e.comfort_band
    );
    println!("  Not in the model: {}.", t.not_modelled);
}
