//! Parameters: the engine description and operating point read from TOML — plain data with
//! its own validation, and nothing else (models take them, studies assemble models).
//!
//! Every quantity is SI inside ([`Qty`](ringlab_common::Qty) converts `"95 mm"` once, when
//! read). Unknown keys are errors. Sections added by later models carry `#[serde(default)]`
//! so older input files keep loading. [`Config::validate`] checks ranges and physics that
//! cannot hold, naming the field path, the value with its unit and the allowed range.

pub mod check;
mod builds;
mod engine;
mod engine_friction;
mod intake;
mod liner;
mod materials;
mod models;
mod oil;
mod profile;
mod rings;
mod rotation;
mod runin;
mod surface;
mod thermal;
mod wear;

pub use builds::Build;
pub use check::{interp_table, Checker, ConfigError, Validate};
pub use engine::*;
pub use engine_friction::EngineFrictionParams;
pub use intake::IntakeParams;
pub use liner::*;
pub use materials::*;
pub use models::*;
pub use oil::{OilSpec, OilSupply};
pub use profile::FaceProfileSpec;
pub use rings::*;
pub use rotation::RotationSettings;
pub use runin::RunInParams;
pub use surface::Surface;
pub use thermal::ThermalParams;
pub use wear::WearParams;

use serde::{Deserialize, Serialize};

/// A complete ringlab input.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Config {
    /// Free text naming the engine and where the data come from.
    #[serde(default)]
    pub description: String,
    pub engine: Engine,
    pub operating: Operating,
    pub charge: Charge,
    /// Carburettor and charge heating (the manifold pressure and trapped temperature).
    #[serde(default)]
    pub intake: IntakeParams,
    #[serde(default)]
    pub combustion: Combustion,
    pub rings: Rings,
    pub liner: Liner,
    pub piston: Piston,
    pub oil: OilSpec,
    /// Additions to and overrides of the built-in material library (ringlab-materials);
    /// rings, liner and piston refer to materials by name.
    #[serde(default, deserialize_with = "materials::deserialize_overrides", skip_serializing_if = "std::collections::BTreeMap::is_empty")]
    pub materials: std::collections::BTreeMap<String, Material>,
    #[serde(default)]
    pub numerics: Numerics,
    /// Ring–liner lubrication model settings.
    #[serde(default)]
    pub film: FilmParams,
    /// Ring-pack gas-flow settings.
    #[serde(default)]
    pub gasflow: GasFlowParams,
    /// Lumped thermal model (coolant, liner, groove and ring temperatures).
    #[serde(default)]
    pub thermal: ThermalParams,
    /// Wear law and roughness change.
    #[serde(default)]
    pub wear: WearParams,
    /// Friction of the rest of the engine (Chen–Flynn).
    #[serde(default)]
    pub engine_friction: EngineFrictionParams,
    /// Ring rotation coefficients.
    #[serde(default)]
    pub rotation: RotationSettings,
    /// Running-in time integration.
    #[serde(default)]
    pub runin: RunInParams,
    /// Named engine builds: the configured engine with some rings redefined, chosen by the
    /// running-in variants (`[builds.NAME]`).
    #[serde(default, skip_serializing_if = "std::collections::BTreeMap::is_empty")]
    pub builds: std::collections::BTreeMap<String, Build>,
}

impl Config {
    /// Parse TOML text. `origin` names the file (or preset) in error messages.
    pub fn from_toml_str(text: &str, origin: &str) -> Result<Config, ConfigError> {
        let cfg: Config = toml::from_str(text).map_err(|e| ConfigError::from_toml(e, text, origin))?;
        cfg.validate()?;
        Ok(cfg)
    }

    /// Read and parse a TOML file.
    pub fn from_file(path: &std::path::Path) -> Result<Config, ConfigError> {
        let text = ringlab_common::input::read_text(path).map_err(|e| ConfigError::from_input(path, e))?;
        Self::from_toml_str(&text, &path.display().to_string())
    }

    /// The configuration as TOML (quantities in display units), with every material it uses
    /// written out, so that the text stands on its own.
    pub fn to_toml_string(&self) -> Result<String, ConfigError> {
        toml::to_string(&self.with_resolved_materials()?).map_err(|e| ConfigError::Serialize(e.to_string()))
    }

    /// The hardness of a material, which the wear model needs; `path` names the field that
    /// referred to the material.
    pub fn hardness(&self, path: &str, name: &str) -> Result<f64, ConfigError> {
        let m = self.material(path, name)?;
        m.hardness.map(|q| q.si).ok_or_else(|| ConfigError::Invalid {
            path: format!("materials.{name}.hardness"),
            value: "missing".into(),
            requirement: format!("the wear model needs the hardness of `{name}` ({path} names it)"),
        })
    }

    /// Check every range and the physics that cannot hold. Returns the first problem.
    pub fn validate(&self) -> Result<(), ConfigError> {
        let mut c = Checker::default();
        self.engine.validate_into(&mut c);
        self.operating.validate_into(&mut c);
        self.charge.validate_into(&mut c);
        self.intake.validate_into(&mut c);
        self.combustion.validate_into(&mut c);
        self.rings.check(&mut c, self.engine.bore.si, self.film.nodes);
        self.liner.validate_into(&mut c);
        self.piston.check(&mut c, self.rings.len());
        self.oil.validate_into(&mut c);
        self.numerics.validate_into(&mut c);
        self.film.validate_into(&mut c);
        self.gasflow.validate_into(&mut c);
        self.runin.validate_into(&mut c);
        self.check_materials(&mut c);
        self.rotation.validate_into(&mut c);
        self.wear.validate_into(&mut c);
        self.engine_friction.validate_into(&mut c);
        self.thermal.validate_into(&mut c);
        c.finish()?;
        // references between sections
        self.check_material_references()?;
        self.check_builds()
    }
}
