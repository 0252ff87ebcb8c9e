//! Everything that carries from one schedule step to the next: a serde value saved after
//! each step, so an interrupted run resumes with identical results.

use super::rows::{HistoryRow, StepRow};
use crate::error::StudyError;
use crate::params::Config;
use crate::ringpack;
use crate::wear::FaceWear;
use ringlab_film::cycle::FilmState;
use ringlab_gas::GasState;
use ringlab_ring::thermal::ThermalModel;
use ringlab_rotation::RotationState;
use serde::{Deserialize, Serialize};

/// The state of one variant over a schedule.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunInState {
    /// Index of the next step to run.
    pub next_step: usize,
    pub time_s: f64,
    pub cycles: f64,
    pub thermal: ThermalModel,
    /// One worn face per ring, in pack order.
    pub faces: Vec<FaceWear>,
    /// Liner wear depth per bin along the stroke (m).
    pub liner_wear: Vec<f64>,
    /// Angle and speed of each compression ring, in pack order.
    pub rotation: Vec<RotationState>,
    pub gas_state: Option<GasState>,
    pub film_states: Option<Vec<FilmState>>,
    /// Warm start of the oil transport through the pack (`oil.supply = "transport"`).
    #[serde(default)]
    pub oil_state: Option<crate::coupled::OilTransportState>,
    /// Friction force (N, per crank step) on the top and second ring in the last cycle: the
    /// next cycle's first gas pass starts from it (docs/model/coupled-cycle.md, "Passes").
    #[serde(default)]
    pub friction_warm: Option<[Vec<f64>; 2]>,
    pub steps: Vec<StepRow>,
    pub history: Vec<HistoryRow>,
    /// Rotation trace of the first update of the first step (top ring).
    pub rotation_trace: Vec<ringlab_rotation::RotationSample>,
    pub rotation_trace_step_rad: f64,
    /// Crank angle from the start of the schedule at which the top ring first came to rest
    /// (rad); `None` while it has not.
    #[serde(default)]
    pub top_first_rest_crank_rad: Option<f64>,
    pub warnings: Vec<String>,
}

/// Progress of one variant, for progress bars.
#[derive(Debug, Clone, Copy)]
pub struct Progress {
    pub step: usize,
    pub steps: usize,
    pub simulated_min: f64,
}

/// The state at the start of a schedule.
pub fn initial_state(cfg: &Config) -> Result<RunInState, StudyError> {
    let nodes = cfg.film.nodes;
    let faces = cfg.rings.iter().map(|r| FaceWear::new(nodes, r.coating.as_ref().map(|c| c.thickness.si).unwrap_or(0.0), r.roughness.si)).collect();
    let offsets = ringpack::ring_offsets(cfg);
    let (first, last) = (offsets.first().copied().unwrap_or(0.0), offsets.last().copied().unwrap_or(0.0));
    let last_height = cfg.rings.iter().last().map(|r| r.axial_height.si).unwrap_or(0.0);
    let travel = cfg.engine.stroke_m() + last - first + last_height;
    let bins = (travel / cfg.runin.liner_bin.si).ceil() as usize + 1;
    Ok(RunInState {
        next_step: 0,
        time_s: 0.0,
        cycles: 0.0,
        thermal: crate::thermal::new_model(cfg)?,
        faces,
        liner_wear: vec![0.0; bins],
        rotation: vec![RotationState::at_rest(0.0); cfg.rings.compression().len()],
        gas_state: None,
        film_states: None,
        friction_warm: None,
        oil_state: None,
        steps: Vec::new(),
        history: Vec::new(),
        rotation_trace: Vec::new(),
        rotation_trace_step_rad: 0.0,
        top_first_rest_crank_rad: None,
        warnings: Vec::new(),
    })
}
