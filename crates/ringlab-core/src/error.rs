//! Why a study (or the coupled cycle under it) failed, with the cause kept as the error's
//! source: a configuration problem names the field; a solver failure names the solver, and
//! its source names the crank step and the quantity that did not converge; the running-in
//! study adds the schedule step and wear update. Writing files is the caller's business
//! and never appears here.

use crate::cylinder::CylinderError;
use crate::params::ConfigError;
use crate::wear::WearError;

/// Why a study failed.
#[derive(Debug, thiserror::Error)]
pub enum StudyError {
    /// Bad or missing input (field path, value, what is allowed).
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// The cylinder-pressure model.
    #[error(transparent)]
    Cylinder(#[from] CylinderError),
    /// The ring–liner film solver of one ring.
    #[error("{ring} ring film: {source}")]
    Film { ring: String, source: ringlab_film::FilmError },
    /// The ring-pack gas network.
    #[error("ring-pack gas: {source}")]
    Gas { source: ringlab_gas::GasError },
    /// The lumped thermal model.
    #[error("thermal model: {source}")]
    Thermal { source: ringlab_ring::thermal::ThermalError },
    /// The ring rotation model of one ring.
    #[error("{ring} ring rotation: {source}")]
    Rotation { ring: String, source: ringlab_rotation::RotationError },
    /// A model gave a non-finite value.
    #[error("{model} of the {ring} ring gave a non-finite {quantity} at crank step {step}")]
    NonFinite { model: &'static str, ring: String, quantity: &'static str, step: usize },
    /// The conformability solve (ring mechanics and the circumferential contact).
    #[error("conformability of the {ring} ring: {source}")]
    Conform { ring: String, source: ringlab_ring::conform::ConformError },
    /// The finite-element section model.
    #[error("ring section FE model: {source}")]
    Section { source: ringlab_fem::FemError },
    /// The wear law.
    #[error(transparent)]
    Wear(#[from] WearError),
    /// A worn face that is no longer a valid profile.
    #[error("worn face of the {ring} ring: {source}")]
    WornFace { ring: String, source: ringlab_film::FilmError },
    /// A failure inside one wear update of a running-in schedule.
    #[error("step {step} update {update}: {source}")]
    AtUpdate { step: usize, update: usize, source: Box<StudyError> },
    /// A failure in one variant of a running-in study.
    #[error("variant `{variant}`: {source}")]
    InVariant { variant: String, source: Box<StudyError> },
    /// The caller asked the study to stop (e.g. its checkpoint could not be saved).
    #[error("stopped by the caller after step {step} of `{variant}`")]
    Stopped { variant: String, step: usize },
}

impl StudyError {
    /// Wrap with the schedule step and wear update (1-based) it happened in.
    pub fn at_update(self, step: usize, update: usize) -> StudyError {
        StudyError::AtUpdate { step, update, source: Box::new(self) }
    }
}
