//! The binary end to end: output folders, --force, --json keys, clear errors.

use assert_cmd::Command;
use predicates::prelude::*;
use serde_json::Value;

fn ringlab() -> Command {
    Command::cargo_bin("ringlab").unwrap()
}

#[test]
fn cycle_writes_its_files_and_refuses_to_overwrite() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("c");
    let o = ringlab().args(["cycle", "--resolution-deg", "1", "--json", "--out"]).arg(&out).assert().success();
    let v: Value = serde_json::from_slice(&o.get_output().stdout).unwrap();
    for k in ["rpm", "throttle", "pressure_model", "peak_pressure_bar", "peak_pressure_crank_deg", "indicated_work_J", "imep_bar", "indicated_torque_Nm", "indicated_efficiency", "trapped_mass_mg"] {
        assert!(v.get(k).is_some(), "summary lacks {k}: {v}");
    }
    for f in ["cycle.csv", "summary.json", "config.toml", "warnings.json", "pressures.svg"] {
        assert!(out.join(f).exists(), "{f} missing");
    }
    let csv = std::fs::read_to_string(out.join("cycle.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    for c in ["crank_deg", "piston_position_mm", "piston_velocity_m_per_s", "piston_acceleration_m_per_s2", "inertia_primary_N", "inertia_secondary_N", "inertia_total_N", "volume_cm3", "cylinder_pressure_bar", "gas_temperature_K", "side_thrust_N", "piston_tilt_deg"] {
        assert!(header.split(',').any(|h| h == c), "cycle.csv lacks {c}");
    }
    assert_eq!(csv.lines().count(), 721);
    ringlab().args(["cycle", "--out"]).arg(&out).assert().failure().stderr(predicate::str::contains("--force"));
    ringlab().args(["cycle", "--resolution-deg", "1", "--force", "--out"]).arg(&out).assert().success();
    // the resolved configuration loads back
    ringlab().args(["cycle", "--resolution-deg", "2", "--config"]).arg(out.join("config.toml")).arg("--out").arg(d.path().join("again")).assert().success();
}

#[test]
fn bad_flags_are_answered_clearly() {
    let d = tempfile::tempdir().unwrap();
    ringlab()
        .args(["cycle", "--throttle", "1.5", "--out"])
        .arg(d.path().join("x"))
        .assert()
        .failure()
        .stderr(predicate::str::contains("--throttle").and(predicate::str::contains("between 0 and 1")));
    ringlab().args(["cycle", "--preset", "nope"]).assert().failure().stderr(predicate::str::contains("ktm520"));
}

#[test]
fn toml_errors_point_at_line_and_column() {
    let d = tempfile::tempdir().unwrap();
    let o = ringlab().args(["preset", "show", "ktm520"]).assert().success();
    let text = String::from_utf8(o.get_output().stdout.clone()).unwrap();
    let bad = text.replacen("stroke = \"72 mm\"", "stroke = \"72 mm\"\nstrok = 1", 1);
    let p = d.path().join("bad.toml");
    std::fs::write(&p, &bad).unwrap();
    let line = bad.lines().position(|l| l.starts_with("strok =")).unwrap() + 1;
    ringlab()
        .args(["cycle", "--config"])
        .arg(&p)
        .arg("--out")
        .arg(d.path().join("o"))
        .assert()
        .failure()
        .stderr(predicate::str::contains(format!("bad.toml:{line}:")).and(predicate::str::contains("strok")));
}

#[test]
fn malformed_pressure_trace_names_the_line() {
    let d = tempfile::tempdir().unwrap();
    let p = d.path().join("trace.csv");
    std::fs::write(&p, "crank_deg,pressure_bar\n0,1.0\n1,oops\n").unwrap();
    ringlab()
        .args(["cycle", "--pressure-trace"])
        .arg(&p)
        .arg("--out")
        .arg(d.path().join("o"))
        .assert()
        .failure()
        .stderr(predicate::str::contains("line 3").and(predicate::str::contains("oops")));
}

#[test]
fn every_subcommand_has_help() {
    for sub in ["run", "cycle", "film", "doe", "rough", "grr", "dyno", "scratch", "compare", "report", "preset"] {
        ringlab().args([sub, "--help"]).assert().success();
    }
}

/// A repeated study without `--out` writes to the next numbered default folder instead of
/// failing on the first one; `--force` reuses the default itself.
#[test]
fn a_repeated_study_gets_a_numbered_default_folder() {
    let d = tempfile::tempdir().unwrap();
    let cycle = |extra: &[&str]| ringlab().current_dir(d.path()).args(["cycle", "--resolution-deg", "2"]).args(extra).assert().success();
    cycle(&[]).stdout(predicate::str::contains("ringlab-cycle"));
    cycle(&[]).stdout(predicate::str::contains("ringlab-cycle-2"));
    assert!(d.path().join("ringlab-cycle/summary.json").exists() && d.path().join("ringlab-cycle-2/summary.json").exists());
    cycle(&["--force"]);
    assert!(!d.path().join("ringlab-cycle-3").exists(), "--force reuses the default folder");
}
