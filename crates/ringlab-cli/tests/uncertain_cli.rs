//! `ringlab uncertain` as the binary runs it (docs/calibrate.md, "Uncertainty bands"): the
//! folder and its files, bands ordered 5 % ≤ median ≤ 95 %, the samples inside their
//! distributions' support, the same results on one thread and from a resumed folder, and
//! the errors of bad input.

use assert_cmd::Command;
use std::path::{Path, PathBuf};

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn uncertain(file: &Path, out: &Path, extra: &[&str], threads: Option<&str>) -> std::process::Output {
    let schedule = repo().join("examples/short_schedule.toml");
    let samples = if extra.contains(&"--samples") { vec![] } else { vec!["--samples", "3"] };
    let fixed = ["--seed", "7", "--schedule", schedule.to_str().unwrap(), "--set", "numerics.resolution_deg=4", "--set", "runin.resolution_deg=5", "--out", out.to_str().unwrap(), "--json"];
    let mut args: Vec<String> = ["uncertain", "--uncertain", file.to_str().unwrap()]
        .into_iter()
        .chain(samples)
        .chain(fixed)
        .map(|s| s.to_string())
        .collect();
    args.extend(extra.iter().map(|s| s.to_string()));
    let mut c = Command::cargo_bin("ringlab").unwrap();
    if let Some(t) = threads {
        c.env("RAYON_NUM_THREADS", t);
    }
    c.args(&args).output().unwrap()
}

fn column(csv: &str, name: &str) -> Vec<f64> {
    let mut lines = csv.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let i = head.iter().position(|h| *h == name).unwrap_or_else(|| panic!("no column {name} in {head:?}"));
    lines.map(|l| l.split(',').nth(i).unwrap().parse().unwrap()).collect()
}

#[test]
fn three_samples_on_the_short_schedule() {
    let d = tempfile::tempdir().unwrap();
    let file = repo().join("examples/uncertain.toml");
    let out = d.path().join("bands");
    let o = uncertain(&file, &out, &[], None);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stderr).contains("run 3/3 done"), "progress on stderr");
    let s: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!((s["study"].as_str(), s["samples"].as_u64(), s["runs_ok"].as_u64()), (Some("uncertain"), Some(3), Some(3)), "{s}");
    for f in ["samples.csv", "steps.csv", "band_torque.svg", "band_top_wear.svg", "band_coolant.svg", "summary.json"] {
        assert!(out.join(f).exists(), "{f} missing");
    }
    let steps = std::fs::read_to_string(out.join("steps.csv")).unwrap();
    assert_eq!(steps.lines().count(), 4, "three steps: {steps}");
    for ch in ["brake_torque_Nm", "top_wear_um", "coolant_degC"] {
        let (lo, mid, hi) = (column(&steps, &format!("{ch}_p05")), column(&steps, &format!("{ch}_p50")), column(&steps, &format!("{ch}_p95")));
        for i in 0..3 {
            assert!(lo[i].is_finite() && lo[i] <= mid[i] && mid[i] <= hi[i], "{ch} step {}: {} {} {}", i + 1, lo[i], mid[i], hi[i]);
        }
        // three different samples give a band of some width at the last step
        assert!(hi[2] > lo[2], "{ch}: no spread");
    }
    // the drawn values lie inside the support of each distribution, one per third of it for
    // the uniform (Latin hypercube with 3 strata)
    let samples = std::fs::read_to_string(out.join("samples.csv")).unwrap();
    let mut eta = column(&samples, "charge.combustion_efficiency");
    eta.sort_by(f64::total_cmp);
    for (i, v) in eta.iter().enumerate() {
        let (a, b) = (0.88 + 0.07 * i as f64 / 3.0, 0.88 + 0.07 * (i + 1) as f64 / 3.0);
        assert!(*v >= a && *v <= b, "stratum {i}: {v}");
    }
    assert!(column(&samples, "rings.top.surface.boundary_coefficient").iter().all(|v| (0.06..=0.10).contains(v)));
    assert!(column(&samples, "rings.top.surface.wear_coefficient").iter().all(|v| (0.5e-6..=2e-6).contains(v)));
    // the folder is finished: no INCOMPLETE marker, every file in its manifest
    assert!(!out.join("INCOMPLETE").exists());
    let manifest = std::fs::read_to_string(out.join(".ringlab-manifest.json")).unwrap();
    assert!(manifest.contains("steps.csv") && manifest.contains("band_top_wear.svg"), "{manifest}");

    // one thread: the same samples and the same bands
    let one = d.path().join("one");
    let o = uncertain(&file, &one, &[], Some("1"));
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(std::fs::read_to_string(one.join("samples.csv")).unwrap(), samples);
    assert_eq!(std::fs::read_to_string(one.join("steps.csv")).unwrap(), steps);

    // resumed: nothing run again, the same bands
    let o = uncertain(&file, &out, &["--resume"], None);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("0 runs to do, 3 saved in the folder") && !err.contains("run 1/"), "{err}");
    assert_eq!(std::fs::read_to_string(out.join("steps.csv")).unwrap(), steps);
}

#[test]
fn bad_input_is_refused_with_the_entry_field_and_range() {
    let d = tempfile::tempdir().unwrap();
    let cases: [(&str, &str); 5] = [
        ("key = \"charge.combustion_eff\"\ndistribution = \"uniform\"\nlo = 0.9\nhi = 0.95\n", "entry 1 (`charge.combustion_eff`): `charge` has no `combustion_eff`"),
        ("key = \"charge.combustion_efficiency\"\ndistribution = \"uniform\"\nlo = 0.9\nhi = 1.5\n", "refuses the high end of the samples, 1.5"),
        ("key = \"charge.combustion_efficiency\"\ndistribution = \"normal\"\nmean = 0.9\nsd = -0.1\n", "`sd` = -0.1 must be above 0"),
        ("key = \"charge.combustion_efficiency\"\ndistribution = \"lognormal\"\n", "allowed are uniform, normal, triangular"),
        ("key = \"engine_friction.a\"\ndistribution = \"triangular\"\nlo = 0.2\nmode = 0.3\nhi = 0.28\n", "`mode` = 0.3 must lie in [lo, hi] = [0.2, 0.28]"),
    ];
    for (i, (entry, want)) in cases.iter().enumerate() {
        let file = d.path().join(format!("u{i}.toml"));
        std::fs::write(&file, format!("[[uncertain]]\n{entry}")).unwrap();
        let out = d.path().join(format!("o{i}"));
        let o = uncertain(&file, &out, &[], None);
        assert_eq!(o.status.code(), Some(1), "case {i}");
        let err = String::from_utf8_lossy(&o.stderr).split_whitespace().collect::<Vec<_>>().join(" ").replace(" │", "");
        assert!(err.contains(want), "case {i}: want `{want}` in {err}");
        assert!(!out.exists(), "case {i}: no folder for refused input");
    }
    let file = d.path().join("u0.toml");
    let o = uncertain(&file, &d.path().join("s"), &["--samples", "1"], None);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--samples = 1: must be a whole number between 2 and 100000"));
}
