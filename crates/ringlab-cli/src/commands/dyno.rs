//! `ringlab dyno FILE`: per-step and overall statistics of a dynamometer log.

use super::metrology::{num, opt_num, prepare_out, CommandOutput};
use crate::error::CliError;
use ringlab_common::OutputDir;
use ringlab_metrology::dyno::{overall_stats, parse_dyno_log, per_step_stats, step_mean_stats, ChannelStats, DynoLog, StepStats};
use serde_json::{json, Map, Value};
use std::path::PathBuf;

/// Per-step statistics of a dynamometer log (torque, coolant temperature, any numeric column).
#[derive(Debug, Clone, clap::Args)]
pub struct DynoArgs {
    /// CSV log with a header; numeric columns are channels (e.g. torque_Nm, coolant_degC).
    pub file: PathBuf,
    /// Column holding the schedule step (default: a column named step, stage or phase).
    #[arg(long)]
    pub step_column: Option<String>,
    /// Column holding the time (default: time_s, time_min, t_s, time ...; unit from its suffix, seconds if none).
    #[arg(long)]
    pub time_column: Option<String>,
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

/// Read the log, compute, write the folder (with `--out`); what to print.
pub fn compute(args: &DynoArgs) -> Result<CommandOutput, CliError> {
    let text = crate::files::read_text_lossy(&args.file)?;
    let log = parse_dyno_log(&text, &args.file, args.step_column.as_deref(), args.time_column.as_deref())?;
    let steps = per_step_stats(&log);
    let overall = overall_stats(&log);
    ringlab_metrology::dyno::check_finite(&args.file, &steps, &overall)?;
    let out = args.out.as_deref().map(|d| prepare_out(d, args.force)).transpose()?;
    let json = summary_json(&args.file, &log, &steps, &overall);
    if let Some(out) = &out {
        crate::writers::dyno::write(out, &log, &steps, &overall, &json, args.png)?;
        out.complete()?;
    }
    Ok(CommandOutput { text: summary_text(&log, &steps, &overall, out.as_ref()), json })
}

/// `ringlab dyno`: compute, write, print.
pub fn run(args: &DynoArgs) -> Result<(), CliError> {
    compute(args)?.print(args.json)?;
    Ok(())
}

fn step_json(s: &StepStats) -> Value {
    let mut m = Map::new();
    m.insert("step".into(), json!(s.step));
    m.insert("n".into(), json!(s.n));
    m.insert("t_start_s".into(), opt_num(s.t_start_s));
    m.insert("t_end_s".into(), opt_num(s.t_end_s));
    for (name, c) in &s.channels {
        m.insert(format!("{name}_mean"), num(c.mean));
        m.insert(format!("{name}_std"), num(c.std));
        m.insert(format!("{name}_min"), num(c.min));
        m.insert(format!("{name}_max"), num(c.max));
    }
    Value::Object(m)
}

fn summary_json(file: &std::path::Path, log: &DynoLog, steps: &[StepStats], overall: &[(String, ChannelStats)]) -> Value {
    let stats_obj = |list: &[(String, ChannelStats)]| {
        let mut o = Map::new();
        for (n, c) in list {
            o.insert(n.clone(), json!({"mean": num(c.mean), "std": num(c.std), "min": num(c.min), "max": num(c.max)}));
        }
        Value::Object(o)
    };
    json!({
        "command": "dyno",
        "file": file.display().to_string(),
        "n_rows": log.steps.len(),
        "step_column": log.step_column,
        "time_column": log.time_column,
        "channels": log.channels.iter().map(|(n, _)| n.clone()).collect::<Vec<_>>(),
        "torque_column": log.torque_Nm().map(|(n, _)| n),
        "coolant_column": log.coolant_degC().map(|(n, _)| n),
        "std": "sample (n-1)",
        "steps": steps.iter().map(step_json).collect::<Vec<_>>(),
        "overall": stats_obj(overall),
        "over_step_means": stats_obj(&step_mean_stats(steps)),
    })
}

fn summary_text(log: &DynoLog, steps: &[StepStats], overall: &[(String, ChannelStats)], out: Option<&OutputDir>) -> String {
    let mut s = format!("{} rows, {} steps", log.steps.len(), steps.len());
    if let Some(c) = &log.step_column {
        s.push_str(&format!(" (column `{c}`)"));
    }
    s.push('\n');
    let shown: Vec<usize> = {
        let mut v = Vec::new();
        for n in [log.torque_Nm().map(|p| p.0), log.coolant_degC().map(|p| p.0)].into_iter().flatten() {
            if let Some(i) = log.channels.iter().position(|(c, _)| *c == n) {
                v.push(i);
            }
        }
        if v.is_empty() {
            v = (0..log.channels.len().min(2)).collect();
        }
        v
    };
    s.push_str(&format!("{:<8} {:>6}", "step", "n"));
    for &i in &shown {
        s.push_str(&format!(" {:>24}", format!("{} mean (std)", log.channels[i].0)));
    }
    s.push('\n');
    for st in steps {
        s.push_str(&format!("{:<8} {:>6}", st.step, st.n));
        for &i in &shown {
            let c = st.channels[i].1;
            s.push_str(&format!(" {:>24}", format!("{:.3} ({:.3})", c.mean, c.std)));
        }
        s.push('\n');
    }
    s.push_str("overall:\n");
    for (n, c) in overall {
        s.push_str(&format!("  {n}: mean {:.4}, std {:.4}, min {:.4}, max {:.4}\n", c.mean, c.std, c.min, c.max));
    }
    if let Some(o) = out {
        s.push_str(&format!("results in {}\n", o.path().display()));
    }
    s
}
