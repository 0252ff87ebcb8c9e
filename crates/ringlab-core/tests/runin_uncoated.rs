//! The uncoated (Omega) ring through the whole built-in schedule. At step 24 (update 2) its top
//! ring's last-resort film step (Swift–Stieber after every mass-conserving attempt failed)
//! has a cavitation active set that cycles at a complementarity residual of a few 1e-6 –
//! 3e-5, above the main loop's 1e-6; the last resort accepts up to
//! `reynolds::LAST_RESORT_VIOLATION_MAX` and reports it (docs/film.md, "Fallbacks"). Without
//! that the four-variant study of docs/validation/runin.md stopped there.

use std::ops::ControlFlow;

use ringlab_core::presets;
use ringlab_core::schedule::Schedule;
use ringlab_core::study::runin::{initial_state, run_variant, Variant};

#[test]
fn the_uncoated_fixed_ring_runs_the_whole_schedule() {
    let cfg = presets::load("ktm520").unwrap();
    let v = Variant::parse("omega-fixed").unwrap();
    let st = initial_state(&cfg).unwrap();
    let out = run_variant(&cfg, &Schedule::builtin("ktm520").unwrap(), v, st, &mut |_| ControlFlow::Continue(()), &|_| {}).expect("the schedule runs to its end");
    assert_eq!(out.steps.len(), 25);
    // the accepted steps are said, with their residual
    let loose: Vec<&String> = out.warnings.iter().filter(|w| w.contains("was accepted at a complementarity residual")).collect();
    assert!(!loose.is_empty(), "{:?}", out.warnings);
}
