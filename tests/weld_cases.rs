//! The seed's two scenes at CI size, run as a user runs them (`ebweld run`), and the studies
//! over them (`ebweld sweep`, `ebweld tune`).

mod common;

use ebweld::case;
use ebweld::output::plot::PALETTE;
use ebweld::output::{colormap, slices};
use ebweld::sim::outputs::planes;
use ebweld::weld::metrics::{beam_track, surface};
use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn out_dir(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn ebweld(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_ebweld"))
        .current_dir(root())
        .args(args)
        .output()
        .expect("run ebweld");
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success(),
        "ebweld {args:?} failed:\n{stdout}\n{stderr}"
    );
    stdout
}

fn summary(dir: &Path) -> serde_json::Value {
    let text = std::fs::read_to_string(dir.join("summary.json")).unwrap();
    serde_json::from_str(&text).unwrap()
}

#[test]
fn no_gap_weld_penetrates_three_quarters_and_its_pictures_show_it() {
    let out = out_dir("weld_nogap");
    let report = ebweld(&[
        "run",
        "cases/iron_nogap_ci.toml",
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    print!("{report}");
    let s = summary(&out);
    let w = &s["weld"];
    let depth = w["penetration_depth_m"].as_f64().unwrap();
    let thickness = w["thickness_m"].as_f64().unwrap();
    let evaporated = w["evaporated_depth_m"].as_f64().unwrap();
    println!(
        "penetration {:.3} mm of {:.1} mm, evaporated layer {:.4} mm",
        depth * 1e3,
        thickness * 1e3,
        evaporated * 1e3
    );
    assert_eq!(thickness, 0.01);
    assert!(w["achieved"].as_bool().unwrap() && depth >= 0.75 * thickness);
    // A thin evaporated layer, of the order of the seed's 0.1 mm: not nothing, not the plate.
    assert!(
        (1e-5..1e-3).contains(&evaporated),
        "evaporated layer {evaporated} m"
    );

    // Pictures at the documented paths and size, not uniform.
    let c = case::load(&root().join("cases/iron_nogap_ci.toml").to_string_lossy()).unwrap();
    let width = c.spec.output.image_width;
    let (w_px, h_px) = slices::picture_size(width);
    let mut files: Vec<PathBuf> = ["side", "top", "cross", "phase"]
        .iter()
        .map(|v| out.join(format!("{v}.png")))
        .collect();
    files.extend((0..4).map(|k| out.join("slices").join(format!("side_{k:04}.png"))));
    files.push(out.join("series.png"));
    for f in &files {
        let img = image::open(f)
            .unwrap_or_else(|e| panic!("{}: {e}", f.display()))
            .to_rgb8();
        if f.file_name().unwrap() != "series.png" {
            assert_eq!((img.width(), img.height()), (w_px, h_px), "{}", f.display());
        }
        let mut count = std::collections::HashMap::<[u8; 3], usize>::new();
        for p in img.pixels() {
            *count.entry(p.0).or_default() += 1;
        }
        let commonest = *count.values().max().unwrap() as f64 / (img.width() * img.height()) as f64;
        let name = f.file_name().unwrap().to_string_lossy();
        println!(
            "{name}: {} colours, commonest covers {:.0}%",
            count.len(),
            commonest * 100.0
        );
        if name == "series.png" {
            // A plot on white: both curves are drawn.
            for c in &PALETTE[..2] {
                let n = count.get(c).copied().unwrap_or(0);
                assert!(n > 200, "series.png: only {n} pixels of a curve's colour");
            }
            continue;
        }
        // Temperature maps are shaded; the phase map has a few flat colours.
        let least = if name.starts_with("phase") { 4 } else { 50 };
        assert!(
            count.len() >= least && commonest < 0.9,
            "{} is nearly uniform",
            f.display()
        );
    }
    // Frame 1 is at t = 0.15 s, with the beam on: the side view is hottest at the beam spot.
    let t = 0.15;
    let beam = beam_track(&c, t).unwrap();
    let side = planes(&c, Some(&beam))[0].1.clone();
    let img = image::open(out.join("slices/side_0001.png"))
        .unwrap()
        .to_rgb8();
    // The spot: within a spot radius of the axis, in the top spacing of the plate.
    let (x0, z0) = slices::pixel_of(width, &side, beam.now_x - beam.spot_radius, surface(&c));
    let (x1, z1) = slices::pixel_of(
        width,
        &side,
        beam.now_x + beam.spot_radius,
        surface(&c) - c.dx(),
    );
    let hot = colormap::HOT;
    let mut best = (255u8, 0, 0);
    for py in z0.min(z1)..=z0.max(z1) {
        for px in x0..=x1 {
            let p = img.get_pixel(px as u32, py as u32).0;
            let d = (0..3).map(|k| p[k].abs_diff(hot[k])).max().unwrap();
            best = best.min((d, px, py));
        }
    }
    let (best, px, py) = best;
    println!("side view at the beam spot (pixel {px}, {py}): within {best} of the map's hot end");
    assert!(best <= 12, "no hot-end pixel at the beam spot");
}

#[test]
fn gap_closes_behind_the_beam_and_stays_open_ahead() {
    let out = out_dir("weld_gap");
    let report = ebweld(&[
        "run",
        "cases/iron_gap_ci.toml",
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    print!("{report}");
    let s = summary(&out);
    let bridged = s["weld"]["gap_bridged_fraction"].as_f64().unwrap();
    println!("gap bridged behind the beam: {:.1}%", bridged * 100.0);
    assert!(bridged >= 0.9, "only {:.1}% bridged", bridged * 100.0);
    // The melt flows here: the run reports its sound speed and step.
    let f = &s["flow"];
    assert!(f["sound_speed_m_s"].as_f64().unwrap() > 0.0 && f["dt_s"].as_f64().unwrap() > 0.0);
    // While the beam travels, the gap ahead of it is still open.
    let c = case::load(&root().join("cases/iron_gap_ci.toml").to_string_lossy()).unwrap();
    let b = c.beam().unwrap();
    let end = c.bodies[0].max[0];
    let text = std::fs::read_to_string(out.join("weld.csv")).unwrap();
    let mut checked = 0;
    for line in text.lines().skip(1) {
        let cols: Vec<&str> = line.split(',').collect();
        let x: f64 = cols[1].parse().unwrap();
        if x > b.start[0] && x + 2.0 * b.spot_radius < end - 2.0 * c.dx() {
            println!(
                "t = {} s, beam at {:.2} mm: gap open ahead: {}",
                cols[0],
                x * 1e3,
                cols[7]
            );
            assert_eq!(
                cols[7], "true",
                "the gap closed ahead of the beam at {line}"
            );
            checked += 1;
        }
    }
    assert!(checked >= 2);
}

#[test]
fn a_flow_case_reports_its_sound_speed_and_step() {
    let out = out_dir("flow_dambreak");
    let text = ebweld::validation::dambreak::case_text(0.1, 8, 0.02, "");
    let path = out.with_extension("toml");
    std::fs::create_dir_all(out.parent().unwrap()).unwrap();
    std::fs::write(&path, text).unwrap();
    let report = ebweld(&[
        "run",
        path.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    print!("{report}");
    assert!(report.contains("sound speed"));
    let f = &summary(&out)["flow"];
    println!(
        "dam break: sound speed {} m/s, flow step {} s",
        f["sound_speed_m_s"], f["dt_s"]
    );
    assert!(f["sound_speed_m_s"].as_f64().unwrap() > 0.0 && f["dt_s"].as_f64().unwrap() > 0.0);
}

#[test]
fn sweep_depth_grows_with_power_falls_with_speed_and_shards_merge_to_the_same_map() {
    let base = out_dir("sweep");
    let vary = [
        "--vary",
        "beam.power=4000:8000:2",
        "--vary",
        "beam.speed=0.005:0.02:2",
    ];
    let full = base.join("full");
    let mut args = vec!["sweep", "cases/iron_nogap_ci.toml"];
    args.extend(vary);
    let full_s = full.to_string_lossy().to_string();
    args.extend(["--out", &full_s]);
    ebweld(&args);
    let map = std::fs::read_to_string(full.join("sweep.csv")).unwrap();
    print!("{map}");
    assert!(full.join("sweep.png").exists());
    let depth: Vec<f64> = map
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(3).unwrap().parse().unwrap())
        .collect();
    // Points: (4 kW, 5 mm/s), (4 kW, 20 mm/s), (8 kW, 5 mm/s), (8 kW, 20 mm/s).
    assert!(
        depth[2] > depth[0] && depth[3] > depth[1],
        "depth must grow with power: {depth:?}"
    );
    assert!(
        depth[1] < depth[0] && depth[3] < depth[2],
        "depth must fall with speed: {depth:?}"
    );
    let mut shard_dirs = Vec::new();
    for k in ["1/2", "2/2"] {
        let d = base.join(format!("shard{}", &k[..1]));
        let ds = d.to_string_lossy().to_string();
        let mut a = vec!["sweep", "cases/iron_nogap_ci.toml"];
        a.extend(vary);
        a.extend(["--shard", k, "--out", &ds]);
        ebweld(&a);
        shard_dirs.push(ds);
    }
    let merged = base.join("merged");
    let ms = merged.to_string_lossy().to_string();
    ebweld(&[
        "sweep",
        "--merge",
        &shard_dirs[0],
        &shard_dirs[1],
        "--out",
        &ms,
    ]);
    let joined = std::fs::read_to_string(merged.join("sweep.csv")).unwrap();
    assert_eq!(
        joined, map,
        "the merged shards differ from the unsharded map"
    );
    println!("shards 1/2 and 2/2 merged equal the unsharded map");
}

#[test]
fn tune_finds_the_power_for_a_target_depth() {
    let out = out_dir("tune");
    let os = out.to_string_lossy().to_string();
    let target = 0.0075;
    let line = ebweld(&[
        "tune",
        "cases/iron_nogap_ci.toml",
        "--target-depth",
        "0.0075",
        "--vary",
        "beam.power=3000:9000",
        "--out",
        &os,
    ]);
    print!("{line}");
    let runs = std::fs::read_to_string(out.join("tune.csv")).unwrap();
    print!("{runs}");
    let best = runs
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(2).unwrap().parse::<f64>().unwrap())
        .min_by(|a, b| (a - target).abs().total_cmp(&(b - target).abs()))
        .unwrap();
    assert!((best - target).abs() <= 0.02 * target, "best depth {best}");
}

#[test]
fn penetration_converges_with_resolution() {
    let gpu = common::gpu();
    let path = root().join("cases/iron_nogap_ci.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    let mut depths = Vec::new();
    for dx in [0.0005, 1.0 / 3.0 * 1e-3] {
        let t = ebweld::study::keys::set(&text, "numerics.dx", dx).unwrap();
        let out = out_dir(&format!("converge_{}", (dx * 1e6) as u64));
        let p = ebweld::study::run_point(&gpu, &t, "iron_nogap_ci.toml", &[], &[], &out).unwrap();
        println!(
            "dx = {:.3} mm: penetration {:.3} mm",
            dx * 1e3,
            p.weld.penetration_depth_m * 1e3
        );
        depths.push(p.weld.penetration_depth_m);
    }
    let rel = (depths[0] / depths[1] - 1.0).abs();
    println!("the two resolutions differ by {:.1}%", rel * 100.0);
    assert!(rel <= 0.10);
}
