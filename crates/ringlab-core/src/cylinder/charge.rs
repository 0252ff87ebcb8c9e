//! What is trapped in the cylinder for one cycle (docs/model/cylinder.md, "Trapped charge"):
//! fresh air from the manifold density and the volumetric efficiency, fuel from the air–fuel
//! ratio, residual gas from the exhaust state in the clearance volume, and the temperature
//! of their mixture at inlet closing.

use super::geometry::CylinderGeometry;
use super::thermo;

/// What is trapped in the cylinder for one cycle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrappedCharge {
    /// Intake manifold pressure.
    pub p_intake: f64,
    /// Air-box (ambient) temperature the fresh charge comes from.
    pub t_intake: f64,
    pub p_exhaust: f64,
    pub air_mass: f64,
    pub fuel_mass: f64,
    /// Residual burned gas kept from the previous cycle.
    pub residual_mass: f64,
    /// Its temperature at exhaust TDC.
    pub residual_temperature: f64,
    /// Air + fuel + residual gas.
    pub total_mass: f64,
    /// Mixed temperature of the trapped charge at inlet closing.
    pub t_trapped: f64,
    /// Chemical energy of the fuel, m_f·LHV.
    pub fuel_energy: f64,
    /// Energy released by combustion, m_f·LHV·η_c.
    pub heat_release: f64,
    pub air_fuel_ratio: f64,
}

impl TrappedCharge {
    /// Residual gas share of the trapped mass.
    pub fn residual_fraction(&self) -> f64 {
        self.residual_mass / self.total_mass
    }
}

/// Parameters of the trapped-charge estimate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChargeInputs {
    pub p_ambient: f64,
    pub t_ambient: f64,
    pub p_exhaust: f64,
    /// p_manifold / p_ambient (from the carburettor balance, `crate::intake`).
    pub manifold_ratio: f64,
    /// Volumetric efficiency at this speed (relative to manifold density).
    pub volumetric_efficiency: f64,
    pub air_fuel_ratio: f64,
    pub lhv: f64,
    pub combustion_efficiency: f64,
    pub r_gas: f64,
    /// Heating of the fresh charge by the intake walls (K above ambient).
    pub charge_heating: f64,
    /// Temperature of the burned gas left in the clearance volume at exhaust TDC (K).
    pub residual_temperature: f64,
}

/// Fresh air from manifold density and volumetric efficiency, fuel from the air–fuel ratio;
/// residual gas m_r = p_exh V_c/(R T_r) (the clearance volume full of exhaust gas at exhaust
/// pressure); the mixture's temperature from the enthalpy balance of fresh charge at
/// T_amb + ΔT_heat and residual gas at T_r, each with its c_p at its own temperature.
pub fn trapped_charge(geom: &CylinderGeometry, c: &ChargeInputs) -> TrappedCharge {
    let p_im = c.p_ambient * c.manifold_ratio;
    let rho_im = p_im / (c.r_gas * c.t_ambient);
    let air = c.volumetric_efficiency * rho_im * geom.displacement();
    let fuel = air / c.air_fuel_ratio;
    let fresh = air + fuel;
    let residual = c.p_exhaust * geom.clearance_volume() / (c.r_gas * c.residual_temperature);
    let total = fresh + residual;
    let t_fresh = c.t_ambient + c.charge_heating;
    let hf = fresh * thermo::cp_unburned(t_fresh, c.air_fuel_ratio, 0.0);
    let hr = residual * thermo::cp_burned(c.residual_temperature);
    TrappedCharge {
        p_intake: p_im,
        t_intake: c.t_ambient,
        p_exhaust: c.p_exhaust,
        air_mass: air,
        fuel_mass: fuel,
        residual_mass: residual,
        residual_temperature: c.residual_temperature,
        total_mass: total,
        t_trapped: (hf * t_fresh + hr * c.residual_temperature) / (hf + hr),
        fuel_energy: fuel * c.lhv,
        heat_release: fuel * c.lhv * c.combustion_efficiency,
        air_fuel_ratio: c.air_fuel_ratio,
    }
}

#[cfg(test)]
pub(crate) mod fixture {
    //! The KTM 520 cylinder of the closed-form tests.
    use super::*;
    use crate::kinematics::CrankTrain;

    pub fn geom() -> CylinderGeometry {
        CylinderGeometry { bore: 0.095, crank: CrankTrain { crank_radius: 0.036, conrod: 0.115, pin_offset: 0.0 }, compression_ratio: 11.0 }
    }

    pub fn charge(g: &CylinderGeometry) -> TrappedCharge {
        trapped_charge(
            g,
            &ChargeInputs {
                p_ambient: 101_325.0,
                t_ambient: 293.15,
                p_exhaust: 105_000.0,
                manifold_ratio: 0.87,
                volumetric_efficiency: 0.93,
                air_fuel_ratio: 13.2,
                lhv: 43.4e6,
                combustion_efficiency: 1.0,
                r_gas: 287.0,
                charge_heating: 20.0,
                residual_temperature: 1000.0,
            },
        )
    }
}

#[cfg(test)]
mod tests {
    use super::fixture::{charge, geom};

    /// The residual fills the clearance volume at exhaust pressure and temperature, and the
    /// mixed temperature lies between the heated fresh charge and the residual, above the
    /// air box: a 5 % share of 1000 K gas in 313 K charge mixes to ≈ 350 K.
    #[test]
    fn residual_and_mixed_temperature() {
        let g = geom();
        let c = charge(&g);
        let m_r = 105_000.0 * g.clearance_volume() / (287.0 * 1000.0);
        assert!((c.residual_mass / m_r - 1.0).abs() < 1e-12);
        assert!(c.t_trapped > 293.15 + 20.0 && c.t_trapped < 1000.0);
        let x = c.residual_fraction();
        assert!(x > 0.02 && x < 0.1, "{x}");
        // enthalpy balance by hand with equal c_p gives a lower bound (c_p of burned gas at
        // 1000 K exceeds the fresh charge's at 313 K)
        let equal_cp = (1.0 - x) * 313.15 + x * 1000.0;
        assert!(c.t_trapped > equal_cp && c.t_trapped < equal_cp + 15.0, "{} vs {equal_cp}", c.t_trapped);
    }
}
