//! The HTML report built from a synthetic results folder.

use std::path::Path;

use ringlab_common::{Cell, Existing, OutputDir, Table};
use ringlab_report::{build_report, render_report, write_figure, Chart, Heatmap, ReportError, ReportOptions, Series};

/// A folder like a study writes: figures, summary with per-variant objects, a long and a
/// short table, warnings, configuration, and two variant sub-folders.
fn synthetic(root: &Path) -> OutputDir {
    let out = OutputDir::prepare(root, Existing::Refuse).unwrap();
    out.write_bytes("config.toml", b"[engine]\nbore = \"95 mm\" # <bore>\n").unwrap();
    let x: Vec<f64> = (0..100).map(f64::from).collect();
    let c = Chart::new("Torque", "time (h)", "torque (N m)").series(Series::line("a", x.clone(), x.clone())).caption("Torque & friction <over> time.");
    write_figure(&out, "torque", &c.into(), false).unwrap();
    let h = Heatmap::new("Surface", "a (-)", "b (-)", "z (-)", vec![0.0, 1.0], vec![0.0, 1.0], vec![1.0, 2.0, 3.0, 4.0]);
    write_figure(&out, "surface", &h.into(), true).unwrap();
    let mut long = Table::new(["crank_deg", "p_bar"]);
    for k in 0..400 {
        long.push(vec![Cell::from(f64::from(k)), Cell::from(f64::from(k) * 0.25)]);
    }
    out.write_table("pressure.csv", &long).unwrap();
    let mut short = Table::new(["ring", "gap_mm"]);
    short.push(vec!["top".into(), 0.25.into()]);
    out.write_table("gaps.csv", &short).unwrap();
    out.write_json(
        "summary.json",
        &serde_json::json!({"torque_Nm": 51.25, "variants": {"coated": {"wear_um": 1.5}, "uncoated": {"wear_um": 2.75}}, "warnings": ["ring flutter at 9500 rpm"]}),
    )
    .unwrap();
    out.write_json("warnings.json", &["blow-by above 10 L/min"]).unwrap();
    for (name, wear) in [("coated", 1.5), ("uncoated", 2.75)] {
        let d = out.subdir(name).unwrap();
        d.write_json("summary.json", &serde_json::json!({"wear_um": wear, "h_min_um": 0.4})).unwrap();
        let c = Chart::new(format!("Wear {name}"), "time (h)", "wear (µm)").series(Series::line("", vec![0.0, 1.0], vec![0.0, wear]));
        write_figure(&d, "wear", &c.into(), false).unwrap();
    }
    out
}

#[test]
fn report_holds_every_figure_number_table_and_warning() {
    let d = tempfile::tempdir().unwrap();
    let out = synthetic(&d.path().join("run"));
    let path = build_report(out.path(), &ReportOptions::new("9.8.7")).unwrap();
    assert_eq!(path, out.file("report.html"));
    let html = std::fs::read_to_string(&path).unwrap();
    // every figure inline, with its caption (escaped), numbered
    assert_eq!(html.matches("<svg ").count(), 4, "root: torque + surface, two variant wear plots");
    assert!(html.contains("Torque &amp; friction &lt;over&gt; time."));
    assert!(html.contains("Figure 4."));
    assert!(!html.contains("data:image/png"), "PNGs with an SVG twin are not embedded twice");
    assert!(html.contains("<a href=\"surface.png\">surface.png</a>"), "but linked from the caption");
    // headline numbers, per-variant columns, the comparison of the sub-folders
    assert!(html.contains("51.25"));
    assert!(html.contains("<th>coated</th><th>uncoated</th>"));
    assert!(html.contains("Comparison of the folders"));
    assert!(html.contains("2.75"));
    // tables: the short one in full, the long one cut with a note
    assert!(html.contains("<td>top</td><td class=\"num\">0.25</td>"));
    assert!(html.contains("… 385 rows not shown …"));
    assert!(html.contains("400 rows × 2 columns"));
    // warnings from both sources, configuration escaped, version
    assert!(html.contains("blow-by above 10 L/min"));
    assert!(html.contains("ring flutter at 9500 rpm"));
    assert!(html.contains("bore = &quot;95 mm&quot; # &lt;bore&gt;"));
    assert!(html.contains("ringlab 9.8.7"));
    assert!(html.contains("href=\"#f-coated\""));
}

#[test]
fn report_loads_nothing_from_elsewhere() {
    let d = tempfile::tempdir().unwrap();
    let out = synthetic(&d.path().join("run"));
    let html = render_report(out.path(), &ReportOptions::new("0")).unwrap();
    let without_ns = html.replace("xmlns=\"http://www.w3.org/2000/svg\"", "");
    assert!(!without_ns.contains("http://") && !without_ns.contains("https://"));
    assert!(!html.contains("<script"));
    assert!(!html.contains("<link rel=\"stylesheet\""));
    assert!(!html.contains("src=\"") || html.matches("src=\"").count() == html.matches("src=\"data:").count());
}

#[test]
fn report_is_deterministic_and_rebuilding_ignores_the_old_report() {
    let d = tempfile::tempdir().unwrap();
    let out = synthetic(&d.path().join("run"));
    let a = std::fs::read(build_report(out.path(), &ReportOptions::new("1")).unwrap()).unwrap();
    let b = std::fs::read(build_report(out.path(), &ReportOptions::new("1")).unwrap()).unwrap();
    assert_eq!(a, b);
}

#[test]
fn broken_inputs_become_warnings_not_failures() {
    let d = tempfile::tempdir().unwrap();
    let out = OutputDir::prepare(d.path().join("run"), Existing::Refuse).unwrap();
    out.write_bytes("summary.json", b"{ not json").unwrap();
    out.write_bytes("warnings.json", b"{\"a\": 1}").unwrap();
    out.write_bytes("evil.svg", b"<svg><script>alert(1)</script></svg>").unwrap();
    out.write_bytes("odd.csv", b"a,b\n1,2\n3\n").unwrap();
    out.write_bytes(".hidden.svg.tmp-1", b"partial").unwrap();
    let html = render_report(out.path(), &ReportOptions::new("1")).unwrap();
    assert!(html.contains("summary.json is not valid JSON"));
    assert!(html.contains("warnings.json: expected a JSON array of strings"));
    assert!(html.contains("figure evil.svg not embedded: contains scripts"));
    assert!(!html.contains("<script"));
    assert!(!html.contains("partial"));
    // a ragged CSV is still shown
    assert!(html.contains("<td class=\"num\">3</td><td></td>"));
}

#[test]
fn empty_and_missing_folders() {
    let d = tempfile::tempdir().unwrap();
    let html = render_report(d.path(), &ReportOptions::new("1")).unwrap();
    assert!(html.contains("This folder holds no results"));
    let e = render_report(&d.path().join("nope"), &ReportOptions::new("1")).unwrap_err();
    assert!(matches!(e, ReportError::NotAFolder(_)));
    assert!(e.to_string().contains("nope"));
}

#[test]
fn png_without_svg_is_embedded_as_data_uri() {
    let d = tempfile::tempdir().unwrap();
    let out = OutputDir::prepare(d.path().join("run"), Existing::Refuse).unwrap();
    let fig = Chart::new("p", "x", "y").series(Series::line("", vec![0.0, 1.0], vec![0.0, 1.0])).into();
    out.write_bytes("only.png", &ringlab_report::render_png(&fig).unwrap()).unwrap();
    let html = render_report(out.path(), &ReportOptions::new("1")).unwrap();
    assert!(html.contains("<img alt=\"only.png\" src=\"data:image/png;base64,iVBORw0KGgo"));
}

#[test]
fn figures_beyond_the_limit_are_linked_not_embedded() {
    let d = tempfile::tempdir().unwrap();
    let out = synthetic(&d.path().join("run"));
    let mut opts = ReportOptions::new("1");
    opts.max_figures = 2;
    let html = render_report(out.path(), &opts).unwrap();
    assert_eq!(html.matches("<svg ").count(), 2);
    // one skipped figure in each variant folder
    assert_eq!(html.matches("1 figure not embedded (the report shows at most 2)").count(), 1, "the same warning of both variant folders is listed once");
    assert!(html.contains("(2 times)"));
    assert!(html.contains("<a href=\"coated/wear.svg\">"));
}

/// A study's page opens with its results table, then its key figures in the order given;
/// the other figures follow under their group headings.
#[test]
fn results_table_comes_before_the_first_figure_and_key_figures_lead() {
    let d = tempfile::tempdir().unwrap();
    let out = synthetic(&d.path().join("run"));
    let x = vec![0.0, 1.0];
    for stem in ["blowby", "coolant"] {
        write_figure(&out, stem, &Chart::new(stem, "step", "v (-)").series(Series::line("a", x.clone(), x.clone())).into(), false).unwrap();
    }
    let mut opts = ReportOptions::new("1");
    opts.results = vec![ringlab_report::ResultsTable {
        title: "performance".into(),
        first: "variant".into(),
        columns: vec![("torque mean".into(), "Nm".into())],
        rows: vec![("coated".into(), vec!["38.71".into()]), ("uncoated".into(), vec!["37.5".into()])],
    }];
    opts.headline = vec!["coolant.svg".into(), "torque.svg".into()];
    opts.groups = vec![("Gas".into(), vec!["blowby.svg".into()])];
    let html = render_report(out.path(), &opts).unwrap();
    let table = html.find("<table class=\"results\"").expect("results table");
    let first_fig = html.find("<figure").unwrap();
    assert!(table < first_fig, "results table before the first figure");
    assert!(html[table..first_fig].contains("38.71") && html[table..first_fig].contains("Nm"));
    let figs: Vec<usize> = html.match_indices("<figure id=\"fig-").map(|(i, _)| i).collect();
    assert!(html[figs[0]..].starts_with("<figure id=\"fig-coolant-svg\""), "{}", &html[figs[0]..figs[0] + 40]);
    assert!(html[figs[1]..].starts_with("<figure id=\"fig-torque-svg\""));
    assert!(html[figs[2]..].starts_with("<figure id=\"fig-blowby-svg\""), "then the groups");
    assert!(html.contains("<h3 id=\"results-gas\">Gas</h3>") || html.contains(">Gas</h3>"));
    assert!(html.contains(">More figures</h3>"), "the ungrouped surface map");
    // key figures are shown once
    assert_eq!(html.matches("<figure id=\"fig-torque-svg\"").count(), 1);
    assert!(html.contains("Figure 1.</strong> coolant"));
}
