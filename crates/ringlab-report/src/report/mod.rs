//! The self-contained HTML report of a results folder: configuration, headline numbers,
//! every figure (inline SVG) with its caption, tables, warnings and the software version,
//! readable offline (no scripts, fonts, style sheets or images are fetched).

mod error;
mod html;
mod lead;
mod scan;
mod summary;
mod table;

use std::path::{Path, PathBuf};

pub use error::ReportError;
pub use lead::ResultsTable;

use html::{anchor, base64, esc, CSS};
use scan::Folder;
use summary::J;

/// How to build the report.
#[derive(Debug, Clone)]
pub struct ReportOptions<'a> {
    /// Software version printed in the header and footer (the CLI passes its own).
    pub version: &'a str,
    /// Page heading; default "ringlab report — <folder name>".
    pub title: Option<&'a str>,
    /// CSV tables with up to this many rows are shown in full; longer ones show their first
    /// and last rows.
    pub max_table_rows: usize,
    /// At most this many figures are embedded (a study with hundreds of runs would make a
    /// page no browser opens comfortably); the rest are listed as links, with a warning.
    pub max_figures: usize,
    /// Tables the page opens with, before any figure (a study's results, one row per variant).
    pub results: Vec<ResultsTable>,
    /// Figure files of the root folder (`"torque.svg"`) shown first, in this order, under
    /// "Key figures", right after the results.
    pub headline: Vec<String>,
    /// Headings for the root folder's other figures: (heading, files). Figures in no group
    /// come last, under "More figures".
    pub groups: Vec<(String, Vec<String>)>,
}

impl<'a> ReportOptions<'a> {
    pub fn new(version: &'a str) -> Self {
        ReportOptions { version, title: None, max_table_rows: 25, max_figures: 300, results: Vec::new(), headline: Vec::new(), groups: Vec::new() }
    }
}


/// Build `<dir>/report.html` from everything in `dir` and its sub-folders; returns its path.
/// Files that cannot be read or parsed are reported as warnings on the page, not as errors.
/// The same folder gives the same bytes (no time stamps).
pub fn build_report(dir: &Path, opts: &ReportOptions) -> Result<PathBuf, ReportError> {
    let page = render_report(dir, opts)?;
    let path = dir.join("report.html");
    ringlab_common::write_atomic(&path, page.as_bytes())?;
    Ok(path)
}

/// A figure ready to embed.
struct Fig {
    id: String,
    number: usize,
    title: String,
    caption: String,
    file: String,
    /// A PNG of the same figure next to the SVG (`--png`), linked from the caption.
    png: Option<String>,
    body: String,
    /// The heading it is shown under.
    group: String,
}

/// One folder's content, read and rendered.
struct Section {
    id: String,
    heading: String,
    warnings: Vec<String>,
    summary: Option<(J, String)>,
    config: Option<String>,
    figures: Vec<Fig>,
    tables: Vec<(String, String, String)>,
    others: Vec<String>,
}

fn rel_str(p: &Path) -> String {
    p.components().map(|c| c.as_os_str().to_string_lossy().to_string()).collect::<Vec<_>>().join("/")
}

/// An SVG with its prolog removed, or why it cannot be embedded safely.
fn embeddable_svg(text: &str) -> Result<String, &'static str> {
    let mut s = text.trim_start();
    if s.starts_with("<?xml") {
        s = s.find("?>").map_or(s, |e| s[e + 2..].trim_start());
    }
    if s.starts_with("<!DOCTYPE") {
        s = s.find('>').map_or(s, |e| s[e + 1..].trim_start());
    }
    if !s.starts_with("<svg") {
        return Err("not an SVG document");
    }
    let lower = s.to_ascii_lowercase();
    if lower.contains("<script") || lower.contains("<foreignobject") {
        return Err("contains scripts or foreign objects");
    }
    let without_ns = lower.replace("xmlns=\"http://www.w3.org/2000/svg\"", "").replace("xmlns:xlink=\"http://www.w3.org/1999/xlink\"", "");
    if without_ns.contains("http://") || without_ns.contains("https://") {
        return Err("refers to external resources");
    }
    Ok(s.trim_end().to_string())
}

const KEY_FIGURES: &str = "Key figures";

/// Where a root-folder figure goes: its heading and its rank (headline first, then the
/// groups in order, then the rest).
fn placement(file: &str, opts: &ReportOptions) -> (usize, String) {
    if let Some(i) = opts.headline.iter().position(|h| h == file) {
        return (i, KEY_FIGURES.into());
    }
    if let Some(g) = opts.groups.iter().position(|(_, files)| files.iter().any(|f| f == file)) {
        return (1000 + g, opts.groups[g].0.clone());
    }
    let rest = if opts.headline.is_empty() && opts.groups.is_empty() { "Figures" } else { "More figures" };
    (usize::MAX, rest.into())
}

fn read_section(root: &Path, f: &Folder, opts: &ReportOptions, next_fig: &mut usize) -> Section {
    let name = rel_str(&f.rel);
    let is_root = name.is_empty();
    let group_of = |file: &str| if is_root { placement(file, opts) } else { (usize::MAX, "Figures".to_string()) };
    let mut svgs = f.svgs.clone();
    svgs.sort_by_key(|p| group_of(&rel_str(p)).0);
    let mut s = Section {
        id: if name.is_empty() { "results".into() } else { format!("f-{}", anchor(&name)) },
        heading: if name.is_empty() { "Results".into() } else { name.clone() },
        warnings: Vec::new(),
        summary: None,
        config: None,
        figures: Vec::new(),
        tables: Vec::new(),
        others: Vec::new(),
    };
    let read = |p: &Path, w: &mut Vec<String>| -> Option<String> {
        match ringlab_common::input::read_text(&root.join(p)) {
            Ok(t) => Some(t),
            Err(e) => {
                w.push(format!("could not read {}: {e}", rel_str(p)));
                None
            }
        }
    };
    if let Some(p) = &f.warnings {
        if let Some(t) = read(p, &mut s.warnings) {
            match summary::parse(&t) {
                Ok(J::Arr(items)) => s.warnings.extend(items.into_iter().map(|x| match x {
                    J::Str(m) => m,
                    other => format!("{other:?}"),
                })),
                Ok(_) => s.warnings.push(format!("{}: expected a JSON array of strings", rel_str(p))),
                Err(e) => s.warnings.push(format!("{} is not valid JSON: {e}", rel_str(p))),
            }
        }
    }
    if let Some(p) = &f.summary {
        if let Some(t) = read(p, &mut s.warnings) {
            match summary::parse(&t) {
                Ok(j) => {
                    let r = summary::render(&j);
                    s.warnings.extend(r.warnings);
                    s.summary = Some((j, r.html));
                }
                Err(e) => s.warnings.push(format!("{} is not valid JSON: {e}", rel_str(p))),
            }
        }
    }
    if let Some(p) = &f.config {
        s.config = read(p, &mut s.warnings);
    }
    let mut skipped = Vec::new();
    for p in &svgs {
        if *next_fig >= opts.max_figures {
            skipped.push(rel_str(p));
            continue;
        }
        let Some(text) = read(p, &mut s.warnings) else { continue };
        match embeddable_svg(&text) {
            Ok(body) => {
                let meta = crate::read_svg_meta(&body);
                *next_fig += 1;
                s.figures.push(Fig {
                    id: format!("fig-{}", anchor(&rel_str(p))),
                    number: *next_fig,
                    title: if meta.title.is_empty() { rel_str(p) } else { meta.title },
                    caption: meta.caption,
                    file: rel_str(p),
                    png: root.join(p).with_extension("png").is_file().then(|| rel_str(&p.with_extension("png"))),
                    body,
                    group: group_of(&rel_str(p)).1,
                });
            }
            Err(why) => s.warnings.push(format!("figure {} not embedded: {why}", rel_str(p))),
        }
    }
    for p in &f.lone_pngs {
        if *next_fig >= opts.max_figures {
            skipped.push(rel_str(p));
            continue;
        }
        match ringlab_common::input::read_bytes(&root.join(p)) {
            Ok(bytes) => {
                *next_fig += 1;
                let file = rel_str(p);
                s.figures.push(Fig {
                    id: format!("fig-{}", anchor(&file)),
                    number: *next_fig,
                    title: file.clone(),
                    caption: String::new(),
                    png: None,
                    body: format!("<img alt=\"{}\" src=\"data:image/png;base64,{}\">", esc(&file), base64(&bytes)),
                    group: group_of(&file).1,
                    file,
                });
            }
            Err(e) => s.warnings.push(format!("could not read {}: {e}", rel_str(p))),
        }
    }
    for p in &f.csvs {
        match table::preview(&root.join(p), opts.max_table_rows) {
            Ok(pr) => s.tables.push((rel_str(p), pr.html(), pr.note())),
            Err(e) => s.warnings.push(format!("table {} could not be read: {e}", rel_str(p))),
        }
    }
    if !skipped.is_empty() {
        let n = skipped.len();
        s.warnings.push(format!(
            "{n} figure{} not embedded (the report shows at most {}); linked under \"Other files\"",
            if n == 1 { "" } else { "s" },
            opts.max_figures
        ));
    }
    s.others = skipped.into_iter().chain(f.others.iter().map(|p| rel_str(p))).collect();
    s
}

fn figure_html(f: &Fig, out: &mut String) {
    out.push_str(&format!("<figure id=\"{}\">\n<div class=\"plot\">\n{}\n</div>\n<figcaption><strong>Figure {}.</strong> {}", f.id, f.body, f.number, esc(&f.title)));
    if !f.caption.is_empty() {
        out.push_str(&format!(" — {}", esc(&f.caption)));
    }
    match &f.png {
        Some(png) => out.push_str(&format!(
            " <span class=\"file\">(<a href=\"{0}\">{0}</a>, <a href=\"{1}\">{1}</a>)</span></figcaption>\n</figure>\n",
            esc(&f.file),
            esc(png)
        )),
        None => out.push_str(&format!(" <span class=\"file\">(<a href=\"{0}\">{0}</a>)</span></figcaption>\n</figure>\n", esc(&f.file))),
    }
}

/// One folder's section. `lead` = the page opened with this folder's results and key
/// figures: they are not repeated, and its summary comes after its figures.
fn section_html(s: &Section, lead: bool, out: &mut String) {
    out.push_str(&format!("<section id=\"{}\">\n<h2>{}</h2>\n", s.id, esc(&s.heading)));
    if !s.warnings.is_empty() {
        let n = s.warnings.len();
        out.push_str(&format!(
            "<p class=\"warnings\"><strong>{n} warning{}</strong> from this folder: listed under <a href=\"#warnings\">All warnings</a>.</p>\n",
            if n == 1 { "" } else { "s" }
        ));
    }
    let summary = |out: &mut String| {
        if let Some((_, h)) = &s.summary {
            let heading = if lead { "All numbers of summary.json" } else { "Headline numbers" };
            out.push_str(&format!("<h3 id=\"{}-summary\">{heading}</h3>\n{h}\n", s.id));
        }
    };
    if !lead {
        summary(out);
    }
    let mut current: Option<&str> = None;
    for f in s.figures.iter().filter(|f| !(lead && f.group == KEY_FIGURES)) {
        if current != Some(f.group.as_str()) {
            let id = if current.is_none() { format!("{}-figures", s.id) } else { format!("{}-{}", s.id, anchor(&f.group)) };
            out.push_str(&format!("<h3 id=\"{id}\">{}</h3>\n", esc(&f.group)));
            current = Some(f.group.as_str());
        }
        figure_html(f, out);
    }
    if lead {
        summary(out);
    }
    if let Some(cfg) = &s.config {
        let lines = cfg.lines().count();
        let open = if lines <= 40 { " open" } else { "" };
        out.push_str(&format!(
            "<h3 id=\"{}-config\">Configuration</h3>\n<details{open}><summary><code>config.toml</code> ({lines} lines, the resolved input)</summary><pre>{}</pre></details>\n",
            s.id,
            esc(cfg)
        ));
    }
    if !s.tables.is_empty() {
        out.push_str(&format!("<h3 id=\"{}-tables\">Tables</h3>\n", s.id));
        for (name, h, note) in &s.tables {
            out.push_str(&format!("<h4><a href=\"{0}\"><code>{0}</code></a></h4>\n{h}\n<p class=\"note\">{1}</p>\n", esc(name), esc(note)));
        }
    }
    if !s.others.is_empty() {
        out.push_str("<h3>Other files</h3>\n<ul>");
        for o in &s.others {
            out.push_str(&format!("<li><a href=\"{}\"><code>{}</code></a></li>", esc(o), esc(o)));
        }
        out.push_str("</ul>\n");
    }
    out.push_str("</section>\n");
}

/// The page as a string (what [`build_report`] writes).
pub fn render_report(dir: &Path, opts: &ReportOptions) -> Result<String, ReportError> {
    if !dir.is_dir() {
        return Err(ReportError::NotAFolder(dir.to_path_buf()));
    }
    let folders = scan::scan(dir)?;
    let mut next_fig = 0;
    let sections: Vec<Section> = folders.iter().map(|f| read_section(dir, f, opts, &mut next_fig)).collect();
    let folder_name = dir
        .canonicalize()
        .ok()
        .and_then(|p| p.file_name().map(|n| n.to_string_lossy().to_string()))
        .unwrap_or_else(|| dir.display().to_string());
    let title = opts.title.map_or_else(|| format!("ringlab report — {folder_name}"), str::to_string);
    let n_fig: usize = sections.iter().map(|s| s.figures.len()).sum();
    let n_tab: usize = sections.iter().map(|s| s.tables.len()).sum();
    let warnings = lead::distinct(sections.iter().flat_map(|s| s.warnings.iter().map(move |w| (s.id.as_str(), s.heading.as_str(), w.as_str()))));
    let n_warn = warnings.len();

    let mut out = String::with_capacity(1 << 20);
    out.push_str("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n");
    // an empty data-URI icon: the browser does not go looking for favicon.ico
    out.push_str("<link rel=\"icon\" href=\"data:,\">\n");
    out.push_str(&format!("<meta name=\"generator\" content=\"ringlab {}\">\n<title>{}</title>\n<style>{CSS}</style>\n</head>\n<body>\n", esc(opts.version), esc(&title)));
    out.push_str(&format!("<header>\n<h1>{}</h1>\n<div class=\"meta\"><span>ringlab {}</span><span>folder <code>{}</code></span><span>{n_fig} figures</span><span>{n_tab} tables</span>", esc(&title), esc(opts.version), esc(&folder_name)));
    if n_warn > 0 {
        out.push_str(&format!("<span><a href=\"#warnings\">{n_warn} warning{}</a></span>", if n_warn == 1 { "" } else { "s" }));
    } else {
        out.push_str("<span class=\"ok\">no warnings</span>");
    }
    out.push_str("</div>\n</header>\n<main>\n");

    // the page opens with what the study was run for: its results, then its key figures
    let lead_section = sections.iter().position(|s| s.id == "results" && (!opts.results.is_empty() || s.figures.iter().any(|f| f.group == KEY_FIGURES)));
    if !opts.results.is_empty() {
        out.push_str(&lead::results_html(&opts.results));
    }
    if let Some(i) = lead_section {
        let key: Vec<&Fig> = sections[i].figures.iter().filter(|f| f.group == KEY_FIGURES).collect();
        if !key.is_empty() {
            out.push_str(&format!("<section id=\"key-figures\">\n<h2>{KEY_FIGURES}</h2>\n"));
            for f in key {
                figure_html(f, &mut out);
            }
            out.push_str("</section>\n");
        }
    }

    // table of contents
    out.push_str("<nav class=\"toc\"><strong>Contents</strong><ul>");
    if !opts.results.is_empty() {
        out.push_str("<li><a href=\"#results-table\">Results per variant</a></li>");
    }
    // sub-folders are usually variants of one study: compare their headline numbers
    let with_summary: Vec<&Section> = sections
        .iter()
        .filter(|s| s.id != "results" && s.summary.as_ref().is_some_and(|(j, _)| summary::has_numbers(j)))
        .collect();
    if with_summary.len() >= 2 {
        out.push_str("<li><a href=\"#comparison\">Comparison of the folders</a></li>");
    }
    if n_warn > 0 {
        out.push_str("<li><a href=\"#warnings\">All warnings</a></li>");
    }
    for s in &sections {
        out.push_str(&format!("<li><a href=\"#{}\">{}</a>", s.id, esc(&s.heading)));
        if !s.figures.is_empty() {
            out.push_str("<ul>");
            for f in &s.figures {
                out.push_str(&format!("<li><a href=\"#{}\">Figure {}: {}</a></li>", f.id, f.number, esc(&f.title)));
            }
            out.push_str("</ul>");
        }
        out.push_str("</li>");
    }
    out.push_str("</ul></nav>\n");
    if sections.is_empty() {
        out.push_str("<p class=\"note\">This folder holds no results (no summary, figures, tables or configuration).</p>\n");
    }

    if with_summary.len() >= 2 {
        let cols: Vec<(String, J)> = with_summary
            .iter()
            .filter_map(|s| s.summary.as_ref().map(|(j, _)| (s.heading.clone(), summary::scalar_view(j))))
            .collect();
        out.push_str("<section id=\"comparison\">\n<h2>Comparison of the folders</h2>\n<p class=\"note\">Headline numbers of the sub-folders side by side (one column per folder).</p>\n");
        out.push_str(&summary::matrix_table("quantity", &cols));
        out.push_str("\n</section>\n");
    }
    if n_warn > 0 {
        out.push_str("<section id=\"warnings\">\n<h2>All warnings</h2>\n<div class=\"warnings\"><ul>");
        for (w, from, n) in &warnings {
            let links: Vec<String> = from.iter().map(|(id, h)| format!("<a href=\"#{id}\">{}</a>", esc(h))).collect();
            let times = if *n > 1 { format!(" <span class=\"note\">({n} times)</span>") } else { String::new() };
            out.push_str(&format!("<li>{}: {}{times}</li>", links.join(", "), esc(w)));
        }
        out.push_str("</ul></div>\n</section>\n");
    }
    for (i, s) in sections.iter().enumerate() {
        section_html(s, lead_section == Some(i), &mut out);
    }
    out.push_str(&format!(
        "</main>\n<footer>Generated by ringlab {} from <code>{}</code>. Self-contained: nothing is loaded from elsewhere.</footer>\n</body>\n</html>\n",
        esc(opts.version),
        esc(&folder_name)
    ));
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn svg_prolog_is_removed_and_unsafe_svgs_are_refused() {
        let s = "<?xml version=\"1.0\"?>\n<!DOCTYPE svg>\n<svg xmlns=\"http://www.w3.org/2000/svg\"><rect/></svg>\n";
        assert_eq!(embeddable_svg(s).unwrap(), "<svg xmlns=\"http://www.w3.org/2000/svg\"><rect/></svg>");
        assert!(embeddable_svg("<svg><script>alert(1)</script></svg>").is_err());
        assert!(embeddable_svg("<svg><image href=\"https://x/y.png\"/></svg>").is_err());
        assert!(embeddable_svg("hello").is_err());
    }
}
