//! The conform study on a configuration: the preset's rings conform, a distortion order
//! above its limit opens light gaps whose leak area reaches the gas network, the hot state
//! is the gas network's hot state, the distortion file is read and inlined.

mod common;

use common::{preset, with_orders, SECOND, TOP};
use ringlab_core::conformability::{config_distortion, inline_distortion_file, leak_area_m2};
use ringlab_core::open_conform::{light_gap_leak_area, light_gap_leak_area_at};
use ringlab_core::gaspack;
use ringlab_core::ringpack::{self, PackTemperatures, TemperatureSource};
use ringlab_core::study::conform::{run_conform_study, ConformOptions};
use ringlab_ring::conform::TemperatureState;

use std::f64::consts::PI;
use std::path::PathBuf;

/// Thin-ring limit by hand for the top ring of the preset (rectangle 3.5 × 1 mm, F_t 8 N,
/// bore 95 mm, the coated section's effective modulus, ≈ 176 GPa for 0.16 mm of MoS₂ on
/// EN-GJL-250, whose bilayer formula has its own hand-value test in ringlab-ring):
/// u_n = q r_m⁴/(E I (n²−1)²), q = p_e b + p_back b = 2F_t/d + p_back b.
fn top_limit_by_hand(n: usize, p_back_pa: f64) -> f64 {
    let c = preset();
    let e = ringlab_core::face_layer::section_modulus(&c, c.rings.iter().nth(TOP).unwrap()).unwrap();
    assert!(e > 170e9 && e < 184e9, "{e}");
    let (a, b, d, ft) = (3.5e-3, 1e-3, 95e-3, 8.0);
    let i = b * a * a * a / 12.0;
    let rm = (d - a) / 2.0;
    let q = 2.0 * ft / d + p_back_pa * b;
    let nn = (n * n - 1) as f64;
    q * rm.powi(4) / (e * i * nn * nn)
}

#[test]
fn preset_conforms_cold_and_reports_its_orders() {
    let c = preset();
    let r = run_conform_study(&c, &ConformOptions::default()).unwrap();
    let s = &r.summary;
    assert_eq!(s.temperature_state, TemperatureState::Cold);
    let want = [(2, 12.0, 0.0), (3, 3.5, 20.0), (4, 3.5, 0.0)];
    assert_eq!(s.orders.len(), want.len(), "{:?}", s.orders);
    for (o, (n, um, deg)) in s.orders.iter().zip(want) {
        assert_eq!(o.order, n);
        assert!((o.amplitude_um - um).abs() < 1e-9 && (o.phase_deg - deg).abs() < 1e-9, "{o:?}");
        // limit by hand; 1e-9 relative: same closed form, only rounding differs
        let lim = top_limit_by_hand(n, 0.0) * 1e6;
        assert!((o.limit_um.unwrap() - lim).abs() < 1e-9 * lim, "order {n}: {:?} vs {lim}", o.limit_um);
        assert!(o.conforms);
    }
    assert_eq!(s.contact_fraction, 1.0);
    assert_eq!(s.max_light_gap_um, 0.0);
    assert!((s.tangential_force_n - 8.0).abs() < 1e-12);
    assert!((s.hot_end_gap_mm - 0.25).abs() < 1e-12, "cold gap is the assembly gap");
    assert!((s.hot_axial_clearance_mm.unwrap() - 0.05).abs() < 1e-9);
    // the MoS2 coating is stress-free at assembly temperature
    assert_eq!(s.coating_mismatch_stress_mpa, 0.0);
    // the second ring (6 N on a 1.2 mm section: 0.625 × the top ring's limits at one
    // modulus) conforms in orders 2 and 3, but order 4 (≈ 3.3 µm limit) is above its limit:
    // light gaps
    let r2 = run_conform_study(&c, &ConformOptions { ring: "second".into(), ..Default::default() }).unwrap();
    for o in &r2.summary.orders {
        assert_eq!(o.conforms, o.amplitude_um <= o.limit_um.unwrap(), "{o:?}");
        assert_eq!(o.conforms, o.order != 4, "{o:?}");
    }
    assert!(r2.summary.contact_fraction < 1.0, "{}", r2.summary.contact_fraction);
    // the open ring the gas network sees lifts next to its ends: a small leak (open_conform.rs)
    let t = PackTemperatures::from_config(&c);
    for k in [TOP, SECOND] {
        let a = light_gap_leak_area(&c, k, &t).unwrap();
        // below the top ring's end-gap area (0.06 mm²), but not zero
        assert!(a > 0.0 && a < 6e-8, "ring {k}: {a}");
    }
}

#[test]
fn order_above_its_limit_gives_light_gaps_and_a_leak_area() {
    // order 4 at 20 um: four times its thin-ring limit (≈ 5 um)
    let lim4 = top_limit_by_hand(4, 0.0);
    let text = "# synthetic\norder,amplitude_um,phase_deg\n4,20,0\n";
    let opts = ConformOptions { distortion_csv: Some((text.into(), PathBuf::from("d.csv"))), ..Default::default() };
    let c = preset();
    let r = run_conform_study(&c, &opts).unwrap();
    let s = &r.summary;
    assert!(!s.orders[0].conforms && (s.orders[0].limit_um.unwrap() - lim4 * 1e6).abs() < 1e-9 * lim4 * 1e6);
    assert!(s.contact_fraction < 1.0 && s.contact_fraction > 0.0, "{}", s.contact_fraction);
    assert!(s.max_light_gap_um > 0.0);
    let area = leak_area_m2(&r, c.engine.bore.si);
    assert!(area > 0.0);

    // the same distortion in the configuration: the hot leak area reaches the gas network
    let cd = with_orders(preset(), &[(4, 20.0, 0.0)]);
    let t = PackTemperatures::from_config(&cd);
    let hot = light_gap_leak_area(&cd, TOP, &t).unwrap();
    assert!(hot > 0.0);
    let pack = gaspack::gas_pack(&cd, &t, &[0.0, PI, 0.0]).unwrap();
    assert_eq!(pack.top.face_leak_area_m2, hot);
    assert_eq!(pack.second.face_leak_area_m2, light_gap_leak_area(&cd, SECOND, &t).unwrap());
    assert!(pack.second.face_leak_area_m2 > 0.0, "the second ring's order-4 limit is lower still");
    let round = gaspack::gas_pack(&with_orders(preset(), &[]), &t, &[0.0, PI, 0.0]).unwrap();
    assert_eq!(round.top.face_leak_area_m2, 0.0);
}

/// Far above its limit the ring hardly bends: it touches the n narrowest points and the gap
/// is the bore's own shape, u(1 + cos nφ), whose area is 2π r u. The ring's bending is of the
/// order of the limit, so the area falls short by a few u_lim/u.
#[test]
fn leak_area_tends_to_the_bore_shape_far_above_the_limit() {
    let lim4 = top_limit_by_hand(4, 0.0);
    let u = 50.0 * lim4;
    let c = with_orders(preset(), &[(4, u * 1e6, 0.0)]);
    let r = run_conform_study(&c, &ConformOptions::default()).unwrap();
    let ratio = leak_area_m2(&r, c.engine.bore.si) / (2.0 * PI * 0.5 * c.engine.bore.si * u);
    assert!(ratio < 1.0 && ratio > 1.0 - 3.0 * lim4 / u, "ratio {ratio}");
    // and the area grows with the amplitude
    let c2 = with_orders(preset(), &[(4, 2.0 * lim4 * 1e6, 0.0)]);
    let a2 = leak_area_m2(&run_conform_study(&c2, &ConformOptions::default()).unwrap(), c.engine.bore.si);
    assert!(a2 > 0.0 && a2 < leak_area_m2(&r, c.engine.bore.si));
}

#[test]
fn gas_behind_the_ring_raises_the_limit() {
    // q grows from p_e b to (p_e + p_back) b: 10 bar makes the 20 um order 4 conform
    let c = with_orders(preset(), &[(4, 20.0, 0.0)]);
    let opts = ConformOptions { p_back_pa: Some(10e5), ..Default::default() };
    let r = run_conform_study(&c, &opts).unwrap();
    let o = &r.summary.orders[0];
    assert!((o.limit_um.unwrap() - top_limit_by_hand(4, 10e5) * 1e6).abs() < 1e-9 * o.limit_um.unwrap());
    assert!(o.conforms && r.summary.contact_fraction == 1.0);
    let bad = ConformOptions { p_back_pa: Some(-1.0), ..Default::default() };
    let e = run_conform_study(&c, &bad).unwrap_err().to_string();
    assert!(e.contains("p_back") && e.contains(">= 0"), "{e}");
    assert!(run_conform_study(&c, &ConformOptions { p_back_pa: Some(f64::NAN), ..Default::default() }).is_err());
    // the same for the gas network's leak area
    let t = PackTemperatures::from_config(&c);
    let (a0, a1, a10) = (light_gap_leak_area_at(&c, TOP, &t, 0.0).unwrap(), light_gap_leak_area_at(&c, TOP, &t, 1e5).unwrap(), light_gap_leak_area_at(&c, TOP, &t, 10e5).unwrap());
    // (the open ring: 10 bar leaves only the gaps next to the ends, under 2 % of the area)
    assert!(a0 == light_gap_leak_area(&c, TOP, &t).unwrap() && a0 > a1 && a1 > a10 && a10 < 0.02 * a0, "{a0} {a1} {a10}");
}

#[test]
fn hot_state_is_the_gas_networks_hot_state() {
    let c = preset();
    let cold = run_conform_study(&c, &ConformOptions::default()).unwrap().summary;
    let configured = ConformOptions { state: TemperatureState::Hot, temperatures: TemperatureSource::Configured, ..Default::default() };
    let hot = run_conform_study(&c, &configured).unwrap().summary;
    let t = PackTemperatures::from_config(&c);
    let top = c.rings.named("top").unwrap();
    let want = ringpack::hot_end_gap(&c, top, t.ring(TOP), &t).unwrap() * 1e3;
    assert!((hot.hot_end_gap_mm - want).abs() < 1e-12, "{} vs {want}", hot.hot_end_gap_mm);
    // the aluminium bore (21.5e-6/K) outgrows the iron ring (11e-6/K): the gap opens, by
    // π d (α_b ΔT_b − α_r ΔT_r) = π·95 mm·(21.5e-6·105 − 11e-6·200) ≈ 0.017 mm
    let by_hand = 0.25 + PI * 95.0 * (21.5e-6 * (t.liner_mean_k() - 293.15) - 11e-6 * (t.ring(TOP) - 293.15));
    assert!((hot.hot_end_gap_mm - by_hand).abs() < 1e-9, "{} vs {by_hand}", hot.hot_end_gap_mm);
    assert!(hot.hot_end_gap_mm != cold.hot_end_gap_mm);
    assert!(hot.tangential_force_n != cold.tangential_force_n);
    let groove = ringpack::hot_groove_height(&c, top, t.ring(TOP), &t).unwrap();
    assert!((hot.hot_axial_clearance_mm.unwrap() * 1e-3 - (groove - top.axial_height.si)).abs() < 1e-12);
    // the MoS2 coating expands more than the iron when hot: compressed
    assert!(hot.coating_mismatch_stress_mpa < 0.0);
}

#[test]
fn distortion_file_is_inlined_for_the_cycle_models() {
    let d = tempfile::tempdir().unwrap();
    // a measured table: order 3 of 5 um at 10 deg plus 2 um uniform, every 5 deg
    let mut text = String::from("angle_deg,deviation_um\n");
    for k in 0..72 {
        let phi = (5.0 * k as f64).to_radians();
        text += &format!("{},{}\n", 5 * k, 2.0 + 5.0 * (3.0 * (phi - 10f64.to_radians())).cos());
    }
    std::fs::write(d.path().join("bore.csv"), text).unwrap();
    let mut c = preset();
    c.liner.bore_distortion_file = Some("bore.csv".into());
    // the models read no files: a clear error until the file is inlined
    let e = gaspack::gas_pack(&c, &PackTemperatures::from_config(&c), &[0.0, PI, 0.0]).unwrap_err().to_string();
    assert!(e.contains("liner.bore_distortion_file") && e.contains("inline_distortion_file"), "{e}");
    assert!(config_distortion(&c).is_err());
    let notes = inline_distortion_file(&mut c, d.path()).unwrap();
    assert!(notes.iter().any(|n| n.contains("replaced")), "the preset's orders are replaced: {notes:?}");
    assert!(c.liner.bore_distortion_file.is_none());
    // the DFT recovers the order (1e-12 m: rounding of 72-point sums); the uniform part is dropped
    assert_eq!(c.liner.bore_distortion.len(), 1, "{:?}", c.liner.bore_distortion);
    let o = &c.liner.bore_distortion[0];
    assert_eq!(o.order, 3);
    assert!((o.amplitude.si - 5e-6).abs() < 1e-12 && (o.phase.si - 10f64.to_radians()).abs() < 1e-9, "{o:?}");
    assert!(gaspack::gas_pack(&c, &PackTemperatures::from_config(&c), &[0.0, PI, 0.0]).is_ok());
    // a missing file is named
    let mut m = preset();
    m.liner.bore_distortion_file = Some("nope.csv".into());
    let e = inline_distortion_file(&mut m, d.path()).unwrap_err().to_string();
    assert!(e.contains("nope.csv"), "{e}");
}

/// The leak area reaches the coupled cycle: an order at twice its limit raises blow-by.
#[test]
fn light_gaps_raise_blowby() {
    use ringlab_core::coupled::{solve_coupled, CoupledInputs};
    let blowby = |amp_um: f64| {
        let mut c = with_orders(preset(), &[(4, amp_um, 0.0)]);
        c.numerics.resolution_deg = 1.0;
        solve_coupled(&c, None, &CoupledInputs::from_config(&c)).unwrap().gas.blowby_kg_per_cycle
    };
    let round = blowby(0.0);
    // 2 um conforms away from the gap (limit ≈ 5 um): only the open ring's tip gaps leak
    let small = blowby(2.0);
    assert!(small >= round && small < 1.05 * round, "{small} vs {round}");
    let leaky = blowby(10.0);
    assert!(leaky > 1.5 * round, "{leaky} vs {round}");
}

#[test]
fn the_hot_state_defaults_to_the_thermal_networks_temperatures() {
    let c = preset();
    let hot = run_conform_study(&c, &ConformOptions { state: TemperatureState::Hot, ..Default::default() }).unwrap().summary;
    let (t, _) = ringlab_core::thermal::steady_pack_temperatures(&c, None).unwrap();
    let top = c.rings.named("top").unwrap();
    let want = ringpack::hot_end_gap(&c, top, t.ring(TOP), &t).unwrap() * 1e3;
    assert!((hot.hot_end_gap_mm - want).abs() < 1e-12, "{} vs {want}", hot.hot_end_gap_mm);
    // the network's ring is not the configured one: the source matters
    let configured = PackTemperatures::from_config(&c);
    assert!((t.ring(TOP) - configured.ring(TOP)).abs() > 1.0, "network {} K, configured {} K", t.ring(TOP), configured.ring(TOP));
}

#[test]
fn the_whole_study_reports_the_temperatures_it_solved_at() {
    use ringlab_core::study::conform::ConformStudy;
    use ringlab_core::study::Study;
    let c = preset();
    let study = ConformStudy;
    for (opts, name) in [
        (ConformOptions { state: TemperatureState::Hot, ..Default::default() }, "network"),
        (ConformOptions { state: TemperatureState::Hot, temperatures: TemperatureSource::Configured, ..Default::default() }, "configured"),
        (ConformOptions::default(), "cold"),
    ] {
        let out = study.run(&c, &opts).unwrap();
        let s = study.summary(&c, &opts, &out);
        assert_eq!(s.temperatures, name);
        let t = match name {
            "network" => Some(ringlab_core::thermal::steady_pack_temperatures(&c, None).unwrap().0),
            "configured" => Some(PackTemperatures::from_config(&c)),
            _ => None,
        };
        let ring_c = t.as_ref().map_or(20.0, |t| t.ring(TOP) - 273.15);
        let bore_c = t.as_ref().map_or(20.0, |t| t.liner_mean_k() - 273.15);
        assert!((s.ring_temperature_c - ring_c).abs() < 1e-9, "{name}: ring {} vs {ring_c}", s.ring_temperature_c);
        assert!((s.bore_temperature_c - bore_c).abs() < 1e-9, "{name}: bore {} vs {bore_c}", s.bore_temperature_c);
    }
}

#[test]
fn the_thermal_distortion_follows_the_bore_temperature() {
    use ringlab_core::params::ThermalDistortionOrder;
    use ringlab_common::Qty;
    use ringlab_core::study::conform::ConformStudy;
    use ringlab_core::study::Study;
    // 0.05 µm/K of order 4 alone, against the same order configured directly at the hot
    // state's amplitude: the hot solves agree; cold there is no thermal part at all
    let mut thermal = with_orders(preset(), &[]);
    thermal.liner.thermal_distortion = vec![ThermalDistortionOrder { order: 4, amplitude_um_per_k: 0.05, phase: Qty::from_unit(10.0, "deg") }];
    thermal.validate().unwrap();
    let t = PackTemperatures::from_config(&thermal);
    let direct = with_orders(preset(), &[(4, 0.05 * (t.liner_mean_k() - 293.15), 10.0)]);
    let hot = ConformOptions { state: TemperatureState::Hot, temperatures: TemperatureSource::Configured, ..Default::default() };
    let study = ConformStudy;
    let (a, b) = (study.run(&thermal, &hot).unwrap(), study.run(&direct, &hot).unwrap());
    let (sa, sb) = (study.summary(&thermal, &hot, &a), study.summary(&direct, &hot, &b));
    let close = |x: f64, y: f64| (x - y).abs() <= 1e-9 * x.abs().max(y.abs()).max(1e-12);
    assert!(sa.conform.max_light_gap_um > 0.0 && close(sa.conform.max_light_gap_um, sb.conform.max_light_gap_um), "{} vs {}", sa.conform.max_light_gap_um, sb.conform.max_light_gap_um);
    assert!(close(sa.open.open_light_gap_leak_area_mm2, sb.open.open_light_gap_leak_area_mm2), "{} vs {}", sa.open.open_light_gap_leak_area_mm2, sb.open.open_light_gap_leak_area_mm2);
    // the cycle models see it too (hot at their temperatures)
    assert!(close(light_gap_leak_area(&thermal, TOP, &t).unwrap(), light_gap_leak_area(&direct, TOP, &t).unwrap()));
    // cold: the round bore
    let cold = run_conform_study(&thermal, &ConformOptions::default()).unwrap().summary;
    assert_eq!(cold.max_light_gap_um, run_conform_study(&with_orders(preset(), &[]), &ConformOptions::default()).unwrap().summary.max_light_gap_um);
    // out of range is refused with the key
    let mut bad = thermal.clone();
    bad.liner.thermal_distortion[0].amplitude_um_per_k = 5.0;
    let e = bad.validate().unwrap_err().to_string();
    assert!(e.contains("liner.thermal_distortion[0].amplitude_um_per_k"), "{e}");
}
