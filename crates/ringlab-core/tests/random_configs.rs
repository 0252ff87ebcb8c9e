//! Property test: no study panics on a configuration drawn at random around the preset
//! (docs/reliability.md, "Fuzzing"). Every number of the resolved preset (plain numbers and
//! the numbers of quantities such as `"95 mm"`) is scaled, with probability 0.08, by a
//! log-uniform factor in [0.75, 1.33]; a draw the configuration checks refuse is an answer
//! too. Each accepted draw runs the coupled cycle at a coarse crank step; it must end in a
//! result whose headline numbers are finite, or in an error — never in a panic.
//! Deterministic: fixed seeds.

use std::panic::{catch_unwind, AssertUnwindSafe};

use ringlab_core::study::cycle::{CycleOptions, CycleStudy};
use ringlab_core::study::Study;
use ringlab_core::{presets, Config};

struct Rng(u64);

impl Rng {
    fn unit(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Scale a number found at the start of a quantity string (`"95 mm"` → `"104.2 mm"`).
fn scale_text(s: &str, f: f64) -> Option<String> {
    let end = s.find(|c: char| !(c.is_ascii_digit() || matches!(c, '.' | 'e' | 'E' | '-' | '+'))).unwrap_or(s.len());
    let v: f64 = s[..end].parse().ok()?;
    Some(format!("{}{}", v * f, &s[end..]))
}

fn perturb(v: &mut toml::Value, rng: &mut Rng, path: &str) {
    let factor = |rng: &mut Rng| (rng.unit() < 0.08).then(|| (0.75f64.ln() + rng.unit() * (1.33f64 / 0.75).ln()).exp());
    match v {
        toml::Value::Float(x) => {
            if let Some(f) = factor(rng) {
                *x *= f;
            }
        }
        toml::Value::Integer(i) => {
            // counts (grid nodes, cycles, orders) stay integers
            if let Some(f) = factor(rng) {
                *i = ((*i as f64) * f).round().max(1.0) as i64;
            }
        }
        toml::Value::String(s) => {
            if let Some(f) = factor(rng) {
                if let Some(t) = scale_text(s, f) {
                    *s = t;
                }
            }
        }
        toml::Value::Array(a) => {
            for (i, x) in a.iter_mut().enumerate() {
                perturb(x, rng, &format!("{path}[{i}]"));
            }
        }
        toml::Value::Table(t) => {
            for (k, x) in t.iter_mut() {
                // the crank step is set below: the property is about the engine, not the grid
                if k == "resolution_deg" {
                    continue;
                }
                perturb(x, rng, &format!("{path}.{k}"));
            }
        }
        _ => {}
    }
}

const DRAWS: u64 = 24;

#[test]
fn no_random_configuration_makes_the_cycle_panic() {
    let base: toml::Value = toml::from_str(&presets::load("ktm520").unwrap().to_toml_string().unwrap()).unwrap();
    let (mut accepted, mut refused, mut failed) = (0, 0, 0);
    let mut panics = Vec::new();
    for seed in 1..=DRAWS {
        let mut rng = Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1);
        let mut v = base.clone();
        perturb(&mut v, &mut rng, "");
        let text = toml::to_string(&v).unwrap();
        let mut cfg = match Config::from_toml_str(&text, &format!("draw {seed}")) {
            Ok(c) => c,
            Err(e) => {
                eprintln!("draw {seed} refused: {e}");
                refused += 1;
                continue;
            }
        };
        cfg.numerics.resolution_deg = 2.0;
        if cfg.validate().is_err() {
            refused += 1;
            continue;
        }
        accepted += 1;
        let study = CycleStudy;
        let opts = CycleOptions::default();
        match catch_unwind(AssertUnwindSafe(|| study.run(&cfg, &opts).map(|o| study.summary(&cfg, &opts, &o)))) {
            Ok(Ok(s)) => {
                for (name, x) in [("imep", s.engine.imep_bar), ("ring friction", s.ring_friction_power_w), ("blow-by", s.blowby_g_per_cycle)] {
                    assert!(x.is_finite(), "draw {seed}: {name} = {x}");
                }
            }
            Ok(Err(e)) => {
                eprintln!("draw {seed} answered with an error: {e}");
                failed += 1;
            }
            Err(_) => panics.push(seed),
        }
    }
    eprintln!("{accepted} draws accepted ({failed} answered with an error), {refused} refused by the checks");
    assert!(panics.is_empty(), "draws {panics:?} panicked");
    // the draw must reach the solvers, or the property says nothing
    assert!(accepted >= DRAWS as usize / 3, "only {accepted} of {DRAWS} draws passed the configuration checks");
}
