//! One sample of the uncertain keys → the running-in schedule on one variant → per step the
//! brake torque, top-ring wear and coolant temperature (docs/calibrate.md, "Uncertainty
//! bands"). The configuration is built as `ringlab calibrate` builds it ([`RunModel`]).

use crate::calibrate::model::{fnv1a, RunModel};
use rayon::prelude::*;
use ringlab_core::study::runin::RunOptions;
use ringlab_core::study::Study;
use ringlab_doe::calibrate::Model;
use std::collections::BTreeMap;
use std::sync::atomic::{AtomicUsize, Ordering};

/// The outputs of one step, in the order they are kept per step: column, plot stem, what, unit.
pub const CHANNELS: [(&str, &str, &str, &str); 3] = [("brake_torque_Nm", "band_torque", "brake torque", "Nm"), ("top_wear_um", "band_top_wear", "top-ring wear", "um"), ("coolant_degC", "band_coolant", "coolant temperature", "degC")];

pub struct SampleModel {
    /// Its `wanted` is unused: every step's three outputs are returned.
    pub run: RunModel,
    pub total: usize,
    pub done: AtomicUsize,
}

impl SampleModel {
    pub fn eval(&self, x: &[f64]) -> Result<Vec<f64>, String> {
        let cfg = self.run.config(x)?;
        let opts = RunOptions { schedule: self.run.schedule.clone(), variants: vec![self.run.variant.clone()], measured: None, resume: BTreeMap::new(), observer: None };
        let runs = ringlab_core::study::runin::RunStudy.run(&cfg, &opts).map_err(|e| e.to_string())?;
        let s = &runs.first().ok_or("the study returned no variant")?.state;
        if s.steps.len() != self.run.schedule.steps.len() {
            return Err(format!("the run ended after {} of {} steps", s.steps.len(), self.run.schedule.steps.len()));
        }
        Ok(s.steps.iter().flat_map(|r| [r.brake_torque_nm, r.top_wear_um, r.coolant_degc]).collect())
    }

    /// Evaluations are kept under this hash of what they depend on.
    pub fn fingerprint(&self) -> Result<u64, String> {
        Ok(fnv1a(format!("{:016x} uncertain {:?}", self.run.fingerprint()?, CHANNELS.map(|c| c.0)).as_bytes()))
    }
}

impl Model for SampleModel {
    fn eval_batch(&self, points: &[Vec<f64>]) -> Vec<Result<Vec<f64>, String>> {
        // each run is deterministic and collected in point order: the thread count changes
        // only the order of the progress lines
        points
            .par_iter()
            .map(|p| {
                let r = self.eval(p);
                let n = self.done.fetch_add(1, Ordering::SeqCst) + 1;
                crate::errln!("  run {n}/{} {}", self.total, if r.is_ok() { "done" } else { "failed" });
                r
            })
            .collect()
    }
}
