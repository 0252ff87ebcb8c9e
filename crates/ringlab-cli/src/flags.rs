//! Every command-line value that is a quantity, a list or a choice is read here, the same
//! way for every subcommand:
//!
//! - quantities go through the units parser of `ringlab-common`: `--rpm "7000 rpm"` or
//!   `--rpm 7000`, `--throttle 50%` or `--throttle 0.5`, `--p-back "5 bar"`; a bare number
//!   is in the unit the flag documents (rev/min for engine speeds, mm for chamfer lengths,
//!   SI otherwise);
//! - lists use clap's value delimiter (`--chamfers "0.1 mm,0.2 mm"`), each item read as one
//!   quantity;
//! - fixed choices are `clap::ValueEnum` types (clap lists the allowed names itself); a
//!   choice among model variants that a registry can extend at run time (a cylinder-pressure
//!   model, a face shape) is a name checked against that registry, whose error lists the
//!   known names;
//! - negative numbers are accepted as values (`--rpm -1`), so that the range check can say
//!   what is wrong instead of clap reporting an unexpected argument.
//!
//! Every problem is reported in one style: `FLAG = VALUE: PROBLEM`, the value with its unit
//! and the problem naming the allowed range. Parsing errors raised inside clap carry a
//! [`ValueProblem`]; [`crate::app`] prints them in this style too.

use ringlab_common::units::round_sig;
use ringlab_common::{parse_in_unit, parse_quantity_bare, Dim};

/// Why a flag's text could not be read as a value (clap adds which flag it was).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{problem}")]
pub struct ValueProblem {
    pub text: String,
    pub problem: String,
}

/// A flag whose value cannot be used: `FLAG = VALUE: PROBLEM`.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{flag} = {value}: {problem}")]
pub struct FlagError {
    pub flag: String,
    pub value: String,
    pub problem: String,
}

impl FlagError {
    pub fn new(flag: &str, value: impl std::fmt::Display, problem: impl Into<String>) -> Self {
        FlagError { flag: flag.to_string(), value: value.to_string(), problem: problem.into() }
    }

    /// From a problem found while parsing, once the flag is known.
    pub fn from_problem(flag: &str, p: &ValueProblem) -> Self {
        FlagError::new(flag, &p.text, p.problem.clone())
    }
}

/// A value with its unit, as shown in messages: `-1 rpm`, `0.15 mm`, `1.5`.
pub fn shown(value: f64, unit: &str) -> String {
    let v = round_sig(value, 10);
    if unit.is_empty() {
        format!("{v}")
    } else {
        format!("{v} {unit}")
    }
}

/// Read `text` as a quantity of `dim` whose bare numbers are in `bare_unit`; SI out.
fn quantity(text: &str, dim: Dim, bare_unit: &str) -> Result<f64, ValueProblem> {
    parse_quantity_bare(text, dim, bare_unit).map_err(|e| ValueProblem { text: text.trim().to_string(), problem: bare_note(&e.to_string(), bare_unit) })
}

/// Read `text` in `unit` (bare numbers are in `unit` too).
fn in_unit(text: &str, dim: Dim, unit: &str) -> Result<f64, ValueProblem> {
    parse_in_unit(text, dim, unit).map_err(|e| ValueProblem { text: text.trim().to_string(), problem: bare_note(&e.to_string(), unit) })
}

fn bare_note(msg: &str, bare_unit: &str) -> String {
    match bare_unit {
        "" => format!("{msg} (a bare number is a plain ratio)"),
        u => format!("{msg} (a bare number is in {u})"),
    }
}

/// Engine speed, rev/min out; bare numbers are rev/min (`7000`, `"7000 rpm"`, `"733 rad/s"`).
pub fn rpm(text: &str) -> Result<f64, ValueProblem> {
    in_unit(text, Dim::AngularVelocity, "rpm")
}

/// A fraction such as the throttle opening: `0.5` or `50%`.
pub fn fraction(text: &str) -> Result<f64, ValueProblem> {
    in_unit(text, Dim::Dimensionless, "")
}

/// An angle in degrees out; bare numbers are degrees (`-30`, `"0.5 deg"`, `"0.01 rad"`).
pub fn degrees(text: &str) -> Result<f64, ValueProblem> {
    in_unit(text, Dim::Angle, "deg")
}

/// A length in metres out; bare numbers are millimetres (`0.1`, `"150 um"`).
pub fn length_mm(text: &str) -> Result<f64, ValueProblem> {
    quantity(text, Dim::Length, "mm")
}

/// A length in metres; bare numbers are metres (SI).
pub fn length(text: &str) -> Result<f64, ValueProblem> {
    quantity(text, Dim::Length, "m")
}

/// A pressure in pascal; bare numbers are pascal (SI).
pub fn pressure(text: &str) -> Result<f64, ValueProblem> {
    quantity(text, Dim::Pressure, "Pa")
}

/// A speed in m/s; bare numbers are m/s.
pub fn speed(text: &str) -> Result<f64, ValueProblem> {
    quantity(text, Dim::Speed, "m/s")
}

/// A dynamic viscosity in Pa s; bare numbers are Pa s.
pub fn viscosity(text: &str) -> Result<f64, ValueProblem> {
    quantity(text, Dim::DynamicViscosity, "Pa s")
}

/// A force per unit length in N/m; bare numbers are N/m.
pub fn force_per_length(text: &str) -> Result<f64, ValueProblem> {
    quantity(text, Dim::ForcePerLength, "N/m")
}

/// An angle in radians; bare numbers are radians.
pub fn angle(text: &str) -> Result<f64, ValueProblem> {
    quantity(text, Dim::Angle, "rad")
}

/// A plain number (a ratio or a count of something continuous), finite.
pub fn number(text: &str) -> Result<f64, ValueProblem> {
    in_unit(text, Dim::Dimensionless, "")
}

/// A whole number; negative values are read so that the range check can name them.
pub fn whole(text: &str) -> Result<i64, ValueProblem> {
    text.trim().parse::<i64>().map_err(|_| ValueProblem { text: text.trim().to_string(), problem: "must be a whole number".into() })
}

/// A whole-number flag within [lo, hi] (`--refine 1-6`); negative values are read so that the
/// message states the range instead of clap calling them an unknown argument.
pub fn count_in(lo: usize, hi: usize) -> impl Fn(&str) -> Result<usize, ValueProblem> + Clone + Send + Sync + 'static {
    move |text: &str| {
        let problem = || ValueProblem { text: text.trim().to_string(), problem: format!("must be a whole number between {lo} and {hi}") };
        let v = whole(text).map_err(|_| problem())?;
        if v < lo as i64 || v > hi as i64 {
            return Err(problem());
        }
        Ok(v as usize)
    }
}

/// A name checked against a registry of model variants (`find` is the registry's lookup).
fn registered<T>(text: &str, find: impl Fn(&str) -> Result<T, ringlab_common::UnknownName>) -> Result<String, ValueProblem> {
    let t = text.trim();
    find(t).map(|_| t.to_string()).map_err(|e| ValueProblem { text: t.to_string(), problem: e.to_string() })
}

/// A cylinder-pressure model by name (`otto`, `wiebe`, `measured` or one registered).
pub fn pressure_model(text: &str) -> Result<String, ValueProblem> {
    registered(text, ringlab_core::cylinder::pressure_model)
}

/// A face shape by name or alias (`barrel`, `taper`, `flat`, `parabolic`, `incline` or one
/// registered).
pub fn face_shape(text: &str) -> Result<String, ValueProblem> {
    registered(text, ringlab_film::profile::shape)
}

/// One item of an engine-speed list: a speed, or `FROM:TO:STEP` (rev/min each).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RpmItem {
    One(f64),
    Range { from: f64, to: f64, step: f64 },
}

/// `6000`, `"6000 rpm"` or `6000:12000:500`.
pub fn rpm_item(text: &str) -> Result<RpmItem, ValueProblem> {
    let t = text.trim();
    if !t.contains(':') {
        return rpm(t).map(RpmItem::One);
    }
    let parts: Vec<&str> = t.split(':').collect();
    let bad = |p: &str| ValueProblem { text: t.to_string(), problem: p.to_string() };
    if parts.len() != 3 {
        return Err(bad("expected FROM:TO:STEP (rev/min), e.g. 6000:12000:500"));
    }
    let v: Vec<f64> = parts.iter().map(|p| rpm(p)).collect::<Result<_, _>>().map_err(|e| bad(&format!("expected FROM:TO:STEP: {}", e.problem)))?;
    // the parts are finite (the speed parser refuses NaN and inf)
    if v[2] <= 0.0 || v[1] < v[0] {
        return Err(bad("expected FROM:TO:STEP with FROM <= TO and STEP > 0"));
    }
    Ok(RpmItem::Range { from: v[0], to: v[1], step: v[2] })
}

/// Expand a list of speeds and ranges, at most `max` speeds in all.
pub fn expand_rpms(flag: &str, items: &[RpmItem], max: usize) -> Result<Vec<f64>, FlagError> {
    let mut out = Vec::new();
    for it in items {
        match *it {
            RpmItem::One(r) => out.push(r),
            RpmItem::Range { from, to, step } => {
                let n = ((to - from) / step + 1e-9).floor() as usize;
                if n >= max {
                    return Err(FlagError::new(flag, format!("{from}:{to}:{step}"), format!("more than {max} speeds")));
                }
                out.extend((0..=n).map(|i| from + i as f64 * step));
            }
        }
        if out.len() > max {
            return Err(FlagError::new(flag, shown(out.len() as f64, "speeds"), format!("more than {max} speeds")));
        }
    }
    Ok(out)
}

/// `value` (in `unit`) must lie in [lo, hi].
pub fn within(flag: &str, value: f64, unit: &str, lo: f64, hi: f64) -> Result<f64, FlagError> {
    if value.is_finite() && value >= lo && value <= hi {
        Ok(value)
    } else {
        Err(FlagError::new(flag, shown(value, unit), format!("must be between {} and {}", shown(lo, unit), shown(hi, unit))))
    }
}

/// `value` (in `unit`) must be finite and > 0.
pub fn positive(flag: &str, value: f64, unit: &str) -> Result<f64, FlagError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(FlagError::new(flag, shown(value, unit), "must be > 0"))
    }
}

/// `value` (in `unit`) must be finite and >= 0.
pub fn non_negative(flag: &str, value: f64, unit: &str) -> Result<f64, FlagError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(FlagError::new(flag, shown(value, unit), "must be >= 0"))
    }
}

/// A whole-number flag within [lo, hi], as a count.
pub fn count_within(flag: &str, value: i64, lo: i64, hi: i64) -> Result<usize, FlagError> {
    if value >= lo && value <= hi {
        Ok(value as usize)
    } else {
        Err(FlagError::new(flag, value, format!("must be a whole number between {lo} and {hi}")))
    }
}

/// A configuration check that failed after a flag overrode the key: name the flag as well
/// (`--rpm (operating.rpm) = -1: ...`) so the user sees which input to change.
pub fn name_flag_in_config_error(e: ringlab_core::ConfigError, flags: &[(&str, &str)]) -> ringlab_core::ConfigError {
    match e {
        ringlab_core::ConfigError::Invalid { path, value, requirement } => {
            let path = match flags.iter().find(|(key, _)| *key == path) {
                Some((_, flag)) => format!("{flag} ({path})"),
                None => path,
            };
            ringlab_core::ConfigError::Invalid { path, value, requirement }
        }
        other => other,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantities_with_and_without_units() {
        assert_eq!(rpm("7000").unwrap(), 7000.0);
        assert_eq!(rpm("7000 rpm").unwrap(), 7000.0);
        assert_eq!(rpm("-1").unwrap(), -1.0);
        assert_eq!(fraction("50%").unwrap(), 0.5);
        assert_eq!(fraction("0.5").unwrap(), 0.5);
        assert!((length_mm("0.1").unwrap() - 1e-4).abs() < 1e-18);
        assert!((length_mm("0.1 mm").unwrap() - 1e-4).abs() < 1e-18);
        assert!((length_mm("150 um").unwrap() - 1.5e-4).abs() < 1e-18);
        assert_eq!(pressure("5 bar").unwrap(), 5e5);
        assert_eq!(pressure("500").unwrap(), 500.0);
        assert_eq!(degrees("-30").unwrap(), -30.0);
        assert_eq!(whole("-1").unwrap(), -1);
        assert_eq!(count_in(1, 6)("3").unwrap(), 3);
        assert!(count_in(1, 6)("-1").unwrap_err().problem.contains("between 1 and 6"));
        assert!(count_in(1, 6)("7").is_err());
    }

    #[test]
    fn registered_names_are_checked_against_their_registry() {
        assert_eq!(pressure_model("wiebe").unwrap(), "wiebe");
        let e = pressure_model("diesel").unwrap_err();
        assert!(e.problem.contains("otto") && e.problem.contains("measured"), "{}", e.problem);
        assert_eq!(face_shape("parabolic").unwrap(), "parabolic");
        assert!(face_shape("conical").unwrap_err().problem.contains("barrel"));
    }

    #[test]
    fn problems_name_the_unit_and_what_a_bare_number_means() {
        let e = rpm("7000 furlong").unwrap_err();
        assert_eq!(e.text, "7000 furlong");
        assert!(e.problem.contains("furlong") && e.problem.contains("rpm") && e.problem.contains("bare number is in rpm"), "{}", e.problem);
        let e = pressure("5 mm").unwrap_err();
        assert!(e.problem.contains("pressure") && e.problem.contains("bar"), "{}", e.problem);
        assert!(whole("1.5").is_err());
        assert!(fraction("NaN").is_err());
    }

    #[test]
    fn speed_lists_and_ranges() {
        let items = [rpm_item("6000:7000:500").unwrap(), rpm_item("9000 rpm").unwrap()];
        assert_eq!(expand_rpms("--rpm", &items, 400).unwrap(), vec![6000.0, 6500.0, 7000.0, 9000.0]);
        assert!(rpm_item("7000:6000:500").is_err());
        assert!(rpm_item("6000:7000").is_err());
        assert!(expand_rpms("--rpm", &[rpm_item("0:100000:1").unwrap()], 400).is_err());
    }

    #[test]
    fn one_error_style() {
        let e = within("--rpm", -1.0, "rpm", 500.0, 25000.0).unwrap_err().to_string();
        assert_eq!(e, "--rpm = -1 rpm: must be between 500 rpm and 25000 rpm");
        let e = count_within("--refine", 0, 1, 6).unwrap_err().to_string();
        assert_eq!(e, "--refine = 0: must be a whole number between 1 and 6");
        let e = FlagError::from_problem("--rpm", &rpm("fast").unwrap_err()).to_string();
        assert!(e.starts_with("--rpm = fast: "), "{e}");
    }
}

/// `--temperatures`: where a single-cycle study takes the pack temperatures from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum TemperaturesArg {
    /// The steady thermal network at the operating point
    #[default]
    Network,
    /// piston.temperature and liner.temperature_tdc / _bdc as configured
    Config,
}

impl From<TemperaturesArg> for ringlab_core::ringpack::TemperatureSource {
    fn from(t: TemperaturesArg) -> Self {
        match t {
            TemperaturesArg::Network => ringlab_core::ringpack::TemperatureSource::Network,
            TemperaturesArg::Config => ringlab_core::ringpack::TemperatureSource::Configured,
        }
    }
}
