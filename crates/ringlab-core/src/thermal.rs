//! The thermal network's inputs from a configuration and a cycle (docs/model/thermal.md):
//! its parameters (`[thermal]` with the engine's geometry and materials), the gas-side
//! boundary from any pressure model's p(θ), T(θ) through Woschni's correlation, the ring
//! pack's friction heat from a coupled cycle (or an estimate), and the steady temperatures
//! at an operating point.

use crate::coupled::CoupledCycle;
use crate::cylinder::{wrap, CylinderCycle, PressureTrace, CYCLE_RAD};
use crate::engine;
use crate::error::StudyError;
use crate::params::{Config, ConfigError};
use crate::ringpack::{self, PackTemperatures, TemperatureSource};
use ringlab_ring::thermal::{Convection, NetworkParams, Radiator, RingThermal, ThermalLoad, ThermalModel, ThermalState};
use std::f64::consts::PI;

/// Points of the crank grid the residence shares are taken on.
const RESIDENCE_STEPS: usize = 1440;

/// Distance from the deck to the piston crown over the cycle (m) on `n` equal steps.
fn crown_travel(cfg: &Config, n: usize) -> Vec<f64> {
    let g = engine::cylinder_geometry(cfg);
    let (vc, ap) = (g.clearance_volume(), g.piston_area());
    (0..n).map(|i| (g.volume(i as f64 * CYCLE_RAD / n as f64) - vc) / ap).collect()
}

/// Length of the liner the network models: the stroke plus the ring pack (m).
fn liner_length(cfg: &Config) -> f64 {
    let offsets = ringpack::ring_offsets(cfg);
    let last = offsets.last().copied().unwrap_or(0.0);
    let h = cfg.rings.iter().last().map(|r| r.groove_height.si).unwrap_or(0.0);
    cfg.engine.stroke_m() + last + h
}

/// Share of the cycle a point at `offset` below the crown spends over each liner zone.
fn residence(travel: &[f64], offset: f64, length: f64, zones: usize) -> Vec<f64> {
    let dz = length / zones as f64;
    let mut r = vec![0.0; zones];
    for s in travel {
        let j = (((s + offset) / dz).floor().max(0.0) as usize).min(zones - 1);
        r[j] += 1.0 / travel.len() as f64;
    }
    r
}

/// The network's parameters: `[thermal]` plus the engine's geometry and materials.
pub fn network_params(cfg: &Config) -> Result<NetworkParams, ConfigError> {
    let t = &cfg.thermal;
    let zones = t.liner_zones;
    let compression = cfg.rings.compression();
    if compression.len() < 2 {
        return Err(ConfigError::Invalid { path: "rings".into(), value: format!("{} compression rings", compression.len()), requirement: "the thermal network needs two compression rings".into() });
    }
    let offsets = ringpack::ring_offsets(cfg);
    let length = liner_length(cfg);
    let travel = crown_travel(cfg, RESIDENCE_STEPS);
    let mut rings = Vec::new();
    for &k in compression.iter().take(2) {
        let r = cfg.rings.get(k).ok_or_else(|| ConfigError::Invalid { path: "rings".into(), value: k.to_string(), requirement: "a ring of the pack".into() })?;
        let mat = cfg.material(&format!("{}.material", r.path()), &r.material)?;
        let cp = mat.specific_heat.ok_or_else(|| ConfigError::Invalid {
            path: format!("materials.{}.specific_heat", r.material),
            value: "(missing)".into(),
            requirement: "the thermal network needs the ring material's specific heat, e.g. specific_heat = \"460 J/kg/K\"".into(),
        })?;
        rings.push(RingThermal {
            height_m: r.axial_height.si,
            radial_width_m: r.radial_width.si,
            groove_height_m: r.groove_height.si,
            land_clearance_above_m: cfg.piston.land_above(k).map_or(0.0, |l| l.clearance_m),
            land_clearance_below_m: cfg.piston.land_below(k).map_or(0.0, |l| l.clearance_m),
            conductivity_w_mk: mat.thermal_conductivity.si,
            density_kg_m3: mat.density.si,
            specific_heat_j_kgk: cp.si,
            liner_residence: residence(&travel, offsets[k] + 0.5 * r.axial_height.si, length, zones),
        });
    }
    let lands: Vec<f64> = (0..3).map(|k| cfg.piston.land_above(k).map_or(3e-3, |l| l.height_m)).collect();
    let piston = cfg.material("piston.material", &cfg.piston.material)?;
    let cylinder = cfg.material("liner.cylinder_material", &cfg.liner.cylinder_material)?;
    let top = &rings[0];
    let probe0 = offsets[compression[0]] + 0.5 * top.height_m;
    let stroke = cfg.engine.stroke_m();
    let skirt_offset = offsets.last().copied().unwrap_or(0.0) + 0.5 * cfg.engine.piston_skirt_length.si;
    let skirt_residence = residence(&travel, skirt_offset, length, zones);
    let rings: [RingThermal; 2] = [rings[0].clone(), rings[1].clone()];
    Ok(NetworkParams {
        bore_m: cfg.engine.bore.si,
        liner_length_m: length,
        liner_zones: zones,
        liner_probe_m: [probe0, probe0 + 0.5 * stroke, probe0 + stroke],
        rings,
        land_heights_m: [lands[0], lands[1], lands[2]],
        groove_back_clearance_m: cfg.piston.groove_back_clearance.si,
        piston_conductivity_w_mk: piston.thermal_conductivity.si,
        piston_mass_kg: t.piston_mass.si,
        aluminium_specific_heat_j_kgk: t.aluminium_specific_heat.si,
        crown_thickness_m: t.crown_thickness.si,
        ring_belt_thickness_m: t.ring_belt_thickness.si,
        skirt_length_m: cfg.engine.piston_skirt_length.si,
        skirt_residence,
        skirt_contact_share: t.skirt_contact_share,
        skirt_oil_film_m: (0.5 * cfg.engine.piston_clearance_m()).max(1e-6),
        head_area_ratio: t.head_area_ratio,
        head_wall_thickness_m: t.head_wall_thickness.si,
        head_mass_kg: t.head_mass.si,
        cylinder_conductivity_w_mk: cylinder.thermal_conductivity.si,
        liner_wall_thickness_m: t.liner_wall_thickness.si,
        cylinder_mass_kg: t.cylinder_mass.si,
        coolant_side_h_w_m2k: t.coolant_side_h.si,
        crown_oil_h_w_m2k: t.crown_oil_h.si,
        skirt_oil_h_w_m2k: t.skirt_oil_h.si,
        oil_conductivity_w_mk: t.oil_conductivity.si,
        flank_contact_gap_m: t.flank_contact_gap.si,
        lower_flank_share: t.lower_flank_share,
        ring_liner_gap_m: t.ring_liner_gap.si,
        friction_to_ring: t.friction_to_ring,
        coolant_volume_m3: t.coolant_volume.si,
        oil_volume_m3: t.oil_volume.si,
        oil_density_kg_m3: cfg.oil.density_15c.si,
        oil_specific_heat_j_kgk: t.oil_specific_heat.si,
        oil_to_coolant_w_k: t.oil_to_coolant.si,
        crankcase_to_ambient_w_k: t.crankcase_to_ambient.si,
        block_to_ambient_w_k: t.block_to_ambient.si,
        radiator: Radiator {
            frontal_area_m2: t.radiator_frontal_area.si,
            core_depth_m: t.radiator_core_depth.si,
            area_density_per_m: t.radiator_area_density,
            fin_area_share: t.radiator_fin_area_share,
            fin_thickness_m: t.radiator_fin_thickness.si,
            fin_length_m: t.radiator_fin_length.si,
            fin_conductivity_w_mk: t.radiator_fin_conductivity.si,
            louver_pitch_m: t.radiator_louver_pitch.si,
            free_flow_share: t.radiator_free_flow_share,
            air_speed_m_s: t.air_speed.si,
            coolant_flow_m3_s: t.coolant_flow.si,
            coolant_density_kg_m3: t.coolant_density.si,
            coolant_cp_j_kgk: t.coolant_specific_heat.si,
            thermostat_open_k: t.thermostat_open.si,
            thermostat_full_k: t.thermostat_full.si,
        },
        max_substep_s: t.max_substep.si,
    })
}

/// A cold engine's thermal model for this configuration.
pub fn new_model(cfg: &Config) -> Result<ThermalModel, ConfigError> {
    Ok(ThermalModel::new(network_params(cfg)?, cfg.operating.ambient_temperature.si))
}

/// The gas side of one cycle: cycle-mean conductance h̄A and effective gas temperature
/// T_eff = ∫hT dt / ∫h dt of the piston crown, the combustion-chamber wall and each liner
/// zone (a zone counts only while the piston uncovers it), with Woschni's coefficient on
/// the cycle's own p(θ), T(θ), so any pressure model drives it.
#[derive(Debug, Clone, PartialEq)]
pub struct GasSide {
    pub crown: Convection,
    pub head: Convection,
    pub liner: Vec<Convection>,
    /// Cycle-mean h̄ over the cycle (W/m²K) and T_eff (K) of the whole chamber.
    pub mean_h_w_m2k: f64,
    pub effective_gas_k: f64,
}

/// Woschni's coefficient in Heywood's form (docs/model/thermal.md, "Gas side"):
/// h = 3.26 B^−0.2 p^0.8 T^−0.55 w^0.8, p in kPa, w = C₁ S̄_p + C₂ (V_d T_r/(p_r V_r))(p − p_mot).
fn woschni(bore: f64, p: f64, t: f64, w: f64) -> f64 {
    3.26 * bore.powf(-0.2) * (p * 1e-3).powf(0.8) * t.powf(-0.55) * w.max(0.1).powf(0.8)
}

/// The gas-side boundary of the network from a cylinder cycle.
pub fn gas_side(cfg: &Config, cycle: &CylinderCycle) -> Result<GasSide, StudyError> {
    let n = cycle.pressure.len();
    let bad = |q: &'static str, i: usize| StudyError::NonFinite { model: "gas-side heat transfer", ring: String::new(), quantity: q, step: i };
    if n == 0 || cycle.temperature.len() != n || cycle.volume.len() != n || cycle.theta.len() != n {
        return Err(bad("cycle length", 0));
    }
    let g = engine::cylinder_geometry(cfg);
    let wb = engine::wiebe_params(cfg);
    let gamma = cfg.combustion.gamma;
    let bore = g.bore;
    let ap = g.piston_area();
    let vc = g.clearance_volume();
    let sp = 2.0 * cfg.engine.stroke_m() * cfg.operating.rpm / 60.0;
    let dth = CYCLE_RAD / n as f64;
    let i_ivc = ((wrap(wb.ivc) / dth).round() as usize) % n;
    let (p_r, v_r, t_r) = (cycle.pressure[i_ivc], cycle.volume[i_ivc], cycle.temperature[i_ivc]);
    let zones = cfg.thermal.liner_zones;
    let length = liner_length(cfg);
    let dz = length / zones as f64;
    let (mut sh, mut sht) = (0.0, 0.0);
    let mut zh = vec![0.0; zones];
    let mut zht = vec![0.0; zones];
    for i in 0..n {
        let (p, t, v) = (cycle.pressure[i], cycle.temperature[i], cycle.volume[i]);
        if !(p.is_finite() && p > 0.0) {
            return Err(bad("pressure", i));
        }
        if !(t.is_finite() && t > 0.0) {
            return Err(bad("temperature", i));
        }
        // crank angle from firing TDC in (−2π, 2π]
        let th = if cycle.theta[i] > 2.0 * PI { cycle.theta[i] - CYCLE_RAD } else { cycle.theta[i] };
        let closed = th >= wb.ivc && th <= wb.evo;
        let burning = closed && th > wb.burn_start;
        let c1 = if closed { 2.28 } else { 6.18 };
        let c2 = if burning { 3.24e-3 } else { 0.0 };
        let p_mot = if closed { p_r * (v_r / v).powf(gamma) } else { p };
        let w = c1 * sp + c2 * g.displacement() * t_r / (p_r * v_r) * (p - p_mot).max(0.0);
        let h = woschni(bore, p, t, w);
        sh += h;
        sht += h * t;
        let s = ((v - vc) / ap).max(0.0);
        for j in 0..zones {
            let exposed = (s.min((j + 1) as f64 * dz) - j as f64 * dz).max(0.0);
            zh[j] += h * PI * bore * exposed;
            zht[j] += h * PI * bore * exposed * t;
        }
    }
    let nf = n as f64;
    let h_mean = sh / nf;
    let t_eff = sht / sh;
    let conv = |ga: f64, gt: f64| Convection { conductance_w_k: ga / nf, gas_k: if ga > 0.0 { gt / ga } else { t_eff } };
    Ok(GasSide {
        crown: Convection { conductance_w_k: h_mean * ap, gas_k: t_eff },
        head: Convection { conductance_w_k: h_mean * ap * cfg.thermal.head_area_ratio, gas_k: t_eff },
        liner: (0..zones).map(|j| conv(zh[j], zht[j])).collect(),
        mean_h_w_m2k: h_mean,
        effective_gas_k: t_eff,
    })
}

/// The ring pack's share of the cycle's heat: friction power per compression ring and of
/// the oil-control ring (W), and, from a solved cycle, each ring's mean face film and the
/// share of the cycle it sits on its lower flank.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PackHeat {
    pub ring_friction_w: [f64; 2],
    pub oil_ring_friction_w: f64,
    pub ring_liner_gap_m: Option<[f64; 2]>,
    pub lower_flank_share: Option<[f64; 2]>,
}

/// The ring-pack part of a load the network was last advanced with (zero before the first).
pub fn last_pack_heat(m: &ThermalModel) -> PackHeat {
    match m.last_load() {
        Some(l) => PackHeat { ring_friction_w: l.ring_friction_w, oil_ring_friction_w: l.oil_ring_friction_w, ring_liner_gap_m: l.ring_liner_gap_m, lower_flank_share: l.lower_flank_share },
        None => PackHeat { ring_friction_w: [0.0; 2], oil_ring_friction_w: 0.0, ring_liner_gap_m: None, lower_flank_share: None },
    }
}

/// From a coupled cycle.
pub fn pack_heat(cfg: &Config, c: &CoupledCycle) -> PackHeat {
    let compression = cfg.rings.compression();
    let mut ring = [0.0; 2];
    let mut gap = [0.0; 2];
    let mut share = [0.0; 2];
    let mut oil = 0.0;
    for (k, f) in c.films.iter().enumerate() {
        match compression.iter().position(|&x| x == k).filter(|&j| j < 2) {
            Some(j) => {
                ring[j] = f.mean_power_w;
                let steps = &f.cycle.steps;
                // the face's conduction gap: the cycle-mean smallest film, not below 0.5 µm
                // (asperity contact takes over below that, docs/model/thermal.md)
                gap[j] = (steps.iter().map(|s| s.h_min_m).sum::<f64>() / steps.len().max(1) as f64).max(0.5e-6);
                let clearance = cfg.rings.get(k).map_or(0.0, |r| r.groove_height.si - r.axial_height.si);
                let on_lower = c.gas.steps.iter().filter(|g| ringpack::ring_motion(g, j).0 < 0.5 * clearance).count();
                share[j] = on_lower as f64 / c.gas.steps.len().max(1) as f64;
            }
            None => oil += f.mean_power_w,
        }
    }
    let finite = gap.iter().chain(&share).all(|x| x.is_finite());
    PackHeat { ring_friction_w: ring, oil_ring_friction_w: oil, ring_liner_gap_m: finite.then_some(gap), lower_flank_share: finite.then_some(share) }
}

/// Without a film solve: the Chen–Flynn ring-pack friction (docs/model/engine-output.md)
/// split 30 % top ring, 20 % second ring, 50 % oil-control ring (typical shares of
/// ring-pack friction, docs/model/thermal.md).
pub fn pack_heat_estimate(cfg: &Config, cycle: &CylinderCycle) -> PackHeat {
    let f = cfg.engine_friction.to_model();
    let pmax = cycle.pressure.iter().cloned().fold(0.0, f64::max);
    let rpm = cfg.operating.rpm;
    let sp = 2.0 * cfg.engine.stroke_m() * rpm / 60.0;
    let power = f.fmep(pmax, sp) * f.ring_pack_share * cfg.engine.displacement_m3() * rpm / 120.0;
    PackHeat { ring_friction_w: [0.3 * power, 0.2 * power], oil_ring_friction_w: 0.5 * power, ring_liner_gap_m: None, lower_flank_share: None }
}

/// Heat the fuel releases per second at this cycle (W): the pressure model's heat release,
/// or the trapped charge's fuel energy when the model gives none (a measured trace).
fn fuel_heat_w(cfg: &Config, cycle: &CylinderCycle) -> f64 {
    let q = if cycle.heat_combustion.is_finite() && cycle.heat_combustion > 0.0 { cycle.heat_combustion } else { engine::trapped_charge(cfg).fuel_energy };
    q * cfg.operating.rpm / 120.0
}

/// The network's load over a cycle.
pub fn thermal_load(cfg: &Config, cycle: &CylinderCycle, heat: &PackHeat) -> Result<ThermalLoad, StudyError> {
    let g = gas_side(cfg, cycle)?;
    Ok(ThermalLoad {
        crown: g.crown,
        head: g.head,
        liner: g.liner,
        exhaust_port_w: cfg.thermal.exhaust_port_share * fuel_heat_w(cfg, cycle),
        ring_friction_w: heat.ring_friction_w,
        oil_ring_friction_w: heat.oil_ring_friction_w,
        ring_liner_gap_m: heat.ring_liner_gap_m,
        lower_flank_share: heat.lower_flank_share,
        ambient_k: cfg.operating.ambient_temperature.si,
    })
}

/// Steady temperatures at the configuration's operating point (`operating.rpm`,
/// `operating.throttle`): the cylinder cycle of the configured pressure model, the ring
/// friction of `cycle` when given (a solved coupled cycle) or the Chen–Flynn estimate.
/// `trace` is the measured pressure trace for the `measured` model (read by the caller).
pub fn steady_operating_point(cfg: &Config, trace: Option<&PressureTrace>, cycle: Option<&CoupledCycle>) -> Result<ThermalState, StudyError> {
    let model = new_model(cfg)?;
    let (cyl, heat) = match cycle {
        Some(c) => (c.engine.gas.clone(), pack_heat(cfg, c)),
        None => {
            let cyl = engine::cylinder_cycle(cfg, trace, None)?;
            let heat = pack_heat_estimate(cfg, &cyl);
            (cyl, heat)
        }
    };
    let load = thermal_load(cfg, &cyl, &heat)?;
    model.steady(&load).map_err(|source| StudyError::Thermal { source })
}


/// Pack temperatures (with the ring-height ΔT) of the steady network at the configuration's
/// operating point, for single-cycle studies that want the network's rather than the
/// configured temperatures; the thermal state beside them.
pub fn steady_pack_temperatures(cfg: &Config, trace: Option<&PressureTrace>) -> Result<(PackTemperatures, ThermalState), StudyError> {
    let s = steady_operating_point(cfg, trace, None)?;
    Ok((PackTemperatures::from_thermal(cfg, &s), s))
}

/// The pack temperatures a single-cycle study runs at: the steady network's at the
/// operating point, or the configured ones.
pub fn pack_temperatures(cfg: &Config, trace: Option<&PressureTrace>, source: TemperatureSource) -> Result<PackTemperatures, StudyError> {
    match source {
        TemperatureSource::Network => Ok(steady_pack_temperatures(cfg, trace)?.0),
        TemperatureSource::Configured => Ok(PackTemperatures::from_config(cfg)),
    }
}
