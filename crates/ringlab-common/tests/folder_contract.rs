//! The output-folder contract (docs/reliability.md, "Output folders"): lock, manifest,
//! `INCOMPLETE` marker, `--force` removing only what ringlab wrote.

use ringlab_common::folder::{INCOMPLETE_MARKER, LOCK_FILE, MANIFEST_FILE};
use ringlab_common::{Existing, OutputDir, OutputError, Table};
use std::fs;
use std::path::Path;

fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().to_string()).collect();
    v.sort();
    v
}

fn manifest(dir: &Path) -> Vec<String> {
    serde_json::from_str(&fs::read_to_string(dir.join(MANIFEST_FILE)).unwrap()).unwrap()
}

#[test]
fn a_claimed_folder_is_locked_marked_and_listed_until_it_finishes() {
    let d = tempfile::tempdir().unwrap();
    let root = d.path().join("run");
    let out = OutputDir::claim(&root, Existing::Refuse).unwrap();
    assert!(root.join(LOCK_FILE).exists() && root.join(INCOMPLETE_MARKER).exists());
    out.write_bytes("a.txt", b"1").unwrap();
    let sub = out.subdir("variant").unwrap();
    sub.write_table("steps.csv", &Table::new(["x"])).unwrap();
    // a plot writer takes the path and writes the file itself
    fs::write(sub.file("plot.svg"), "<svg/>").unwrap();
    // a second study into the same folder while the first runs is refused
    match OutputDir::claim(&root, Existing::Overwrite) {
        Err(OutputError::Locked { pid, .. }) => assert_eq!(pid, std::process::id()),
        other => panic!("expected a lock error, got {other:?}"),
    }
    out.complete().unwrap();
    assert!(!root.join(INCOMPLETE_MARKER).exists());
    assert_eq!(manifest(&root), ["a.txt", "variant/plot.svg", "variant/steps.csv"]);
    drop(sub);
    assert!(root.join(LOCK_FILE).exists(), "the sub-folder shares the claim; the root still holds it");
    drop(out);
    assert!(!root.join(LOCK_FILE).exists());
}

#[test]
fn force_removes_what_ringlab_wrote_and_nothing_else() {
    let d = tempfile::tempdir().unwrap();
    let root = d.path().join("run");
    {
        let out = OutputDir::claim(&root, Existing::Refuse).unwrap();
        out.write_bytes("old.png", b"x").unwrap();
        out.subdir("uncoated").unwrap().write_bytes("steps.csv", b"x").unwrap();
        out.subdir("kept").unwrap().write_bytes("steps.csv", b"x").unwrap();
        out.complete().unwrap();
    }
    // the user's own files beside and inside the results
    fs::write(root.join("notes.md"), "mine").unwrap();
    fs::write(root.join("kept").join("mine.txt"), "mine").unwrap();
    assert!(matches!(OutputDir::claim(&root, Existing::Refuse), Err(OutputError::Exists(_))));
    let out = OutputDir::claim(&root, Existing::Overwrite).unwrap();
    assert_eq!(names(&root), [".ringlab-lock", ".ringlab-manifest.json", "INCOMPLETE", "kept", "notes.md"]);
    assert_eq!(names(&root.join("kept")), ["mine.txt"]);
    assert_eq!(manifest(&root), [INCOMPLETE_MARKER]);
    drop(out);
}

#[test]
fn resume_keeps_the_files_and_the_manifest() {
    let d = tempfile::tempdir().unwrap();
    let root = d.path().join("run");
    drop(OutputDir::claim(&root, Existing::Refuse).unwrap().write_bytes("step1.csv", b"x").unwrap());
    // killed before it finished: the marker stays
    assert!(root.join(INCOMPLETE_MARKER).exists());
    let out = OutputDir::claim(&root, Existing::Resume).unwrap();
    out.write_bytes("step2.csv", b"x").unwrap();
    out.complete().unwrap();
    assert_eq!(manifest(&root), ["step1.csv", "step2.csv"]);
    assert!(root.join("step1.csv").exists());
}

#[test]
fn a_dead_runs_lock_and_temporaries_are_taken_over() {
    let d = tempfile::tempdir().unwrap();
    let root = d.path().join("run");
    fs::create_dir(&root).unwrap();
    // 4194305 is above Linux's largest process id: that process has ended
    fs::write(root.join(LOCK_FILE), "4194305\n").unwrap();
    fs::write(root.join(".cycle.csv.tmp-4194305"), "half").unwrap();
    let out = OutputDir::claim(&root, Existing::Resume).unwrap();
    assert_eq!(fs::read_to_string(root.join(LOCK_FILE)).unwrap().trim(), std::process::id().to_string());
    assert!(!root.join(".cycle.csv.tmp-4194305").exists());
    drop(out);
}

#[test]
fn a_manifest_cannot_point_outside_its_folder() {
    let d = tempfile::tempdir().unwrap();
    let root = d.path().join("run");
    fs::create_dir(&root).unwrap();
    let victim = d.path().join("victim.txt");
    fs::write(&victim, "keep me").unwrap();
    fs::write(root.join(MANIFEST_FILE), r#"["../victim.txt", "/tmp/nothing", "ok.txt"]"#).unwrap();
    fs::write(root.join("ok.txt"), "ringlab's").unwrap();
    drop(OutputDir::claim(&root, Existing::Overwrite).unwrap());
    assert!(victim.exists());
    assert!(!root.join("ok.txt").exists());
    // a damaged manifest is an error that names it, not a guess
    fs::write(root.join(MANIFEST_FILE), "not json").unwrap();
    let e = OutputDir::claim(&root, Existing::Overwrite).unwrap_err().to_string();
    assert!(e.contains(MANIFEST_FILE), "{e}");
    assert!(!root.join(LOCK_FILE).exists(), "the lock is released on the error path");
}

#[test]
fn a_plain_folder_has_no_contract_files() {
    let d = tempfile::tempdir().unwrap();
    let out = OutputDir::prepare(d.path().join("p"), Existing::Refuse).unwrap();
    out.write_bytes("a", b"1").unwrap();
    out.complete().unwrap();
    assert_eq!(names(out.path()), ["a"]);
}

#[test]
fn threads_writing_one_folder_all_reach_the_manifest() {
    let d = tempfile::tempdir().unwrap();
    let root = d.path().join("run");
    let out = OutputDir::claim(&root, Existing::Refuse).unwrap();
    std::thread::scope(|s| {
        for t in 0..8 {
            let o = out.clone();
            s.spawn(move || {
                for i in 0..20 {
                    o.write_bytes(&format!("f{t}-{i}.txt"), b"x").unwrap();
                }
            });
        }
    });
    out.complete().unwrap();
    assert_eq!(manifest(&root).len(), 160);
    assert!(names(&root).iter().all(|n| !n.contains(".tmp-")));
}
