//! The running-in study as a calibration [`Model`]: the fitted keys set in the configuration,
//! the schedule run on one variant, the measured steps' torque and coolant out; and the
//! folder of evaluations that makes a calibration resumable (docs/calibrate.md).

use super::keys::{with_values, FitKey};
use super::measured::Channel;
use ringlab_core::schedule::Schedule;
use ringlab_core::study::runin::{RunOptions, RunStudy, Variant};
use ringlab_core::study::Study;
use ringlab_core::Config;
use ringlab_doe::calibrate::{EvalStore, Model};
use rayon::prelude::*;
use std::collections::BTreeMap;

/// One variant over the schedule; outputs in the order of `wanted` (step 1-based, channel).
pub struct RunModel {
    pub base: toml::Value,
    pub keys: Vec<FitKey>,
    pub schedule: Schedule,
    pub variant: (String, Variant),
    pub wanted: Vec<(usize, Channel)>,
}

impl RunModel {
    pub fn config(&self, x: &[f64]) -> Result<Config, String> {
        let v = with_values(&self.base, &self.keys, x)?;
        let text = toml::to_string(&v).map_err(|e| e.to_string())?;
        Config::from_toml_str(&text, "calibration point").map_err(|e| e.to_string())
    }

    pub fn eval(&self, x: &[f64]) -> Result<Vec<f64>, String> {
        let cfg = self.config(x)?;
        let opts = RunOptions { schedule: self.schedule.clone(), variants: vec![self.variant.clone()], measured: None, resume: BTreeMap::new(), observer: None };
        let runs = RunStudy.run(&cfg, &opts).map_err(|e| e.to_string())?;
        let s = &runs.first().ok_or("the study returned no variant")?.state;
        self.wanted
            .iter()
            .map(|&(step, ch)| {
                let r = s.steps.get(step - 1).ok_or_else(|| format!("the run has no step {step}"))?;
                Ok(match ch {
                    Channel::Torque => r.brake_torque_nm,
                    Channel::Coolant => r.coolant_degc,
                })
            })
            .collect()
    }

    /// What the evaluations depend on, hashed: a folder of evaluations is reused only by a
    /// calibration of the same configuration, schedule, variant, keys and outputs.
    pub fn fingerprint(&self) -> Result<u64, String> {
        let text = format!(
            "{}\n{}\n{}\n{:?}\n{:?}",
            toml::to_string(&self.base).map_err(|e| e.to_string())?,
            toml::to_string(&self.schedule).map_err(|e| e.to_string())?,
            self.variant.0,
            self.keys.iter().map(|k| (&k.path, &k.unit, k.string_value)).collect::<Vec<_>>(),
            self.wanted
        );
        Ok(fnv1a(text.as_bytes()))
    }
}

impl Model for RunModel {
    fn eval_batch(&self, points: &[Vec<f64>]) -> Vec<Result<Vec<f64>, String>> {
        // each run is deterministic and the results are collected in point order
        points.par_iter().map(|p| self.eval(p)).collect()
    }
}

/// FNV-1a, 64 bit: a stable hash (std's hasher may change between releases).
pub fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, b| (h ^ u64::from(*b)).wrapping_mul(0x0000_0100_0000_01b3))
}

/// Evaluations as one JSON file each (`KEYHASH.json` holding the key and the outputs),
/// written atomically as soon as they are done.
pub struct DirStore {
    /// Under the calibration folder's claim: the evaluations enter its manifest.
    pub dir: ringlab_common::OutputDir,
}

#[derive(serde::Serialize, serde::Deserialize)]
struct Saved {
    key: String,
    outputs: Vec<f64>,
}

impl DirStore {
    fn name(key: &str) -> String {
        format!("{:016x}.json", fnv1a(key.as_bytes()))
    }
}

impl EvalStore for DirStore {
    fn get(&self, key: &str) -> Option<Vec<f64>> {
        let text = std::fs::read_to_string(self.dir.path().join(Self::name(key))).ok()?;
        // a file of another key (a hash collision) or a damaged one is a miss
        let s: Saved = serde_json::from_str(&text).ok()?;
        (s.key == key).then_some(s.outputs)
    }

    fn put(&self, key: &str, outputs: &[f64]) -> Result<(), String> {
        if outputs.iter().any(|v| !v.is_finite()) {
            return Err(format!("the model gave a non-finite output {outputs:?}"));
        }
        let text = serde_json::to_string(&Saved { key: key.to_string(), outputs: outputs.to_vec() }).map_err(|e| e.to_string())?;
        self.dir.write_bytes(&Self::name(key), text.as_bytes()).map(|_| ()).map_err(|e| e.to_string())
    }
}
