//! Engine breathing (docs/model/intake.md): the carburettor's flow area and compressible flow,
//! and the quasi-steady balance of that flow against the engine's demand that sets the
//! manifold pressure. Equations only; `crate::engine` assembles the inputs.

mod carburettor;
mod manifold;

pub use carburettor::{flow_function, orifice_mass_flow, segment_area, Carburettor};
pub use manifold::{manifold_balance, EngineDemand, ManifoldState};
