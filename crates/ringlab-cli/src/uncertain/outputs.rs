//! The files of an uncertainty folder (docs/outputs.md, "`ringlab uncertain`"): samples.csv,
//! steps.csv, the band plots and summary.json; and the text printed without `--json`.

use super::model::CHANNELS;
use super::spec::Entry;
use super::{Sample, UncertainArgs};
use crate::error::CliError;
use ringlab_common::{Cell, OutputDir, Table};
use ringlab_doe::uncertain::Band;
use ringlab_report::{write_figure, Chart, Figure, Series};
use serde_json::{json, Value};

pub struct Context<'a> {
    pub args: &'a UncertainArgs,
    pub entries: &'a [Entry],
    pub schedule: &'a ringlab_core::schedule::Schedule,
    pub variant: &'a str,
}

pub const PERCENTILE_DEFINITION: &str = "linear interpolation between order statistics (Hyndman & Fan 1996, definition 7: h = (n - 1) p)";

/// Per step, per channel: the band over the runs that finished.
pub fn bands(ctx: &Context, samples: &[Sample]) -> Vec<[Band; 3]> {
    let ok: Vec<&Vec<f64>> = samples.iter().filter_map(|s| s.result.as_ref().ok()).collect();
    (0..ctx.schedule.steps.len())
        .map(|step| {
            let b = |c: usize| Band::of(&ok.iter().map(|r| r[step * CHANNELS.len() + c]).collect::<Vec<_>>());
            [b(0), b(1), b(2)]
        })
        .collect()
}

pub fn write_all(out: &OutputDir, ctx: &Context, samples: &[Sample]) -> Result<Value, CliError> {
    let n_steps = ctx.schedule.steps.len();
    let mut cols = vec!["sample".to_string()];
    cols.extend(ctx.entries.iter().map(|e| e.key.path.clone()));
    cols.extend(["status", "error"].map(String::from));
    cols.extend(CHANNELS.iter().map(|c| format!("final_{}", c.0)));
    let mut t = Table::new(cols);
    for (i, s) in samples.iter().enumerate() {
        let mut row: Vec<Cell> = vec![(i + 1).into()];
        row.extend(s.values.iter().map(|v| Cell::from(*v)));
        match &s.result {
            Ok(r) => {
                row.extend(["ok".into(), "".into()]);
                row.extend((0..CHANNELS.len()).map(|c| Cell::from(r[(n_steps - 1) * CHANNELS.len() + c])));
            }
            Err(e) => {
                row.extend(["failed".into(), e.as_str().into()]);
                row.extend((0..CHANNELS.len()).map(|_| Cell::from(f64::NAN)));
            }
        }
        t.push(row);
    }
    out.write_table("samples.csv", &t)?;

    let bands = bands(ctx, samples);
    let mut cols: Vec<String> = ["step", "rpm", "throttle"].map(String::from).to_vec();
    for c in CHANNELS {
        cols.extend(["p05", "p50", "p95"].map(|p| format!("{}_{p}", c.0)));
    }
    let mut t = Table::new(cols);
    for (i, (st, b)) in ctx.schedule.steps.iter().zip(&bands).enumerate() {
        let mut row: Vec<Cell> = vec![(i + 1).into(), st.rpm.into(), st.throttle.into()];
        for band in b {
            row.extend([band.p05.into(), band.p50.into(), band.p95.into()]);
        }
        t.push(row);
    }
    out.write_table("steps.csv", &t)?;

    let ok = samples.iter().filter(|s| s.result.is_ok()).count();
    let x: Vec<f64> = (1..=n_steps).map(|s| s as f64).collect();
    for (c, (_, stem, what, unit)) in CHANNELS.iter().enumerate() {
        let col = |f: fn(&Band) -> f64| bands.iter().map(|b| f(&b[c])).collect::<Vec<f64>>();
        let chart = Chart::new(format!("{what} of `{}`: median and 5-95 % band over {ok} runs", ctx.variant), "step", format!("{what} ({unit})"))
            .series(Series::line_points("median", x.clone(), col(|b| b.p50)))
            .series(Series::line("95 %", x.clone(), col(|b| b.p95)))
            .series(Series::line("5 %", x.clone(), col(|b| b.p05)))
            .caption(format!("Per step, the 5 %, 50 % and 95 % percentiles over {ok} Latin-hypercube runs of the uncertain keys ({}), {PERCENTILE_DEFINITION}.", ctx.entries.iter().map(|e| e.key.path.as_str()).collect::<Vec<_>>().join(", ")))
            .x_range(0.5, n_steps as f64 + 0.5);
        write_figure(out, stem, &Figure::Chart(chart), ctx.args.flags.png)?;
    }

    let keys: Vec<Value> = ctx.entries.iter().map(|e| json!({"key": e.key.path, "unit": e.key.unit, "configured": e.key.start, "support": [e.key.lo, e.key.hi], "distribution": e.dist})).collect();
    let failed: Vec<Value> = samples.iter().enumerate().filter_map(|(i, s)| s.result.as_ref().err().map(|e| json!({"sample": i + 1, "error": e}))).collect();
    let mut last = serde_json::Map::new();
    if let Some(b) = bands.last() {
        for (c, ch) in CHANNELS.iter().enumerate() {
            last.insert(ch.0.into(), json!(b[c]));
        }
    }
    let s = json!({
        "study": "uncertain",
        "ringlab_version": env!("CARGO_PKG_VERSION"),
        "variant": ctx.variant,
        "schedule": ctx.schedule.name,
        "steps": n_steps,
        "design": "latin hypercube",
        "seed": ctx.args.seed,
        "samples": samples.len(),
        "runs_ok": ok,
        "failed": failed,
        "percentiles": PERCENTILE_DEFINITION,
        "keys": keys,
        "final_step": Value::Object(last),
    });
    out.write_json("summary.json", &s)?;
    Ok(s)
}

/// The text printed without `--json`: the last step's band of each output.
pub fn text(ctx: &Context, samples: &[Sample]) -> String {
    let ok = samples.iter().filter(|s| s.result.is_ok()).count();
    let mut s = format!("uncertainty of `{}` over {} Latin-hypercube samples ({} runs finished)\n", ctx.variant, samples.len(), ok);
    if let Some(b) = bands(ctx, samples).last() {
        s.push_str(&format!("last step ({}): 5 % / median / 95 %\n", ctx.schedule.steps.len()));
        for (c, (name, _, _, unit)) in CHANNELS.iter().enumerate() {
            let r = |v: f64| ringlab_common::units::round_sig(v, 5);
            s.push_str(&format!("  {name:<16} {} / {} / {} {unit}\n", r(b[c].p05), r(b[c].p50), r(b[c].p95)));
        }
    }
    for (i, smp) in samples.iter().enumerate() {
        if let Err(e) = &smp.result {
            s.push_str(&format!("warning: sample {} failed and is left out of the bands: {e}\n", i + 1));
        }
    }
    s
}
