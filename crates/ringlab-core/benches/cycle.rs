//! Speed of the engine cycle, the coupled ring-pack cycle and a whole running-in variant on
//! the ktm520 preset. Numbers and machine: docs/benchmarks.md.

use ringlab_core::study::runin;
use ringlab_core::{coupled, engine_cycle};
use ringlab_core::{presets, schedule::Schedule};

fn main() {
    divan::main();
}

/// Kinematics + Wiebe cylinder gas, 0.5° (1440 steps).
#[divan::bench]
fn engine_cycle_half_degree(b: divan::Bencher) {
    let cfg = presets::load("ktm520").expect("preset loads");
    b.bench(|| engine_cycle::engine_cycle(divan::black_box(&cfg), None, None).expect("cycle runs"));
}

/// One converged coupled cycle (gas network twice, one film per ring, cylinder mass loss) at 0.5°.
#[divan::bench(sample_count = 10)]
fn coupled_cycle_half_degree(b: divan::Bencher) {
    let cfg = presets::load("ktm520").expect("preset loads");
    let inp = coupled::CoupledInputs::from_config(&cfg);
    b.bench(|| coupled::solve_coupled(divan::black_box(&cfg), None, &inp).expect("cycle runs"));
}

/// One coupled cycle warm-started from a converged one at the same point (gas state, whole
/// film states, ring friction), as every wear update of a running-in after the first: at
/// 1°, 0.5° and 0.25°.
#[divan::bench(args = [1.0, 0.5, 0.25], sample_count = 5)]
fn coupled_cycle_warm(b: divan::Bencher, resolution_deg: f64) {
    let mut cfg = presets::load("ktm520").expect("preset loads");
    cfg.numerics.resolution_deg = resolution_deg;
    let cold = coupled::CoupledInputs::from_config(&cfg);
    let c = coupled::solve_coupled(&cfg, None, &cold).expect("cycle runs");
    let inp = coupled::CoupledInputs {
        gas_state: Some(c.gas.final_state),
        film_states: Some(c.films.iter().map(|f| f.cycle.final_state.clone()).collect()),
        friction_warm: c.friction_warm(&cfg),
        ..cold
    };
    b.bench(|| coupled::solve_coupled(divan::black_box(&cfg), None, &inp).expect("cycle runs"));
}

/// One variant of the 25-step, 50-minute ktm520 running-in schedule.
#[divan::bench(sample_count = 2, sample_size = 1)]
fn runin_one_variant(b: divan::Bencher) {
    let cfg = presets::load("ktm520").expect("preset loads");
    let sched = Schedule::builtin("ktm520").expect("schedule");
    let v = runin::Variant::parse("coated").expect("variant");
    b.bench(|| {
        let st = runin::initial_state(&cfg).expect("state");
        runin::run_variant(&cfg, &sched, v.clone(), st, &mut |_| std::ops::ControlFlow::Continue(()), &|_| {}).expect("runs")
    });
}
