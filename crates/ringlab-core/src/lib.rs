//! ringlab-core: parameters and presets, the engine models (kinematics, cylinder gas, wear,
//! engine friction), the assembly of the model crates' inputs from a configuration, the
//! coupled ring-pack cycle, and the studies run on it (docs/architecture.md).
//!
//! Models do no I/O; studies return values; the CLI writes them.

pub mod conformability;
pub mod coupled;
pub mod cylinder;
pub mod engine;
pub mod engine_cycle;
pub mod engine_output;
pub mod error;
pub mod face_layer;
pub mod gaspack;
pub mod intake;
pub mod open_conform;
pub mod params;
pub mod presets;
pub mod ringpack;
pub mod rotation;
pub mod schedule;
pub mod study;
pub mod thermal;
pub mod wear;

pub use error::StudyError;
/// Slider-crank kinematics (its own crate, so the model crates can use it too).
pub use ringlab_kinematics as kinematics;
pub use params::{Config, ConfigError};
