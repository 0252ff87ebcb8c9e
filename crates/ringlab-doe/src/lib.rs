//! Designs of experiments, response-surface fitting, desirability optimisation, and
//! parallel, resumable studies (docs/model/doe.md; thesis 5.3.5 and 6.3.4).
//!
//! The pieces are usable on their own ([`design`], [`fit`], [`desirability`],
//! [`optimize`]); [`study`] runs a design through any simulation that implements
//! [`StudyRunner`] and keeps each finished run in a [`study::RunStore`]; [`summary`] holds
//! the typed results of fits and optima; [`uncertain`] samples input distributions by Latin
//! hypercube and gives per-output percentiles. The crate does no I/O: the `ringlab doe` commands
//! in `ringlab-cli` read the study files and write the study folders.

pub mod anova_groups;
pub mod calibrate;
pub mod data;
pub mod design;
pub mod desirability;
mod error;
pub mod fit;
pub mod model;
pub mod nelder_mead;
pub mod optimize;
pub mod rng;
pub mod stationary;
pub mod study;
pub mod summary;
pub mod uncertain;

pub use error::{BoxError, DoeError, RunnerError};

use std::path::PathBuf;

/// The base input of a study file: a named preset or a configuration file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum BaseInput {
    Preset(String),
    File(PathBuf),
}

impl std::fmt::Display for BaseInput {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            BaseInput::Preset(p) => write!(f, "preset `{p}`"),
            BaseInput::File(p) => write!(f, "file `{}`", p.display()),
        }
    }
}

/// What `doe run` needs from the simulator. Implemented by the integrator over the studies
/// of `ringlab-core`; the tests here implement it with analytic functions. Every method
/// reports failure as a [`RunnerError`], which keeps the simulator's own error as its cause.
pub trait StudyRunner: Sync {
    /// Names of the studies that can be run ("cycle", "run", "conform", "rotation", "chamfer", ...).
    fn studies(&self) -> Vec<String>;
    /// Resolve the study file's base input (a preset name or a config file path) to a TOML value.
    fn base_config(&self, base: &BaseInput) -> Result<toml::Value, RunnerError>;
    /// Check a configuration (after factors are set) without running it; the error names the problem.
    fn validate(&self, study: &str, config: &toml::Value) -> Result<(), RunnerError>;
    /// Dotted output key paths this study produces for this configuration
    /// (e.g. "variants.coated.torque_mean_Nm", "peak_pressure_bar").
    fn response_keys(&self, study: &str, config: &toml::Value) -> Result<Vec<String>, RunnerError>;
    /// Run one configuration; returns the study's summary JSON.
    fn run(&self, study: &str, config: &toml::Value) -> Result<serde_json::Value, RunnerError>;
}

/// Numbers in captions and text: six significant digits, scientific notation outside
/// 1e-4 … 1e6.
pub fn fmt6(v: f64) -> String {
    if !v.is_finite() || v == 0.0 {
        return ringlab_common::output::fmt_num(v);
    }
    let a = v.abs();
    if !(1e-4..1e6).contains(&a) {
        format!("{v:.5e}")
    } else {
        format!("{}", ringlab_common::units::round_sig(v, 6))
    }
}
