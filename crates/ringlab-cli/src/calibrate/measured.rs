//! The observations of a calibration from a dynamometer log: per step, the mean brake
//! torque and coolant temperature with the standard deviation that weights them
//! (docs/calibrate.md, "Weights").

use crate::error::CliError;
use crate::flags::FlagError;
use ringlab_doe::calibrate::Observation;
use std::path::Path;

/// Which spread of a step's samples weights its mean.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Weighting {
    /// σ = s/√n, the standard error of the step mean (samples taken as independent).
    Sem,
    /// σ = s, the standard deviation of the samples in the step.
    Std,
}

/// The two channels a calibration compares.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Channel {
    Torque,
    Coolant,
}

impl Channel {
    pub fn name(self) -> &'static str {
        match self {
            Channel::Torque => "brake_torque_Nm",
            Channel::Coolant => "coolant_degC",
        }
    }
    pub fn unit(self) -> &'static str {
        match self {
            Channel::Torque => "Nm",
            Channel::Coolant => "degC",
        }
    }
}

/// One observation: the step (1-based), the channel, and its value with σ.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct StepObservation {
    pub step: usize,
    pub channel: Channel,
    pub samples: usize,
    pub std: f64,
    pub obs: Observation,
}

/// Mean, sample standard deviation and count of the values of each step, steps in order of
/// first appearance.
fn per_step(steps: &[String], order: &[String], values: &[f64]) -> Vec<(f64, f64, usize)> {
    order
        .iter()
        .map(|s| {
            let v: Vec<f64> = steps.iter().zip(values).filter(|(l, x)| *l == s && x.is_finite()).map(|(_, x)| *x).collect();
            let n = v.len();
            let mean = v.iter().sum::<f64>() / n.max(1) as f64;
            let var = if n > 1 { v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64 } else { f64::NAN };
            (mean, var.sqrt(), n)
        })
        .collect()
}

/// Read the observations of `path` for a schedule of `n_steps` steps (steps matched in
/// order, as `ringlab run --measured` does). `flag` names the flag in messages.
pub fn read(flag: &str, path: &Path, step_column: Option<&str>, n_steps: usize, weighting: Weighting) -> Result<Vec<StepObservation>, CliError> {
    let text = crate::files::read_text_lossy(path)?;
    let log = ringlab_metrology::dyno::parse_dyno_log(&text, path, Some(step_column.unwrap_or("step")), None)?;
    let order = log.step_order();
    let mut out = Vec::new();
    for (channel, data) in [(Channel::Torque, log.torque_Nm()), (Channel::Coolant, log.coolant_degC())] {
        let Some((_, values)) = data else { continue };
        for (i, (mean, std, n)) in per_step(&log.steps, &order, &values).into_iter().enumerate().take(n_steps) {
            let sigma = match weighting {
                Weighting::Sem => std / (n as f64).sqrt(),
                Weighting::Std => std,
            };
            if !(sigma.is_finite() && sigma > 0.0) {
                return Err(FlagError::new(flag, path.display(), format!("step {} ({}) has {n} sample(s) of {} with spread {std}: a weight needs at least 2 samples that differ", i + 1, order[i], channel.name())).into());
            }
            out.push(StepObservation { step: i + 1, channel, samples: n, std, obs: Observation { name: format!("step {} {}", i + 1, channel.name()), value: mean, sigma } });
        }
    }
    if out.is_empty() {
        return Err(FlagError::new(flag, path.display(), "no torque (torque_Nm) or coolant (coolant_degC) column").into());
    }
    if order.len() != n_steps {
        crate::errln!("warning: {flag} `{}` has {} steps, the schedule {}: steps are matched in order", path.display(), order.len(), n_steps);
    }
    Ok(out)
}
