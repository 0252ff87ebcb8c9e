//! `[intake]`: the carburettor and the intake's heating of the charge (docs/model/intake.md).

use super::check::{Checker, Validate};
use ringlab_common::units::dim;
use ringlab_common::Qty;
use serde::{Deserialize, Serialize};

/// The flat-slide carburettor between air box and manifold, and the charge heating.
/// Defaults: a Keihin FCR-MX 39 (typical for the KTM 520 SX/EXC, docs/model/intake.md).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct IntakeParams {
    /// Bore of the carburettor at the slide; `operating.throttle` is the slide's lift as a
    /// fraction of it.
    pub carburettor_bore: Qty<dim::Length>,
    /// Discharge coefficient of the slide opening.
    pub discharge_coefficient: f64,
    /// Effective flow area (C_d included) with the slide on its idle stop.
    pub idle_area: Qty<dim::Area>,
    /// Temperature rise of the fresh charge from the walls of the port and cylinder during
    /// induction, above the air-box temperature.
    pub charge_heating: Qty<dim::TemperatureDifference>,
}

impl Default for IntakeParams {
    fn default() -> Self {
        IntakeParams {
            carburettor_bore: Qty::from_unit(39.0, "mm"),
            discharge_coefficient: 0.8,
            idle_area: Qty::from_unit(5.0, "mm2"),
            charge_heating: Qty::new(20.0),
        }
    }
}

impl Validate for IntakeParams {
    fn validate_into(&self, c: &mut Checker) {
        c.range("intake.carburettor_bore", self.carburettor_bore, 5e-3, 0.2);
        c.range_plain("intake.discharge_coefficient", self.discharge_coefficient, 0.3, 1.0, "");
        c.range("intake.idle_area", self.idle_area, 0.0, 1e-3);
        c.range("intake.charge_heating", self.charge_heating, 0.0, 100.0);
        let bore_area = 0.25 * std::f64::consts::PI * self.carburettor_bore.si.powi(2);
        if self.idle_area.si.is_finite() && bore_area.is_finite() && self.idle_area.si > 0.0 {
            c.relation("intake.idle_area", self.idle_area.display(), self.idle_area.si < bore_area, "must be smaller than the carburettor bore's area");
        }
    }
}
