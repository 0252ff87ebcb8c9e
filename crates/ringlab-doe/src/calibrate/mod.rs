//! Calibration: fitting configuration coefficients to measurements by weighted least squares
//! (docs/calibrate.md). Model-free: the model is anything behind [`Model`] (a vector of
//! parameters in, a vector of outputs out); no files are read or written here, the caller
//! gives a [`EvalStore`] when evaluations are to be kept.
//!
//! - [`lm`]: Levenberg–Marquardt with bounds by projection;
//! - [`fd`]: the finite-difference Jacobian, its points evaluated as one batch;
//! - [`covariance`]: parameter covariance, correlation and linearised prediction bands;
//! - [`model`]: the model trait, a parallel adapter and the evaluation cache.

pub mod covariance;
pub mod fd;
pub mod lm;
pub mod model;

pub use covariance::{propagate, Covariance, SigmaScale};
pub use lm::{fit, FitOptions, FitResult, Observation, Parameter, Stop};
pub use model::{point_key, Cached, EvalStore, MemoryStore, Model, ParallelFn};

/// Why a calibration could not be done.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CalibrateError {
    #[error("parameter `{name}`: {reason}")]
    Parameter { name: String, reason: String },
    #[error("observation `{name}`: {reason}")]
    Observation { name: String, reason: String },
    #[error("{observations} observations cannot determine {parameters} parameters: give at least as many observations as parameters")]
    TooFewObservations { observations: usize, parameters: usize },
    #[error("the model returned {got} outputs, {expected} expected")]
    OutputCount { got: usize, expected: usize },
    /// The model failed at a point (its message, the point).
    #[error("the model failed at {point}: {message}")]
    Model { point: String, message: String },
}
