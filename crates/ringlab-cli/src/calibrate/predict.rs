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

impl PredRow {
    /// √(band² + σ²): the spread of predicted − measured.
    pub fn total_sd(&self) -> f64 {
        (self.band_sd.powi(2) + self.sigma.unwrap_or(0.0).powi(2)).sqrt()
    }
}

#[derive(Debug, Clone, Copy, serde::Serialize)]
pub struct Scores {
    pub rms_error: f64,
    pub share_inside_band: f64,
    pub share_inside_total: f64,
    pub steps: usize,
}

#[derive(Debug, Clone, serde::Serialize)]
pub struct Prediction {
    pub variant: String,
    pub rows: Vec<PredRow>,
}

impl Prediction {
    /// Per channel: RMS error, the share of measured step means inside the ±2σ band of the
    /// parameters, the share inside ±2 of the total σ (band and the measured mean's σ
    /// together: what an error should be compared with), and the count.
    pub fn scores(&self, ch: Channel) -> Option<Scores> {
        let e: Vec<&PredRow> = self.rows.iter().filter(|r| r.channel == ch && r.error.is_some()).collect();
        if e.is_empty() {
            return None;
        }
        let n = e.len() as f64;
        let err = |r: &PredRow| r.error.unwrap_or(f64::NAN);
        let rms = (e.iter().map(|r| err(r).powi(2)).sum::<f64>() / n).sqrt();
        let in_band = e.iter().filter(|r| err(r).abs() <= 2.0 * r.band_sd).count() as f64 / n;
        let in_total = e.iter().filter(|r| err(r).abs() <= 2.0 * r.total_sd()).count() as f64 / n;
        Some(Scores { rms_error: rms, share_inside_band: in_band, share_inside_total: in_total, steps: e.len() })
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
