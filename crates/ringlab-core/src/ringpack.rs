//! Assembling the ring-pack models from a configuration: one ring–liner conjunction per ring
//! of the pack (ringlab-film), the rings' temperatures, hot gaps and clearances, and where
//! each ring sits in the gas network (ringlab-gas).
//!
//! Only model inputs are built here; the gas network's geometry in [`crate::gaspack`], the
//! coupled cycle is solved in [`crate::coupled`].
//!
//! The gas network is fixed: two compression rings (its "top" and "second") above one
//! oil-control ring, with the top, second and third lands around them. The configuration's
//! validation refuses any other pack, so the mapping below ([`network_slot`],
//! [`ring_pressures`]) holds for every validated configuration.

use crate::params::{CavitationModel, Config, ConfigError, Ring, RingRole};
use ringlab_film::contact::{reduced_modulus, AsperityContact, BoundaryFriction};
use ringlab_film::cycle::{Cavitation, RingConjunction};
use ringlab_film::profile::FaceProfile;
use ringlab_gas::GasStepResult;

/// Temperatures the ring pack runs at (K): from the configuration for a single cycle, from
/// the thermal model over a running-in schedule.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PackTemperatures {
    pub liner_tdc_k: f64,
    pub liner_bdc_k: f64,
    /// Piston ring zone (the grooves).
    pub piston_k: f64,
    /// Each ring of the pack, in pack order.
    pub ring_k: Vec<f64>,
    /// Top-flank minus bottom-flank temperature of each ring, in pack order (K; 0 for the
    /// oil-control ring), from the heat flux the thermal network carries through it
    /// (docs/model/thermal.md, "Temperature difference across the ring height"). Empty when
    /// the temperatures come from the configuration alone: `thermal::steady_pack_temperatures`
    /// gives the network's at the configuration's operating point.
    #[serde(default)]
    pub ring_height_dt_k: Vec<f64>,
}

/// Where a single-cycle study takes the pack temperatures from (docs/model/thermal.md, "Pack
/// temperatures"). A running-in schedule always runs the transient network.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum TemperatureSource {
    /// The steady thermal network at the operating point: the temperatures follow rpm,
    /// throttle, cooling and the materials.
    #[default]
    Network,
    /// `piston.temperature`, `liner.temperature_tdc` / `_bdc` as configured
    /// ([`PackTemperatures::from_config`]).
    Configured,
}

impl TemperatureSource {
    pub fn name(self) -> &'static str {
        match self {
            TemperatureSource::Network => "network",
            TemperatureSource::Configured => "configured",
        }
    }
}

/// Assembly temperature at which the cold gaps and clearances are given.
pub const ASSEMBLY_K: f64 = 293.15;

impl PackTemperatures {
    /// From the configuration: liner profile and piston temperature as given; the ring
    /// nearest the crown runs 20 K of friction heating above the ring zone (typical; the
    /// thermal model replaces this over a schedule), the others at the ring zone.
    pub fn from_config(cfg: &Config) -> Self {
        let piston = cfg.piston.temperature.si;
        PackTemperatures {
            liner_tdc_k: cfg.liner.temperature_tdc.si,
            liner_bdc_k: cfg.liner.temperature_bdc.si,
            piston_k: piston,
            ring_k: (0..cfg.rings.len()).map(|k| if k == 0 { piston + 20.0 } else { piston }).collect(),
            ring_height_dt_k: Vec::new(),
        }
    }

    /// From the thermal network's state: its top and second rings are the two compression
    /// rings; the oil-control ring runs at the second groove's temperature (its own groove
    /// is not a node of the network). The ring-zone temperature is the top groove's.
    pub fn from_thermal(cfg: &Config, t: &ringlab_ring::thermal::ThermalState) -> Self {
        let ring_k = (0..cfg.rings.len())
            .map(|k| match network_slot(cfg, k) {
                Some(0) => t.top_ring_k,
                Some(_) => t.second_ring_k,
                None => t.second_groove_k,
            })
            .collect();
        let ring_height_dt_k = (0..cfg.rings.len())
            .map(|k| match network_slot(cfg, k) {
                Some(0) => t.top_ring_height_dt_k,
                Some(_) => t.second_ring_height_dt_k,
                None => 0.0,
            })
            .collect();
        PackTemperatures { liner_tdc_k: t.liner_tdc_k, liner_bdc_k: t.liner_bdc_k, piston_k: t.piston_groove_k, ring_k, ring_height_dt_k }
    }

    /// Top-minus-bottom flank temperature of ring `k` from the thermal network, if known.
    pub fn ring_height_dt(&self, k: usize) -> Option<f64> {
        self.ring_height_dt_k.get(k).copied()
    }

    pub fn liner_mean_k(&self) -> f64 {
        0.5 * (self.liner_tdc_k + self.liner_bdc_k)
    }

    /// Temperature of ring `k` (the ring zone for a ring the list does not hold).
    pub fn ring(&self, k: usize) -> f64 {
        self.ring_k.get(k).copied().unwrap_or(self.piston_k)
    }
}

/// The gas network's compression-ring slot (0: its top ring, 1: its second ring) of ring
/// `k`, or `None` for the oil-control ring.
pub fn network_slot(cfg: &Config, k: usize) -> Option<usize> {
    let ring = cfg.rings.get(k)?;
    if ring.role() != RingRole::Compression {
        return None;
    }
    cfg.rings.compression().iter().position(|&c| c == k)
}

/// Gas pressures around ring `k` at one step of the network: (above, below, behind). The
/// land above ring `k` is land `k`; below the last ring is the crankcase; behind the
/// oil-control ring the groove is drained to the crankcase.
pub fn ring_pressures(g: &GasStepResult, k: usize, slot: Option<usize>, p_crankcase: f64) -> (f64, f64, f64) {
    let lands = [g.p_top_land_pa, g.p_second_land_pa, g.p_third_land_pa];
    let above = lands.get(k).copied().unwrap_or(p_crankcase);
    let below = lands.get(k + 1).copied().unwrap_or(p_crankcase);
    let behind = match slot {
        Some(0) => g.p_behind_top_pa,
        Some(_) => g.p_behind_second_pa,
        None => p_crankcase,
    };
    (above, below, behind)
}

/// Lift off the bottom flank (m), seated-flank normal force (N) and seated flank of the
/// compression ring in network slot `slot`.
pub fn ring_motion(g: &GasStepResult, slot: usize) -> (f64, f64, ringlab_gas::Flank) {
    if slot == 0 {
        (g.top_lift_m, g.top_flank_force_n, g.top_flank)
    } else {
        (g.second_lift_m, g.second_flank_force_n, g.second_flank)
    }
}

/// Radial displacement off the liner (m) and whether the ring counts as collapsed, of the
/// compression ring in network slot `slot` (0 without the radial collapse model).
pub fn ring_radial(g: &GasStepResult, slot: usize) -> (f64, bool) {
    if slot == 0 {
        (g.top_radial_m, g.top_collapsed)
    } else {
        (g.second_radial_m, g.second_collapsed)
    }
}

/// The lubricant fitted from its two catalogue viscosities.
pub fn oil(cfg: &Config) -> Result<ringlab_film::oil::Oil, ConfigError> {
    let o = &cfg.oil;
    ringlab_film::oil::Oil::from_two_points(o.viscosity_40c.si, o.viscosity_100c.si, o.density_15c.si)
        .map_err(|e| ConfigError::Invalid { path: "oil".into(), value: o.name.clone(), requirement: e.to_string() })
}

/// Tangential force of a ring: given, or from its free gap by thin-ring theory.
pub fn tangential_force(cfg: &Config, ring: &Ring) -> Result<f64, ConfigError> {
    if let Some(f) = ring.tangential_force {
        return Ok(f.si);
    }
    let m = cfg.material(&format!("{}.material", ring.path()), &ring.material)?;
    let sec = ringlab_ring::mechanics::RingSection {
        bore_m: cfg.engine.bore.si,
        radial_width_m: ring.radial_width.si,
        axial_height_m: ring.axial_height.si,
        // the coated bilayer's stiffness (docs/model/ring.md, "Coated section")
        e_pa: crate::face_layer::section_modulus(cfg, ring)?,
        poisson: m.poisson_ratio,
        bevel: None,
    };
    let free = ring.free_gap.map(|q| q.si).unwrap_or(ring.end_gap.si);
    Ok(ringlab_ring::mechanics::tangential_force_from_free_gap(&sec, free, ring.end_gap.si))
}

/// Elastic radial load per unit circumference of one running land, F_t/r per land (N/m).
pub fn elastic_load_per_land(cfg: &Config, ring: &Ring) -> Result<f64, ConfigError> {
    Ok(tangential_force(cfg, ring)? / (0.5 * cfg.engine.bore.si) / f64::from(ring.running_lands()))
}

/// Face profile of a ring's running land, sampled on `nodes` points: the configured shape,
/// then the top-edge chamfer and the coating.
pub fn face_profile(ring: &Ring, nodes: usize) -> Result<FaceProfile, ConfigError> {
    let path = format!("{}.profile", ring.path());
    let w = ring.running_width_m();
    let p = &ring.profile;
    let (shape, keys) = p.resolve(&path, w)?;
    let err = |e: ringlab_film::FilmError| ConfigError::Invalid { path: path.clone(), value: format!("\"{}\"", p.shape), requirement: e.to_string() };
    let mut prof = shape.sample(w, &keys, nodes).map_err(err)?;
    if p.chamfer_length.si > 0.0 {
        prof = prof.try_with_chamfer(p.chamfer_length.si, p.chamfer_angle.si).map_err(err)?;
    }
    if let Some(c) = &ring.coating {
        prof = prof.with_coating(c.thickness.si);
    }
    Ok(prof)
}

/// Ring–liner conjunction of one ring (its face profile, asperity contact, boundary pair).
/// `profile` and `ring_sigma` replace the configured face and roughness (a worn ring).
pub fn conjunction(cfg: &Config, ring: &Ring, profile: Option<FaceProfile>, ring_sigma: Option<f64>) -> Result<RingConjunction, ConfigError> {
    let f = &cfg.film;
    let profile = match profile {
        Some(p) => p,
        None => face_profile(ring, f.nodes)?,
    };
    let face = cfg.material(&format!("{}.material", ring.path()), ring.face_material())?;
    let liner = cfg.material("liner.material", &cfg.liner.material)?;
    let sig_r = ring_sigma.unwrap_or(ring.roughness.si);
    let sigma = (sig_r * sig_r + cfg.liner.roughness.si.powi(2)).sqrt();
    let contact = AsperityContact {
        sigma_m: sigma,
        eta_beta_sigma: ring.surface.greenwood_tripp(f).0,
        sigma_over_beta: ring.surface.greenwood_tripp(f).1,
        e_star_pa: reduced_modulus(face.youngs_modulus.si, face.poisson_ratio, liner.youngs_modulus.si, liner.poisson_ratio),
    };
    // the face's own surface data over the [film] defaults (docs/model/film.md)
    let pair = ring.surface.boundary(if ring.is_mos2() { f.boundary_coated } else { f.boundary_uncoated });
    let mut c = RingConjunction::new(profile, contact, BoundaryFriction { tau0_pa: pair.tau0_pa, coefficient: pair.coefficient });
    c.flow_factors = f.flow_factors;
    c.cavitation = match f.cavitation {
        CavitationModel::Jfo => Cavitation::Jfo,
        CavitationModel::Reynolds => Cavitation::Reynolds,
    };
    Ok(c)
}

/// Distance from the piston crown to the top (combustion-side) flank of each ring: the land
/// above it plus every ring groove and land above that.
pub fn ring_offsets(cfg: &Config) -> Vec<f64> {
    let mut out: Vec<f64> = Vec::with_capacity(cfg.rings.len());
    for k in 0..cfg.rings.len() {
        let land = cfg.piston.land_above(k).map(|l| l.height_m).unwrap_or(0.0);
        let y = match (k.checked_sub(1), out.last()) {
            (Some(above), Some(&prev)) => prev + cfg.rings.get(above).map(|r| r.groove_height.si).unwrap_or(0.0) + land,
            _ => land,
        };
        out.push(y);
    }
    out
}

/// Hot end gap (m) of a ring: cold gap plus the bore's growth minus the ring's, both from
/// the assembly temperature (docs/model/thermal.md).
pub fn hot_end_gap(cfg: &Config, ring: &Ring, ring_k: f64, temps: &PackTemperatures) -> Result<f64, ConfigError> {
    let ring_mat = cfg.material(&format!("{}.material", ring.path()), &ring.material)?;
    let bore_mat = cfg.material("liner.cylinder_material", &cfg.liner.cylinder_material)?;
    Ok(ringlab_ring::thermal::hot_end_gap(
        ring.end_gap.si,
        cfg.engine.bore.si,
        bore_mat.thermal_expansion.mean_alpha_k(ASSEMBLY_K, temps.liner_mean_k()),
        temps.liner_mean_k() - ASSEMBLY_K,
        ring_mat.thermal_expansion.mean_alpha_k(ASSEMBLY_K, ring_k),
        ring_k - ASSEMBLY_K,
    ))
}

/// Hot axial clearance of a ring in its groove: the ring's height grows with its
/// temperature, the groove's with the piston's.
pub fn hot_groove_height(cfg: &Config, ring: &Ring, ring_k: f64, temps: &PackTemperatures) -> Result<f64, ConfigError> {
    let ring_mat = cfg.material(&format!("{}.material", ring.path()), &ring.material)?;
    let piston_mat = cfg.material("piston.material", &cfg.piston.material)?;
    let clearance = ringlab_ring::thermal::hot_axial_clearance(
        ring.axial_height.si,
        ring.groove_height.si,
        ring_mat.thermal_expansion.mean_alpha_k(ASSEMBLY_K, ring_k),
        piston_mat.thermal_expansion.mean_alpha_k(ASSEMBLY_K, temps.piston_k),
        ring_k - ASSEMBLY_K,
        temps.piston_k - ASSEMBLY_K,
    );
    Ok(ring.axial_height.si + clearance.max(0.5e-6))
}
