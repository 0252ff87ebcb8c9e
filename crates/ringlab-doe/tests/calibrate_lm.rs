//! Levenberg–Marquardt on problems with known answers, bounds, and the recovery of known
//! coefficients from noisy data over many seeds (docs/calibrate.md).

use approx::assert_relative_eq;
use ringlab_doe::calibrate::{fit, FitOptions, Observation, Parameter, ParallelFn, SigmaScale};
use ringlab_doe::rng::SplitMix64;

fn par(name: &str, start: f64, lo: f64, hi: f64) -> Parameter {
    Parameter { name: name.into(), start, lo, hi }
}

fn quiet(_: &ringlab_doe::calibrate::lm::Iteration) {}

#[test]
fn linear_least_squares_gives_the_exact_answer_and_covariance() {
    // y = a + b t at t = 0..5 with unequal sigma; the weighted normal equations are the answer
    let t = [0.0, 1.0, 2.0, 3.0, 4.0, 5.0];
    let y = [1.1, 2.9, 5.2, 7.1, 8.8, 11.3];
    let s = [0.1, 0.2, 0.1, 0.3, 0.2, 0.1];
    let obs: Vec<Observation> = (0..6).map(|i| Observation { name: format!("y{i}"), value: y[i], sigma: s[i] }).collect();
    let model = ParallelFn(|p: &[f64]| Ok(t.iter().map(|ti| p[0] + p[1] * ti).collect()));
    let opts = FitOptions { sigma_scale: SigmaScale::Absolute, rel_step: 1e-6, chi2_tol: 0.0, ..FitOptions::default() };
    let r = fit(&model, &[par("a", 0.0, -100.0, 100.0), par("b", 0.0, -100.0, 100.0)], &obs, &opts, &quiet).unwrap();
    let (mut sw, mut st, mut stt, mut sy, mut sty) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for i in 0..6 {
        let w = 1.0 / (s[i] * s[i]);
        sw += w;
        st += w * t[i];
        stt += w * t[i] * t[i];
        sy += w * y[i];
        sty += w * t[i] * y[i];
    }
    let det = sw * stt - st * st;
    let a = (stt * sy - st * sty) / det;
    let b = (sw * sty - st * sy) / det;
    assert_relative_eq!(r.x[0], a, epsilon = 1e-6);
    assert_relative_eq!(r.x[1], b, epsilon = 1e-6);
    // (Jᵀ W J)⁻¹ = [[stt, -st], [-st, sw]] / det
    let c = &r.covariance.matrix;
    assert_relative_eq!(c[0][0], stt / det, max_relative = 1e-5);
    assert_relative_eq!(c[1][1], sw / det, max_relative = 1e-5);
    assert_relative_eq!(c[0][1], -st / det, max_relative = 1e-5);
    assert_eq!(r.dof, 4);
    // scaled by the residual variance: the same matrix times chi2 / (n - p)
    let opts = FitOptions { sigma_scale: SigmaScale::Residual, ..opts };
    let r2 = fit(&model, &[par("a", 0.0, -100.0, 100.0), par("b", 0.0, -100.0, 100.0)], &obs, &opts, &quiet).unwrap();
    assert_relative_eq!(r2.covariance.matrix[0][0], stt / det * r2.chi2 / 4.0, max_relative = 1e-5);
}

#[test]
fn rosenbrock_residuals_reach_the_minimum() {
    // r = (10 (y - x²), 1 - x): the minimum is (1, 1) with χ² = 0
    let model = ParallelFn(|p: &[f64]| Ok(vec![10.0 * (p[1] - p[0] * p[0]), 1.0 - p[0]]));
    let obs = vec![Observation { name: "r1".into(), value: 0.0, sigma: 1.0 }, Observation { name: "r2".into(), value: 0.0, sigma: 1.0 }];
    let opts = FitOptions { max_iterations: 200, ftol: 1e-14, chi2_tol: 0.0, xtol: 1e-12, rel_step: 1e-7, ..FitOptions::default() };
    let r = fit(&model, &[par("x", -1.2, -5.0, 5.0), par("y", 1.0, -5.0, 5.0)], &obs, &opts, &quiet).unwrap();
    assert!((r.x[0] - 1.0).abs() < 1e-4 && (r.x[1] - 1.0).abs() < 1e-4, "{:?} after {} iterations ({:?})", r.x, r.iterations, r.stop);
}

#[test]
fn bounds_are_respected_and_reported() {
    // the unconstrained optimum a = 3 lies above the bound 2: the fit stops on the bound
    let model = ParallelFn(|p: &[f64]| Ok(vec![p[0], p[0] + p[1], p[1]]));
    let obs: Vec<Observation> = [3.0, 4.0, 1.0].iter().enumerate().map(|(i, v)| Observation { name: format!("y{i}"), value: *v, sigma: 1.0 }).collect();
    let seen = std::sync::Mutex::new(Vec::new());
    let record = |it: &ringlab_doe::calibrate::lm::Iteration| seen.lock().unwrap().push(it.x.clone());
    let r = fit(&model, &[par("a", 0.5, 0.0, 2.0), par("b", 0.5, 0.0, 10.0)], &obs, &FitOptions::default(), &record).unwrap();
    assert!(seen.lock().unwrap().iter().all(|x| (0.0..=2.0).contains(&x[0]) && (0.0..=10.0).contains(&x[1])));
    assert_eq!(r.x[0], 2.0);
    assert!(r.at_bound[0] && !r.at_bound[1]);
    assert!(r.covariance.matrix[0][0].is_nan() && r.covariance.matrix[1][1].is_finite());
    // with a fixed at 2: b minimises (2 + b - 4)² + (b - 1)², b = 1.5
    assert!((r.x[1] - 1.5).abs() < 1e-4, "{:?}", r.x);
}

/// A running-in-like cheap model: torque per step rises with an efficiency `e` and falls
/// with friction `mu` times a load that grows over the steps; coolant rises with both.
fn toy(p: &[f64]) -> Vec<f64> {
    let (e, mu) = (p[0], p[1]);
    let mut out = Vec::new();
    for k in 0..4 {
        let load = 1.0 + k as f64;
        out.push(40.0 * e * load / (1.0 + 0.1 * load) - 30.0 * mu * (1.0 + 0.3 * (k as f64)).sqrt());
        out.push(60.0 + 8.0 * e * load.sqrt() + 40.0 * mu * load);
    }
    out
}

#[test]
fn known_coefficients_are_recovered_within_two_standard_errors() {
    let truth = [0.9, 0.1];
    let sigma: Vec<f64> = (0..8).map(|i| if i % 2 == 0 { 0.3 } else { 0.2 }).collect();
    let model = ParallelFn(|p: &[f64]| Ok(toy(p)));
    let params = [par("e", 0.7, 0.3, 1.2), par("mu", 0.05, 0.0, 0.5)];
    let (mut inside, mut total, mut z2) = (0, 0, 0.0);
    for seed in 1..=20u64 {
        let mut rng = SplitMix64::new(seed);
        let obs: Vec<Observation> = toy(&truth).iter().zip(&sigma).enumerate().map(|(i, (y, s))| Observation { name: format!("y{i}"), value: y + s * rng.normal(), sigma: *s }).collect();
        let r = fit(&model, &params, &obs, &FitOptions { sigma_scale: SigmaScale::Absolute, rel_step: 1e-6, ..FitOptions::default() }, &quiet).unwrap();
        let se = r.covariance.standard_errors();
        for k in 0..2 {
            let z = (r.x[k] - truth[k]) / se[k];
            z2 += z * z;
            total += 1;
            if z.abs() <= 2.0 {
                inside += 1;
            }
        }
    }
    // 95 % expected; 80 % fails when the standard errors are too small by a factor ~1.6
    assert!(inside as f64 >= 0.8 * total as f64, "{inside} of {total} within 2 SE");
    // mean z² is 1 for correct standard errors (its sd over 40 draws is 0.22)
    let m = z2 / total as f64;
    assert!(m > 0.45 && m < 1.7, "mean z² = {m}");
}

#[test]
fn a_badly_identifiable_pair_is_strongly_correlated() {
    // only the product a·b moves the outputs much: a and b trade off
    let model = ParallelFn(|p: &[f64]| Ok((1..=5).map(|t| p[0] * p[1] * t as f64 + 0.01 * p[0] * (t * t) as f64).collect()));
    let obs: Vec<Observation> = (1..=5).map(|t| Observation { name: format!("t{t}"), value: 2.0 * t as f64 + 0.02 * (t * t) as f64 + 0.01 * (-1f64).powi(t), sigma: 0.05 }).collect();
    let r = fit(&model, &[par("a", 1.5, 0.1, 10.0), par("b", 1.5, 0.1, 10.0)], &obs, &FitOptions::default(), &quiet).unwrap();
    let rho = r.covariance.correlation()[0][1];
    assert!(rho.abs() > 0.95, "correlation {rho}");
}

#[test]
fn the_fit_is_the_same_whatever_the_thread_count() {
    let model = ParallelFn(|p: &[f64]| Ok(toy(p)));
    let obs: Vec<Observation> = toy(&[0.85, 0.12]).iter().enumerate().map(|(i, y)| Observation { name: format!("y{i}"), value: y + 0.1 * ((i as f64) * 1.7).sin(), sigma: 0.2 }).collect();
    let params = [par("e", 0.7, 0.3, 1.2), par("mu", 0.05, 0.0, 0.5)];
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| fit(&model, &params, &obs, &FitOptions::default(), &quiet).unwrap())
    };
    let (a, b) = (run(1), run(3));
    assert_eq!(a.x, b.x);
    assert_eq!(a.covariance, b.covariance);
}
