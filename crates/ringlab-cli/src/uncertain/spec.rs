//! The `--uncertain` file: which configuration keys are uncertain and how they are
//! distributed (docs/calibrate.md, "Uncertainty bands"). Values are in the unit the
//! configuration writes the key in, as `ringlab calibrate --fit` bounds are.

use crate::calibrate::keys::{locate, with_values, FitKey};
use crate::error::CliError;
use ringlab_doe::uncertain::Distribution;
use std::path::Path;

/// One uncertain key with its distribution.
#[derive(Debug, Clone)]
pub struct Entry {
    pub key: FitKey,
    pub dist: Distribution,
}

const FIELDS: [(&str, &[&str]); 3] = [("uniform", &["lo", "hi"]), ("normal", &["mean", "sd", "lo", "hi"]), ("triangular", &["lo", "mode", "hi"])];

fn err(path: &Path, i: usize, key: &str, msg: impl std::fmt::Display) -> CliError {
    CliError::msg(format!("--uncertain {}: entry {} (`{key}`): {msg}", path.display(), i + 1))
}

/// Read and check the file against the resolved configuration `base`.
pub fn read(path: &Path, base: &toml::Value) -> Result<Vec<Entry>, CliError> {
    let text = crate::files::read_text(path)?;
    parse(&text, path, base)
}

pub fn parse(text: &str, path: &Path, base: &toml::Value) -> Result<Vec<Entry>, CliError> {
    let whole = |msg: String| CliError::msg(format!("--uncertain {}: {msg}", path.display()));
    let doc: toml::Table = toml::from_str(text).map_err(|e| whole(format!("not TOML: {e}")))?;
    if let Some(k) = doc.keys().find(|k| *k != "uncertain") {
        return Err(whole(format!("unknown top-level key `{k}`: the file holds `[[uncertain]]` entries only")));
    }
    let list = match doc.get("uncertain") {
        Some(toml::Value::Array(a)) if !a.is_empty() => a,
        _ => return Err(whole("no `[[uncertain]]` entries: give at least one `{ key = \"…\", distribution = \"uniform\", lo = …, hi = … }`".into())),
    };
    let mut out: Vec<Entry> = Vec::new();
    for (i, v) in list.iter().enumerate() {
        let t = v.as_table().ok_or_else(|| whole(format!("entry {} is not a table", i + 1)))?;
        let key = match t.get("key") {
            Some(toml::Value::String(s)) => s.trim().to_string(),
            _ => return Err(whole(format!("entry {}: `key` (a dotted configuration path, e.g. \"charge.combustion_efficiency\") is missing or not a string", i + 1))),
        };
        let e = |m: String| err(path, i, &key, m);
        if out.iter().any(|o| o.key.path == key) {
            return Err(e("listed twice".into()));
        }
        let name = t.get("distribution").and_then(|d| d.as_str()).unwrap_or("");
        let allowed = FIELDS.iter().find(|f| f.0 == name).map(|f| f.1).ok_or_else(|| e(format!("`distribution` = {:?}: allowed are uniform, normal, triangular", t.get("distribution").map_or("(missing)".to_string(), |d| d.to_string()))))?;
        if let Some(f) = t.keys().find(|f| *f != "key" && *f != "distribution" && !allowed.contains(&f.as_str())) {
            return Err(e(format!("unknown field `{f}` for a {name} distribution: allowed are {}", allowed.join(", "))));
        }
        let num = |f: &str| -> Result<Option<f64>, CliError> {
            match t.get(f) {
                None => Ok(None),
                Some(toml::Value::Float(x)) => Ok(Some(*x)),
                Some(toml::Value::Integer(x)) => Ok(Some(*x as f64)),
                Some(other) => Err(e(format!("`{f}` = {other} is not a plain number (in the unit the configuration writes `{key}` in)"))),
            }
        };
        let need = |f: &str| num(f)?.ok_or_else(|| e(format!("`{f}` is missing: a {name} distribution needs {}", allowed.iter().filter(|a| !(name == "normal" && (**a == "lo" || **a == "hi"))).copied().collect::<Vec<_>>().join(", "))));
        let dist = match name {
            "uniform" => Distribution::Uniform { lo: need("lo")?, hi: need("hi")? },
            "normal" => Distribution::Normal { mean: need("mean")?, sd: need("sd")?, lo: num("lo")?, hi: num("hi")? },
            _ => Distribution::Triangular { lo: need("lo")?, mode: need("mode")?, hi: need("hi")? },
        };
        dist.check().map_err(e)?;
        let (start, unit, string_value) = locate(&key, base).map_err(e)?;
        let (lo, hi) = support(&dist);
        let fk = FitKey { path: key.clone(), unit, start, lo, hi, string_value };
        // the configuration must accept the key anywhere the samples can go: try both ends
        for (end, v) in [("low", lo), ("high", hi)] {
            let cfg = with_values(base, std::slice::from_ref(&fk), &[v]).map_err(|m| e(m))?;
            let text = toml::to_string(&cfg).map_err(|m| e(m.to_string()))?;
            ringlab_core::Config::from_toml_str(&text, "configuration").map_err(|m| e(format!("the configuration refuses the {end} end of the samples, {}: {m}", fk.show(v))))?;
        }
        out.push(Entry { key: fk, dist });
    }
    Ok(out)
}

/// Where the samples can go: the bounds, or for an untruncated side of a normal the
/// quantile 1e-6 from the end (a Latin hypercube of under a million samples cannot reach
/// further: its first stratum ends at 1/N).
pub fn support(d: &Distribution) -> (f64, f64) {
    match *d {
        Distribution::Uniform { lo, hi } | Distribution::Triangular { lo, hi, .. } => (lo, hi),
        Distribution::Normal { lo, hi, .. } => (lo.unwrap_or_else(|| d.quantile(1e-6)), hi.unwrap_or_else(|| d.quantile(1.0 - 1e-6))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn base() -> toml::Value {
        toml::from_str("[charge]\ncombustion_efficiency = 0.92\n[rings.top]\ncrown = \"3 um\"\nname = \"x\"\n").unwrap()
    }

    fn msg(text: &str) -> String {
        // parse stops at the first problem; the configuration check needs a full config, so
        // these cases are all refused before it
        parse(text, Path::new("u.toml"), &base()).unwrap_err().to_string()
    }

    #[test]
    fn bad_entries_are_named() {
        assert!(msg("[[uncertain]]\nkey = \"charge.nope\"\ndistribution = \"uniform\"\nlo = 0.1\nhi = 0.2\n").contains("entry 1 (`charge.nope`)"));
        assert!(msg("[[uncertain]]\nkey = \"charge.combustion_efficiency\"\ndistribution = \"beta\"\n").contains("allowed are uniform, normal, triangular"));
        assert!(msg("[[uncertain]]\nkey = \"charge.combustion_efficiency\"\ndistribution = \"uniform\"\nlo = 0.9\nhi = 0.8\n").contains("`hi` = 0.8 must be above `lo` = 0.9"));
        assert!(msg("[[uncertain]]\nkey = \"charge.combustion_efficiency\"\ndistribution = \"uniform\"\nlo = 0.9\nmode = 0.8\n").contains("unknown field `mode`"));
        assert!(msg("[[uncertain]]\nkey = \"charge.combustion_efficiency\"\ndistribution = \"normal\"\nmean = 0.9\n").contains("`sd` is missing"));
        assert!(msg("[[uncertain]]\nkey = \"charge.combustion_efficiency\"\ndistribution = \"triangular\"\nlo = 0.8\nmode = 1.2\nhi = 1.0\n").contains("`mode` = 1.2 must lie in"));
        assert!(msg("[[uncertain]]\nkey = \"rings.top.name\"\ndistribution = \"uniform\"\nlo = 1\nhi = 2\n").contains("is not a number"));
        assert!(msg("[[uncertain]]\nkey = \"rings.top.crown\"\ndistribution = \"uniform\"\nlo = \"1 um\"\nhi = 2\n").contains("is not a plain number"));
        assert!(msg("x = 1\n").contains("unknown top-level key `x`"));
        assert!(msg("").contains("no `[[uncertain]]` entries"));
    }
}
