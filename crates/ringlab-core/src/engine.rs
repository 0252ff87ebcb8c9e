//! Assembling the engine models' inputs from a configuration: the bridge between parameters
//! (TOML) and the equation-only model structs. Nothing here solves anything.

use crate::error::StudyError;
use crate::cylinder::{self, ChargeInputs, CylinderCycle, CylinderError, CylinderGeometry, PressureInputs, PressureTrace, TrappedCharge, WiebeParams};
use crate::intake::{self, Carburettor, EngineDemand, ManifoldState};
use crate::kinematics::CrankTrain;
use crate::params::{interp_table, Config, ConfigError};

pub fn crank_train(cfg: &Config) -> CrankTrain {
    CrankTrain { crank_radius: cfg.engine.crank_radius_m(), conrod: cfg.engine.conrod_length.si, pin_offset: cfg.engine.pin_offset.si }
}

pub fn cylinder_geometry(cfg: &Config) -> CylinderGeometry {
    CylinderGeometry { bore: cfg.engine.bore.si, crank: crank_train(cfg), compression_ratio: cfg.engine.compression_ratio }
}

/// The carburettor of `[intake]`.
pub fn carburettor(cfg: &Config) -> Carburettor {
    let i = &cfg.intake;
    Carburettor { bore: i.carburettor_bore.si, discharge_coefficient: i.discharge_coefficient, idle_area: i.idle_area.si }
}

/// The manifold pressure from the carburettor flow balanced against the engine's demand at
/// the configured throttle and speed (docs/model/intake.md). The air's γ is that of
/// [`cylinder::thermo::cp_air`] at the air-box temperature.
pub fn manifold_state(cfg: &Config) -> ManifoldState {
    let op = &cfg.operating;
    let r = cfg.combustion.gas_constant.si;
    let t = op.ambient_temperature.si;
    let cp = cylinder::thermo::cp_air(t);
    let demand = EngineDemand { displacement: cfg.engine.displacement_m3(), rpm: op.rpm, volumetric_efficiency: interp_table(&cfg.charge.volumetric_efficiency, op.rpm) };
    intake::manifold_balance(&carburettor(cfg), op.throttle, &demand, op.ambient_pressure.si, t, r, cp / (cp - r))
}

/// The charge model's inputs, with the residual gas at `residual_temperature` (K).
pub fn charge_inputs(cfg: &Config, residual_temperature: f64) -> ChargeInputs {
    let op = &cfg.operating;
    let ch = &cfg.charge;
    ChargeInputs {
        p_ambient: op.ambient_pressure.si,
        t_ambient: op.ambient_temperature.si,
        p_exhaust: op.exhaust_pressure.si,
        manifold_ratio: manifold_state(cfg).ratio,
        volumetric_efficiency: interp_table(&ch.volumetric_efficiency, op.rpm),
        air_fuel_ratio: ch.air_fuel_ratio,
        lhv: ch.fuel_heating_value.si,
        combustion_efficiency: ch.combustion_efficiency,
        r_gas: cfg.combustion.gas_constant.si,
        charge_heating: cfg.intake.charge_heating.si,
        residual_temperature,
    }
}

/// The trapped charge, with the residual gas at the exhaust-stroke temperature of the Wiebe
/// model's own cycle (docs/model/cylinder.md, "Residual gas"): a fixed point, since that
/// temperature depends on the charge. The map T_r → T_r' is a weak contraction (a hotter
/// residual means less of it and a hotter mixture, which nearly cancel in the exhaust
/// state), so it settles within a few passes. It is iterated to 1e-9 relative, not to a
/// looser absolute step: a stopping rule whose pass count changes with the inputs makes the
/// charge jump between neighbouring inputs, and finite-difference Jacobians (calibration,
/// sensitivities) see the jump; 30 passes bound it. The Wiebe model
/// is used whatever `combustion.pressure_model` is, since the Otto cycle has no heat loss
/// and a measured trace no exhaust temperature.
pub fn trapped_charge(cfg: &Config) -> TrappedCharge {
    let geom = cylinder_geometry(cfg);
    let burn = wiebe_params(cfg);
    let r_gas = cfg.combustion.gas_constant.si;
    let mut t_r = 1000.0;
    let mut charge = cylinder::trapped_charge(&geom, &charge_inputs(cfg, t_r));
    for _ in 0..30 {
        let next = match cylinder::wiebe(&geom, &charge, &burn, r_gas, cfg.operating.rpm, grid_steps(cfg), None) {
            Ok(c) => c.temperature[c.temperature.len() / 2 - 1],
            Err(_) => return charge,
        };
        if !(next.is_finite() && next > 0.0) {
            return charge;
        }
        let converged = (next - t_r).abs() <= 1e-9 * t_r;
        t_r = next;
        charge = cylinder::trapped_charge(&geom, &charge_inputs(cfg, t_r));
        if converged {
            break;
        }
    }
    charge
}

pub fn wiebe_params(cfg: &Config) -> WiebeParams {
    let c = &cfg.combustion;
    WiebeParams {
        burn_start: c.burn_start.si,
        burn_duration: c.burn_duration.si,
        a: c.wiebe_a,
        m: c.wiebe_m,
        wall_temperature: if c.wall_heat_transfer { Some(c.wall_temperature.si) } else { None },
        ivc: c.intake_valve_closing.si,
        evo: c.exhaust_valve_opening.si,
    }
}

/// Number of crank steps per 720° cycle.
pub fn grid_steps(cfg: &Config) -> usize {
    (720.0 / cfg.numerics.resolution_deg).round() as usize
}

/// The pressure model's inputs for this configuration.
pub fn pressure_inputs<'a>(cfg: &Config, trace: Option<&'a PressureTrace>, mass_loss: Option<&'a [f64]>) -> PressureInputs<'a> {
    let c = &cfg.combustion;
    PressureInputs {
        geometry: cylinder_geometry(cfg),
        charge: trapped_charge(cfg),
        gamma: c.gamma,
        r_gas: c.gas_constant.si,
        rpm: cfg.operating.rpm,
        steps: grid_steps(cfg),
        burn: wiebe_params(cfg),
        trace,
        mass_loss,
    }
}

/// The configured pressure model (validated configurations name a registered one).
pub fn pressure_model(cfg: &Config) -> Result<std::sync::Arc<dyn cylinder::PressureModel>, ConfigError> {
    cylinder::pressure_model(&cfg.combustion.pressure_model).map_err(|e| ConfigError::Invalid {
        path: "combustion.pressure_model".into(),
        value: format!("\"{}\"", cfg.combustion.pressure_model),
        requirement: e.to_string(),
    })
}

/// The cylinder gas over one cycle with the configured pressure model. `mass_loss` is the
/// flow into the ring pack per grid point (kg/s), for models that lose it.
pub fn cylinder_cycle(cfg: &Config, trace: Option<&PressureTrace>, mass_loss: Option<&[f64]>) -> Result<CylinderCycle, StudyError> {
    let model = pressure_model(cfg)?;
    let inputs = pressure_inputs(cfg, trace, mass_loss);
    Ok(model.cycle(&inputs).map_err(|e| match e {
        // name the configured trace file
        CylinderError::Trace { origin, line, message } if origin.is_empty() => {
            CylinderError::Trace { origin: cfg.combustion.pressure_trace.clone().unwrap_or_default(), line, message }
        }
        other => other,
    })?)
}
