//! What a new user sees of `ringlab run`, `ringlab cycle` and `ringlab compare`: line styles
//! per variant, the difference plots against the CSVs, the report's order, the comparison
//! of finished runs, and the cycle plots' crank-angle range.

use assert_cmd::Command;
use predicates::prelude::*;
use std::path::{Path, PathBuf};

fn ringlab() -> Command {
    Command::cargo_bin("ringlab").unwrap()
}

fn examples() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples")
}

/// A CSV as (header, rows of cells).
fn csv(p: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    let mut lines = text.lines();
    let header = lines.next().unwrap().split(',').map(str::to_string).collect();
    (header, lines.map(|l| l.split(',').map(str::to_string).collect()).collect())
}

fn column(p: &Path, name: &str) -> Vec<f64> {
    let (h, rows) = csv(p);
    let i = h.iter().position(|c| c == name).unwrap_or_else(|| panic!("{} has no {name}", p.display()));
    rows.iter().map(|r| r[i].parse().unwrap_or(f64::NAN)).collect()
}

fn short_run(out: &Path, variants: &str) {
    ringlab()
        .args(["run", "--schedule"])
        .arg(examples().join("short_schedule.toml"))
        .args(["--variants", variants, "--out"])
        .arg(out)
        .assert()
        .success();
}

#[test]
fn run_plots_differences_report_and_compare() {
    let d = tempfile::tempdir().unwrap();
    let a = d.path().join("a");
    let b = d.path().join("b");
    short_run(&a, "ktm,omega");
    short_run(&b, "omega");

    // two variants: two line styles in every overlay (the second is dashed)
    let torque = std::fs::read_to_string(a.join("torque.svg")).unwrap();
    assert!(torque.contains("stroke-dasharray"), "second variant not dashed");
    assert!(torque.contains("1000 rpm") && torque.contains("throttle %"), "schedule strip missing");

    // the difference plots' table is each variant minus the first, step by step
    let diff = a.join("differences.csv");
    for (col, stem) in [("brake_torque_Nm", "difference_torque"), ("top_wear_um", "difference_top_wear"), ("coolant_degC", "difference_coolant"), ("blowby_L_per_min", "difference_blowby")] {
        let base = column(&a.join("ktm/steps.csv"), col);
        let other = column(&a.join("omega/steps.csv"), col);
        let got = column(&diff, &format!("{col}_omega_minus_ktm"));
        assert_eq!(got.len(), base.len());
        for k in 0..got.len() {
            let want = other[k] - base[k];
            // both sides rounded to 10 significant digits when written
            assert!((got[k] - want).abs() <= 1e-9 * (1.0 + base[k].abs()), "{col} step {}: {} vs {want}", k + 1, got[k]);
        }
        assert!(a.join(format!("{stem}.svg")).is_file(), "{stem}.svg");
    }

    // the report opens with the results table, then torque, top-ring wear, coolant
    let html = std::fs::read_to_string(a.join("report.html")).unwrap();
    let table = html.find("<table class=\"results\"").expect("results table");
    let first_fig = html.find("<figure").unwrap();
    assert!(table < first_fig, "results table before the first figure");
    let figs: Vec<&str> = html.match_indices("<figure id=\"").map(|(i, _)| &html[i + 12..i + 40]).collect();
    assert!(figs[0].starts_with("fig-torque-svg") && figs[1].starts_with("fig-top-wear-svg") && figs[2].starts_with("fig-coolant-svg"), "{:?}", &figs[..3]);

    // compare refuses a folder that is not a finished run, naming the missing file
    let not_run = d.path().join("empty");
    std::fs::create_dir(&not_run).unwrap();
    ringlab().arg("compare").arg(&a).arg(&not_run).arg("--out").arg(d.path().join("x")).assert().failure().stderr(predicate::str::contains("summary.json").and(predicate::str::contains("is missing")));

    // comparison.csv holds the inputs' steps.csv columns as they are
    let c = d.path().join("c");
    ringlab().arg("compare").arg(&a).arg(&b).arg("--out").arg(&c).assert().success();
    let (h, rows) = csv(&c.join("comparison.csv"));
    assert_eq!(&h[..2], ["run", "variant"]);
    let mut n = 0;
    for (dir, variant) in [(&a, "ktm"), (&a, "omega"), (&b, "omega")] {
        let (sh, srows) = csv(&dir.join(variant).join("steps.csv"));
        let label = dir.display().to_string();
        let mine: Vec<&Vec<String>> = rows.iter().filter(|r| r[0] == label && r[1] == variant).collect();
        assert_eq!(mine.len(), srows.len(), "{label}/{variant}");
        for (r, s) in mine.iter().zip(&srows) {
            for (j, col) in h.iter().enumerate().skip(2) {
                let k = sh.iter().position(|c| c == col).unwrap();
                let (x, y) = (r[j].parse::<f64>(), s[k].parse::<f64>());
                match (x, y) {
                    (Ok(x), Ok(y)) => assert!(x == y || (x.is_nan() && y.is_nan()), "{col}: {x} vs {y}"),
                    _ => assert_eq!(r[j].is_empty() || r[j] == "NaN", s[k].is_empty() || s[k] == "NaN", "{col}: {} vs {}", r[j], s[k]),
                }
            }
            n += 1;
        }
    }
    assert_eq!(n, rows.len());
    for f in ["torque.svg", "differences.csv", "difference_torque.svg", "summary.json", "report.html"] {
        assert!(c.join(f).is_file(), "compare wrote no {f}");
    }
    let chtml = std::fs::read_to_string(c.join("report.html")).unwrap();
    assert!(chtml.find("<table class=\"results\"").unwrap() < chtml.find("<figure").unwrap());
}

#[test]
fn cycle_plots_run_from_minus_360_to_360_deg() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("c");
    ringlab().args(["cycle", "--resolution-deg", "2", "--out"]).arg(&out).assert().success();
    for stem in ["pressures", "land_pressures", "film_thickness"] {
        let svg = std::fs::read_to_string(out.join(format!("{stem}.svg"))).unwrap();
        let ticks: Vec<&str> = svg.lines().map(str::trim).filter(|l| l.parse::<f64>().is_ok()).collect();
        assert!(ticks.contains(&"-360") && ticks.contains(&"360") && ticks.contains(&"0"), "{stem}: {ticks:?}");
        assert!(!ticks.contains(&"720"), "{stem}");
    }
    // the cylinder pressure has its own plot; the ring-pack volumes theirs
    let p = std::fs::read_to_string(out.join("pressures.svg")).unwrap();
    assert!(!p.contains("top land"));
    assert!(std::fs::read_to_string(out.join("land_pressures.svg")).unwrap().contains("top land"));
}
