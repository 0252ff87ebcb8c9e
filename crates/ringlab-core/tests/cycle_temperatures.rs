//! The cycle study's pack temperatures: the steady thermal network's at the operating point
//! by default, the configured ones on request (docs/model/thermal.md, "Pack temperatures").

use ringlab_core::presets;
use ringlab_core::ringpack::{PackTemperatures, TemperatureSource};
use ringlab_core::study::cycle::{CycleOptions, CycleStudy};
use ringlab_core::study::Study;
use ringlab_core::thermal;

#[test]
fn the_cycle_runs_at_the_temperatures_it_reports() {
    let mut c = presets::load("ktm520").unwrap();
    c.numerics.resolution_deg = 1.0;
    let study = CycleStudy;
    let mut friction = Vec::new();
    for (source, want) in [
        (TemperatureSource::Network, thermal::steady_pack_temperatures(&c, None).unwrap().0),
        (TemperatureSource::Configured, PackTemperatures::from_config(&c)),
    ] {
        let opts = CycleOptions { temperatures: source, ..Default::default() };
        let out = study.run(&c, &opts).unwrap();
        assert_eq!(out.cycle.temps, want, "{}", source.name());
        let s = study.summary(&c, &opts, &out);
        assert_eq!(s.temperatures, source.name());
        assert!((s.groove_temperature_c - (want.piston_k - 273.15)).abs() < 1e-9);
        assert!((s.liner_tdc_temperature_c - (want.liner_tdc_k - 273.15)).abs() < 1e-9);
        let top = s.rings.0.iter().find(|(n, _)| n == "top").map(|(_, r)| r.temperature_c).unwrap();
        assert!((top - (want.ring(0) - 273.15)).abs() < 1e-9);
        friction.push(s.ring_friction_power_w);
    }
    // different temperatures, different oil viscosity: the friction must differ
    assert!((friction[0] - friction[1]).abs() > 1e-3 * friction[1], "{friction:?}");
}
