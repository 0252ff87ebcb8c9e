//! Parameter covariance from the Jacobian at the fit (docs/calibrate.md, "Uncertainty"):
//! C = s² (Jᵀ W J)⁻¹ with W = diag(1/σᵢ²), and s² either the residual variance
//! χ²/(n − p) (the scatter the fit actually left) or 1 (the σᵢ are taken as absolute).
//! Parameters held at a bound are left out (their rows are NaN), as the linearisation does
//! not hold there.

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

/// How the covariance is scaled.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SigmaScale {
    /// s² = χ²/(n − p): the measured σ set the relative weights only.
    Residual,
    /// s² = 1: the measured σ are the true scatter of each observation.
    Absolute,
}

/// The covariance of the fitted parameters and how it was scaled.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Covariance {
    /// p × p, row-major; NaN rows/columns for parameters at a bound.
    pub matrix: Vec<Vec<f64>>,
    /// The factor s² applied to (Jᵀ W J)⁻¹.
    pub scale: f64,
    pub scaled_by: SigmaScale,
    /// Jᵀ W J was singular (a parameter the data do not determine, or an exact
    /// dependence): a pseudo-inverse was used and the standard errors are not meaningful.
    pub singular: bool,
}

impl Covariance {
    /// Standard errors: the square roots of the diagonal.
    pub fn standard_errors(&self) -> Vec<f64> {
        // NaN (a parameter at a bound) stays NaN
        (0..self.matrix.len()).map(|i| self.matrix[i][i].sqrt()).collect()
    }

    /// Correlation matrix C_ij / √(C_ii C_jj).
    pub fn correlation(&self) -> Vec<Vec<f64>> {
        let se = self.standard_errors();
        let n = self.matrix.len();
        (0..n).map(|i| (0..n).map(|j| if i == j && se[i].is_finite() { 1.0 } else { self.matrix[i][j] / (se[i] * se[j]) }).collect()).collect()
    }

    pub fn as_matrix(&self) -> DMatrix<f64> {
        let n = self.matrix.len();
        DMatrix::from_fn(n, n, |i, j| self.matrix[i][j])
    }
}

/// The covariance from the (unweighted) model Jacobian `j` (n × p), the observation σ,
/// χ² at the fit and which parameters are free (not at a bound).
pub fn covariance(j: &DMatrix<f64>, sigma: &[f64], chi2: f64, free: &[bool], scaled_by: SigmaScale) -> Covariance {
    let p = j.ncols();
    let n = j.nrows();
    let idx: Vec<usize> = (0..p).filter(|&k| free[k]).collect();
    let jw = DMatrix::from_fn(n, idx.len(), |i, k| j[(i, idx[k])] / sigma[i]);
    let a = jw.transpose() * &jw;
    let dof = n.saturating_sub(idx.len());
    let (scale, scaled_by) = match scaled_by {
        SigmaScale::Residual if dof > 0 => (chi2 / dof as f64, SigmaScale::Residual),
        // no degrees of freedom left: the residual variance is undefined
        _ => (1.0, SigmaScale::Absolute),
    };
    let svd = a.clone().svd(true, true);
    let smax = svd.singular_values.iter().cloned().fold(0.0, f64::max);
    // relative to the largest singular value: a ratio below 1e-12 is numerically zero
    let singular = idx.is_empty() || svd.singular_values.iter().any(|&s| s <= 1e-12 * smax) || smax == 0.0;
    let inv = if singular { svd.pseudo_inverse(1e-12 * smax).unwrap_or_else(|_| DMatrix::from_element(idx.len(), idx.len(), f64::NAN)) } else { a.try_inverse().unwrap_or_else(|| DMatrix::from_element(idx.len(), idx.len(), f64::NAN)) };
    let mut m = vec![vec![f64::NAN; p]; p];
    for (a_, &i) in idx.iter().enumerate() {
        for (b_, &k) in idx.iter().enumerate() {
            m[i][k] = scale * inv[(a_, b_)];
        }
    }
    Covariance { matrix: m, scale, scaled_by, singular }
}

/// The standard deviation of each output from the parameter covariance, linearised through
/// the output Jacobian `g` (m × p): sd_k = √(g_k C g_kᵀ). Parameters at a bound (NaN in C)
/// contribute nothing.
pub fn propagate(g: &DMatrix<f64>, cov: &Covariance) -> Vec<f64> {
    let c = cov.as_matrix().map(|v| if v.is_finite() { v } else { 0.0 });
    (0..g.nrows())
        .map(|k| {
            let row: DVector<f64> = g.row(k).transpose();
            (row.transpose() * &c * &row)[(0, 0)].max(0.0).sqrt()
        })
        .collect()
}
