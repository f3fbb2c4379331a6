//! ISO 2631-1 whole-body vibration: frequency weighting, aw / MTVV / VDV / crest factor, and the
//! daily exposure verdicts of EU 2002/44/EC and NHO-09 (the basis of the paper's section 3.3).
//!
//! Everything runs online, one sample at a time, so the simulator and the FMU can report comfort
//! metrics while integrating: [`WeightingFilter`] (Wk, Wd or Wf, a biquad cascade designed from the
//! Annex A analogue definition) feeds a [`VibrationMeter`]; [`SeatComfort`] bundles Wk and a meter
//! for the driver's seat (q1). [`exposure`] turns measured periods into a working-day verdict.

pub mod analog;
mod biquad;
pub mod exposure;
mod filter;
mod live;
mod meter;
mod weighting;

pub use filter::{WeightingFilter, MAX_SAMPLE_RATE_HZ, MIN_SAMPLE_RATE_HZ};
pub use live::{ComfortMetrics, LiveMeter, SampleClock};
pub use meter::{
    BasicMethodFlags, VibrationMeter, CREST_FACTOR_LIMIT, MTVV_RATIO_LIMIT, RUNNING_RMS_TAU_S,
    VDV_RATIO_LIMIT,
};
pub use weighting::Weighting;

use crate::snapshot::{Snapshot, SnapshotError};

/// A comfort computation that cannot be set up (e.g. an unusable sample rate).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ComfortError {
    message: String,
}

impl ComfortError {
    pub(crate) fn new(message: String) -> Self {
        ComfortError { message }
    }
}

impl std::fmt::Display for ComfortError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for ComfortError {}

/// Vertical seat comfort of a seated person: the Wk filter followed by a meter (axis factor
/// kz = 1, so the weighted value is also the health value arep).
#[derive(Clone, Debug)]
pub struct SeatComfort {
    filter: WeightingFilter,
    meter: VibrationMeter,
}

impl SeatComfort {
    /// Wk filter and meter at `sample_rate_hz` (see [`WeightingFilter::new`] for the range).
    pub fn new(sample_rate_hz: f64) -> Result<Self, ComfortError> {
        Ok(SeatComfort {
            filter: WeightingFilter::new(Weighting::Wk, sample_rate_hz)?,
            meter: VibrationMeter::new(1.0 / sample_rate_hz),
        })
    }

    /// Weights one raw seat acceleration sample (m/s2), records it and returns the weighted value.
    pub fn push(&mut self, raw_acc: f64) -> f64 {
        let aw = exposure::K_Z * self.filter.process(raw_acc);
        self.meter.push(aw);
        aw
    }

    /// The metrics so far.
    pub fn meter(&self) -> &VibrationMeter {
        &self.meter
    }

    /// The measurement so far as one exposure period of `exposure_s` seconds (kz = 1). Four
    /// identical 1 h periods (the paper's day) give the same aren and VDVR as one of 4 h.
    pub fn period(&self, name: &str, exposure_s: f64) -> exposure::Period {
        exposure::Period::from_meter(name, &self.meter, exposure::K_Z, exposure_s)
    }

    /// The Wk filter.
    pub fn filter(&self) -> &WeightingFilter {
        &self.filter
    }

    /// Restarts the metrics but keeps the filter running, e.g. to discard the start-up transient.
    pub fn reset_meter(&mut self) {
        self.meter.reset();
    }

    /// Clears filter and metrics.
    pub fn reset(&mut self) {
        self.filter.reset();
        self.meter.reset();
    }
}

impl Snapshot for SeatComfort {
    fn save(&self, out: &mut Vec<f64>) {
        self.filter.save(out);
        self.meter.save(out);
    }

    fn load(&mut self, input: &mut &[f64]) -> Result<(), SnapshotError> {
        // Load into copies so that a failure in the meter leaves the filter unchanged too.
        let mut filter = self.filter.clone();
        let mut meter = self.meter.clone();
        filter.load(input)?;
        meter.load(input)?;
        self.filter = filter;
        self.meter = meter;
        Ok(())
    }
}
