//! `ringlab rough FILE...`: roughness of stylus profiles, one row per file, and the mean and
//! standard deviation per group (ring positions) with `--group-by`.

use super::metrology::{num, opt_num, prepare_out, CommandOutput};
pub use super::rough_rows::{Getter, ProfileRow, PARAMS};
use crate::error::CliError;
use crate::flags::{self, FlagError, ValueProblem};
use rayon::prelude::*;
use ringlab_common::{Dim, OutputDir};
use ringlab_metrology::analysis::{analyse, Analysis, RoughOptions, ShortCutoff};
use ringlab_metrology::filter::alpha;
use ringlab_metrology::read::{parse_profile, ReadOptions};
use ringlab_metrology::stats::{group_label, group_stats, GroupStats, StdKind};
use ringlab_metrology::{Form, MetrologyError};
use serde_json::{json, Map, Value};
use std::path::PathBuf;

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum FormArg {
    Line,
    Arc,
    None,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum StdArg {
    Sample,
    Population,
}

/// `--short-cutoff`: a length, or `none` (also `off`, `0`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ShortCutoffArg {
    Off,
    /// λs, m.
    Value(f64),
}

fn short_cutoff(text: &str) -> Result<ShortCutoffArg, ValueProblem> {
    match text.trim() {
        s if s.eq_ignore_ascii_case("none") || s.eq_ignore_ascii_case("off") || s == "0" => Ok(ShortCutoffArg::Off),
        s => flags::length(s).map(ShortCutoffArg::Value),
    }
}

/// `--sampling-lengths`: a whole number ≥ 1, or `all` (every whole one that fits).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SamplingLengths {
    All,
    Count(usize),
}

fn sampling_lengths(text: &str) -> Result<SamplingLengths, ValueProblem> {
    match text.trim() {
        s if s.eq_ignore_ascii_case("all") => Ok(SamplingLengths::All),
        s => s.parse::<usize>().ok().filter(|&k| k >= 1).map(SamplingLengths::Count).ok_or_else(|| ValueProblem {
            text: s.to_string(),
            problem: "must be a whole number >= 1, or `all`".into(),
        }),
    }
}

/// A length unit (`--x-unit mm`): metres per unit.
fn length_unit(text: &str) -> Result<f64, ValueProblem> {
    ringlab_metrology::read::length_scale(text.trim()).ok_or_else(|| ValueProblem {
        text: text.trim().to_string(),
        problem: format!("not a length unit: use one of {}", Dim::Length.accepted_units().join(", ")),
    })
}

/// Roughness of stylus profiles (ISO 16610-21 Gaussian filter, ISO 21920-2 / 4287 and
/// ISO 13565-2 parameters). Lengths take a unit; a bare number is metres.
#[derive(Debug, Clone, clap::Args)]
pub struct RoughArgs {
    /// Profile files: text/CSV (`x,z` or `z` columns, units as suffixes: x_mm, z_um) or ISO 5436-2 SMD.
    #[arg(required = true)]
    pub files: Vec<PathBuf>,
    /// Long-wave cut-off λc with unit (e.g. "0.8 mm"); default: chosen from Ra per ISO 4288.
    #[arg(long, allow_hyphen_values = true, value_parser = flags::length)]
    pub cutoff: Option<f64>,
    /// Short-wave cut-off λs with unit (e.g. "2.5 um"), or "none"; default: ISO 3274 for the λc.
    #[arg(long, allow_hyphen_values = true, value_parser = short_cutoff)]
    pub short_cutoff: Option<ShortCutoffArg>,
    /// Sampling lengths (of λc) in the evaluation length: a number, or `all` that fit.
    #[arg(long, default_value = "5", value_parser = sampling_lengths)]
    pub sampling_lengths: SamplingLengths,
    /// Form removed before filtering: least-squares line, circular arc (curved ring face), or none.
    #[arg(long, value_enum, default_value = "line")]
    pub form: FormArg,
    /// Point spacing with unit (e.g. "0.5 um") for files with a z column only.
    #[arg(long, allow_hyphen_values = true, value_parser = flags::length)]
    pub spacing: Option<f64>,
    /// Unit of an x column without a unit suffix.
    #[arg(long = "x-unit", value_name = "UNIT", default_value = "m", value_parser = length_unit)]
    pub x_scale: f64,
    /// Unit of a z column without a unit suffix.
    #[arg(long = "z-unit", value_name = "UNIT", default_value = "m", value_parser = length_unit)]
    pub z_scale: f64,
    /// Regex on the file name whose first capture names the group (e.g. "_(N|E|S|W)\d").
    #[arg(long)]
    pub group_by: Option<String>,
    /// Standard deviation in the group table: sample (n-1) or population (n, as the thesis prints).
    #[arg(long, value_enum, default_value = "sample")]
    pub std: StdArg,
    /// Output folder for tables, traces and plots.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Write into an existing non-empty output folder.
    #[arg(long)]
    pub force: bool,
    /// Print the JSON summary on stdout.
    #[arg(long)]
    pub json: bool,
    /// Also write PNG copies of the plots.
    #[arg(long)]
    pub png: bool,
}

/// A length flag in (0, max]; a bare number is metres, so a value above the maximum is most
/// likely millimetres written without the unit.
fn length_in(flag: &str, v: f64, max: f64) -> Result<f64, FlagError> {
    let v = flags::positive(flag, v, "m")?;
    if v > max {
        return Err(FlagError::new(flag, flags::shown(v, "m"), format!("must be at most {} mm (a bare number is in metres: write e.g. `0.8 mm`)", max * 1e3)));
    }
    Ok(v)
}


pub const END_EFFECT: &str = "kernel renormalised over the available points near the ends (ISO 16610-28 zeroth-order moment retention); half a cut-off (lambda_c/2) discarded at each end before evaluation (ISO 4288 run-up/run-out)";
pub const CONVENTIONS: &str = "Ra, Rq, Rsk, Rku, Rdq, Rt over the evaluation length; Rp, Rv, Rz means of the sampling-length maxima (Rz = Rp + Rv); Rdq by the 7-point derivative; Rk family (ISO 13565-2) on the Gaussian roughness profile, central region = 40 % secant of least gradient, equivalent line = least-squares fit over it; P and W parameters over the evaluation length as one sampling length";

fn options(a: &RoughArgs) -> Result<(RoughOptions, ReadOptions), CliError> {
    let cutoff = a.cutoff.map(|c| length_in("--cutoff", c, 0.1)).transpose()?;
    let short_cutoff = match a.short_cutoff {
        None => ShortCutoff::Default,
        Some(ShortCutoffArg::Off) => ShortCutoff::Off,
        Some(ShortCutoffArg::Value(v)) => ShortCutoff::Value(length_in("--short-cutoff", v, 0.01)?),
    };
    let form = match a.form {
        FormArg::Line => Form::Line,
        FormArg::Arc => Form::Arc,
        FormArg::None => Form::None,
    };
    let sampling_lengths = match a.sampling_lengths {
        SamplingLengths::All => None,
        SamplingLengths::Count(k) => Some(k),
    };
    let spacing = a.spacing.map(|s| length_in("--spacing", s, 0.01)).transpose()?;
    let read = ReadOptions { spacing, x_scale: a.x_scale, z_scale: a.z_scale };
    Ok((RoughOptions { cutoff, short_cutoff, form, sampling_lengths }, read))
}


fn analyse_file(path: &std::path::Path, ro: &RoughOptions, read: &ReadOptions) -> Result<(Analysis, Vec<String>), CliError> {
    let bytes = crate::files::read_bytes(path)?;
    let rp = parse_profile(&bytes, path, read)?;
    let mut a = analyse(&rp.profile, ro).map_err(|e| match e {
        MetrologyError::Data(msg) => MetrologyError::File { path: path.to_path_buf(), msg },
        MetrologyError::Option { flag, value, msg } => MetrologyError::File { path: path.to_path_buf(), msg: format!("{flag} = {value}: {msg}") },
        other => other,
    })?;
    let mut w = rp.warnings;
    w.append(&mut a.warnings);
    Ok((a, w))
}

/// Analyse the files and write the folder (with `--out`); what to print.
pub fn compute(args: &RoughArgs) -> Result<CommandOutput, CliError> {
    let (ro, read) = options(args)?;
    let re = args
        .group_by
        .as_deref()
        .map(|g| regex::Regex::new(g).map_err(|e| FlagError::new("--group-by", g, format!("not a valid regex: {e}"))))
        .transpose()?;
    // independent files in parallel; collected in input order, so the output is deterministic
    let results: Vec<Result<(Analysis, Vec<String>), CliError>> =
        args.files.par_iter().map(|p| analyse_file(p, &ro, &read)).collect();
    let mut rows = Vec::with_capacity(results.len());
    for (path, r) in args.files.iter().zip(results) {
        let (a, warnings) = r?;
        let file = path.file_name().map(|n| n.to_string_lossy().to_string()).unwrap_or_else(|| path.display().to_string());
        let group = re.as_ref().and_then(|re| group_label(re, &file));
        rows.push(ProfileRow { file, group, a, warnings });
    }
    // the folder is made once every file has been read: an unreadable input leaves none behind
    let out = args.out.as_deref().map(|d| prepare_out(d, args.force)).transpose()?;
    let mut warnings: Vec<String> = Vec::new();
    if let Some(g) = &args.group_by {
        for r in rows.iter().filter(|r| r.group.is_none()) {
            warnings.push(format!("{}: --group-by `{g}` does not match the file name: left out of the groups", r.file));
        }
    }
    let kind = match args.std {
        StdArg::Sample => StdKind::Sample,
        StdArg::Population => StdKind::Population,
    };
    let groups = if re.is_some() {
        let labels: Vec<Option<String>> = rows.iter().map(|r| r.group.clone()).collect();
        let values: Vec<Vec<f64>> = rows.iter().map(|r| PARAMS.iter().map(|(_, g)| g(&r.a)).collect()).collect();
        group_stats(&labels, &values, kind)
    } else {
        Vec::new()
    };
    // all files together: the spread across positions (e.g. σ of Rt before and after running-in)
    let overall = if rows.len() > 1 {
        let labels: Vec<Option<String>> = rows.iter().map(|_| Some("all".to_string())).collect();
        let values: Vec<Vec<f64>> = rows.iter().map(|r| PARAMS.iter().map(|(_, g)| g(&r.a)).collect()).collect();
        group_stats(&labels, &values, kind).pop()
    } else {
        None
    };
    let json = summary_json(&rows, &groups, overall.as_ref(), &ro, kind, &warnings);
    if let Some(out) = &out {
        crate::writers::rough::write(out, &rows, &groups, &json, args.png, re.is_some())?;
        out.complete()?;
    }
    Ok(CommandOutput { text: summary_text(&rows, &groups, &warnings, out.as_ref()), json })
}

/// `ringlab rough`: analyse, write, print.
pub fn run(args: &RoughArgs) -> Result<(), CliError> {
    compute(args)?.print(args.json)?;
    Ok(())
}

fn profile_json(r: &ProfileRow) -> Value {
    let a = &r.a;
    let mut m = Map::new();
    m.insert("file".into(), json!(r.file));
    if r.group.is_some() {
        m.insert("group".into(), json!(r.group));
    }
    m.insert("n_points".into(), json!(a.n_points()));
    m.insert("spacing_um".into(), num(a.dx * 1e6));
    m.insert("cutoff_mm".into(), num(a.cutoff * 1e3));
    m.insert("cutoff_source".into(), json!(a.cutoff_source));
    m.insert("lambda_s_um".into(), opt_num(a.short_cutoff.map(|v| v * 1e6)));
    m.insert("sampling_lengths".into(), json!(a.layout.sampling_lengths));
    m.insert("evaluation_length_mm".into(), num(a.evaluation_length() * 1e3));
    m.insert("form".into(), json!(a.form.form));
    m.insert("form_slope".into(), opt_num(a.form.slope));
    m.insert("form_radius_mm".into(), opt_num(a.form.radius.map(|v| v * 1e3)));
    for (k, g) in PARAMS {
        m.insert((*k).into(), num(g(a)));
    }
    m.insert("warnings".into(), json!(r.warnings));
    Value::Object(m)
}

fn group_json(g: &GroupStats) -> Value {
    let mut m = Map::new();
    m.insert("group".into(), json!(g.group));
    m.insert("n".into(), json!(g.n));
    for (i, (k, _)) in PARAMS.iter().enumerate() {
        m.insert(format!("{k}_mean"), num(g.mean[i]));
        m.insert(format!("{k}_std"), num(g.std[i]));
    }
    Value::Object(m)
}

fn summary_json(rows: &[ProfileRow], groups: &[GroupStats], overall: Option<&GroupStats>, ro: &RoughOptions, kind: StdKind, warnings: &[String]) -> Value {
    json!({
        "command": "rough",
        "settings": {
            "form": ro.form,
            "filter": "Gaussian, ISO 16610-21",
            "alpha": alpha(),
            "kernel_truncation": "+/- lambda_c",
            "end_effect": END_EFFECT,
            "sampling_length": "lambda_c",
            "evaluation_length": match ro.sampling_lengths {
                Some(k) => format!("{k} sampling lengths (ISO 4288 default 5), fewer when the profile is short"),
                None => "every whole sampling length that fits after the run-up/run-out".to_string(),
            },
            "parameter_conventions": CONVENTIONS,
            "group_std": kind,
        },
        "profiles": rows.iter().map(profile_json).collect::<Vec<_>>(),
        "groups": groups.iter().map(group_json).collect::<Vec<_>>(),
        "overall": overall.map_or(Value::Null, group_json),
        "warnings": warnings,
    })
}

fn summary_text(rows: &[ProfileRow], groups: &[GroupStats], warnings: &[String], out: Option<&OutputDir>) -> String {
    let mut s = String::new();
    s.push_str(&format!("{:<28} {:>8} {:>8} {:>8} {:>8} {:>8} {:>8} {:>8}\n", "file", "lc_mm", "Ra_um", "Rq_um", "Rp_um", "Rz_um", "Rt_um", "Rk_um"));
    for r in rows {
        let a = &r.a;
        s.push_str(&format!(
            "{:<28} {:>8.3} {:>8.4} {:>8.4} {:>8.4} {:>8.4} {:>8.4} {:>8.4}\n",
            r.file,
            a.cutoff * 1e3,
            a.r.a * 1e6,
            a.r.q * 1e6,
            a.r.p * 1e6,
            a.r.z * 1e6,
            a.r.t * 1e6,
            a.rk.rk * 1e6
        ));
    }
    if !groups.is_empty() {
        let idx = |k: &str| PARAMS.iter().position(|(n, _)| *n == k).unwrap_or(0);
        let (ra, rp, rz) = (idx("Ra_um"), idx("Rp_um"), idx("Rz_um"));
        s.push_str(&format!("\n{:<12} {:>3} {:>18} {:>18} {:>18}\n", "group", "n", "Ra_um mean (std)", "Rp_um mean (std)", "Rz_um mean (std)"));
        for g in groups {
            s.push_str(&format!(
                "{:<12} {:>3} {:>9.4} ({:>6.4}) {:>9.4} ({:>6.4}) {:>9.4} ({:>6.4})\n",
                g.group, g.n, g.mean[ra], g.std[ra], g.mean[rp], g.std[rp], g.mean[rz], g.std[rz]
            ));
        }
    }
    for r in rows {
        for w in &r.warnings {
            s.push_str(&format!("warning: {}: {w}\n", r.file));
        }
    }
    for w in warnings {
        s.push_str(&format!("warning: {w}\n"));
    }
    if let Some(o) = out {
        s.push_str(&format!("results in {}\n", o.path().display()));
    }
    s
}
