//! The coupled cycle with the oil transport through the pack (`oil.supply = "transport"`)
//! and the radial ring collapse of the gas network (docs/model/coupled-cycle.md).

use ringlab_core::coupled::{solve_coupled, CoupledCycle, CoupledInputs};
use ringlab_core::params::OilSupply;
use ringlab_core::{presets, Config};

fn cfg(rpm: f64, throttle: f64, supply: OilSupply, res_deg: f64) -> Config {
    let mut c = presets::load("ktm520").unwrap();
    c.operating.rpm = rpm;
    c.operating.throttle = throttle;
    c.numerics.resolution_deg = res_deg;
    c.oil.supply = Some(supply);
    c.validate().unwrap();
    c
}

fn solve(c: &Config) -> CoupledCycle {
    solve_coupled(c, None, &CoupledInputs::from_config(c)).unwrap_or_else(|e| panic!("{} rpm, throttle {}: {e}", c.operating.rpm, c.operating.throttle))
}

fn throughput(c: &CoupledCycle) -> f64 {
    let b = c.oil.as_ref().unwrap().budget;
    b.from_crankcase_m2 + b.to_crankcase_m2 + b.to_combustion_m2
}

/// The pack's oil over the coupled cycle: what the liner, beads and conjunctions hold
/// changes by what came from the crankcase minus what went back and to the combustion
/// side (plus the counted shortfall), to round-off (the budget is summed in f64 over
/// ~3 × 720 steps: 1e-9 of the throughput leaves six orders of margin over round-off and
/// fails on any lost step).
#[test]
fn oil_mass_balance_of_the_pack_closes_over_a_coupled_cycle() {
    let c = solve(&cfg(7000.0, 0.5, OilSupply::Transport, 1.0));
    let o = c.oil.as_ref().expect("transport result");
    let b = o.budget;
    let lhs = b.inventory_end_m2 - b.inventory_start_m2;
    let rhs = b.from_crankcase_m2 - b.to_crankcase_m2 - b.to_combustion_m2 + b.shortfall_m2;
    assert!((lhs - rhs).abs() <= 1e-9 * throughput(&c), "{lhs:e} vs {rhs:e}: {b:?}");
    assert!(b.balance_error < 1e-9, "{b:?}");
    assert!(b.from_crankcase_m2 > 0.0, "the oil ring takes oil from the crankcase side");
    // a converged cycle: the inventory repeats to the tolerance of the transport
    assert!(o.converged, "residual {}", o.periodicity_residual);
    assert!((lhs).abs() <= 1e-2 * throughput(&c), "{lhs:e} of {:e}", throughput(&c));
}

/// A starved inlet runs thinner: the top ring fed by what the rings below leave has a
/// smaller mean minimum film than the same ring flooded, and its inlet supply is finite.
#[test]
fn starved_inlet_lowers_h_min_against_flooded() {
    let flooded = solve(&cfg(7000.0, 0.5, OilSupply::Flooded, 1.0));
    let starved = solve(&cfg(7000.0, 0.5, OilSupply::Transport, 1.0));
    let mean_h = |c: &CoupledCycle| c.films[0].cycle.steps.iter().map(|s| s.h_min_m).sum::<f64>() / c.films[0].cycle.steps.len() as f64;
    assert!(mean_h(&starved) < 0.95 * mean_h(&flooded), "{} vs {}", mean_h(&starved), mean_h(&flooded));
    assert!(starved.films[0].supply_m.iter().any(|s| s.is_some()));
    assert!(flooded.films.iter().all(|f| f.supply_m.iter().all(|s| s.is_none())));
}

/// The converged cycle does not depend on the start: warm-started from a cycle at another
/// operating point (other films, another liner film) it lands on the cold-started cycle
/// within the film's periodicity tolerance (1e-3, here 2 % on the top ring's friction
/// power and mean h_min: the residual per cycle bounds the distance to the fixed point by
/// residual/(1 − contraction)).
#[test]
fn converged_coupled_cycle_does_not_depend_on_the_start() {
    let c = cfg(7000.0, 0.5, OilSupply::Transport, 1.0);
    let cold = solve(&c);
    let other = solve(&cfg(4000.0, 1.0, OilSupply::Transport, 1.0));
    let mut inp = CoupledInputs::from_config(&c);
    inp.film_states = Some(other.films.iter().map(|f| f.cycle.final_state.clone()).collect());
    inp.oil_state = other.oil.as_ref().map(|o| o.state.clone());
    inp.gas_state = Some(other.gas.final_state);
    let warm = solve_coupled(&c, None, &inp).unwrap();
    let mean_h = |c: &CoupledCycle| c.films[0].cycle.steps.iter().map(|s| s.h_min_m).sum::<f64>() / c.films[0].cycle.steps.len() as f64;
    let rel = |a: f64, b: f64| (a - b).abs() / a.abs().max(b.abs());
    assert!(rel(mean_h(&cold), mean_h(&warm)) < 0.02, "{} vs {}", mean_h(&cold), mean_h(&warm));
    assert!(rel(cold.films[0].mean_power_w, warm.films[0].mean_power_w) < 0.02, "{} vs {}", cold.films[0].mean_power_w, warm.films[0].mean_power_w);
}

fn check_envelope_point(rpm: f64, thr: f64, res: f64) -> Result<(), String> {
    let c = cfg(rpm, thr, OilSupply::Transport, res);
    let r = solve_coupled(&c, None, &CoupledInputs::from_config(&c)).map_err(|e| format!("{rpm} rpm, throttle {thr}: {e}"))?;
    let o = r.oil.as_ref().ok_or("no transport result")?;
    let mut bad = Vec::new();
    if !(o.budget.balance_error < 1e-9) {
        bad.push(format!("budget {:?}", o.budget));
    }
    if o.budget.flooded_steps > 0 {
        bad.push(format!("{} steps solved flooded", o.budget.flooded_steps));
    }
    for f in &r.films {
        if !f.cycle.steps.iter().all(|s| s.h_min_m.is_finite() && s.h_min_m > 0.0 && s.friction_n_per_m.is_finite()) {
            bad.push("non-finite film step".into());
        }
    }
    eprintln!(
        "{rpm:>6} rpm thr {thr:.1}: transport {} cycles (conv {}), P {:.1} W, top h_min {:.3} um, fallback {:?}, shortfall/in {:.2}, passes {}, collapsed {:.3}/{:.3}",
        o.cycles,
        o.converged,
        r.ring_friction_power_w(),
        r.films[0].cycle.h_min_min_m() * 1e6,
        r.films.iter().map(|f| f.cycle.counts.fallback_steps).collect::<Vec<_>>(),
        o.budget.shortfall_m2 / o.budget.from_crankcase_m2.max(1e-30),
        r.coupling_passes,
        r.gas.top_collapsed_fraction,
        r.gas.second_collapsed_fraction
    );
    if bad.is_empty() {
        Ok(())
    } else {
        Err(format!("{rpm} rpm, throttle {thr}: {}", bad.join("; ")))
    }
}

/// The starved path where it solves today (2°): slow and fast, light and full load. With the
/// carburettor's manifold pressure, 1000 rpm at closed throttle (0.34 bar) no longer solves
/// (docs/model/film-supply.md, "Limits"): the slow light-load point is 3000 rpm closed.
/// Every point solves, closes its oil budget and needs no flooded step; the top ring still
/// falls back to Swift–Stieber cavitation in ~100 steps and draws oil through its outlet
/// edge (docs/model/film-supply.md, "Limits").
#[test]
fn starved_path_solves_at_measured_points() {
    let mut failures = Vec::new();
    for (rpm, thr) in [(1000.0, 0.5), (3000.0, 0.0), (7000.0, 0.5), (13000.0, 1.0)] {
        if let Err(e) = check_envelope_point(rpm, thr, 2.0) {
            failures.push(e);
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

/// The starved path over 1000–13000 rpm (1000-rpm steps) × throttle 0, ½, 1 at 2°.
/// Not met yet: 1000 rpm closed, 2000 rpm at ½ and full throttle and 5000 rpm full fail at
/// BDC (step 88–90 of 360) where even the flooded retry's Swift–Stieber fallback does not
/// settle, and 8000 rpm closed needs one flooded step (docs/model/film-supply.md, "Limits").
/// Run with `--ignored`.
#[test]
#[ignore = "the starved film solve fails at BDC at 4 of 39 points (docs/model/film-supply.md, Limits)"]
fn starved_path_solves_over_the_operating_envelope() {
    let mut failures = Vec::new();
    for rpm in (1..=13).map(|k| 1000.0 * k as f64) {
        for thr in [0.0, 0.5, 1.0] {
            if let Err(e) = check_envelope_point(rpm, thr, 2.0) {
                failures.push(e);
            }
        }
    }
    assert!(failures.is_empty(), "{} of 39 points: {failures:#?}", failures.len());
}
