//! ebweld's files read by tools that share no code with it: the VTU particle file through
//! Python's meshio, report.html rendered by a real headless browser (Chromium). Both tools are
//! installed by test.sh (scripts/test_tools.sh); a missing tool fails the test, never skips it.

use crate::common;

use ebweld::output::pictures::{PHASES, ZONES};
use std::path::{Path, PathBuf};
use std::process::Command;

/// Two blocks side by side, 300 K and 1200 K (below melting), run for two heat steps with VTK
/// frames; returns the output directory. The hot block holds the domain's middle, where the
/// pictures cut the macrosection.
fn run_two_blocks(name: &str) -> PathBuf {
    let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&out);
    std::fs::create_dir_all(&out).unwrap();
    let text = format!(
        r#"
title = "two blocks, 300 K and 1200 K"
[domain]
min = [0.0, 0.0, 0.0]
max = [4.0e-3, 2.0e-3, 2.0e-3]
{mat}
[[body]]
name = "cold"
min = [0.5e-3, 0.5e-3, 0.5e-3]
max = [1.5e-3, 1.5e-3, 1.5e-3]
material = "m"
initial_temperature = 300.0

[[body]]
name = "hot"
min = [1.5e-3, 0.5e-3, 0.5e-3]
max = [3.5e-3, 1.5e-3, 1.5e-3]
material = "m"
initial_temperature = 1200.0

[numerics]
dx = 2.5e-4
end_time = 2e-3
heat_dt = 1e-3

[output]
vtk = true
interval = 1e-3
"#,
        mat = common::constant_material_phases(
            "m",
            8000.0,
            (500.0, 50.0),
            (500.0, 50.0),
            1800.0,
            2.5e5
        ),
    );
    let case = out.join("blocks.toml");
    std::fs::write(&case, text).unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_ebweld"))
        .args([
            "run",
            case.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--quiet",
        ])
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "ebweld run failed: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    out
}

fn python() -> String {
    let p = std::env::var("EBWELD_PYTHON")
        .unwrap_or_else(|_| format!("{}/target/pyenv/bin/python", env!("CARGO_MANIFEST_DIR")));
    assert!(
        Path::new(&p).exists(),
        "no Python with meshio at {p}: run ./test.sh (scripts/test_tools.sh installs it)"
    );
    p
}

#[test]
fn vtu_reads_back_through_meshio_with_every_field() {
    let out = run_two_blocks("readers_vtu");
    let vtu = out.join("vtk/particles_0002.vtu");
    let script = r#"
import json, sys
import meshio
import numpy as np
m = meshio.read(sys.argv[1])
pd = m.point_data
t = np.asarray(pd["temperature"]).ravel()
body = np.asarray(pd["body"]).ravel()
print(json.dumps({
    "points": int(m.points.shape[0]),
    "lo": m.points.min(axis=0).tolist(),
    "hi": m.points.max(axis=0).tolist(),
    "fields": sorted(pd.keys()),
    "cells": int(sum(len(c.data) for c in m.cells)),
    "t_cold_max": float(t[body == 0].max()),
    "t_hot_min": float(t[body == 1].min()),
    "bodies": [int((body == 0).sum()), int((body == 1).sum())],
    "velocity_components": int(np.asarray(pd["velocity"]).shape[1]),
}))
"#;
    let o = Command::new(python())
        .args(["-c", script, vtu.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "meshio could not read {}: {}",
        vtu.display(),
        String::from_utf8_lossy(&o.stderr)
    );
    let text = String::from_utf8_lossy(&o.stdout);
    println!("meshio read: {text}");
    let v: serde_json::Value = serde_json::from_str(text.trim()).unwrap();
    // 4 x 4 x 4 and 8 x 4 x 4 particles at 0.25 mm.
    assert_eq!(v["points"], 192);
    assert_eq!(v["cells"], 192);
    assert_eq!(v["bodies"], serde_json::json!([64, 128]));
    for f in [
        "temperature",
        "phase",
        "velocity",
        "density",
        "pressure",
        "peak_temperature",
        "liquid_fraction",
        "body",
        "refine",
    ] {
        assert!(
            v["fields"].as_array().unwrap().iter().any(|x| x == f),
            "field {f} missing"
        );
    }
    assert_eq!(v["velocity_components"], 3);
    // Particle centres half a spacing inside the blocks' faces.
    let (lo, hi) = (&v["lo"], &v["hi"]);
    let want_lo = [0.625e-3, 0.625e-3, 0.625e-3];
    let want_hi = [3.375e-3, 1.375e-3, 1.375e-3];
    for a in 0..3 {
        assert!(
            (lo[a].as_f64().unwrap() - want_lo[a]).abs() < 1e-7,
            "lo {lo}"
        );
        assert!(
            (hi[a].as_f64().unwrap() - want_hi[a]).abs() < 1e-7,
            "hi {hi}"
        );
    }
    // After 2 ms of conduction the blocks have exchanged heat but not crossed over.
    let (cold, hot) = (
        v["t_cold_max"].as_f64().unwrap(),
        v["t_hot_min"].as_f64().unwrap(),
    );
    assert!(
        cold > 300.0 && cold < 750.0 && hot < 1200.0 && hot > 750.0,
        "{cold} {hot}"
    );
}

fn browser() -> String {
    for b in ["chromium-headless-shell", "chromium"] {
        if Command::new("sh")
            .args(["-c", &format!("command -v {b}")])
            .output()
            .is_ok_and(|o| o.status.success())
        {
            return b.to_owned();
        }
    }
    panic!("no headless browser (chromium-headless-shell or chromium): run ./test.sh, which installs it");
}

#[test]
fn report_html_renders_in_a_headless_browser_with_its_pictures() {
    let out = run_two_blocks("readers_report");
    let page = out.join("report.html");
    let html = std::fs::read_to_string(&page).unwrap();
    assert!(
        !html.contains("src=\"http"),
        "the page loads something from the network"
    );
    let shot = out.join("screenshot.png");
    let profile = out.join("browser-profile");
    let o = Command::new(browser())
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--hide-scrollbars",
            &format!("--user-data-dir={}", profile.display()),
            "--window-size=1400,5000",
            &format!("--screenshot={}", shot.display()),
            &format!("file://{}", page.display()),
        ])
        .output()
        .unwrap();
    assert!(
        shot.exists(),
        "the browser wrote no screenshot: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    let img = image::open(&shot).unwrap().to_rgb8();
    let count = |c: [u8; 3]| img.pixels().filter(|p| p.0 == c).count();
    // Flat colours that appear only if the embedded pictures were decoded and drawn: the
    // macrosection's heat-affected zone (the hot block, above 1000 K) and the phase map's solid.
    let haz = count(ZONES[1].1);
    let solid = count(PHASES[0].1);
    println!(
        "screenshot {}x{}: {haz} HAZ pixels (macrosection), {solid} solid pixels (phase map)",
        img.width(),
        img.height()
    );
    assert!(haz > 2000 && solid > 2000, "the pictures are not shown");
}
