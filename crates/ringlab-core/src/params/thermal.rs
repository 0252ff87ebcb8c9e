//! `[thermal]`: the thermal network's heat-transfer coefficients, wall dimensions, heat
//! capacities and radiator, with units (docs/model/thermal.md gives the source of each
//! default). The engine's geometry and materials come from their own sections; the bridge
//! to the model's SI struct is `crate::thermal::network_params`.
//!
//! The keys of the earlier lumped model that have a counterpart still load
//! (`ua_closed` → `block_to_ambient`, `thermostat_open_k`, `max_substep_s`); the ones that
//! described shares and resistances the network now computes are refused with a message
//! that says what replaced them.

use super::check::{Checker, Validate};
use ringlab_common::units::dim;
use ringlab_common::Qty;
use serde::de::IgnoredAny;
use serde::{Deserialize, Serialize};

/// Parameters of the thermal network.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ThermalParams {
    /// Liner zones along the bore (the liner temperature profile's resolution).
    pub liner_zones: usize,
    pub crown_thickness: Qty<dim::Length>,
    /// Wall behind the groove roots and of the skirt.
    pub ring_belt_thickness: Qty<dim::Length>,
    /// Piston alone (crown, lands, skirt; without pin and rings).
    pub piston_mass: Qty<dim::Mass>,
    /// Combustion-chamber wall area (head, valves) over the piston area.
    pub head_area_ratio: f64,
    pub head_wall_thickness: Qty<dim::Length>,
    pub head_mass: Qty<dim::Mass>,
    /// Barrel wall between the bore and the water jacket.
    pub liner_wall_thickness: Qty<dim::Length>,
    pub cylinder_mass: Qty<dim::Mass>,
    pub aluminium_specific_heat: Qty<dim::SpecificHeat>,
    pub coolant_side_h: Qty<dim::HeatTransferCoefficient>,
    pub crown_oil_h: Qty<dim::HeatTransferCoefficient>,
    pub skirt_oil_h: Qty<dim::HeatTransferCoefficient>,
    pub oil_conductivity: Qty<dim::ThermalConductivity>,
    pub oil_specific_heat: Qty<dim::SpecificHeat>,
    pub oil_volume: Qty<dim::Volume>,
    pub flank_contact_gap: Qty<dim::Length>,
    pub lower_flank_share: f64,
    pub ring_liner_gap: Qty<dim::Length>,
    pub skirt_contact_share: f64,
    pub friction_to_ring: f64,
    /// Share of the fuel heat the exhaust gas gives the coolant in the exhaust port.
    pub exhaust_port_share: f64,
    pub oil_to_coolant: Qty<dim::ThermalConductance>,
    pub crankcase_to_ambient: Qty<dim::ThermalConductance>,
    #[serde(alias = "ua_closed", alias = "ua_closed_w_per_k")]
    pub block_to_ambient: Qty<dim::ThermalConductance>,
    pub coolant_volume: Qty<dim::Volume>,
    pub coolant_density: Qty<dim::Density>,
    pub coolant_specific_heat: Qty<dim::SpecificHeat>,
    pub coolant_flow: Qty<dim::VolumeFlow>,
    pub radiator_frontal_area: Qty<dim::Area>,
    pub radiator_core_depth: Qty<dim::Length>,
    /// Air-side surface per core volume (m²/m³).
    pub radiator_area_density: f64,
    pub radiator_fin_area_share: f64,
    pub radiator_fin_thickness: Qty<dim::Length>,
    pub radiator_fin_length: Qty<dim::Length>,
    pub radiator_fin_conductivity: Qty<dim::ThermalConductivity>,
    pub radiator_louver_pitch: Qty<dim::Length>,
    pub radiator_free_flow_share: f64,
    /// Air speed at the radiator face (dyno fan, or riding speed).
    pub air_speed: Qty<dim::Speed>,
    #[serde(alias = "thermostat_open_k")]
    pub thermostat_open: Qty<dim::Temperature>,
    #[serde(alias = "thermostat_full_k")]
    pub thermostat_full: Qty<dim::Temperature>,
    #[serde(alias = "max_substep_s")]
    pub max_substep: Qty<dim::Time>,
    // Keys of the lumped model the network replaced: read only to refuse them with a
    // message (`retired_keys`).
    #[serde(alias = "heat_capacity_j_per_k", skip_serializing)]
    #[doc(hidden)]
    pub heat_capacity: Option<IgnoredAny>,
    #[serde(skip_serializing)]
    #[doc(hidden)]
    pub fuel_to_coolant: Option<IgnoredAny>,
    #[serde(skip_serializing)]
    #[doc(hidden)]
    pub fuel_to_piston: Option<IgnoredAny>,
    #[serde(alias = "ua_open_w_per_k", skip_serializing)]
    #[doc(hidden)]
    pub ua_open: Option<IgnoredAny>,
    #[serde(alias = "r_liner_tdc_k_per_w", skip_serializing)]
    #[doc(hidden)]
    pub r_liner_tdc: Option<IgnoredAny>,
    #[serde(alias = "r_liner_bdc_k_per_w", skip_serializing)]
    #[doc(hidden)]
    pub r_liner_bdc: Option<IgnoredAny>,
    #[serde(alias = "r_piston_k_per_w", skip_serializing)]
    #[doc(hidden)]
    pub r_piston: Option<IgnoredAny>,
    #[serde(skip_serializing)]
    #[doc(hidden)]
    pub second_groove_factor: Option<IgnoredAny>,
    #[serde(skip_serializing)]
    #[doc(hidden)]
    pub ring_groove_weight: Option<IgnoredAny>,
    #[serde(skip_serializing)]
    #[doc(hidden)]
    pub top_ring_friction_share: Option<IgnoredAny>,
    #[serde(alias = "r_ring_friction_k_per_w", skip_serializing)]
    #[doc(hidden)]
    pub r_ring_friction: Option<IgnoredAny>,
}

impl ThermalParams {
    /// (key, what replaced it) for each retired key given.
    fn retired_keys(&self) -> Vec<(&'static str, &'static str)> {
        let mut v = Vec::new();
        let mut add = |set: bool, key, why| {
            if set {
                v.push((key, why));
            }
        };
        add(self.heat_capacity.is_some(), "heat_capacity", "the network's heat capacities come from coolant_volume, oil_volume, head_mass, cylinder_mass and piston_mass");
        add(self.fuel_to_coolant.is_some(), "fuel_to_coolant", "the coolant's heat now comes from the gas-side heat flux (Woschni) through head and liner, plus exhaust_port_share");
        add(self.fuel_to_piston.is_some(), "fuel_to_piston", "the piston's heat now comes from the gas-side heat flux into the crown");
        add(self.ua_open.is_some(), "ua_open", "the radiator's conductance now comes from its core (radiator_* keys), air_speed and coolant_flow");
        for (set, key) in [(self.r_liner_tdc.is_some(), "r_liner_tdc"), (self.r_liner_bdc.is_some(), "r_liner_bdc"), (self.r_piston.is_some(), "r_piston"), (self.r_ring_friction.is_some(), "r_ring_friction")] {
            add(set, key, "the network computes its resistances from the wall thicknesses, conductivities and heat-transfer coefficients");
        }
        for (set, key) in [(self.second_groove_factor.is_some(), "second_groove_factor"), (self.ring_groove_weight.is_some(), "ring_groove_weight"), (self.top_ring_friction_share.is_some(), "top_ring_friction_share")] {
            add(set, key, "groove and ring temperatures and each ring's friction heat now come from the network and the coupled cycle");
        }
        v
    }
}

impl Default for ThermalParams {
    fn default() -> Self {
        ThermalParams {
            liner_zones: 6,
            crown_thickness: Qty::new(6e-3),
            ring_belt_thickness: Qty::new(3e-3),
            piston_mass: Qty::new(0.30),
            head_area_ratio: 1.3,
            head_wall_thickness: Qty::new(8e-3),
            head_mass: Qty::new(4.0),
            liner_wall_thickness: Qty::new(6e-3),
            cylinder_mass: Qty::new(2.5),
            aluminium_specific_heat: Qty::new(900.0),
            coolant_side_h: Qty::new(3000.0),
            crown_oil_h: Qty::new(300.0),
            skirt_oil_h: Qty::new(300.0),
            oil_conductivity: Qty::new(0.135),
            oil_specific_heat: Qty::new(2100.0),
            oil_volume: Qty::new(1.0e-3),
            flank_contact_gap: Qty::new(3e-6),
            lower_flank_share: 0.85,
            ring_liner_gap: Qty::new(3e-6),
            skirt_contact_share: 0.3,
            friction_to_ring: 0.5,
            exhaust_port_share: 0.05,
            oil_to_coolant: Qty::new(30.0),
            crankcase_to_ambient: Qty::new(10.0),
            block_to_ambient: Qty::new(15.0),
            coolant_volume: Qty::new(1.2e-3),
            coolant_density: Qty::new(1050.0),
            coolant_specific_heat: Qty::new(3500.0),
            coolant_flow: Qty::new(20e-3 / 60.0),
            radiator_frontal_area: Qty::new(0.10),
            radiator_core_depth: Qty::new(32e-3),
            radiator_area_density: 1100.0,
            radiator_fin_area_share: 0.85,
            radiator_fin_thickness: Qty::new(0.08e-3),
            radiator_fin_length: Qty::new(4e-3),
            radiator_fin_conductivity: Qty::new(180.0),
            radiator_louver_pitch: Qty::new(1.2e-3),
            radiator_free_flow_share: 0.8,
            air_speed: Qty::new(6.0),
            thermostat_open: Qty::new(345.15),
            thermostat_full: Qty::new(357.15),
            max_substep: Qty::new(5.0),
            heat_capacity: None,
            fuel_to_coolant: None,
            fuel_to_piston: None,
            ua_open: None,
            r_liner_tdc: None,
            r_liner_bdc: None,
            r_piston: None,
            second_groove_factor: None,
            ring_groove_weight: None,
            top_ring_friction_share: None,
            r_ring_friction: None,
        }
    }
}

/// Shortest `max_substep` accepted (s).
pub const MIN_SUBSTEP_S: f64 = 0.01;

impl Validate for ThermalParams {
    fn validate_into(&self, c: &mut Checker) {
        for (key, why) in self.retired_keys() {
            c.fail(&format!("thermal.{key}"), "(given)".into(), format!("no longer a key: {why} (docs/configuration.md, [thermal])"));
        }
        if !(2..=50).contains(&self.liner_zones) {
            c.fail("thermal.liner_zones", self.liner_zones.to_string(), "must be between 2 and 50".into());
        }
        // Ranges a real engine and its cooling can have (single cylinders from mopeds to
        // large stationary engines, generous at both ends): a value outside is a typing
        // error, not a design (docs/configuration.md, [thermal]).
        for (p, q, lo, hi) in [
            ("thermal.crown_thickness", self.crown_thickness, 1e-3, 50e-3),
            ("thermal.ring_belt_thickness", self.ring_belt_thickness, 1e-3, 50e-3),
            ("thermal.head_wall_thickness", self.head_wall_thickness, 1e-3, 100e-3),
            ("thermal.liner_wall_thickness", self.liner_wall_thickness, 0.5e-3, 50e-3),
            ("thermal.flank_contact_gap", self.flank_contact_gap, 0.1e-6, 1e-3),
            ("thermal.ring_liner_gap", self.ring_liner_gap, 0.1e-6, 1e-3),
            ("thermal.radiator_core_depth", self.radiator_core_depth, 5e-3, 200e-3),
            ("thermal.radiator_fin_thickness", self.radiator_fin_thickness, 10e-6, 2e-3),
            ("thermal.radiator_fin_length", self.radiator_fin_length, 1e-3, 50e-3),
            ("thermal.radiator_louver_pitch", self.radiator_louver_pitch, 0.1e-3, 20e-3),
        ] {
            c.range(p, q, lo, hi);
        }
        for (p, q, lo, hi) in [("thermal.piston_mass", self.piston_mass, 0.01, 20.0), ("thermal.head_mass", self.head_mass, 0.1, 200.0), ("thermal.cylinder_mass", self.cylinder_mass, 0.1, 200.0)] {
            c.range(p, q, lo, hi);
        }
        c.range("thermal.aluminium_specific_heat", self.aluminium_specific_heat, 100.0, 2000.0);
        c.range("thermal.oil_specific_heat", self.oil_specific_heat, 500.0, 4000.0);
        c.range("thermal.coolant_specific_heat", self.coolant_specific_heat, 1000.0, 5000.0);
        c.range("thermal.coolant_side_h", self.coolant_side_h, 10.0, 1e5);
        c.range("thermal.crown_oil_h", self.crown_oil_h, 0.0, 1e5);
        c.range("thermal.skirt_oil_h", self.skirt_oil_h, 0.0, 1e5);
        c.range("thermal.oil_conductivity", self.oil_conductivity, 0.01, 1.0);
        c.range("thermal.radiator_fin_conductivity", self.radiator_fin_conductivity, 1.0, 500.0);
        c.range("thermal.oil_volume", self.oil_volume, 1e-5, 5e-2);
        c.range("thermal.coolant_volume", self.coolant_volume, 1e-5, 0.1);
        c.range("thermal.coolant_density", self.coolant_density, 500.0, 2000.0);
        c.range("thermal.coolant_flow", self.coolant_flow, 0.0, 1000e-3 / 60.0);
        c.range("thermal.radiator_frontal_area", self.radiator_frontal_area, 1e-3, 5.0);
        c.range("thermal.air_speed", self.air_speed, 0.0, 100.0);
        c.range("thermal.oil_to_coolant", self.oil_to_coolant, 0.0, 1e4);
        c.range("thermal.crankcase_to_ambient", self.crankcase_to_ambient, 0.0, 1e4);
        c.range("thermal.block_to_ambient", self.block_to_ambient, 0.0, 1e4);
        c.range_plain("thermal.head_area_ratio", self.head_area_ratio, 0.5, 5.0, "");
        c.range_plain("thermal.radiator_area_density", self.radiator_area_density, 10.0, 10_000.0, "m2/m3");
        for (p, v) in [
            ("thermal.lower_flank_share", self.lower_flank_share),
            ("thermal.skirt_contact_share", self.skirt_contact_share),
            ("thermal.friction_to_ring", self.friction_to_ring),
            ("thermal.exhaust_port_share", self.exhaust_port_share),
        ] {
            c.range_plain(p, v, 0.0, 1.0, "");
        }
        for (p, v) in [("thermal.radiator_fin_area_share", self.radiator_fin_area_share), ("thermal.radiator_free_flow_share", self.radiator_free_flow_share)] {
            c.range_plain(p, v, 0.01, 1.0, "");
        }
        c.range("thermal.thermostat_open", self.thermostat_open, 273.15, 400.0);
        c.range("thermal.thermostat_full", self.thermostat_full, 273.15, 420.0);
        if self.thermostat_full.si.is_finite() && self.thermostat_open.si.is_finite() {
            c.relation(
                "thermal.thermostat_full",
                self.thermostat_full.display(),
                self.thermostat_full.si > self.thermostat_open.si,
                format!("must be above thermal.thermostat_open ({})", self.thermostat_open.display()),
            );
        }
        // The fastest node of the network (a compression ring coupled to the liner through its
        // oil film) has a time constant of the order of 0.1 s, and the steps are implicit
        // Euler: a substep below 10 ms resolves nothing more, and a value near 0 would make a
        // schedule step take billions of substeps (a run that never ends).
        if !(self.max_substep.si.is_finite() && self.max_substep.si >= MIN_SUBSTEP_S) {
            c.fail("thermal.max_substep", self.max_substep.display(), format!("must be at least {} s (and finite)", MIN_SUBSTEP_S));
        }
    }
}
