//! The ring films of the coupled cycle, all rings together with the oil on the liner
//! (`ringlab_film::pack`, docs/model/film-supply.md): flooded inlets, or the mass-conserving
//! transport in which every ring is fed by what the liner holds ahead of it.

use super::{CoupledInputs, RingFilm};
use crate::error::StudyError;
use crate::params::{Config, OilSupply};
use crate::ringpack;
use ringlab_film::cycle::{FilmCycle, FilmStepInput, PeriodicOptions};
use ringlab_film::pack::{solve_pack, LinerFilm, OilBudget, PackRing, PackState, PackSupply, TransportOptions};
use std::f64::consts::PI;

/// What the oil transport carries from one coupled cycle to the next (with the ring films'
/// own states, [`CoupledInputs::film_states`]): the liner film and the beads riding ahead of
/// the ring edges.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct OilTransportState {
    pub liner: LinerFilm,
    /// Oil riding ahead of each ring's [bottom, top] edge, m² per unit circumference.
    pub beads: Vec<[f64; 2]>,
}

/// The oil transport's result over the coupled cycle.
#[derive(Debug, Clone)]
pub struct OilTransport {
    /// Oil budget of the pack over the last cycle, per unit circumference.
    pub budget: OilBudget,
    /// Pack cycles the last film pass ran.
    pub cycles: usize,
    pub converged: bool,
    pub periodicity_residual: f64,
    /// Warm start of a later cycle.
    pub state: OilTransportState,
    /// The liner film entering the cycle (per bin: centre and thickness, m).
    pub liner_y_m: Vec<f64>,
    pub liner_h_m: Vec<f64>,
}

impl OilTransport {
    /// Oil per cycle (m³) for a per-circumference amount `m2` over the bore.
    pub fn volume_m3(cfg: &Config, m2: f64) -> f64 {
        m2 * PI * cfg.engine.bore.si
    }
}

/// The film options of the study (tolerances and warm start of ring `k`).
fn film_options(cfg: &Config, inp: &CoupledInputs, k: usize) -> PeriodicOptions {
    PeriodicOptions {
        max_cycles: cfg.film.max_cycles,
        tolerance: cfg.film.periodic_tolerance,
        initial_h_min_m: inp.film_states.as_ref().and_then(|s| s.get(k)).map(|s| s.h_min_m),
        record_asperity_pressure: inp.record_asperity_pressure,
    }
}

/// The transport options from the configuration: the crankcase side from `oil.supply_film`,
/// the pack's periodicity to the film's tolerance, as many cycles as the film gets twice
/// over (the liner film repeats more slowly than a single ring's).
fn transport_options(cfg: &Config) -> TransportOptions {
    TransportOptions {
        crankcase_film_m: cfg.oil.crankcase_film_m(),
        tolerance: cfg.film.periodic_tolerance,
        max_cycles: 2 * cfg.film.max_cycles,
        ..TransportOptions::default()
    }
}

fn ring_film(cfg: &Config, k: usize, inp: &CoupledInputs, inputs: Vec<FilmStepInput>, cycle: FilmCycle, supply: Vec<Option<f64>>) -> Result<RingFilm, StudyError> {
    let ring = cfg.rings.get(k).ok_or_else(|| crate::params::ConfigError::Invalid { path: "rings".into(), value: format!("ring {}", k + 1), requirement: "not in the pack".into() })?;
    // per-metre results times the length of film that carries the load (the contact arcs)
    let scale = crate::open_conform::FilmContact::of_rotated_ring(cfg, k, &inp.temps, inp.contact_gap_angle(cfg, k))?.film_length_m(cfg, ring);
    let force_n: Vec<f64> = cycle.steps.iter().map(|s| s.friction_n_per_m * scale).collect();
    let power_w: Vec<f64> = force_n.iter().zip(&inputs).map(|(f, s)| (f * s.u_m_s).abs()).collect();
    let work_j: f64 = power_w.iter().zip(&inputs).map(|(p, s)| p * s.dt_s).sum();
    let time: f64 = inputs.iter().map(|s| s.dt_s).sum();
    // the step inputs as the film saw them (with the supply the transport set)
    let inputs = inputs.into_iter().zip(&supply).map(|(s, &m)| FilmStepInput { supply_m: m, ..s }).collect();
    Ok(RingFilm { inputs, cycle, force_n, power_w, mean_power_w: work_j / time, work_j, scale_m: scale, supply_m: supply })
}

/// Solve every ring's film over the cycle from its step inputs (`inputs[k]`, in pack
/// order), flooded or with the oil transport as `oil.supply` says; `piston_position_m` is
/// the piston's displacement from TDC per step. With `same_point` the warm film states are
/// the previous gas/film pass's of this same cycle: a flooded film then starts its first
/// cycle from the whole state, without the warm-up (`solve_periodic_from`; one cycle then
/// meets the tolerance). A warm state from another operating point or wear state (the last
/// wear update) gives only its gap, and the quarter-cycle warm-up adapts the film to the new
/// inputs: from the whole state the first cycle then missed the tolerance and a second was
/// needed in 92 of the default running-in's 120 updates (docs/benchmarks.md).
pub(super) fn solve_films(cfg: &Config, inputs: Vec<Vec<FilmStepInput>>, piston_position_m: &[f64], inp: &CoupledInputs, same_point: bool) -> Result<(Vec<RingFilm>, Option<OilTransport>), StudyError> {
    let n = cfg.rings.len();
    let offsets = ringpack::ring_offsets(cfg);
    let mut rings = Vec::with_capacity(n);
    for (k, ring) in cfg.rings.iter().enumerate() {
        let profile = inp.profiles.as_ref().and_then(|p| p.get(k).cloned());
        let sigma = inp.ring_sigma.as_ref().and_then(|s| s.get(k).copied());
        let conj = ringpack::conjunction(cfg, ring, profile, sigma)?;
        rings.push(PackRing::in_pack(conj, offsets[k], ring.axial_height.si, k, n));
    }
    let supply = match cfg.oil.supply_mode() {
        OilSupply::Flooded => PackSupply::Flooded,
        OilSupply::Transport => PackSupply::Transport(transport_options(cfg)),
    };
    let warm = inp.film_states.as_ref().map(|films| PackState {
        films: films.clone(),
        liner: inp.oil_state.as_ref().map(|o| o.liner.clone()),
        beads: inp.oil_state.as_ref().map(|o| o.beads.clone()).unwrap_or_else(|| vec![[0.0; 2]; n]),
    });
    // the warm start of ring 0 stands for all (solve_pack takes one set of options; each
    // ring's own warm gap comes from `warm`)
    let opts = film_options(cfg, inp, 0);
    let steps: Vec<&[FilmStepInput]> = inputs.iter().map(|s| s.as_slice()).collect();
    if supply == PackSupply::Flooded {
        // the rings are independent given the land pressures (as `solve_pack` flooded, but
        // an error names its ring)
        use rayon::prelude::*;
        let cycles: Vec<Result<FilmCycle, StudyError>> = (0..n)
            .into_par_iter()
            .map(|k| {
                let (conj, opts) = (&rings[k].conjunction, film_options(cfg, inp, k));
                match inp.film_states.as_ref().and_then(|s| s.get(k)).filter(|_| same_point) {
                    Some(state) => ringlab_film::cycle::solve_periodic_from(conj, &inputs[k], &opts, state),
                    None => ringlab_film::cycle::solve_periodic(conj, &inputs[k], &opts),
                }
                .map_err(|source| StudyError::Film { ring: cfg.rings.names()[k].to_string(), source })
            })
            .collect();
        let mut films = Vec::with_capacity(n);
        for (k, (steps_k, cycle)) in inputs.into_iter().zip(cycles).enumerate() {
            let len = steps_k.len();
            films.push(ring_film(cfg, k, inp, steps_k, cycle?, vec![None; len])?);
        }
        return Ok((films, None));
    }
    let pack = solve_pack(&rings, &steps, piston_position_m, &opts, &supply, warm.as_ref()).map_err(|source| StudyError::Film { ring: cfg.rings.names().join("+"), source })?;
    let transport = match (&supply, pack.final_state.liner.clone()) {
        (PackSupply::Transport(_), Some(liner)) => {
            let entering = pack.liner.as_ref().unwrap_or(&liner);
            Some(OilTransport {
                budget: pack.budget,
                cycles: pack.cycles,
                converged: pack.converged,
                periodicity_residual: pack.periodicity_residual,
                liner_y_m: entering.centres(),
                liner_h_m: entering.thickness(),
                state: OilTransportState { liner, beads: pack.final_state.beads.clone() },
            })
        }
        _ => None,
    };
    let mut films = Vec::with_capacity(n);
    for (k, ((steps_k, cycle), supply_k)) in inputs.into_iter().zip(pack.rings).zip(pack.supply_m).enumerate() {
        films.push(ring_film(cfg, k, inp, steps_k, cycle, supply_k)?);
    }
    Ok((films, transport))
}
