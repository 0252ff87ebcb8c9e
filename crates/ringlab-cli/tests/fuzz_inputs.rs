//! A mutation fuzzer over every reader of user input (docs/reliability.md, "Fuzzing"): the
//! TOML configuration and schedule, pressure traces, dyno logs, roughness profiles (text and
//! SMD), GRR tables, bore distortions and the units parser. Each reader gets its seed corpus
//! (the shipped examples and test data) mutated at random — bytes flipped, spans deleted,
//! lines repeated, numbers replaced by extremes (1e308, nan, inf, 1e-320 …), punctuation
//! inserted, files cut short — and must answer every input with a value or an error, never a
//! panic. Parsed values are checked for what a reader promises (a configuration validates and
//! round-trips, a trace is finite).
//!
//! Deterministic (a fixed xorshift seed per target). `RINGLAB_FUZZ_ITERS=N` sets the inputs
//! per target (default 400, a few seconds in all); `scripts/fuzz.sh` runs a long campaign.

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};

struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        // xorshift64*
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn below(&mut self, n: usize) -> usize {
        if n == 0 {
            0
        } else {
            (self.next() % n as u64) as usize
        }
    }
}

const EXTREMES: &[&str] = &["1e308", "-1e308", "1e-320", "nan", "NaN", "inf", "-inf", "-0", "0", "99999999999999999999999", "1e400", "-1", "1e-300", "0x10", "1_000"];
const TOKENS: &[&str] = &[",", "\n", "\"", "=", "[", "]", "{", "}", "#", "\0", " mm", " bar", " um", "°", ";", "\t", "\r\n", "e", "-", ".", "[[", "]]", "'"];

/// One mutation of `input`.
fn mutate(rng: &mut Rng, input: &[u8]) -> Vec<u8> {
    let mut v = input.to_vec();
    for _ in 0..1 + rng.below(4) {
        match rng.below(7) {
            0 if !v.is_empty() => {
                let i = rng.below(v.len());
                v[i] = rng.next() as u8;
            }
            1 if !v.is_empty() => {
                let a = rng.below(v.len());
                let b = (a + 1 + rng.below(64)).min(v.len());
                v.drain(a..b);
            }
            2 => {
                // repeat a line
                let text = String::from_utf8_lossy(&v).to_string();
                let lines: Vec<&str> = text.lines().collect();
                if !lines.is_empty() {
                    let i = rng.below(lines.len());
                    let mut out: Vec<&str> = lines.clone();
                    for _ in 0..1 + rng.below(3) {
                        out.insert(i, lines[i]);
                    }
                    v = out.join("\n").into_bytes();
                }
            }
            3 => {
                // a number replaced by an extreme
                let starts: Vec<usize> = (0..v.len()).filter(|&i| v[i].is_ascii_digit() && (i == 0 || !v[i - 1].is_ascii_alphanumeric())).collect();
                if !starts.is_empty() {
                    let a = starts[rng.below(starts.len())];
                    let mut b = a;
                    while b < v.len() && (v[b].is_ascii_digit() || matches!(v[b], b'.' | b'e' | b'E' | b'-' | b'+')) {
                        b += 1;
                    }
                    let x = EXTREMES[rng.below(EXTREMES.len())];
                    v.splice(a..b, x.bytes());
                }
            }
            4 => {
                let i = rng.below(v.len() + 1);
                let t = TOKENS[rng.below(TOKENS.len())];
                v.splice(i..i, t.bytes());
            }
            5 if !v.is_empty() => {
                let n = rng.below(v.len());
                v.truncate(n);
            }
            _ => {
                // a long run of one byte (a huge number or string)
                let i = rng.below(v.len() + 1);
                let b = [b'9', b'a', b' ', b','][rng.below(4)];
                v.splice(i..i, std::iter::repeat_n(b, 1 + rng.below(2000)));
            }
        }
    }
    v
}

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn corpus(paths: &[&str]) -> Vec<Vec<u8>> {
    paths.iter().map(|p| std::fs::read(repo().join(p)).unwrap_or_else(|e| panic!("seed {p}: {e}"))).collect()
}

fn iterations() -> usize {
    std::env::var("RINGLAB_FUZZ_ITERS").ok().and_then(|s| s.parse().ok()).unwrap_or(400)
}

/// Feed `iterations()` mutated seeds to `target`; every panic is collected with its input.
fn fuzz(name: &str, seed: u64, seeds: &[Vec<u8>], target: impl Fn(&[u8])) {
    let mut rng = Rng(seed | 1);
    let mut panics = Vec::new();
    // the seeds themselves first
    for s in seeds {
        if catch_unwind(AssertUnwindSafe(|| target(s))).is_err() {
            panics.push(String::from_utf8_lossy(s).chars().take(200).collect::<String>());
        }
    }
    for _ in 0..iterations() {
        let s = &seeds[rng.below(seeds.len())];
        let input = mutate(&mut rng, s);
        if catch_unwind(AssertUnwindSafe(|| target(&input))).is_err() {
            panics.push(String::from_utf8_lossy(&input).chars().take(200).collect::<String>());
        }
    }
    assert!(panics.is_empty(), "{name}: {} inputs panicked; the first:\n{}", panics.len(), panics[0]);
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).to_string()
}

#[test]
fn configuration_reader() {
    let mut seeds = vec![ringlab_core::presets::find("ktm520").unwrap().toml.as_bytes().to_vec()];
    seeds.extend(corpus(&["crates/ringlab-doe/examples/cycle_top_ring.toml"]));
    fuzz("config", 0x5eed_0001, &seeds, |b| {
        if let Ok(cfg) = ringlab_core::Config::from_toml_str(&text(b), "fuzz.toml") {
            // what loads is valid and round-trips through its own TOML
            cfg.validate().expect("a loaded configuration validates");
            let again = ringlab_core::Config::from_toml_str(&cfg.to_toml_string().expect("serialises"), "again.toml").expect("its own TOML loads");
            assert_eq!(again.to_toml_string().ok(), cfg.to_toml_string().ok());
        }
    });
}

#[test]
fn schedule_reader() {
    let seeds = corpus(&["examples/short_schedule.toml"]);
    fuzz("schedule", 0x5eed_0002, &seeds, |b| {
        let _ = ringlab_core::schedule::Schedule::from_toml_str(&text(b), "fuzz.toml");
        let _ = ringlab_core::schedule::Schedule::from_csv_str(&text(b), "fuzz.csv");
    });
}

#[test]
fn pressure_trace_reader() {
    let seeds = corpus(&["examples/measured.csv"]);
    fuzz("trace", 0x5eed_0003, &seeds, |b| {
        if let Ok(t) = ringlab_core::cylinder::PressureTrace::from_csv(&text(b), "fuzz.csv") {
            let s = format!("{t:?}");
            assert!(!s.contains("NaN") && !s.contains("inf"), "a trace that loads is finite");
        }
    });
}

#[test]
fn dyno_log_reader() {
    let seeds = corpus(&["examples/dyno.csv", "crates/ringlab-metrology/tests/data/dyno_log.csv"]);
    fuzz("dyno", 0x5eed_0004, &seeds, |b| {
        if let Ok(log) = ringlab_metrology::dyno::parse_dyno_log(&text(b), Path::new("fuzz.csv"), None, None) {
            let steps = ringlab_metrology::dyno::per_step_stats(&log);
            let overall = ringlab_metrology::dyno::overall_stats(&log);
            let _ = ringlab_metrology::dyno::check_finite(Path::new("fuzz.csv"), &steps, &overall);
        }
    });
}

#[test]
fn roughness_profile_reader() {
    let seeds = corpus(&["examples/ring_N.csv", "crates/ringlab-metrology/tests/data/sine_profile.smd"]);
    fuzz("profile", 0x5eed_0005, &seeds, |b| {
        let opts = ringlab_metrology::read::ReadOptions::default();
        for origin in ["fuzz.csv", "fuzz.smd"] {
            if let Ok(p) = ringlab_metrology::read::parse_profile(b, Path::new(origin), &opts) {
                // a profile that reads is analysed without a panic (an error is an answer)
                let _ = ringlab_metrology::analysis::analyse(&p.profile, &ringlab_metrology::analysis::RoughOptions::default());
            }
        }
    });
}

#[test]
fn grr_table_reader() {
    let seeds = corpus(&["examples/grr.csv", "crates/ringlab-metrology/tests/data/grr_hand.csv"]);
    fuzz("grr", 0x5eed_0006, &seeds, |b| {
        if let Ok(d) = ringlab_metrology::grr::parse_grr_csv(&text(b), Path::new("fuzz.csv")) {
            let _ = ringlab_metrology::grr::grr_anova(&d, None);
            let _ = ringlab_metrology::grr::grr_range(&d, None);
        }
    });
}

#[test]
fn bore_distortion_reader() {
    let seeds = corpus(&["examples/bore_distortion.csv"]);
    fuzz("distortion", 0x5eed_0007, &seeds, |b| {
        let _ = ringlab_ring::conform::parse_distortion_csv(&text(b), Path::new("fuzz.csv"));
    });
}

#[test]
fn units_parser() {
    let seeds: Vec<Vec<u8>> = ["95 mm", "0.5 deg", "5 bar", "1.2e-3 Pa s", "20 degC", "7000 rpm", "75%", "1e-6 m^2", "3.5 um"].iter().map(|s| s.as_bytes().to_vec()).collect();
    use ringlab_common::Dim;
    fuzz("units", 0x5eed_0008, &seeds, |b| {
        let t = text(b);
        for d in [Dim::Length, Dim::Pressure, Dim::Temperature, Dim::Angle, Dim::DynamicViscosity, Dim::Dimensionless, Dim::AngularVelocity] {
            if let Ok(v) = ringlab_common::parse_quantity(&t, d) {
                assert!(v.is_finite(), "`{t}` parsed to {v}");
            }
        }
    });
}
