//! The files of a calibration folder (docs/outputs.md, "calibrate"): parameters.csv,
//! correlation.csv, residuals.csv, prediction.csv, the fit and prediction plots,
//! fitted.toml and summary.json; and the text printed without `--json`.

use super::keys::{with_values, FitKey};
use super::measured::{Channel, StepObservation};
use super::predict::Prediction;
use super::CalibrateArgs;
use crate::error::CliError;
use ringlab_common::{Cell, OutputDir, Table};
use ringlab_doe::calibrate::{propagate, FitResult, SigmaScale};
use ringlab_report::{write_figure, Chart, Figure, Series};
use serde_json::{json, Value};

pub struct Context<'a> {
    pub args: &'a CalibrateArgs,
    pub keys: &'a [FitKey],
    pub observations: &'a [StepObservation],
    pub base: &'a toml::Value,
    pub schedule: &'a ringlab_core::schedule::Schedule,
    pub variant: &'a str,
}

/// Pairs whose correlation exceeds this in size are reported: the data barely tell them
/// apart (docs/calibrate.md, "Identifiability").
pub const STRONG_CORRELATION: f64 = 0.9;

/// Per observation: the band of the fitted mean from the parameters, and the prediction
/// band of a new step mean (the parameters' band and the scatter the fit assumes for one
/// step mean, s² σᵢ²).
fn bands(fit: &FitResult, obs: &[StepObservation]) -> (Vec<f64>, Vec<f64>) {
    let band = propagate(&fit.jacobian, &fit.covariance);
    let pred = band.iter().zip(obs).map(|(b, o)| (b * b + fit.covariance.scale * o.obs.sigma * o.obs.sigma).sqrt()).collect();
    (band, pred)
}

fn strong_pairs(keys: &[FitKey], corr: &[Vec<f64>]) -> Vec<Value> {
    let mut v = Vec::new();
    for i in 0..keys.len() {
        for j in i + 1..keys.len() {
            if corr[i][j].abs() > STRONG_CORRELATION {
                v.push(json!({"keys": [keys[i].path, keys[j].path], "correlation": corr[i][j]}));
            }
        }
    }
    v
}

fn plot(out: &OutputDir, stem: &str, title: &str, ch: Channel, rows: &[(usize, Option<f64>, f64, f64)], fitted_label: &str, caption: &str, png: bool) -> Result<(), CliError> {
    if rows.is_empty() {
        return Ok(());
    }
    let x: Vec<f64> = rows.iter().map(|r| r.0 as f64).collect();
    let y: Vec<f64> = rows.iter().map(|r| r.2).collect();
    let ylab = match ch {
        Channel::Torque => "brake torque (Nm)",
        Channel::Coolant => "coolant (degC)",
    };
    let mut c = Chart::new(title, "step", ylab)
        .series(Series::line_points(fitted_label, x.clone(), y.clone()))
        .series(Series::line("+2 sigma", x.clone(), rows.iter().map(|r| r.2 + 2.0 * r.3).collect()))
        .series(Series::line("-2 sigma", x.clone(), rows.iter().map(|r| r.2 - 2.0 * r.3).collect()))
        .caption(caption)
        // half a step of margin, so the first and last step means are not on the frame
        .x_range(0.5, x.iter().copied().fold(1.0, f64::max) + 0.5);
    let m: Vec<(f64, f64)> = rows.iter().filter_map(|r| r.1.map(|v| (r.0 as f64, v))).collect();
    if !m.is_empty() {
        c = c.series(Series::points("measured", m.iter().map(|p| p.0).collect(), m.iter().map(|p| p.1).collect()));
    }
    write_figure(out, stem, &Figure::Chart(c), png)?;
    Ok(())
}

pub fn write_all(out: &OutputDir, ctx: &Context, fit: &FitResult, pred: Option<&Prediction>) -> Result<Value, CliError> {
    let png = ctx.args.flags.png;
    let se = fit.covariance.standard_errors();
    let corr = fit.covariance.correlation();
    let mut t = Table::new(["key", "unit", "start", "low", "high", "value", "std_error", "at_bound"]);
    for (i, k) in ctx.keys.iter().enumerate() {
        t.push(vec![k.path.as_str().into(), k.unit.as_str().into(), k.start.into(), k.lo.into(), k.hi.into(), fit.x[i].into(), se[i].into(), fit.at_bound[i].into()]);
    }
    out.write_table("parameters.csv", &t)?;
    let mut cols = vec!["key".to_string()];
    cols.extend(ctx.keys.iter().map(|k| k.path.clone()));
    let mut t = Table::new(cols);
    for (i, k) in ctx.keys.iter().enumerate() {
        let mut row: Vec<Cell> = vec![k.path.as_str().into()];
        row.extend(corr[i].iter().map(|v| Cell::from(*v)));
        t.push(row);
    }
    out.write_table("correlation.csv", &t)?;
    let (band, predsd) = bands(fit, ctx.observations);
    let mut t = Table::new(["step", "channel", "measured", "sigma", "samples", "fitted", "residual", "weighted_residual", "fit_sd", "prediction_sd"]);
    for (i, o) in ctx.observations.iter().enumerate() {
        let r = fit.outputs[i] - o.obs.value;
        t.push(vec![o.step.into(), o.channel.name().into(), o.obs.value.into(), o.obs.sigma.into(), o.samples.into(), fit.outputs[i].into(), r.into(), (r / o.obs.sigma).into(), band[i].into(), predsd[i].into()]);
    }
    out.write_table("residuals.csv", &t)?;
    for ch in [Channel::Torque, Channel::Coolant] {
        let rows: Vec<(usize, Option<f64>, f64, f64)> = ctx.observations.iter().enumerate().filter(|(_, o)| o.channel == ch).map(|(i, o)| (o.step, Some(o.obs.value), fit.outputs[i], predsd[i])).collect();
        let stem = format!("fit_{}", if ch == Channel::Torque { "torque" } else { "coolant" });
        plot(out, &stem, &format!("Calibrated {}: measured and fitted per step", if ch == Channel::Torque { "brake torque" } else { "coolant temperature" }), ch, &rows, "fitted", "Fitted step means with the +-2 sigma prediction band of a step mean (parameter covariance propagated through the Jacobian, plus the scatter the fit assumes for one step mean); points: the measured step means.", png)?;
    }
    if let Some(p) = pred {
        let mut t = Table::new(["step", "channel", "predicted", "band_sd", "measured", "sigma", "error", "total_sd", "z"]);
        for r in &p.rows {
            let z = r.error.map_or(f64::NAN, |e| e / r.total_sd());
            t.push(vec![r.step.into(), r.channel.name().into(), r.predicted.into(), r.band_sd.into(), r.measured.unwrap_or(f64::NAN).into(), r.sigma.unwrap_or(f64::NAN).into(), r.error.unwrap_or(f64::NAN).into(), r.total_sd().into(), z.into()]);
        }
        out.write_table("prediction.csv", &t)?;
        for ch in [Channel::Torque, Channel::Coolant] {
            let rows: Vec<_> = p.rows.iter().filter(|r| r.channel == ch).map(|r| (r.step, r.measured, r.predicted, r.band_sd)).collect();
            let stem = format!("predict_{}", if ch == Channel::Torque { "torque" } else { "coolant" });
            plot(out, &stem, &format!("Predicted {} of `{}`", if ch == Channel::Torque { "brake torque" } else { "coolant temperature" }, p.variant), ch, &rows, "predicted", "Prediction of the other build with the fitted values; +-2 sigma band from the parameter covariance propagated through the Jacobian of the predicted outputs (linearised); points: its measured step means.", png)?;
        }
    }
    let fitted = with_values(ctx.base, ctx.keys, &fit.x).map_err(CliError::msg)?;
    let mut head = format!("# ringlab configuration calibrated by `ringlab calibrate` (ringlab {}) on `{}`, variant `{}`\n", env!("CARGO_PKG_VERSION"), ctx.args.measured.display(), ctx.variant);
    for (i, k) in ctx.keys.iter().enumerate() {
        head.push_str(&format!("#   {} = {} +- {} (standard error)\n", k.path, k.show(ringlab_common::units::round_sig(fit.x[i], 6)), ringlab_common::units::round_sig(se[i], 3)));
    }
    out.write_bytes("fitted.toml", format!("{head}{}", toml::to_string(&fitted).map_err(|e| CliError::msg(e.to_string()))?).as_bytes())?;

    let keys: Vec<Value> = ctx.keys.iter().enumerate().map(|(i, k)| json!({"key": k.path, "unit": k.unit, "start": k.start, "low": k.lo, "high": k.hi, "value": fit.x[i], "std_error": se[i], "at_bound": fit.at_bound[i]})).collect();
    let mut s = json!({
        "study": "calibrate",
        "ringlab_version": env!("CARGO_PKG_VERSION"),
        "variant": ctx.variant,
        "measured_file": ctx.args.measured.display().to_string(),
        "schedule": ctx.schedule.name,
        "observations": ctx.observations.len(),
        "weights": ctx.args.weights,
        "keys": keys,
        "chi2": fit.chi2,
        "dof": fit.dof,
        "residual_variance": if fit.dof > 0 { json!(fit.chi2 / fit.dof as f64) } else { Value::Null },
        "covariance_scaled_by": fit.covariance.scaled_by,
        "covariance_scale": fit.covariance.scale,
        "covariance_singular": fit.covariance.singular,
        "covariance": fit.covariance.matrix,
        "correlation": corr,
        "strongly_correlated": strong_pairs(ctx.keys, &corr),
        "iterations": fit.iterations,
        "evaluations": fit.evaluations,
        "stop": fit.stop,
    });
    if let Some(p) = pred {
        let mut m = serde_json::Map::new();
        m.insert("variant".into(), json!(p.variant));
        for ch in [Channel::Torque, Channel::Coolant] {
            if let Some(sc) = p.scores(ch) {
                m.insert(ch.name().into(), json!(sc));
            }
        }
        s["prediction"] = Value::Object(m);
    }
    out.write_json("summary.json", &s)?;
    Ok(s)
}

/// The text printed without `--json`.
pub fn text(ctx: &Context, fit: &FitResult, pred: Option<&Prediction>) -> String {
    let se = fit.covariance.standard_errors();
    let mut s = format!("calibration of `{}` on {} step values: chi2 = {:.4} with {} degrees of freedom\n", ctx.variant, ctx.observations.len(), fit.chi2, fit.dof);
    let scaled = match fit.covariance.scaled_by {
        SigmaScale::Residual => format!("scaled by the residual variance chi2/dof = {:.4}", fit.covariance.scale),
        SigmaScale::Absolute => "not scaled (the measured spreads taken as absolute)".to_string(),
    };
    s.push_str(&format!("standard errors from (J^T W J)^-1, {scaled}\n"));
    let w = ctx.keys.iter().map(|k| k.path.len()).max().unwrap_or(3).max(3);
    for (i, k) in ctx.keys.iter().enumerate() {
        let note = if fit.at_bound[i] { "  (at a bound: no standard error)" } else { "" };
        s.push_str(&format!("  {:<w$}  {:>12} +- {:<10} (start {}){note}\n", k.path, k.show(ringlab_common::units::round_sig(fit.x[i], 6)), ringlab_common::units::round_sig(se[i], 3), k.show(k.start)));
    }
    if fit.covariance.singular {
        s.push_str("warning: J^T W J is singular: the data do not determine every key (fit fewer keys)\n");
    }
    let corr = fit.covariance.correlation();
    for v in strong_pairs(ctx.keys, &corr) {
        s.push_str(&format!("warning: {} and {} are strongly correlated ({:.3}): the log barely tells them apart\n", v["keys"][0].as_str().unwrap_or(""), v["keys"][1].as_str().unwrap_or(""), v["correlation"].as_f64().unwrap_or(f64::NAN)));
    }
    if let Some(p) = pred {
        for ch in [Channel::Torque, Channel::Coolant] {
            if let Some(sc) = p.scores(ch) {
                s.push_str(&format!(
                    "prediction of `{}`: {} RMS error {:.3} {} over {} steps; inside +-2 sigma: {:.0} % of the parameter band, {:.0} % with the measured scatter added\n",
                    p.variant,
                    ch.name(),
                    sc.rms_error,
                    ch.unit(),
                    sc.steps,
                    sc.share_inside_band * 100.0,
                    sc.share_inside_total * 100.0
                ));
            }
        }
    }
    s
}
