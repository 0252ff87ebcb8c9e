//! `[rotation]`: ring rotation settings (coefficients documented in docs/rotation.md).

use super::check::{Checker, Validate};
use ringlab_common::units::dim;
use ringlab_common::Qty;
use serde::{Deserialize, Serialize};

/// `[rotation]`: ring rotation settings (coefficients documented in docs/rotation.md).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RotationSettings {
    /// Included angle between the liner's two cross-hatch groove families (each family lies
    /// at half of it to the horizontal).
    pub hone_included_angle: Qty<dim::Angle>,
    /// Depth of the hone grooves (≈ the liner's Rvk).
    pub hone_groove_depth: Qty<dim::Length>,
    /// Width of one hone groove.
    pub hone_groove_width: Qty<dim::Length>,
    /// Distance between the grooves of one family.
    pub hone_groove_spacing: Qty<dim::Length>,
    /// Groove-area imbalance of the two families, (A₊ − A₋)/(A₊ + A₋), signed.
    pub hone_family_imbalance: f64,
    /// Misalignment drive per radian of piston tilt. 0 by the ring's radial equilibrium when
    /// the face friction follows the face load (docs/model/rotation.md, "Misalignment"); a
    /// value here stands for a friction distribution that does not.
    pub misalignment_coefficient: f64,
    pub flank_mu_static: f64,
    pub flank_mu_kinetic: f64,
    /// Share of a ring's friction heat that enters the ring (the rest goes into the liner);
    /// it leaves through the seated lower flank and sets the temperature difference across
    /// the ring height (thermal dishing).
    pub ring_heat_share: f64,
    /// Fewest engine cycles of rotation simulated at each wear update before the periodic
    /// drift is extrapolated over the rest of the update.
    pub cycles_per_update: usize,
    /// Most cycles simulated at a wear update while waiting for the motion to become
    /// periodic.
    pub max_cycles_per_update: usize,
    /// Ring mass for the rotation model only (default: from the ring's section and density);
    /// the thesis's response-surface study varies it independently.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ring_mass: Option<ringlab_common::Qty<ringlab_common::units::dim::Mass>>,
    /// Hoop radius for the rotation model only (default: half the bore).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ring_radius: Option<ringlab_common::Qty<ringlab_common::units::dim::Length>>,
    /// Over a running-in schedule, solve the open ring's contact with the bore (face leak,
    /// film contact share) at the rotated gap angle rather than the configured one. Off by
    /// default: the rotation angle reacts to round-off (docs/validation/convergence.md), and
    /// through the contact it made the wear depend on the number of wear updates by ±3 %
    /// without converging; the gap positions of the second-land gas path always rotate.
    pub contact_follows_rotation: bool,
}

impl RotationSettings {
    /// The hone geometry as the rotation model takes it.
    pub fn hone(&self) -> ringlab_rotation::HoneGeometry {
        ringlab_rotation::HoneGeometry {
            included_angle_rad: self.hone_included_angle.si,
            groove_depth_m: self.hone_groove_depth.si,
            groove_width_m: self.hone_groove_width.si,
            groove_spacing_m: self.hone_groove_spacing.si,
            family_imbalance: self.hone_family_imbalance,
        }
    }
}

impl Default for RotationSettings {
    fn default() -> Self {
        RotationSettings {
            hone_included_angle: Qty::new(50f64.to_radians()),
            hone_groove_depth: Qty::new(1.0e-6),
            hone_groove_width: Qty::new(30e-6),
            hone_groove_spacing: Qty::new(150e-6),
            hone_family_imbalance: 0.1,
            misalignment_coefficient: 0.0,
            flank_mu_static: 0.12,
            flank_mu_kinetic: 0.08,
            ring_heat_share: 0.5,
            cycles_per_update: 3,
            max_cycles_per_update: 400,
            ring_mass: None,
            ring_radius: None,
            contact_follows_rotation: false,
        }
    }
}

impl Validate for RotationSettings {
    fn validate_into(&self, c: &mut Checker) {
        c.range("rotation.hone_included_angle", self.hone_included_angle, 10f64.to_radians(), 150f64.to_radians());
        c.range("rotation.hone_groove_depth", self.hone_groove_depth, 0.0, 20e-6);
        c.range("rotation.hone_groove_width", self.hone_groove_width, 1e-6, 500e-6);
        c.range("rotation.hone_groove_spacing", self.hone_groove_spacing, self.hone_groove_width.si.max(1e-6) * 1.0001, 5e-3);
        c.range_plain("rotation.hone_family_imbalance", self.hone_family_imbalance, -1.0, 1.0, "");
        c.range_plain("rotation.misalignment_coefficient", self.misalignment_coefficient, -5.0, 5.0, "");
        c.range_plain("rotation.flank_mu_static", self.flank_mu_static, 0.0, 1.0, "");
        c.range_plain("rotation.flank_mu_kinetic", self.flank_mu_kinetic, 0.0, self.flank_mu_static.max(0.0), "");
        c.range_plain("rotation.ring_heat_share", self.ring_heat_share, 0.0, 1.0, "");
        c.range_plain("rotation.cycles_per_update", self.cycles_per_update as f64, 2.0, 10_000.0, "");
        c.range_plain("rotation.max_cycles_per_update", self.max_cycles_per_update as f64, self.cycles_per_update as f64, 100_000.0, "");
        if let Some(m) = self.ring_mass {
            c.range("rotation.ring_mass", m, 1e-5, 1.0);
        }
        if let Some(r) = self.ring_radius {
            c.range("rotation.ring_radius", r, 5e-3, 1.0);
        }
    }
}
