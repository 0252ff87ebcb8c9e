//! The ring-pack gas network of a configuration (ringlab-gas): the lands and the grooves of
//! the two compression rings, hot, with the light-gap leak of a ring that does not conform
//! to a distorted bore.

use crate::open_conform;
use crate::params::{Config, ConfigError};
use crate::ringpack::{hot_end_gap, hot_groove_height, oil, PackTemperatures};
use ringlab_gas::{Gas, RingGroove, RingPackGas, SecondLandPath};
use std::f64::consts::PI;

/// The two compression rings the gas network holds (pack positions).
pub fn network_rings(cfg: &Config) -> Result<[usize; 2], ConfigError> {
    match cfg.rings.compression().as_slice() {
        [a, b, ..] => Ok([*a, *b]),
        _ => Err(ConfigError::Invalid {
            path: "rings".into(),
            value: cfg.rings.names().join(", "),
            requirement: "the ring-pack gas network needs two compression rings".into(),
        }),
    }
}

/// The gas network and groove geometry of the two compression rings, hot. `gap_angles`
/// holds the end-gap angle of every ring of the pack (rad).
pub fn gas_pack(cfg: &Config, temps: &PackTemperatures, gap_angles: &[f64]) -> Result<RingPackGas, ConfigError> {
    let bore = cfg.engine.bore.si;
    let p = &cfg.piston;
    let g = &cfg.gasflow;
    let [top, second] = network_rings(cfg)?;
    let groove = |k: usize| -> Result<RingGroove, ConfigError> {
        let ring = cfg.rings.get(k).ok_or_else(|| ConfigError::Invalid { path: "rings".into(), value: format!("ring {k}"), requirement: "not in the pack".into() })?;
        let mat = cfg.material(&format!("{}.material", ring.path()), &ring.material)?;
        let mass = mat.density.si * PI * (bore - ring.radial_width.si) * ring.axial_height.si * ring.radial_width.si;
        let land_below = p.land_below(k).map(|l| l.clearance_m).unwrap_or(0.0);
        let ring_k = temps.ring(k);
        // light gaps in the distorted bore leak past the ring face (0 without a distortion)
        let gap_angle_rad = gap_angles.get(k).copied().unwrap_or(ring.gap_angle.si);
        // the open-ring contact at the rotated gap only on request (`rotation.contact_follows_rotation`)
        let contact_gap = if cfg.rotation.contact_follows_rotation { gap_angle_rad } else { ring.gap_angle.si };
        let leak = open_conform::light_gap_leak_area_rotated(cfg, k, temps, contact_gap)?;
        Ok(RingGroove {
            ring_axial_height_m: ring.axial_height.si,
            groove_height_m: hot_groove_height(cfg, ring, ring_k, temps)?,
            ring_radial_width_m: ring.radial_width.si,
            groove_depth_m: ring.radial_width.si + p.groove_back_clearance.si - land_below,
            ring_mass_kg: mass,
            ring_mean_diameter_m: bore - ring.radial_width.si,
            end_gap_hot_m: hot_end_gap(cfg, ring, ring_k, temps)?.max(1e-6),
            gap_angle_rad,
            face_leak_area_m2: leak,
        })
    };
    Ok(RingPackGas {
        bore_m: bore,
        top_land_clearance_m: p.top_land_clearance.si,
        second_land_clearance_m: p.second_land_clearance.si,
        third_land_clearance_m: p.third_land_clearance.si,
        top_land_height_m: p.top_land_height.si,
        second_land_height_m: p.second_land_height.si,
        third_land_height_m: p.third_land_height.si,
        top: groove(top)?,
        second: groove(second)?,
        crankcase_pressure_pa: cfg.operating.crankcase_pressure_pa(),
        cd_gap: g.cd_gap,
        cd_flank: g.cd_flank,
        gas: Gas { r_specific_j_kg_k: cfg.combustion.gas_constant.si, gamma: g.gamma },
        groove_oil_viscosity_pa_s: oil(cfg)?.dynamic_viscosity(temps.piston_k),
        second_land_path: SecondLandPath { turning_loss: g.second_land_turning_loss, friction_factor: g.second_land_friction_factor, alignment_width_rad: g.gap_alignment_width.si },
        third_land_drain_area_m2: g.third_land_drain_area.si,
        flank: ringlab_gas::FlankModel::default(),
    })
}
