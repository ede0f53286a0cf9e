//! `ebweld check`'s GPU memory estimate against what a run allocates: the storage buffers a
//! simulation holds after its first steps (lists built, flow state made where the melt flows)
//! and a set of pictures (which free what they held). The estimate sums the size table
//! (src/sizes.rs) that the allocations take their sizes from; this holds the two together.

use crate::common;
use ebweld::case;
use ebweld::sim::Simulation;

fn allocated_against_estimate(path: &str, t: f64) -> f64 {
    let gpu = common::gpu();
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let c = case::load(&root.join(path).to_string_lossy()).unwrap();
    let estimate = ebweld::estimate::gpu_memory_bytes(&c) as f64;
    let mut sim = Simulation::new(&gpu, c).unwrap();
    sim.advance_to(&gpu, t, None, &mut |_| {}).unwrap();
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("memory_pictures");
    ebweld::sim::outputs::pictures(&gpu, &mut sim, &dir, "").unwrap();
    let held = gpu.storage_bytes();
    let total: u64 = held.iter().map(|(_, b)| b).sum();
    let mut big: Vec<_> = held.iter().filter(|(_, b)| *b * 200 > total).collect();
    big.sort_by_key(|(_, b)| std::cmp::Reverse(*b));
    // Every array of more than 1% of the total is in the size table the estimate sums.
    let outside: Vec<_> = held
        .iter()
        .filter(|(l, b)| *b * 100 > total && !ebweld::sizes::knows(l))
        .collect();
    assert!(
        outside.is_empty(),
        "{path}: allocated outside the size table: {outside:?}"
    );
    let rel = estimate / total as f64 - 1.0;
    println!(
        "{path}: {} particles, allocated {:.2} MB, estimated {:.2} MB ({:+.1}%); largest: {}",
        sim.particles(),
        total as f64 / 1e6,
        estimate / 1e6,
        rel * 100.0,
        big.iter()
            .map(|(n, b)| format!("{n} {:.2} MB", *b as f64 / 1e6))
            .collect::<Vec<_>>()
            .join(", ")
    );
    rel
}

#[test]
fn memory_estimate_matches_the_allocations() {
    let off: Vec<(&str, f64)> = [
        ("cases/iron_nogap_ci.toml", 2e-3),
        ("cases/iron_gap_ci.toml", 2e-4),
    ]
    .into_iter()
    .map(|(path, t)| (path, allocated_against_estimate(path, t)))
    .collect();
    for (path, rel) in off {
        assert!(
            rel.abs() <= 0.05,
            "{path}: estimate off by {:.1}%",
            rel * 100.0
        );
    }
}
