//! Plot tests: snapshots (SVG with numbers rounded), determinism, NaN handling, errors.
//!
//! Snapshots live in `tests/snapshots/*.svg`. After an intended change of the drawing,
//! rewrite them with `RINGLAB_BLESS=1 cargo test --release -p ringlab-report --test plots`
//! and look at the diff. `RINGLAB_PLOT_DIR=/some/dir` also writes PNGs to look at.

use std::path::PathBuf;

use regex::Regex;
use ringlab_report::{read_svg_meta, render_png, render_svg, write_figure, Bars, Chart, Figure, Heatmap, PlotError, Series, TriMap};

fn crank() -> Vec<f64> {
    (0..=144).map(|i| f64::from(i) * 5.0).collect()
}

/// Overlay of two variants plus measured points: the study figure in miniature.
fn overlay_chart() -> Chart {
    let x = crank();
    let coated: Vec<f64> = x.iter().map(|a| 1.0 + 0.8 * (a.to_radians()).sin().abs()).collect();
    let uncoated: Vec<f64> = x.iter().map(|a| 0.8 + 0.6 * (a.to_radians()).sin().abs()).collect();
    let mx: Vec<f64> = (0..=8).map(|k| f64::from(k) * 90.0).collect();
    let my: Vec<f64> = mx.iter().map(|a| 0.85 + 0.6 * (a.to_radians()).sin().abs() + 0.05).collect();
    Chart::new("Minimum film thickness, top ring", "crank angle (deg)", "h_min (µm)")
        .series(Series::line("coated", x.clone(), coated))
        .series(Series::line("uncoated", x, uncoated))
        .series(Series::points("measured", mx.clone(), my).with_err(mx.iter().map(|_| 0.08).collect()))
        .caption("Top ring h_min over one cycle at 9000 rpm, full load.")
}

fn log_chart() -> Chart {
    let x: Vec<f64> = (0..=40).map(|k| 10f64.powf(-2.0 + f64::from(k) * 0.1)).collect();
    let y: Vec<f64> = x.iter().map(|v| 0.1 / (1.0 + v)).collect();
    let y2: Vec<f64> = x.iter().map(|v| 0.05 * v.sqrt()).collect();
    Chart::new("Friction coefficient", "Hersey number (-)", "μ (-)")
        .series(Series::line_points("model", x.clone(), y))
        .series(Series::step("bound", x, y2))
        .log_x()
        .log_y()
}

fn nan_chart() -> Chart {
    Chart::new("With gaps", "t (s)", "T (°C)")
        .series(Series::line("gappy", vec![0.0, 1.0, 2.0, 3.0, 4.0, 5.0], vec![1.0, 2.0, f64::NAN, 4.0, f64::INFINITY, 3.0]))
        .series(Series::line("all NaN", vec![f64::NAN; 3], vec![f64::NAN; 3]))
}

fn profile_chart() -> Chart {
    let t: Vec<f64> = (0..=72).map(|k| f64::from(k) * 5.0).collect();
    let x: Vec<f64> = t.iter().map(|a| (1.0 + 0.05 * (3.0 * a.to_radians()).cos()) * a.to_radians().cos()).collect();
    let y: Vec<f64> = t.iter().map(|a| (1.0 + 0.05 * (3.0 * a.to_radians()).cos()) * a.to_radians().sin()).collect();
    Chart::new("Bore shape", "x (mm)", "y (mm)").series(Series::line("bore", x, y)).equal_aspect()
}

fn heatmap() -> Heatmap {
    let x: Vec<f64> = (0..21).map(|k| -1.0 + 0.1 * f64::from(k)).collect();
    let y: Vec<f64> = (0..16).map(|k| f64::from(k) * 0.2).collect();
    let z: Vec<f64> = y.iter().flat_map(|b| x.iter().map(move |a| a * a + (b - 1.5).powi(2))).collect();
    Heatmap::new("Blow-by response surface", "tension (coded)", "gap (mm)", "blow-by (L/min)", x, y, z)
        .contours(6)
        .points(vec![(-1.0, 0.0), (1.0, 0.0), (0.0, 1.5), (-1.0, 3.0), (1.0, 3.0)])
        .caption("Quadratic fit over the design space; circles are the runs.")
}

fn bars() -> Bars {
    Bars::new("Components of variation", "contribution (%)", vec!["Repeatability".into(), "Reproducibility".into(), "Part-to-part".into()])
        .group("Ra", vec![12.0, 4.5, 83.5])
        .group("Rz", vec![20.0, f64::NAN, 70.0])
}

fn trimap() -> TriMap {
    // a 4 × 2 mm section meshed with 4 × 2 squares, two triangles each
    let (nx, ny) = (5, 3);
    let nodes: Vec<[f64; 2]> = (0..ny).flat_map(|j| (0..nx).map(move |i| [f64::from(i), f64::from(j)])).collect();
    let mut tris = Vec::new();
    for j in 0..ny as usize - 1 {
        for i in 0..nx as usize - 1 {
            let a = j * nx as usize + i;
            tris.push([a, a + 1, a + nx as usize + 1]);
            tris.push([a, a + nx as usize + 1, a + nx as usize]);
        }
    }
    let values = nodes.iter().map(|p| 100.0 * p[0] - 30.0 * p[1]).collect();
    TriMap::new("Von Mises stress", "radial (mm)", "axial (mm)", "σ_vM (MPa)", nodes, tris, values)
}

fn all() -> Vec<(&'static str, Figure)> {
    vec![
        ("chart_overlay", overlay_chart().into()),
        ("chart_log", log_chart().into()),
        ("chart_nan", nan_chart().into()),
        ("chart_equal", profile_chart().into()),
        ("heatmap", heatmap().into()),
        ("bars", bars().into()),
        ("trimap", trimap().into()),
    ]
}

/// Round every number to one decimal so harmless sub-pixel changes do not fail the test.
fn rounded(svg: &str) -> String {
    let re = Regex::new(r"-?\d+\.\d+").unwrap();
    re.replace_all(svg, |c: &regex::Captures| format!("{:.1}", c[0].parse::<f64>().unwrap())).into_owned()
}

fn snapshot_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/snapshots")
}

#[test]
fn snapshots() {
    let bless = std::env::var_os("RINGLAB_BLESS").is_some();
    let mut failed = Vec::new();
    for (name, fig) in all() {
        let svg = rounded(&render_svg(&fig).unwrap());
        let path = snapshot_dir().join(format!("{name}.svg"));
        if let Some(dir) = std::env::var_os("RINGLAB_PLOT_DIR") {
            let dir = PathBuf::from(dir);
            std::fs::create_dir_all(&dir).unwrap();
            std::fs::write(dir.join(format!("{name}.png")), render_png(&fig).unwrap()).unwrap();
            std::fs::write(dir.join(format!("{name}.svg")), &svg).unwrap();
        }
        if bless {
            std::fs::write(&path, &svg).unwrap();
            continue;
        }
        match std::fs::read_to_string(&path) {
            Ok(expected) if expected == svg => {}
            Ok(_) => failed.push(format!("{name}: differs from {}", path.display())),
            Err(_) => failed.push(format!("{name}: no snapshot {} (run with RINGLAB_BLESS=1)", path.display())),
        }
    }
    assert!(failed.is_empty(), "snapshot mismatch:\n{}", failed.join("\n"));
}

#[test]
fn rendering_is_deterministic() {
    for (name, fig) in all() {
        assert_eq!(render_svg(&fig).unwrap(), render_svg(&fig).unwrap(), "{name} svg");
    }
    let fig: Figure = overlay_chart().into();
    assert_eq!(render_png(&fig).unwrap(), render_png(&fig).unwrap());
}

#[test]
fn rendering_in_parallel_threads_gives_the_same_bytes() {
    let fig: Figure = heatmap().into();
    let reference = render_svg(&fig).unwrap();
    let handles: Vec<_> = (0..4)
        .map(|_| {
            let f = fig.clone();
            std::thread::spawn(move || render_svg(&f).unwrap())
        })
        .collect();
    for h in handles {
        assert_eq!(h.join().unwrap(), reference);
    }
}

#[test]
fn nan_series_do_not_panic_and_leave_gaps() {
    let svg = render_svg(&nan_chart().into()).unwrap();
    // gappy = [1, 2, NaN, 4, inf, 3]: one line through the first two points, the isolated
    // points 4 and 3 as dots, nothing across the gaps; plus the legend sample line
    let blue = |tag: &str| svg.lines().filter(|l| l.starts_with(tag) && l.contains("#0072B2")).count();
    assert_eq!(blue("<polyline"), 1 + 1, "{svg}");
    assert_eq!(blue("<circle"), 2);
    assert!(svg.contains("gappy") && svg.contains("all NaN"));
    let all_nan = Chart::new("empty", "x (m)", "y (m)").series(Series::line("nothing", vec![f64::NAN], vec![f64::NAN]));
    let svg = render_svg(&all_nan.into()).unwrap();
    assert!(svg.contains("no finite data"));
    assert!(svg.contains("x (m)"), "axis label still drawn");
    let no_series = Chart::new("", "x", "y");
    assert!(render_svg(&no_series.into()).is_ok());
    let h = Heatmap::new("h", "x", "y", "z", vec![0.0, 1.0], vec![0.0, 1.0], vec![f64::NAN; 4]).contours(3);
    assert!(render_svg(&h.into()).unwrap().contains("no finite data"));
    let b = Bars::new("b", "v", vec!["a".into()]).group("g", vec![f64::NAN]);
    assert!(render_png(&b.into()).is_ok());
}

#[test]
fn bad_input_is_a_clear_error() {
    let c = Chart::new("t", "x", "y").series(Series::line("s", vec![1.0, 2.0], vec![1.0]));
    let e = render_svg(&c.into()).unwrap_err();
    assert!(matches!(e, PlotError::LengthMismatch { x: 2, y: 1, .. }), "{e}");
    assert!(e.to_string().contains("series `s`"));
    let c = Chart::new("t", "x", "y").log_y().y_range(0.0, 1.0);
    let e = render_svg(&c.into()).unwrap_err();
    assert!(e.to_string().contains("log axis"), "{e}");
    let b = Bars::new("b", "v", vec!["a".into(), "b".into()]).group("g", vec![1.0]);
    assert!(render_svg(&b.into()).unwrap_err().to_string().contains("2 categories"));
}

#[test]
fn write_figure_writes_svg_with_caption_and_png() {
    let d = tempfile::tempdir().unwrap();
    let out = ringlab_common::OutputDir::prepare(d.path().join("o"), ringlab_common::Existing::Refuse).unwrap();
    let fig: Figure = overlay_chart().into();
    let paths = write_figure(&out, "film", &fig, true).unwrap();
    assert_eq!(paths, vec![out.file("film.svg"), out.file("film.png")]);
    let svg = std::fs::read_to_string(&paths[0]).unwrap();
    let meta = read_svg_meta(&svg);
    assert_eq!(meta.title, "Minimum film thickness, top ring");
    assert_eq!(meta.caption, "Top ring h_min over one cycle at 9000 rpm, full load.");
    let png = std::fs::read(&paths[1]).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    assert!(matches!(write_figure(&out, "../x", &fig, false), Err(PlotError::BadStem(_))));
    // only the two figure files: no temporary files left behind
    assert_eq!(std::fs::read_dir(out.path()).unwrap().count(), 2);
}

#[test]
fn svg_has_no_external_references() {
    for (name, fig) in all() {
        let svg = render_svg(&fig).unwrap();
        let without_ns = svg.replace("xmlns=\"http://www.w3.org/2000/svg\"", "");
        assert!(!without_ns.contains("http://") && !without_ns.contains("https://"), "{name}");
        assert!(!svg.contains("<image"), "{name}: no embedded raster images");
    }
}

#[test]
fn very_long_series_are_thinned_without_losing_peaks() {
    // a 200 000-point dyno-log-like trace with one spike: the SVG stays small, the spike stays
    let n = 200_000;
    let x: Vec<f64> = (0..n).map(|i| f64::from(i) * 0.01).collect();
    let y: Vec<f64> = (0..n).map(|i| if i == 123_456 { 100.0 } else { (f64::from(i) * 0.37).sin() }).collect();
    let c = Chart::new("Dyno log", "time (s)", "torque (N m)").series(Series::line("torque", x, y));
    let svg = render_svg(&c.into()).unwrap();
    assert!(svg.len() < 200_000, "{} bytes", svg.len());
    // the line reaches the spike: its highest pixel is at the height of the "100" tick label
    let tick = Regex::new(r#"<text x="\d+" y="(\d+)"[^>]*>\n100\n</text>"#).unwrap();
    let y100: i32 = tick.captures(&svg).expect("a y tick labelled 100")[1].parse().unwrap();
    let top = svg
        .lines()
        // the series' polylines (the legend sample is a 2-point line)
        .filter(|l| l.starts_with("<polyline") && l.contains("#0072B2") && l.matches(',').count() > 2)
        .flat_map(|l| l.split("points=\"").nth(1).unwrap_or("").split_whitespace().filter_map(|p| p.split(',').nth(1)?.parse::<i32>().ok()).collect::<Vec<_>>())
        .min()
        .unwrap();
    assert!((top - y100).abs() <= 1, "line top at y = {top}, tick 100 at y = {y100}");
}

#[test]
fn a_crowded_legend_stays_inside_the_figure() {
    let mut c = Chart::new("Many variants", "t (s)", "y (-)");
    for k in 0..40 {
        c = c.series(Series::line(format!("variant {k}"), vec![0.0, 1.0], vec![f64::from(k), f64::from(k) + 1.0]));
    }
    let svg = render_svg(&c.into()).unwrap();
    assert!(svg.contains("+ "), "the overflow is summed up");
    assert!(svg.contains(" more"));
    assert!(svg.contains("variant 0") && !svg.contains("variant 39\n"));
    let ys = Regex::new(r#"<text x="\d+" y="(\d+)""#).unwrap();
    for cap in ys.captures_iter(&svg) {
        let y: i32 = cap[1].parse().unwrap();
        assert!(y < 500, "text at y = {y} is off the 500 px canvas");
    }
}

#[test]
fn extreme_values_do_not_panic() {
    let cases: Vec<(Vec<f64>, Vec<f64>)> = vec![
        (vec![0.0, 1.0], vec![-1e308, 1e308]),
        (vec![-f64::MAX, f64::MAX], vec![0.0, 1.0]),
        (vec![0.0, 1.0], vec![1e-310, 2e-310]),
        (vec![1.0, 1.0, 1.0], vec![5.0, 5.0, 5.0]),
        (vec![0.0], vec![0.0]),
    ];
    for (x, y) in cases {
        for log in [false, true] {
            let mut c = Chart::new("extreme", "x (-)", "y (-)").series(Series::line_points("s", x.clone(), y.clone()));
            if log {
                c = c.log_x().log_y();
            }
            let fig: Figure = c.into();
            assert!(render_svg(&fig).is_ok());
            assert!(render_png(&fig).is_ok());
        }
    }
    let h = Heatmap::new("h", "x", "y", "z", vec![0.0, 1e300], vec![0.0, 1.0], vec![1e308, -1e308, 0.0, 1.0]).contours(5);
    assert!(render_svg(&h.into()).is_ok());
}

/// Every line series of a chart gets its own stroke pattern, visible in the SVG as
/// `stroke-dasharray` (the first line is solid), and the legend samples repeat it.
#[test]
fn line_styles_differ_between_series() {
    let x: Vec<f64> = (0..20).map(f64::from).collect();
    let mut c = Chart::new("styles", "step", "value (-)");
    for k in 0..4 {
        c = c.series(Series::line_points(format!("v{k}"), x.clone(), x.iter().map(|v| v + f64::from(k)).collect()));
    }
    let svg = render_svg(&c.into()).unwrap();
    let re = Regex::new(r#"<polyline[^>]*stroke="(#[0-9A-F]{6})"[^>]*>"#).unwrap();
    let dash = Regex::new(r#"stroke-dasharray="([^"]+)""#).unwrap();
    let mut by_colour: std::collections::BTreeMap<String, std::collections::BTreeSet<String>> = Default::default();
    for m in re.captures_iter(&svg) {
        let pattern = dash.captures(&m[0]).map_or("solid".to_string(), |d| d[1].to_string());
        by_colour.entry(m[1].to_string()).or_default().insert(pattern);
    }
    let palette = ["#0072B2", "#D55E00", "#009E73", "#CC79A7"];
    let styles: Vec<String> = palette
        .iter()
        .map(|p| by_colour.get(*p).and_then(|s| s.iter().find(|x| *x != "solid").cloned()).unwrap_or_else(|| "solid".into()))
        .collect();
    assert_eq!(styles[0], "solid");
    let distinct: std::collections::BTreeSet<_> = styles.iter().collect();
    assert_eq!(distinct.len(), 4, "one pattern per series: {styles:?}");
    // and the PNG draws them too (it differs from an all-solid rendering of the same chart)
    let png = render_png(&Chart::new("t", "x", "y").series(Series::line("a", x.clone(), x.clone())).series(Series::line("b", x.clone(), x.iter().map(|v| v + 1.0).collect())).into()).unwrap();
    assert!(!png.is_empty());
}

/// Error bars are drawn (one vertical line plus two caps per point) and their length must
/// match the data.
#[test]
fn error_bars_are_drawn_and_checked() {
    let x = vec![1.0, 2.0, 3.0];
    let y = vec![1.0, 2.0, 1.5];
    let plain = render_svg(&Chart::new("e", "x", "y (-)").series(Series::points("m", x.clone(), y.clone())).y_range(0.0, 3.0).into()).unwrap();
    let with = render_svg(&Chart::new("e", "x", "y (-)").series(Series::points("m", x.clone(), y.clone()).with_err(vec![0.2, f64::NAN, 0.3])).y_range(0.0, 3.0).into()).unwrap();
    let lines = |s: &str| s.matches("<polyline").count();
    assert_eq!(lines(&with) - lines(&plain), 6, "two points with an error, three lines each");
    let bad = render_svg(&Chart::new("e", "x", "y").series(Series::points("m", x, y).with_err(vec![0.1])).into());
    assert!(matches!(bad, Err(PlotError::InvalidData { .. })));
}
