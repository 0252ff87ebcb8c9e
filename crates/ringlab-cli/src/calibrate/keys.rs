//! The configuration keys a calibration fits (`--fit KEY[:LO:HI]`) and the `--set KEY=VALUE`
//! overrides, by dotted path into the resolved configuration, so that any numeric key can be
//! fitted without this program knowing its name (docs/calibrate.md, "Keys").

use crate::error::CliError;
use crate::flags::FlagError;
use ringlab_doe::study::toml_path;

/// A fitted key: where it is, its unit as written in the configuration, start and bounds
/// in that unit.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct FitKey {
    pub path: String,
    /// The unit of a `"0.5 mm"`-style value ("" for a plain number).
    pub unit: String,
    pub start: f64,
    pub lo: f64,
    pub hi: f64,
    /// The configuration wrote the value as a string (`"0.25 um"`, `"1e-6"`); numbers
    /// (integers too: a fit is continuous) are written back as floats.
    #[serde(skip)]
    pub string_value: bool,
}

impl FitKey {
    /// The TOML value for `v` in the key's unit.
    pub fn toml_value(&self, v: f64) -> toml::Value {
        let v = ringlab_common::units::round_sig(v, 15);
        if self.string_value {
            toml::Value::String(if self.unit.is_empty() { format!("{v}") } else { format!("{v} {}", self.unit) })
        } else {
            toml::Value::Float(v)
        }
    }

    /// `0.08` or `0.25 um` for messages.
    pub fn show(&self, v: f64) -> String {
        crate::flags::shown(v, &self.unit)
    }
}

/// `"0.25 um"` → (0.25, "um"); `"0.08"` → (0.08, "").
fn split_number(s: &str) -> Option<(f64, String)> {
    let t = s.trim();
    let end = t.find(|c: char| !(c.is_ascii_digit() || "+-.eE".contains(c))).unwrap_or(t.len());
    // "1e" followed by a unit letter: back off to the last digit
    let mut i = end;
    while i > 0 && !t.as_bytes()[i - 1].is_ascii_digit() && t.as_bytes()[i - 1] != b'.' {
        i -= 1;
    }
    let v: f64 = t[..i].parse().ok()?;
    v.is_finite().then(|| (v, t[i..].trim().to_string()))
}

/// A numeric key of the configuration: its value, the unit it is written in ("" for a plain
/// number) and whether it is written as a string.
pub fn locate(path: &str, base: &toml::Value) -> Result<(f64, String, bool), String> {
    let value = toml_path::get(base, path).map_err(|e| e.to_string())?;
    Ok(match value {
        toml::Value::Float(f) => (*f, String::new(), false),
        toml::Value::Integer(i) => (*i as f64, String::new(), false),
        toml::Value::String(s) => {
            let (v, u) = split_number(s).ok_or_else(|| format!("`{path}` = \"{s}\" is not a number with an optional unit"))?;
            (v, u, true)
        }
        other => return Err(format!("`{path}` = {other} is not a number; use a numeric key (a table row such as `charge.volumetric_efficiency.2.1` is one)")),
    })
}

/// Read one `--fit` item against the base configuration. Without bounds the range is
/// [start/10, 10 start] for a positive start (a decade either way: the coefficients worth
/// fitting are rarely known better), and bounds are required otherwise.
pub fn parse_fit(item: &str, base: &toml::Value) -> Result<FitKey, CliError> {
    let flag = |v: &str, p: String| CliError::from(FlagError::new("--fit", v, p));
    let parts: Vec<&str> = item.trim().split(':').collect();
    let path = parts[0].trim();
    let (start, unit, string_value) = locate(path, base).map_err(|e| flag(item, e))?;
    let in_unit = if unit.is_empty() { String::new() } else { format!(" (in {unit}, the unit the configuration writes it in)") };
    let (lo, hi) = match parts.len() {
        1 if start > 0.0 => (start / 10.0, start * 10.0),
        1 => return Err(flag(item, format!("`{path}` = {start} is not positive: give bounds as KEY:LO:HI{in_unit}"))),
        3 => {
            let num = |s: &str, which: &str| s.trim().parse::<f64>().map_err(|_| flag(item, format!("{which} bound `{s}` is not a plain number{in_unit}")));
            (num(parts[1], "the low")?, num(parts[2], "the high")?)
        }
        _ => return Err(flag(item, "expected KEY or KEY:LO:HI".into())),
    };
    if !(lo < hi) || !lo.is_finite() || !hi.is_finite() {
        return Err(flag(item, format!("bounds must be finite with LO < HI{in_unit}")));
    }
    if start < lo || start > hi {
        return Err(flag(item, format!("the configuration's value {} lies outside the bounds {} … {}: it is the start of the fit", crate::flags::shown(start, &unit), lo, hi)));
    }
    Ok(FitKey { path: path.to_string(), unit, start, lo, hi, string_value })
}

/// Apply one `--set KEY=VALUE`: the value is read as TOML (`4`, `true`, `"0.3 mm"`), or
/// taken as a string when it is not TOML (`0.3 mm`).
pub fn apply_set(item: &str, base: &mut toml::Value) -> Result<(), CliError> {
    let (k, v) = item.split_once('=').ok_or_else(|| FlagError::new("--set", item, "expected KEY=VALUE, e.g. numerics.resolution_deg=4"))?;
    let value = match toml::from_str::<toml::Table>(&format!("v = {v}")) {
        Ok(mut t) => t.remove("v").unwrap_or_else(|| toml::Value::String(v.trim().to_string())),
        Err(_) => toml::Value::String(v.trim().to_string()),
    };
    toml_path::set(base, k.trim(), value).map_err(|e| FlagError::new("--set", item, e.to_string()))?;
    Ok(())
}

/// The configuration with `keys` set to `x`.
pub fn with_values(base: &toml::Value, keys: &[FitKey], x: &[f64]) -> Result<toml::Value, String> {
    let mut c = base.clone();
    for (k, v) in keys.iter().zip(x) {
        toml_path::set(&mut c, &k.path, k.toml_value(*v)).map_err(|e| e.to_string())?;
    }
    Ok(c)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_with_units_bounds_and_defaults() {
        let base: toml::Value = toml::from_str("a = 0.08\n[b]\nc = \"0.25 um\"\nd = -20.0\ne = \"1e-6\"\n").unwrap();
        let k = parse_fit("a", &base).unwrap();
        assert!((k.lo - 0.008).abs() < 1e-15 && (k.hi - 0.8).abs() < 1e-12, "{k:?}");
        let k = parse_fit("b.c:0.1:0.5", &base).unwrap();
        assert_eq!((k.start, k.unit.as_str()), (0.25, "um"));
        assert_eq!(k.toml_value(0.3), toml::Value::String("0.3 um".into()));
        assert_eq!(parse_fit("b.e", &base).unwrap().start, 1e-6);
        assert!(parse_fit("b.d", &base).unwrap_err().to_string().contains("give bounds"));
        assert!(parse_fit("b.d:-30:-10", &base).is_ok());
        assert!(parse_fit("a:1:2", &base).unwrap_err().to_string().contains("outside the bounds"));
        assert!(parse_fit("b.x", &base).unwrap_err().to_string().contains("has no `x`"));
        let mut b = base.clone();
        apply_set("b.d=-25", &mut b).unwrap();
        assert_eq!(toml_path::get(&b, "b.d").unwrap().as_integer(), Some(-25));
        apply_set("b.c=0.3 um", &mut b).unwrap();
        assert_eq!(toml_path::get(&b, "b.c").unwrap().as_str(), Some("0.3 um"));
    }
}
