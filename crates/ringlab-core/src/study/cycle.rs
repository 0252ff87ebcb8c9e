//! The cycle study (`ringlab cycle`): one engine cycle at one operating point, crank angle
//! by crank angle, with the ring pack coupled (gas network, ring lift, one film per ring).

use super::api::Study;
use super::per_ring::PerRing;
use crate::coupled::{solve_coupled, CoupledCycle, CoupledInputs};
use crate::cylinder::{PressureTrace, TrappedCharge};
use crate::engine;
use crate::engine_cycle::{peak_pressure, EngineCycle};
use crate::error::StudyError;
use crate::gaspack;
use crate::params::Config;
use crate::ringpack::{self, TemperatureSource};
use crate::thermal;
use ringlab_common::{Cell, Table};
use serde::Serialize;

/// The cycle study.
pub struct CycleStudy;

/// Options of the cycle study.
#[derive(Debug, Clone, Default)]
pub struct CycleOptions {
    /// A measured pressure trace, already read (for `pressure_model = "measured"`).
    pub trace: Option<PressureTrace>,
    /// Pack temperatures: the steady thermal network at the operating point (default) or
    /// the configured ones.
    pub temperatures: TemperatureSource,
}

/// What the cycle study computes.
#[derive(Debug, Clone)]
pub struct CycleOutput {
    pub cycle: CoupledCycle,
    /// `cycle.csv`.
    pub table: Table,
}

impl Study for CycleStudy {
    type Options = CycleOptions;
    type Output = CycleOutput;
    type Summary = CycleSummary;

    fn name(&self) -> &'static str {
        "cycle"
    }

    fn about(&self) -> &'static str {
        "one engine cycle at one operating point: kinematics, cylinder gas, ring-pack gas, films and friction"
    }

    fn default_options(&self) -> CycleOptions {
        CycleOptions::default()
    }

    fn run(&self, cfg: &Config, opts: &CycleOptions) -> Result<CycleOutput, StudyError> {
        let mut inputs = CoupledInputs::from_config(cfg);
        inputs.temps = thermal::pack_temperatures(cfg, opts.trace.as_ref(), opts.temperatures)?;
        let cycle = solve_coupled(cfg, opts.trace.as_ref(), &inputs)?;
        let table = cycle_table(cfg, &cycle);
        Ok(CycleOutput { cycle, table })
    }

    fn summary(&self, cfg: &Config, opts: &CycleOptions, out: &CycleOutput) -> CycleSummary {
        let mut s = CycleSummary::of(cfg, &out.cycle);
        s.temperatures = opts.temperatures.name().into();
        s
    }

    fn warnings(&self, out: &CycleOutput) -> Vec<String> {
        out.cycle.warnings.clone()
    }

    fn summary_template(&self, cfg: &Config, _opts: &CycleOptions) -> CycleSummary {
        let names: Vec<String> = cfg.rings.iter().map(|r| r.name.clone()).collect();
        let network: Vec<String> = gaspack::network_rings(cfg).map(|ks| ks.iter().filter_map(|&k| cfg.rings.get(k).map(|r| r.name.clone())).collect()).unwrap_or_default();
        // a model with a heat balance reports the wall heat (a measured trace has none)
        let wall = engine::pressure_model(cfg).map(|m| !m.needs_trace()).unwrap_or(true);
        CycleSummary {
            engine: EngineSummary { pressure_model: cfg.combustion.pressure_model.clone(), wall_heat_j: wall.then_some(0.0), ..Default::default() },
            rings: PerRing::template(&names),
            network: PerRing::template(&network),
            ..Default::default()
        }
    }
}

/// Headline numbers of the engine side of a cycle.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
pub struct EngineSummary {
    pub rpm: f64,
    pub throttle: f64,
    pub pressure_model: String,
    pub crank_resolution_deg: f64,
    pub peak_pressure_bar: f64,
    pub peak_pressure_crank_deg: f64,
    #[serde(rename = "indicated_work_J")]
    pub indicated_work_j: f64,
    #[serde(rename = "indicated_work_gross_J")]
    pub indicated_work_gross_j: f64,
    #[serde(rename = "pumping_work_J")]
    pub pumping_work_j: f64,
    pub imep_bar: f64,
    #[serde(rename = "indicated_torque_Nm")]
    pub indicated_torque_nm: f64,
    #[serde(rename = "indicated_power_kW")]
    pub indicated_power_kw: f64,
    pub indicated_efficiency: f64,
    pub trapped_mass_mg: f64,
    pub fuel_mass_mg: f64,
    pub manifold_pressure_bar: f64,
    /// Mixed temperature of the trapped charge at inlet closing.
    #[serde(rename = "trapped_temperature_K")]
    pub trapped_temperature_k: f64,
    pub residual_fraction: f64,
    #[serde(rename = "residual_temperature_K")]
    pub residual_temperature_k: f64,
    #[serde(rename = "heat_release_J")]
    pub heat_release_j: f64,
    /// Heat to the walls (models with a heat balance).
    #[serde(rename = "wall_heat_J", skip_serializing_if = "Option::is_none")]
    pub wall_heat_j: Option<f64>,
    #[serde(rename = "inertia_force_max_N")]
    pub inertia_force_max_n: f64,
    #[serde(rename = "side_thrust_max_N")]
    pub side_thrust_max_n: f64,
    pub piston_tilt_max_deg: f64,
    pub mean_piston_speed_m_per_s: f64,
}

impl EngineSummary {
    pub fn of(cfg: &Config, e: &EngineCycle, charge: &TrappedCharge) -> Self {
        let (imax, pmax) = peak_pressure(e);
        let vd = cfg.engine.displacement_m3();
        let w = e.gas.work_net;
        let max_abs = |v: &[f64]| v.iter().fold(0.0f64, |a, &b| a.max(b.abs()));
        EngineSummary {
            rpm: cfg.operating.rpm,
            throttle: cfg.operating.throttle,
            pressure_model: cfg.combustion.pressure_model.clone(),
            crank_resolution_deg: cfg.numerics.resolution_deg,
            peak_pressure_bar: pmax * 1e-5,
            peak_pressure_crank_deg: e.theta[imax].to_degrees(),
            indicated_work_j: w,
            indicated_work_gross_j: e.gas.work_gross,
            pumping_work_j: w - e.gas.work_gross,
            imep_bar: w / vd * 1e-5,
            indicated_torque_nm: w / (4.0 * std::f64::consts::PI),
            indicated_power_kw: w * cfg.operating.rpm / 120.0 * 1e-3,
            indicated_efficiency: e.gas.work_gross / charge.fuel_energy,
            trapped_mass_mg: charge.total_mass * 1e6,
            fuel_mass_mg: charge.fuel_mass * 1e6,
            manifold_pressure_bar: charge.p_intake * 1e-5,
            trapped_temperature_k: charge.t_trapped,
            residual_fraction: charge.residual_fraction(),
            residual_temperature_k: charge.residual_temperature,
            heat_release_j: charge.heat_release,
            wall_heat_j: e.gas.heat_wall.is_finite().then_some(e.gas.heat_wall),
            inertia_force_max_n: max_abs(&e.inertia_total),
            side_thrust_max_n: max_abs(&e.side_thrust),
            piston_tilt_max_deg: max_abs(&e.tilt).to_degrees(),
            mean_piston_speed_m_per_s: 2.0 * cfg.engine.stroke_m() * cfg.operating.rpm / 60.0,
        }
    }
}

/// One ring's film over the cycle (`{ring}_friction_power_W`, …).
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
pub struct RingFilmSummary {
    #[serde(rename = "friction_power_W")]
    pub friction_power_w: f64,
    pub h_min_min_um: f64,
    pub asperity_share_mean: f64,
    pub film_cycles: usize,
    /// The ring's temperature in this cycle.
    #[serde(rename = "temperature_C")]
    pub temperature_c: f64,
}

/// A compression ring in the gas network (`{ring}_flutter`, `{ring}_lift_max_um`).
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
pub struct NetworkRingSummary {
    /// Changes flank within a stroke.
    pub flutter: bool,
    pub lift_max_um: f64,
    /// Share of the cycle collapsed off the liner, largest radial displacement (0 without
    /// `gasflow.radial_collapse`).
    pub collapsed_fraction: f64,
    pub radial_max_um: f64,
}

/// The oil transport through the pack over the cycle (`oil.supply = "transport"`), whole
/// bore: mm³ per cycle.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
pub struct OilTransportSummary {
    pub oil_from_crankcase_mm3_per_cycle: f64,
    pub oil_to_crankcase_mm3_per_cycle: f64,
    /// Up-scraped by the top ring onto the top land (oil consumption).
    pub oil_to_combustion_mm3_per_cycle: f64,
    /// Drawn through ring edges the pack held no oil at (see docs/model/film-supply.md).
    pub oil_shortfall_mm3_per_cycle: f64,
    pub oil_balance_error: f64,
    pub oil_transport_cycles: usize,
    pub oil_transport_converged: bool,
    /// Starved film steps without a solution, solved with a flooded inlet.
    pub oil_flooded_steps: usize,
}

/// `summary.json` of `ringlab cycle`: the engine keys plus ring pack, films and blow-by.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
pub struct CycleSummary {
    #[serde(flatten)]
    pub engine: EngineSummary,
    #[serde(rename = "ring_friction_power_W")]
    pub ring_friction_power_w: f64,
    #[serde(rename = "ring_friction_work_J")]
    pub ring_friction_work_j: f64,
    pub ring_fmep_bar: f64,
    #[serde(flatten)]
    pub rings: PerRing<RingFilmSummary>,
    pub blowby_g_per_cycle: f64,
    #[serde(rename = "blowby_L_per_min")]
    pub blowby_l_per_min: f64,
    pub blowby_fraction_of_charge: f64,
    pub trapped_mass_loss_fraction: f64,
    #[serde(flatten)]
    pub network: PerRing<NetworkRingSummary>,
    pub gas_mass_balance_residual: f64,
    pub gap_separation_deg: f64,
    /// `flooded` or `transport`.
    pub oil_supply: String,
    #[serde(flatten, skip_serializing_if = "Option::is_none")]
    pub oil_transport: Option<OilTransportSummary>,
    /// Gas/film passes of the coupled cycle and the last relative land-pressure change.
    pub coupling_passes: usize,
    pub coupling_residual: f64,
    /// Where the pack temperatures came from: `network` or `configured`.
    pub temperatures: String,
    /// Ring-zone (groove) and liner temperatures of the cycle.
    #[serde(rename = "groove_temperature_C")]
    pub groove_temperature_c: f64,
    #[serde(rename = "liner_tdc_temperature_C")]
    pub liner_tdc_temperature_c: f64,
    #[serde(rename = "liner_bdc_temperature_C")]
    pub liner_bdc_temperature_c: f64,
}

impl CycleSummary {
    pub fn of(cfg: &Config, c: &CoupledCycle) -> Self {
        let charge = engine::trapped_charge(cfg);
        let vd = cfg.engine.displacement_m3();
        let w_rings = c.ring_friction_work_j();
        let rings = PerRing(
            c.films
                .iter()
                .enumerate()
                .map(|(k, f)| {
                    let share = f.cycle.steps.iter().map(|s| s.asperity_share).sum::<f64>() / f.cycle.steps.len().max(1) as f64;
                    let s = RingFilmSummary { friction_power_w: f.mean_power_w, h_min_min_um: f.cycle.h_min_min_m() * 1e6, asperity_share_mean: share, film_cycles: f.cycle.cycles, temperature_c: c.temps.ring(k) - 273.15 };
                    (ring_name(cfg, k), s)
                })
                .collect(),
        );
        let network = PerRing(
            gaspack::network_rings(cfg)
                .map(|ks| {
                    ks.iter()
                        .enumerate()
                        .map(|(slot, &k)| {
                            let flutter = if slot == 0 { c.gas.top_flutter } else { c.gas.second_flutter };
                            let lift = c.gas.steps.iter().map(|s| ringpack::ring_motion(s, slot).0).fold(0.0, f64::max);
                            let (collapsed_fraction, radial_max) = if slot == 0 { (c.gas.top_collapsed_fraction, c.gas.top_max_radial_m) } else { (c.gas.second_collapsed_fraction, c.gas.second_max_radial_m) };
                            (ring_name(cfg, k), NetworkRingSummary { flutter, lift_max_um: lift * 1e6, collapsed_fraction, radial_max_um: radial_max * 1e6 })
                        })
                        .collect()
                })
                .unwrap_or_default(),
        );
        let compression = cfg.rings.compression();
        let gap = |j: usize| compression.get(j).and_then(|&k| cfg.rings.get(k)).map_or(0.0, |r| r.gap_angle.si);
        CycleSummary {
            engine: EngineSummary::of(cfg, &c.engine, &charge),
            ring_friction_power_w: c.ring_friction_power_w(),
            ring_friction_work_j: w_rings,
            ring_fmep_bar: w_rings / vd * 1e-5,
            rings,
            blowby_g_per_cycle: c.gas.blowby_kg_per_cycle * 1e3,
            blowby_l_per_min: c.blowby_l_per_min(cfg),
            blowby_fraction_of_charge: c.gas.blowby_kg_per_cycle / charge.total_mass,
            trapped_mass_loss_fraction: c.gas.cylinder_loss_kg_per_cycle / charge.total_mass,
            network,
            gas_mass_balance_residual: c.gas.mass_balance_residual,
            temperatures: String::new(),
            groove_temperature_c: c.temps.piston_k - 273.15,
            liner_tdc_temperature_c: c.temps.liner_tdc_k - 273.15,
            liner_bdc_temperature_c: c.temps.liner_bdc_k - 273.15,
            gap_separation_deg: ringlab_gas::SecondLandPath::separation_rad(gap(0), gap(1)).to_degrees(),
            oil_supply: match cfg.oil.supply_mode() {
                crate::params::OilSupply::Flooded => "flooded".into(),
                crate::params::OilSupply::Transport => "transport".into(),
            },
            oil_transport: c.oil.as_ref().map(|o| {
                let mm3 = |m2: f64| crate::coupled::OilTransport::volume_m3(cfg, m2) * 1e9;
                let b = &o.budget;
                OilTransportSummary {
                    oil_from_crankcase_mm3_per_cycle: mm3(b.from_crankcase_m2),
                    oil_to_crankcase_mm3_per_cycle: mm3(b.to_crankcase_m2),
                    oil_to_combustion_mm3_per_cycle: mm3(b.to_combustion_m2),
                    oil_shortfall_mm3_per_cycle: mm3(b.shortfall_m2),
                    oil_balance_error: b.balance_error,
                    oil_transport_cycles: o.cycles,
                    oil_transport_converged: o.converged,
                    oil_flooded_steps: b.flooded_steps,
                }
            }),
            coupling_passes: c.coupling_passes,
            coupling_residual: c.coupling_residual,
        }
    }
}

fn ring_name(cfg: &Config, k: usize) -> String {
    cfg.rings.get(k).map(|r| r.name.clone()).unwrap_or_else(|| format!("ring{}", k + 1))
}

/// The per-crank-angle table of a coupled cycle (`cycle.csv`).
pub fn cycle_table(cfg: &Config, c: &CoupledCycle) -> Table {
    let e = &c.engine;
    let mut cols: Vec<String> = [
        "crank_deg",
        "piston_position_mm",
        "piston_velocity_m_per_s",
        "piston_acceleration_m_per_s2",
        "inertia_primary_N",
        "inertia_secondary_N",
        "inertia_total_N",
        "volume_cm3",
        "cylinder_pressure_bar",
        "gas_temperature_K",
        "burned_fraction",
        "conrod_angle_deg",
        "side_thrust_N",
        "piston_tilt_deg",
        "p_top_land_bar",
        "p_behind_top_bar",
        "p_second_land_bar",
        "p_behind_second_bar",
        "p_third_land_bar",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let network: Vec<String> = gaspack::network_rings(cfg).map(|ks| ks.iter().map(|&k| ring_name(cfg, k)).collect()).unwrap_or_default();
    for q in ["lift_um", "flank_force_N", "radial_um", "collapsed"] {
        for n in &network {
            cols.push(format!("{n}_{q}"));
        }
    }
    cols.push("blowby_g_per_s".into());
    for k in 0..c.films.len() {
        let r = ring_name(cfg, k);
        for q in ["h_min_um", "friction_N", "friction_power_W", "asperity_load_share", "film_left_um", "supply_um"] {
            cols.push(format!("{r}_{q}"));
        }
    }
    let mut table = Table::new(cols);
    for i in 0..e.theta.len() {
        let g = &c.gas.steps[i];
        let mut row: Vec<Cell> = vec![
            Cell::from(e.theta[i].to_degrees()),
            (e.position[i] * 1e3).into(),
            e.velocity[i].into(),
            e.acceleration[i].into(),
            e.inertia_primary[i].into(),
            e.inertia_secondary[i].into(),
            e.inertia_total[i].into(),
            (e.gas.volume[i] * 1e6).into(),
            (e.gas.pressure[i] * 1e-5).into(),
            e.gas.temperature[i].into(),
            e.gas.burned_fraction[i].into(),
            e.conrod_angle[i].to_degrees().into(),
            e.side_thrust[i].into(),
            e.tilt[i].to_degrees().into(),
            (g.p_top_land_pa * 1e-5).into(),
            (g.p_behind_top_pa * 1e-5).into(),
            (g.p_second_land_pa * 1e-5).into(),
            (g.p_behind_second_pa * 1e-5).into(),
            (g.p_third_land_pa * 1e-5).into(),
        ];
        for slot in 0..network.len() {
            row.push((ringpack::ring_motion(g, slot).0 * 1e6).into());
        }
        for slot in 0..network.len() {
            row.push(ringpack::ring_motion(g, slot).1.into());
        }
        for slot in 0..network.len() {
            row.push((ringpack::ring_radial(g, slot).0 * 1e6).into());
        }
        for slot in 0..network.len() {
            row.push(f64::from(u8::from(ringpack::ring_radial(g, slot).1)).into());
        }
        row.push((g.blowby_kg_s * 1e3).into());
        for f in &c.films {
            let s = &f.cycle.steps[i];
            row.push((s.h_min_m * 1e6).into());
            row.push(f.force_n[i].into());
            row.push(f.power_w[i].into());
            row.push(s.asperity_share.into());
            // the film left behind is outflow / |U|: undefined at the reversals
            let u = f.inputs[i].u_m_s.abs();
            row.push(if u > 0.05 { (s.film_left_m * 1e6).into() } else { f64::NAN.into() });
            // the inlet supply film the transport gave (empty when flooded)
            row.push(f.supply_m[i].map_or(f64::NAN, |h| h * 1e6).into());
        }
        table.push(row);
    }
    table
}
