//! Synthetic dynamometer logs made by ringlab itself: the study's step values with
//! independent normal scatter of a known size, for the identifiability tests and the worked
//! example of docs/calibrate.md (such a log says it is synthetic in its header).

use super::measured::Channel;
use super::model::RunModel;
use ringlab_doe::rng::SplitMix64;

/// What to scatter: samples per step, the sample spacing and the standard deviation of a
/// torque (Nm) and a coolant (K) sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scatter {
    pub samples_per_step: usize,
    pub every_s: f64,
    pub torque_sd: f64,
    pub coolant_sd: f64,
    pub seed: u64,
}

/// A log of `model`'s variant at `x` (the model must want torque and coolant of every step,
/// in the order [`RunModel::all_steps`] gives). `header` lines are written as `#` comments.
pub fn dyno_log(model: &RunModel, x: &[f64], s: &Scatter, header: &[String]) -> Result<String, String> {
    let f = model.eval(x)?;
    let mut rng = SplitMix64::new(s.seed);
    let mut out: String = header.iter().map(|h| format!("# {h}\n")).collect();
    out.push_str("time_s,step,rpm,throttle,torque_Nm,coolant_degC\n");
    let mut t = 0.0;
    for (k, step) in model.schedule.steps.iter().enumerate() {
        let value = |ch: Channel| model.wanted.iter().position(|w| *w == (k + 1, ch)).map(|i| f[i]).ok_or_else(|| format!("the model gives no {} of step {}", ch.name(), k + 1));
        let (tq, cl) = (value(Channel::Torque)?, value(Channel::Coolant)?);
        for _ in 0..s.samples_per_step {
            t += s.every_s;
            let a = tq + s.torque_sd * rng.normal();
            let b = cl + s.coolant_sd * rng.normal();
            out.push_str(&format!("{t},{},{},{},{a:.4},{b:.4}\n", k + 1, step.rpm, step.throttle));
        }
    }
    Ok(out)
}

impl RunModel {
    /// Torque and coolant of every step of the schedule.
    pub fn all_steps(n_steps: usize) -> Vec<(usize, Channel)> {
        (1..=n_steps).flat_map(|s| [(s, Channel::Torque), (s, Channel::Coolant)]).collect()
    }
}
