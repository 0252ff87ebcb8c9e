//! `ringlab cycle`: one engine cycle at one operating point.

use crate::error::CliError;
use crate::flags;
use crate::input::{InputArgs, OutArgs};
use crate::write::{finish_study, StudyFiles};
use clap::Args;
use ringlab_core::cylinder::{self, PressureTrace};
use ringlab_core::study::cycle::{CycleOptions, CycleStudy};
use ringlab_core::study::Study;
use ringlab_core::Config;
use std::path::PathBuf;

#[derive(Debug, Clone, Args)]
pub struct CycleArgs {
    #[command(flatten)]
    pub input: InputArgs,
    /// Engine speed, rev/min; a unit may be given ("7000 rpm") [default: the configuration's operating.rpm]
    #[arg(long, value_name = "N", allow_hyphen_values = true, value_parser = flags::rpm)]
    pub rpm: Option<f64>,
    /// Throttle opening, a fraction 0-1 or a percentage ("50%") [default: operating.throttle]
    #[arg(long, value_name = "F", allow_hyphen_values = true, value_parser = flags::fraction)]
    pub throttle: Option<f64>,
    /// Cylinder pressure model: otto, wiebe, measured (or one registered) [default: combustion.pressure_model, wiebe in the presets]
    #[arg(long, value_name = "MODEL", value_parser = flags::pressure_model)]
    pub pressure_model: Option<String>,
    /// Measured pressure trace, CSV with `crank_deg` and `pressure_bar` (or _Pa/_kPa/_MPa) columns
    #[arg(long, value_name = "FILE")]
    pub pressure_trace: Option<PathBuf>,
    /// Crank-angle step in degrees, 0.05-5; a unit may be given ("0.5 deg") [default: numerics.resolution_deg, 0.5]
    #[arg(long, value_name = "D", allow_hyphen_values = true, value_parser = flags::degrees)]
    pub resolution_deg: Option<f64>,
    /// Pack temperatures (rings, grooves, liner): network = the steady thermal network at this
    /// operating point; config = piston.temperature, liner.temperature_tdc / _bdc
    #[arg(long, value_name = "SOURCE", value_enum, default_value = "network")]
    pub temperatures: flags::TemperaturesArg,
    /// Output folder [default: ringlab-cycle, or ringlab-cycle-2, -3 … when that one holds results]
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    #[command(flatten)]
    pub flags: OutArgs,
}

/// Apply the command-line overrides to a configuration and validate it again.
pub fn apply_overrides(mut cfg: Config, a: &CycleArgs) -> Result<Config, CliError> {
    if let Some(r) = a.rpm {
        cfg.operating.rpm = r;
    }
    if let Some(t) = a.throttle {
        cfg.operating.throttle = t;
    }
    if let Some(m) = &a.pressure_model {
        cfg.combustion.pressure_model = m.clone();
    }
    if let Some(p) = &a.pressure_trace {
        cfg.combustion.pressure_trace = Some(p.display().to_string());
        if a.pressure_model.is_none() {
            cfg.combustion.pressure_model = "measured".into();
        }
    }
    if let Some(d) = a.resolution_deg {
        cfg.numerics.resolution_deg = d;
    }
    cfg.validate().map_err(|e| {
        flags::name_flag_in_config_error(
            e,
            &[("operating.rpm", "--rpm"), ("operating.throttle", "--throttle"), ("numerics.resolution_deg", "--resolution-deg"), ("combustion.pressure_model", "--pressure-model")],
        )
    })?;
    Ok(cfg)
}

/// Read the configured pressure trace (relative paths against the config file's folder).
pub fn load_trace(cfg: &Config, base: &std::path::Path) -> Result<Option<PressureTrace>, CliError> {
    if !cfg.combustion.needs_trace() {
        return Ok(None);
    }
    let Some(path) = &cfg.combustion.pressure_trace else {
        return Err(CliError::msg(format!("the {} pressure model needs --pressure-trace FILE", cfg.combustion.pressure_model)));
    };
    let p = PathBuf::from(path);
    let p = if p.is_relative() && !p.exists() { base.join(p) } else { p };
    let text = crate::files::read_text(&p)?;
    Ok(Some(cylinder::PressureTrace::from_csv(&text, &p.display().to_string()).map_err(ringlab_core::StudyError::from)?))
}

pub fn run(a: &CycleArgs) -> Result<(), CliError> {
    let cfg = apply_overrides(a.input.load_for_models()?, a)?;
    let opts = CycleOptions { trace: load_trace(&cfg, &a.input.base_dir())?, temperatures: a.temperatures.into() };
    let study = CycleStudy;
    let out_values = study.run(&cfg, &opts)?;
    let summary = super::summary_map(&study.summary(&cfg, &opts, &out_values));
    let warnings = study.warnings(&out_values);
    let files = StudyFiles { config: &cfg, summary: &summary, warnings: &warnings };
    let out = files.prepare(&crate::out_folder::resolve(a.out.as_deref(), "ringlab-cycle", a.flags.force, false), a.flags.force)?;
    out.write_table("cycle.csv", &out_values.table)?;
    crate::plots::cycle_plots(&out, &out_values.table, a.flags.png)?;
    finish_study(&out, &files, a.flags.json, study.name())
}
