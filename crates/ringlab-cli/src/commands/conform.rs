//! `ringlab conform`: ring mechanics, hot state and conformability of one compression ring
//! in the (distorted) bore.

use crate::error::CliError;
use crate::flags;
use crate::input::{InputArgs, OutArgs};
use crate::write::{finish_study, StudyFiles};
use clap::Args;
use ringlab_core::conformability;
use ringlab_core::study::conform::{ConformOptions, ConformStudy, CycleGas, LimitVariant, TemperatureState};
use ringlab_core::study::Study;
use std::path::PathBuf;

/// `--temperature-state`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum TemperatureArg {
    Cold,
    Hot,
}

/// `--variant`: the per-order conformability limit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum LimitArg {
    ThinRing,
    Tomanik,
    Goetze,
    Dunaevsky,
}

impl From<TemperatureArg> for TemperatureState {
    fn from(t: TemperatureArg) -> Self {
        match t {
            TemperatureArg::Cold => TemperatureState::Cold,
            TemperatureArg::Hot => TemperatureState::Hot,
        }
    }
}

impl From<LimitArg> for LimitVariant {
    fn from(v: LimitArg) -> Self {
        match v {
            LimitArg::ThinRing => LimitVariant::ThinRing,
            LimitArg::Tomanik => LimitVariant::Tomanik,
            LimitArg::Goetze => LimitVariant::Goetze,
            LimitArg::Dunaevsky => LimitVariant::Dunaevsky,
        }
    }
}

#[derive(Debug, Clone, Args)]
pub struct ConformArgs {
    #[command(flatten)]
    pub input: InputArgs,
    /// Which compression ring of the pack, by name (top, second)
    #[arg(long, value_name = "RING", default_value = "top")]
    pub ring: String,
    /// Bore distortion CSV: `order,amplitude_um,phase_deg` or `angle_deg,deviation_um` columns
    /// [default: liner.bore_distortion / liner.bore_distortion_file of the configuration]
    #[arg(long, value_name = "FILE")]
    pub bore_distortion: Option<PathBuf>,
    /// Gauge gas pressure behind the ring, with a unit ("5 bar"; a bare number is Pa) [default: 0, elastic load alone]
    #[arg(long, value_name = "P", allow_hyphen_values = true, value_parser = flags::pressure)]
    pub p_back: Option<f64>,
    /// Gas on the ring from the coupled cycle at the configured operating point, at this crank
    /// angle (deg after firing TDC; a unit may be given); implies the hot state
    #[arg(long, value_name = "A", allow_hyphen_values = true, conflicts_with_all = ["worst", "p_back"], value_parser = flags::degrees)]
    pub crank_deg: Option<f64>,
    /// Gas from the coupled cycle at its worst crank angle: the largest open-ring light-gap
    /// leak area (then the smallest contact fraction); implies the hot state
    #[arg(long, conflicts_with = "p_back")]
    pub worst: bool,
    /// cold: everything at 20 degC assembly temperature; hot: ring, liner and piston at the
    /// temperatures of --temperatures
    #[arg(long, value_name = "STATE", value_enum, default_value = "cold")]
    pub temperature_state: TemperatureArg,
    /// Temperatures of the hot state: network = the steady thermal network at the operating
    /// point; config = piston.temperature, liner.temperature_tdc / _bdc
    #[arg(long, value_name = "SOURCE", value_enum, default_value = "network")]
    pub temperatures: flags::TemperaturesArg,
    /// Per-order conformability limit reported in orders.csv (the contact solve is always thin-ring)
    #[arg(long, value_name = "VARIANT", value_enum, default_value = "thin-ring")]
    pub variant: LimitArg,
    /// Output folder [default: ringlab-conform, or ringlab-conform-2, -3 … when that one holds results]
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    #[command(flatten)]
    pub flags: OutArgs,
}

/// The study's options from the flags (the distortion text is read here: the study does no I/O).
fn options(a: &ConformArgs, cfg: &mut ringlab_core::Config) -> Result<ConformOptions, CliError> {
    let variant = LimitVariant::from(a.variant);
    let state = TemperatureState::from(a.temperature_state);
    let p_back_pa = match a.p_back {
        None => None,
        Some(p) if p.is_finite() && p >= 0.0 => Some(p),
        Some(p) => return Err(flags::FlagError::new("--p-back", flags::shown(p * 1e-5, "bar"), "must be a gauge pressure >= 0 (e.g. \"5 bar\")").into()),
    };
    let distortion_csv = match (&a.bore_distortion, &cfg.liner.bore_distortion_file) {
        (Some(p), _) => {
            let text = crate::files::read_text(p).map_err(|e| CliError::msg(format!("--bore-distortion: {e}")))?;
            // the resolved configuration says which distortion was used
            cfg.liner.bore_distortion.clear();
            cfg.liner.bore_distortion_file = Some(std::fs::canonicalize(p).unwrap_or_else(|_| p.clone()).display().to_string());
            Some((text, p.clone()))
        }
        (None, Some(f)) => {
            let (text, path) = conformability::read_distortion_text(f, &a.input.base_dir())?;
            // config.toml is written elsewhere: name the file so that it still resolves
            cfg.liner.bore_distortion_file = Some(std::fs::canonicalize(&path).unwrap_or_else(|_| path.clone()).display().to_string());
            Some((text, path))
        }
        (None, None) => None,
    };
    let cycle_gas = match (a.crank_deg, a.worst) {
        (Some(x), _) if !x.is_finite() => return Err(flags::FlagError::new("--crank-deg", flags::shown(x, "deg"), "must be a finite crank angle").into()),
        (Some(x), _) => CycleGas::CrankDeg(x),
        (None, true) => CycleGas::Worst,
        (None, false) => CycleGas::Given,
    };
    Ok(ConformOptions { ring: a.ring.clone(), p_back_pa, state, variant, distortion_csv, cycle_gas, temperatures: a.temperatures.into() })
}

pub fn run(a: &ConformArgs) -> Result<(), CliError> {
    let mut cfg = a.input.load()?;
    let opts = options(a, &mut cfg)?;
    let mut warnings = Vec::new();
    if opts.distortion_csv.is_some() && !cfg.liner.bore_distortion.is_empty() {
        warnings.push(format!("liner.bore_distortion ({} orders) ignored: liner.bore_distortion_file is used", cfg.liner.bore_distortion.len()));
    }
    let study = ConformStudy;
    let result = study.run(&cfg, &opts)?;
    warnings.extend(study.warnings(&result));
    let summary = super::summary_map(&study.summary(&cfg, &opts, &result));
    let files = StudyFiles { config: &cfg, summary: &summary, warnings: &warnings };
    let out = files.prepare(&crate::out_folder::resolve(a.out.as_deref(), "ringlab-conform", a.flags.force, false), a.flags.force)?;
    let mut full = result;
    full.closed.warnings = warnings.clone();
    crate::writers::conform::write_conform(&out, &full, a.flags.png)?;
    if !a.flags.json {
        if let Some(c) = &full.cycle {
            crate::outln!("gas at {:.1} deg{}: behind {:.2} bar, above {:.2} bar, below {:.2} bar", c.crank_deg, if c.worst { " (worst)" } else { "" }, c.p_behind_bar, c.p_above_bar, c.p_below_bar)?;
        }
        crate::outln!("{:>5} {:>12} {:>9} {:>10} {:>11} {:>10} {:>9} {:>8} {:>8}", "order", "amplitude_um", "phase_deg", "limit_um", "open_any_um", "open_away_um", "conforms", "any", "away")?;
        let um = |v: Option<f64>| v.map_or("-".to_string(), |l| format!("{:.3}", l * 1e6));
        for o in &full.closed.summary.orders {
            let lim = o.limit_um.map_or("-".to_string(), |l| format!("{l:.3}"));
            let v = full.open.as_ref().and_then(|op| op.orders.iter().find(|v| v.order == o.order));
            let flag = |b: Option<bool>| b.map_or("-".to_string(), |b| b.to_string());
            crate::outln!(
                "{:>5} {:>12.3} {:>9.2} {:>10} {:>11} {:>10} {:>9} {:>8} {:>8}",
                o.order,
                o.amplitude_um,
                o.phase_deg,
                lim,
                um(v.and_then(|v| v.open_limit_anywhere_m)),
                um(v.and_then(|v| v.open_limit_away_from_gap_m)),
                o.conforms,
                flag(v.map(|v| v.conforms_anywhere)),
                flag(v.map(|v| v.conforms_away_from_gap))
            )?;
        }
        if let Some(op) = &full.open {
        let s = &op.summary;
        crate::outln!(
            "open ring: contact {:.1} %, largest light gap {:.3} um, tip clearances {:.3} / {:.3} um, leak area {:.4} mm2",
            100.0 * s.contact_fraction,
            s.max_light_gap_m * 1e6,
            s.tip_clearance_m[0] * 1e6,
            s.tip_clearance_m[1] * 1e6,
            s.light_gap_leak_area_m2 * 1e6
        )?;
        }
    }
    // replaces write_conform's summary.json by the same keys plus study, version, ring, p_back
    finish_study(&out, &files, a.flags.json, study.name())
}
