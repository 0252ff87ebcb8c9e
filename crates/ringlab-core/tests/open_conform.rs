//! The open-ring solve in the coupled cycle (docs/validation/conform.md, "The open ring in the
//! cycle"): leak area and contact share of the compression rings come from
//! `open_conform::open_contact`, the film load is consistent with the contact share.

mod common;

use common::{preset, with_orders, SECOND, TOP};
use ringlab_core::open_conform::{contact_fraction, light_gap_leak_area, FilmContact};
use ringlab_core::coupled::{solve_coupled, CoupledInputs};
use ringlab_core::open_conform::open_contact;
use ringlab_core::ringpack::{self, PackTemperatures};
use ringlab_core::gaspack;
use std::f64::consts::PI;

/// The preset's bore (orders 2/3/4 at 12/3.5/3.5 µm) is within every closed-ring limit, but the
/// open ring's ends cannot follow it: light gaps next to the ends, a contact share below 1
/// and a small leak area, which is what the gas network and the film get.
#[test]
fn preset_rings_lift_next_to_their_ends() {
    let c = preset();
    let t = PackTemperatures::from_config(&c);
    for k in [TOP, SECOND] {
        let o = open_contact(&c, k, &t, 0.0).unwrap();
        assert!(!o.closed_ring_fallback);
        assert!(o.contact_fraction > 0.5 && o.contact_fraction < 1.0, "ring {k}: {o:?}");
        // below the top ring's end-gap area (0.06 mm²), but not zero
        assert!(o.leak_area_m2 > 0.0 && o.leak_area_m2 < 6e-8, "ring {k}: {o:?}");
        assert_eq!(light_gap_leak_area(&c, k, &t).unwrap(), o.leak_area_m2);
        assert_eq!(contact_fraction(&c, k, &t).unwrap(), o.contact_fraction);
        // the answer kept for the same input is the one solved
        assert_eq!(open_contact(&c, k, &t, 0.0).unwrap(), o);
    }
    let pack = gaspack::gas_pack(&c, &t, &c.rings.iter().map(|r| r.gap_angle.si).collect::<Vec<_>>()).unwrap();
    assert_eq!(pack.top.face_leak_area_m2, light_gap_leak_area(&c, TOP, &t).unwrap());
    // a round bore: full contact and no leak, without a solve
    let round = with_orders(preset(), &[]);
    assert_eq!(open_contact(&round, TOP, &t, 0.0).unwrap(), ringlab_core::open_conform::OpenContact::ROUND);
    // a different temperature state is solved again (the bore grows more than the ring)
    let mut hot = t.clone();
    hot.liner_tdc_k += 30.0;
    assert_ne!(open_contact(&c, TOP, &hot, 0.0).unwrap().leak_area_m2, open_contact(&c, TOP, &t, 0.0).unwrap().leak_area_m2);
}

/// Far above the limit the ring touches at a few points only; the solve still settles.
#[test]
fn far_above_the_limit_the_leak_area_tends_to_the_bore_shape() {
    let t = PackTemperatures::from_config(&preset());
    let mut last = 0.0;
    for amp in [5.0, 10.0, 20.0, 30.0] {
        let c = with_orders(preset(), &[(4, amp, 0.0)]);
        let o = open_contact(&c, TOP, &t, 0.0).unwrap();
        assert!(o.leak_area_m2 > last, "{amp} um: {o:?}");
        last = o.leak_area_m2;
        if amp >= 20.0 {
            // the gap tends to the bore's shape above its narrowest points, ∮ u (1 + cos 4φ) r dφ
            // = 2π r u, short by the ring's own bending, a few limits (≈ 5 µm): as the closed
            // ring, between 1 − 3 u_lim/u and 1
            let shape = 2.0 * PI * 0.0475 * amp * 1e-6;
            let ratio = o.leak_area_m2 / shape;
            assert!(ratio < 1.0 && ratio > 1.0 - 3.0 * 5.0 / amp, "{amp} um: ratio {ratio}");
        }
    }
}

/// The film load on the contact arcs is the ring's whole radial load over the contact
/// length: at every step Σ load × film length = (F_t/r + p_back b) π d, whatever the contact
/// share (the film carried the elastic load divided by the share over the whole circumference
/// before, 1/f too much).
#[test]
fn film_load_is_the_rings_radial_force_whatever_the_contact_share() {
    let mut c = with_orders(preset(), &[(4, 10.0, 0.0)]);
    c.numerics.resolution_deg = 2.0;
    let t = PackTemperatures::from_config(&c);
    let cyc = solve_coupled(&c, None, &CoupledInputs::from_config(&c)).unwrap();
    let d = c.engine.bore.si;
    let p_cc = c.operating.crankcase_pressure_pa();
    for k in [TOP, SECOND] {
        let ring = c.rings.get(k).unwrap();
        let share = FilmContact::of_ring(&c, k, &t).unwrap().share;
        assert!(share < 0.5, "ring {k}: share {share}");
        let f = &cyc.films[k];
        assert!((f.scale_m / (share * PI * d) - 1.0).abs() < 1e-12);
        let ft = ringpack::tangential_force(&c, ring).unwrap();
        let b = ring.axial_height.si;
        let slot = ringpack::network_slot(&c, k);
        let mut worst = 0.0f64;
        for (i, s) in f.inputs.iter().enumerate() {
            let (p_top, p_bottom, p_back) = ringpack::ring_pressures(&cyc.gas.steps[i], k, slot, p_cc);
            let gas = p_back.max(0.5 * (p_top + p_bottom)) * b;
            let total = (ft / (0.5 * d) + gas) * PI * d;
            // the films run on the first gas pass (no friction), the cycle reports the second,
            // whose pressures differ by a few per cent at most (coupled.rs): 5 %. The elastic
            // load over the share on the whole circumference overstated the total by
            // 2π F_t (1/f − 1), 4 times 2π F_t = 50 N here: the error must stay well below that
            let err = (s.load_n_per_m * f.scale_m / total - 1.0).abs();
            let old = ft / (0.5 * d) * PI * d * (1.0 / share - 1.0) / total;
            worst = worst.max(err);
            assert!(err < 0.05 && err < 0.2 * old, "ring {k} step {i}: {err} (old {old})");
        }
        eprintln!("ring {k}: share {share:.3}, largest load error {worst:.2e}");
    }
    // the oil-control ring follows the bore
    assert_eq!(FilmContact::of_ring(&c, 2, &t).unwrap().share, 1.0);
}

/// The open ring's leak reaches the gas network: blow-by rises with a bore that the ring
/// does not follow.
#[test]
fn blowby_rises_with_a_non_conforming_bore() {
    let blowby = |amp_um: f64| {
        let mut c = with_orders(preset(), &[(4, amp_um, 0.0)]);
        c.numerics.resolution_deg = 2.0;
        solve_coupled(&c, None, &CoupledInputs::from_config(&c)).unwrap().gas.blowby_kg_per_cycle
    };
    let round = blowby(0.0);
    let small = blowby(2.0);
    let leaky = blowby(10.0);
    // 2 µm (0.4 of the closed-ring limit): tip gaps only, a few per cent at most
    assert!(small >= round && small < 1.05 * round, "{small} vs {round}");
    assert!(leaky > 1.5 * round, "{leaky} vs {round}");
}

/// The misalignment drive of a tilted ring is the first harmonic of its face load about the
/// pin axis (docs/model/rotation.md, "Drive"); for a ring in radial equilibrium that is its
/// net radial force, zero. The open-ring solve must show it for the preset's rings in the
/// distorted bore at any gap angle: |Σ F (cos φ, sin φ)| below 1e-6 of Σ F (the solve's
/// equilibrium holds to its linear-solve round-off, far below that).
#[test]
fn the_face_load_of_the_open_ring_has_no_first_harmonic() {
    let c = preset();
    let t = PackTemperatures::from_config(&c);
    for k in [TOP, SECOND] {
        for gap_deg in [0.0f64, 45.0, 90.0, 200.0] {
            let mut inp = ringlab_core::open_conform::open_ring_input(&c, k, Some(&t), ringlab_core::conformability::config_distortion(&c).unwrap(), Default::default()).unwrap();
            inp.gap_angle_rad = gap_deg.to_radians();
            inp.order_verdicts = false;
            let r = ringlab_core::open_conform::solve_open(&c, k, &inp).unwrap();
            let total: f64 = r.nodes.iter().map(|n| n.force_n).sum();
            let (fx, fy) = r.nodes.iter().fold((0.0, 0.0), |(x, y), n| (x + n.force_n * n.bore_angle_rad.cos(), y + n.force_n * n.bore_angle_rad.sin()));
            assert!(total > 0.0 && r.summary.contact_fraction < 1.0, "ring {k}, gap {gap_deg}: a partial contact is the case that matters");
            assert!(fx.hypot(fy) < 1e-6 * total, "ring {k}, gap {gap_deg}°: net {fx} {fy} of {total} N");
        }
    }
}

/// A ring that has rotated meets the distortion with its gap elsewhere: the open solve, the
/// gas network's face leak and the film's contact share follow the rotated gap angle (with
/// `rotation.contact_follows_rotation`), and the configured angle gives back the configured
/// answer.
#[test]
fn the_open_ring_follows_its_rotated_gap() {
    use ringlab_core::open_conform::{light_gap_leak_area_rotated, open_contact_rotated};
    let c = preset();
    let t = PackTemperatures::from_config(&c);
    let gap0 = c.rings.get(TOP).unwrap().gap_angle.si;
    assert_eq!(open_contact_rotated(&c, TOP, &t, gap0, 0.0).unwrap(), open_contact(&c, TOP, &t, 0.0).unwrap());
    // the preset's order 2 has period 180°: a quarter turn puts the gap at the other extreme
    let turned = gap0 + 0.5 * PI;
    let (a0, a1) = (light_gap_leak_area(&c, TOP, &t).unwrap(), light_gap_leak_area_rotated(&c, TOP, &t, turned).unwrap());
    assert!((a0 - a1).abs() > 0.05 * a0.max(a1), "leak area {a0} at the configured gap, {a1} turned by 90°");
    assert!(open_contact_rotated(&c, TOP, &t, f64::NAN, 0.0).is_err());
    let mut gaps: Vec<f64> = c.rings.iter().map(|r| r.gap_angle.si).collect();
    gaps[TOP] = turned;
    // by default the contact stays at the configured gap (rotation.contact_follows_rotation)
    assert_eq!(gaspack::gas_pack(&c, &t, &gaps).unwrap().top.face_leak_area_m2, a0);
    let mut c = c;
    c.rotation.contact_follows_rotation = true;
    let pack = gaspack::gas_pack(&c, &t, &gaps).unwrap();
    assert_eq!(pack.top.face_leak_area_m2, a1);
    assert_eq!(FilmContact::of_rotated_ring(&c, TOP, &t, turned).unwrap().share, open_contact_rotated(&c, TOP, &t, turned, 0.0).unwrap().contact_fraction.clamp(0.05, 1.0));
    // and the coupled cycle takes it
    let mut c1 = c.clone();
    c1.numerics.resolution_deg = 1.0;
    let inp = CoupledInputs { gap_angles: gaps, ..CoupledInputs::from_config(&c1) };
    let cyc = solve_coupled(&c1, None, &inp).unwrap();
    let share = FilmContact::of_rotated_ring(&c1, TOP, &t, turned).unwrap().share;
    let want = PI * c1.engine.bore.si * f64::from(c1.rings.get(TOP).unwrap().running_lands()) * share;
    assert!((cyc.films[TOP].scale_m - want).abs() < 1e-12 * want, "{} vs {want}", cyc.films[TOP].scale_m);
}
