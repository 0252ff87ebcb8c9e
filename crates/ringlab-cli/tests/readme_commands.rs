//! Every command line the README shows works as written.
//!
//! The lines of the README's ```sh blocks that start with `ringlab ` are run, in order, with
//! the built binary, in one temporary folder. The README's paths are relative to the
//! repository root: the folder links the repository's `examples/` and `crates/` (the DOE
//! worked example reads its study file from `crates/ringlab-doe/examples/`), so those paths
//! resolve while every output lands in the temporary folder. Lines run in order because
//! later ones read what earlier ones wrote (`--resume`, `report`, `doe fit`).
//!
//! Rules, explicit so that nothing is skipped silently:
//! - `ringlab ARGS…`: run; a non-zero exit fails the test naming the line. With `--json`
//!   the standard output must be one JSON value.
//! - a trailing `> FILE` writes the standard output to FILE (in the temporary folder).
//! - `cargo …` lines (the quick start: build, run from source, test) are not run here:
//!   they would build or test the project from inside its own test.
//! - any other line fails the test, so a new kind of line needs a rule here first.
//!
//! Quoting follows the shell for what the README uses: "double" and 'single' quotes group
//! words, and `#` at the start of a word begins a comment.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Instant;

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The lines of the ```sh blocks, continuation lines (ending in `\`) joined.
fn sh_lines(readme: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut in_sh = false;
    let mut pending = String::new();
    for line in readme.lines() {
        let t = line.trim();
        if t.starts_with("```") {
            in_sh = !in_sh && t == "```sh";
            continue;
        }
        if !in_sh {
            continue;
        }
        if let Some(head) = t.strip_suffix('\\') {
            pending.push_str(head.trim_end());
            pending.push(' ');
            continue;
        }
        pending.push_str(t);
        let full = std::mem::take(&mut pending);
        if !full.trim().is_empty() {
            out.push(full.trim().to_string());
        }
    }
    out
}

/// Split a command line into words as the shell would for these lines (see the module
/// comment); `Err` names what it cannot read.
fn words(line: &str) -> Result<Vec<String>, String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut in_word = false;
    let mut chars = line.chars();
    while let Some(c) = chars.next() {
        match c {
            '"' | '\'' => {
                in_word = true;
                loop {
                    match chars.next() {
                        Some(q) if q == c => break,
                        Some(x) => cur.push(x),
                        None => return Err(format!("unclosed {c} quote")),
                    }
                }
            }
            '#' if !in_word => break,
            c if c.is_whitespace() => {
                if in_word {
                    out.push(std::mem::take(&mut cur));
                    in_word = false;
                }
            }
            '|' | ';' | '&' | '<' | '$' | '`' | '*' => return Err(format!("shell syntax `{c}` is not supported here")),
            c => {
                in_word = true;
                cur.push(c);
            }
        }
    }
    if in_word {
        out.push(cur);
    }
    Ok(out)
}

/// Link (or on other systems copy) a repository folder into the work folder.
fn link(from: &Path, to: &Path) {
    #[cfg(unix)]
    std::os::unix::fs::symlink(from, to).unwrap_or_else(|e| panic!("link {} -> {}: {e}", to.display(), from.display()));
    #[cfg(not(unix))]
    copy_dir(from, to);
}

#[cfg(not(unix))]
fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        let p = e.path();
        if p.file_name().is_some_and(|n| n == "target") {
            continue;
        }
        if p.is_dir() {
            copy_dir(&p, &to.join(e.file_name()));
        } else {
            std::fs::copy(&p, to.join(e.file_name())).unwrap();
        }
    }
}

/// Lock files and INCOMPLETE markers under `dir` (the linked repository folders are not
/// searched).
fn contract_leftovers(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let Ok(entries) = std::fs::read_dir(dir) else { return out };
    for e in entries.flatten() {
        let p = e.path();
        let Ok(meta) = std::fs::symlink_metadata(&p) else { continue };
        let name = e.file_name().to_string_lossy().to_string();
        if meta.is_dir() {
            out.extend(contract_leftovers(&p));
        } else if name == ".ringlab-lock" || name == "INCOMPLETE" {
            out.push(p);
        }
    }
    out
}

#[test]
fn readme_sh_parsing_follows_the_rules() {
    let text = "x\n```sh\nringlab a --b \"1 mm\" # c\ncargo x\nringlab d \\\n  --e 'f g'\n```\n```toml\nringlab no\n```\n";
    assert_eq!(sh_lines(text), ["ringlab a --b \"1 mm\" # c", "cargo x", "ringlab d --e 'f g'"]);
    assert_eq!(words("ringlab a --b \"1 mm\" # c").unwrap(), ["ringlab", "a", "--b", "1 mm"]);
    assert_eq!(words("ringlab g --group-by \"ring_(.)\" --t 75%").unwrap(), ["ringlab", "g", "--group-by", "ring_(.)", "--t", "75%"]);
    assert!(words("ringlab a | head").is_err());
    assert!(words("ringlab a \"open").is_err());
}

#[test]
fn every_readme_command_runs() {
    let readme = std::fs::read_to_string(repo().join("README.md")).expect("README.md at the repository root");
    let work = tempfile::tempdir().unwrap();
    for dir in ["examples", "crates"] {
        link(&repo().join(dir).canonicalize().unwrap(), &work.path().join(dir));
    }
    let mut failures = Vec::new();
    let mut ran = 0;
    let start = Instant::now();
    for line in sh_lines(&readme) {
        let mut w = match words(&line) {
            Ok(w) => w,
            Err(e) => {
                failures.push(format!("`{line}`: {e}"));
                continue;
            }
        };
        match w.first().map(String::as_str) {
            Some("ringlab") => {}
            // the quick start builds, runs and tests the project from source (module comment)
            Some("cargo") => continue,
            None => continue,
            Some(other) => {
                failures.push(format!("`{line}`: starts with `{other}`, neither `ringlab` nor `cargo`: give it a rule in this test"));
                continue;
            }
        }
        let stdout_file = match w.iter().position(|x| x == ">") {
            Some(i) if i + 2 == w.len() => {
                let f = w.pop();
                w.pop();
                f
            }
            Some(_) => {
                failures.push(format!("`{line}`: `>` must be followed by exactly one file at the end"));
                continue;
            }
            None => None,
        };
        let t0 = Instant::now();
        let o = Command::new(env!("CARGO_BIN_EXE_ringlab")).args(&w[1..]).current_dir(work.path()).stdin(Stdio::null()).output().expect("run the ringlab binary");
        ran += 1;
        eprintln!("{:>6.1} s  {line}", t0.elapsed().as_secs_f64());
        if !o.status.success() {
            let err = String::from_utf8_lossy(&o.stderr);
            let tail: Vec<&str> = err.lines().rev().take(12).collect::<Vec<_>>().into_iter().rev().collect();
            failures.push(format!("`{line}` exited with {}:\n{}", o.status, tail.join("\n")));
            continue;
        }
        if w.iter().any(|x| x == "--json") {
            if let Err(e) = serde_json::from_slice::<serde_json::Value>(&o.stdout) {
                failures.push(format!("`{line}`: --json printed no single JSON value ({e})"));
            }
        }
        if let Some(f) = stdout_file {
            std::fs::write(work.path().join(&f), &o.stdout).unwrap_or_else(|e| panic!("write {f}: {e}"));
        }
        // a study that finished leaves no lock and no INCOMPLETE marker anywhere
        for left in contract_leftovers(work.path()) {
            failures.push(format!("`{line}` finished but left `{}` behind", left.display()));
        }
    }
    eprintln!("{ran} README commands in {:.1} s", start.elapsed().as_secs_f64());
    // the README shows a command of every study; far fewer means the blocks were not found
    assert!(ran >= 15, "only {ran} `ringlab` lines found in the README's sh blocks");
    assert!(failures.is_empty(), "README commands that fail:\n\n{}", failures.join("\n\n"));
}
