//! Percentiles of a linear response y = a + b·x over Latin-hypercube samples against the
//! closed form. The tolerance is not statistical: with one sample in each of the N strata
//! of [0, 1], the sorted i-th sample lies in stratum i, [Q(i/N), Q((i + 1)/N)] mapped
//! through the response (mirrored for a decreasing one), so the definition-7 percentile at
//! h = (N − 1) p, (1 − f) y₍ⱼ₎ + f y₍ⱼ₊₁₎ with j = ⌊h⌋, lies in the same weighting of the
//! strata j and j + 1: a window one stratum (1/N in probability) wide.

use ringlab_doe::uncertain::{sample, Band, Distribution};

/// Where the i-th smallest of the N responses can lie: its input lies in one stratum.
fn order_stat_range(d: &Distribution, n: usize, i: usize, a: f64, b: f64) -> (f64, f64) {
    let q = |k: usize| d.quantile((k as f64 / n as f64).clamp(1e-300, 1.0 - 1e-16));
    // a decreasing response reverses the order: the i-th smallest y is the (N − 1 − i)-th x
    let k = if b >= 0.0 { i } else { n - 1 - i };
    let (y0, y1) = (a + b * q(k), a + b * q(k + 1));
    (y0.min(y1), y0.max(y1))
}

fn check(d: Distribution, n: usize, a: f64, b: f64) {
    let xs: Vec<f64> = sample(std::slice::from_ref(&d), n, 42).into_iter().map(|r| r[0]).collect();
    let ys: Vec<f64> = xs.iter().map(|x| a + b * x).collect();
    let band = Band::of(&ys);
    for (p, got) in [(0.05, band.p05), (0.5, band.p50), (0.95, band.p95)] {
        let exact = a + b * d.quantile(if b >= 0.0 { p } else { 1.0 - p });
        // definition 7 weighs the order statistics j and j + 1 by 1 − f and f
        let h = (n - 1) as f64 * p;
        let (j, f) = (h.floor() as usize, h - h.floor());
        let (l0, h0) = order_stat_range(&d, n, j, a, b);
        let (l1, h1) = order_stat_range(&d, n, (j + 1).min(n - 1), a, b);
        let (lo, hi) = ((1.0 - f) * l0 + f * l1, (1.0 - f) * h0 + f * h1);
        assert!(got >= lo - 1e-12 && got <= hi + 1e-12, "{d:?} N {n} p {p}: {got} outside the stratum bound [{lo}, {hi}] (exact {exact})");
        // the exact percentile is within a stratum either side of that window
        let (wl, wh) = (l0.min(lo), h1.max(hi));
        assert!(exact >= wl - (wh - wl) && exact <= wh + (wh - wl), "{d:?} N {n} p {p}: exact {exact} far from [{lo}, {hi}]");
    }
}

#[test]
fn linear_response_of_a_uniform_input() {
    for n in [20, 200, 2000] {
        check(Distribution::Uniform { lo: 0.5, hi: 1.0 }, n, 3.0, -4.0);
    }
    // the closed form directly: 5 % of y = 3 − 4x, x ~ U(0.5, 1), is 3 − 4·0.975 = −0.9;
    // the stratum bound at N = 2000 is 4·0.5·2/2000 = 0.002 wide
    let xs: Vec<f64> = sample(&[Distribution::Uniform { lo: 0.5, hi: 1.0 }], 2000, 1).into_iter().map(|r| r[0]).collect();
    let b = Band::of(&xs.iter().map(|x| 3.0 - 4.0 * x).collect::<Vec<_>>());
    assert!((b.p05 - (-0.9)).abs() < 0.002, "{b:?}");
    assert!((b.p50 - 0.0).abs() < 0.002, "{b:?}");
    assert!((b.p95 - 0.9).abs() < 0.002, "{b:?}");
}

#[test]
fn linear_response_of_a_normal_input() {
    for n in [20, 200, 2000] {
        check(Distribution::Normal { mean: 2.0, sd: 0.5, lo: None, hi: None }, n, 1.0, 10.0);
    }
    // closed form: y = 1 + 10x, x ~ N(2, 0.5): 5 % / 95 % at 21 ∓ 5·1.644854; at N = 2000 the
    // strata near 5 % are 0.001 wide in probability, 5·0.001/φ(1.645) = 0.05 in y each side
    let xs: Vec<f64> = sample(&[Distribution::Normal { mean: 2.0, sd: 0.5, lo: None, hi: None }], 2000, 3).into_iter().map(|r| r[0]).collect();
    let b = Band::of(&xs.iter().map(|x| 1.0 + 10.0 * x).collect::<Vec<_>>());
    let z = 1.644_853_627;
    assert!((b.p05 - (21.0 - 5.0 * z)).abs() < 0.1, "{b:?}");
    assert!((b.p50 - 21.0).abs() < 0.02, "{b:?}");
    assert!((b.p95 - (21.0 + 5.0 * z)).abs() < 0.1, "{b:?}");
}

#[test]
fn triangular_samples_stay_in_range_and_centre_on_the_mode() {
    let d = Distribution::Triangular { lo: 1.0, mode: 2.0, hi: 3.0 };
    let xs: Vec<f64> = sample(&[d], 500, 9).into_iter().map(|r| r[0]).collect();
    assert!(xs.iter().all(|x| (1.0..=3.0).contains(x)));
    assert!((Band::of(&xs).p50 - 2.0).abs() < 0.01);
}
