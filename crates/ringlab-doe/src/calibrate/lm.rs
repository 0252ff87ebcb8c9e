//! Weighted least squares by Levenberg–Marquardt (docs/calibrate.md, "Method"):
//! minimise χ²(x) = Σ ((fᵢ(x) − yᵢ)/σᵢ)² over lo ≤ x ≤ hi. Each iteration solves
//! (JᵀJ + λ D) δ = −Jᵀr with Marquardt's scaling D = diag(JᵀJ) (so that the step does not
//! depend on the units of the parameters), projects x + δ onto the bounds and keeps it when
//! χ² falls. Two damping values (λ and 10 λ) are tried in one batch, so that on two or
//! more cores a rejected step costs no extra wall time.

use super::covariance::{covariance, Covariance, SigmaScale};
use super::fd;
use super::model::Model;
use super::CalibrateError;
use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

/// A parameter to fit: its name (for messages), start and bounds (±inf for none).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Parameter {
    pub name: String,
    pub start: f64,
    pub lo: f64,
    pub hi: f64,
}

/// One measured value with its standard deviation (the weight is 1/σ²).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Observation {
    pub name: String,
    pub value: f64,
    pub sigma: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct FitOptions {
    pub max_iterations: usize,
    /// Stop when χ² falls by less than this fraction in an iteration.
    pub ftol: f64,
    /// Stop when χ² falls by less than this in an iteration: a change of χ² well below 1 moves
    /// the parameters by a small part of their standard errors, and below it a simulator's
    /// numerical roughness (grids, adaptive steps) makes the steps creep.
    pub chi2_tol: f64,
    /// Stop when no parameter moves by more than this fraction of its step scale.
    pub xtol: f64,
    /// Finite-difference step relative to the parameter's size ([`fd::step`]).
    pub rel_step: f64,
    pub lambda0: f64,
    pub sigma_scale: SigmaScale,
}

impl Default for FitOptions {
    fn default() -> Self {
        FitOptions { max_iterations: 30, ftol: 1e-6, chi2_tol: 0.01, xtol: 1e-6, rel_step: 1e-3, lambda0: 1e-2, sigma_scale: SigmaScale::Residual }
    }
}

/// Why the iterations stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Stop {
    /// χ² fell by less than `ftol` (relative) or `chi2_tol` in the last iteration.
    ChiSquare,
    /// The last step moved no parameter by more than `xtol` of its scale.
    Step,
    /// The projected gradient vanished (a minimum, or every parameter held at a bound).
    Gradient,
    /// No damping found a step that lowers χ²: a minimum to the resolution of the model.
    NoDescent,
    MaxIterations,
}

/// One iteration, for progress.
#[derive(Debug, Clone, PartialEq)]
pub struct Iteration {
    pub iteration: usize,
    pub chi2: f64,
    pub lambda: f64,
    pub x: Vec<f64>,
    pub evaluations: usize,
}

#[derive(Debug, Clone, PartialEq)]
pub struct FitResult {
    pub x: Vec<f64>,
    pub chi2: f64,
    /// Degrees of freedom n − p (p counts the free parameters).
    pub dof: usize,
    /// Model outputs at `x`.
    pub outputs: Vec<f64>,
    /// Model Jacobian at `x` (outputs × parameters, unweighted).
    pub jacobian: DMatrix<f64>,
    pub at_bound: Vec<bool>,
    pub covariance: Covariance,
    pub iterations: usize,
    /// Model evaluations asked for (cached ones included).
    pub evaluations: usize,
    pub stop: Stop,
}

fn chi2_of(f: &[f64], obs: &[Observation]) -> f64 {
    f.iter().zip(obs).map(|(fi, o)| ((fi - o.value) / o.sigma).powi(2)).sum()
}

fn check(params: &[Parameter], obs: &[Observation]) -> Result<(), CalibrateError> {
    for p in params {
        let bad = |r: &str| Err(CalibrateError::Parameter { name: p.name.clone(), reason: r.to_string() });
        if p.lo.is_nan() || p.hi.is_nan() || p.lo >= p.hi {
            return bad(&format!("bounds {} … {} must have low < high", p.lo, p.hi));
        }
        if !p.start.is_finite() || p.start < p.lo || p.start > p.hi {
            return bad(&format!("start {} must be finite and within {} … {}", p.start, p.lo, p.hi));
        }
    }
    for o in obs {
        if !o.value.is_finite() || !(o.sigma.is_finite() && o.sigma > 0.0) {
            return Err(CalibrateError::Observation { name: o.name.clone(), reason: format!("value {} and σ {} must be finite, σ > 0", o.value, o.sigma) });
        }
    }
    if obs.len() < params.len() {
        return Err(CalibrateError::TooFewObservations { observations: obs.len(), parameters: params.len() });
    }
    Ok(())
}

/// Evaluate a batch; every point must give `n` outputs. Failures stay per point.
fn eval(model: &dyn Model, points: &[Vec<f64>], n: usize, count: &mut usize) -> Vec<Result<Vec<f64>, CalibrateError>> {
    *count += points.len();
    model
        .eval_batch(points)
        .into_iter()
        .zip(points)
        .map(|(r, p)| match r {
            Ok(v) if v.len() == n => Ok(v),
            Ok(v) => Err(CalibrateError::OutputCount { got: v.len(), expected: n }),
            Err(message) => Err(CalibrateError::Model { point: format!("{p:?}"), message }),
        })
        .collect()
}

/// The Jacobian at `x`, its points as one batch.
fn jacobian(model: &dyn Model, x: &[f64], f0: &[f64], lo: &[f64], hi: &[f64], opts: &FitOptions, count: &mut usize) -> Result<DMatrix<f64>, CalibrateError> {
    let pts = fd::points(x, lo, hi, opts.rel_step);
    let f: Vec<Vec<f64>> = eval(model, &pts, f0.len(), count).into_iter().collect::<Result<_, _>>()?;
    Ok(fd::assemble(x, f0, &pts, &f))
}

/// Parameters at a bound whose gradient pushes them outward: held there.
fn held(x: &[f64], g: &DVector<f64>, lo: &[f64], hi: &[f64]) -> Vec<bool> {
    (0..x.len()).map(|j| (x[j] <= lo[j] && g[j] > 0.0) || (x[j] >= hi[j] && g[j] < 0.0)).collect()
}

/// Fit `params` to `obs`. `progress` sees every accepted iteration.
pub fn fit(model: &dyn Model, params: &[Parameter], obs: &[Observation], opts: &FitOptions, progress: &dyn Fn(&Iteration)) -> Result<FitResult, CalibrateError> {
    check(params, obs)?;
    let n = obs.len();
    let p = params.len();
    let lo: Vec<f64> = params.iter().map(|q| q.lo).collect();
    let hi: Vec<f64> = params.iter().map(|q| q.hi).collect();
    let sigma: Vec<f64> = obs.iter().map(|o| o.sigma).collect();
    // the scale a step is measured against (the finite-difference step over rel_step)
    let scale: Vec<f64> = params.iter().map(|q| fd::step(q.start, q.lo, q.hi, 1.0)).collect();
    let mut count = 0;
    let mut x: Vec<f64> = params.iter().map(|q| q.start).collect();
    let mut f = eval(model, &[x.clone()], n, &mut count).remove(0)?;
    let mut chi2 = chi2_of(&f, obs);
    let mut lambda = opts.lambda0;
    let mut stop = Stop::MaxIterations;
    let mut iterations = 0;
    progress(&Iteration { iteration: 0, chi2, lambda, x: x.clone(), evaluations: count });
    while iterations < opts.max_iterations {
        let j = jacobian(model, &x, &f, &lo, &hi, opts, &mut count)?;
        let jw = DMatrix::from_fn(n, p, |i, k| j[(i, k)] / sigma[i]);
        let r = DVector::from_fn(n, |i, _| (f[i] - obs[i].value) / sigma[i]);
        let g = jw.transpose() * &r;
        let fixed = held(&x, &g, &lo, &hi);
        let gmax = (0..p).filter(|&k| !fixed[k]).map(|k| (g[k] * scale[k]).abs()).fold(0.0, f64::max);
        if gmax <= 1e-12 * chi2.max(f64::MIN_POSITIVE) || chi2 == 0.0 {
            stop = Stop::Gradient;
            break;
        }
        let a = jw.transpose() * &jw;
        let dmax = (0..p).map(|k| a[(k, k)]).fold(0.0, f64::max).max(f64::MIN_POSITIVE);
        let trial = |lam: f64| -> Vec<f64> {
            // the held parameters stay where they are: their rows and columns are dropped
            let mut m = a.clone();
            let mut rhs = -g.clone();
            for k in 0..p {
                m[(k, k)] += lam * a[(k, k)].max(1e-12 * dmax);
                if fixed[k] {
                    for l in 0..p {
                        m[(k, l)] = 0.0;
                        m[(l, k)] = 0.0;
                    }
                    m[(k, k)] = 1.0;
                    rhs[k] = 0.0;
                }
            }
            let d = m.lu().solve(&rhs).unwrap_or_else(|| DVector::zeros(p));
            (0..p).map(|k| (x[k] + d[k]).clamp(lo[k], hi[k])).collect()
        };
        let mut accepted = None;
        while lambda < 1e12 {
            let cands = [lambda, 10.0 * lambda];
            let pts: Vec<Vec<f64>> = cands.iter().map(|&l| trial(l)).collect();
            let res = eval(model, &pts, n, &mut count);
            // a point where the model fails counts as no descent: the damping grows
            let best = res
                .into_iter()
                .enumerate()
                .filter_map(|(i, r)| r.ok().map(|v| (i, chi2_of(&v, obs), v)))
                .filter(|(_, c, _)| c.is_finite())
                .min_by(|a, b| a.1.total_cmp(&b.1).then(a.0.cmp(&b.0)));
            match best {
                Some((i, c, v)) if c < chi2 => {
                    accepted = Some((pts[i].clone(), c, v));
                    lambda = (cands[i] / 10.0).max(1e-12);
                    break;
                }
                _ => lambda *= 100.0,
            }
        }
        iterations += 1;
        let Some((xn, cn, fnew)) = accepted else {
            stop = Stop::NoDescent;
            break;
        };
        let moved = (0..p).map(|k| (xn[k] - x[k]).abs() / scale[k]).fold(0.0, f64::max);
        let fell_abs = chi2 - cn;
        let fell = fell_abs / chi2.max(f64::MIN_POSITIVE);
        x = xn;
        f = fnew;
        chi2 = cn;
        progress(&Iteration { iteration: iterations, chi2, lambda, x: x.clone(), evaluations: count });
        if fell < opts.ftol || fell_abs < opts.chi2_tol {
            stop = Stop::ChiSquare;
            break;
        }
        if moved < opts.xtol {
            stop = Stop::Step;
            break;
        }
    }
    let jac = jacobian(model, &x, &f, &lo, &hi, opts, &mut count)?;
    let at_bound: Vec<bool> = (0..p).map(|k| x[k] <= lo[k] || x[k] >= hi[k]).collect();
    let free: Vec<bool> = at_bound.iter().map(|b| !b).collect();
    let cov = covariance(&jac, &sigma, chi2, &free, opts.sigma_scale);
    let dof = n - free.iter().filter(|b| **b).count();
    Ok(FitResult { x, chi2, dof, outputs: f, jacobian: jac, at_bound, covariance: cov, iterations, evaluations: count, stop })
}
