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
    // the "true" engine: combustion efficiency 0.88 (the preset says 0.92), the uncoated
    // ring's boundary friction coefficient 0.12 (the preset says 0.17)
    let logs = [
        ("uncoated", "builds.omega.rings.top.surface.boundary_coefficient", 0.12, 11u64),
        ("coated", "rings.top.surface.boundary_coefficient", 0.08, 12u64),
    ];
    for (name, friction_key, friction, seed) in logs {
        let k = vec![keys::parse_fit("charge.combustion_efficiency:0.5:1", &base)?, keys::parse_fit(&format!("{friction_key}:0.01:0.5"), &base)?];
        let model = RunModel { base: base.clone(), keys: k, schedule: schedule.clone(), variant: variant("--variant", name, &base)?, wanted: RunModel::all_steps(schedule.steps.len()) };
        let scatter = synthetic::Scatter { samples_per_step: 12, every_s: 10.0, torque_sd: 0.8, coolant_sd: 0.4, seed };
        let header = vec![
            format!("SYNTHETIC dynamometer log of the {name} build on examples/short_schedule.toml, made by ringlab itself"),
            format!("(crates/ringlab-cli/examples/synthetic_dyno.rs) at the coarse resolution {}", COARSE.join(" ")),
            format!("with charge.combustion_efficiency = 0.88 and {friction_key} = {friction};"),
            format!("independent normal scatter per sample: torque 0.8 Nm, coolant 0.4 K; seed {seed}. Not a measurement."),
        ];
        let text = synthetic::dyno_log(&model, &[0.88, friction], &scatter, &header)?;
        std::fs::write(root.join(format!("examples/dyno_{name}.csv")), text)?;
    }
    Ok(())
}
