//! What `doe fit` says about a deterministic simulator's design: identical centre
//! replicates (pure error zero, no lack-of-fit test), a stationary point outside the design
//! region, and the units of natural-unit coefficients (docs/doe.md).

use assert_cmd::Command;

/// A face-centred design over width 30…50 mm and speed 6000…8000 rpm with three identical
/// centre runs; the response has its maximum near width 55.5 mm, outside the region, and a
/// width² × speed term the quadratic model cannot follow (lack of fit).
fn runs_csv() -> String {
    let mut s = String::from("run,width_mm,speed_rpm,torque_Nm\n");
    let pts = [(30.0, 6000.0), (50.0, 6000.0), (30.0, 8000.0), (50.0, 8000.0), (30.0, 7000.0), (50.0, 7000.0), (40.0, 6000.0), (40.0, 8000.0), (40.0, 7000.0), (40.0, 7000.0), (40.0, 7000.0)];
    for (i, (w, n)) in pts.iter().enumerate() {
        let y: f64 = 50.0 - 0.02 * (w - 55.5) * (w - 55.5) + 0.001 * n - 1e-7 * (n - 7000.0) * (n - 7000.0) + 1e-5 * (w - 40.0f64).powi(2) * (n - 7000.0);
        s.push_str(&format!("{},{w},{n},{y:.10}\n", i + 1));
    }
    s
}

fn fit(json: bool) -> String {
    let d = tempfile::tempdir().unwrap();
    let p = d.path().join("runs.csv");
    std::fs::write(&p, runs_csv()).unwrap();
    let mut args = vec!["doe", "fit", p.to_str().unwrap(), "--response", "torque_Nm", "--factors", "width_mm,speed_rpm"];
    if json {
        args.push("--json");
    }
    let o = Command::cargo_bin("ringlab").unwrap().args(&args).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8(o.stdout).unwrap()
}

#[test]
fn identical_replicates_give_no_lack_of_fit_test() {
    let text = fit(false);
    assert!(text.contains("pure error = 0"), "{text}");
    assert!(text.contains("there is no lack-of-fit test"), "{text}");
    let lof = text.lines().find(|l| l.trim_start().starts_with("lack of fit")).expect("a lack-of-fit line");
    // df, ss, ms, then `-` for F and p instead of a ratio of rounding noise
    assert!(lof.trim_end().ends_with("-          -") || lof.split_whitespace().rev().take(2).all(|w| w == "-"), "{lof}");
    let j: serde_json::Value = serde_json::from_str(&fit(true)).unwrap();
    assert_eq!(j["anova"]["pure_error_zero"], true);
    assert!(j["anova"]["lack_of_fit"]["f"].is_null(), "{}", j["anova"]);
}

#[test]
fn a_stationary_point_outside_the_design_region_is_flagged() {
    let text = fit(false);
    let warn = text.lines().find(|l| l.contains("outside the design region")).unwrap_or_else(|| panic!("no warning in\n{text}"));
    assert!(warn.contains("width_mm 30 … 50"), "{warn}");
    let j: serde_json::Value = serde_json::from_str(&fit(true)).unwrap();
    assert_eq!(j["stationary_point"]["inside_design_region"], false);
}

#[test]
fn natural_unit_coefficients_show_their_units() {
    let text = fit(false);
    let line = |term: &str| text.lines().find(|l| l.split_whitespace().next() == Some(term)).unwrap_or_else(|| panic!("no `{term}` in\n{text}")).to_string();
    assert!(line("width_mm").trim_end().ends_with("Nm/mm"), "{}", line("width_mm"));
    assert!(line("width_mm^2").trim_end().ends_with("Nm/mm^2"), "{}", line("width_mm^2"));
    assert!(line("width_mm*speed_rpm").trim_end().ends_with("Nm/(mm*rpm)"), "{}", line("width_mm*speed_rpm"));
    assert!(line("1").trim_end().ends_with("Nm"), "{}", line("1"));
}
