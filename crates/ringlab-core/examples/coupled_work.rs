//! Work counts and time of coupled cycles on the ktm520 preset: a cold cycle, then the
//! same cycle warm-started from the first (as a running-in wear update starts from the last
//! one). For the cost notes in docs/benchmarks.md.
//!
//!   cargo run --release -p ringlab-core --example coupled_work -- [resolution_deg]

use ringlab_core::coupled::{solve_coupled, CoupledCycle, CoupledInputs};
use ringlab_core::presets;
use std::time::Instant;

fn report(label: &str, c: &CoupledCycle, secs: f64) {
    println!("{label}: {:.1} ms, {} gas/film passes, gas {} cycles {} steps {} evaluations", secs * 1e3, c.coupling_passes, c.gas.cycles, c.gas.stats.steps, c.gas.stats.residual_evaluations);
    for (k, f) in c.films.iter().enumerate() {
        let w = &f.cycle.work;
        println!("  ring {k}: {} cycles, {} steps, {} Reynolds solves, {} linear solves", f.cycle.cycles, w.steps, w.reynolds_solves, w.linear_solves);
    }
}

fn main() {
    let res: f64 = std::env::args().nth(1).map_or(0.5, |s| s.parse().expect("resolution in degrees"));
    let mut cfg = presets::load("ktm520").expect("preset loads");
    cfg.numerics.resolution_deg = res;
    let inp = CoupledInputs::from_config(&cfg);
    let t = Instant::now();
    let cold = solve_coupled(&cfg, None, &inp).expect("cycle runs");
    report("cold", &cold, t.elapsed().as_secs_f64());
    let mut warm = inp.clone();
    warm.gas_state = Some(cold.gas.final_state);
    warm.film_states = Some(cold.films.iter().map(|f| f.cycle.final_state.clone()).collect());
    warm.friction_warm = cold.friction_warm(&cfg);
    let t = Instant::now();
    let again = solve_coupled(&cfg, None, &warm).expect("cycle runs");
    report("warm", &again, t.elapsed().as_secs_f64());
}
