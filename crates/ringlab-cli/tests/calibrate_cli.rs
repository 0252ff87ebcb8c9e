//! `ringlab calibrate` as the binary runs it (docs/calibrate.md): the folder, the fitted
//! configuration loading back, resuming from saved evaluations, and flag errors.

use assert_cmd::Command;
use std::path::{Path, PathBuf};

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

const COARSE: [&str; 8] = ["--set", "numerics.resolution_deg=4", "--set", "runin.resolution_deg=5", "--set", "runin.min_updates_per_step=1", "--set", "runin.max_updates_per_step=2"];

fn calibrate(out: &Path, extra: &[&str]) -> std::process::Output {
    let r = repo();
    let log = r.join("examples/dyno_uncoated.csv");
    let schedule = r.join("examples/short_schedule.toml");
    let mut args: Vec<String> = ["calibrate", "--measured", log.to_str().unwrap(), "--variant", "uncoated", "--schedule", schedule.to_str().unwrap(), "--fit", "charge.combustion_efficiency:0.5:1", "--max-iterations", "2", "--out", out.to_str().unwrap(), "--json"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    args.extend(COARSE.iter().map(|s| s.to_string()));
    args.extend(extra.iter().map(|s| s.to_string()));
    Command::cargo_bin("ringlab").unwrap().args(&args).output().unwrap()
}

fn count_files(dir: &Path) -> usize {
    std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().path()).map(|p| if p.is_dir() { count_files(&p) } else { 1 }).sum()
}

#[test]
fn calibrate_writes_its_folder_and_resumes_from_saved_evaluations() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("cal");
    let o = calibrate(&out, &[]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(s["study"], "calibrate");
    assert_eq!(s["covariance_scaled_by"], "residual");
    let k = &s["keys"][0];
    // the synthetic log was made with 0.88 (examples/dyno_uncoated.csv header); started at 0.92
    let (v, se) = (k["value"].as_f64().unwrap(), k["std_error"].as_f64().unwrap());
    assert!(se > 0.0 && (v - 0.88).abs() < 0.03, "{k}");
    for f in ["parameters.csv", "correlation.csv", "residuals.csv", "fit_torque.svg", "fit_coolant.svg", "fitted.toml", "summary.json"] {
        assert!(out.join(f).exists(), "{f} missing");
    }
    let residuals = std::fs::read_to_string(out.join("residuals.csv")).unwrap();
    assert!(residuals.starts_with("step,channel,measured,sigma,samples,fitted,residual,weighted_residual,fit_sd,prediction_sd\n"), "{residuals}");
    assert_eq!(residuals.lines().count(), 7, "3 steps x 2 channels");
    assert!(String::from_utf8_lossy(&o.stderr).contains("iteration  1"), "progress on stderr");
    // the fitted configuration loads back and holds the fitted value
    let fitted = std::fs::read_to_string(out.join("fitted.toml")).unwrap();
    assert!(fitted.contains(&format!("combustion_efficiency = {}", ringlab_common::units::round_sig(v, 15))), "{}", &fitted[..600.min(fitted.len())]);
    let c = Command::cargo_bin("ringlab").unwrap().args(["cycle", "--config", out.join("fitted.toml").to_str().unwrap(), "--out", d.path().join("cyc").to_str().unwrap(), "--json"]).output().unwrap();
    assert!(c.status.success(), "{}", String::from_utf8_lossy(&c.stderr));

    // an existing folder is refused; --resume finds every evaluation saved and gives the same fit
    assert!(!calibrate(&out, &[]).status.success());
    let n = count_files(&out.join("evaluations"));
    let again = calibrate(&out, &["--resume"]);
    assert!(again.status.success(), "{}", String::from_utf8_lossy(&again.stderr));
    assert_eq!(count_files(&out.join("evaluations")), n, "no new evaluations on resume");
    let s2: serde_json::Value = serde_json::from_slice(&again.stdout).unwrap();
    assert_eq!(s["keys"], s2["keys"]);
    assert_eq!(s["chi2"], s2["chi2"]);
}

#[test]
fn bad_fit_keys_are_named() {
    let d = tempfile::tempdir().unwrap();
    let r = repo();
    let run = |fit: &str| {
        let o = Command::cargo_bin("ringlab")
            .unwrap()
            .args(["calibrate", "--measured", r.join("examples/dyno_uncoated.csv").to_str().unwrap(), "--schedule", r.join("examples/short_schedule.toml").to_str().unwrap(), "--fit", fit, "--out", d.path().join("x").to_str().unwrap()])
            .output()
            .unwrap();
        assert!(!o.status.success());
        String::from_utf8_lossy(&o.stderr).to_string()
    };
    let e = run("charge.combustion_efficency");
    assert!(e.contains("--fit = charge.combustion_efficency") && e.contains("combustion_efficiency"), "{e}");
    let e = run("charge.combustion_efficiency:0.95:1");
    assert!(e.contains("outside the bounds"), "{e}");
    let e = run("combustion.burn_start");
    assert!(e.contains("give bounds") && e.contains("deg"), "{e}");
    let e = run("combustion.pressure_model");
    assert!(e.contains("is not a number"), "{e}");
}
