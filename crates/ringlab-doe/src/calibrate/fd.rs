//! The finite-difference Jacobian (docs/calibrate.md, "Jacobian"): one forward step per
//! parameter, backward where the forward step would leave the bounds, all the points handed
//! to the model as one batch so that they run in parallel.

use nalgebra::DMatrix;

/// The step of parameter `j`: `rel_step` times its size, or times the width of its range
/// when the value is near zero, so that a parameter starting at 0 still moves.
pub fn step(x: f64, lo: f64, hi: f64, rel_step: f64) -> f64 {
    let width = if (hi - lo).is_finite() { hi - lo } else { 1.0 };
    rel_step * x.abs().max(1e-3 * width).max(f64::MIN_POSITIVE)
}

/// The points of the finite-difference Jacobian at `x`: one per parameter, the value moved
/// by its step (backward at the upper bound).
pub fn points(x: &[f64], lo: &[f64], hi: &[f64], rel_step: f64) -> Vec<Vec<f64>> {
    (0..x.len())
        .map(|j| {
            let h = step(x[j], lo[j], hi[j], rel_step);
            let mut p = x.to_vec();
            p[j] = if x[j] + h <= hi[j] { x[j] + h } else { x[j] - h };
            p
        })
        .collect()
}

/// The Jacobian (outputs × parameters) from the outputs at `x` and at the `points`.
pub fn assemble(x: &[f64], f0: &[f64], points: &[Vec<f64>], f: &[Vec<f64>]) -> DMatrix<f64> {
    let mut j = DMatrix::zeros(f0.len(), x.len());
    for (k, (p, fk)) in points.iter().zip(f).enumerate() {
        // the step actually taken, after rounding of x + h
        let dx = p[k] - x[k];
        for i in 0..f0.len() {
            j[(i, k)] = (fk[i] - f0[i]) / dx;
        }
    }
    j
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_stay_inside_the_bounds_and_differentiate() {
        let x = [1.0, 2.0];
        let pts = points(&x, &[0.0, 0.0], &[10.0, 2.0], 1e-6);
        assert!(pts[0][0] > 1.0 && pts[1][1] < 2.0, "{pts:?}");
        let f = |p: &[f64]| vec![p[0] * p[0], 3.0 * p[1]];
        let j = assemble(&x, &f(&x), &pts, &pts.iter().map(|p| f(p)).collect::<Vec<_>>());
        assert!((j[(0, 0)] - 2.0).abs() < 1e-5 && (j[(1, 1)] - 3.0).abs() < 1e-6 && j[(0, 1)] == 0.0, "{j}");
        assert!(step(0.0, 0.0, 1.0, 1e-3) > 0.0);
    }
}
