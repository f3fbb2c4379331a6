//! A live ISO 2631-1 meter on its own fixed sample grid, for models whose integration step is not
//! the meter's (the Seat's Runge-Kutta substeps, a host's communication steps).
//!
//! [`LiveMeter`] is the same chain as [`super::SeatComfort`] (optional Wk / Wd / Wf weighting filter,
//! axis factor, [`VibrationMeter`], the daily exposure of [`super::exposure`]) with the weighting
//! and the factor chosen. [`SampleClock`] places its samples at t0 + k / fs (integer k, no
//! drift), whatever steps the caller takes, so the metrics do not depend on how time is split.

use super::exposure::{self, Period};
use super::{ComfortError, VibrationMeter, Weighting, WeightingFilter};
use crate::snapshot::{take, Snapshot, SnapshotError};

/// The metrics a live meter reports (all with the axis factor applied).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ComfortMetrics {
    /// Weighted acceleration at the last sample (m/s2).
    pub a_w: f64,
    /// r.m.s. of the weighted acceleration since the start (ISO 2631-1 eq. 1, m/s2).
    pub aw: f64,
    /// Maximum transient vibration value, 1 s running r.m.s. (eq. 3, m/s2).
    pub mtvv: f64,
    /// Vibration dose value since the start (eq. 5, m/s^1.75).
    pub vdv: f64,
    /// Crest factor max |a_w| / aw (6.2.1); 0 while aw is 0.
    pub crest_factor: f64,
    /// EU A(8) = aw sqrt(T / 8 h) for the exposure duration T (m/s2).
    pub a8: f64,
    /// NHO-09 aren for the exposure duration (m/s2); 0 before the first sample.
    pub aren: f64,
    /// NHO-09 VDVR, the dose extrapolated to the exposure duration (m/s^1.75); 0 before the first
    /// sample.
    pub vdvr: f64,
    /// Motion sickness dose value since the start (ISO 2631-1 9.2.2 eq. 12, m/s^1.5): the clause 9
    /// measure for a Wf-weighted vertical acceleration.
    pub msdv: f64,
}

impl ComfortMetrics {
    /// The first metric (by its FMU output name) that is not finite, if any.
    pub fn first_non_finite(&self) -> Option<&'static str> {
        crate::finite::first([
            ("comfort.a_w", self.a_w),
            ("comfort.aw", self.aw),
            ("comfort.mtvv", self.mtvv),
            ("comfort.vdv", self.vdv),
            ("comfort.crest_factor", self.crest_factor),
            ("comfort.A8", self.a8),
            ("comfort.aren", self.aren),
            ("comfort.vdvr", self.vdvr),
            ("comfort.msdv", self.msdv),
        ])
        .map(|(n, _)| n)
    }
}

/// Weighting, axis factor and meter, fed one raw sample at a time.
#[derive(Clone, Debug)]
pub struct LiveMeter {
    filter: Option<WeightingFilter>,
    k: f64,
    exposure_s: f64,
    meter: VibrationMeter,
    a_w: f64,
}

impl LiveMeter {
    /// A meter at `sample_rate_hz` with `weighting` (`None`: the acceleration as given, already
    /// weighted or band-limited by the caller), axis factor `k` (ISO 2631-1 7.2.3: 1 for z,
    /// 1.4 for x and y seated) and a daily exposure of `exposure_s` seconds for A(8), aren, VDVR.
    pub fn new(
        weighting: Option<Weighting>,
        k: f64,
        sample_rate_hz: f64,
        exposure_s: f64,
    ) -> Result<Self, ComfortError> {
        if !(k.is_finite() && k > 0.0) {
            return Err(ComfortError::new(format!(
                "comfort.k = {k} is invalid: the axis factor must be finite and > 0"
            )));
        }
        if !(exposure_s.is_finite() && exposure_s > 0.0) {
            return Err(ComfortError::new(format!(
                "exposure.duration = {exposure_s} is invalid: must be finite and > 0 s"
            )));
        }
        // The same bounds as the weighting filters', also without one: the running r.m.s. window
        // needs a few samples per second and the grid must be representable.
        if !(sample_rate_hz > super::MIN_SAMPLE_RATE_HZ
            && sample_rate_hz <= super::MAX_SAMPLE_RATE_HZ)
        {
            return Err(ComfortError::new(format!(
                "comfort sample rate {sample_rate_hz} Hz is outside the allowed range ({} Hz, {} Hz]",
                super::MIN_SAMPLE_RATE_HZ,
                super::MAX_SAMPLE_RATE_HZ
            )));
        }
        let filter = weighting
            .map(|w| WeightingFilter::new(w, sample_rate_hz))
            .transpose()?;
        Ok(Self {
            filter,
            k,
            exposure_s,
            meter: VibrationMeter::new(1.0 / sample_rate_hz),
            a_w: 0.0,
        })
    }

    /// Sample spacing (s).
    pub fn dt(&self) -> f64 {
        self.meter.dt()
    }

    /// Weights one raw acceleration sample (m/s2), records it and returns k times the weighted value.
    #[inline]
    pub fn push(&mut self, raw: f64) -> f64 {
        let w = self.filter.as_mut().map_or(raw, |f| f.process(raw));
        self.a_w = self.k * w;
        self.meter.push(self.a_w);
        self.a_w
    }

    /// The meter (weighted, factor applied).
    pub fn meter(&self) -> &VibrationMeter {
        &self.meter
    }

    /// The weighting filter, if the meter has one.
    pub fn filter(&self) -> Option<&WeightingFilter> {
        self.filter.as_ref()
    }

    /// The axis factor k.
    pub fn factor(&self) -> f64 {
        self.k
    }

    /// Everything measured so far.
    pub fn metrics(&self) -> ComfortMetrics {
        let m = &self.meter;
        // The factor is in the samples already: the period takes k = 1.
        let period = [Period::from_meter("run", m, 1.0, self.exposure_s)];
        let measured = m.duration() > 0.0;
        ComfortMetrics {
            a_w: self.a_w,
            aw: m.aw(),
            mtvv: m.mtvv(),
            vdv: m.vdv(),
            crest_factor: m.crest_factor(),
            a8: exposure::a8(m.aw(), self.exposure_s),
            aren: if measured {
                exposure::aren(&period)
            } else {
                0.0
            },
            vdvr: if measured {
                exposure::vdvr(&period)
            } else {
                0.0
            },
            msdv: m.msdv(),
        }
    }

    /// Clears filter and metrics (a new measurement).
    pub fn reset(&mut self) {
        if let Some(f) = self.filter.as_mut() {
            f.reset();
        }
        self.meter.reset();
        self.a_w = 0.0;
    }
}

impl Snapshot for LiveMeter {
    fn save(&self, out: &mut Vec<f64>) {
        out.push(self.a_w);
        if let Some(f) = &self.filter {
            f.save(out);
        }
        self.meter.save(out);
    }

    fn load(&mut self, input: &mut &[f64]) -> Result<(), SnapshotError> {
        let mut copy = self.clone();
        let a = take(input, 1, "live meter")?[0];
        if !a.is_finite() {
            return Err(SnapshotError(format!(
                "live meter: weighted value {a} is not finite"
            )));
        }
        copy.a_w = a;
        if let Some(f) = copy.filter.as_mut() {
            f.load(input)?;
        }
        copy.meter.load(input)?;
        *self = copy;
        Ok(())
    }
}

/// Sample instants t0 + k dt, k = 1, 2, ... (integer count: no drift over long runs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SampleClock {
    t0: f64,
    dt: f64,
    /// Samples taken so far.
    k: u64,
}

impl SampleClock {
    /// Samples every `dt` seconds after `t0`.
    pub fn new(t0: f64, dt: f64) -> Self {
        Self { t0, dt, k: 0 }
    }

    /// The next sample instant not taken yet.
    pub fn next_time(&self) -> f64 {
        self.t0 + (self.k + 1) as f64 * self.dt
    }

    /// Whether the next sample falls at or before `t` (within 1e-9 of a sample, for rounding
    /// of host times such as 0.1 + 0.2).
    pub fn due(&self, t: f64) -> bool {
        self.next_time() <= t + 1e-9 * self.dt
    }

    /// Marks the next sample as taken.
    pub fn tick(&mut self) {
        self.k += 1;
    }

    /// Restarts at `t0`.
    pub fn reset(&mut self, t0: f64) {
        self.t0 = t0;
        self.k = 0;
    }

    /// Snapshot values: t0, samples taken.
    pub fn to_array(self) -> [f64; 2] {
        [self.t0, self.k as f64]
    }

    /// Inverse of [`Self::to_array`] with this clock's spacing; `None` for invalid values.
    pub fn with_array(self, v: &[f64]) -> Option<Self> {
        (v[0].is_finite() && v[1] >= 0.0 && v[1].fract() == 0.0 && v[1] < 2f64.powi(53)).then(
            || Self {
                t0: v[0],
                dt: self.dt,
                k: v[1] as u64,
            },
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// With Wk and k = 1 the live meter is exactly the seat meter.
    #[test]
    fn wk_with_unit_factor_is_the_seat_comfort_chain() {
        let mut a = LiveMeter::new(Some(Weighting::Wk), 1.0, 1000.0, 14400.0).unwrap();
        let mut b = super::super::SeatComfort::new(1000.0).unwrap();
        for i in 0..3000 {
            let x = (i as f64 * 0.033).sin() + 0.3 * (i as f64 * 0.0071).cos();
            assert_eq!(a.push(x).to_bits(), b.push(x).to_bits());
        }
        let m = a.metrics();
        assert_eq!(m.aw, b.meter().aw());
        assert_eq!(m.vdv, b.meter().vdv());
        let p = [b.period("p", 14400.0)];
        assert_eq!(m.aren, exposure::aren(&p));
        assert_eq!(m.vdvr, exposure::vdvr(&p));
    }

    /// MSDV = (sum a^2 dt)^(1/2) (ISO 2631-1 eq. 12): a constant 2 m/s2 for 3 s gives 2 sqrt 3,
    /// which is aw sqrt(T).
    #[test]
    fn msdv_is_the_square_root_of_the_energy_dose() {
        let mut a = LiveMeter::new(None, 1.0, 1000.0, 3600.0).unwrap();
        for _ in 0..3000 {
            a.push(2.0);
        }
        let m = a.metrics();
        assert!((m.msdv - 2.0 * 3f64.sqrt()).abs() < 1e-12, "{}", m.msdv);
        assert!((m.msdv - m.aw * 3f64.sqrt()).abs() < 1e-12);
        assert_eq!(
            LiveMeter::new(None, 1.0, 1000.0, 1.0)
                .unwrap()
                .metrics()
                .msdv,
            0.0
        );
    }

    /// The axis factor scales every metric linearly (VDV too: it is a fourth root of a fourth power).
    #[test]
    fn axis_factor_scales_the_metrics() {
        let mut a = LiveMeter::new(Some(Weighting::Wd), 1.0, 1000.0, 3600.0).unwrap();
        let mut b = LiveMeter::new(Some(Weighting::Wd), 1.4, 1000.0, 3600.0).unwrap();
        for i in 0..2000 {
            let x = (i as f64 * 0.02).sin();
            a.push(x);
            b.push(x);
        }
        let (ma, mb) = (a.metrics(), b.metrics());
        for (x, y) in [
            (ma.aw, mb.aw),
            (ma.vdv, mb.vdv),
            (ma.aren, mb.aren),
            (ma.vdvr, mb.vdvr),
        ] {
            assert!((y - 1.4 * x).abs() < 1e-12 * y, "{x} {y}");
        }
        assert!(LiveMeter::new(None, 0.0, 1000.0, 1.0).is_err());
        assert!(LiveMeter::new(None, 1.0, 100.0, 1.0).is_err());
    }
}
