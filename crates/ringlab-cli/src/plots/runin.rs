//! The figures of a running-in study over its schedule, built from the variants' `steps.csv`
//! (so `ringlab run` and `ringlab compare` draw the same thing): one overlay per quantity with
//! a line style, marker and colour per variant and the schedule (rpm, throttle) as a strip
//! under the step axis; measured steps as markers with ± one standard deviation; and the
//! difference of each variant from the first. Columns: docs/outputs.md.

use crate::error::CliError;
use crate::runs::{NumTable, VariantSteps};
use ringlab_common::{Cell, OutputDir, Table};
use ringlab_report::{write_figure, Chart, Figure, Series, StripRow};
use std::path::Path;

/// One overlay: file stem, `steps.csv` column, title, y label (with unit), caption.
pub struct Overlay {
    pub stem: &'static str,
    pub column: &'static str,
    pub title: &'static str,
    pub y_label: &'static str,
    pub caption: &'static str,
}

const fn ov(stem: &'static str, column: &'static str, title: &'static str, y_label: &'static str, caption: &'static str) -> Overlay {
    Overlay { stem, column, title, y_label, caption }
}

/// Every overlay, the three the study is run for first (they open the report).
pub const OVERLAYS: [Overlay; 8] = [
    ov("torque", "brake_torque_Nm", "Brake torque over the schedule", "brake torque (Nm)", "Mean brake torque of each running-in step."),
    ov("top_wear", "top_wear_um", "Top-ring face wear", "wear depth (µm)", "Largest local wear depth of the top-ring face after each step."),
    ov("coolant", "coolant_degC", "Coolant temperature", "coolant (°C)", "Coolant temperature at the end of each step (thermostat and radiator model)."),
    ov("friction_power", "ring_friction_power_W", "Ring-pack friction power", "friction power (W)", "Mean friction power of the three rings in each step."),
    ov("blowby", "blowby_L_per_min", "Blow-by", "blow-by (L/min at 20 °C, 1 atm)", "Mean blow-by into the crankcase in each step."),
    ov("liner_wear", "liner_wear_um", "Liner wear", "wear depth (µm)", "Largest liner wear depth along the stroke after each step."),
    ov("roughness", "top_sigma_um", "Top-ring face roughness", "σ (µm)", "RMS roughness of the top-ring face, decaying with worn depth."),
    ov("top_h_min", "top_h_min_um", "Smallest top-ring film", "h_min (µm)", "Smallest minimum film thickness under the top ring in each step."),
];

/// The figures that open a run's report, and the headings of the others.
pub const HEADLINE: [&str; 3] = ["torque.svg", "top_wear.svg", "coolant.svg"];
pub const GROUPS: [(&str, &[&str]); 3] = [
    ("Differences from the first variant", &["difference_torque.svg", "difference_top_wear.svg", "difference_coolant.svg", "difference_blowby.svg"]),
    ("Friction, gas and film", &["friction_power.svg", "blowby.svg", "top_h_min.svg"]),
    ("Wear and roughness", &["liner_wear.svg", "roughness.svg"]),
];

/// The quantities of the difference plots: (column, stem, title, y label).
pub const DIFFERENCES: [(&str, &str, &str, &str); 4] = [
    ("brake_torque_Nm", "difference_torque", "Brake torque, difference from the first variant", "Δ brake torque (Nm)"),
    ("top_wear_um", "difference_top_wear", "Top-ring wear, difference from the first variant", "Δ wear depth (µm)"),
    ("coolant_degC", "difference_coolant", "Coolant, difference from the first variant", "Δ coolant (K)"),
    ("blowby_L_per_min", "difference_blowby", "Blow-by, difference from the first variant", "Δ blow-by (L/min)"),
];

/// Per-step standard deviations of the measured log (NaN where none).
#[derive(Debug, Clone, Default)]
pub struct MeasuredSpread {
    pub torque: Vec<f64>,
    pub coolant: Vec<f64>,
}

/// The spread of the measured log a run recorded in its `inputs.json` (file and step
/// column); `None` when it recorded none or the log cannot be read any more (the markers
/// are then drawn without error bars).
pub fn measured_spread(run_dir: &Path) -> Option<MeasuredSpread> {
    let inputs: serde_json::Value = serde_json::from_str(&crate::files::read_text(&run_dir.join("inputs.json")).ok()?).ok()?;
    let file = inputs.get("measured")?.get("file")?.as_str()?;
    let step_col = inputs.get("step_column").and_then(|v| v.as_str()).unwrap_or("step");
    let path = Path::new(file);
    let text = crate::files::read_text_lossy(path).ok()?;
    let log = ringlab_metrology::dyno::parse_dyno_log(&text, path, Some(step_col), None).ok()?;
    let stats = ringlab_metrology::dyno::per_step_stats(&log);
    let sd = |name: Option<String>| -> Vec<f64> { stats.iter().map(|s| name.as_deref().and_then(|n| s.channel(n)).map_or(f64::NAN, |c| c.std)).collect() };
    Some(MeasuredSpread { torque: sd(log.torque_Nm().map(|(n, _)| n)), coolant: sd(log.coolant_degC().map(|(n, _)| n)) })
}

/// The schedule of the first variant as strip rows: speed in 1000 rpm and throttle in %.
fn schedule_strip(t: &NumTable) -> Vec<StripRow> {
    let (Some(x), Some(rpm), Some(thr)) = (t.column("step"), t.column("rpm"), t.column("throttle")) else { return Vec::new() };
    let krpm = rpm.iter().map(|r| if r.is_finite() { format!("{}", (r / 100.0).round() / 10.0) } else { String::new() }).collect();
    let pct = thr.iter().map(|v| if v.is_finite() { format!("{}", (v * 100.0).round()) } else { String::new() }).collect();
    vec![StripRow::new("1000 rpm", x.clone(), krpm), StripRow::new("throttle %", x, pct)]
}

fn with_strip(mut c: Chart, t: Option<&NumTable>) -> Chart {
    if let Some(t) = t {
        for r in schedule_strip(t) {
            c = c.strip_row(r);
        }
    }
    c
}

/// The overlay chart of one quantity over the variants (and the measured steps).
pub fn overlay_chart(o: &Overlay, variants: &[VariantSteps], spread: Option<&MeasuredSpread>) -> Chart {
    let mut c = Chart::new(o.title, "step", o.y_label).caption(o.caption).whole_x();
    for v in variants {
        if let (Some(x), Some(y)) = (v.steps.column("step"), v.steps.column(o.column)) {
            c = c.series(Series::line_points(v.name.clone(), x, y));
        }
    }
    // measured means are the same in every variant's table: take the first that has them
    let measured = match o.column {
        "brake_torque_Nm" => Some(("measured_torque_Nm", spread.map(|s| &s.torque))),
        "coolant_degC" => Some(("measured_coolant_degC", spread.map(|s| &s.coolant))),
        _ => None,
    };
    if let Some((col, sd)) = measured {
        if let Some(v) = variants.iter().find(|v| v.steps.column(col).is_some_and(|m| m.iter().any(|x| x.is_finite()))) {
            let (x, y) = (v.steps.column("step").unwrap_or_default(), v.steps.column(col).unwrap_or_default());
            let mut s = Series::points("measured", x, y);
            if let Some(sd) = sd {
                let mut e: Vec<f64> = sd.clone();
                e.resize(s.y.len(), f64::NAN);
                s = s.with_err(e);
                c.caption.push_str(" Measured: step means with ± one standard deviation of the log.");
            }
            c = c.series(s);
        }
    }
    with_strip(c, variants.first().map(|v| &v.steps))
}

/// Per-step differences of each variant from the first: the table (`step`, then
/// `<column>_<variant>_minus_<first>`) the difference plots draw.
pub fn difference_table(variants: &[VariantSteps]) -> Option<Table> {
    let (first, rest) = variants.split_first()?;
    if rest.is_empty() {
        return None;
    }
    let steps = first.steps.column("step")?;
    let mut cols = vec!["step".to_string()];
    let mut data: Vec<Vec<f64>> = Vec::new();
    for (col, ..) in DIFFERENCES {
        let base = first.steps.column(col).unwrap_or_else(|| vec![f64::NAN; steps.len()]);
        for v in rest {
            let y = v.steps.column(col).unwrap_or_default();
            cols.push(format!("{col}_{}_minus_{}", v.name, first.name));
            data.push((0..steps.len()).map(|i| y.get(i).copied().unwrap_or(f64::NAN) - base[i]).collect());
        }
    }
    let mut t = Table::new(cols);
    for (i, s) in steps.iter().enumerate() {
        let mut row = vec![Cell::from(*s)];
        row.extend(data.iter().map(|d| Cell::from(d[i])));
        t.push(row);
    }
    Some(t)
}

/// The difference charts drawn from [`difference_table`]: one per quantity, one line per
/// variant after the first.
pub fn difference_charts(variants: &[VariantSteps]) -> Vec<(&'static str, Chart)> {
    let Some(t) = difference_table(variants) else { return Vec::new() };
    let x = t.column("step").unwrap_or_default();
    let first = &variants[0].name;
    DIFFERENCES
        .iter()
        .map(|(col, stem, title, ylab)| {
            let mut c = Chart::new(*title, "step", *ylab).whole_x().caption(format!("Per-step value of each variant minus that of `{first}` (differences.csv)."));
            for v in &variants[1..] {
                let y = t.column(&format!("{col}_{}_minus_{first}", v.name)).unwrap_or_default();
                c = c.series(Series::line_points(format!("{} − {first}", v.name), x.clone(), y));
            }
            (*stem, with_strip(c, Some(&variants[0].steps)))
        })
        .collect()
}

/// Every schedule figure of a set of variants into `out`, and `differences.csv` with
/// the difference plots when there are two variants or more.
pub fn schedule_plots(out: &OutputDir, variants: &[VariantSteps], spread: Option<&MeasuredSpread>, png: bool) -> Result<(), CliError> {
    for o in &OVERLAYS {
        write_figure(out, o.stem, &Figure::Chart(overlay_chart(o, variants, spread)), png)?;
    }
    if let Some(t) = difference_table(variants) {
        out.write_table("differences.csv", &t)?;
        for (stem, c) in difference_charts(variants) {
            write_figure(out, stem, &Figure::Chart(c), png)?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(name: &str, torque: &[f64]) -> VariantSteps {
        let rows = torque.iter().enumerate().map(|(i, t)| vec![(i + 1) as f64, 5000.0, 0.5, *t, 0.1 * *t]).collect();
        VariantSteps { name: name.into(), steps: NumTable { columns: ["step", "rpm", "throttle", "brake_torque_Nm", "top_wear_um"].map(String::from).to_vec(), rows } }
    }

    #[test]
    fn difference_plot_values_are_the_per_step_differences() {
        let vs = [v("a", &[10.0, 20.0, 30.0]), v("b", &[11.0, 18.0, 30.5]), v("c", &[9.0, 20.0, 31.0])];
        let t = difference_table(&vs).unwrap();
        assert_eq!(t.column("brake_torque_Nm_b_minus_a").unwrap(), vec![1.0, -2.0, 0.5]);
        assert_eq!(t.column("brake_torque_Nm_c_minus_a").unwrap(), vec![-1.0, 0.0, 1.0]);
        let charts = difference_charts(&vs);
        let (stem, torque) = &charts[0];
        assert_eq!(*stem, "difference_torque");
        assert_eq!(torque.series.len(), 2);
        assert_eq!(torque.series[0].y, vec![1.0, -2.0, 0.5]);
        let wear = &charts[1].1;
        for (k, want) in [0.1, -0.2, 0.05].iter().enumerate() {
            assert!((wear.series[0].y[k] - want).abs() < 1e-12);
        }
        // a column a variant does not have is NaN, not zero
        assert!(charts[2].1.series[0].y.iter().all(|y| y.is_nan()));
        assert!(difference_table(&vs[..1]).is_none(), "one variant: nothing to subtract");
        // the schedule strip is under the step axis
        assert_eq!(torque.strip.len(), 2);
        assert_eq!(torque.strip[0].text[0], "5");
        assert_eq!(torque.strip[1].text[0], "50");
    }
}
