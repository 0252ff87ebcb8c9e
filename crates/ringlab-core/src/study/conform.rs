//! The conform study (`ringlab conform`): one compression ring of the pack in the
//! configured (or a measured) distorted bore, cold or hot — ring mechanics, hot gap and
//! clearance, coating stress, per-order conformability limits and the circumferential
//! contact solve of `ringlab_ring::conform`. How the configuration maps onto the ring
//! model is in [`crate::conformability`].
//!
//! Gas behind the ring: the default is 0 Pa gauge, the elastic load alone. The mean back
//! pressure of a coupled cycle would need a whole cycle solve for one number and changes
//! along the cycle; the elastic-only case is the ring's own conformability and the
//! conservative one (gas behind the ring presses it out and closes light gaps).
//! [`ConformOptions::p_back_pa`] sets a value.

use std::path::PathBuf;

use super::api::Study;
use super::conform_gas::{cycle_gas, uniform_back};
pub use super::conform_gas::CycleGasPoint;
use crate::conformability::{self, config_distortion, conform_input, leak_area_m2};
use crate::open_conform::{open_ring_input, ELEMENT_TRIES};
use crate::error::StudyError;
use crate::params::{Config, ConfigError};
use crate::ringpack::{PackTemperatures, TemperatureSource, ASSEMBLY_K};
use crate::thermal;
use ringlab_ring::conform::{parse_distortion_csv, run_conform, run_open_ring, GasLoads, GasPressure};
use serde::Serialize;

pub use ringlab_ring::conform::{BoreDistortion, ConformError, ConformInput, ConformResult, ConformSummary, LimitVariant, OpenRingResult, OrderVerdict, TemperatureState};

/// What to run besides the configuration.
#[derive(Debug, Clone, PartialEq)]
pub struct ConformOptions {
    /// The compression ring, by name.
    pub ring: String,
    /// Gauge gas pressure behind the ring (Pa); `None`: 0, the elastic load alone.
    pub p_back_pa: Option<f64>,
    pub state: TemperatureState,
    pub variant: LimitVariant,
    /// A bore-distortion CSV (its text, and the path to name in messages) replacing the
    /// configuration's distortion. Needed when the configuration names a file: the study
    /// does no I/O.
    pub distortion_csv: Option<(String, PathBuf)>,
    /// Gas on the ring from the coupled cycle at the configured operating point.
    pub cycle_gas: CycleGas,
    /// Temperatures of the hot state: the steady thermal network at the operating point
    /// (default) or the configured ones.
    pub temperatures: TemperatureSource,
}

/// Where the gas loads of the open-ring solve come from.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum CycleGas {
    /// `p_back_pa` behind the ring (0 unless given), none on the face.
    #[default]
    Given,
    /// The ring-pack gas state at this crank angle (deg after firing TDC, the nearest step).
    CrankDeg(f64),
    /// The crank angle of the cycle with the largest light-gap leak area of the open ring
    /// (ties, e.g. no leak anywhere: the smallest contact fraction, then the earliest angle).
    Worst,
}

impl Default for ConformOptions {
    /// The top ring, cold, thin-ring limits, the configured distortion.
    fn default() -> Self {
        ConformOptions { ring: "top".into(), p_back_pa: None, state: TemperatureState::default(), variant: LimitVariant::default(), distortion_csv: None, cycle_gas: CycleGas::Given, temperatures: TemperatureSource::default() }
    }
}

/// The pack temperatures of the study's hot state (the assembly temperature's when cold,
/// where only the configured ones are looked at, and then not used).
fn study_temperatures(cfg: &Config, opts: &ConformOptions) -> Result<PackTemperatures, StudyError> {
    match opts.state {
        TemperatureState::Hot => thermal::pack_temperatures(cfg, None, opts.temperatures),
        TemperatureState::Cold => Ok(PackTemperatures::from_config(cfg)),
    }
}

/// The study's input from a configuration and options (hot state at the temperatures of
/// [`ConformOptions::temperatures`]). Bad CSV text is answered with its path and line.
pub fn study_input(cfg: &Config, opts: &ConformOptions) -> Result<ConformInput, StudyError> {
    study_input_at(cfg, opts, &study_temperatures(cfg, opts)?)
}

/// The bore distortion of the study (the CSV given, else the configuration's) without its
/// thermal part, and the reader's notes.
fn study_distortion(cfg: &Config, opts: &ConformOptions) -> Result<(BoreDistortion, Vec<String>), StudyError> {
    Ok(match &opts.distortion_csv {
        Some((text, path)) => parse_distortion_csv(text, path).map_err(|source| StudyError::Conform { ring: opts.ring.clone(), source })?,
        None => (config_distortion(cfg)?, Vec::new()),
    })
}

fn study_input_at(cfg: &Config, opts: &ConformOptions, temps: &PackTemperatures) -> Result<ConformInput, StudyError> {
    let k = ring_index(cfg, &opts.ring)?;
    let (distortion, notes) = study_distortion(cfg, opts)?;
    let mut inp = conform_input(cfg, k, opts.state, temps, distortion)?;
    inp.variant = opts.variant;
    inp.notes = notes;
    if let Some(p) = opts.p_back_pa {
        if !(p.is_finite() && p >= 0.0) {
            return Err(ConfigError::Invalid { path: "conform p_back".into(), value: format!("{p} Pa"), requirement: "must be a finite gauge pressure >= 0".into() }.into());
        }
        inp.p_back_pa = p;
    }
    Ok(inp)
}

/// Position of the ring called `name`, which must be a compression ring.
fn ring_index(cfg: &Config, name: &str) -> Result<usize, ConfigError> {
    let k = cfg.rings.index_of(name).ok_or_else(|| ConfigError::Invalid {
        path: "conform ring".into(),
        value: format!("\"{name}\""),
        requirement: format!("must name a compression ring of the pack: {}", compression_names(cfg)),
    })?;
    conformability::compression_ring(cfg, k)?;
    Ok(k)
}

fn compression_names(cfg: &Config) -> String {
    cfg.rings.compression().iter().filter_map(|&k| cfg.rings.get(k).map(|r| r.name.clone())).collect::<Vec<_>>().join(", ")
}

/// Run the conform study's closed-ring part (the classical solve alone).
pub fn run_conform_study(cfg: &Config, opts: &ConformOptions) -> Result<ConformResult, StudyError> {
    run_conform(&study_input(cfg, opts)?).map_err(|source| StudyError::Conform { ring: opts.ring.clone(), source })
}

/// What `ringlab conform` computes: the closed-ring solve (mechanics, hot gap, classical
/// limits, contact) and the open-ring solve of the same ring in the same bore (free ends at
/// the gap: per-order verdicts anywhere and away from the gap, tip clearances, the leak area
/// the gas network takes), with the gas state it was solved in.
#[derive(Debug, Clone, PartialEq)]
pub struct ConformOutput {
    pub closed: ConformResult,
    /// None when the open-ring solve settled on no mesh (`open_failure` says why).
    pub open: Option<OpenRingResult>,
    pub open_failure: Option<String>,
    /// Gauge gas loads on the open ring (Pa), and the back pressure of the closed-ring solve.
    pub gas: GasLoads,
    pub closed_p_back_pa: f64,
    /// The cycle step the gas came from (`--crank-deg`, `--worst`).
    pub cycle: Option<CycleGasPoint>,
    /// Ring and mean bore temperature of the hot state (K); None when cold.
    pub hot_ring_bore_k: Option<(f64, f64)>,
}

/// Run the whole conform study. With gas from the cycle the ring is hot (the cycle runs
/// at the study's hot temperatures) and the closed-ring solve takes the same net back
/// pressure (≥ 0).
pub fn run_conform_both(cfg: &Config, opts: &ConformOptions) -> Result<ConformOutput, StudyError> {
    let k = ring_index(cfg, &opts.ring)?;
    let mut opts = opts.clone();
    if opts.cycle_gas != CycleGas::Given {
        if opts.p_back_pa.is_some() {
            return Err(ConfigError::Invalid { path: "conform p_back".into(), value: "(given)".into(), requirement: "give either a back pressure or gas from the cycle (crank angle / worst), not both".into() }.into());
        }
        opts.state = TemperatureState::Hot;
    }
    let temps = study_temperatures(cfg, &opts)?;
    let mut closed_inp = study_input_at(cfg, &opts, &temps)?;
    let hot = (opts.state == TemperatureState::Hot).then_some(&temps);
    let given = GasLoads { p_back: GasPressure::Uniform(opts.p_back_pa.unwrap_or(0.0)), p_face: GasPressure::Uniform(0.0) };
    // the closed ring's distortion holds the thermal part when hot; the open ring adds it
    // itself (`HotState::thermal_distortion`)
    let mut open_inp = open_ring_input(cfg, k, hot, study_distortion(cfg, &opts)?.0, given)?;
    let cycle = match opts.cycle_gas {
        CycleGas::Given => None,
        CycleGas::CrankDeg(a) => Some(cycle_gas(cfg, k, Some(a), &open_inp, &temps)?),
        CycleGas::Worst => Some(cycle_gas(cfg, k, None, &open_inp, &temps)?),
    };
    if let Some((g, _)) = &cycle {
        open_inp.gas = g.clone();
        closed_inp.p_back_pa = uniform_back(g).max(0.0);
    }
    let closed = run_conform(&closed_inp).map_err(|source| StudyError::Conform { ring: opts.ring.clone(), source })?;
    // coarser rings where the rigid active set does not settle (open_conform::ELEMENT_TRIES);
    // the per-order root searches go up to 64 × the closed-ring limit, where it may not
    // settle on any: then the solve of the bore itself without them
    let mut open = Err(ConformError::Contact("not run".into()));
    let mut why = String::new();
    'tries: for verdicts in [open_inp.order_verdicts, false] {
        for el in ELEMENT_TRIES {
            open_inp.elements = el;
            open_inp.order_verdicts = verdicts;
            open = run_open_ring(&open_inp);
            match &mut open {
                Ok(r) => {
                    if el != ELEMENT_TRIES[0] {
                        r.warnings.push(format!("the {}-element ring did not settle in the bore; solved on {el} elements", ELEMENT_TRIES[0]));
                    }
                    if !verdicts && !why.is_empty() {
                        r.warnings.push(format!("open-ring per-order verdicts left out: {why}"));
                    }
                    break 'tries;
                }
                Err(e) => why = e.to_string(),
            }
        }
    }
    // a bore the open ring settles in on no mesh: the closed-ring results alone, said so
    let (open, open_failure) = match open {
        Ok(r) => (Some(r), None),
        Err(e) => (None, Some(format!("open-ring solve did not settle on {:?} elements: {e}; only the closed-ring results are reported", ELEMENT_TRIES))),
    };
    let hot_ring_bore_k = hot.map(|t| (t.ring(k), t.liner_mean_k()));
    Ok(ConformOutput { closed, open, open_failure, gas: open_inp.gas, closed_p_back_pa: closed_inp.p_back_pa, cycle: cycle.map(|c| c.1), hot_ring_bore_k })
}

/// The open-ring keys of `summary.json` (lengths in µm, areas in mm², pressures in MPa).
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
pub struct OpenRingKeys {
    pub open_contact_fraction: f64,
    pub open_contact_fraction_away_from_gap: f64,
    pub open_max_light_gap_um: f64,
    /// Along the ring from the end at 0 (deg).
    pub open_max_light_gap_ring_deg: f64,
    pub open_max_light_gap_away_from_gap_um: f64,
    /// Separation at the ring's two ends (ring angle 0 and 360°).
    pub tip_clearance_start_um: f64,
    pub tip_clearance_end_um: f64,
    /// Σ gap r Δθ of the open ring: what the gas network takes as the face leak.
    pub open_light_gap_leak_area_mm2: f64,
    #[serde(rename = "open_peak_pressure_MPa")]
    pub open_peak_pressure_mpa: f64,
    #[serde(rename = "open_total_contact_force_N")]
    pub open_total_contact_force_n: f64,
    pub open_conforms_anywhere: bool,
    pub open_conforms_away_from_gap: bool,
    /// Gauge gas loads of the open-ring solve (bar): behind the ring over the face pressure.
    pub open_p_back_bar: f64,
    /// The cycle step of `--crank-deg` / `--worst` (absent otherwise).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cycle_gas: Option<CycleGasPoint>,
}

impl OpenRingKeys {
    fn of(o: &ConformOutput) -> Self {
        let Some(open) = &o.open else {
            return OpenRingKeys { open_contact_fraction: f64::NAN, open_contact_fraction_away_from_gap: f64::NAN, open_max_light_gap_um: f64::NAN, open_max_light_gap_ring_deg: f64::NAN, open_max_light_gap_away_from_gap_um: f64::NAN, tip_clearance_start_um: f64::NAN, tip_clearance_end_um: f64::NAN, open_light_gap_leak_area_mm2: f64::NAN, open_peak_pressure_mpa: f64::NAN, open_total_contact_force_n: f64::NAN, open_p_back_bar: uniform_back(&o.gas) * 1e-5, cycle_gas: o.cycle.clone(), ..Default::default() };
        };
        let s = &open.summary;
        OpenRingKeys {
            open_contact_fraction: s.contact_fraction,
            open_contact_fraction_away_from_gap: s.contact_fraction_away_from_gap,
            open_max_light_gap_um: s.max_light_gap_m * 1e6,
            open_max_light_gap_ring_deg: s.max_light_gap_ring_angle_rad.to_degrees(),
            open_max_light_gap_away_from_gap_um: s.max_light_gap_away_from_gap_m * 1e6,
            tip_clearance_start_um: s.tip_clearance_m[0] * 1e6,
            tip_clearance_end_um: s.tip_clearance_m[1] * 1e6,
            open_light_gap_leak_area_mm2: s.light_gap_leak_area_m2 * 1e6,
            open_peak_pressure_mpa: s.peak_pressure_pa * 1e-6,
            open_total_contact_force_n: s.total_contact_force_n,
            open_conforms_anywhere: s.conforms_anywhere,
            open_conforms_away_from_gap: s.conforms_away_from_gap,
            open_p_back_bar: uniform_back(&o.gas) * 1e-5,
            cycle_gas: o.cycle.clone(),
        }
    }
}

/// `summary.json` of `ringlab conform`: the ring model's summary and what was run.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
pub struct ConformStudySummary {
    #[serde(flatten)]
    pub conform: ConformSummary,
    pub ring: String,
    pub p_back_bar: f64,
    /// Closed-ring contact solve's Σ gap r Δφ (the gas network takes the open ring's).
    pub light_gap_leak_area_mm2: f64,
    #[serde(flatten)]
    pub open: OpenRingKeys,
    /// `cold`, or where the hot temperatures came from: `network` or `configured`.
    pub temperatures: String,
    /// Ring and mean bore temperature of the solve (20 °C cold).
    #[serde(rename = "ring_temperature_C")]
    pub ring_temperature_c: f64,
    #[serde(rename = "bore_temperature_C")]
    pub bore_temperature_c: f64,
}

/// The conform study.
pub struct ConformStudy;

impl Study for ConformStudy {
    type Options = ConformOptions;
    type Output = ConformOutput;
    type Summary = ConformStudySummary;

    fn name(&self) -> &'static str {
        "conform"
    }

    fn about(&self) -> &'static str {
        "one compression ring in the distorted bore: mechanics, hot gap, conformability limits, contact and light gaps"
    }

    /// The top ring, hot, against the configured bore distortion (what `doe run` varies).
    fn default_options(&self) -> ConformOptions {
        ConformOptions { state: TemperatureState::Hot, variant: LimitVariant::ThinRing, ..ConformOptions::default() }
    }

    fn run(&self, cfg: &Config, opts: &ConformOptions) -> Result<ConformOutput, StudyError> {
        run_conform_both(cfg, opts)
    }

    fn summary(&self, cfg: &Config, opts: &ConformOptions, out: &ConformOutput) -> ConformStudySummary {
        ConformStudySummary {
            conform: out.closed.summary.clone(),
            ring: opts.ring.clone(),
            p_back_bar: out.closed_p_back_pa * 1e-5,
            light_gap_leak_area_mm2: leak_area_m2(&out.closed, cfg.engine.bore.si) * 1e6,
            open: OpenRingKeys::of(out),
            temperatures: match out.hot_ring_bore_k {
                Some(_) => opts.temperatures.name().into(),
                None => "cold".into(),
            },
            ring_temperature_c: out.hot_ring_bore_k.map_or(ASSEMBLY_K, |t| t.0) - 273.15,
            bore_temperature_c: out.hot_ring_bore_k.map_or(ASSEMBLY_K, |t| t.1) - 273.15,
        }
    }

    /// The closed-ring solve's warnings, then the open ring's (prefixed).
    fn warnings(&self, out: &ConformOutput) -> Vec<String> {
        let mut w = out.closed.warnings.clone();
        w.extend(out.open.iter().flat_map(|o| o.warnings.iter()).map(|m| format!("open ring: {m}")));
        w.extend(out.open_failure.clone());
        w
    }

    fn summary_template(&self, _cfg: &Config, opts: &ConformOptions) -> ConformStudySummary {
        ConformStudySummary { conform: ConformSummary { hot_axial_clearance_mm: Some(0.0), ..Default::default() }, ring: opts.ring.clone(), ..Default::default() }
    }
}
