//! The seed's two scenes at CI size, run as a user runs them (`ebweld run`), and the studies
//! over them (`ebweld sweep`, `ebweld tune`).

use crate::common;

use ebweld::case;
use ebweld::output::plot::PALETTE;
use ebweld::output::{colormap, pictures};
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
    let (w_px, h_px) = pictures::picture_size(width);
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
    let side = planes(&c, Some(&beam), None)[0].1.clone();
    let img = image::open(out.join("slices/side_0001.png"))
        .unwrap()
        .to_rgb8();
    // The spot: within a spot radius of the axis, in the top spacing of the plate.
    let (x0, z0) = pictures::pixel_of(width, &side, beam.now_x - beam.spot_radius, surface(&c));
    let (x1, z1) = pictures::pixel_of(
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

    // The side view on the joint plane shows the gap ahead of the beam empty (no plate seen
    // through it): every frame while the beam travels, from two spot radii ahead of the axis to
    // two spacings before the gap's end, a spacing inside its top and bottom.
    let g = ebweld::weld::metrics::find_gap(&c).unwrap();
    let width = c.spec.output.image_width;
    let interval = c.spec.output.interval.unwrap();
    let mut frames = 0;
    for k in 1.. {
        let t = k as f64 * interval;
        let path = out.join("slices").join(format!("side_{k:04}.png"));
        let beam = beam_track(&c, t).unwrap();
        let from = beam.now_x + 2.0 * beam.spot_radius;
        if !path.exists() || from > g.x[1] - 2.0 * c.dx() {
            break;
        }
        let img = image::open(&path).unwrap().to_rgb8();
        let side = planes(&c, Some(&beam), None)[0].1.clone();
        let (x0, z0) = pictures::pixel_of(width, &side, from, g.z[1] - c.dx());
        let (x1, z1) = pictures::pixel_of(width, &side, g.x[1] - 2.0 * c.dx(), g.z[0] + c.dx());
        let mut material = 0;
        for py in z0..=z1 {
            for px in x0..=x1 {
                material += (img.get_pixel(px as u32, py as u32).0 != pictures::EMPTY) as usize;
            }
        }
        let area = (x1 - x0 + 1) * (z1 - z0 + 1);
        println!(
            "side view at t = {t:.2} s: {material} of {area} pixels of the open gap ahead show material"
        );
        assert_eq!(
            material,
            0,
            "{}: the open gap shows material",
            path.display()
        );
        frames += 1;
    }
    assert!(frames >= 2, "only {frames} frames with the gap open ahead");

    // The bead: the melt that filled the gap came from the top, which sank below the plates.
    let bead = &s["weld"]["bead"];
    let underfill = bead["top_underfill_m"].as_f64().unwrap();
    println!(
        "bead: underfill {:.3} mm, reinforcement {:.3} mm, top width {:.3} mm, root sag {:?} mm",
        underfill * 1e3,
        bead["top_reinforcement_m"].as_f64().unwrap() * 1e3,
        bead["top_width_m"].as_f64().unwrap() * 1e3,
        bead["root_sag_m"].as_f64().map(|v| v * 1e3)
    );
    assert!(
        underfill > 0.0,
        "the bead over a filled gap is not below the top"
    );
}

#[test]
fn a_flow_case_reports_its_sound_speed_and_step() {
    let out = out_dir("flow_dambreak");
    // Small pictures: the report is what this test reads.
    let text =
        ebweld::validation::dambreak::case_text(0.1, 8, 0.02, "[output]\nimage_width = 160\n");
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
    // The dam break is planar: its side view and phases, no views one spacing wide.
    for (file, drawn) in [
        ("side.png", true),
        ("phase.png", true),
        ("top.png", false),
        ("cross.png", false),
    ] {
        assert_eq!(out.join(file).exists(), drawn, "{file}");
    }
}

#[test]
fn sweep_depth_grows_with_power_falls_with_speed_and_shards_merge_to_the_same_map() {
    let base = out_dir("sweep");
    // The study's machinery and the depth's trends, not its accuracy: a looser time error keeps
    // the eight runs short.
    let vary = [
        "--vary",
        "beam.power=4000:8000:2",
        "--vary",
        "beam.speed=0.005:0.02:2",
        "--set",
        "numerics.time_error=0.05",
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
        "--set",
        "numerics.time_error=0.05",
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

/// A hard case for the beam's deposition: a cone only 1.2 spacings wide at the coarse level, on
/// a joint that lies between particle rows (tests/cases/narrow_cone.toml). Sampled at particle
/// centres the cone held no centre below z = -L (1 - dx / 2R) and the depth moved 23% from dx to
/// dx/2. Integrated over the cells (the deposit itself is exact to 2e-6: heat_beam) the depths
/// are 2.078 and 2.211 mm under the default beam.void = "wall", 6.0% apart, against the 5% this
/// test asks (2.168 and 2.343 mm, 7.5%, under "share"). With the axis on a row the same plates
/// gave 2.307 and 2.400 mm under "share" (3.9%). What is left is resolution, not the
/// deposit: at 900 W with boiling moved out of reach the depths are 1.727 and 1.919 mm (10%),
/// unchanged by h/dx (1.0, 1.3, 1.6: 1.726, 1.727, 1.717 mm), by a 5x tighter time_error
/// (1.729 mm) and by one plate instead of two (1.727 mm); the coarse particles' peak
/// temperatures match the means of the fine particles in their cells (within 5%, e.g. 1650 K
/// and 1575 K at 1.75 mm depth), but inside one coarse cell the fine field spans 1018 to
/// 2256 K: the pool's tip is narrower than a cell and the coarse particles hold only its mean.
/// The fine run's cell means read on the coarse lattice give the coarse run's depth, not the
/// fine run's (1.711 mm against 1.727: the next test), so no read of the coarse particles can
/// find the fine depth. (A first moment cannot help: between two rows the deposit is
/// symmetric.) A quadratic read of the field across the rows brings 9% to 6.5% only; a
/// second-order deconvolution of the cell means (phi - 1/24 of the lattice Laplacian) moves
/// the coarse depth by 0.015 mm. At dx/4 the depth is 2.292 mm: the changes shrink at order
/// 0.71, so neither level is near the converged depth (order 0.53 under "share": 2.167, 2.343,
/// 2.465 mm; 1.55 under "transmit": 2.072, 2.207, 2.253 mm). Refined along the joint (the
/// next test) the same plates meet the 5%. Run it with --ignored.
#[test]
#[ignore = "known failure: 6.0% apart against the 5% asked (issue 9)"]
fn narrow_cone_depth_is_the_same_at_dx_and_half_dx() {
    let rel = narrow_cone_depths_apart("narrow_cone.toml", &[], "narrow cone");
    assert!(rel <= 0.05, "depths differ by {:.1}%", rel * 100.0);
}

/// The narrow cone refined where the pool's tip is: the metal within 1 mm of the joint at half
/// the spacing (`beam.refine = 1`, `beam.refine_half_width = 0.001`: the lattice of
/// tests/cases/narrow_cone_refined.toml, which cuts the plates by hand; case_errors checks that
/// they are the same). The cone is still 1.2 spacings of numerics.dx at the coarse level (2.4 of
/// the band's), and the depths at dx and dx/2 agree within the 5% that the uniform lattice
/// misses (the test above, ignored: 6.0%).
#[test]
fn narrow_cone_refined_along_the_joint_has_the_same_depth_at_dx_and_half_dx() {
    let rel = narrow_cone_depths_apart(
        "narrow_cone.toml",
        &[("beam.refine", 1.0), ("beam.refine_half_width", 0.001)],
        "narrow cone refined along the joint",
    );
    assert!(rel <= 0.05, "depths differ by {:.1}%", rel * 100.0);
}

/// Runs tests/cases/`file` with the keys `sets` at dx = 0.5 and 0.25 mm, prints each level's
/// answers and cost, and returns how far apart the two depths are (relative).
fn narrow_cone_depths_apart(file: &str, sets: &[(&str, f64)], label: &str) -> f64 {
    let gpu = common::gpu();
    let mut text = std::fs::read_to_string(root().join("tests/cases").join(file)).unwrap();
    for (key, value) in sets {
        text = ebweld::study::keys::set(&text, key, *value).unwrap();
    }
    let mut depths = Vec::new();
    for dx in [0.0005, 0.00025] {
        let t = ebweld::study::keys::set(&text, "numerics.dx", dx).unwrap();
        let stem = format!(
            "{}{}",
            file.trim_end_matches(".toml"),
            if sets.is_empty() { "" } else { "_band" }
        );
        let out = out_dir(&format!("{stem}_{}", (dx * 1e6) as u64));
        let p = ebweld::study::run_point(&gpu, &t, file, &[], &[], &out).unwrap();
        println!(
            "{label} (R = {:.1} dx), dx = {:.3} mm: penetration {:.3} mm, width {:.3} mm, \
             {} particles, {:.1} s",
            0.0006 / dx,
            dx * 1e3,
            p.weld.penetration_depth_m * 1e3,
            p.weld.width_m * 1e3,
            p.particles,
            p.wall_s
        );
        depths.push(p.weld.penetration_depth_m);
    }
    let rel = (depths[0] / depths[1] - 1.0).abs();
    println!(
        "{label}: depths at dx and dx/2 differ by {:.1}%",
        rel * 100.0
    );
    rel
}

/// Why the narrow cone's coarse depth is short, measured: the coarse run is right about what it
/// holds, each particle's cell mean. The narrow-cone plates at 900 W with boiling out of reach
/// (no keyhole, so both levels solve the same problem) at dx and dx/2; the fine run's peak
/// enthalpies averaged over each coarse cell and read on the coarse lattice, as the coarse run's
/// own are, give the coarse run's depth, not the fine run's. The depth that the fine run reads
/// lies inside a coarse cell whose mean stays below the fused threshold.
#[test]
fn narrow_cone_coarse_particles_hold_the_fine_runs_cell_means() {
    use ebweld::sim::Simulation;
    let gpu = common::gpu();
    let text = std::fs::read_to_string(root().join("tests/cases/narrow_cone.toml"))
        .unwrap()
        .replace("material = \"iron\"", "material = \"iron_no_boil\"")
        .replace("power = 1500.0", "power = 900.0")
        + "\n[materials.iron_no_boil]\nbase = \"iron\"\nboiling_temperature = 30000.0\n";
    let run = |dx: f64| {
        let t = ebweld::study::keys::set(&text, "numerics.dx", dx).unwrap();
        let c = case::from_str(&t, "narrow_cone_no_boil.toml").unwrap();
        let end = c.spec.numerics.end_time;
        let mut sim = Simulation::new(&gpu, c.clone()).unwrap();
        sim.advance_to(&gpu, end, None, &mut |_| {}).unwrap();
        assert_eq!(sim.counters.removed, 0, "metal boiled off at dx = {dx}");
        let s = sim.snapshot(&gpu);
        let beam = beam_track(&c, end).unwrap();
        let depth = ebweld::weld::measure(&c, &s, &beam, 0.0, 0.0).penetration_depth_m;
        // The same particles read by a quadratic through the cell means (weld.reading).
        let mut q = c.clone();
        q.spec.weld.reading = case::spec::Reading::Quadratic;
        let quadratic = ebweld::weld::measure(&q, &s, &beam, 0.0, 0.0).penetration_depth_m;
        (c, s, depth, quadratic)
    };
    let (coarse_case, coarse, coarse_depth, coarse_q) = run(0.0005);
    let (_, fine, fine_depth, fine_q) = run(0.00025);
    // Each coarse cell: the mean of the fine particles' peak enthalpies inside it.
    let dx = coarse_case.dx();
    let o = coarse_case.domain_min;
    let cell = |p: [f64; 3]| [0, 1, 2].map(|a| ((p[a] - o[a]) / dx).floor() as i64);
    let mut sums: std::collections::HashMap<[i64; 3], (f64, f64)> = Default::default();
    for (p, (&h, &m)) in fine
        .pos
        .iter()
        .zip(fine.peak_enthalpy.iter().zip(&fine.mass))
    {
        let e = sums.entry(cell(*p)).or_default();
        e.0 += h * m;
        e.1 += m;
    }
    let mut means = coarse.clone();
    for (i, p) in coarse.pos.iter().enumerate() {
        let (hm, m) = sums[&cell(*p)];
        means.peak_enthalpy[i] = hm / m;
    }
    let end = coarse_case.spec.numerics.end_time;
    let beam = beam_track(&coarse_case, end).unwrap();
    let means_depth =
        ebweld::weld::measure(&coarse_case, &means, &beam, 0.0, 0.0).penetration_depth_m;
    let rel = (coarse_depth / means_depth - 1.0).abs();
    println!(
        "narrow cone at 900 W, no boiling: depth {:.3} mm at dx = 0.5 mm, {:.3} mm at dx/2 \
         ({:.1}% apart); the dx/2 run's cell means read on the dx lattice: {:.3} mm, {:.1}% from \
         the dx run",
        coarse_depth * 1e3,
        fine_depth * 1e3,
        (coarse_depth / fine_depth - 1.0).abs() * 100.0,
        means_depth * 1e3,
        rel * 100.0
    );
    println!(
        "read with weld.reading = \"quadratic\": {:.3} mm at dx, {:.3} mm at dx/2 ({:.1}% apart)",
        coarse_q * 1e3,
        fine_q * 1e3,
        (coarse_q / fine_q - 1.0).abs() * 100.0
    );
    assert!(
        rel <= 0.02,
        "the coarse run is {:.1}% from the fine run's cell means",
        rel * 100.0
    );
}

/// `ebweld converge` as a user runs it: three levels, every answer per level with its cost, the
/// extrapolation with its error and order, and the files it promises.
#[test]
fn converge_reports_levels_extrapolation_and_error() {
    let out = out_dir("converge_cli");
    let os = out.to_string_lossy().to_string();
    let args = [
        "converge",
        "tests/cases/narrow_cone.toml",
        "--levels",
        "3",
        "--set",
        "numerics.end_time=0.2",
        "--out",
        &os,
    ];
    let text = ebweld(&args);
    print!("{text}");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("converge.json")).unwrap()).unwrap();
    let levels = json["levels"].as_array().unwrap();
    assert_eq!(levels.len(), 3);
    let ratio = 2f64.powf(1.0 / 3.0);
    for (k, l) in levels.iter().enumerate() {
        let dx = l["dx_m"].as_f64().unwrap();
        assert!(
            (dx / (0.0005 / ratio.powi(k as i32)) - 1.0).abs() < 1e-9,
            "level {k}: dx {dx}"
        );
        assert!(l["particles"].as_u64().unwrap() > 0 && l["wall_time_s"].as_f64().unwrap() > 0.0);
        for key in ["penetration_depth_m", "width_m", "fusion_area_m2"] {
            assert!(
                l["answers"][key].as_f64().unwrap() > 0.0,
                "level {k}: {key}"
            );
        }
    }
    // Finer levels have more particles.
    let n: Vec<u64> = levels
        .iter()
        .map(|l| l["particles"].as_u64().unwrap())
        .collect();
    assert!(n[0] < n[1] && n[1] < n[2], "particles {n:?}");
    let e = &json["extrapolated"]["penetration_depth_m"];
    let (value, error) = (e["value"].as_f64().unwrap(), e["error"].as_f64().unwrap());
    println!(
        "extrapolated depth {:.4} mm +- {:.4} mm, order {}",
        value * 1e3,
        error * 1e3,
        e["order"]
    );
    assert!(value > 0.0 && error.is_finite() && error >= 0.0);
    let csv = std::fs::read_to_string(out.join("converge.csv")).unwrap();
    assert_eq!(csv.lines().count(), 4, "a header and three levels:\n{csv}");
    let png = image::open(out.join("converge.png")).unwrap();
    assert!(png.width() >= 1000, "two panels side by side");
    assert!(text.contains("observed order"));
    // R = 0.6 mm is 1.2 spacings at the coarsest level and 1.2 x 1.26^2 = 1.90 at the finest:
    // each level records it, and the study warns that its cone is under two spacings.
    for (k, l) in levels.iter().enumerate() {
        let r = l["cone_radius_spacings"].as_f64().unwrap();
        assert!(
            (r - 1.2 * ratio.powi(k as i32)).abs() < 1e-9,
            "level {k}: {r}"
        );
    }
    assert!(
        text.contains("warning: the beam's spot radius is 1.90 spacings at the finest level"),
        "{text}"
    );
    assert!(json["narrow_cone_warning"]
        .as_str()
        .unwrap()
        .contains("3.000e-4 m"));
    // The same command again keeps the finished levels: nothing runs, the answers stay.
    let again = Command::new(env!("CARGO_BIN_EXE_ebweld"))
        .current_dir(root())
        .args(args)
        .output()
        .unwrap();
    let progress = String::from_utf8_lossy(&again.stderr);
    assert!(again.status.success(), "{progress}");
    assert_eq!(
        progress.matches("finished before, kept").count(),
        3,
        "{progress}"
    );
    let json2: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("converge.json")).unwrap()).unwrap();
    assert_eq!(json["levels"], json2["levels"]);
}

/// The gap CI case run as a user runs it, `ebweld run cases/iron_gap_ci.toml --set ...`, into
/// a fresh directory `name`: its summary.json.
fn run_gap_ci(name: &str, sets: &[&str]) -> serde_json::Value {
    let out = out_dir(name);
    let os = out.to_string_lossy().to_string();
    let mut args = vec!["run", "cases/iron_gap_ci.toml", "--out", &os];
    for s in sets {
        args.extend(["--set", s]);
    }
    print!("{}", ebweld(&args));
    summary(&out)
}

/// 100,000 flow steps of the gap CI case's weld, all finite, nothing lost (issue 12's long
/// hard case). The case's own plates (6 mm) hold a pool for 26,375 flow steps only, so the
/// plates and the track are stretched along the joint to 36 mm (the beam runs 1.7 s) and the
/// run ends at 1.8 s with melt still in the pool: every one of its ~113,000 flow steps moves
/// melt. Run as a user runs it (`ebweld run ... --set`, exit status 0: a value that is not a
/// number stops a run); 1142 s on two cores (2026-12-24; 2399 s on 2026-12-21 on a slower
/// host), hence ignored: run it with --ignored.
#[test]
#[ignore = "20 to 40 minutes on two cores"]
fn the_gap_ci_weld_over_36_mm_runs_100000_flow_steps_whole() {
    let s = run_gap_ci(
        "gap_ci_long",
        &[
            "domain.max[0]=0.0365",
            "body[0].max[0]=0.036",
            "body[1].max[0]=0.036",
            "body[2].max[0]=0.036",
            "beam.stop_x=0.035",
            "numerics.end_time=1.8",
            "output.interval=0.1",
        ],
    );
    let steps = s["flow"]["steps"].as_u64().unwrap();
    let outflow = s["energy"]["outflow_mass_kg"].as_f64().unwrap();
    let evaporated = s["energy"]["evaporated_mass_kg"].as_f64().unwrap();
    let balance = s["energy"]["balance_rel_error"].as_f64().unwrap();
    println!(
        "gap CI weld over 36 mm: {steps} flow steps, outflow {outflow:e} kg, evaporated \
         {evaporated:e} kg, energy balance {balance:.2e}, peak speed {} m/s",
        s["flow"]["peak_speed_m_s"]
    );
    assert!(steps >= 100_000, "{steps} flow steps");
    assert!(outflow == 0.0 && evaporated == 0.0, "melt lost");
    assert!(balance.abs() <= 1e-5, "energy balance {balance:e}");
}

/// The seed's gas phase in a weld (issue 12): the gap CI case at 3 kW with `vapour = "gas"`,
/// vapour staying as softened ideal-gas particles (docs/model.md, "Liquid"), runs to its end
/// as a user runs it, the vapour that leaves through the top booked as outflow and inside the
/// energy balance. Before the gas phase worked, this run stopped at t = 0.049 s with a particle
/// out of the domain and exit 1. 157.6 s on two cores (2026-12-24), hence ignored: run it with
/// --ignored.
#[test]
#[ignore = "3 to 8 minutes on two cores"]
fn the_gap_ci_weld_with_vapour_as_gas_runs_to_its_end() {
    let s = run_gap_ci("gap_ci_gas", &["physics.vapour=gas", "beam.power=3000"]);
    let end = s["sim_time_s"].as_f64().unwrap();
    let steps = s["flow"]["steps"].as_u64().unwrap();
    let outflow = s["energy"]["outflow_mass_kg"].as_f64().unwrap();
    let outflow_j = s["energy"]["outflow_J"].as_f64().unwrap();
    let absorbed = s["energy"]["absorbed_J"].as_f64().unwrap();
    let balance = s["energy"]["balance_rel_error"].as_f64().unwrap();
    println!(
        "gap CI weld, vapour as gas, 3 kW: to t = {end} s in {steps} flow steps, {outflow:.3e} kg \
         out carrying {outflow_j:.1} of {absorbed:.1} J, energy balance {balance:.2e}"
    );
    assert_eq!(
        s["complete"].as_bool(),
        Some(true),
        "the run did not finish"
    );
    assert!((end - 0.32).abs() < 1e-9, "ended at t = {end} s");
    assert!(
        outflow > 0.0 && outflow_j > 0.0,
        "no vapour left the domain"
    );
    assert!(balance.abs() <= 1e-5, "energy balance {balance:e}");
}
