//! A compression ring of the pack in the configured distorted bore, as the models see it
//! (docs/model/conform.md): the input of `ringlab_ring::conform` built from the
//! configuration, the share of the circumference in contact (the film carries the ring's
//! load there) and the light-gap leak area (the gas network's face leak).
//!
//! Mapping from the configuration (SI throughout):
//! - section: bore, the ring's radial width and axial height, E and ν of its substrate
//!   material (rectangular: the configuration has no inner bevel);
//! - tension: `tangential_force` or `free_gap`, closed gap `end_gap`;
//! - hot state: [`PackTemperatures`] (from the configuration for a single study, from the
//!   thermal model over a schedule) — the ring at its own temperature, the bore at the mean
//!   liner temperature and the groove at the piston temperature, exactly as
//!   [`ringpack::hot_end_gap`] and [`ringpack::hot_groove_height`] use them, so the
//!   conformability's hot gap is the gas network's;
//! - expansion: ring material, `liner.cylinder_material`, `piston.material`, from
//!   [`ASSEMBLY_K`];
//! - coating: the ring's coating (MoS₂ with the temperature-dependent law of thesis 4.42,
//!   others with their constant α), stress-free at assembly temperature;
//! - distortion: `liner.bore_distortion` orders (a `bore_distortion_file` is read and
//!   inlined by [`inline_distortion_file`] before the models run); the same shape is used
//!   cold and hot (the configuration describes the hot, assembled bore).
//!
//! Gas behind the ring: 0 Pa gauge unless given, the elastic load alone — the ring's own
//! conformability and the conservative case (gas behind the ring presses it out and closes
//! light gaps).

use std::f64::consts::PI;
use std::path::{Path, PathBuf};

use crate::params::{Config, ConfigError, DistortionOrder, Ring, RingRole};
use crate::ringpack::{self, PackTemperatures, ASSEMBLY_K};
use ringlab_common::Qty;
use ringlab_ring::conform::{parse_distortion_csv, BoreDistortion, CoatingInput, ConformInput, ConformResult, Order, RingForce, TemperatureState, Temperatures};
use ringlab_ring::mechanics::RingSection;

/// Ring `k` of the pack, which must be a compression ring.
pub fn compression_ring(cfg: &Config, k: usize) -> Result<&Ring, ConfigError> {
    let ring = cfg.rings.get(k).ok_or_else(|| ConfigError::Invalid { path: "rings".into(), value: format!("ring {}", k + 1), requirement: format!("the pack has {} rings", cfg.rings.len()) })?;
    if ring.role() != RingRole::Compression {
        let names: Vec<&str> = cfg.rings.compression().iter().filter_map(|&c| cfg.rings.get(c).map(|r| r.name.as_str())).collect();
        return Err(ConfigError::Invalid {
            path: ring.path(),
            value: ring.role().name().into(),
            requirement: format!("conformability takes one compression ring ({}); a multi-piece oil-control ring is not a single ring", names.join(", ")),
        });
    }
    Ok(ring)
}

/// The configured distortion as orders; an error when it is in a file not yet read
/// (see [`inline_distortion_file`]).
pub fn config_distortion(cfg: &Config) -> Result<BoreDistortion, ConfigError> {
    if let Some(f) = &cfg.liner.bore_distortion_file {
        return Err(ConfigError::Invalid {
            path: "liner.bore_distortion_file".into(),
            value: format!("\"{f}\""),
            requirement: "the models read no files: read it with ringlab_core::conformability::inline_distortion_file (the ringlab commands do) or give the orders as liner.bore_distortion".into(),
        });
    }
    Ok(BoreDistortion::Orders(cfg.liner.bore_distortion.iter().map(|o| Order { order: o.order as usize, amplitude_m: o.amplitude.si, phase_rad: o.phase.si }).collect()))
}

/// Whether the configuration has a bore distortion at all (cold or thermal).
pub fn has_distortion(cfg: &Config) -> bool {
    cfg.liner.bore_distortion_file.is_some()
        || cfg.liner.bore_distortion.iter().any(|o| o.amplitude.si > 0.0 && o.order >= 1)
        || cfg.liner.thermal_distortion.iter().any(|o| o.amplitude_um_per_k != 0.0)
}

/// The thermal part of the bore distortion with the bore's mean temperature at `bore_k`:
/// `liner.thermal_distortion` scaled by the rise above the assembly temperature (an order
/// whose amplitude comes out negative is the same order turned by half its period).
pub fn thermal_distortion_orders(cfg: &Config, bore_k: f64) -> Vec<Order> {
    let rise = bore_k - ASSEMBLY_K;
    cfg.liner.thermal_distortion.iter().map(|o| Order { order: o.order as usize, amplitude_m: o.amplitude_um_per_k * 1e-6 * rise, phase_rad: o.phase.si }).collect()
}

/// The in-plane section of ring `r` as the ring crate's beams take it: rectangular, with the
/// coated bilayer's stiffness (docs/model/ring.md, "Coated section").
pub fn ring_section(cfg: &Config, r: &Ring) -> Result<RingSection, ConfigError> {
    let mat = cfg.material(&format!("{}.material", r.path()), &r.material)?;
    Ok(RingSection {
        bore_m: cfg.engine.bore.si,
        radial_width_m: r.radial_width.si,
        axial_height_m: r.axial_height.si,
        e_pa: crate::face_layer::section_modulus(cfg, r)?,
        poisson: mat.poisson_ratio,
        bevel: None,
    })
}

/// The ring crate's input for compression ring `k`, a distortion and a temperature state.
pub fn conform_input(cfg: &Config, k: usize, state: TemperatureState, temps: &PackTemperatures, distortion: BoreDistortion) -> Result<ConformInput, ConfigError> {
    let r = compression_ring(cfg, k)?;
    let path = r.path();
    let mat = cfg.material(&format!("{path}.material"), &r.material)?;
    let section = ring_section(cfg, r)?;
    let force = match (r.tangential_force, r.free_gap) {
        (Some(f), _) => RingForce::TangentialForce { newton: f.si },
        (None, Some(m)) => RingForce::FreeGap { metre: m.si },
        (None, None) => RingForce::TangentialForce { newton: ringpack::tangential_force(cfg, r)? },
    };
    // hot, the bore carries its thermal distortion too (the open ring takes it through
    // `HotState::thermal_distortion`)
    let distortion = match state {
        TemperatureState::Hot if !cfg.liner.thermal_distortion.is_empty() => {
            let mut orders = distortion.decompose();
            orders.extend(thermal_distortion_orders(cfg, temps.liner_mean_k()));
            BoreDistortion::Orders(orders)
        }
        _ => distortion,
    };
    let mut inp = ConformInput::new(section, force, r.end_gap.si, distortion);
    inp.state = state;
    inp.temperatures = Temperatures { ring_k: temps.ring(k), bore_k: temps.liner_mean_k(), piston_groove_k: temps.piston_k };
    inp.reference_k = ASSEMBLY_K;
    // mean α from assembly to running temperature (the constant α for a constant law)
    let (ring_k, bore_k, groove_k) = (inp.temperatures.ring_k, inp.temperatures.bore_k, inp.temperatures.piston_groove_k);
    inp.alpha_ring_per_k = mat.thermal_expansion.mean_alpha_k(ASSEMBLY_K, ring_k);
    inp.alpha_bore_per_k = cfg.material("liner.cylinder_material", &cfg.liner.cylinder_material)?.thermal_expansion.mean_alpha_k(ASSEMBLY_K, bore_k);
    inp.alpha_piston_per_k = cfg.material("piston.material", &cfg.piston.material)?.thermal_expansion.mean_alpha_k(ASSEMBLY_K, groove_k);
    inp.groove_height_m = Some(r.groove_height.si);
    inp.gap_angle_rad = r.gap_angle.si;
    if let Some(c) = &r.coating {
        let cm = cfg.material(&format!("{path}.coating.material"), &c.material)?;
        // the coating material's own law (MoS2: El-Mahalawy's alpha(T) from the library)
        inp.coating = Some(CoatingInput { thickness_m: c.thickness.si, e_pa: cm.youngs_modulus.si, poisson: cm.poisson_ratio, expansion: cm.thermal_expansion, stress_free_k: ASSEMBLY_K });
    }
    Ok(inp)
}

/// Face leak area (m²) of the light gaps: ∫ gap(φ) r dφ round the circumference, the
/// radial gap times the arc length, with r the bore radius.
pub fn leak_area_m2(result: &ConformResult, bore_m: f64) -> f64 {
    let n = result.contact.len();
    if n == 0 {
        return 0.0;
    }
    let dphi = 2.0 * PI / n as f64;
    // the contact nodes are uniformly spaced over the full circle: the rectangle rule is the
    // exact periodic trapezoid rule
    result.contact.iter().map(|c| c.gap_m).sum::<f64>() * 0.5 * bore_m * dphi
}

/// Read the configuration's `liner.bore_distortion_file` (relative paths against
/// `base_dir`, the configuration file's folder) and replace it by its Fourier orders
/// 1 ..= 64 in `liner.bore_distortion`, so the cycle models (which read no files) see it.
/// Order 0 (a uniform enlargement, which the split ring follows by opening) and orders
/// below 1 nm are left out. Returns notes for the warnings (a resampled table, orders
/// replaced). Does nothing without a file.
pub fn inline_distortion_file(cfg: &mut Config, base_dir: &Path) -> Result<Vec<String>, ConfigError> {
    let Some(file) = cfg.liner.bore_distortion_file.clone() else {
        return Ok(Vec::new());
    };
    let (text, path) = read_distortion_text(&file, base_dir)?;
    let (d, mut notes) = parse_distortion_csv(&text, &path).map_err(|e| ConfigError::Invalid { path: "liner.bore_distortion_file".into(), value: format!("\"{file}\""), requirement: e.to_string() })?;
    if !cfg.liner.bore_distortion.is_empty() {
        notes.push(format!("liner.bore_distortion ({} orders) replaced by liner.bore_distortion_file `{}`", cfg.liner.bore_distortion.len(), path.display()));
    }
    // merged by order, phases normalised to [0, 360/n) deg
    let orders = d.decompose();
    let dropped = orders.iter().filter(|o| o.order > 64).map(|o| o.amplitude_m).fold(0.0, f64::max);
    if dropped > 1e-9 {
        notes.push(format!("{}: orders above 64 left out of the cycle models (largest {:.3} um)", path.display(), dropped * 1e6));
    }
    cfg.liner.bore_distortion = orders
        .iter()
        .filter(|o| (1..=64).contains(&o.order) && o.amplitude_m >= 1e-9)
        .map(|o| DistortionOrder { order: o.order as u32, amplitude: Qty::new(o.amplitude_m), phase: Qty::new(o.phase_rad) })
        .collect();
    cfg.liner.bore_distortion_file = None;
    cfg.validate()?;
    Ok(notes)
}

/// Read a distortion file named in a configuration or on the command line: a relative path
/// that does not exist from the working folder is taken against `base_dir`.
pub fn read_distortion_text(file: &str, base_dir: &Path) -> Result<(String, PathBuf), ConfigError> {
    let p = PathBuf::from(file);
    let p = if p.is_relative() && !p.exists() { base_dir.join(p) } else { p };
    let text = ringlab_common::input::read_text(&p).map_err(|e| ConfigError::from_input(&p, e))?;
    Ok((text, p))
}
