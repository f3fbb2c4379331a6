//! `exposure --cycle FILE --method spectral`: a duty cycle's day from the stationary method, each
//! period from its own road spectrum, speed and parameters ([`daily::day_of`]), and the spread
//! over roads of the day's z-only A(8) = aren when each period is measured by one drive of its
//! `measure` time ([`daily::DaySpread`]). Seeds and steps mean nothing here; a period with a
//! measured road (no stationary spectrum) or a standing car is refused by name.

use super::common::Common;
use super::exposure_spectral::{three_axis_day, ThreeAxisDay};
use crate::comfort::exposure::{self, DailyExposure};
use crate::comfort::three_axis;
use crate::sim::RoadSource;
use crate::spectral::{self, daily, Drive, Output, Spread, Stationary};
use crate::study::cycle::{Cycle, CyclePeriod};
use serde::Serialize;
use std::path::Path;

/// One period's stationary values.
pub struct PeriodValues {
    /// The drive's stationary response at the seat.
    pub stationary: Stationary,
    /// Gd(n0) of its road (m³).
    pub gd_n0: f64,
    /// The spread of its z aw over its measured time; Err: why there is none.
    pub spread: Result<Spread, String>,
}

/// A duty cycle by the stationary method.
pub struct CycleValues {
    /// Per period, in order.
    pub periods: Vec<PeriodValues>,
    /// The day (VDVs are Gaussian estimates).
    pub day: daily::SpectralDay,
    /// The spread of the day's A(8) = aren; Err: the first period without a spread, and why.
    pub spread: Result<daily::DaySpread, String>,
}

/// The seat's weighted values of `s` (the seat outputs are always computed here).
fn weighted(s: &Stationary, o: Output) -> spectral::Weighted {
    s.get(o)
        .and_then(|r| r.weighted)
        .expect("the seat outputs are weighted")
}

/// The stationary values of one period; errors name the cycle file and the period.
fn period(cycle: &Cycle, p: &CyclePeriod, base: &Common) -> Result<PeriodValues, String> {
    let at = |m: String| format!("{}: period '{}': {m}", cycle.file.display(), p.name);
    if let Some(f) = &p.drive.road_file {
        return Err(at(format!(
            "road_file = {}: a measured road has no stationary spectrum; the spectral method \
             takes a road class or gd_n0 (use --method time-domain for measured roads)",
            f.display()
        )));
    }
    let cfg = super::cycle::drive_config(base, &p.drive).map_err(at)?;
    let RoadSource::Builtin(road) = cfg.road else {
        return Err(at(
            "the road is not the built-in ISO 8608 road: no stationary spectrum".into(),
        ));
    };
    let gd_n0 = road.gd_n0;
    let drive = Drive {
        vehicle: cfg.vehicle,
        road,
        speed_m_s: p.drive.speed,
    };
    let s =
        spectral::stationary(&drive, &Output::SEAT, spectral::DEFAULT_TOLERANCE).map_err(|e| {
            match e {
                spectral::SpectralError::Speed(v) => at(format!(
                "speed = {}: |speed| must be in [{}, {}] m/s for the spectral method (a standing \
                 car has no road input)",
                crate::num::Num(v),
                spectral::MIN_SPEED,
                crate::sim::MAX_SPEED
            )),
                e => at(e.to_string()),
            }
        })?;
    let spread = Spread::of(&weighted(&s, Output::SeatZ), p.drive.measure_s)
        .map_err(|e| at(format!("measure: {e}")));
    Ok(PeriodValues {
        stationary: s,
        gd_n0,
        spread,
    })
}

/// Every period of `cycle` from the stationary method, the day and its spread.
pub fn evaluate(cycle: &Cycle, base: &Common) -> Result<CycleValues, String> {
    let periods = cycle
        .periods
        .iter()
        .map(|p| period(cycle, p, base))
        .collect::<Result<Vec<_>, _>>()?;
    let of: Vec<daily::StationaryPeriod> = cycle
        .periods
        .iter()
        .zip(&periods)
        .map(|(p, v)| daily::StationaryPeriod {
            name: &p.name,
            stationary: &v.stationary,
            exposure_s: p.duration_s,
        })
        .collect();
    let day = daily::day_of(&of).map_err(|e| format!("{}: {e}", cycle.file.display()))?;
    let spread = cycle
        .periods
        .iter()
        .zip(&periods)
        .map(|(p, v)| v.spread.clone().map(|sp| (sp, p.duration_s)))
        .collect::<Result<Vec<_>, _>>()
        .map(|s| daily::DaySpread::of(&s));
    Ok(CycleValues {
        periods,
        day,
        spread,
    })
}

/// What one period's drive of its measured time gives on the z axis.
#[derive(Debug, Serialize)]
pub struct PeriodSpread {
    /// Standard deviation of the measured aw (m/s²).
    pub aw_std_m_s2: f64,
    /// 5th percentile of the measured aw (m/s²).
    pub aw_p05_m_s2: f64,
    /// 95th percentile of the measured aw (m/s²).
    pub aw_p95_m_s2: f64,
    /// Degrees of freedom 2 B_e T.
    pub dof: f64,
}

/// One period in the report.
#[derive(Debug, Serialize)]
pub struct PeriodReport {
    /// Name.
    pub name: String,
    /// Exposure time (s).
    pub duration_s: f64,
    /// The time one drive measures it for, the spread's duration (s).
    pub measured_s: f64,
    /// The ISO 8608 class whose band holds Gd(n0).
    pub road: Option<char>,
    /// Gd(n0) (m³).
    pub gd_n0_m3: f64,
    /// Speed (m/s).
    pub speed_m_s: f64,
    /// FMU parameters set for this period (`NAME=VALUE`).
    pub set: Vec<String>,
    /// Expected aw of the seat's z, Wk (m/s²).
    pub aw_m_s2: f64,
    /// 1.4 times the Wd-weighted r.m.s. of x (m/s²).
    pub awx_m_s2: f64,
    /// 1.4 times the Wd-weighted r.m.s. of y (m/s²).
    pub awy_m_s2: f64,
    /// ISO 2631-1 8.2 point vibration total value (m/s²).
    pub point_vibration_total_m_s2: f64,
    /// Its comfort band (ISO 2631-1 Annex C).
    pub comfort_band: String,
    /// z VDV over the exposure time, Gaussian estimate (m/s^1.75).
    pub vdv_exposure_m_s1_75: f64,
    /// Share of the A(8)/aren energy.
    pub energy_share: f64,
    /// Share of the VDV dose.
    pub dose_share: f64,
    /// What one drive of `measured_s` measures; null when too short for the large-T formula.
    pub spread: Option<PeriodSpread>,
}

/// The spread over roads of the day's z-only A(8) (= NHO-09 aren, kz = 1).
#[derive(Debug, Serialize)]
pub struct DaySpreadReport {
    /// Expected A(8) = aren, sqrt(E[A(8)²]) (m/s²).
    pub a8_expected_m_s2: f64,
    /// 5th percentile of the day's A(8) (m/s²).
    pub a8_p05_m_s2: f64,
    /// 95th percentile (m/s²).
    pub a8_p95_m_s2: f64,
    /// Standard deviation of the day's A(8), to first order sqrt(V) / (2 sqrt(M)) (m/s²).
    pub a8_std_m_s2: f64,
    /// Degrees of freedom 2 M² / V.
    pub dof: f64,
    /// Probability that the day's A(8) exceeds the EU action value.
    pub p_eu_a8_above_action: f64,
    /// ... the EU limit value.
    pub p_eu_a8_above_limit: f64,
    /// Probability that the day's aren exceeds the NHO-09 action value.
    pub p_nho09_aren_above_action: f64,
    /// ... the NHO-09 limit value.
    pub p_nho09_aren_above_limit: f64,
}

impl DaySpreadReport {
    /// The report of `d`.
    pub fn of(d: &daily::DaySpread) -> Self {
        let p = d.exceedances();
        DaySpreadReport {
            a8_expected_m_s2: d.expected(),
            a8_p05_m_s2: d.quantile(0.05),
            a8_p95_m_s2: d.quantile(0.95),
            a8_std_m_s2: d.mean_square_std / (2.0 * d.expected()),
            dof: d.dof,
            p_eu_a8_above_action: p.eu_a8_action,
            p_eu_a8_above_limit: p.eu_a8_limit,
            p_nho09_aren_above_action: p.nho09_aren_action,
            p_nho09_aren_above_limit: p.nho09_aren_limit,
        }
    }
}

/// `exposure --cycle --method spectral` report.
#[derive(Debug, Serialize)]
pub struct Report {
    /// "spectral".
    pub method: &'static str,
    /// Cycle name.
    pub cycle: String,
    /// Cycle file.
    pub file: String,
    /// Periods.
    pub periods: Vec<PeriodReport>,
    /// Total exposure time (s).
    pub exposure_s: f64,
    /// The day on z only (VDV values are Gaussian estimates).
    #[serde(serialize_with = "super::json::daily")]
    pub daily: DailyExposure,
    /// The day on three axes.
    pub three_axis: ThreeAxisDay,
    /// The spread over roads of the day's z-only A(8)/aren; null when a period's measured time
    /// is too short for the large-T formula.
    pub day_spread: Option<DaySpreadReport>,
    /// Why the spread is null.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub spread_unavailable: Option<String>,
    /// How the VDV values were obtained.
    pub vdv_method: &'static str,
    /// What the method assumes.
    pub assumptions: &'static str,
}

/// The report of `cycle` by the stationary method.
pub fn report(cycle: &Cycle, v: &CycleValues) -> Report {
    let shares = exposure::shares(&v.day.z.periods);
    let periods = cycle
        .periods
        .iter()
        .zip(&v.periods)
        .zip(v.day.z.periods.iter().zip(&shares))
        .map(|((p, pv), (q, sh))| {
            let w = |o| weighted(&pv.stationary, o);
            let (z, x, y) = (w(Output::SeatZ), w(Output::SeatX), w(Output::SeatY));
            let pvt = three_axis::point_vibration_total(
                x.rms,
                y.rms,
                z.rms,
                w(Output::Roll).rms,
                w(Output::Pitch).rms,
            );
            PeriodReport {
                name: p.name.clone(),
                duration_s: p.duration_s,
                measured_s: p.drive.measure_s,
                road: super::common::class_of(pv.gd_n0).map(|c| c.letter()),
                gd_n0_m3: pv.gd_n0,
                speed_m_s: p.drive.speed,
                set: p.drive.sets.clone(),
                aw_m_s2: z.rms,
                awx_m_s2: x.axis.factor * x.rms,
                awy_m_s2: y.axis.factor * y.rms,
                point_vibration_total_m_s2: pvt,
                comfort_band: three_axis::comfort_band(pvt),
                vdv_exposure_m_s1_75: q.vdv_exposure(),
                energy_share: sh.energy,
                dose_share: sh.dose,
                spread: pv.spread.as_ref().ok().map(|sp| PeriodSpread {
                    aw_std_m_s2: sp.aw_std(),
                    aw_p05_m_s2: sp.aw_quantile(0.05),
                    aw_p95_m_s2: sp.aw_quantile(0.95),
                    dof: sp.dof,
                }),
            }
        })
        .collect();
    Report {
        method: "spectral",
        cycle: cycle.name.clone(),
        file: cycle.file.display().to_string(),
        periods,
        exposure_s: cycle.exposure_s(),
        daily: v.day.z.clone(),
        three_axis: three_axis_day(&v.day),
        day_spread: v.spread.as_ref().ok().map(DaySpreadReport::of),
        spread_unavailable: v.spread.as_ref().err().cloned(),
        vdv_method: super::exposure_spectral::VDV_METHOD,
        assumptions: super::exposure_spectral::ASSUMPTIONS,
    }
}

/// Runs `exposure --cycle FILE --method spectral`.
pub fn run(path: &Path, common: &Common) -> Result<(), String> {
    let cycle = super::cycle::load(path, None)?;
    let v = evaluate(&cycle, common)?;
    let r = report(&cycle, &v);
    common.emit(&r, || print(&r))
}

fn print(r: &Report) {
    println!(
        "Duty cycle '{}' ({}) by the stationary (spectral) method: {}, {:.2} h of exposure, \
         expected over all road realisations ({})",
        r.cycle,
        r.file,
        super::output::count(r.periods.len(), "period", "periods"),
        r.exposure_s / 3600.0,
        r.assumptions
    );
    for p in &r.periods {
        let spread = p.spread.as_ref().map_or(String::new(), |s| {
            format!(
                " (one {:.0} s drive: 5 % .. 95 % {:.3} .. {:.3})",
                p.measured_s, s.aw_p05_m_s2, s.aw_p95_m_s2
            )
        });
        println!(
            "  {:<14} {:>6.2} h  {}, {} m/s{}: aw = {:.3} m/s2{spread}; {:.1} % of the A(8)/aren \
             energy, {:.1} % of the VDV dose",
            p.name,
            p.duration_s / 3600.0,
            super::common::road_words(p.gd_n0_m3),
            p.speed_m_s,
            if p.set.is_empty() {
                String::new()
            } else {
                format!(" [{}]", p.set.join(", "))
            },
            p.aw_m_s2,
            100.0 * p.energy_share,
            100.0 * p.dose_share,
        );
    }
    println!("Daily exposure, z axis only (VDV: {}):", r.vdv_method);
    super::exposure::print_daily(&r.daily);
    match (&r.day_spread, &r.spread_unavailable) {
        (Some(d), _) => println!(
            "  over roads (one drive of each period's measure): A(8) = aren 5 % .. 95 %: {:.3} .. \
             {:.3} m/s2; probability above EU action {:.3}, EU limit {:.3}, NHO-09 action {:.3}, \
             NHO-09 limit {:.3}",
            d.a8_p05_m_s2,
            d.a8_p95_m_s2,
            d.p_eu_a8_above_action,
            d.p_eu_a8_above_limit,
            d.p_nho09_aren_above_action,
            d.p_nho09_aren_above_limit
        ),
        (None, why) => println!(
            "  spread over roads not computed: {}",
            why.as_deref().unwrap_or("-")
        ),
    }
    let t = &r.three_axis;
    println!("Three axes at the seat surface (x, y: Wd, k = 1.4; z: Wk, k = 1):");
    super::seat_axes::print_rules([&t.eu_a8, &t.eu_vdv, &t.nho09_aren, &t.nho09_vdvr]);
    println!("  Not in the model: {}.", t.not_modelled);
}
