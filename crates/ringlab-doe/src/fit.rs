//! Least-squares fitting of a response-surface model by Householder QR, with coefficient
//! inference, ANOVA (lack of fit against pure error), R², adjusted R² and predicted R².

use crate::model::Model;
use nalgebra::{DMatrix, DVector};
use statrs::distribution::{ContinuousCDF, FisherSnedecor, StudentsT};

/// A coefficient with its inference. `se`, `t`, `p` are `None` when there are no residual
/// degrees of freedom or the residual is exactly zero.
#[derive(Debug, Clone, PartialEq)]
pub struct Coefficient {
    pub term: String,
    pub coef: f64,
    pub se: Option<f64>,
    pub t: Option<f64>,
    pub p: Option<f64>,
}

/// One ANOVA line.
#[derive(Debug, Clone, PartialEq)]
pub struct AnovaRow {
    pub df: usize,
    pub ss: f64,
    pub ms: Option<f64>,
    pub f: Option<f64>,
    pub p: Option<f64>,
}

/// ANOVA table. `lack_of_fit` and `pure_error` exist when some factor settings are
/// replicated and the distinct settings outnumber the terms.
#[derive(Debug, Clone, PartialEq)]
pub struct Anova {
    pub regression: AnovaRow,
    pub residual: AnovaRow,
    pub lack_of_fit: Option<AnovaRow>,
    pub pure_error: Option<AnovaRow>,
    /// The replicates agree to rounding (a deterministic simulator repeats itself): pure
    /// error is zero, so the lack-of-fit F has no denominator and is left out (`f`, `p` of
    /// `lack_of_fit` are `None`) instead of being a ratio of rounding noise.
    pub pure_error_zero: bool,
    pub total: AnovaRow,
}

/// A fitted model.
#[derive(Debug, Clone)]
pub struct Fit {
    pub model: Model,
    pub n: usize,
    pub coefficients: Vec<Coefficient>,
    pub r2: f64,
    pub r2_adj: Option<f64>,
    /// 1 − PRESS/SS_total; `None` when a run has leverage 1 (it cannot be predicted).
    pub r2_pred: Option<f64>,
    pub press: Option<f64>,
    /// Residual standard deviation √MS_res.
    pub s: Option<f64>,
    pub anova: Anova,
    pub fitted: Vec<f64>,
    pub residuals: Vec<f64>,
    pub leverage: Vec<f64>,
}

impl Fit {
    pub fn coef(&self) -> Vec<f64> {
        self.coefficients.iter().map(|c| c.coef).collect()
    }
    pub fn predict(&self, x: &[f64]) -> f64 {
        self.model.predict(&self.coef(), x)
    }
}

/// What can make a fit impossible.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FitError {
    #[error("the {model} model has {p} terms but only {n} usable runs: need at least {p}")]
    TooFewRuns { model: String, p: usize, n: usize },
    #[error("run {row}: {what} is not a finite number ({value})")]
    NotFinite { row: usize, what: String, value: f64 },
    #[error("term `{term}` cannot be estimated from this design (it is aliased with earlier terms); use a smaller model or more runs (in natural units a factor whose range is tiny against its values also does this: try --coded)")]
    Aliased { term: String },
    #[error("the response is constant ({value}): there is nothing to fit")]
    ConstantResponse { value: f64 },
}

fn finite(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}

/// Two-sided p value of a t statistic.
fn t_p(t: f64, df: usize) -> Option<f64> {
    if !t.is_finite() {
        return if t.is_infinite() { Some(0.0) } else { None };
    }
    let d = StudentsT::new(0.0, 1.0, df as f64).ok()?;
    Some((2.0 * d.sf(t.abs())).min(1.0))
}

/// Upper-tail p value of an F statistic.
fn f_p(f: f64, df1: usize, df2: usize) -> Option<f64> {
    if f.is_infinite() && f > 0.0 {
        return Some(0.0);
    }
    if !f.is_finite() || df1 == 0 || df2 == 0 {
        return None;
    }
    FisherSnedecor::new(df1 as f64, df2 as f64).ok().map(|d| d.sf(f))
}

fn row(df: usize, ss: f64, denom_ms: Option<f64>, denom_df: usize) -> AnovaRow {
    let ms = (df > 0).then(|| ss / df as f64);
    let f = match (ms, denom_ms) {
        // A zero denominator (an exact fit, identical replicates) leaves F undefined.
        (Some(m), Some(d)) if d > 0.0 => finite(m / d),
        _ => None,
    };
    let p = f.and_then(|f| f_p(f, df, denom_df));
    AnovaRow { df, ss, ms, f, p }
}

/// Fit `model` to points `x` (rows of k factor values, in the units the terms should use)
/// and responses `y`.
pub fn fit(model: &Model, x: &[Vec<f64>], y: &[f64]) -> Result<Fit, FitError> {
    let n = y.len();
    let p = model.p();
    for (i, (xi, &yi)) in x.iter().zip(y).enumerate() {
        if !yi.is_finite() {
            return Err(FitError::NotFinite { row: i + 1, what: "the response".into(), value: yi });
        }
        if let Some((j, &v)) = xi.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(FitError::NotFinite { row: i + 1, what: format!("factor {}", model.factors[j]), value: v });
        }
    }
    if n < p {
        return Err(FitError::TooFewRuns { model: model.kind.to_string(), p, n });
    }
    let mean = y.iter().sum::<f64>() / n as f64;
    let ss_tot: f64 = y.iter().map(|v| (v - mean).powi(2)).sum();
    if ss_tot <= 0.0 {
        return Err(FitError::ConstantResponse { value: mean });
    }

    let mut xm = DMatrix::<f64>::zeros(n, p);
    let mut buf = vec![0.0; p];
    for (i, xi) in x.iter().enumerate() {
        model.row_into(xi, &mut buf);
        for (j, v) in buf.iter().enumerate() {
            xm[(i, j)] = *v;
        }
    }
    let col_norms: Vec<f64> = (0..p).map(|j| xm.column(j).norm()).collect();
    let qr = xm.clone().qr();
    let r = qr.r();
    let q = qr.q();
    // A zero column, or one that lies in the span of the earlier ones, leaves a (near-)zero
    // diagonal in R: relative to its own norm that is the loss of all significant digits.
    for j in 0..p {
        if r[(j, j)].abs() <= 1e-10 * col_norms[j].max(f64::MIN_POSITIVE) {
            return Err(FitError::Aliased { term: model.term_name(model.terms[j]) });
        }
    }
    let yv = DVector::from_column_slice(y);
    let qty = q.transpose() * &yv;
    let beta = r.solve_upper_triangular(&qty).ok_or_else(|| FitError::Aliased { term: "?".into() })?;
    let rinv = r
        .solve_upper_triangular(&DMatrix::identity(p, p))
        .ok_or_else(|| FitError::Aliased { term: "?".into() })?;

    let fitted_v = &xm * &beta;
    let fitted: Vec<f64> = fitted_v.iter().copied().collect();
    let residuals: Vec<f64> = y.iter().zip(&fitted).map(|(a, b)| a - b).collect();
    let leverage: Vec<f64> = (0..n).map(|i| q.row(i).norm_squared()).collect();

    let ss_res: f64 = residuals.iter().map(|e| e * e).sum();
    let ss_reg: f64 = fitted.iter().map(|f| (f - mean).powi(2)).sum();
    let df_res = n - p;
    let df_reg = p - 1;
    let ms_res = (df_res > 0).then(|| ss_res / df_res as f64);

    let coefficients = (0..p)
        .map(|j| {
            let se = ms_res.map(|m| (m * rinv.row(j).norm_squared()).sqrt()).filter(|s| *s > 0.0);
            let t = se.map(|s| beta[j] / s);
            Coefficient {
                term: model.term_name(model.terms[j]),
                coef: beta[j],
                se,
                t,
                p: t.and_then(|t| t_p(t, df_res)),
            }
        })
        .collect();

    // PRESS: leave-one-out residuals e_i / (1 − h_ii).
    let press = if leverage.iter().all(|h| *h < 1.0 - 1e-10) {
        Some(residuals.iter().zip(&leverage).map(|(e, h)| (e / (1.0 - h)).powi(2)).sum::<f64>())
    } else {
        None
    };

    let (lack_of_fit, pure_error, pure_error_zero) = lack_of_fit(x, y, &fitted, p);
    let anova = Anova {
        regression: row(df_reg, ss_reg, ms_res, df_res),
        residual: row(df_res, ss_res, None, 0),
        lack_of_fit,
        pure_error,
        pure_error_zero,
        total: row(n - 1, ss_tot, None, 0),
    };
    Ok(Fit {
        model: model.clone(),
        n,
        coefficients,
        r2: 1.0 - ss_res / ss_tot,
        r2_adj: (df_res > 0).then(|| 1.0 - (ss_res / df_res as f64) / (ss_tot / (n - 1) as f64)),
        r2_pred: press.map(|pr| 1.0 - pr / ss_tot),
        press,
        s: ms_res.map(f64::sqrt),
        anova,
        fitted,
        residuals,
        leverage,
    })
}

/// Split the residual into pure error Σ(y − ȳ_g)² (variation among runs at identical
/// settings g) and lack of fit Σ n_g (ȳ_g − ŷ_g)² (group means against the model). Both are
/// summed directly, so SS_lof + SS_pe = SS_res is a check, not a definition. Settings are
/// compared at 12 significant digits, so values that went through a CSV file still group.
/// The third value says that pure error is zero to rounding (docs/doe.md, "Lack of fit").
fn lack_of_fit(x: &[Vec<f64>], y: &[f64], fitted: &[f64], p: usize) -> (Option<AnovaRow>, Option<AnovaRow>, bool) {
    let n = y.len();
    let key = |row: &Vec<f64>| -> Vec<i64> {
        row.iter()
            .map(|v| {
                let r = ringlab_common::units::round_sig(*v, 12);
                // f64 → ordered integer bits: equal values give equal keys
                r.to_bits() as i64
            })
            .collect()
    };
    let mut idx: Vec<usize> = (0..n).collect();
    let keys: Vec<Vec<i64>> = x.iter().map(key).collect();
    idx.sort_by(|&a, &b| keys[a].cmp(&keys[b]).then(a.cmp(&b)));
    let mut ss_pe = 0.0;
    let mut ss_lof = 0.0;
    let mut groups = 0usize;
    let mut start = 0;
    while start < n {
        let mut end = start + 1;
        while end < n && keys[idx[end]] == keys[idx[start]] {
            end += 1;
        }
        let g = &idx[start..end];
        let m = g.iter().map(|&i| y[i]).sum::<f64>() / g.len() as f64;
        ss_pe += g.iter().map(|&i| (y[i] - m).powi(2)).sum::<f64>();
        // The model predicts the same value at identical settings: use the group's mean fit.
        let fm = g.iter().map(|&i| fitted[i]).sum::<f64>() / g.len() as f64;
        ss_lof += g.len() as f64 * (m - fm).powi(2);
        groups += 1;
        start = end;
    }
    let df_pe = n - groups;
    if df_pe == 0 || groups <= p {
        return (None, None, false);
    }
    let df_lof = groups - p;
    let ms_pe = ss_pe / df_pe as f64;
    // Replicates that differ by no more than the ~10 significant digits a response keeps
    // through a CSV file have no scatter to test against: the F ratio would be lack of fit
    // over rounding noise (1e30 and p = 0), which says nothing.
    let scale = y.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    if ms_pe.sqrt() <= 1e-9 * scale {
        let ms_lof = ss_lof / df_lof as f64;
        let lof = AnovaRow { df: df_lof, ss: ss_lof, ms: Some(ms_lof), f: None, p: None };
        return (Some(lof), Some(AnovaRow { df: df_pe, ss: ss_pe, ms: Some(ms_pe), f: None, p: None }), true);
    }
    (Some(row(df_lof, ss_lof, Some(ms_pe), df_pe)), Some(row(df_pe, ss_pe, None, 0)), false)
}
