//! What a study prints on stdout without `--json`: its summary as curated tables.
//!
//! The summary object is nested (per variant, per substrate, per ring height, per chamfer);
//! a flat key listing would drop exactly the results a user runs the study for. Each study
//! whose summary holds rows gets a table per row kind: the engineering quantities first,
//! each column headed by a name and its unit; solver diagnostics (cycles, wall time, mesh
//! size, residuals) in a separate block after them. The column keys are those of
//! `summary.json`, so `--json` and docs/outputs.md name the same numbers.

use serde_json::{Map, Value};
use std::fmt::Write as _;

/// One table column: two header lines (quantity, unit) and the summary key of each row.
struct Col {
    title: &'static str,
    unit: &'static str,
    key: &'static str,
}

const fn col(title: &'static str, unit: &'static str, key: &'static str) -> Col {
    Col { title, unit, key }
}

/// A titled table over rows of a summary: the first column names the row.
struct TableSpec {
    title: &'static str,
    cols: &'static [Col],
}

const RUN_PERFORMANCE: TableSpec = TableSpec {
    title: "performance over the schedule",
    cols: &[
        col("torque mean", "Nm", "torque_mean_Nm"),
        col("torque max", "Nm", "torque_max_Nm"),
        col("torque std", "Nm", "torque_std_Nm"),
        col("ring friction", "W (mean)", "ring_friction_power_mean_W"),
        col("coolant", "°C (mean)", "coolant_mean_degC"),
        col("blow-by", "L/min (mean)", "blowby_mean_L_per_min"),
    ],
};

const RUN_WEAR: TableSpec = TableSpec {
    title: "wear at the end",
    cols: &[
        col("top wear", "µm", "top_wear_final_um"),
        col("liner wear", "µm", "liner_wear_final_um"),
        col("top sigma", "µm", "top_sigma_final_um"),
        col("coating left", "µm (min)", "coating_left_min_um"),
    ],
};

const RUN_ROTATION: TableSpec = TableSpec {
    title: "ring rotation at the end",
    cols: &[
        col("top rotation", "rad", "top_total_rotation_rad"),
        col("2nd rotation", "rad", "second_total_rotation_rad"),
        col("gap separation", "deg", "gap_separation_final_deg"),
        col("gap sep. min", "deg", "gap_separation_min_deg"),
        col("top at rest", "steps", "top_steps_at_rest"),
    ],
};

const RUN_MEASURED: TableSpec = TableSpec {
    title: "against the measured log (simulated - measured)",
    cols: &[
        col("torque error", "Nm (mean)", "torque_error_mean_Nm"),
        col("torque error", "Nm (rms)", "torque_error_rms_Nm"),
        col("coolant error", "K (mean)", "coolant_error_mean_K"),
    ],
};

const RUN_SOLVER: TableSpec = TableSpec {
    title: "solver",
    cols: &[col("simulated", "min", "simulated_minutes"), col("cycles", "simulated", "cycles_simulated"), col("wall time", "s", "wall_seconds")],
};

const THERMAL: TableSpec = TableSpec {
    title: "coated top ring heated over the schedule, per substrate",
    cols: &[
        col("face u_r max", "µm", "face_u_r_max_um"),
        col("back u_r max", "µm", "back_u_r_max_um"),
        col("coating VM max", "MPa", "coating_von_mises_max_MPa"),
        col("interface shear", "MPa (max)", "interface_shear_max_MPa"),
        col("restraint face", "% (hottest)", "restraint_face_pct_at_hottest"),
        col("restraint back", "% (hottest)", "restraint_back_pct_at_hottest"),
        col("hottest at", "s", "hottest_time_s"),
    ],
};

const SWEEP: TableSpec = TableSpec {
    title: "top-ring height sweep",
    cols: &[
        col("drift", "rad/cycle", "drift_rad_per_cycle"),
        col("peak-to-peak", "rad", "peak_to_peak_rad"),
        col("at rest", "", "at_rest"),
        col("rest angle", "rad", "rest_angle_rad"),
        col("periodic", "", "periodic"),
    ],
};

const SWEEP_SOLVER: TableSpec = TableSpec { title: "solver", cols: &[col("cycles", "simulated", "cycles_simulated")] };

const CHAMFER: TableSpec = TableSpec {
    title: "per chamfer, worst over the engine speeds",
    cols: &[
        col("depth", "mm", "chamfer_depth_mm"),
        col("von Mises max", "MPa", "von_mises_max_MPa"),
        col("coating VM max", "MPa", "coating_von_mises_max_MPa"),
        col("interface shear", "MPa (max)", "interface_shear_max_MPa"),
        col("at speed", "rpm", "rpm_of_interface_shear_max"),
        col("cuts substrate", "", "cuts_into_substrate"),
    ],
};

const CHAMFER_SOLVER: TableSpec = TableSpec { title: "solver", cols: &[col("mesh", "dofs", "n_dofs")] };

/// Keys that describe how a result was computed rather than the engine: listed after the
/// engineering quantities in the flat listing.
fn is_diagnostic(key: &str) -> bool {
    const EXACT: &[&str] = &["study", "ringlab_version", "refine", "crank_resolution_deg", "wall_seconds", "cycles_simulated", "simulated_minutes", "n_dofs"];
    EXACT.contains(&key) || key.starts_with("coupling_") || key.ends_with("_residual") || key.ends_with("_film_cycles") || key.ends_with("_cycles")
}

/// The engineering tables of a `ringlab run` summary (one row per variant), as the report
/// shows them first: the same columns and numbers as the terminal, without the solver block.
pub fn run_results(summary: &Value) -> Vec<ringlab_report::ResultsTable> {
    let Some(Value::Object(v)) = summary.get("variants") else { return Vec::new() };
    let rows: Vec<(String, &Map<String, Value>)> = v.iter().filter_map(|(k, r)| r.as_object().map(|r| (k.clone(), r))).collect();
    let mut specs = vec![&RUN_PERFORMANCE, &RUN_WEAR, &RUN_ROTATION];
    if rows.iter().any(|(_, r)| RUN_MEASURED.cols.iter().any(|c| r.contains_key(c.key))) {
        specs.push(&RUN_MEASURED);
    }
    specs
        .into_iter()
        .map(|spec| ringlab_report::ResultsTable {
            title: spec.title.to_string(),
            first: "variant".into(),
            columns: spec.cols.iter().map(|c| (c.title.to_string(), c.unit.to_string())).collect(),
            rows: rows.iter().map(|(n, r)| (n.clone(), spec.cols.iter().map(|c| r.get(c.key).map_or_else(|| "-".to_string(), cell)).collect())).collect(),
        })
        .collect()
}

/// The text printed for a summary object (no trailing folder line).
pub fn render(summary: &Value) -> String {
    let Value::Object(m) = summary else {
        return format!("{summary}\n");
    };
    let mut out = String::new();
    let study = m.get("study").and_then(Value::as_str).unwrap_or("");
    // which nested members become tables; the rest of the object is listed flat
    let mut tabled: Vec<&str> = Vec::new();
    match study {
        "run" | "compare" => {
            if let Some(Value::Object(v)) = m.get("variants") {
                let rows: Vec<(String, &Map<String, Value>)> = v.iter().filter_map(|(k, r)| r.as_object().map(|r| (k.clone(), r))).collect();
                table(&mut out, "variant", &rows, &RUN_PERFORMANCE);
                table(&mut out, "variant", &rows, &RUN_WEAR);
                table(&mut out, "variant", &rows, &RUN_ROTATION);
                if rows.iter().any(|(_, r)| RUN_MEASURED.cols.iter().any(|c| r.contains_key(c.key))) {
                    table(&mut out, "variant", &rows, &RUN_MEASURED);
                }
                table(&mut out, "variant", &rows, &RUN_SOLVER);
                tabled.push("variants");
            }
        }
        "chamfer-thermal" => {
            let rows = rows_named(m.get("per_substrate"), "substrate", |v| v.as_str().map(str::to_string));
            table(&mut out, "substrate", &rows, &THERMAL);
            tabled.push("per_substrate");
        }
        "rotation" => {
            let rows = rows_named(m.get("sweep"), "axial_height_mm", |v| v.as_f64().map(|h| format!("{} mm", number(h))));
            if !rows.is_empty() {
                let rpm = m.get("sweep_rpm").and_then(Value::as_f64).map(|r| format!(" at {} rpm", number(r))).unwrap_or_default();
                let _ = writeln!(out, "{}{rpm}", SWEEP.title);
                table_body(&mut out, "height", &rows, SWEEP.cols);
                table(&mut out, "height", &rows, &SWEEP_SOLVER);
                tabled.extend(["sweep", "sweep_rpm"]);
            }
        }
        "chamfer" => {
            let rows = rows_named(m.get("per_chamfer"), "chamfer_mm", |v| v.as_f64().map(|c| format!("{} mm", number(c))));
            table(&mut out, "chamfer", &rows, &CHAMFER);
            table(&mut out, "chamfer", &rows, &CHAMFER_SOLVER);
            tabled.push("per_chamfer");
        }
        _ => {}
    }
    flat(&mut out, m, &tabled);
    out
}

/// Rows of an array of objects, each named by its `name_key` member.
fn rows_named<'a>(v: Option<&'a Value>, name_key: &str, name: impl Fn(&Value) -> Option<String>) -> Vec<(String, &'a Map<String, Value>)> {
    let Some(Value::Array(a)) = v else { return Vec::new() };
    a.iter()
        .enumerate()
        .filter_map(|(i, r)| r.as_object().map(|r| (r.get(name_key).and_then(&name).unwrap_or_else(|| format!("#{}", i + 1)), r)))
        .collect()
}

fn table(out: &mut String, first: &str, rows: &[(String, &Map<String, Value>)], spec: &TableSpec) {
    if rows.is_empty() {
        return;
    }
    let _ = writeln!(out, "{}", spec.title);
    table_body(out, first, rows, spec.cols);
}

fn table_body(out: &mut String, first: &str, rows: &[(String, &Map<String, Value>)], cols: &[Col]) {
    let cells: Vec<Vec<String>> = rows.iter().map(|(_, r)| cols.iter().map(|c| r.get(c.key).map_or_else(|| "-".to_string(), cell)).collect()).collect();
    let w0 = rows.iter().map(|(n, _)| n.chars().count()).chain([first.len()]).max().unwrap_or(0);
    let widths: Vec<usize> = cols
        .iter()
        .enumerate()
        .map(|(j, c)| cells.iter().map(|r| r[j].chars().count()).chain([c.title.chars().count(), c.unit.chars().count()]).max().unwrap_or(0))
        .collect();
    let line = |out: &mut String, name: &str, items: &mut dyn Iterator<Item = String>| {
        let mut s = format!("  {name:<w0$}");
        for (w, t) in widths.iter().zip(items) {
            let _ = write!(s, "  {t:>w$}");
        }
        let _ = writeln!(out, "{}", s.trim_end());
    };
    line(out, first, &mut cols.iter().map(|c| c.title.to_string()));
    line(out, "", &mut cols.iter().map(|c| c.unit.to_string()));
    for ((name, _), r) in rows.iter().zip(cells) {
        line(out, name, &mut r.into_iter());
    }
    out.push('\n');
}

/// The members not shown in a table, one per line: engineering keys first, then the
/// diagnostic ones. A short array of numbers is shown inline; objects and other arrays are
/// in summary.json.
fn flat(out: &mut String, m: &Map<String, Value>, skip: &[&str]) {
    let shown = |k: &str, v: &Value| -> Option<String> {
        if skip.contains(&k) {
            return None;
        }
        match v {
            Value::Object(_) => None,
            Value::Array(a) if a.len() <= 12 && a.iter().all(Value::is_number) => Some(a.iter().map(cell).collect::<Vec<_>>().join(", ")),
            Value::Array(_) => None,
            other => Some(cell(other)),
        }
    };
    let lines: Vec<(&String, String)> = [false, true]
        .iter()
        .flat_map(|&diagnostics| m.iter().filter(move |(k, _)| is_diagnostic(k) == diagnostics))
        .filter_map(|(k, v)| shown(k, v).map(|s| (k, s)))
        .collect();
    let w = lines.iter().map(|(k, _)| k.len()).max().unwrap_or(0);
    for (k, s) in lines {
        let _ = writeln!(out, "{k:<w$}  {s}");
    }
}

fn cell(v: &Value) -> String {
    match v {
        Value::Number(n) => number(n.as_f64().unwrap_or(f64::NAN)),
        Value::String(s) => s.clone(),
        Value::Null => "-".into(),
        other => other.to_string(),
    }
}

/// Four significant digits in plain notation where that is readable, else scientific.
fn number(v: f64) -> String {
    // counts (cycles, degrees of freedom, steps) are whole and shown whole
    if v.fract() == 0.0 && v.abs() < 1e7 {
        return format!("{v:.0}");
    }
    if v == 0.0 || (v.abs() >= 1e-3 && v.abs() < 1e7) {
        format!("{}", ringlab_common::units::round_sig(v, 4))
    } else {
        format!("{v:.3e}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn run_summary_prints_one_row_per_variant_with_units() {
        let s = json!({"study": "run", "schedule": "ktm520", "steps": 25, "ringlab_version": "0.1.0",
            "variants": {"coated": {"torque_mean_Nm": 38.70894, "ring_friction_power_mean_W": 477.1, "wall_seconds": 22.6, "top_wear_final_um": 0.1219},
                         "uncoated": {"torque_mean_Nm": 37.5, "ring_friction_power_mean_W": 512.0, "wall_seconds": 21.0}}});
        let t = render(&s);
        let perf: Vec<&str> = t.lines().skip_while(|l| !l.starts_with("performance")).take(5).collect();
        assert!(perf[1].contains("torque mean") && perf[2].contains("Nm") && perf[2].contains("W (mean)"), "{t}");
        assert!(perf[3].trim_start().starts_with("coated") && perf[3].contains("38.71"), "{t}");
        assert!(perf[4].trim_start().starts_with("uncoated") && perf[4].contains("512"), "{t}");
        // solver numbers are in their own block, not among the engineering columns
        assert!(!perf.iter().any(|l| l.contains("22.6")), "{t}");
        assert!(t.contains("solver") && t.contains("22.6"), "{t}");
        // a missing value is a dash, not a zero
        let wear = t.lines().find(|l| l.trim_start().starts_with("uncoated") && l.contains('-')).is_some();
        assert!(wear, "{t}");
        // no measured log: no comparison table
        assert!(!t.contains("measured"), "{t}");
        assert!(t.contains("schedule") && t.contains("ktm520"), "{t}");
        // the diagnostics of the flat listing come after the engineering keys
        assert!(t.find("steps").unwrap() < t.find("ringlab_version").unwrap(), "{t}");
    }

    #[test]
    fn thermal_sweep_and_chamfer_rows_are_tables() {
        let th = json!({"study": "chamfer-thermal", "coating_thickness_mm": 0.16,
            "per_substrate": [{"substrate": "SAE-9254", "face_u_r_max_um": 147.479, "coating_von_mises_max_MPa": 162.07}]});
        let t = render(&th);
        assert!(t.lines().any(|l| l.trim_start().starts_with("SAE-9254") && l.contains("147.5") && l.contains("162.1")), "{t}");
        assert!(t.contains("coating_thickness_mm") && t.contains("0.16"), "{t}");
        let ro = json!({"study": "rotation", "sweep_rpm": 9000.0, "sweep": [{"axial_height_mm": 1.2, "drift_rad_per_cycle": 1.04e-8, "at_rest": false, "periodic": true, "cycles_simulated": 44}]});
        let t = render(&ro);
        assert!(t.contains("height sweep at 9000 rpm"), "{t}");
        assert!(t.lines().any(|l| l.trim_start().starts_with("1.2 mm") && l.contains("1.040e-8") && l.contains("false")), "{t}");
        let ch = json!({"study": "chamfer", "rpms": [6000.0, 7000.0], "per_chamfer": [{"chamfer_mm": 0.1, "von_mises_max_MPa": 361.68, "n_dofs": 10094}]});
        let t = render(&ch);
        assert!(t.lines().any(|l| l.trim_start().starts_with("0.1 mm") && l.contains("361.7")), "{t}");
        // counts are whole numbers, not rounded to four digits
        assert!(t.contains("10094"), "{t}");
        assert!(t.contains("rpms") && t.contains("6000, 7000"), "{t}");
    }

    #[test]
    fn other_summaries_are_listed_flat_with_diagnostics_last() {
        let s = json!({"study": "cycle", "coupling_passes": 2, "imep_bar": 13.8, "top_film_cycles": 1, "rpm": 7000.0});
        let t = render(&s);
        let pos = |k: &str| t.find(k).unwrap();
        assert!(pos("imep_bar") < pos("coupling_passes") && pos("rpm") < pos("top_film_cycles"), "{t}");
    }
}
