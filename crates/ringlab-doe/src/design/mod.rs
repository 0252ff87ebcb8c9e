//! Experimental designs in coded units (−1 … +1 for the factorial range), in standard order.
//!
//! Full factorials 2ᵏ and 3ᵏ, fractional factorials 2ᵏ⁻ᵖ from generators, central composite
//! designs (circumscribed with rotatable / orthogonal / given α, face-centred, inscribed),
//! Box–Behnken designs and seeded Latin hypercubes. Factor letters follow Montgomery
//! (A, B, …, H, J, …: `I` is the identity of the defining relation).

mod bbd;
mod composite;
mod factorial;
pub(crate) mod lhs;

pub use bbd::box_behnken;
pub use composite::{central_composite, orthogonal_alpha, rotatable_alpha, CompositeKind};
pub use factorial::{fractional_factorial, full_factorial_2, full_factorial_3, Generators};
pub use lhs::latin_hypercube;

use crate::rng::SplitMix64;
use std::fmt;

/// The design types of `doe design --type`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum DesignType {
    Ff2,
    Ff3,
    Frac,
    Ccc,
    Ccf,
    Cci,
    Bbd,
    Lhs,
}

impl DesignType {
    pub const ALL: [&'static str; 8] = ["ff2", "ff3", "frac", "ccc", "ccf", "cci", "bbd", "lhs"];

    pub fn parse(s: &str) -> Result<Self, DesignError> {
        Ok(match s.trim().to_ascii_lowercase().as_str() {
            "ff2" => DesignType::Ff2,
            "ff3" => DesignType::Ff3,
            "frac" => DesignType::Frac,
            "ccc" => DesignType::Ccc,
            "ccf" => DesignType::Ccf,
            "cci" => DesignType::Cci,
            "bbd" => DesignType::Bbd,
            "lhs" => DesignType::Lhs,
            _ => return Err(DesignError::UnknownType(s.to_string())),
        })
    }

    pub fn name(self) -> &'static str {
        DesignType::ALL[self as usize]
    }

    /// Centre points added when the user does not say: none for screening designs; for
    /// composite designs the uniform-precision centre-point counts that Minitab uses.
    pub fn default_center(self, k: usize, fractional_core: bool) -> usize {
        match self {
            DesignType::Ccc | DesignType::Ccf | DesignType::Cci => match (k, fractional_core) {
                (2, _) => 5,
                (3, _) => 6,
                (4, _) => 7,
                (5, true) => 6,
                (5, false) => 10,
                (6, true) => 9,
                (6, false) => 15,
                _ => k + 3,
            },
            DesignType::Bbd => 3,
            _ => 0,
        }
    }
}

impl fmt::Display for DesignType {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Axial distance of a circumscribed composite design.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Alpha {
    /// α = n_F^{1/4}: prediction variance depends only on the distance from the centre.
    Rotatable,
    /// α that makes the quadratic terms orthogonal to each other (NIST/SEMATECH 5.3.3.6.1).
    Orthogonal,
    Value(f64),
}

impl Alpha {
    pub fn parse(s: &str) -> Result<Self, DesignError> {
        match s.trim().to_ascii_lowercase().as_str() {
            "rotatable" => Ok(Alpha::Rotatable),
            "orthogonal" => Ok(Alpha::Orthogonal),
            t => match t.parse::<f64>() {
                Ok(a) if a.is_finite() && a > 0.0 => Ok(Alpha::Value(a)),
                _ => Err(DesignError::BadAlpha(s.to_string())),
            },
        }
    }
}

/// Everything that defines a design.
#[derive(Debug, Clone, PartialEq)]
pub struct DesignSpec {
    pub kind: DesignType,
    pub factors: usize,
    /// Centre points; `None` = the type's default.
    pub center: Option<usize>,
    pub alpha: Alpha,
    /// Generators such as `"D=ABC E=-ABD"` (frac; optional factorial core of ccc/ccf/cci).
    pub generators: Option<String>,
    /// Number of runs (lhs).
    pub runs: Option<usize>,
    pub seed: u64,
}

impl DesignSpec {
    pub fn new(kind: DesignType, factors: usize) -> Self {
        DesignSpec { kind, factors, center: None, alpha: Alpha::Rotatable, generators: None, runs: None, seed: 1 }
    }
}

/// A design: coded points in standard order.
#[derive(Debug, Clone, PartialEq)]
pub struct Design {
    pub kind: DesignType,
    pub k: usize,
    /// One row per run, `k` coded values each.
    pub points: Vec<Vec<f64>>,
    /// Axial distance (composite designs), for the record.
    pub alpha: Option<f64>,
}

impl Design {
    pub fn runs(&self) -> usize {
        self.points.len()
    }
}

/// What can be wrong with a design request.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DesignError {
    #[error("--type = `{0}`: unknown design type; allowed: ff2, ff3, frac, ccc, ccf, cci, bbd, lhs")]
    UnknownType(String),
    #[error("--alpha = `{0}`: must be `rotatable`, `orthogonal` or a positive number")]
    BadAlpha(String),
    #[error("--factors = {got}: a {kind} design needs {allowed}")]
    Factors { kind: DesignType, got: usize, allowed: String },
    #[error("--generators = `{text}`: {reason}")]
    Generators { text: String, reason: String },
    #[error("--runs (design.runs in a study file) = {0}: a Latin hypercube needs the number of runs, 2 to 1048576")]
    Runs(String),
    #[error("--center (design.center in a study file) = {0}: at most {MAX_CENTER} centre points")]
    Center(usize),
    #[error("a {kind} design has {runs} runs; the limit is {limit} (use a fractional design)")]
    TooLarge { kind: DesignType, runs: usize, limit: usize },
}

/// Largest design generated (a 2^20 full factorial is a million runs: nobody means that).
pub const MAX_RUNS: usize = 1 << 20;

/// Most centre points (replicates of one point: beyond a few dozen they add nothing but runs).
pub const MAX_CENTER: usize = 1000;

/// Build the design in standard order.
pub fn build(spec: &DesignSpec) -> Result<Design, DesignError> {
    let k = spec.factors;
    let kind = spec.kind;
    let need = |allowed: &str| DesignError::Factors { kind, got: k, allowed: allowed.to_string() };
    let gens = match spec.generators.as_deref().map(str::trim) {
        Some(g) if !g.is_empty() => Some(Generators::parse(g, k)?),
        _ => None,
    };
    let center = spec.center.unwrap_or_else(|| kind.default_center(k, gens.is_some()));
    if center > MAX_CENTER {
        return Err(DesignError::Center(center));
    }
    let mut alpha = None;
    let mut points = match kind {
        DesignType::Ff2 => {
            if !(1..=20).contains(&k) {
                return Err(need("1 to 20 factors"));
            }
            full_factorial_2(k)
        }
        DesignType::Ff3 => {
            if !(1..=12).contains(&k) {
                return Err(need("1 to 12 factors"));
            }
            full_factorial_3(k)
        }
        DesignType::Frac => {
            let g = gens.as_ref().ok_or_else(|| DesignError::Generators {
                text: String::new(),
                reason: "a fractional factorial needs generators, e.g. --generators \"D=ABC\"".into(),
            })?;
            fractional_factorial(g)
        }
        DesignType::Ccc | DesignType::Ccf | DesignType::Cci => {
            if !(2..=12).contains(&k) {
                return Err(need("2 to 12 factors"));
            }
            let ck = match kind {
                DesignType::Ccc => CompositeKind::Circumscribed(spec.alpha),
                DesignType::Ccf => CompositeKind::FaceCentred,
                _ => CompositeKind::Inscribed(spec.alpha),
            };
            let (pts, a) = central_composite(k, ck, gens.as_ref(), center);
            alpha = Some(a);
            pts
        }
        DesignType::Bbd => box_behnken(k).ok_or_else(|| need("3 to 7 factors (the published Box–Behnken tables)"))?,
        DesignType::Lhs => {
            if !(1..=100).contains(&k) {
                return Err(need("1 to 100 factors"));
            }
            match spec.runs {
                Some(n) if (2..=MAX_RUNS).contains(&n) => latin_hypercube(n, k, spec.seed),
                Some(n) => return Err(DesignError::Runs(n.to_string())),
                None => return Err(DesignError::Runs("missing".into())),
            }
        }
    };
    // Centre points of non-composite designs (composites add their own above).
    if !matches!(kind, DesignType::Ccc | DesignType::Ccf | DesignType::Cci) {
        points.extend((0..center).map(|_| vec![0.0; k]));
    }
    if points.len() > MAX_RUNS {
        return Err(DesignError::TooLarge { kind, runs: points.len(), limit: MAX_RUNS });
    }
    Ok(Design { kind, k, points, alpha })
}

/// A seeded random run order: `order[r]` is the standard-order index of run `r`.
pub fn run_order(n: usize, seed: u64) -> Vec<usize> {
    let mut order: Vec<usize> = (0..n).collect();
    SplitMix64::new(seed).shuffle(&mut order);
    order
}

/// Montgomery's factor letters: A…H, J…Z (no I), then A1, B1, … beyond 25 factors.
pub fn factor_letter(i: usize) -> String {
    const L: &[u8] = b"ABCDEFGHJKLMNOPQRSTUVWXYZ";
    if i < L.len() {
        (L[i] as char).to_string()
    } else {
        format!("{}{}", L[i % L.len()] as char, i / L.len())
    }
}

/// Index of a factor letter (inverse of [`factor_letter`] for single letters).
pub fn letter_index(c: char) -> Option<usize> {
    const L: &str = "ABCDEFGHJKLMNOPQRSTUVWXYZ";
    L.find(c.to_ascii_uppercase())
}
