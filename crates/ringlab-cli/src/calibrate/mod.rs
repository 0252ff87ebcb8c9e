//! `ringlab calibrate`: fit configuration coefficients to a dynamometer log by weighted
//! least squares, with standard errors, correlations, residuals, a fitted configuration
//! and, with `--predict`, the prediction of another build with its band
//! (docs/calibrate.md). The algorithm is `ringlab_doe::calibrate` (model-free); this module
//! reads the inputs, builds the model ([`model::RunModel`]) and writes the folder.

pub mod keys;
pub mod measured;
pub mod model;
mod outputs;
mod predict;
pub mod synthetic;

use crate::commands::run::{load_schedule, parse_variants};
use crate::error::CliError;
use crate::flags::FlagError;
use crate::input::{InputArgs, OutArgs};
use clap::Args;
use measured::{Channel, Weighting};
use model::{DirStore, RunModel};
use ringlab_common::{Existing, OutputDir};
use ringlab_doe::calibrate::{fit, Cached, FitOptions, Observation, Parameter, SigmaScale};
use std::path::PathBuf;

/// `--scale`: how the parameter covariance is scaled.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ScaleArg {
    /// By the residual variance χ²/(n − p): the measured spreads set relative weights only
    Residual,
    /// Not at all: the measured spreads are taken as the true scatter of each step mean
    Absolute,
}

#[derive(Debug, Clone, Args)]
pub struct CalibrateArgs {
    #[command(flatten)]
    pub input: InputArgs,
    /// Dynamometer log of the fitted variant (CSV with a step column and torque_Nm /
    /// coolant_degC columns; several samples per step give the weights)
    #[arg(long, value_name = "FILE")]
    pub measured: PathBuf,
    /// Keys to fit, comma-separated, each a dotted configuration path with optional bounds
    /// in the unit the configuration writes it in: KEY[:LO:HI] (without bounds: a decade
    /// either side of the configured value)
    #[arg(long, value_name = "KEY[:LO:HI],...", value_delimiter = ',', required = true)]
    pub fit: Vec<String>,
    /// The variant the log was measured on (a build by name or alias, as `run --variants`)
    #[arg(long, value_name = "NAME", default_value = "coated")]
    pub variant: String,
    /// Predict another variant with the fitted values, with its band from the parameter
    /// covariance
    #[arg(long, value_name = "NAME")]
    pub predict: Option<String>,
    /// Dynamometer log of the predicted variant, to report the prediction error
    #[arg(long, value_name = "FILE", requires = "predict")]
    pub predict_measured: Option<PathBuf>,
    /// Schedule: a built-in name (ktm520) or a .toml / .csv file
    #[arg(long, value_name = "FILE|NAME", default_value = "ktm520")]
    pub schedule: String,
    /// Column of the measured logs that names the step [default: step]
    #[arg(long, value_name = "NAME")]
    pub step_column: Option<String>,
    /// Set a configuration key before fitting, KEY=VALUE (repeatable), e.g.
    /// numerics.resolution_deg=4 for a coarse, fast calibration
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Weight of a step mean: 1/σ² with σ the standard error of the mean (sem) or the
    /// standard deviation of the samples (std)
    #[arg(long, value_enum, default_value = "sem")]
    pub weights: Weighting,
    /// How the covariance of the fitted values is scaled
    #[arg(long, value_enum, default_value = "residual")]
    pub scale: ScaleArg,
    /// Most Levenberg–Marquardt iterations
    #[arg(long, value_name = "N", default_value = "20", value_parser = crate::flags::count_in(1, 200))]
    pub max_iterations: usize,
    /// Output folder [default: ringlab-calibrate, or ringlab-calibrate-2, -3 …]
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Continue an interrupted calibration in its folder: evaluations already saved there are
    /// not run again
    #[arg(long, conflicts_with = "force")]
    pub resume: bool,
    #[command(flatten)]
    pub flags: OutArgs,
}

/// The `--set` overrides of the coarse, fast resolution used by the worked example and the
/// tests (docs/calibrate.md, "Resolution"): a 4 deg cycle grid, 5 deg in the running-in
/// cycles, one or two wear updates per step.
pub const COARSE: [&str; 4] = ["numerics.resolution_deg=4", "runin.resolution_deg=5", "runin.min_updates_per_step=1", "runin.max_updates_per_step=2"];

/// The resolved configuration with the `--set` overrides, checked.
pub fn base_config(input: &InputArgs, set: &[String]) -> Result<toml::Value, CliError> {
    let cfg = input.load_for_models()?;
    let mut base: toml::Value = toml::from_str(&cfg.to_toml_string()?).map_err(|e| CliError::msg(format!("the resolved configuration does not read back: {e}")))?;
    for s in set {
        keys::apply_set(s, &mut base)?;
    }
    if !set.is_empty() {
        let text = toml::to_string(&base).map_err(|e| CliError::msg(e.to_string()))?;
        ringlab_core::Config::from_toml_str(&text, "the configuration with --set").map_err(|e| FlagError::new("--set", set.join(" "), e.to_string()))?;
    }
    Ok(base)
}

pub fn variant(flag: &str, name: &str, base: &toml::Value) -> Result<(String, ringlab_core::study::runin::Variant), CliError> {
    let (n, v) = parse_variants(&[name.to_string()]).map_err(|e| CliError::msg(e.to_string().replace("--variants", flag)))?.remove(0);
    let cfg = ringlab_core::Config::from_toml_str(&toml::to_string(base).map_err(|e| CliError::msg(e.to_string()))?, "configuration")?;
    v.configure(&cfg).map_err(|e| FlagError::new(flag, name, e.to_string()))?;
    Ok((n, v))
}

/// A folder of evaluations for `model` inside `out`.
fn store(out: &OutputDir, model: &RunModel) -> Result<DirStore, CliError> {
    let fp = model.fingerprint().map_err(CliError::msg)?;
    let dir = out.subdir("evaluations")?.subdir(&format!("{}-{fp:016x}", model.variant.0))?;
    Ok(DirStore { dir })
}

pub fn run(a: &CalibrateArgs) -> Result<(), CliError> {
    let base = base_config(&a.input, &a.set)?;
    let schedule = load_schedule(&a.schedule)?;
    let fitted_variant = variant("--variant", &a.variant, &base)?;
    let predicted_variant = a.predict.as_deref().map(|p| variant("--predict", p, &base)).transpose()?;
    let keys: Vec<keys::FitKey> = a.fit.iter().filter(|s| !s.trim().is_empty()).map(|s| keys::parse_fit(s, &base)).collect::<Result<_, _>>()?;
    if let Some(k) = keys.iter().enumerate().find(|(i, k)| keys[..*i].iter().any(|o| o.path == k.path)) {
        return Err(FlagError::new("--fit", &k.1.path, "listed twice").into());
    }
    let observations = measured::read("--measured", &a.measured, a.step_column.as_deref(), schedule.steps.len(), a.weights)?;
    if observations.len() < keys.len() {
        return Err(FlagError::new("--fit", a.fit.join(","), format!("{} keys cannot be fitted to {} measured step values", keys.len(), observations.len())).into());
    }
    let predict_obs = match &a.predict_measured {
        Some(p) => Some(measured::read("--predict-measured", p, a.step_column.as_deref(), schedule.steps.len(), a.weights)?),
        None => None,
    };
    let existing = if a.resume { Existing::Resume } else if a.flags.force { Existing::Overwrite } else { Existing::Refuse };
    let out = OutputDir::claim(crate::out_folder::resolve(a.out.as_deref(), "ringlab-calibrate", a.flags.force, a.resume), existing)?;

    let model = RunModel { base: base.clone(), keys: keys.clone(), schedule: schedule.clone(), variant: fitted_variant, wanted: observations.iter().map(|o| (o.step, o.channel)).collect() };
    let dstore = store(&out, &model)?;
    let cached = Cached { model: &model, store: &dstore };
    let params: Vec<Parameter> = keys.iter().map(|k| Parameter { name: k.path.clone(), start: k.start, lo: k.lo, hi: k.hi }).collect();
    let obs: Vec<Observation> = observations.iter().map(|o| o.obs.clone()).collect();
    let opts = FitOptions {
        max_iterations: a.max_iterations,
        sigma_scale: match a.scale {
            ScaleArg::Residual => SigmaScale::Residual,
            ScaleArg::Absolute => SigmaScale::Absolute,
        },
        ..FitOptions::default()
    };
    crate::errln!("calibrate: {} keys to {} measured values of `{}` ({} steps); each iteration runs the schedule {} times", keys.len(), obs.len(), model.variant.0, schedule.steps.len(), keys.len() + 2);
    let show = |x: &[f64]| keys.iter().zip(x).map(|(k, v)| format!("{} = {}", k.path, k.show(ringlab_common::units::round_sig(*v, 6)))).collect::<Vec<_>>().join(", ");
    let progress = |it: &ringlab_doe::calibrate::lm::Iteration| {
        crate::errln!("  iteration {:>2}: chi2 = {:.6}, lambda = {:.1e}, {} evaluations: {}", it.iteration, it.chi2, it.lambda, it.evaluations, show(&it.x));
    };
    let result = fit(&cached, &params, &obs, &opts, &progress).map_err(|e| CliError::msg(format!("calibrate: {e}")))?;
    crate::errln!("  stopped: {:?} after {} iterations", result.stop, result.iterations);

    let prediction = match &predicted_variant {
        Some(v) => {
            let wanted: Vec<(usize, Channel)> = match &predict_obs {
                Some(po) => po.iter().map(|o| (o.step, o.channel)).collect(),
                None => (1..=schedule.steps.len()).flat_map(|s| [(s, Channel::Torque), (s, Channel::Coolant)]).collect(),
            };
            let pmodel = RunModel { base: base.clone(), keys: keys.clone(), schedule: schedule.clone(), variant: v.clone(), wanted };
            let pstore = store(&out, &pmodel)?;
            crate::errln!("calibrate: predicting `{}` with the fitted values ({} runs)", v.0, keys.len() + 1);
            Some(predict::predict(&pmodel, &pstore, &result, &params, predict_obs.as_deref(), opts.rel_step)?)
        }
        None => None,
    };
    let ctx = outputs::Context { args: a, keys: &keys, observations: &observations, base: &base, schedule: &schedule, variant: &model.variant.0 };
    let summary = outputs::write_all(&out, &ctx, &result, prediction.as_ref())?;
    out.complete()?;
    if a.flags.json {
        crate::outln!("{}", serde_json::to_string_pretty(&summary)?)?;
    } else {
        crate::out!("{}", outputs::text(&ctx, &result, prediction.as_ref()))?;
        crate::outln!("results in {}", out.path().display())?;
    }
    Ok(())
}
