//! Bad input gets a clear error: the field path, the value with its unit and the allowed
//! range; TOML errors with line and column; never a panic.

use ringlab_core::{presets, Config, ConfigError};

fn preset_text() -> String {
    presets::find("ktm520").unwrap().toml.to_string()
}

fn with(replace: &str, by: &str) -> Result<Config, ConfigError> {
    let t = preset_text();
    assert!(t.contains(replace), "fixture text `{replace}` not in preset");
    Config::from_toml_str(&t.replacen(replace, by, 1), "test.toml")
}

#[test]
fn unknown_key_is_an_error_with_line_and_column() {
    let e = with("bore = \"95 mm\"", "bore = \"95 mm\"\nbroe = \"95 mm\"").unwrap_err();
    match &e {
        ConfigError::Toml { line, column, message, .. } => {
            assert!(message.contains("broe"), "{message}");
            assert!(*line > 1 && *column >= 1);
        }
        other => panic!("expected a TOML error, got {other}"),
    }
    assert!(e.to_string().starts_with("test.toml:"), "{e}");
}

#[test]
fn syntax_error_points_at_the_line() {
    let t = preset_text().replacen("compression_ratio = 11.0", "compression_ratio = = 11", 1);
    let line = t.lines().position(|l| l.contains("= = 11")).unwrap() + 1;
    match Config::from_toml_str(&t, "x.toml").unwrap_err() {
        ConfigError::Toml { line: l, .. } => assert_eq!(l, line),
        other => panic!("{other}"),
    }
}

#[test]
fn zero_and_negative_dimensions_are_rejected() {
    let e = with("bore = \"95 mm\"", "bore = \"-95 mm\"").unwrap_err().to_string();
    assert!(e.contains("engine.bore") && e.contains("-95 mm") && e.contains("between"), "{e}");
    let e = with("axial_height = \"1 mm\"", "axial_height = \"0 mm\"").unwrap_err().to_string();
    assert!(e.contains("rings.top.axial_height") && e.contains("0 mm"), "{e}");
    let e = with("reciprocating_mass = \"0.45 kg\"", "reciprocating_mass = \"0 kg\"").unwrap_err().to_string();
    assert!(e.contains("engine.reciprocating_mass") && e.contains("> 0"), "{e}");
}

#[test]
fn piston_larger_than_bore_is_rejected() {
    let e = with("piston_diameter = \"94.95 mm\"", "piston_diameter = \"95.1 mm\"").unwrap_err().to_string();
    assert!(e.contains("engine.piston_diameter") && e.contains("smaller than the bore"), "{e}");
}

#[test]
fn throttle_outside_zero_to_one_is_rejected() {
    for bad in ["1.5", "-0.1", "nan"] {
        let e = with("throttle = 0.5", &format!("throttle = {bad}")).unwrap_err().to_string();
        assert!(e.contains("operating.throttle") && e.contains("between 0 and 1"), "{bad}: {e}");
    }
}

#[test]
fn wrong_unit_names_the_dimension() {
    let e = with("bore = \"95 mm\"", "bore = \"95 bar\"").unwrap_err().to_string();
    assert!(e.contains("length") && e.contains("bar"), "{e}");
}

#[test]
fn unknown_material_reference_lists_the_library() {
    let e = with("material = \"EN-GJL-250\"", "material = \"unobtainium\"").unwrap_err().to_string();
    assert!(e.contains("rings.top.material") && e.contains("Nikasil"), "{e}");
}

#[test]
fn hot_physics_that_cannot_hold() {
    let e = with("groove_height = \"1.05 mm\"", "groove_height = \"0.9 mm\"").unwrap_err().to_string();
    assert!(e.contains("rings.top.groove_height") && e.contains("axial clearance"), "{e}");
    let e = with("viscosity_100c = \"17.5 mm2/s\"", "viscosity_100c = \"200 mm2/s\"").unwrap_err().to_string();
    assert!(e.contains("oil.viscosity_100c"), "{e}");
}

#[test]
fn a_vanishing_thermal_substep_is_refused() {
    // 1e-300 s is "> 0" but would make every schedule step take ~1e302 substeps
    let t = preset_text();
    let i = t.find("[thermal]").expect("preset has a [thermal] section") + "[thermal]".len();
    for (v, ok) in [("\"1e-300 s\"", false), ("\"1 ms\"", false), ("\"0 s\"", false), ("\"10 ms\"", true), ("\"5 s\"", true)] {
        let r = Config::from_toml_str(&format!("{}\nmax_substep = {v}{}", &t[..i], &t[i..]), "test.toml");
        match (r, ok) {
            (Ok(_), true) => {}
            (Err(e), false) => assert!(e.to_string().contains("thermal.max_substep") && e.to_string().contains("0.01 s"), "{v}: {e}"),
            (r, _) => panic!("{v}: {:?}", r.err()),
        }
    }
}

#[test]
fn thermal_keys_have_physical_upper_bounds() {
    // each of these passed a bare "> 0" check before: a typing error (an extra zero run
    // away, 1e300) now gets the key and its range
    let t = preset_text();
    let i = t.find("[thermal]").expect("preset has a [thermal] section") + "[thermal]".len();
    for (line, key, range) in [
        ("piston_mass = \"1e300 kg\"", "thermal.piston_mass", "20"),
        ("coolant_flow = \"100000 L/min\"", "thermal.coolant_flow", "1000"),
        ("oil_to_coolant = \"1e9 W/K\"", "thermal.oil_to_coolant", "1"),
        ("crown_thickness = \"1 m\"", "thermal.crown_thickness", "50"),
        ("air_speed = \"1000 m/s\"", "thermal.air_speed", "100"),
    ] {
        let e = Config::from_toml_str(&format!("{}\n{line}{}", &t[..i], &t[i..]), "test.toml").unwrap_err().to_string();
        assert!(e.contains(key) && e.contains(range), "{line}: {e}");
    }
}
