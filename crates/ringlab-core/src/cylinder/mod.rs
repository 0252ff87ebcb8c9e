//! In-cylinder gas (docs/model/cylinder.md): volume, trapped charge, and the pressure models
//! chosen by `combustion.pressure_model` — the air-standard Otto cycle, a single-zone Wiebe
//! heat-release model with Woschni wall heat transfer, a measured trace — one file each
//! behind [`PressureModel`], found through [`registry`].

mod burn;
mod charge;
mod geometry;
mod measured;
mod model;
mod otto;
pub mod registry;
mod result;
pub mod thermo;
mod trace;
mod wiebe;

pub use charge::{trapped_charge, ChargeInputs, TrappedCharge};
pub use geometry::{wrap, CylinderGeometry, CYCLE_RAD};
pub use measured::measured;
pub use model::{PressureInputs, PressureModel};
pub use otto::otto;
pub use registry::{pressure_model, pressure_model_names, register};
pub use result::{CylinderCycle, CylinderError};
pub use trace::{parse_trace, PressureTrace};
pub use burn::WiebeParams;
pub use wiebe::wiebe;
