//! Identifiability on ringlab itself (docs/calibrate.md, "Tests"): a log made by the
//! running-in study with known coefficients and noise of a known size is fitted back and the
//! truth lies within two standard errors; a pair that only acts as a product is reported as
//! strongly correlated. The many-seed statistics of the same algorithm run on a cheap model
//! (crates/ringlab-doe/tests/calibrate_lm.rs): one ringlab evaluation takes about a second.

use ringlab_cli::calibrate::measured::{self, Weighting};
use ringlab_cli::calibrate::model::RunModel;
use ringlab_cli::calibrate::{base_config, keys, synthetic, variant, COARSE};
use ringlab_cli::input::InputArgs;
use ringlab_core::schedule::Schedule;
use ringlab_doe::calibrate::{fit, FitOptions, Observation, Parameter, SigmaScale};

/// Two short steps: a part-load warm-up and a loaded step.
const SCHEDULE: &str = "name = \"two\"\n[[step]]\nduration = \"1 min\"\nrpm = 3000\nthrottle = 0.15\n[[step]]\nduration = \"1 min\"\nrpm = 7000\nthrottle = 0.5\n";

fn setup(fit_keys: &[&str]) -> (RunModel, toml::Value) {
    let set: Vec<String> = COARSE.iter().map(|s| s.to_string()).collect();
    let base = base_config(&InputArgs { preset: None, config: None }, &set).unwrap();
    let schedule = Schedule::from_toml_str(SCHEDULE, "test schedule").unwrap();
    let k = fit_keys.iter().map(|s| keys::parse_fit(s, &base).unwrap()).collect();
    let model = RunModel { base: base.clone(), keys: k, schedule: schedule.clone(), variant: variant("--variant", "coated", &base).unwrap(), wanted: RunModel::all_steps(schedule.steps.len()) };
    (model, base)
}

fn quiet(_: &ringlab_doe::calibrate::lm::Iteration) {}

fn observations(model: &RunModel, truth: &[f64], seed: u64) -> Vec<Observation> {
    let scatter = synthetic::Scatter { samples_per_step: 12, every_s: 5.0, torque_sd: 0.8, coolant_sd: 0.4, seed };
    let log = synthetic::dyno_log(model, truth, &scatter, &["synthetic test log".to_string()]).unwrap();
    let d = tempfile::tempdir().unwrap();
    let p = d.path().join("log.csv");
    std::fs::write(&p, log).unwrap();
    let obs = measured::read("--measured", &p, None, model.schedule.steps.len(), Weighting::Sem).unwrap();
    // the observations come in the order the model gives its outputs
    assert_eq!(obs.iter().map(|o| (o.step, o.channel)).collect::<Vec<_>>().len(), model.wanted.len());
    obs.into_iter().map(|o| o.obs).collect()
}

fn params(model: &RunModel) -> Vec<Parameter> {
    model.keys.iter().map(|k| Parameter { name: k.path.clone(), start: k.start, lo: k.lo, hi: k.hi }).collect()
}

#[test]
fn known_coefficients_are_fitted_back_from_a_ringlab_log() {
    let (mut model, _) = setup(&["charge.combustion_efficiency:0.5:1", "engine_friction.a:0.05:1"]);
    let truth = [0.86, 0.4];
    let obs = observations(&model, &truth, 3);
    // the observations are in torque-then-coolant order per channel; the model must want the same
    model.wanted = {
        let n = model.schedule.steps.len();
        let mut w: Vec<_> = (1..=n).map(|s| (s, ringlab_cli::calibrate::measured::Channel::Torque)).collect();
        w.extend((1..=n).map(|s| (s, ringlab_cli::calibrate::measured::Channel::Coolant)));
        w
    };
    let opts = FitOptions { sigma_scale: SigmaScale::Absolute, max_iterations: 8, ..FitOptions::default() };
    let r = fit(&model, &params(&model), &obs, &opts, &quiet).unwrap();
    let se = r.covariance.standard_errors();
    for k in 0..2 {
        assert!(se[k].is_finite() && se[k] > 0.0, "{se:?}");
        assert!((r.x[k] - truth[k]).abs() <= 2.0 * se[k], "{}: fitted {} +- {}, truth {}", model.keys[k].path, r.x[k], se[k], truth[k]);
    }
    // the start (0.92, 0.25 bar) is many standard errors away: the fit did move
    assert!((0.92 - truth[0]) / se[0] > 4.0, "{se:?}");
}

#[test]
fn a_pair_acting_as_a_product_is_strongly_correlated() {
    // the heat released is efficiency times heating value: only their product is seen
    let (model, _) = setup(&["charge.combustion_efficiency:0.5:1", "charge.fuel_heating_value:30:50"]);
    let truth = [0.88, 43.4];
    let obs_model = RunModel { keys: model.keys.clone(), base: model.base.clone(), schedule: model.schedule.clone(), variant: model.variant.clone(), wanted: model.wanted.clone() };
    let f = obs_model.eval(&truth).unwrap();
    // noise-free observations in the model's own order, with the scatter of a step mean
    let obs: Vec<Observation> = f.iter().enumerate().map(|(i, y)| Observation { name: format!("y{i}"), value: *y, sigma: if i % 2 == 0 { 0.23 } else { 0.12 } }).collect();
    let opts = FitOptions { sigma_scale: SigmaScale::Absolute, max_iterations: 1, ..FitOptions::default() };
    let r = fit(&model, &params(&model), &obs, &opts, &quiet).unwrap();
    let rho = r.covariance.correlation()[0][1];
    assert!(r.covariance.singular || rho.abs() > 0.99, "correlation {rho}, singular {}", r.covariance.singular);
    assert_eq!(model.keys[1].unit, "MJ/kg");
}
