//! Engine geometry, operating point, charge and combustion parameters.

use super::check::{Checker, Validate};
use ringlab_common::units::dim;
use ringlab_common::Qty;
use serde::{Deserialize, Serialize};

/// Crank train and cylinder geometry.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Engine {
    pub bore: Qty<dim::Length>,
    /// Stroke; give either `stroke` or `crank_radius`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stroke: Option<Qty<dim::Length>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub crank_radius: Option<Qty<dim::Length>>,
    pub conrod_length: Qty<dim::Length>,
    /// Gudgeon-pin offset towards the major thrust side.
    #[serde(default)]
    pub pin_offset: Qty<dim::Length>,
    pub compression_ratio: f64,
    pub piston_diameter: Qty<dim::Length>,
    pub piston_skirt_length: Qty<dim::Length>,
    /// Piston, pin, rings and the reciprocating share of the con-rod.
    pub reciprocating_mass: Qty<dim::Mass>,
    /// Crank window over which the piston tilt changes side at thrust reversal.
    #[serde(default = "default_tilt_window")]
    pub tilt_reversal_window: Qty<dim::Angle>,
}

fn default_tilt_window() -> Qty<dim::Angle> {
    Qty::from_unit(20.0, "deg")
}

impl Engine {
    /// Crank radius R (half the stroke).
    pub fn crank_radius_m(&self) -> f64 {
        match (self.crank_radius, self.stroke) {
            (Some(r), _) => r.si,
            (None, Some(s)) => 0.5 * s.si,
            (None, None) => f64::NAN,
        }
    }
    pub fn stroke_m(&self) -> f64 {
        2.0 * self.crank_radius_m()
    }
    pub fn piston_area_m2(&self) -> f64 {
        std::f64::consts::PI * 0.25 * self.bore.si * self.bore.si
    }
    pub fn displacement_m3(&self) -> f64 {
        self.piston_area_m2() * self.stroke_m()
    }
    pub fn clearance_volume_m3(&self) -> f64 {
        self.displacement_m3() / (self.compression_ratio - 1.0)
    }
    /// Diametral piston-to-bore clearance C_d.
    pub fn piston_clearance_m(&self) -> f64 {
        self.bore.si - self.piston_diameter.si
    }
}

impl Validate for Engine {
    fn validate_into(&self, c: &mut Checker) {
        c.range("engine.bore", self.bore, 0.01, 1.0);
        match (self.stroke, self.crank_radius) {
            (Some(_), Some(_)) => c.fail("engine.stroke", "given together with engine.crank_radius".into(), "give one of stroke or crank_radius".into()),
            (None, None) => c.fail("engine.stroke", "missing".into(), "give engine.stroke or engine.crank_radius".into()),
            (Some(s), None) => c.range("engine.stroke", s, 0.005, 1.0),
            (None, Some(r)) => c.range("engine.crank_radius", r, 0.0025, 0.5),
        }
        c.positive("engine.conrod_length", self.conrod_length);
        let r = self.crank_radius_m();
        if r.is_finite() && self.conrod_length.si.is_finite() {
            c.relation(
                "engine.conrod_length",
                self.conrod_length.display(),
                self.conrod_length.si > 1.5 * r + self.pin_offset.si.abs(),
                format!("must exceed 1.5 × crank radius + |pin offset| = {:.2} mm for a working slider-crank", (1.5 * r + self.pin_offset.si.abs()) * 1e3),
            );
        }
        c.range("engine.pin_offset", self.pin_offset, -0.01, 0.01);
        c.range_plain("engine.compression_ratio", self.compression_ratio, 1.5, 30.0, "");
        c.positive("engine.piston_diameter", self.piston_diameter);
        if self.piston_diameter.si.is_finite() && self.bore.si.is_finite() {
            c.relation(
                "engine.piston_diameter",
                self.piston_diameter.display(),
                self.piston_diameter.si < self.bore.si,
                format!("must be smaller than the bore ({})", self.bore.display()),
            );
        }
        c.positive("engine.piston_skirt_length", self.piston_skirt_length);
        if self.piston_skirt_length.si.is_finite() && self.piston_diameter.si < self.bore.si {
            c.relation(
                "engine.piston_skirt_length",
                self.piston_skirt_length.display(),
                self.piston_skirt_length.si > self.piston_clearance_m(),
                "must be longer than the piston-to-bore clearance",
            );
        }
        c.positive("engine.reciprocating_mass", self.reciprocating_mass);
        c.range("engine.tilt_reversal_window", self.tilt_reversal_window, 1e-3, std::f64::consts::PI / 2.0);
    }
}

/// The operating point of a single cycle study.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Operating {
    /// Engine speed, rev/min.
    pub rpm: f64,
    /// Throttle opening as a fraction 0–1.
    pub throttle: f64,
    pub ambient_pressure: Qty<dim::Pressure>,
    pub ambient_temperature: Qty<dim::Temperature>,
    /// Crankcase pressure (default: ambient).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub crankcase_pressure: Option<Qty<dim::Pressure>>,
    /// Exhaust back pressure during the exhaust stroke.
    pub exhaust_pressure: Qty<dim::Pressure>,
}

impl Operating {
    pub fn crankcase_pressure_pa(&self) -> f64 {
        self.crankcase_pressure.map(|p| p.si).unwrap_or(self.ambient_pressure.si)
    }
}

impl Validate for Operating {
    fn validate_into(&self, c: &mut Checker) {
        c.range_plain("operating.rpm", self.rpm, 100.0, 25_000.0, "rpm");
        c.range_plain("operating.throttle", self.throttle, 0.0, 1.0, "");
        c.range("operating.ambient_pressure", self.ambient_pressure, 20e3, 200e3);
        c.range("operating.ambient_temperature", self.ambient_temperature, 200.0, 350.0);
        if let Some(p) = self.crankcase_pressure {
            c.range("operating.crankcase_pressure", p, 20e3, 300e3);
        }
        c.range("operating.exhaust_pressure", self.exhaust_pressure, 20e3, 500e3);
    }
}

/// How much charge is trapped.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Charge {
    /// `[[rpm, volumetric efficiency], ...]` relative to manifold density (the manifold
    /// pressure comes from the carburettor, `[intake]`).
    pub volumetric_efficiency: Vec<[f64; 2]>,
    pub air_fuel_ratio: f64,
    pub fuel_heating_value: Qty<dim::SpecificEnergy>,
    /// Share of the fuel energy released by combustion (0–1).
    pub combustion_efficiency: f64,
}

impl Validate for Charge {
    fn validate_into(&self, c: &mut Checker) {
        c.table("charge.volumetric_efficiency", &self.volumetric_efficiency, "rpm", 0.05, 1.5);
        c.range_plain("charge.air_fuel_ratio", self.air_fuel_ratio, 5.0, 30.0, "");
        c.range("charge.fuel_heating_value", self.fuel_heating_value, 1e6, 150e6);
        c.range_plain("charge.combustion_efficiency", self.combustion_efficiency, 0.1, 1.0, "");
    }
}

/// Combustion and gas-exchange parameters of the single-zone cylinder model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Combustion {
    /// Cylinder-pressure model by name: `otto`, `wiebe`, `measured` or one registered at
    /// run time (`ringlab_core::cylinder::register`).
    pub pressure_model: String,
    /// CSV pressure trace for `measured` (columns `crank_deg` and `pressure_bar`/`pressure_Pa`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pressure_trace: Option<String>,
    /// Start of combustion relative to firing TDC (negative = before TDC).
    pub burn_start: Qty<dim::Angle>,
    pub burn_duration: Qty<dim::Angle>,
    pub wiebe_a: f64,
    pub wiebe_m: f64,
    /// Ratio of specific heats of the cylinder gas.
    pub gamma: f64,
    /// Specific gas constant of the cylinder gas.
    pub gas_constant: Qty<dim::SpecificHeat>,
    /// Woschni wall heat transfer on/off.
    pub wall_heat_transfer: bool,
    pub wall_temperature: Qty<dim::Temperature>,
    /// Intake valve closing, crank angle after firing TDC (e.g. -130 deg = 50 deg after BDC).
    pub intake_valve_closing: Qty<dim::Angle>,
    /// Exhaust valve opening, crank angle after firing TDC.
    pub exhaust_valve_opening: Qty<dim::Angle>,
}

impl Default for Combustion {
    fn default() -> Self {
        Combustion {
            pressure_model: "wiebe".into(),
            pressure_trace: None,
            burn_start: Qty::from_unit(-20.0, "deg"),
            burn_duration: Qty::from_unit(55.0, "deg"),
            wiebe_a: 6.9,
            wiebe_m: 2.0,
            gamma: 1.33,
            gas_constant: Qty::new(287.0),
            wall_heat_transfer: true,
            wall_temperature: Qty::from_unit(180.0, "degC"),
            intake_valve_closing: Qty::from_unit(-130.0, "deg"),
            exhaust_valve_opening: Qty::from_unit(130.0, "deg"),
        }
    }
}

impl Combustion {
    /// Whether the configured model reads a measured trace.
    pub fn needs_trace(&self) -> bool {
        crate::cylinder::pressure_model(&self.pressure_model).is_ok_and(|m| m.needs_trace())
    }
}

impl Validate for Combustion {
    fn validate_into(&self, c: &mut Checker) {
        let d = std::f64::consts::PI / 180.0;
        c.range("combustion.burn_start", self.burn_start, -90.0 * d, 60.0 * d);
        c.range("combustion.burn_duration", self.burn_duration, 5.0 * d, 180.0 * d);
        c.range_plain("combustion.wiebe_a", self.wiebe_a, 0.5, 20.0, "");
        c.range_plain("combustion.wiebe_m", self.wiebe_m, 0.0, 10.0, "");
        c.range_plain("combustion.gamma", self.gamma, 1.05, 1.67, "");
        c.range("combustion.gas_constant", self.gas_constant, 100.0, 1000.0);
        c.range("combustion.wall_temperature", self.wall_temperature, 250.0, 900.0);
        c.range("combustion.intake_valve_closing", self.intake_valve_closing, -180.0 * d, -90.0 * d);
        c.range("combustion.exhaust_valve_opening", self.exhaust_valve_opening, 90.0 * d, 180.0 * d);
        match crate::cylinder::pressure_model(&self.pressure_model) {
            Err(e) => c.fail("combustion.pressure_model", format!("\"{}\"", self.pressure_model), e.to_string()),
            Ok(m) if m.needs_trace() && self.pressure_trace.is_none() => {
                c.fail("combustion.pressure_trace", "missing".into(), format!("the {} pressure model needs a pressure trace file", self.pressure_model))
            }
            Ok(_) => {}
        }
    }
}
