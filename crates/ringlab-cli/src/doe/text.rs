//! Readable text forms of the command results (what prints without `--json`).

use super::folder::RunReport;
use ringlab_doe::data::Selection;
use ringlab_doe::desirability::Goal;
use ringlab_doe::fit::{AnovaRow, Fit};
use ringlab_doe::fmt6 as f;
use ringlab_doe::optimize::Optimum;
use ringlab_doe::stationary::StationaryPoint;
use ringlab_doe::study::ResolvedStudy;
use std::fmt::Write;

fn o(v: Option<f64>) -> String {
    v.map(f).unwrap_or_else(|| "-".into())
}

pub fn run_report(study: &ResolvedStudy, rep: &RunReport) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "study `{}` ({} design, {} factor(s)): {} runs planned, {} selected, {} already done, {} run now: {} ok, {} failed",
        study.study,
        study.design.kind,
        study.factors.len(),
        rep.planned,
        rep.selected,
        rep.skipped,
        rep.executed,
        rep.ok,
        rep.failed.len()
    );
    for (run, e) in rep.failed.iter().take(20) {
        let _ = writeln!(s, "  run {run} failed: {e}");
    }
    if rep.failed.len() > 20 {
        let _ = writeln!(s, "  … {} more failures in failures.csv", rep.failed.len() - 20);
    }
    let _ = writeln!(s, "results: {}", rep.out.join("runs.csv").display());
    s
}

fn anova_line(s: &mut String, name: &str, r: &AnovaRow) {
    let _ = writeln!(s, "  {:<14} {:>4} {:>14} {:>14} {:>10} {:>10}", name, r.df, f(r.ss), o(r.ms), o(r.f), o(r.p));
}

pub fn fit_report(
    response: &str,
    fit: &Fit,
    sp: Option<&StationaryPoint>,
    units: &str,
    sel: &Selection,
    groups: &[(String, AnovaRow)],
) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "{} model of `{response}` in {units} units, {} runs", fit.model.kind, fit.n);
    if !sel.skipped.is_empty() {
        let _ = writeln!(s, "({} rows left out: failed runs or empty cells)", sel.skipped.len());
    }
    let natural = units == "natural";
    let _ = writeln!(s, "\n  {:<20} {:>14} {:>12} {:>10} {:>10}  {}", "term", "coef", "se", "t", "p", if natural { "unit" } else { "" });
    for (c, t) in fit.coefficients.iter().zip(&fit.model.terms) {
        let unit = if natural { term_unit(*t, response, sel).unwrap_or_default() } else { String::new() };
        let _ = writeln!(s, "  {:<20} {:>14} {:>12} {:>10} {:>10}  {unit}", c.term, f(c.coef), o(c.se), o(c.t), o(c.p));
    }
    let _ = writeln!(s, "\n  S = {}   R² = {}   R²(adj) = {}   R²(pred) = {}", o(fit.s), f(fit.r2), o(fit.r2_adj), o(fit.r2_pred));
    let _ = writeln!(s, "\nanalysis of variance\n  {:<14} {:>4} {:>14} {:>14} {:>10} {:>10}", "source", "df", "ss", "ms", "f", "p");
    let a = &fit.anova;
    anova_line(&mut s, "regression", &a.regression);
    for (n, r) in groups {
        anova_line(&mut s, &format!("  {n}"), r);
    }
    anova_line(&mut s, "residual", &a.residual);
    if let Some(l) = &a.lack_of_fit {
        anova_line(&mut s, "  lack of fit", l);
    }
    if let Some(p) = &a.pure_error {
        anova_line(&mut s, "  pure error", p);
    }
    anova_line(&mut s, "total", &a.total);
    if a.pure_error_zero {
        let _ = writeln!(
            s,
            "note: the replicated runs gave identical responses (pure error = 0, as a deterministic simulator does):\n      there is no lack-of-fit test; the whole residual is lack of fit, so S, the standard errors and the\n      p-values measure how far the model is from the simulator, not measurement noise"
        );
    }
    if let Some(sp) = sp {
        let _ = write!(s, "\nstationary point: {}", sp.kind.name());
        if let Some(p) = &sp.point {
            let coords: Vec<String> = fit.model.factors.iter().zip(p).map(|(n, v)| format!("{n} = {}", f(*v))).collect();
            let _ = write!(s, " at {}, predicted {} = {}", coords.join(", "), response, o(sp.predicted));
        }
        let ev: Vec<String> = sp.eigenvalues.iter().map(|v| f(*v)).collect();
        let _ = writeln!(s, " (eigenvalues {})", ev.join(", "));
        if ringlab_doe::summary::inside_box(sel, !natural, sp) == Some(false) {
            let ranges: Vec<String> = sel
                .factors
                .iter()
                .map(|fd| {
                    let v = if natural { &fd.natural } else { &fd.coded };
                    let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
                    let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                    format!("{} {} … {}", fd.name, f(lo), f(hi))
                })
                .collect();
            let _ = writeln!(s, "warning: the stationary point lies outside the design region ({}): an extrapolation of the surface, not a {} the runs support", ranges.join(", "), sp.kind.name());
        }
    }
    s
}

/// The unit of a column named with its unit suffix (`torque_mean_Nm`, `blowby_L_per_min`),
/// when the suffix is a unit ringlab knows.
fn response_unit(name: &str) -> Option<String> {
    let parts: Vec<&str> = name.split('_').collect();
    // `L_per_min` → `L/min`: try the last three, then the last segment
    if parts.len() >= 4 && parts[parts.len() - 2] == "per" {
        let u = format!("{}/{}", parts[parts.len() - 3], parts[parts.len() - 1]);
        if ringlab_doe::study::factor::dim_of_unit(&u).is_some() {
            return Some(u);
        }
    }
    let last = *parts.last()?;
    (parts.len() > 1 && ringlab_doe::study::factor::dim_of_unit(last).is_some()).then(|| last.to_string())
}

/// The unit of a natural-unit coefficient: the response's unit over the units of the term's
/// factors; `None` where a unit is not known.
fn term_unit(t: ringlab_doe::model::Term, response: &str, sel: &Selection) -> Option<String> {
    use ringlab_doe::model::Term;
    let y = response_unit(response)?;
    // the study's unit of the factor, else the unit its column name ends with
    let u = |i: usize| sel.factors.get(i).and_then(|fd| if fd.unit.is_empty() { response_unit(&fd.name) } else { Some(fd.unit.clone()) });
    let wrap = |u: String| if u.contains(['/', ' ', '*']) { format!("({u})") } else { u };
    let below = match t {
        Term::Intercept => return Some(y),
        Term::Linear(i) => wrap(u(i)?),
        Term::Square(i) => format!("{}^2", wrap(u(i)?)),
        Term::Product(i, j) => format!("({}*{})", wrap(u(i)?), wrap(u(j)?)),
    };
    Some(format!("{y}/{below}"))
}

pub fn optimum_report(sel: &Selection, goals: &[Goal], opt: &Optimum) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "composite desirability D = {}", f(opt.composite));
    let _ = writeln!(s, "optimum:");
    for (fd, c) in sel.factors.iter().zip(&opt.x) {
        let unit = if fd.unit.is_empty() { String::new() } else { format!(" {}", fd.unit) };
        let _ = writeln!(s, "  {:<20} {}{unit}   (coded {})", fd.name, f(fd.to_natural(*c)), f(*c));
    }
    let _ = writeln!(s, "responses:");
    for ((g, y), d) in goals.iter().zip(&opt.predicted).zip(&opt.d) {
        let _ = writeln!(s, "  {:<20} {}   d = {}", g.response, f(*y), f(*d));
    }
    if opt.composite == 0.0 {
        let _ = writeln!(s, "warning: no setting in the design region meets every goal's acceptable range (D = 0)");
    }
    s
}

#[cfg(test)]
mod tests {
    use super::response_unit;

    #[test]
    fn units_from_column_suffixes() {
        assert_eq!(response_unit("torque_mean_Nm").as_deref(), Some("Nm"));
        assert_eq!(response_unit("blowby_L_per_min").as_deref(), Some("L/min"));
        assert_eq!(response_unit("width_mm").as_deref(), Some("mm"));
        assert_eq!(response_unit("rotation_periodic"), None);
        assert_eq!(response_unit("mm"), None);
    }
}
