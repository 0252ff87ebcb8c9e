//! Liner and piston (the lubricant: [`super::oil`]).

use super::check::{Checker, Validate};
use super::surface::Surface;
use ringlab_common::units::dim;
use ringlab_common::Qty;
use serde::{Deserialize, Serialize};

/// Cylinder liner.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Liner {
    /// Running-surface material (e.g. the Nikasil coating) in `[materials]`.
    pub material: String,
    /// Cylinder (block) material that sets the bore's thermal expansion.
    pub cylinder_material: String,
    /// RMS roughness of the liner as new.
    pub roughness: Qty<dim::Length>,
    /// The liner's tribological surface: plateau height Rpk and run-in roughness, wear
    /// coefficient (docs/configuration.md "Surfaces").
    #[serde(default, skip_serializing_if = "Surface::is_empty")]
    pub surface: Surface,
    /// Liner temperature at the top-ring TDC position (used until the thermal model sets it).
    pub temperature_tdc: Qty<dim::Temperature>,
    /// Liner temperature at the top-ring BDC position.
    pub temperature_bdc: Qty<dim::Temperature>,
    /// Bore distortion as Fourier orders (radial deviation of the hot, assembled bore).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub bore_distortion: Vec<DistortionOrder>,
    /// Bore distortion from a CSV file (`order,amplitude_um,phase_deg` or
    /// `angle_deg,deviation_um`), relative to the configuration file's folder.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bore_distortion_file: Option<String>,
    /// The thermal part of the bore distortion per kelvin of mean liner temperature above the
    /// assembly temperature (a thermoelastic FE or a hot/cold measurement of the same
    /// engine divided by its temperature rise): added to `bore_distortion` in every hot
    /// state, scaled by that state's liner temperature (docs/conform.md, "Hot state").
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub thermal_distortion: Vec<ThermalDistortionOrder>,
}

/// One Fourier order of the thermal bore distortion: a ΔT cos(n(φ − φ_n)), a in µm per K.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ThermalDistortionOrder {
    pub order: u32,
    /// µm of radial deviation per kelvin of mean liner temperature above 20 °C.
    pub amplitude_um_per_k: f64,
    #[serde(default)]
    pub phase: Qty<dim::Angle>,
}

/// One Fourier order of the bore's radial deviation: A cos(n(φ − φ_n)).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DistortionOrder {
    pub order: u32,
    pub amplitude: Qty<dim::Length>,
    #[serde(default)]
    pub phase: Qty<dim::Angle>,
}

impl Validate for Liner {
    fn validate_into(&self, c: &mut Checker) {
        c.range("liner.roughness", self.roughness, 1e-9, 20e-6);
        self.surface.check(c, "liner.surface", self.roughness.si);
        c.range("liner.temperature_tdc", self.temperature_tdc, 250.0, 700.0);
        c.range("liner.temperature_bdc", self.temperature_bdc, 250.0, 700.0);
        for (i, o) in self.bore_distortion.iter().enumerate() {
            c.range_plain(&format!("liner.bore_distortion[{i}].order"), f64::from(o.order), 0.0, 64.0, "");
            c.range(&format!("liner.bore_distortion[{i}].amplitude"), o.amplitude, 0.0, 1e-3);
            c.range(&format!("liner.bore_distortion[{i}].phase"), o.phase, -2.0 * std::f64::consts::PI, 2.0 * std::f64::consts::PI);
        }
        for (i, o) in self.thermal_distortion.iter().enumerate() {
            c.range_plain(&format!("liner.thermal_distortion[{i}].order"), f64::from(o.order), 1.0, 64.0, "");
            // 1 µm/K over a 300 K rise is 0.3 mm: beyond any bore that still seals
            c.range_plain(&format!("liner.thermal_distortion[{i}].amplitude_um_per_k"), o.amplitude_um_per_k, -1.0, 1.0, "um/K");
            c.range(&format!("liner.thermal_distortion[{i}].phase"), o.phase, -2.0 * std::f64::consts::PI, 2.0 * std::f64::consts::PI);
        }
    }
}

/// One piston land: the band of the piston between two grooves (or the crown and the top
/// groove).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Land {
    pub height_m: f64,
    /// Radial clearance to the liner.
    pub clearance_m: f64,
}

/// Piston lands and temperature. The lands are numbered from the crown: the top land above
/// the first ring, the second land between the first and second rings, the third land
/// between the second and third.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Piston {
    pub material: String,
    /// Distance from the crown to the top-ring groove.
    pub top_land_height: Qty<dim::Length>,
    pub second_land_height: Qty<dim::Length>,
    pub third_land_height: Qty<dim::Length>,
    /// Radial clearance between the lands and the liner.
    pub top_land_clearance: Qty<dim::Length>,
    pub second_land_clearance: Qty<dim::Length>,
    pub third_land_clearance: Qty<dim::Length>,
    /// Groove depth behind the ring (radial), sets the volume behind the ring.
    pub groove_back_clearance: Qty<dim::Length>,
    /// Piston (ring-zone) temperature; land gas is at this temperature.
    pub temperature: Qty<dim::Temperature>,
}

impl Piston {
    /// The lands from the crown down: land `k` is above ring `k`.
    pub fn lands(&self) -> [Land; 3] {
        [
            Land { height_m: self.top_land_height.si, clearance_m: self.top_land_clearance.si },
            Land { height_m: self.second_land_height.si, clearance_m: self.second_land_clearance.si },
            Land { height_m: self.third_land_height.si, clearance_m: self.third_land_clearance.si },
        ]
    }

    /// The land above ring `k` (0 = top ring), if the piston has one.
    pub fn land_above(&self, k: usize) -> Option<Land> {
        self.lands().get(k).copied()
    }

    /// The land below ring `k`; `None` below the last land (the skirt, towards the crankcase).
    pub fn land_below(&self, k: usize) -> Option<Land> {
        self.lands().get(k + 1).copied()
    }

    pub(crate) fn check(&self, c: &mut Checker, rings: usize) {
        for (k, q) in [
            ("piston.top_land_height", self.top_land_height),
            ("piston.second_land_height", self.second_land_height),
            ("piston.third_land_height", self.third_land_height),
        ] {
            c.range(k, q, 0.5e-3, 30e-3);
        }
        for (k, q) in [
            ("piston.top_land_clearance", self.top_land_clearance),
            ("piston.second_land_clearance", self.second_land_clearance),
            ("piston.third_land_clearance", self.third_land_clearance),
            ("piston.groove_back_clearance", self.groove_back_clearance),
        ] {
            c.range(k, q, 5e-6, 3e-3);
        }
        c.range("piston.temperature", self.temperature, 280.0, 700.0);
        if rings > self.lands().len() {
            c.fail("rings", format!("{rings} rings"), format!("the piston has {} lands (top_land_height, second_land_height, third_land_height): one above each ring", self.lands().len()));
        }
    }
}
