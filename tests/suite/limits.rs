//! Every buffer within the adapter's limits: a weld with heat and flow on a device whose limits
//! are lowered (EBWELD_LIMITS' form: 32 KiB bindings, 64 KiB buffers) splits its neighbour list
//! and per-pair arrays into pages, draws its pictures in bands, and gives the same answers as
//! on the adapter's own limits; so does the wall pressure over the whole neighbour list instead
//! of the wall list (flow/wall_list.rs).

use crate::common;
use ebweld::gpu::Gpu;
use std::path::{Path, PathBuf};

const LOWERED: &str = "binding=32KiB,buffer=64KiB";

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The gap CI case, coarse (624 particles) and short: the melt flows by t = 0.05 s.
fn run(gpu: &Gpu, out: &Path) -> serde_json::Value {
    run_at(gpu, out, 0.0005, 0.1)
}

/// The gap CI case at spacing `dx` to `end` (s), its outputs every half of it.
fn run_at(gpu: &Gpu, out: &Path, dx: f64, end: f64) -> serde_json::Value {
    let mut text = std::fs::read_to_string(root().join("cases/iron_gap_ci.toml")).unwrap();
    for (k, v) in [
        ("numerics.dx", dx),
        ("numerics.end_time", end),
        ("output.interval", 0.5 * end),
        ("output.image_width", 320.0),
    ] {
        text = ebweld::study::keys::set(&text, k, v).unwrap();
    }
    let case = ebweld::case::from_str(&text, "iron_gap_ci.toml").unwrap();
    let _ = std::fs::remove_dir_all(out);
    let opts = ebweld::sim::run::RunOptions {
        out: out.to_owned(),
        resume: false,
        quiet: true,
        profile: false,
    };
    let s = ebweld::sim::run::run(gpu, case, &opts).unwrap();
    let mut v = serde_json::to_value(&s).unwrap();
    // what the device's speed decides, not the answers
    for key in ["wall_time_s", "particle_steps_per_second", "kernel_seconds"] {
        v.as_object_mut().unwrap().remove(key);
    }
    v
}

/// Every picture of run `a` equal byte for byte to run `b`'s, and there are all of them.
fn same_pictures(a: &Path, b: &Path) {
    let mut pictures = 0;
    for e in std::fs::read_dir(a).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "png") {
            let q = b.join(p.file_name().unwrap());
            let same = std::fs::read(&p).unwrap() == std::fs::read(&q).unwrap();
            assert!(same, "{} differs", p.display());
            pictures += 1;
        }
    }
    println!("summary.json equal; {pictures} pictures equal byte for byte");
    assert!(pictures >= 6);
}

#[test]
fn lowered_limits_page_the_lists_and_give_the_same_weld() {
    let own = common::gpu();
    let small = Gpu::open_with_limits(None, Some(LOWERED)).unwrap();
    println!("lowered: {}", small.describe_limits());
    let out = root().join("target/test-out/limits");
    let a = run(&own, &out.join("own"));
    let b = run(&small, &out.join("lowered"));
    let flow = &a["flow"];
    println!(
        "own limits: depth {} m, {} flow steps, {} list rebuilds",
        a["weld"]["penetration_depth_m"], flow["steps"], flow["neighbour_rebuilds"]
    );

    // The lowered device paged its list and made nothing larger than its limit.
    let held = small.storage_bytes();
    let pages = held
        .iter()
        .filter(|(l, _)| l.starts_with("nbr_list page"))
        .count();
    let coef_pages = held
        .iter()
        .filter(|(l, _)| l.starts_with("heat coef page"))
        .count();
    let largest = held.iter().max_by_key(|(_, b)| *b).unwrap();
    println!(
        "lowered: the list on {} pages (heat coefficients on {}), largest buffer {:?} {} B",
        pages + 1,
        coef_pages + 1,
        largest.0,
        largest.1
    );
    assert!(pages >= 2, "the list was not paged");
    assert_eq!(
        pages, coef_pages,
        "per-pair arrays do not follow the list's pages"
    );
    assert!(largest.1 <= small.limits.max_buffer_size);
    assert!(small.check().is_ok());

    // Same answers, same pictures.
    assert!(
        a["flow"]["steps"].as_u64().unwrap() > 100,
        "the melt did not flow"
    );
    assert_eq!(a, b, "answers differ with the lowered limits");
    same_pictures(&out.join("own"), &out.join("lowered"));

    // The wall pressure over the whole neighbour list (the path where the wall list would not
    // fit one binding) gives the same weld to the bit.
    std::env::set_var(ebweld::flow::wall_list::WALL_LIST_ENV, "off");
    let c = run(&own, &out.join("whole_list"));
    std::env::remove_var(ebweld::flow::wall_list::WALL_LIST_ENV);
    assert_eq!(
        a, c,
        "answers differ with the wall pressure over the whole list"
    );
    println!("the wall pressure over the whole list: summary.json equal");
}

/// The gap CI case at dx = 0.3 mm (2,680 particles) on 32 KiB bindings: its 16-byte arrays
/// (42,880 B) pass one binding, so each is bound in two ranges of its buffer (gpu::paging);
/// the weld and its pictures are the same as on the adapter's own limits.
#[test]
fn per_particle_arrays_in_two_ranges_give_the_same_weld() {
    let own = common::gpu();
    let small = Gpu::open_with_limits(None, Some(LOWERED)).unwrap();
    println!("lowered: {}", small.describe_limits());
    let out = root().join("target/test-out/limits_paged");
    let a = run_at(&own, &out.join("own"), 0.0003, 0.06);
    let b = run_at(&small, &out.join("lowered"), 0.0003, 0.06);
    let pos = small
        .storage_bytes()
        .into_iter()
        .find(|(l, _)| l == "pos")
        .expect("a pos buffer");
    println!(
        "pos: {} B against a split at {} B",
        pos.1,
        small.page_split()
    );
    assert!(
        pos.1 > small.page_split(),
        "pos fits one binding: nothing was split"
    );
    assert_eq!(a, b, "answers differ with the arrays in two ranges");
    same_pictures(&out.join("own"), &out.join("lowered"));
    assert!(
        a["flow"]["steps"].as_u64().unwrap() > 100,
        "the melt did not flow"
    );
}
