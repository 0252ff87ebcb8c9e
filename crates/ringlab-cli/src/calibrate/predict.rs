//! `--predict`: another variant run with the fitted values, its band from the parameter
//! covariance propagated through the Jacobian of its outputs (linearised), and its error
//! against its own log when one is given (docs/calibrate.md, "Hold-out prediction").

use super::measured::{Channel, StepObservation};
use super::model::{DirStore, RunModel};
use crate::error::CliError;
use ringlab_doe::calibrate::{fd, propagate, Cached, FitResult, Model, Parameter};

/// One predicted output.
#[derive(Debug, Clone, serde::Serialize)]
pub struct PredRow {
    pub step: usize,
    pub channel: Channel,
    pub predicted: f64,
    /// Standard deviation of the prediction from the parameter covariance.
    pub band_sd: f64,
    pub measured: Option<f64>,
    pub sigma: Option<f64>,
    /// predicted − measured.
    pub error: Option<f64>,
}

#[derive(Debug, Clone, serde::Serialize)]
pub struct Prediction {
    pub variant: String,
    pub rows: Vec<PredRow>,
}

impl Prediction {
    /// RMS error and the share of measured values inside the ±2σ band, per channel.
    pub fn scores(&self, ch: Channel) -> Option<(f64, f64, usize)> {
        let e: Vec<(f64, f64)> = self.rows.iter().filter(|r| r.channel == ch).filter_map(|r| r.error.map(|e| (e, r.band_sd))).collect();
        if e.is_empty() {
            return None;
        }
        let rms = (e.iter().map(|(x, _)| x * x).sum::<f64>() / e.len() as f64).sqrt();
        let inside = e.iter().filter(|(x, sd)| x.abs() <= 2.0 * sd).count() as f64 / e.len() as f64;
        Some((rms, inside, e.len()))
    }
}

pub fn predict(model: &RunModel, store: &DirStore, fit: &FitResult, params: &[Parameter], obs: Option<&[StepObservation]>, rel_step: f64) -> Result<Prediction, CliError> {
    let lo: Vec<f64> = params.iter().map(|p| p.lo).collect();
    let hi: Vec<f64> = params.iter().map(|p| p.hi).collect();
    let fdp = fd::points(&fit.x, &lo, &hi, rel_step);
    let mut pts = vec![fit.x.clone()];
    pts.extend(fdp.iter().cloned());
    let cached = Cached { model, store };
    let res: Vec<Vec<f64>> = cached.eval_batch(&pts).into_iter().collect::<Result<_, _>>().map_err(|e| CliError::msg(format!("--predict {}: {e}", model.variant.0)))?;
    let j = fd::assemble(&fit.x, &res[0], &fdp, &res[1..]);
    let sd = propagate(&j, &fit.covariance);
    let rows = model
        .wanted
        .iter()
        .enumerate()
        .map(|(i, &(step, channel))| {
            let m = obs.and_then(|o| o.get(i));
            PredRow { step, channel, predicted: res[0][i], band_sd: sd[i], measured: m.map(|o| o.obs.value), sigma: m.map(|o| o.obs.sigma), error: m.map(|o| res[0][i] - o.obs.value) }
        })
        .collect();
    Ok(Prediction { variant: model.variant.0.clone(), rows })
}
