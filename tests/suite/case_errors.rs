//! Every broken case file is refused by `ebweld check` with exit status 2 and a message that
//! names the key (each file's first line says which), never a panic.

use std::process::Command;

fn check(path: &std::path::Path) -> (i32, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_ebweld"))
        .arg("check")
        .arg(path)
        .output()
        .expect("run ebweld");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// The first line of `text` that contains `what` (printed), or a panic showing `text`.
fn line_with<'a>(text: &'a str, what: &str) -> &'a str {
    let line = text
        .lines()
        .find(|l| l.contains(what))
        .unwrap_or_else(|| panic!("no line with {what:?} in:\n{text}"));
    println!("{line}");
    line
}

/// `ebweld check ARGS...` from the repository root, which must succeed: its stdout.
fn check_ok(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_ebweld"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .arg("check")
        .args(args)
        .output()
        .expect("run ebweld");
    assert!(out.status.success(), "check {args:?} failed");
    String::from_utf8_lossy(&out.stdout).into_owned()
}

#[test]
fn broken_cases_are_refused_with_the_key_named() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/cases/broken");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    assert!(files.len() >= 50, "expected the whole set of broken cases");
    // Files that cannot carry a first line saying what they break.
    let named = [("empty.toml", "domain"), ("binary_garbage.toml", "case")];
    for f in files {
        let name = f.file_name().unwrap().to_string_lossy().into_owned();
        let text = String::from_utf8_lossy(&std::fs::read(&f).unwrap()).into_owned();
        let expect = named
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, k)| k.to_string())
            .or_else(|| {
                let l = text.lines().next()?;
                Some(l.strip_prefix("# expect: ")?.trim().to_owned())
            })
            .unwrap_or_else(|| panic!("{}: first line must be '# expect: KEY'", f.display()));
        let (code, err) = check(&f);
        println!(
            "{}: exit {code}: {}",
            f.file_name().unwrap().to_string_lossy(),
            err.trim()
        );
        assert_eq!(code, 2, "{}: exit status", f.display());
        assert!(!err.contains("panicked"), "{}: panicked", f.display());
        assert!(
            err.contains(&format!("{expect}:")),
            "{}: message does not name {expect}: {err}",
            f.display()
        );
        assert!(
            err.contains(".toml:"),
            "{}: no file and line in {err}",
            f.display()
        );
    }
}

#[test]
fn the_valid_base_case_passes() {
    let f = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/cases/valid_block.toml");
    let (code, err) = check(&f);
    assert_eq!(code, 0, "{err}");
}

/// Every case shipped in cases/ is valid.
#[test]
fn the_shipped_cases_pass() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("cases");
    let mut n = 0;
    for e in std::fs::read_dir(&dir).unwrap() {
        let f = e.unwrap().path();
        if f.extension().is_some_and(|x| x == "toml") {
            let (code, err) = check(&f);
            println!("{}: exit {code}", f.display());
            assert_eq!(code, 0, "{}: {err}", f.display());
            n += 1;
        }
    }
    assert!(n >= 5, "expected the shipped cases, found {n}");
}

#[test]
fn a_missing_file_is_bad_input_not_a_panic() {
    let (code, err) = check(std::path::Path::new("/nonexistent/case.toml"));
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("/nonexistent/case.toml"));
}

/// wgpu's GL backend gives other answers from the same kernels (llvmpipe's GL: the conduction
/// CI weld 8.85 mm deep against 7.92 mm on Vulkan), so a run restricted to it must stop with a
/// GPU error (exit 4) and produce no answer, whether or not the machine has a GL driver.
#[test]
fn the_gl_backend_is_refused_not_run() {
    let dir = std::env::temp_dir().join("ebweld-gl-refused");
    // An earlier run's outputs must not stand in for this one's.
    let _ = std::fs::remove_dir_all(&dir);
    let case = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("cases/iron_nogap_ci.toml");
    let out = Command::new(env!("CARGO_BIN_EXE_ebweld"))
        .args(["run", "--quiet", "--out"])
        .arg(&dir)
        .arg(case)
        .env("WGPU_BACKEND", "gl")
        .output()
        .expect("run ebweld");
    let err = String::from_utf8_lossy(&out.stderr);
    println!("exit {:?}: {}", out.status.code(), err.trim());
    assert_eq!(out.status.code(), Some(4), "exit status");
    assert!(err.contains("Vulkan, Metal or DX12"), "message: {err}");
    assert!(!dir.join("summary.json").exists(), "a GL run wrote answers");
}

/// A benchmark size past what the adapter binds is refused before anything is allocated (it
/// failed in wgpu's validation at the first bind group, exit 4), with the most it can take.
#[test]
fn a_bench_size_past_the_adapters_binding_is_refused() {
    let out = Command::new(env!("CARGO_BIN_EXE_ebweld"))
        .args(["bench", "--only", "heat", "--sizes", "100000,4000000000"])
        .output()
        .expect("run ebweld");
    let err = String::from_utf8_lossy(&out.stderr);
    println!("exit {:?}: {}", out.status.code(), err.trim());
    assert_eq!(out.status.code(), Some(2), "exit status");
    assert!(
        err.contains("--sizes") && err.contains("at most"),
        "message: {err}"
    );
}

/// Under the "metal" model `check` says how far the melt's density swings under the capillary
/// pressure at the curvature's clamp (2 sigma / h over rho c0^2, at the liquid's lightest) and
/// which sound speed brings it to 1%; under "seed" (no surface tension) it says nothing of it.
#[test]
fn check_reports_the_capillary_compression_under_the_metal_model() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let run = |model: &str| {
        check_ok(&[
            "cases/iron_gap_ci.toml",
            "--set",
            &format!("flow.model={model}"),
        ])
    };
    let text = std::fs::read_to_string(root.join("cases/iron_gap_ci.toml")).unwrap();
    let text = ebweld::study::keys::set_word(&text, "flow.model", "metal").unwrap();
    let c = ebweld::case::from_str(&text, "iron_gap_ci.toml").unwrap();
    let iron = c.materials.iter().find(|m| m.name == "iron").unwrap();
    let c0 = ebweld::estimate::sound_speed(&c);
    // At the liquid's lightest (at boiling) and with its largest surface tension.
    let rho = iron.reference_density(iron.boiling_temperature, 1.0);
    let sigma = iron
        .surface_tension_at(iron.melting_temperature)
        .max(iron.surface_tension_at(iron.boiling_temperature));
    let pressure = 2.0 * sigma / c.h;
    let swing = pressure / (rho * c0 * c0);
    let needed = (pressure / (0.01 * rho)).sqrt();
    let metal = run("metal");
    let line = line_with(&metal, "capillary pressure");
    assert!(
        line.contains(&format!("{:.3} kPa", pressure * 1e-3)),
        "{line}"
    );
    assert!(line.contains(&format!("{:.1}%", swing * 100.0)), "{line}");
    assert!(line.contains(&format!("{needed:.1} m/s")), "{line}");
    assert!(!run("seed").contains("capillary pressure"));
}

/// `check` says how many spacings the cone's radius spans and warns under
/// `ebweld::case::RESOLVED_CONE_SPACINGS` (the narrow cone's 1.2), not at the no-gap CI weld's
/// 2.0 or the gap CI weld's 4.0.
#[test]
fn check_warns_when_the_cone_is_too_narrow_for_its_spacing() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let run = |case: &str| check_ok(&[case]);
    let narrow = run("tests/cases/narrow_cone.toml");
    let beam = line_with(&narrow, "beam:");
    assert!(
        beam.contains("spot radius 0.6 mm (1.20 spacings)"),
        "{beam}"
    );
    // and what the beam does where the cone's metal has boiled off (beam.void)
    assert!(beam.ends_with("boiled off: \"wall\""), "{beam}");
    let share = check_ok(&["tests/cases/narrow_cone.toml", "--set", "beam.void=share"]);
    let beam = line_with(&share, "beam:");
    assert!(beam.ends_with("boiled off: \"share\""), "{beam}");
    // and how the answers read the fusion field (weld.reading)
    let read = line_with(&narrow, "weld answers:");
    assert!(read.contains("read by \"shepard\""), "{read}");
    let quadratic = check_ok(&[
        "tests/cases/narrow_cone.toml",
        "--set",
        "weld.reading=quadratic",
    ]);
    let read = line_with(&quadratic, "weld answers:");
    assert!(read.contains("read by \"quadratic\""), "{read}");
    let warning = line_with(&narrow, "warning:");
    assert!(
        warning.contains("1.20 spacings") && warning.contains("3.000e-4 m"),
        "{warning}"
    );
    // The warning names the band that resolves the cone, and with it the warning goes.
    assert!(warning.contains("beam.refine = 1 at this dx"), "{warning}");
    let band = check_ok(&["tests/cases/narrow_cone.toml", "--set", "beam.refine=1"]);
    assert!(!band.contains("warning:"), "{band}");
    let beam = line_with(&band, "spot radius");
    assert!(beam.contains("(2.40 spacings)"), "{beam}");
    // `run` warns as it starts, and its report and summary.json carry the radius and warning.
    let out = std::env::temp_dir().join("ebweld_narrow_cone_warning");
    let o = Command::new(env!("CARGO_BIN_EXE_ebweld"))
        .current_dir(root)
        .args(["run", "tests/cases/narrow_cone.toml", "--quiet", "--out"])
        .arg(&out)
        .args(["--set", "numerics.end_time=0.01"])
        .output()
        .expect("run ebweld");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (stdout, stderr) = (
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr),
    );
    assert!(
        stderr.contains("warning: the beam's spot radius is 1.20 spacings"),
        "{stderr}"
    );
    assert!(
        stdout.contains("warning: the beam's spot radius is 1.20 spacings"),
        "{stdout}"
    );
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let r = summary["cone_radius_spacings"].as_f64().unwrap();
    assert!((r - 1.2).abs() < 1e-9, "{r}");
    assert_eq!(summary["beam_void"], "wall");
    assert!(stdout.contains("(beam.void = \"wall\")"), "{stdout}");
    assert!(summary["narrow_cone_warning"]
        .as_str()
        .unwrap()
        .contains("3.000e-4 m"));
    for case in ["cases/iron_nogap_ci.toml", "cases/iron_gap_ci.toml"] {
        let text = run(case);
        assert!(!text.contains("warning:"), "{case}:\n{text}");
    }
    // A spacing that a ratio gave, a few parts in 1e9 off 0.5 mm (1 mm / 1.41421356^2): the
    // 1 mm cone is 2 spacings, not "2.00 spacings (under 2)".
    let text = check_ok(&[
        "cases/iron_nogap.toml",
        "--set",
        "numerics.dx=0.000500000002",
    ]);
    assert!(!text.contains("warning:"), "{text}");
}

/// `beam.refine` cuts the plates along their own lattice lines as a case that cuts them by hand
/// does: the narrow cone with a band 1 mm either side of the joint has, particle for particle and
/// level for level, the lattice of tests/cases/narrow_cone_refined.toml (so the same weld: the
/// narrow cone's refined test in weld_cases runs the key).
#[test]
fn the_beams_refined_band_is_the_hand_cut_plates_particle_for_particle() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let read = |f: &str| std::fs::read_to_string(root.join(f)).unwrap();
    let mut text = read("tests/cases/narrow_cone.toml");
    text = ebweld::study::keys::set(&text, "beam.refine", 1.0).unwrap();
    text = ebweld::study::keys::set(&text, "beam.refine_half_width", 0.001).unwrap();
    let band = ebweld::case::from_str(&text, "narrow_cone.toml + beam.refine").unwrap();
    let hand = ebweld::case::from_str(
        &read("tests/cases/narrow_cone_refined.toml"),
        "narrow_cone_refined.toml",
    )
    .unwrap();
    let lattice = |c: &ebweld::case::Case| -> Vec<([f64; 3], u32)> {
        c.bodies
            .iter()
            .flat_map(|b| b.lattice().map(move |p| (p, b.level)))
            .collect()
    };
    let (a, b) = (lattice(&band), lattice(&hand));
    assert_eq!(a.len(), b.len());
    let worst = a
        .iter()
        .zip(&b)
        .map(|((p, la), (q, lb))| {
            assert_eq!(la, lb);
            (0..3).map(|k| (p[k] - q[k]).abs()).fold(0.0, f64::max)
        })
        .fold(0.0, f64::max);
    println!(
        "beam.refine = 1 over 1 mm: {} particles in {} bodies, at most {worst:.1e} m from the \
         hand-cut plates'",
        a.len(),
        band.bodies.len()
    );
    assert!(worst < 1e-12, "{worst}");
    assert_eq!(band.particles(), 3648);
}
