//! Checkpoints: a run killed (SIGKILL) or stopped (SIGINT) at a random moment and resumed ends
//! with the same answers as an uninterrupted one: bitwise for conduction, within a stated
//! tolerance for melt flow (the resumed run re-sorts its particles once); damaged, cut, foreign
//! and future checkpoints are refused.

use crate::common;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn out_dir(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ebweld"))
        .args(args)
        .current_dir(root())
        .output()
        .expect("run ebweld")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// The conduction case: the valid block with VTK frames and an output (and checkpoint) every
/// 10 ms, at the default picture width, so that the run lasts tens of seconds on lavapipe and
/// a signal a few seconds after its first checkpoint lands within it.
fn block_case(dir: &Path) -> PathBuf {
    let text = std::fs::read_to_string(root().join("tests/cases/valid_block.toml"))
        .unwrap()
        .replace("image_width = 160", "image_width = 1200")
        + "\nvtk = true\ninterval = 0.01\n"; // into its last table, [output]
    let p = dir.join("block.toml");
    std::fs::write(&p, text).unwrap();
    p
}

/// Starts `ebweld run CASE --out OUT ARGS`, waits until its first checkpoint exists, then
/// `delay` more, and sends `signal`; returns the exit status.
fn interrupt(case: &Path, out: &Path, args: &[&str], signal: &str, delay: Duration) -> Option<i32> {
    let child = Command::new(env!("CARGO_BIN_EXE_ebweld"))
        .args(["run", case.to_str().unwrap(), "--quiet", "--out"])
        .arg(out)
        .args(args)
        .current_dir(root())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let start = Instant::now();
    let has_checkpoint = || {
        std::fs::read_dir(out)
            .into_iter()
            .flatten()
            .flatten()
            .any(|e| e.file_name().to_string_lossy().ends_with(".ebck"))
    };
    while !has_checkpoint() {
        assert!(start.elapsed().as_secs() < 300, "no checkpoint after 300 s");
        std::thread::sleep(Duration::from_millis(10));
    }
    std::thread::sleep(delay);
    let _ = Command::new("kill")
        .args([signal, &child.id().to_string()])
        .status();
    let o = child.wait_with_output().unwrap();
    println!(
        "{signal} after the first checkpoint + {delay:?}: exit {:?}",
        o.status.code()
    );
    o.status.code()
}

/// summary.json without what depends on the wall clock.
fn answers(out: &Path) -> serde_json::Value {
    let mut s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let m = s.as_object_mut().unwrap();
    for k in ["wall_time_s", "particle_steps_per_second", "kernel_seconds"] {
        m.remove(k);
    }
    s
}

fn same_files(a: &Path, b: &Path, files: &[&str]) {
    for f in files {
        let (x, y) = (
            std::fs::read(a.join(f)).unwrap(),
            std::fs::read(b.join(f)).unwrap(),
        );
        assert!(
            x == y,
            "{f} differs between the uninterrupted and the resumed run"
        );
    }
}

#[test]
fn killed_or_stopped_conduction_runs_resume_bitwise() {
    let dir = out_dir("checkpoint_block");
    let case = block_case(&dir);
    let cs = case.to_str().unwrap();
    let whole = dir.join("whole");
    let started = Instant::now();
    let o = run(&["run", cs, "--quiet", "--out", whole.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    // A random moment within the run: its first checkpoint comes early, so 0.4 of the whole
    // run's wall time after it is still within the run on a slow host or a fast one (2 s for
    // the whole run on a fast day, over 10 s on a slow one).
    let span = 0.4 * started.elapsed().as_secs_f64();
    let mut rng = common::Rng::new(7);
    for signal in ["-KILL", "-INT"] {
        let cut = dir.join(format!("cut{signal}"));
        let mut delay = Duration::from_secs_f64(rng.f64() * span);
        let mut code = interrupt(&case, &cut, &[], signal, delay);
        // A kill after the run's end would resume nothing: sooner, on a host faster than the
        // whole run's was.
        for _ in 0..3 {
            if !(signal == "-KILL" && code == Some(0)) {
                break;
            }
            std::fs::remove_dir_all(&cut).unwrap();
            delay /= 4;
            code = interrupt(&case, &cut, &[], signal, delay);
        }
        if signal == "-INT" && code != Some(0) {
            assert_eq!(code, Some(130), "SIGINT exits 130");
        }
        if signal == "-KILL" {
            assert_eq!(code, None, "the run ended before SIGKILL reached it");
        }
        let o = run(&[
            "run",
            cs,
            "--quiet",
            "--resume",
            "--out",
            cut.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "resume: {}", stderr(&o));
        assert_eq!(
            answers(&whole),
            answers(&cut),
            "summary.json after {signal}"
        );
        let frames = std::fs::read_dir(whole.join("vtk")).unwrap().count();
        let last = format!("vtk/particles_{:04}.vtu", frames - 2);
        same_files(
            &whole,
            &cut,
            &["series.csv", "weld.csv", "vtk/particles.pvd", &last],
        );
        println!("{signal}: resumed run bitwise equal (summary, series, weld, {last})");
    }
}

#[test]
fn a_stopped_flow_run_resumes_within_its_tolerance() {
    let dir = out_dir("checkpoint_gap");
    let sets = [
        "--set",
        "numerics.end_time=0.04",
        "--set",
        "output.interval=0.01",
    ];
    let whole = dir.join("whole");
    let mut args = vec!["run", "cases/iron_gap_ci.toml", "--quiet", "--out"];
    args.push(whole.to_str().unwrap());
    args.extend(sets);
    let o = run(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    let cut = dir.join("cut");
    let code = interrupt(
        &root().join("cases/iron_gap_ci.toml"),
        &cut,
        &sets,
        "-INT",
        Duration::from_millis(3000),
    );
    assert!(code == Some(130) || code == Some(0), "exit {code:?}");
    let mut args = vec![
        "run",
        "cases/iron_gap_ci.toml",
        "--quiet",
        "--resume",
        "--out",
    ];
    args.push(cut.to_str().unwrap());
    args.extend(sets);
    let o = run(&args);
    assert!(o.status.success(), "resume: {}", stderr(&o));
    let (a, b) = (answers(&whole), answers(&cut));
    let mut worst = 0.0f64;
    for (sec, key) in [
        ("weld", "penetration_depth_m"),
        ("weld", "width_m"),
        ("weld", "fusion_area_m2"),
        ("energy", "absorbed_J"),
        ("energy", "enthalpy_change_J"),
    ] {
        let (x, y) = (a[sec][key].as_f64().unwrap(), b[sec][key].as_f64().unwrap());
        let rel = (x - y).abs() / x.abs().max(1e-30);
        println!("flow resume: {sec}.{key} {x:.9e} vs {y:.9e}: {rel:.2e} apart");
        worst = worst.max(rel);
    }
    // Measured 3e-5 (the re-sort changes the order of the sums once).
    assert!(worst <= 1e-3, "resumed flow answers {worst:.2e} apart");
    assert_eq!(a["flow"]["steps"], b["flow"]["steps"]);
}

/// FNV-1a as the format defines it, to forge a future version.
fn fnv1a(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf29ce484222325;
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x100000001b3);
    }
    h
}

#[test]
fn damaged_foreign_and_future_checkpoints_are_refused() {
    let dir = out_dir("checkpoint_bad");
    let case = block_case(&dir);
    let cs = case.to_str().unwrap();
    let good = dir.join("good");
    let o = run(&["run", cs, "--quiet", "--out", good.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let newest = std::fs::read_dir(&good)
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "ebck"))
        .max()
        .unwrap();
    let bytes = std::fs::read(&newest).unwrap();
    let mut flipped = bytes.clone();
    flipped[bytes.len() / 2] ^= 0x10;
    let truncated = bytes[..bytes.len() * 2 / 3].to_vec();
    // A future format: the header's version raised and the checksum made to match.
    let hlen = u32::from_le_bytes(bytes[8..12].try_into().unwrap()) as usize;
    let header = String::from_utf8(bytes[12..12 + hlen].to_vec()).unwrap();
    let future_header = header.replace("\"format\":1", "\"format\":9");
    assert_ne!(header, future_header);
    let mut future = bytes[..8].to_vec();
    future.extend_from_slice(&(future_header.len() as u32).to_le_bytes());
    future.extend_from_slice(future_header.as_bytes());
    future.extend_from_slice(&bytes[12 + hlen..bytes.len() - 8]);
    let sum = fnv1a(&future);
    future.extend_from_slice(&sum.to_le_bytes());
    for (name, data, why, other_case) in [
        ("flipped", flipped, "checksum", false),
        ("truncated", truncated, "checksum", false),
        ("future", future, "newer ebweld", false),
        ("foreign", bytes.clone(), "another case", true),
    ] {
        let d = dir.join(name);
        std::fs::create_dir_all(&d).unwrap();
        std::fs::write(d.join("checkpoint_000000.ebck"), data).unwrap();
        let mut args = vec!["run", cs, "--quiet", "--resume", "--out"];
        args.push(d.to_str().unwrap());
        if other_case {
            args.extend(["--set", "beam.power=510"]);
        }
        let o = run(&args);
        let err = stderr(&o);
        println!(
            "{name}: exit {:?}: {}",
            o.status.code(),
            err.trim().replace('\n', " | ")
        );
        assert_eq!(o.status.code(), Some(2), "{name}: {err}");
        assert!(err.contains(why), "{name}: {err}");
        assert!(!d.join("summary.json").exists(), "{name}: it ran");
    }
}
