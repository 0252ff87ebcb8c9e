//! Writing the running-in study: per-variant tables and plots, the overlays over variants,
//! and reading the measured dynamometer log it is compared with.

use crate::error::CliError;
use ringlab_common::{Cell, OutputDir, Table};
use ringlab_core::study::runin::{MeasuredSteps, RunInState, ThermalColumns, VariantRun};
use ringlab_report::{write_figure, Chart, Figure, Series};
use std::path::Path;

/// Read a dynamometer log's per-step means; steps are matched by order of first appearance
/// (step labels 1..N).
pub fn read_measured(path: &Path, step_column: Option<&str>, n_steps: usize) -> Result<MeasuredSteps, CliError> {
    let text = crate::files::read_text_lossy(path)?;
    let log = ringlab_metrology::dyno::parse_dyno_log(&text, path, Some(step_column.unwrap_or("step")), None)?;
    let stats = ringlab_metrology::dyno::per_step_stats(&log);
    let torque = log.torque_Nm().map(|(n, _)| n);
    let coolant = log.coolant_degC().map(|(n, _)| n);
    if torque.is_none() && coolant.is_none() {
        return Err(CliError::msg(format!("--measured `{}`: no torque (torque_Nm) or coolant (coolant_degC) column", path.display())));
    }
    let mut t = vec![None; n_steps];
    let mut c = vec![None; n_steps];
    for (i, s) in stats.iter().enumerate().take(n_steps) {
        if let Some(n) = &torque {
            t[i] = s.channel(n).map(|x| x.mean);
        }
        if let Some(n) = &coolant {
            c[i] = s.channel(n).map(|x| x.mean);
        }
    }
    if stats.len() != n_steps {
        crate::errln!("warning: --measured `{}` has {} steps, the schedule {}: steps are matched in order", path.display(), stats.len(), n_steps);
    }
    Ok(MeasuredSteps { torque_nm: t, coolant_degc: c, file: path.display().to_string() })
}

fn opt(v: Option<f64>) -> Cell {
    Cell::from(v.unwrap_or(f64::NAN))
}

/// Whether [`write_variant_tables`] writes rotation.csv or keeps the one on disk.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Trace {
    Write,
    Keep,
}

/// steps.csv, history.csv and (with [`Trace::Write`]) rotation.csv of one variant.
pub fn write_variant_tables(dir: &OutputDir, s: &RunInState, measured: Option<&MeasuredSteps>, trace: Trace) -> Result<(), CliError> {
    let mut cols = vec![
        "step", "rpm", "throttle", "duration_min", "brake_torque_Nm", "indicated_torque_Nm", "ring_friction_power_W", "ring_fmep_bar", "blowby_L_per_min",
        "coolant_degC", "liner_tdc_degC", "top_ring_degC", "top_h_min_um", "top_wear_um", "second_wear_um", "liner_wear_um", "top_sigma_um", "coating_left_um",
        "top_hot_gap_mm", "top_rotation_rad", "second_rotation_rad", "gap_separation_deg", "wear_updates", "cycles", "top_angle_rad", "second_angle_rad",
        "top_drift_rad_per_cycle", "second_drift_rad_per_cycle", "top_at_rest", "second_at_rest",
        "liner_sigma_um", "top_lambda_firing_tdc", "top_boundary_share", "second_boundary_share", "oil_boundary_share",
    ];
    cols.extend(ThermalColumns::NAMES);
    if measured.is_some() {
        cols.extend(["measured_torque_Nm", "torque_error_Nm", "measured_coolant_degC", "coolant_error_K"]);
    }
    let mut t = Table::new(cols);
    for r in &s.steps {
        let mut row: Vec<Cell> = vec![
            r.step.into(),
            r.rpm.into(),
            r.throttle.into(),
            r.duration_min.into(),
            r.brake_torque_nm.into(),
            r.indicated_torque_nm.into(),
            r.ring_friction_power_w.into(),
            r.ring_fmep_bar.into(),
            r.blowby_l_per_min.into(),
            r.coolant_degc.into(),
            r.liner_tdc_degc.into(),
            r.top_ring_degc.into(),
            r.top_h_min_um.into(),
            r.top_wear_um.into(),
            r.second_wear_um.into(),
            r.liner_wear_um.into(),
            r.top_sigma_um.into(),
            r.coating_left_um.into(),
            r.top_hot_gap_mm.into(),
            r.top_rotation_rad.into(),
            r.second_rotation_rad.into(),
            r.gap_separation_deg.into(),
            r.wear_updates.into(),
            r.cycles.into(),
            r.top_angle_rad.into(),
            r.second_angle_rad.into(),
            r.top_drift_rad_per_cycle.into(),
            r.second_drift_rad_per_cycle.into(),
            r.top_at_rest.into(),
            r.second_at_rest.into(),
            r.liner_sigma_um.into(),
            r.top_lambda_firing_tdc.into(),
            r.boundary_share[0].into(),
            r.boundary_share[1].into(),
            r.boundary_share[2].into(),
        ];
        row.extend(r.thermal.values().map(Cell::from));
        if let Some(m) = measured {
            let tm = m.torque(r.step);
            let cm = m.coolant(r.step);
            row.push(opt(tm));
            row.push(opt(tm.map(|x| r.brake_torque_nm - x)));
            row.push(opt(cm));
            row.push(opt(cm.map(|x| r.coolant_degc - x)));
        }
        t.push(row);
    }
    dir.write_table("steps.csv", &t)?;
    let mut hcols = vec![
        "step", "update", "time_min", "cycles", "rpm", "throttle", "brake_torque_Nm", "ring_friction_power_W", "coolant_degC", "top_h_min_um", "top_wear_um",
        "liner_wear_um", "top_sigma_um", "coating_left_um", "blowby_L_per_min", "top_rotation_rad", "top_angle_rad", "top_drift_rad_per_cycle", "top_at_rest",
        "gap_separation_deg",
    ];
    hcols.extend(ThermalColumns::NAMES);
    let mut h = Table::new(hcols);
    for r in &s.history {
        let mut row: Vec<Cell> = vec![
            r.step.into(),
            r.update.into(),
            r.time_min.into(),
            r.cycles.into(),
            r.rpm.into(),
            r.throttle.into(),
            r.brake_torque_nm.into(),
            r.ring_friction_power_w.into(),
            r.coolant_degc.into(),
            r.top_h_min_um.into(),
            r.top_wear_um.into(),
            r.liner_wear_um.into(),
            r.top_sigma_um.into(),
            r.coating_left_um.into(),
            r.blowby_l_per_min.into(),
            r.top_rotation_rad.into(),
            r.top_angle_rad.into(),
            r.top_drift_rad_per_cycle.into(),
            r.top_at_rest.into(),
            r.gap_separation_deg.into(),
        ];
        row.extend(r.thermal.values().map(Cell::from));
        h.push(row);
    }
    dir.write_table("history.csv", &h)?;
    if trace == Trace::Write && !s.rotation_trace.is_empty() {
        dir.write_table("rotation.csv", &ringlab_rotation::trace_table(&s.rotation_trace, 0.0, s.rotation_trace_step_rad))?;
    }
    Ok(())
}

/// Plots of one variant (its own folder).
pub fn variant_plots(dir: &OutputDir, s: &RunInState, png: bool) -> Result<(), CliError> {
    if !s.rotation_trace.is_empty() {
        let dx = s.rotation_trace_step_rad;
        let x: Vec<f64> = (1..=s.rotation_trace.len()).map(|i| i as f64 * dx).collect();
        let y: Vec<f64> = s.rotation_trace.iter().map(|r| r.angle_rad).collect();
        let c = Chart::new("Top-ring rotation over the first cycles", "crank rotation (rad)", "ring angle (rad)")
            .series(Series::line("top ring", x, y))
            .caption("Rotation of the top ring about the cylinder axis over the first cycles of step 1 (stick-slip on the groove flank).");
        write_figure(dir, "rotation_trace", &Figure::Chart(c), png)?;
    }
    let x: Vec<f64> = s.history.iter().map(|h| h.time_min).collect();
    let c = Chart::new("Wear growth", "time (min)", "wear depth (µm)")
        .series(Series::line("top ring face", x.clone(), s.history.iter().map(|h| h.top_wear_um).collect()))
        .series(Series::line("liner", x.clone(), s.history.iter().map(|h| h.liner_wear_um).collect()))
        .caption("Largest local wear depth of the top-ring face and of the liner at each wear update.");
    write_figure(dir, "wear_history", &Figure::Chart(c), png)?;
    Ok(())
}

/// Overlay plots over the schedule, one line per variant (and measured, when given), and
/// the difference plots: drawn from the variants' `steps.csv` (crate::plots::runin).
pub fn overlay_plots(out: &OutputDir, done: &[VariantRun], measured: Option<&MeasuredSteps>, png: bool) -> Result<(), CliError> {
    let names: Vec<String> = done.iter().map(|r| r.name.clone()).collect();
    let variants = crate::runs::read_variants(out.path(), &names)?;
    let spread = measured.and_then(|_| crate::plots::runin::measured_spread(out.path()));
    crate::plots::runin::schedule_plots(out, &variants, spread.as_ref(), png)
}
