//! The commands behind `ringlab doe`.

use super::folder::{self, RunOptions};
use super::{text, CommandOutput, DesignArgs, DoeCommand, FitArgs, MergeArgs, OptimizeArgs, RunArgs};
use crate::error::CliError;
use ringlab_common::{Cell, Existing, OutputDir, Table};
use ringlab_doe::data;
use ringlab_doe::design::{self, Alpha, DesignSpec};
use ringlab_doe::desirability::Goal;
use ringlab_doe::fit::{self, Fit};
use ringlab_doe::stationary;
use ringlab_doe::study::Shard;
use ringlab_doe::summary::{fit_response, fit_summary, optimize_selection};
use ringlab_doe::{DoeError, StudyRunner};
use serde_json::json;
use std::io::IsTerminal;
use std::path::PathBuf;

/// Run one `doe` subcommand.
pub fn run_command(cmd: &DoeCommand, runner: &dyn StudyRunner) -> Result<CommandOutput, CliError> {
    let stdout = match cmd {
        DoeCommand::Design(a) => design_cmd(a)?,
        DoeCommand::Run(a) => run_cmd(a, runner)?,
        DoeCommand::Merge(a) => merge_cmd(a)?,
        DoeCommand::Fit(a) => fit_cmd(a)?,
        DoeCommand::Optimize(a) => optimize_cmd(a)?,
    };
    Ok(CommandOutput { stdout })
}

/// Pretty JSON of a summary, as `summary.json` and the `--json` output hold it (keys
/// sorted, through `serde_json::Value`).
fn pretty<T: serde::Serialize>(v: &T) -> Result<String, CliError> {
    let v = serde_json::to_value(v)?;
    let mut s = serde_json::to_string_pretty(&v)?;
    s.push('\n');
    Ok(s)
}

fn design_cmd(a: &DesignArgs) -> Result<String, CliError> {
    let spec = DesignSpec {
        kind: a.kind.into(),
        factors: a.factors,
        center: a.center,
        alpha: Alpha::parse(&a.alpha).map_err(DoeError::from)?,
        generators: a.generators.clone(),
        runs: a.runs,
        seed: a.seed.unwrap_or(1),
    };
    let d = design::build(&spec).map_err(DoeError::from)?;
    let mut header = vec!["run".to_string()];
    if a.randomize {
        header.push("std_order".into());
    }
    header.extend((1..=d.k).map(|j| format!("x{j}")));
    let mut t = Table::new(header);
    let order: Vec<usize> = if a.randomize { design::run_order(d.runs(), spec.seed) } else { (0..d.runs()).collect() };
    for (r, &s) in order.iter().enumerate() {
        let mut row = vec![Cell::from(r + 1)];
        if a.randomize {
            row.push(Cell::from(s + 1));
        }
        row.extend(d.points[s].iter().map(|v| Cell::Num(*v)));
        t.push(row);
    }
    Ok(t.to_csv_string())
}

fn run_cmd(a: &RunArgs, runner: &dyn StudyRunner) -> Result<String, CliError> {
    let shard = a.shard.as_deref().map(Shard::parse).transpose()?;
    ringlab_doe::study::exec::check_jobs(a.jobs)?;
    let plan = folder::plan_file(&a.study, runner)?;
    let out = a.out.clone().unwrap_or_else(|| {
        let stem = a.study.file_stem().map(|s| s.to_string_lossy().to_string()).unwrap_or_else(|| "study".into());
        PathBuf::from(format!("{stem}-doe"))
    });
    let opts = RunOptions {
        out,
        jobs: a.jobs,
        resume: a.resume,
        force: a.force,
        shard,
        progress: std::io::stderr().is_terminal(),
        study_file: a.study.clone(),
    };
    let rep = folder::execute(&plan, runner, &opts)?;
    if a.json {
        let mut s = rep.summary.clone();
        if let Some(o) = s.as_object_mut() {
            o.insert("out".into(), json!(rep.out.display().to_string()));
            o.insert("executed".into(), json!(rep.executed));
            o.insert("skipped".into(), json!(rep.skipped));
        }
        return pretty(&s);
    }
    Ok(text::run_report(&plan.study, &rep))
}

fn merge_cmd(a: &MergeArgs) -> Result<String, CliError> {
    let (study, recs, summary) = folder::merge(&a.dirs, &a.out, a.force)?;
    if a.json {
        return pretty(&summary);
    }
    let missing = study.runs.len() - recs.len();
    let mut s = format!(
        "merged {} folders: {} of {} runs ({} ok) -> {}\n",
        a.dirs.len(),
        recs.len(),
        study.runs.len(),
        recs.iter().filter(|r| r.ok()).count(),
        a.out.join("runs.csv").display()
    );
    if missing > 0 {
        s.push_str(&format!("warning: {missing} runs have no result yet (see summary.json runs_missing)\n"));
    }
    Ok(s)
}

/// Factor names: as given, or all factors of the study beside the runs file.
fn factor_names(given: &[String], data: &data::RunsData) -> Result<Vec<String>, CliError> {
    let given: Vec<String> = given.iter().map(|s| s.trim().to_string()).filter(|s| !s.is_empty()).collect();
    if !given.is_empty() {
        return Ok(given);
    }
    match &data.study {
        Some(s) => Ok(s.factors.iter().map(|f| f.name.clone()).collect()),
        None => Err(DoeError::Flag {
            flag: "--factors".into(),
            message: format!("required: `{}` has no study.json beside it to take the factors from", data.path.display()),
        }
        .into()),
    }
}

fn fit_cmd(a: &FitArgs) -> Result<String, CliError> {
    let data = folder::read_runs(&a.runs)?;
    let names = factor_names(&a.factors, &data)?;
    let sel = data::select(&data, &names, std::slice::from_ref(&a.response))?;
    let fit = fit_response(&sel, 0, a.model.into(), a.coded)?;
    let sp = stationary::stationary_point(&fit);
    let groups = ringlab_doe::anova_groups::term_groups(&fit, &sel.points(a.coded), &sel.responses[0].1);
    let summary = fit_summary(&a.response, &fit, &sel, a.coded, sp.as_ref(), &groups);
    if let Some(dir) = &a.out {
        let out = OutputDir::claim(dir, if a.force { Existing::Overwrite } else { Existing::Refuse })?;
        out.write_json("fit.json", &serde_json::to_value(&summary)?)?;
        out.write_table("coefficients.csv", &coefficient_table(&fit))?;
        out.write_table("anova.csv", &anova_table(&fit, &groups))?;
        for (stem, fig) in crate::plots::doe::fit_figures(&sel, &a.response, &fit, a.coded) {
            ringlab_report::write_figure(&out, &stem, &fig, a.png)?;
        }
        out.complete()?;
    }
    if a.json {
        return pretty(&summary);
    }
    Ok(text::fit_report(&a.response, &fit, sp.as_ref(), summary.units, &sel, &groups))
}

fn coefficient_table(fit: &Fit) -> Table {
    let mut t = Table::new(["term", "coef", "se", "t", "p"]);
    let o = |v: Option<f64>| v.map(Cell::Num).unwrap_or(Cell::Text(String::new()));
    for c in &fit.coefficients {
        t.push(vec![Cell::Text(c.term.clone()), Cell::Num(c.coef), o(c.se), o(c.t), o(c.p)]);
    }
    t
}

fn anova_table(fit: &Fit, groups: &[(String, fit::AnovaRow)]) -> Table {
    let mut t = Table::new(["source", "df", "ss", "ms", "f", "p"]);
    let o = |v: Option<f64>| v.map(Cell::Num).unwrap_or(Cell::Text(String::new()));
    let an = &fit.anova;
    let mut rows = vec![("regression", Some(&an.regression))];
    rows.extend(groups.iter().map(|(n, r)| (n.as_str(), Some(r))));
    rows.extend([
        ("residual", Some(&an.residual)),
        ("lack_of_fit", an.lack_of_fit.as_ref()),
        ("pure_error", an.pure_error.as_ref()),
        ("total", Some(&an.total)),
    ]);
    for (name, r) in rows {
        if let Some(r) = r {
            t.push(vec![Cell::from(name), Cell::from(r.df), Cell::Num(r.ss), o(r.ms), o(r.f), o(r.p)]);
        }
    }
    t
}

fn optimize_cmd(a: &OptimizeArgs) -> Result<String, CliError> {
    let goals = a.goal.iter().map(|g| Goal::parse(g)).collect::<Result<Vec<_>, _>>().map_err(DoeError::from)?;
    let data = folder::read_runs(&a.runs)?;
    let names = factor_names(&a.factors, &data)?;
    let rnames: Vec<String> = goals.iter().map(|g| g.response.clone()).collect();
    let sel = data::select(&data, &names, &rnames)?;
    let (opt, summary) = optimize_selection(&sel, &goals, a.model.into(), a.seed)?;
    if let Some(dir) = &a.out {
        let out = OutputDir::claim(dir, if a.force { Existing::Overwrite } else { Existing::Refuse })?;
        out.write_json("optimum.json", &serde_json::to_value(&summary)?)?;
        out.complete()?;
    }
    if a.json {
        return pretty(&summary);
    }
    Ok(text::optimum_report(&sel, &goals, &opt))
}
