//! The open-ring conformability solve (`ringlab_ring::conform::run_open_ring`, free ends at
//! the gap, docs/model/conform-open-ring.md) of a compression ring of the pack, as the
//! configuration and the ring-pack gas state give it (docs/conform.md, "The open ring in the
//! cycle"):
//! - section, material, tangential force and gap angle of the ring; the configured bore
//!   distortion in the bore frame;
//! - the hot state from [`PackTemperatures`]: the ring at its own temperature, the bore at the
//!   mean liner temperature, mean expansion coefficients from the assembly temperature (the
//!   same ones the hot end gap uses);
//! - gas from one step of the ring-pack gas network ([`gas_loads_at`]).
//!
//! The coupled cycle needs only the light-gap leak area and the contact share of each
//! compression ring, several times per cycle and with the same inputs every time:
//! [`open_contact`] solves without the per-order verdicts and keeps the answer per input
//! (every field of the solve's input, temperatures included, is part of the key), so a
//! running-in step pays one solve per ring and temperature state.

use std::collections::HashMap;
use std::sync::Mutex;

use crate::conformability::{compression_ring, config_distortion, has_distortion};
use crate::params::{Config, ConfigError, Ring};
use crate::ringpack::{self, PackTemperatures, ASSEMBLY_K};
use ringlab_gas::GasStepResult;
use ringlab_ring::conform::{run_conform, run_open_ring, TemperatureState, BoreDistortion, GasLoads, GasPressure, HotState, OpenRingInput, OpenRingResult};

/// The open-ring solve's input for compression ring `k` of the pack: hot at `temps` (cold at
/// the assembly temperature with `None`), in `distortion`, with `gas` on it.
pub fn open_ring_input(cfg: &Config, k: usize, temps: Option<&PackTemperatures>, distortion: BoreDistortion, gas: GasLoads) -> Result<OpenRingInput, ConfigError> {
    let r = compression_ring(cfg, k)?;
    let path = r.path();
    let mat = cfg.material(&format!("{path}.material"), &r.material)?;
    let section = crate::conformability::ring_section(cfg, r)?;
    let mut inp = OpenRingInput::new(section, ringpack::tangential_force(cfg, r)?, distortion);
    inp.gap_angle_rad = r.gap_angle.si;
    inp.face_height_m = Some(r.running_width_m().min(r.axial_height.si));
    inp.gas = gas;
    if let Some(t) = temps {
        let (ring_k, bore_k) = (t.ring(k), t.liner_mean_k());
        let bore_mat = cfg.material("liner.cylinder_material", &cfg.liner.cylinder_material)?;
        inp.hot = Some(HotState {
            ring_rise_k: ring_k - ASSEMBLY_K,
            bore_rise_k: bore_k - ASSEMBLY_K,
            alpha_ring_per_k: mat.thermal_expansion.mean_alpha_k(ASSEMBLY_K, ring_k),
            alpha_bore_per_k: bore_mat.thermal_expansion.mean_alpha_k(ASSEMBLY_K, bore_k),
            thermal_distortion: crate::conformability::thermal_distortion_orders(cfg, bore_k),
        });
    }
    Ok(inp)
}

/// Gas loads on compression ring `k` at one step of the ring-pack gas network: the pressure
/// behind the ring against the mean pressure on its running face, ½(p_above + p_below) (the
/// pressure falls across the face from one land to the next).
///
/// The loads are taken relative to that face pressure: a pressure acting all round the
/// section, end faces at the gap included, only compresses the ring along its centre line
/// (the inextensible beam carries that without bending), while the beam with free ends would
/// feel the part on the inner and running faces alone as a net inward load. The end faces sit
/// in the gap between the two lands, at about the face pressure.
pub fn gas_loads_at(cfg: &Config, k: usize, step: &GasStepResult) -> GasLoads {
    let slot = ringpack::network_slot(cfg, k);
    let (above, below, behind) = ringpack::ring_pressures(step, k, slot, cfg.operating.crankcase_pressure_pa());
    let face = 0.5 * (above + below);
    GasLoads { p_back: GasPressure::Uniform(behind - face), p_face: GasPressure::Uniform(0.0) }
}

/// What the cycle models take from the open-ring solve of one ring.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct OpenContact {
    /// Σ light gap · r Δθ (m²): the face leak of the gas network.
    pub leak_area_m2: f64,
    /// Share of the circumference in contact (0 ..= 1).
    pub contact_fraction: f64,
    /// Separation at the two ring ends (m).
    pub tip_clearance_m: [f64; 2],
    pub max_light_gap_m: f64,
    /// The open-ring solve did not settle on any mesh tried and these numbers are the
    /// closed-ring contact solve's (no tip clearances).
    pub closed_ring_fallback: bool,
}

impl OpenContact {
    /// A ring in a round bore: full contact, no leak.
    pub const ROUND: OpenContact = OpenContact { leak_area_m2: 0.0, contact_fraction: 1.0, tip_clearance_m: [0.0, 0.0], max_light_gap_m: 0.0, closed_ring_fallback: false };

    fn of(r: &OpenRingResult) -> Self {
        let s = &r.summary;
        OpenContact { leak_area_m2: s.light_gap_leak_area_m2, contact_fraction: s.contact_fraction, tip_clearance_m: s.tip_clearance_m, max_light_gap_m: s.max_light_gap_m, closed_ring_fallback: false }
    }
}

/// Element counts tried in turn: the rigid active-set iteration can fail to settle when the
/// ring touches the bore at a few points only (far beyond a limit); a coarser ring has fewer
/// candidate nodes and settles there.
pub const ELEMENT_TRIES: [usize; 3] = [360, 240, 180];

/// The open-ring contact, retried on coarser rings, and as the last resort the closed-ring
/// contact solve of the same state (`OpenContact::closed_ring_fallback` set).
fn solve_with_fallback(cfg: &Config, k: usize, temps: &PackTemperatures, inp: &mut OpenRingInput) -> Result<OpenContact, ConfigError> {
    for el in ELEMENT_TRIES {
        inp.elements = el;
        if let Ok(r) = run_open_ring(inp) {
            return Ok(OpenContact::of(&r));
        }
    }
    let mut closed = crate::conformability::conform_input(cfg, k, TemperatureState::Hot, temps, config_distortion(cfg)?)?;
    if let GasPressure::Uniform(p) = inp.gas.p_back {
        closed.p_back_pa = p.max(0.0);
    }
    let r = run_conform(&closed).map_err(|e| ConfigError::Invalid {
        path: "liner.bore_distortion".into(),
        value: format!("(for rings.{})", cfg.rings.get(k).map(|r| r.name.as_str()).unwrap_or("?")),
        requirement: format!("neither the open-ring nor the closed-ring contact solve settled: {e}"),
    })?;
    Ok(OpenContact {
        leak_area_m2: crate::conformability::leak_area_m2(&r, cfg.engine.bore.si),
        contact_fraction: r.summary.contact_fraction,
        tip_clearance_m: [0.0, 0.0],
        max_light_gap_m: r.summary.max_light_gap_um * 1e-6,
        closed_ring_fallback: true,
    })
}

/// Solved inputs kept for the next call (serialized input → answer). Bounded: cleared when
/// full, which only costs solves again.
static SOLVED: Mutex<Option<HashMap<String, OpenContact>>> = Mutex::new(None);
const SOLVED_CAPACITY: usize = 512;

/// Run the open-ring solve (the input as given, verdicts and all), with the ring named in
/// an error.
pub fn solve_open(cfg: &Config, k: usize, inp: &OpenRingInput) -> Result<OpenRingResult, ConfigError> {
    run_open_ring(inp).map_err(|e| ConfigError::Invalid {
        path: "liner.bore_distortion".into(),
        value: format!("(for rings.{})", cfg.rings.get(k).map(|r| r.name.as_str()).unwrap_or("?")),
        requirement: format!("open-ring conformability solve failed: {e}"),
    })
}

/// The open-ring contact of compression ring `k` in the configured bore distortion, hot at
/// `temps`, with the gauge pressure `p_back_pa` behind it over the face pressure (0: the
/// elastic load alone). Rigid contact, 360 elements (fewer if that does not settle, see
/// [`ELEMENT_TRIES`]), no per-order verdicts; without a
/// distortion the ring presses uniformly ([`OpenContact::ROUND`], no solve is run).
pub fn open_contact(cfg: &Config, k: usize, temps: &PackTemperatures, p_back_pa: f64) -> Result<OpenContact, ConfigError> {
    open_contact_rotated(cfg, k, temps, configured_gap(cfg, k)?, p_back_pa)
}

/// The configured end-gap angle of ring `k` (rad).
fn configured_gap(cfg: &Config, k: usize) -> Result<f64, ConfigError> {
    Ok(compression_ring(cfg, k)?.gap_angle.si)
}

/// [`open_contact`] with the ring's gap at `gap_angle_rad` in the bore frame instead of the
/// configured angle: a ring that has rotated meets the bore distortion with its gap
/// elsewhere, and the light gaps next to its free ends move with it.
pub fn open_contact_rotated(cfg: &Config, k: usize, temps: &PackTemperatures, gap_angle_rad: f64, p_back_pa: f64) -> Result<OpenContact, ConfigError> {
    if !has_distortion(cfg) {
        compression_ring(cfg, k)?;
        return Ok(OpenContact::ROUND);
    }
    let gas = GasLoads { p_back: GasPressure::Uniform(p_back_pa), p_face: GasPressure::Uniform(0.0) };
    let mut inp = open_ring_input(cfg, k, Some(temps), config_distortion(cfg)?, gas)?;
    if !gap_angle_rad.is_finite() {
        return Err(ConfigError::Invalid { path: format!("{}.gap_angle", compression_ring(cfg, k)?.path()), value: format!("{gap_angle_rad} rad"), requirement: "the rotated gap angle must be finite".into() });
    }
    inp.gap_angle_rad = gap_angle_rad;
    inp.order_verdicts = false;
    let key = serde_json::to_string(&inp).map_err(|e| ConfigError::Invalid { path: "liner.bore_distortion".into(), value: "(open-ring input)".into(), requirement: e.to_string() })?;
    if let Some(c) = SOLVED.lock().unwrap_or_else(|e| e.into_inner()).as_ref().and_then(|m| m.get(&key)) {
        return Ok(*c);
    }
    let c = solve_with_fallback(cfg, k, temps, &mut inp)?;
    let mut guard = SOLVED.lock().unwrap_or_else(|e| e.into_inner());
    let map = guard.get_or_insert_with(HashMap::new);
    if map.len() >= SOLVED_CAPACITY {
        map.clear();
    }
    map.insert(key, c);
    Ok(c)
}

/// Face leak area (m²) of compression ring `k`'s light gaps in the configured bore
/// distortion, hot at `temps`, with the elastic load alone (no gas behind the ring: see the
/// module notes), from the open-ring solve ([`open_contact`]: free ends
/// at the gap, so the ring-end gaps are in it). 0 when the liner has no distortion (no
/// contact solve is then run).
///
/// The elastic-only area is an upper bound: gas behind the ring presses it out and closes
/// light gaps while the pressure difference that drives the leak is high. Where a back
/// pressure is known, [`light_gap_leak_area_at`] takes it.
pub fn light_gap_leak_area(cfg: &Config, k: usize, temps: &PackTemperatures) -> Result<f64, ConfigError> {
    light_gap_leak_area_at(cfg, k, temps, 0.0)
}

/// [`light_gap_leak_area`] of the ring with its gap at `gap_angle_rad` ([`open_contact_rotated`]).
pub fn light_gap_leak_area_rotated(cfg: &Config, k: usize, temps: &PackTemperatures, gap_angle_rad: f64) -> Result<f64, ConfigError> {
    Ok(open_contact_rotated(cfg, k, temps, gap_angle_rad, 0.0)?.leak_area_m2)
}

/// [`light_gap_leak_area`] with `p_back_pa` (gauge over the face pressure) of gas behind the
/// ring.
pub fn light_gap_leak_area_at(cfg: &Config, k: usize, temps: &PackTemperatures, p_back_pa: f64) -> Result<f64, ConfigError> {
    Ok(open_contact(cfg, k, temps, p_back_pa)?.leak_area_m2)
}

/// Share of the circumference in contact with the (distorted, hot) bore for compression
/// ring `k` under its elastic load alone, from the open-ring solve: 1 without distortion.
/// Kept ≥ 0.05 (a ring touching on less than 5 % of its circumference is outside what a
/// one-dimensional film across the face can stand for).
pub fn contact_fraction(cfg: &Config, k: usize, temps: &PackTemperatures) -> Result<f64, ConfigError> {
    Ok(open_contact(cfg, k, temps, 0.0)?.contact_fraction.clamp(0.05, 1.0))
}

/// How one ring's radial load reaches the liner through its film (docs/conform.md, "Film
/// load on the contact arcs"). The ring presses on the liner only where it touches, a share
/// f of the circumference; all of its radial force — elastic and gas — passes there, so the
/// film there carries the mean load per metre divided by f, and per-metre film results
/// (friction, load) sum to the ring's totals over the contact length f · π d · lands. The
/// total radial force is then (elastic + gas) · π d, whatever f.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FilmContact {
    /// Share of the circumference in contact, in [0.05, 1].
    pub share: f64,
}

impl FilmContact {
    /// Ring `k` of the pack at `temps`: a compression ring of the gas network by its open-ring
    /// contact fraction in the configured distortion; the oil-control ring in full contact
    /// (its rails follow the bore).
    pub fn of_ring(cfg: &Config, k: usize, temps: &PackTemperatures) -> Result<Self, ConfigError> {
        let gap = cfg.rings.get(k).map_or(0.0, |r| r.gap_angle.si);
        Self::of_rotated_ring(cfg, k, temps, gap)
    }

    /// [`FilmContact::of_ring`] with the ring's gap at `gap_angle_rad` ([`open_contact_rotated`]).
    pub fn of_rotated_ring(cfg: &Config, k: usize, temps: &PackTemperatures, gap_angle_rad: f64) -> Result<Self, ConfigError> {
        let share = match ringpack::network_slot(cfg, k) {
            Some(_) => open_contact_rotated(cfg, k, temps, gap_angle_rad, 0.0)?.contact_fraction.clamp(0.05, 1.0),
            None => 1.0,
        };
        Ok(FilmContact { share })
    }

    /// Load per metre on the contact arcs (N/m) from the ring's mean radial load per metre of
    /// circumference (elastic plus gas, per running land).
    pub fn load_on_arcs(&self, mean_load_n_per_m: f64) -> f64 {
        mean_load_n_per_m / self.share
    }

    /// Length of film that carries the load (m): the contact share of the circumference
    /// times the running lands. Per-metre film results times this are ring totals.
    pub fn film_length_m(&self, cfg: &Config, ring: &Ring) -> f64 {
        std::f64::consts::PI * cfg.engine.bore.si * f64::from(ring.running_lands()) * self.share
    }
}
