//! Writes the synthetic dynamometer logs of the calibration example (docs/calibrate.md,
//! "Worked example"): examples/dyno_uncoated.csv and examples/dyno_coated.csv, ringlab's own
//! step values on examples/short_schedule.toml at the coarse resolution, with known
//! coefficients and known scatter.
//!
//!   cargo run --release -p ringlab-cli --example synthetic_dyno

use ringlab_cli::calibrate::{base_config, keys, model::RunModel, synthetic, variant, COARSE};
use ringlab_cli::input::InputArgs;
use std::path::PathBuf;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    let set: Vec<String> = COARSE.iter().map(|s| s.to_string()).collect();
    let base = base_config(&InputArgs { preset: None, config: None }, &set)?;
    let schedule = ringlab_cli::commands::run::load_schedule(root.join("examples/short_schedule.toml").to_str().ok_or("path")?)?;
    // the "true" engine, the same for both builds: combustion efficiency 0.88 (the preset
    // says 0.92) and the constant term of the rest of the engine's friction 0.35 bar (the
    // default is 0.25 bar)
    let (friction_key, friction) = ("engine_friction.a", 0.35);
    for (name, seed) in [("uncoated", 11u64), ("coated", 12u64)] {
        let k = vec![keys::parse_fit("charge.combustion_efficiency:0.5:1", &base)?, keys::parse_fit(&format!("{friction_key}:0.05:1"), &base)?];
        let model = RunModel { base: base.clone(), keys: k, schedule: schedule.clone(), variant: variant("--variant", name, &base)?, wanted: RunModel::all_steps(schedule.steps.len()) };
        let scatter = synthetic::Scatter { samples_per_step: 12, every_s: 10.0, torque_sd: 0.8, coolant_sd: 0.4, seed };
        let header = vec![
            format!("SYNTHETIC dynamometer log of the {name} build on examples/short_schedule.toml, made by ringlab itself"),
            format!("(crates/ringlab-cli/examples/synthetic_dyno.rs) at the coarse resolution {}", COARSE.join(" ")),
            format!("with charge.combustion_efficiency = 0.88 and {friction_key} = {friction} bar;"),
            format!("independent normal scatter per sample: torque 0.8 Nm, coolant 0.4 K; seed {seed}. Not a measurement."),
        ];
        let text = synthetic::dyno_log(&model, &[0.88, friction], &scatter, &header)?;
        std::fs::write(root.join(format!("examples/dyno_{name}.csv")), text)?;
    }
    Ok(())
}
