//! Running-in results against a stored reference (tests/data/runin_reference.csv): the
//! default study (ktm520 preset, its 25-step schedule, the coated variant with a free top
//! ring, as `ringlab run` without flags) and the uncoated variant with fixed rings on the
//! three-step example schedule. The solvers may be made faster or reordered; their results
//! must stay within what their own tolerances allow. The tolerances and their reasons:
//! docs/validation/convergence.md, "Running-in reference".
//!
//! Regenerate the reference after a deliberate change of the model or its inputs:
//!
//! ```sh
//! RINGLAB_REGEN_REFERENCE=1 cargo test --release -p ringlab-core --test runin_reference
//! ```

use ringlab_core::schedule::Schedule;
use ringlab_core::study::runin::{initial_state, run_variant, StepRow, Variant};
use ringlab_core::{presets, Config};
use std::ops::ControlFlow;
use std::path::PathBuf;

/// A compared column: name, how to read it from a step row, and its tolerance
/// |a − b| ≤ abs + rel·|ref|.
struct Column {
    name: &'static str,
    get: fn(&StepRow) -> f64,
    rel: f64,
    abs: f64,
}

/// The compared columns. Relative tolerances follow from the periodic tolerances the
/// cycles are converged to (film 1e-3, gas 1e-4, joint gas/film passes 1e-3 on land
/// pressures): a per-cycle quantity may move by a few times 1e-3 between two converged
/// solutions; wear integrates a contact load that depends exponentially on the film
/// thickness, so it gets a wider band. Rotation only by its drift, loosely (see the
/// docs page for why the angles themselves are not compared).
const COLUMNS: &[Column] = &[
    Column { name: "brake_torque_Nm", get: |r| r.brake_torque_nm, rel: 5e-3, abs: 0.05 },
    Column { name: "indicated_torque_Nm", get: |r| r.indicated_torque_nm, rel: 5e-3, abs: 0.05 },
    Column { name: "ring_friction_power_W", get: |r| r.ring_friction_power_w, rel: 1e-2, abs: 1.0 },
    Column { name: "top_boundary_share", get: |r| r.boundary_share[0], rel: 5e-2, abs: 1e-3 },
    Column { name: "second_boundary_share", get: |r| r.boundary_share[1], rel: 5e-2, abs: 1e-3 },
    Column { name: "oil_boundary_share", get: |r| r.boundary_share[2], rel: 5e-2, abs: 1e-3 },
    Column { name: "top_h_min_um", get: |r| r.top_h_min_um, rel: 1e-2, abs: 1e-3 },
    Column { name: "top_wear_um", get: |r| r.top_wear_um, rel: 3e-2, abs: 1e-5 },
    Column { name: "second_wear_um", get: |r| r.second_wear_um, rel: 3e-2, abs: 1e-5 },
    Column { name: "liner_wear_um", get: |r| r.liner_wear_um, rel: 3e-2, abs: 1e-6 },
    Column { name: "top_sigma_um", get: |r| r.top_sigma_um, rel: 1e-3, abs: 1e-4 },
    Column { name: "blowby_L_per_min", get: |r| r.blowby_l_per_min, rel: 1e-2, abs: 0.01 },
    Column { name: "coolant_degC", get: |r| r.coolant_degc, rel: 0.0, abs: 0.2 },
    Column { name: "top_ring_degC", get: |r| r.top_ring_degc, rel: 0.0, abs: 0.5 },
    Column { name: "top_drift_rad_per_cycle", get: |r| r.top_drift_rad_per_cycle, rel: 0.5, abs: 2e-4 },
];

struct Case {
    variant: &'static str,
    schedule: fn() -> Schedule,
}

fn short() -> Schedule {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/short_schedule.toml")).expect("example schedule");
    Schedule::from_toml_str(&text, "examples/short_schedule.toml").expect("schedule parses")
}

fn builtin() -> Schedule {
    Schedule::builtin("ktm520").expect("builtin schedule")
}

const CASES: &[Case] = &[Case { variant: "coated-free", schedule: builtin }, Case { variant: "uncoated-fixed", schedule: short }];

fn reference_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/runin_reference.csv")
}

fn run(cfg: &Config, case: &Case) -> Vec<StepRow> {
    let st = initial_state(cfg).expect("initial state");
    let v = Variant::parse(case.variant).expect("variant");
    run_variant(cfg, &(case.schedule)(), v, st, &mut |_| ControlFlow::Continue(()), &|_| {}).expect("variant runs").steps
}

fn write_reference(rows: &[(&str, Vec<StepRow>)]) {
    let mut s = String::from("variant,step");
    for c in COLUMNS {
        s.push(',');
        s.push_str(c.name);
    }
    s.push('\n');
    for (v, steps) in rows {
        for r in steps {
            s.push_str(&format!("{v},{}", r.step));
            for c in COLUMNS {
                s.push_str(&format!(",{:e}", (c.get)(r)));
            }
            s.push('\n');
        }
    }
    std::fs::create_dir_all(reference_path().parent().unwrap()).unwrap();
    std::fs::write(reference_path(), s).unwrap();
}

/// (variant, step) → values, in the file's column order.
fn read_reference() -> Vec<(String, usize, Vec<(String, f64)>)> {
    let text = std::fs::read_to_string(reference_path()).expect("reference file: regenerate with RINGLAB_REGEN_REFERENCE=1");
    let mut lines = text.lines();
    let header: Vec<String> = lines.next().expect("header").split(',').map(str::to_owned).collect();
    lines
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            let vals = header[2..].iter().zip(&f[2..]).map(|(h, x)| (h.clone(), x.parse::<f64>().expect("number"))).collect();
            (f[0].to_owned(), f[1].parse().expect("step"), vals)
        })
        .collect()
}

#[test]
fn running_in_matches_the_stored_reference() {
    let cfg = presets::load("ktm520").expect("preset");
    let results: Vec<(&str, Vec<StepRow>)> = CASES.iter().map(|c| (c.variant, run(&cfg, c))).collect();
    if std::env::var_os("RINGLAB_REGEN_REFERENCE").is_some() {
        write_reference(&results);
        eprintln!("wrote {}", reference_path().display());
        return;
    }
    let reference = read_reference();
    let mut failures = Vec::new();
    let mut compared = 0;
    // largest |Δ|/tolerance per column (printed with --nocapture)
    let mut worst = vec![0.0f64; COLUMNS.len()];
    for (variant, step, vals) in &reference {
        let rows = &results.iter().find(|(v, _)| v == variant).unwrap_or_else(|| panic!("variant {variant} not run")).1;
        let row = rows.iter().find(|r| r.step == *step).unwrap_or_else(|| panic!("{variant}: step {step} missing"));
        for (name, want) in vals {
            let ci = COLUMNS.iter().position(|c| c.name == name).unwrap_or_else(|| panic!("unknown column {name}"));
            let col = &COLUMNS[ci];
            let got = (col.get)(row);
            let tol = col.abs + col.rel * want.abs();
            worst[ci] = worst[ci].max((got - want).abs() / tol);
            compared += 1;
            if !((got - want).abs() <= tol) {
                failures.push(format!("{variant} step {step} {name}: {got:e} vs reference {want:e} (tolerance {tol:e})"));
            }
        }
    }
    for (c, w) in COLUMNS.iter().zip(&worst) {
        eprintln!("{:<24} largest |difference| / tolerance = {w:.3}", c.name);
    }
    let n_ref: usize = reference.len();
    let n_run: usize = results.iter().map(|(_, r)| r.len()).sum();
    assert_eq!(n_ref, n_run, "the reference has {n_ref} steps, the run {n_run}");
    assert!(compared > 0);
    assert!(failures.is_empty(), "{} of {compared} values outside tolerance:\n{}", failures.len(), failures.join("\n"));
}
