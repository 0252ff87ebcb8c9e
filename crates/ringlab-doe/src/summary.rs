//! The results of a fit and of an optimisation as typed, serialisable summaries (what
//! `doe fit --json` / `fit.json` and `doe optimize --json` / `optimum.json` hold), and the
//! computations behind them on a selection of a runs table. Non-finite numbers serialise
//! as `null` (JSON has no NaN).

use crate::data::Selection;
use crate::desirability::Goal;
use crate::fit::{self, AnovaRow, Fit};
use crate::model::{Model, ModelKind};
use crate::optimize::{self, Optimum, SearchOptions, Surface};
use crate::stationary::StationaryPoint;
use crate::DoeError;
use serde::Serialize;
use std::collections::BTreeMap;

/// A number that is `null` in JSON when not finite.
fn finite(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}

fn finite_opt(v: Option<f64>) -> Option<f64> {
    v.and_then(finite)
}

/// One row of an analysis-of-variance table.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AnovaSummary {
    pub df: usize,
    pub ss: Option<f64>,
    pub ms: Option<f64>,
    pub f: Option<f64>,
    pub p: Option<f64>,
}

impl From<&AnovaRow> for AnovaSummary {
    fn from(r: &AnovaRow) -> Self {
        AnovaSummary { df: r.df, ss: finite(r.ss), ms: finite_opt(r.ms), f: finite_opt(r.f), p: finite_opt(r.p) }
    }
}

/// One coefficient of the fitted model.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TermSummary {
    pub term: String,
    pub coef: Option<f64>,
    pub se: Option<f64>,
    pub t: Option<f64>,
    pub p: Option<f64>,
}

/// The analysis of variance of a fit; lack of fit and pure error only with replicates.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AnovaTable {
    pub regression: AnovaSummary,
    pub residual: AnovaSummary,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lack_of_fit: Option<AnovaSummary>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pure_error: Option<AnovaSummary>,
    /// The replicated runs gave identical responses: no lack-of-fit test (docs/doe.md).
    pub pure_error_zero: bool,
    pub total: AnovaSummary,
}

/// The stationary point of a second-order surface.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StationarySummary {
    /// `{factor: value}`; `null` when the surface has no unique stationary point.
    pub point: Option<BTreeMap<String, Option<f64>>>,
    pub predicted: Option<f64>,
    pub kind: &'static str,
    pub eigenvalues: Vec<Option<f64>>,
    pub inside_design_region: Option<bool>,
}

/// A fitted response surface.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FitSummary {
    pub response: String,
    pub factors: Vec<String>,
    /// `natural` or `coded`: the units of the factors in the coefficients.
    pub units: &'static str,
    pub n: usize,
    pub model: String,
    pub terms: Vec<TermSummary>,
    pub s: Option<f64>,
    pub r2: Option<f64>,
    pub r2_adj: Option<f64>,
    pub r2_pred: Option<f64>,
    pub press: Option<f64>,
    pub anova: AnovaTable,
    /// Sequential sums of squares per group of terms (linear, interaction, square).
    pub anova_terms: BTreeMap<String, AnovaSummary>,
    pub stationary_point: Option<StationarySummary>,
    /// Data rows (1-based) left out: failed runs, empty or non-numeric cells.
    pub rows_skipped: Vec<usize>,
    /// `study` (coding from study.json) or `data` (from the columns' ranges).
    pub coding_from: &'static str,
}

/// `{name: value}` of names and values.
fn point_map(names: &[String], x: &[f64]) -> BTreeMap<String, Option<f64>> {
    names.iter().zip(x).map(|(n, v)| (n.clone(), finite(*v))).collect()
}

/// Fit one response of a selection.
pub fn fit_response(sel: &Selection, response: usize, kind: ModelKind, coded: bool) -> Result<Fit, DoeError> {
    let names: Vec<String> = sel.factors.iter().map(|f| f.name.clone()).collect();
    let model = Model::new(kind, names);
    Ok(fit::fit(&model, &sel.points(coded), &sel.responses[response].1)?)
}

/// Whether the stationary point lies in the box of the data (fitted units).
pub fn inside_box(sel: &Selection, coded: bool, sp: &StationaryPoint) -> Option<bool> {
    let p = sp.point.as_ref()?;
    Some(sel.factors.iter().zip(p).all(|(f, v)| {
        let vals = if coded { &f.coded } else { &f.natural };
        let lo = vals.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = vals.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let tol = 1e-9 * (hi - lo);
        *v >= lo - tol && *v <= hi + tol
    }))
}

/// The summary of a fit of response `response` (name) over a selection.
pub fn fit_summary(response: &str, fit: &Fit, sel: &Selection, coded: bool, stationary: Option<&StationaryPoint>, groups: &[(String, AnovaRow)]) -> FitSummary {
    let a = &fit.anova;
    FitSummary {
        response: response.to_string(),
        factors: fit.model.factors.clone(),
        units: if coded { "coded" } else { "natural" },
        n: fit.n,
        model: fit.model.kind.to_string(),
        terms: fit
            .coefficients
            .iter()
            .map(|c| TermSummary { term: c.term.clone(), coef: finite(c.coef), se: finite_opt(c.se), t: finite_opt(c.t), p: finite_opt(c.p) })
            .collect(),
        s: finite_opt(fit.s),
        r2: finite(fit.r2),
        r2_adj: finite_opt(fit.r2_adj),
        r2_pred: finite_opt(fit.r2_pred),
        press: finite_opt(fit.press),
        anova: AnovaTable {
            regression: (&a.regression).into(),
            residual: (&a.residual).into(),
            lack_of_fit: a.lack_of_fit.as_ref().map(Into::into),
            pure_error: a.pure_error.as_ref().map(Into::into),
            pure_error_zero: a.pure_error_zero,
            total: (&a.total).into(),
        },
        anova_terms: groups.iter().map(|(n, r)| (n.clone(), r.into())).collect(),
        stationary_point: stationary.map(|s| StationarySummary {
            point: s.point.as_ref().map(|p| point_map(&fit.model.factors, p)),
            predicted: finite_opt(s.predicted),
            kind: s.kind.name(),
            eigenvalues: s.eigenvalues.iter().map(|v| finite(*v)).collect(),
            inside_design_region: inside_box(sel, coded, s),
        }),
        rows_skipped: sel.skipped.clone(),
        coding_from: sel.coding_from,
    }
}

/// The coded box searched.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Region {
    pub low: Vec<f64>,
    pub high: Vec<f64>,
}

/// The best composite desirability and where it is.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OptimumSummary {
    /// `{factor: natural value}`.
    pub optimum: BTreeMap<String, Option<f64>>,
    pub optimum_coded: BTreeMap<String, Option<f64>>,
    /// `{factor: unit}`.
    pub units: BTreeMap<String, String>,
    /// `{response: predicted value}` at the optimum.
    pub responses: BTreeMap<String, Option<f64>>,
    /// `{response: individual desirability}`.
    pub desirability: BTreeMap<String, Option<f64>>,
    pub composite_desirability: Option<f64>,
    pub model: String,
    pub factors: Vec<String>,
    pub region_coded: Region,
}

/// Fit every goal's response in coded units and search the coded box of the data for the
/// best composite desirability.
pub fn optimize_selection(sel: &Selection, goals: &[Goal], kind: ModelKind, seed: Option<u64>) -> Result<(Optimum, OptimumSummary), DoeError> {
    let mut surfaces = Vec::with_capacity(goals.len());
    for (i, g) in goals.iter().enumerate() {
        let f = fit_response(sel, i, kind, true).map_err(|e| DoeError::Flag { flag: format!("--goal {}", g.response), message: e.to_string() })?;
        surfaces.push(Surface { coef: f.coef(), model: f.model });
    }
    let (lo, hi) = sel.coded_box();
    let mut opts = SearchOptions::default();
    if let Some(s) = seed {
        opts.seed = s;
    }
    let opt = optimize::optimize(&surfaces, goals, &lo, &hi, opts);
    let names: Vec<String> = sel.factors.iter().map(|f| f.name.clone()).collect();
    let natural: Vec<f64> = sel.factors.iter().zip(&opt.x).map(|(f, c)| ringlab_common::units::round_sig(f.to_natural(*c), 12)).collect();
    let rnames: Vec<String> = goals.iter().map(|g| g.response.clone()).collect();
    let summary = OptimumSummary {
        optimum: point_map(&names, &natural),
        optimum_coded: point_map(&names, &opt.x),
        units: sel.factors.iter().map(|f| (f.name.clone(), f.unit.clone())).collect(),
        responses: point_map(&rnames, &opt.predicted),
        desirability: point_map(&rnames, &opt.d),
        composite_desirability: finite(opt.composite),
        model: kind.to_string(),
        factors: names,
        region_coded: Region { low: lo, high: hi },
    };
    Ok((opt, summary))
}
