//! What a study's report opens with: its results tables (one row per variant, the numbers
//! the terminal prints) and its key figures; and the warnings, each shown once with how
//! often it occurred. See `docs/report.md`.

use super::html::esc;

/// A table of results given by the caller (the CLI builds it from the same specification
/// as its terminal table, so both show the same numbers).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ResultsTable {
    pub title: String,
    /// Heading of the first column (what a row is: "variant", "run").
    pub first: String,
    /// (quantity, unit) per column.
    pub columns: Vec<(String, String)>,
    /// Row name and one text per column ("-" where a value is absent).
    pub rows: Vec<(String, Vec<String>)>,
}

/// The results tables as HTML.
pub fn results_html(tables: &[ResultsTable]) -> String {
    let mut out = String::from("<section id=\"results-table\">\n<h2>Results per variant</h2>\n");
    for t in tables {
        out.push_str(&format!("<h3>{}</h3>\n<div class=\"table-wrap\"><table class=\"results\"><thead><tr><th>{}</th>", esc(&t.title), esc(&t.first)));
        for (q, u) in &t.columns {
            if u.is_empty() {
                out.push_str(&format!("<th>{}</th>", esc(q)));
            } else {
                out.push_str(&format!("<th>{}<br><span class=\"unit\">{}</span></th>", esc(q), esc(u)));
            }
        }
        out.push_str("</tr></thead><tbody>");
        for (name, cells) in &t.rows {
            out.push_str(&format!("<tr><th scope=\"row\">{}</th>", esc(name)));
            for c in cells {
                out.push_str(&format!("<td class=\"num\">{}</td>", esc(c)));
            }
            out.push_str("</tr>");
        }
        out.push_str("</tbody></table></div>\n");
    }
    out.push_str("</section>\n");
    out
}

/// Distinct warnings in first-seen order, each with the sections it came from and its
/// count: a warning repeated by every variant or every step is listed once.
pub fn distinct<'a>(all: impl Iterator<Item = (&'a str, &'a str, &'a str)>) -> Vec<(String, Vec<(String, String)>, usize)> {
    let mut out: Vec<(String, Vec<(String, String)>, usize)> = Vec::new();
    for (id, heading, w) in all {
        match out.iter_mut().find(|(m, _, _)| m == w) {
            Some((_, from, n)) => {
                *n += 1;
                if !from.iter().any(|(i, _)| i == id) {
                    from.push((id.to_string(), heading.to_string()));
                }
            }
            None => out.push((w.to_string(), vec![(id.to_string(), heading.to_string())], 1)),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn repeated_warnings_are_counted_once() {
        let d = distinct([("a", "A", "w1"), ("b", "B", "w1"), ("a", "A", "w2"), ("a", "A", "w1")].into_iter());
        assert_eq!(d.len(), 2);
        assert_eq!(d[0].0, "w1");
        assert_eq!(d[0].2, 3);
        assert_eq!(d[0].1.len(), 2);
        assert_eq!(d[1].2, 1);
    }

    #[test]
    fn results_table_has_units_under_quantities() {
        let t = ResultsTable { title: "t".into(), first: "variant".into(), columns: vec![("torque".into(), "Nm".into())], rows: vec![("a<b".into(), vec!["1.5".into()])] };
        let h = results_html(&[t]);
        assert!(h.contains("<th>torque<br><span class=\"unit\">Nm</span></th>"));
        assert!(h.contains("<th scope=\"row\">a&lt;b</th><td class=\"num\">1.5</td>"));
    }
}
