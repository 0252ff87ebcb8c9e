//! The figures of each study, built through `ringlab-report`. The cycle plots here are built
//! from the cycle's table (so a plot shows exactly what the CSV holds; series whose columns a
//! study did not produce are left out); the other studies have a module each.

pub mod conform;
pub mod doe;
pub mod fem;
pub mod metrology;
pub mod runin;
pub mod thin;

use crate::error::CliError;
use ringlab_common::{Cell, OutputDir, Table};
use ringlab_report::{write_figure, Chart, Figure, Series};

/// One chart of `y` columns against column `x`; `None` when none of the columns exist.
pub fn table_chart(t: &Table, x: &str, ys: &[(&str, &str)], title: &str, x_label: &str, y_label: &str, caption: &str) -> Option<Chart> {
    let xs = t.column(x)?;
    let mut chart = Chart::new(title, x_label, y_label).caption(caption);
    let mut any = false;
    for (col, label) in ys {
        if let Some(y) = t.column(col) {
            chart = chart.series(Series::line(*label, xs.clone(), y));
            any = true;
        }
    }
    any.then_some(chart)
}

fn put(out: &OutputDir, stem: &str, chart: Option<Chart>, png: bool) -> Result<(), CliError> {
    if let Some(c) = chart {
        // every cycle plot runs from -360 to 360 deg around firing TDC (see around_firing_tdc)
        write_figure(out, stem, &Figure::Chart(c.x_range(-360.0, 360.0)), png)?;
    }
    Ok(())
}

/// The cycle table with its crank angle shifted to -360 … 360 deg around firing TDC: the
/// rows at 360 … 720 deg come first as -360 … 0, so combustion is not split across the
/// ends of the plot; the first row (the cycle is periodic) is repeated at +360 to close it.
/// cycle.csv itself keeps 0 … 720 (docs/outputs.md).
pub fn around_firing_tdc(t: &Table, x: &str) -> Table {
    let Some(i) = t.columns.iter().position(|c| c == x) else { return t.clone() };
    let Some(xs) = t.column(x) else { return t.clone() };
    let shifted: Vec<f64> = xs.iter().map(|a| if *a >= 360.0 { a - 720.0 } else { *a }).collect();
    let mut order: Vec<usize> = (0..t.rows.len()).collect();
    order.sort_by(|a, b| shifted[*a].total_cmp(&shifted[*b]));
    let mut out = Table::new(t.columns.clone());
    for k in &order {
        let mut row = t.rows[*k].clone();
        row[i] = Cell::from(shifted[*k]);
        out.push(row);
    }
    if let Some(first) = order.first() {
        if shifted[*first] <= -360.0 {
            let mut row = t.rows[*first].clone();
            row[i] = Cell::from(360.0);
            out.push(row);
        }
    }
    out
}

/// Plots of `ringlab cycle` over crank angle.
pub fn cycle_plots(out: &OutputDir, t: &Table, png: bool) -> Result<(), CliError> {
    let x = "crank_deg";
    let t = &around_firing_tdc(t, x);
    let xl = "crank angle from firing TDC (°)";
    put(
        out,
        "pressures",
        table_chart(t, x, &[("cylinder_pressure_bar", "cylinder")], "Cylinder pressure", xl, "pressure (bar)", "Gas pressure in the combustion chamber over the cycle, -360 to 360° around firing TDC (0)."),
        png,
    )?;
    put(
        out,
        "land_pressures",
        table_chart(
            t,
            x,
            &[
                ("p_top_land_bar", "top land"),
                ("p_behind_top_bar", "behind top ring"),
                ("p_second_land_bar", "second land"),
                ("p_behind_second_bar", "behind second ring"),
                ("p_third_land_bar", "third land"),
            ],
            "Ring-pack pressures",
            xl,
            "pressure (bar)",
            "Gas pressure in the ring-pack volumes (lands and the grooves behind the rings), on their own axis: the cylinder pressure is in pressures.svg.",
        ),
        png,
    )?;
    put(out, "gas_temperature", table_chart(t, x, &[("gas_temperature_K", "cylinder gas")], "Cylinder gas temperature", xl, "temperature (K)", "Single-zone gas temperature from the ideal gas law."), png)?;
    put(
        out,
        "inertia",
        table_chart(
            t,
            x,
            &[("inertia_primary_N", "primary"), ("inertia_secondary_N", "secondary"), ("inertia_total_N", "total (exact)")],
            "Reciprocating inertia force",
            xl,
            "force towards the head (N)",
            "Inertia force of the reciprocating mass: primary and secondary harmonics and the exact total.",
        ),
        png,
    )?;
    put(out, "piston_velocity", table_chart(t, x, &[("piston_velocity_m_per_s", "velocity")], "Piston velocity", xl, "velocity towards the head (m/s)", "Exact slider-crank piston velocity."), png)?;
    put(
        out,
        "side_thrust",
        table_chart(t, x, &[("side_thrust_N", "side thrust")], "Piston side thrust", xl, "side thrust (N)", "Side force of the piston on the liner; its sign sets the piston tilt."),
        png,
    )?;
    put(out, "piston_tilt", table_chart(t, x, &[("piston_tilt_deg", "tilt")], "Piston tilt", xl, "tilt (°)", "Piston tilt following the side thrust, changing side smoothly at reversals."), png)?;
    put(
        out,
        "film_thickness",
        table_chart(t, x, &[("top_h_min_um", "top ring"), ("second_h_min_um", "second ring"), ("oil_h_min_um", "oil ring")], "Minimum oil film thickness", xl, "h_min (µm)", "Minimum film thickness under each ring over the cycle."),
        png,
    )?;
    put(
        out,
        "ring_friction",
        table_chart(t, x, &[("top_friction_N", "top ring"), ("second_friction_N", "second ring"), ("oil_friction_N", "oil ring")], "Ring friction force", xl, "friction on the ring (N)", "Viscous plus boundary friction force of each ring."),
        png,
    )?;
    put(
        out,
        "asperity_share",
        table_chart(
            t,
            x,
            &[("top_asperity_load_share", "top ring"), ("second_asperity_load_share", "second ring"), ("oil_asperity_load_share", "oil ring")],
            "Asperity share of the ring load",
            xl,
            "asperity load / total load (-)",
            "Share of each ring's radial load carried by asperity contact (mixed lubrication).",
        ),
        png,
    )?;
    put(
        out,
        "ring_lift",
        table_chart(t, x, &[("top_lift_um", "top ring"), ("second_lift_um", "second ring")], "Ring lift in the groove", xl, "lift from the lower flank (µm)", "Axial position of each ring between its groove flanks."),
        png,
    )?;
    put(out, "blowby", table_chart(t, x, &[("blowby_g_per_s", "blow-by")], "Blow-by into the crankcase", xl, "mass flow (g/s)", "Gas flow from the third land into the crankcase."), png)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cycle_rows_are_shifted_around_firing_tdc_and_closed() {
        let mut t = Table::new(["crank_deg", "p_bar"]);
        for (a, p) in [(0.0, 50.0), (180.0, 2.0), (360.0, 1.0), (540.0, 1.5)] {
            t.push(vec![Cell::from(a), Cell::from(p)]);
        }
        let s = around_firing_tdc(&t, "crank_deg");
        assert_eq!(s.column("crank_deg").unwrap(), vec![-360.0, -180.0, 0.0, 180.0, 360.0]);
        assert_eq!(s.column("p_bar").unwrap(), vec![1.0, 1.5, 50.0, 2.0, 1.0]);
    }
}
