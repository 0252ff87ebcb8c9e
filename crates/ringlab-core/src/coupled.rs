//! The coupled ring-pack cycle: cylinder gas → ring-pack gas network and ring lift → one
//! film per ring of the pack → (friction back into the ring dynamics) → gas network again;
//! the cylinder's trapped mass loses what leaves through the ring pack.
//!
//! Coupling is a fixed-point iteration over whole periodic cycles (docs/model/coupled-cycle.md):
//! gas with zero friction, the films (flooded or with the oil transport through the pack,
//! `oil.supply`) on those land pressures, gas again with the film friction, films again on
//! the new land pressures, … (each pass warm-started from the last) until the land
//! pressures change by less than [`COUPLING_TOLERANCE`]; then the cylinder with the
//! ring-pack mass loss. The gas network carries the rings' radial motion: a compression
//! ring collapses off the liner when the gas on its face beats the gas behind it and its
//! elastic load (docs/model/gasflow-collapse.md).

mod oil;
mod radial;

pub use oil::{OilTransport, OilTransportState};
pub use radial::{radial_model, seal_position};

use crate::open_conform;
use crate::cylinder::PressureTrace;
use crate::engine;
use crate::engine_cycle::{engine_cycle, EngineCycle};
use crate::error::StudyError;
use crate::gaspack;
use crate::params::Config;
use crate::ringpack::{self, PackTemperatures};
use ringlab_film::cycle::{FilmCycle, FilmState, FilmStepInput};
use ringlab_film::oil::LinerTemperature;
use ringlab_film::profile::FaceProfile;
use ringlab_gas::{GasCycle, GasState, GasStepInput, PeriodicOptions as GasOptions, RadialModel, RingPackGas};
use std::f64::consts::PI;

/// The gas/film passes stop when the land pressures of two successive gas passes differ by
/// less than this fraction of the largest land pressure at every step (0.2 %: the films'
/// own periodicity tolerance is 1e-3, and the friction the gas sees moves the lands by
/// well under 1 % per pass).
pub const COUPLING_TOLERANCE: f64 = 2e-3;
/// Most gas/film passes of one coupled cycle.
pub const MAX_COUPLING_PASSES: usize = 6;

/// What a coupled cycle starts from: temperatures, gap angles, worn faces, warm starts.
#[derive(Debug, Clone)]
pub struct CoupledInputs {
    pub temps: PackTemperatures,
    /// End-gap angle of every ring of the pack (rad).
    pub gap_angles: Vec<f64>,
    /// Worn face profiles replacing the configured ones (one per ring).
    pub profiles: Option<Vec<FaceProfile>>,
    /// Current ring-face roughness (m) replacing the configured one (one per ring).
    pub ring_sigma: Option<Vec<f64>>,
    /// Warm starts from a previous cycle.
    pub gas_state: Option<GasState>,
    pub film_states: Option<Vec<FilmState>>,
    /// Warm start of the oil transport (the liner film and the beads), with `film_states`.
    pub oil_state: Option<OilTransportState>,
    /// Friction force (N, per step) on the top and second ring from a previous cycle: the
    /// first gas pass runs with it instead of without friction, so the gas/film passes
    /// start near their fixed point (docs/model/coupled-cycle.md, "Passes"). Ignored when
    /// its length is not the cycle's step count.
    pub friction_warm: Option<[Vec<f64>; 2]>,
    /// Keep every node's asperity pressure at every step (for wear laws that need it).
    pub record_asperity_pressure: bool,
}

impl CoupledInputs {
    /// End-gap angle of ring `k` in this cycle (rad): the rotated one when given, else the
    /// configured one.
    pub fn gap_angle(&self, cfg: &Config, k: usize) -> f64 {
        self.gap_angles.get(k).copied().or_else(|| cfg.rings.get(k).map(|r| r.gap_angle.si)).unwrap_or(0.0)
    }

    /// Gap angle at which ring `k`'s open-ring contact with the bore is solved: the cycle's
    /// ([`CoupledInputs::gap_angle`]) with `rotation.contact_follows_rotation`, else the
    /// configured one.
    pub fn contact_gap_angle(&self, cfg: &Config, k: usize) -> f64 {
        let configured = cfg.rings.get(k).map_or(0.0, |r| r.gap_angle.si);
        if cfg.rotation.contact_follows_rotation {
            self.gap_angle(cfg, k)
        } else {
            configured
        }
    }

    pub fn from_config(cfg: &Config) -> Self {
        CoupledInputs {
            temps: PackTemperatures::from_config(cfg),
            gap_angles: cfg.rings.iter().map(|r| r.gap_angle.si).collect(),
            profiles: None,
            ring_sigma: None,
            gas_state: None,
            film_states: None,
            oil_state: None,
            friction_warm: None,
            record_asperity_pressure: false,
        }
    }
}

/// One ring's film over the cycle.
#[derive(Debug, Clone)]
pub struct RingFilm {
    pub inputs: Vec<FilmStepInput>,
    pub cycle: FilmCycle,
    /// Axial friction force on the whole ring (N, + towards the head).
    pub force_n: Vec<f64>,
    /// Friction power |F U| (W).
    pub power_w: Vec<f64>,
    pub mean_power_w: f64,
    /// Friction work per cycle (J).
    pub work_j: f64,
    /// Contact length (share in contact × circumference × running lands): multiplies
    /// per-metre film results into ring totals.
    pub scale_m: f64,
    /// Inlet supply film at each step (m; None: flooded).
    pub supply_m: Vec<Option<f64>>,
}

/// Everything one coupled cycle gives.
#[derive(Debug, Clone)]
pub struct CoupledCycle {
    pub engine: EngineCycle,
    pub gas: GasCycle,
    /// One film per ring, in pack order.
    pub films: Vec<RingFilm>,
    /// The oil transport through the pack (`oil.supply = "transport"`).
    pub oil: Option<OilTransport>,
    /// The radial balance data the gas network used.
    pub radial: RadialModel,
    /// Gas/film passes run, and the last relative change of the land pressures.
    pub coupling_passes: usize,
    pub coupling_residual: f64,
    /// The pack temperatures the cycle was solved at.
    pub temps: PackTemperatures,
    pub warnings: Vec<String>,
}

impl CoupledCycle {
    pub fn ring_friction_work_j(&self) -> f64 {
        self.films.iter().map(|f| f.work_j).sum()
    }
    pub fn ring_friction_power_w(&self) -> f64 {
        self.films.iter().map(|f| f.mean_power_w).sum()
    }
    /// The friction on the gas network's two rings, as [`CoupledInputs::friction_warm`] of a
    /// later cycle.
    pub fn friction_warm(&self, cfg: &Config) -> Option<[Vec<f64>; 2]> {
        let [top, second] = gaspack::network_rings(cfg).ok()?;
        Some([self.films.get(top)?.force_n.clone(), self.films.get(second)?.force_n.clone()])
    }
    /// Mean blow-by as a volume flow at standard conditions (L/min at 20 °C, 1 atm).
    pub fn blowby_l_per_min(&self, cfg: &Config) -> f64 {
        let cycle_time = 120.0 / cfg.operating.rpm;
        let blowby_mean = self.gas.blowby_kg_per_cycle / cycle_time;
        let gas = ringlab_gas::Gas { r_specific_j_kg_k: cfg.combustion.gas_constant.si, gamma: cfg.gasflow.gamma };
        ringlab_gas::std_volume_flow_l_per_min(blowby_mean, &gas)
    }
}

fn ring_name(cfg: &Config, k: usize) -> String {
    cfg.rings.get(k).map(|r| r.name.clone()).unwrap_or_else(|| format!("ring {}", k + 1))
}

fn gas_steps(cfg: &Config, e: &EngineCycle, temps: &PackTemperatures, friction: Option<[&[f64]; 2]>) -> Vec<GasStepInput> {
    let omega = cfg.operating.rpm * 2.0 * PI / 60.0;
    let n = e.theta.len();
    let dt = 4.0 * PI / n as f64 / omega;
    (0..n)
        .map(|i| GasStepInput {
            dt_s: dt,
            p_cyl_pa: e.gas.pressure[i],
            t_land_k: temps.piston_k,
            piston_accel_m_s2: e.acceleration[i],
            friction_top_n: friction.map(|f| f[0][i]).unwrap_or(0.0),
            friction_second_n: friction.map(|f| f[1][i]).unwrap_or(0.0),
        })
        .collect()
}

fn gas_options(cfg: &Config, warm: Option<GasState>) -> GasOptions {
    GasOptions { initial_state: warm, periodic_tol: cfg.gasflow.periodic_tolerance, max_cycles: cfg.gasflow.max_cycles, ..GasOptions::default() }
}

/// Per-step film inputs of ring `k` from the engine cycle and the land pressures.
fn film_inputs(cfg: &Config, k: usize, e: &EngineCycle, gas: &GasCycle, radial: &RadialModel, inp: &CoupledInputs) -> Result<Vec<FilmStepInput>, StudyError> {
    let temps = &inp.temps;
    let ring = cfg.rings.get(k).ok_or_else(|| crate::params::ConfigError::Invalid { path: "rings".into(), value: format!("ring {}", k + 1), requirement: "not in the pack".into() })?;
    let slot = ringpack::network_slot(cfg, k);
    // a ring that does not conform to a distorted bore carries its whole radial load on the
    // contact arcs only (docs/conform.md; the light gaps leak into the gas network)
    let contact = open_conform::FilmContact::of_rotated_ring(cfg, k, temps, inp.contact_gap_angle(cfg, k))?;
    let elastic = ringpack::elastic_load_per_land(cfg, ring)?;
    let oil = ringpack::oil(cfg)?;
    let liner = LinerTemperature { t_tdc_k: temps.liner_tdc_k, t_bdc_k: temps.liner_bdc_k };
    let offsets = ringpack::ring_offsets(cfg);
    let stroke = cfg.engine.stroke_m();
    let omega = cfg.operating.rpm * 2.0 * PI / 60.0;
    let n = e.theta.len();
    let dt = 4.0 * PI / n as f64 / omega;
    let b = ring.axial_height.si;
    let lands = f64::from(ring.running_lands());
    let p_cc = cfg.operating.crankcase_pressure_pa();
    let twist = ring.static_twist.si;
    Ok((0..n)
        .map(|i| {
            let (p_top, p_bottom, p_back) = ringpack::ring_pressures(&gas.steps[i], k, slot, p_cc);
            // the gas behind a compression ring pushes it onto the liner over its full
            // height, as the gas network's radial balance has it (unclamped); the film
            // integrates the gas pressure on the face from its edges itself. When the face
            // gas beats the back and the tension (the gas network's collapse criterion) the
            // ring floats off the liner and the film carries no more than that face gas
            // (docs/model/coupled-cycle.md)
            let load = match slot {
                Some(s) if cfg.gasflow.radial_collapse => {
                    let bal = ringlab_gas::radial_balance(b, radial.ring(s), p_top, p_bottom, p_back, 0.0);
                    (elastic * lands + p_back * b).max(bal.face_gas_n_per_m) / lands
                }
                // without the collapse model the back pressure is at least the mean of
                // the edge pressures (the ring never leaves the liner)
                Some(_) => elastic + p_back.max(0.5 * (p_top + p_bottom)) * b / lands,
                None => elastic,
            };
            let frac = (e.position[i] + offsets[k] - offsets[0]) / stroke;
            let t = liner.at(frac);
            FilmStepInput {
                dt_s: dt,
                u_m_s: -e.velocity[i],
                load_n_per_m: contact.load_on_arcs(load),
                p_top_pa: p_top,
                p_bottom_pa: p_bottom,
                viscosity_pa_s: oil.dynamic_viscosity(t),
                tilt_rad: (e.tilt[i] + twist).clamp(-0.09, 0.09),
                supply_m: None,
            }
        })
        .collect())
}

/// `same_point`: the warm film states are this cycle's own, from the previous gas/film pass
/// (see [`oil::solve_films`]).
fn solve_films(cfg: &Config, e: &EngineCycle, gas: &GasCycle, radial: &RadialModel, inp: &CoupledInputs, same_point: bool) -> Result<(Vec<RingFilm>, Option<OilTransport>), StudyError> {
    let inputs = (0..cfg.rings.len()).map(|k| film_inputs(cfg, k, e, gas, radial, inp)).collect::<Result<Vec<_>, _>>()?;
    oil::solve_films(cfg, inputs, &e.position, inp, same_point)
}

fn solve_gas(cfg: &Config, pack: &RingPackGas, radial: &RadialModel, e: &EngineCycle, temps: &PackTemperatures, friction: Option<[&[f64]; 2]>, warm: Option<GasState>) -> Result<GasCycle, StudyError> {
    let steps = gas_steps(cfg, e, temps, friction);
    let opts = gas_options(cfg, warm);
    let cycle = if cfg.gasflow.radial_collapse { ringlab_gas::solve_periodic_radial(pack, radial, &steps, None, &opts, |_, _, _| {}) } else { ringlab_gas::solve_periodic(pack, &steps, &opts) };
    cycle.map_err(|source| StudyError::Gas { source })
}

/// Largest change of the three land pressures between two gas cycles, relative to the
/// largest land pressure of the cycle.
fn land_pressure_change(a: &GasCycle, b: &GasCycle) -> f64 {
    let lands = |g: &ringlab_gas::GasStepResult| [g.p_top_land_pa, g.p_second_land_pa, g.p_third_land_pa];
    let scale = b.steps.iter().flat_map(lands).fold(0.0f64, f64::max).max(1.0);
    a.steps.iter().zip(&b.steps).flat_map(|(x, y)| lands(x).into_iter().zip(lands(y)).map(|(p, q)| (p - q).abs())).fold(0.0f64, f64::max) / scale
}

/// Solve one coupled periodic cycle.
pub fn solve_coupled(cfg: &Config, trace: Option<&PressureTrace>, inp: &CoupledInputs) -> Result<CoupledCycle, StudyError> {
    let mut warnings = Vec::new();
    let e0 = engine_cycle(cfg, trace, None)?;
    let pack = gaspack::gas_pack(cfg, &inp.temps, &inp.gap_angles)?;
    let [top, second] = gaspack::network_rings(cfg)?;
    for (k, g) in [(top, &pack.top), (second, &pack.second)] {
        if g.end_gap_hot_m <= 2e-6 {
            let name = ring_name(cfg, k);
            warnings.push(format!("{name} ring end gap closes hot: the ring ends butt (raise rings.{name}.end_gap)"));
        }
    }
    let radial = radial::radial_model(cfg, &inp.temps, inp.profiles.as_deref())?;
    // the first pass takes the friction of a previous cycle when it has one (same grid)
    let warm_friction = inp.friction_warm.as_ref().filter(|f| f.iter().all(|v| v.len() == e0.theta.len())).map(|f| [f[0].as_slice(), f[1].as_slice()]);
    let mut gas = solve_gas(cfg, &pack, &radial, &e0, &inp.temps, warm_friction, inp.gas_state)?;
    let mut pass_inputs = inp.clone();
    let (mut films, mut oil) = solve_films(cfg, &e0, &gas, &radial, &pass_inputs, false)?;
    let mut passes = 1;
    let residual = loop {
        let fr = [films[top].force_n.as_slice(), films[second].force_n.as_slice()];
        let next = solve_gas(cfg, &pack, &radial, &e0, &inp.temps, Some(fr), Some(gas.final_state))?;
        let change = land_pressure_change(&gas, &next);
        gas = next;
        if change < COUPLING_TOLERANCE || passes >= MAX_COUPLING_PASSES {
            break change;
        }
        // the films again on the new land pressures, each warm-started from the last pass
        pass_inputs.film_states = Some(films.iter().map(|f| f.cycle.final_state.clone()).collect());
        pass_inputs.oil_state = oil.as_ref().map(|o| o.state.clone());
        (films, oil) = solve_films(cfg, &e0, &gas, &radial, &pass_inputs, true)?;
        passes += 1;
    };
    if residual >= COUPLING_TOLERANCE {
        warnings.push(format!("gas and films not converged jointly after {passes} passes: the land pressures still change by {:.2} % per pass", 100.0 * residual));
    }
    // the cylinder loses what flows into the ring pack (and regains blow-back)
    let loss: Vec<f64> = gas.steps.iter().map(|s| s.cylinder_outflow_kg_s).collect();
    let engine = if engine::pressure_model(cfg)?.takes_mass_loss() { engine_cycle(cfg, trace, Some(&loss))? } else { e0 };
    if let Some(o) = &oil {
        warnings.extend(oil_warnings(cfg, o));
    }
    if !gas.periodic_converged {
        warnings.push(format!("ring-pack gas cycle not periodic to gasflow.periodic_tolerance after {} cycles", gas.cycles));
    }
    for (k, f) in films.iter().enumerate() {
        if !f.cycle.converged {
            warnings.push(format!("{} ring film not periodic to film.periodic_tolerance after {} cycles", ring_name(cfg, k), f.cycle.cycles));
        }
    }
    for (k, f) in films.iter().enumerate() {
        let n = &f.cycle.counts;
        if n.fallback_steps > 0 {
            warnings.push(format!("{} ring film: {} steps fell back to Swift-Stieber cavitation (mass not conserved there)", ring_name(cfg, k), n.fallback_steps));
        }
        if n.loose_fallback_steps > 0 {
            warnings.push(format!(
                "{} ring film: in {} of those steps the cavitation active set cycled and was accepted at a complementarity residual up to {:.1e} (limit {:.0e})",
                ring_name(cfg, k),
                n.loose_fallback_steps,
                n.max_fallback_violation,
                ringlab_film::reynolds::LAST_RESORT_VIOLATION_MAX
            ));
        }
        if n.saturated_steps > 0 {
            warnings.push(format!(
                "{} ring film: in {} steps no film balanced the load (the face gas lifts the ring off, or an overload) - the gap was held",
                ring_name(cfg, k),
                n.saturated_steps
            ));
        }
    }
    if gas.top_flutter {
        warnings.push(format!("{} ring flutters (changes flank within a stroke)", ring_name(cfg, top)));
    }
    Ok(CoupledCycle { engine, gas, films, oil, radial, coupling_passes: passes, coupling_residual: residual, temps: inp.temps.clone(), warnings })
}

fn oil_warnings(cfg: &Config, o: &OilTransport) -> Vec<String> {
    let mut w = Vec::new();
    if !o.converged {
        w.push(format!("oil transport not periodic to film.periodic_tolerance after {} cycles (residual {:.1e})", o.cycles, o.periodicity_residual));
    }
    let b = &o.budget;
    if b.flooded_steps > 0 {
        w.push(format!("oil transport: {} starved film steps had no solution and were solved with a flooded inlet (the oil they drew is counted as shortfall)", b.flooded_steps));
    }
    let through = b.from_crankcase_m2.abs().max(1e-30);
    if b.shortfall_m2 > 0.01 * through {
        w.push(format!(
            "oil transport: the films drew {:.3} mm3 per cycle through edges the pack had no oil at ({:.0} % of the {:.3} mm3 from the crankcase)",
            OilTransport::volume_m3(cfg, b.shortfall_m2) * 1e9,
            100.0 * b.shortfall_m2 / through,
            OilTransport::volume_m3(cfg, b.from_crankcase_m2) * 1e9
        ));
    }
    w
}
