//! `ringlab grr FILE`: a crossed gauge R&R study from `part,operator,trial,value` rows.

use super::metrology::{num, opt_num, prepare_out, CommandOutput};
use crate::error::CliError;
use crate::flags;
use ringlab_common::OutputDir;
use ringlab_metrology::grr::{grr_anova, grr_range, parse_grr_csv, AnovaRow, GrrData, GrrResult};
use serde_json::{json, Map, Value};
use std::path::PathBuf;

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum MethodArg {
    Anova,
    Range,
}

/// Gauge repeatability and reproducibility (AIAG MSA) of a crossed study.
#[derive(Debug, Clone, clap::Args)]
pub struct GrrArgs {
    /// CSV with `part`, `operator`, `trial` (optional) and `value` (e.g. `value_um`) columns.
    pub file: PathBuf,
    /// Width of the tolerance band (upper − lower limit), in the unit of the values.
    #[arg(long, allow_hyphen_values = true, value_parser = flags::number)]
    pub tolerance: Option<f64>,
    /// ANOVA (with interaction, pooled when p > 0.25) or average-and-range.
    #[arg(long, value_enum, default_value = "anova")]
    pub method: MethodArg,
    /// Output folder for tables and plots.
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

/// Read the study, compute, write the folder (with `--out`); what to print.
pub fn compute(args: &GrrArgs) -> Result<CommandOutput, CliError> {
    let text = crate::files::read_text_lossy(&args.file)?;
    let data = parse_grr_csv(&text, &args.file)?;
    let res = match args.method {
        MethodArg::Anova => grr_anova(&data, args.tolerance)?,
        MethodArg::Range => grr_range(&data, args.tolerance)?,
    };
    let out = args.out.as_deref().map(|d| prepare_out(d, args.force)).transpose()?;
    let json = result_json(&data, &res, &args.file);
    if let Some(out) = &out {
        crate::writers::grr::write(out, &data, &res, &json, args.png)?;
        out.complete()?;
    }
    Ok(CommandOutput { text: summary_text(&data, &res, out.as_ref()), json })
}

/// `ringlab grr`: compute, write, print.
pub fn run(args: &GrrArgs) -> Result<(), CliError> {
    compute(args)?.print(args.json)?;
    Ok(())
}

fn rows_json(rows: &[(&'static str, AnovaRow)]) -> Value {
    let mut m = Map::new();
    for (name, r) in rows {
        m.insert((*name).into(), json!({"df": r.df, "ss": num(r.ss), "ms": num(r.ms), "f": opt_num(r.f), "p": opt_num(r.p)}));
    }
    Value::Object(m)
}

/// The summary object (`repeatability_sd` … `ndc`, `anova`; docs/metrology.md lists the keys).
pub fn result_json(d: &GrrData, r: &GrrResult, file: &std::path::Path) -> Value {
    let mut m = Map::new();
    m.insert("command".into(), json!("grr"));
    m.insert("file".into(), json!(file.display().to_string()));
    m.insert("method".into(), json!(r.method));
    m.insert("value_column".into(), json!(d.value_name));
    m.insert("parts".into(), json!(d.parts.len()));
    m.insert("operators".into(), json!(d.operators.len()));
    m.insert("trials".into(), json!(d.trials));
    m.insert("repeatability_sd".into(), num(r.repeatability_sd));
    m.insert("reproducibility_sd".into(), num(r.reproducibility_sd));
    m.insert("operator_sd".into(), num(r.operator_sd));
    m.insert("interaction_sd".into(), opt_num(r.interaction_sd));
    m.insert("grr_sd".into(), num(r.grr_sd));
    m.insert("part_sd".into(), num(r.part_sd));
    m.insert("total_sd".into(), num(r.total_sd));
    m.insert("pct_grr_study".into(), num(r.pct_grr_study));
    if let Some(t) = r.pct_grr_tolerance {
        m.insert("pct_grr_tolerance".into(), num(t));
    }
    m.insert("ndc".into(), json!(r.ndc));
    let mut pc = Map::new();
    for (k, v) in r.pct_contribution() {
        pc.insert(k.into(), num(v));
    }
    m.insert("pct_contribution".into(), Value::Object(pc));
    let study = |sd: f64| num(if r.total_sd > 0.0 { 100.0 * sd / r.total_sd } else { 0.0 });
    m.insert(
        "pct_study".into(),
        json!({"repeatability": study(r.repeatability_sd), "reproducibility": study(r.reproducibility_sd), "grr": study(r.grr_sd), "part": study(r.part_sd)}),
    );
    m.insert("interaction_pooled".into(), json!(r.interaction_pooled));
    m.insert("pooling_alpha".into(), json!(ringlab_metrology::grr::anova::POOLING_ALPHA));
    m.insert("anova".into(), r.anova.as_deref().map_or(Value::Null, rows_json));
    m.insert("anova_pooled".into(), r.anova_pooled.as_deref().map_or(Value::Null, rows_json));
    m.insert("notes".into(), json!(r.notes));
    Value::Object(m)
}

fn summary_text(d: &GrrData, r: &GrrResult, out: Option<&OutputDir>) -> String {
    let mut s = format!(
        "gauge R&R ({:?}): {} parts x {} operators x {} trials of `{}`\n",
        r.method,
        d.parts.len(),
        d.operators.len(),
        d.trials,
        d.value_name
    );
    if let Some(rows) = &r.anova {
        s.push_str(&format!("{:<15} {:>4} {:>12} {:>12} {:>9} {:>8}\n", "source", "df", "SS", "MS", "F", "p"));
        for (n, a) in rows {
            let f = a.f.map_or("-".into(), |v| format!("{v:.3}"));
            let p = a.p.map_or("-".into(), |v| format!("{v:.4}"));
            s.push_str(&format!("{:<15} {:>4} {:>12.5e} {:>12.5e} {:>9} {:>8}\n", n, a.df, a.ss, a.ms, f, p));
        }
    }
    let pc = r.pct_contribution();
    let st = |sd: f64| if r.total_sd > 0.0 { 100.0 * sd / r.total_sd } else { 0.0 };
    s.push_str(&format!("{:<16} {:>12} {:>10} {:>10}\n", "source", "sd", "%contrib", "%study"));
    for (name, sd, c) in [
        ("repeatability", r.repeatability_sd, pc[0].1),
        ("reproducibility", r.reproducibility_sd, pc[1].1),
        ("gauge R&R", r.grr_sd, pc[2].1),
        ("part", r.part_sd, pc[3].1),
    ] {
        s.push_str(&format!("{:<16} {:>12.5e} {:>10.2} {:>10.2}\n", name, sd, c, st(sd)));
    }
    s.push_str(&format!("%GRR (study) = {:.2} %", r.pct_grr_study));
    if let Some(t) = r.pct_grr_tolerance {
        s.push_str(&format!(", %GRR (tolerance) = {t:.2} %"));
    }
    s.push_str(&format!(", ndc = {}\n", r.ndc));
    for n in &r.notes {
        s.push_str(&format!("note: {n}\n"));
    }
    if let Some(o) = out {
        s.push_str(&format!("results in {}\n", o.path().display()));
    }
    s
}
