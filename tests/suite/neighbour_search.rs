//! The GPU neighbour search against CPU references, and the GPU prefix scan against a CPU scan.
#![allow(clippy::needless_range_loop)]

use crate::common;

use common::{gpu, Rng};
use ebweld::gpu::{buffer, scan::Scan, scan::ScanKernels, Gpu, Recorder};
use ebweld::neighbours::{Grid, Neighbours};
use std::collections::BTreeSet;

/// (particle, neighbour, image code) with indices of the input order.
type PairSet = BTreeSet<(u32, u32, u32)>;

fn image_code(s: [i32; 3]) -> u32 {
    ((s[0] + 1) + 3 * (s[1] + 1) + 9 * (s[2] + 1)) as u32
}

/// Image shifts to try per axis: only 0 on a non-periodic axis.
fn shifts(periodic: bool) -> Vec<i32> {
    if periodic {
        vec![-1, 0, 1]
    } else {
        vec![0]
    }
}

/// Pairs closer than `radius`, in f64; pairs within a relative 1e-5 of the radius go to
/// `ambiguous` (f32 positions on the GPU cannot decide them the same way). With refinement
/// `levels` (smoothing length h / 2^level), a pair's radius is the support of the mean of its
/// two smoothing lengths.
fn cpu_pairs(pts: &[[f64; 3]], levels: &[u32], grid: &Grid, use_grid: bool) -> (PairSet, PairSet) {
    let scale = |i: usize| 1.0 / f64::from(1u32 << levels[i]);
    let l = grid.length;
    let mut sure = PairSet::new();
    let mut ambiguous = PairSet::new();
    let mut consider = |a: usize, b: usize, s: [i32; 3]| {
        if a == b && s == [0, 0, 0] {
            return;
        }
        let d: Vec<f64> = (0..3)
            .map(|k| pts[a][k] - (pts[b][k] + s[k] as f64 * l[k]))
            .collect();
        let d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        let r2 = (grid.radius * 0.5 * (scale(a) + scale(b))).powi(2);
        let key = (a as u32, b as u32, image_code(s));
        if (d2 - r2).abs() < 1e-5 * r2 {
            ambiguous.insert(key);
        } else if d2 < r2 {
            sure.insert(key);
        }
    };
    let sx = shifts(grid.periodic[0]);
    let sy = shifts(grid.periodic[1]);
    let sz = shifts(grid.periodic[2]);
    if !use_grid {
        for a in 0..pts.len() {
            for b in 0..pts.len() {
                for &x in &sx {
                    for &y in &sy {
                        for &z in &sz {
                            consider(a, b, [x, y, z]);
                        }
                    }
                }
            }
        }
        return (sure, ambiguous);
    }
    // A CPU cell grid of its own: cells of edge >= radius, keyed by integer coordinates.
    let cell = grid.radius;
    let key = |p: &[f64; 3]| -> [i64; 3] { [0, 1, 2].map(|k| (p[k] / cell).floor() as i64) };
    let mut bins: std::collections::HashMap<[i64; 3], Vec<usize>> = Default::default();
    for (i, p) in pts.iter().enumerate() {
        bins.entry(key(p)).or_default().push(i);
    }
    for a in 0..pts.len() {
        for &x in &sx {
            for &y in &sy {
                for &z in &sz {
                    let s = [x, y, z];
                    // Position of a relative to the images of b: look near a - s L.
                    let q = [0, 1, 2].map(|k| pts[a][k] - s[k] as f64 * l[k]);
                    let c = key(&q);
                    for dx in -1..=1 {
                        for dy in -1..=1 {
                            for dz in -1..=1 {
                                if let Some(v) = bins.get(&[c[0] + dx, c[1] + dy, c[2] + dz]) {
                                    for &b in v {
                                        consider(a, b, s);
                                    }
                                }
                            }
                        }
                    }
                }
            }
        }
    }
    (sure, ambiguous)
}

/// Runs the GPU search and returns its pairs in input indices.
fn gpu_pairs(gpu: &Gpu, pts: &[[f64; 3]], levels: &[u32], grid: &Grid) -> PairSet {
    let n = pts.len() as u32;
    let pos: Vec<[f32; 4]> = pts
        .iter()
        .map(|p| [p[0] as f32, p[1] as f32, p[2] as f32, 1.0])
        .collect();
    let ids: Vec<u32> = (0..n).collect();
    let pos_b = buffer::storage_init(gpu, "pos", &pos);
    let id_b = buffer::storage_init(gpu, "id", &ids);
    let h = grid.radius / 2.0;
    // each particle's refinement level, where its info word holds it
    let info: Vec<u32> = levels.iter().map(|l| l << 24).collect();
    let info_b = buffer::storage_init(gpu, "info", &info);
    let mixed = levels.iter().any(|&l| l > 0);
    let mut nb = Neighbours::new(
        gpu,
        grid.clone(),
        h,
        // the points are not a lattice: the capacity of one at h / 1.3 (the list grows if needed)
        h / 1.3,
        None,
        n,
        &pos_b,
        &info_b,
        mixed,
        &[(&pos_b, 4), (&id_b, 1), (&info_b, 1)],
    );
    nb.rebuild(gpu, None);
    let ids: Vec<u32> = buffer::read(gpu, &id_b, 0, n as u64);
    let offsets: Vec<u32> = buffer::read(gpu, &nb.list.offsets, 0, n as u64 + 1);
    let total = offsets[n as usize] as u64;
    let list: Vec<u32> = nb.list.read_entries(gpu);
    assert_eq!(list.len() as u64, total);
    // The sorted positions must be a permutation of the input, in cell order.
    let sorted: Vec<[f32; 4]> = buffer::read(gpu, &pos_b, 0, n as u64);
    for (s, &id) in ids.iter().enumerate() {
        assert_eq!(
            sorted[s], pos[id as usize],
            "reorder mixed up particle {id}"
        );
    }
    let mut out = PairSet::new();
    for s in 0..n as usize {
        for &e in &list[offsets[s] as usize..offsets[s + 1] as usize] {
            out.insert((ids[s], ids[(e & 0x07ff_ffff) as usize], e >> 27));
        }
    }
    out
}

fn check(gpu: &Gpu, what: &str, pts: &[[f64; 3]], grid: Grid) {
    check_levels(gpu, what, pts, &vec![0; pts.len()], grid);
}

fn check_levels(gpu: &Gpu, what: &str, pts: &[[f64; 3]], levels: &[u32], grid: Grid) {
    let (sure, ambiguous) = cpu_pairs(pts, levels, &grid, pts.len() > 10_000);
    let got = gpu_pairs(gpu, pts, levels, &grid);
    let missing: Vec<_> = sure.difference(&got).take(5).collect();
    let extra: Vec<_> = got
        .difference(&sure)
        .filter(|p| !ambiguous.contains(p))
        .take(5)
        .collect();
    println!(
        "{what}: {} particles, {} cells, {} pairs found, {} at the radius left undecided",
        pts.len(),
        grid.cells(),
        got.len(),
        ambiguous.len()
    );
    assert!(missing.is_empty(), "{what}: GPU missed pairs {missing:?}");
    assert!(
        extra.is_empty(),
        "{what}: GPU found pairs beyond the radius {extra:?}"
    );
}

fn random_points(rng: &mut Rng, n: usize, len: [f64; 3]) -> Vec<[f64; 3]> {
    (0..n)
        .map(|_| [0, 1, 2].map(|k| rng.f64() * len[k]))
        .collect()
}

#[test]
fn random_sets_match_cpu_reference() {
    let gpu = gpu();
    let mut rng = Rng::new(7);
    for &n in &[1usize, 2, 1000, 100_000] {
        // About 40 neighbours per particle, whatever n.
        let len = 1.0;
        let radius = len * (40.0 * 3.0 / (4.0 * std::f64::consts::PI * n as f64)).cbrt();
        let radius = radius.min(0.3);
        let pts = random_points(&mut rng, n, [len; 3]);
        let grid = Grid::new([len; 3], [false; 3], radius).unwrap();
        check(&gpu, &format!("random n={n}"), &pts, grid);
    }
}

/// Refined particles (levels 0 to 3, smoothing length h / 2^level, as refined bodies give):
/// each pair within the support of its mean smoothing length, no more.
#[test]
fn mixed_smoothing_lengths_match_cpu_reference() {
    let gpu = gpu();
    let mut rng = Rng::new(23);
    let n = 20_000;
    let len = 1.0;
    let radius = len * (40.0 * 3.0 / (4.0 * std::f64::consts::PI * n as f64)).cbrt();
    let pts = random_points(&mut rng, n, [len; 3]);
    let levels: Vec<u32> = (0..n).map(|_| (rng.next_u64() % 4) as u32).collect();
    let grid = Grid::new([len; 3], [false; 3], radius).unwrap();
    check_levels(&gpu, "mixed levels", &pts, &levels, grid);
}

#[test]
fn all_particles_in_one_cell() {
    let gpu = gpu();
    let mut rng = Rng::new(11);
    let pts = random_points(&mut rng, 600, [0.09, 0.09, 0.09]);
    let grid = Grid::new([1.0; 3], [false; 3], 0.1).unwrap();
    check(&gpu, "one cell", &pts, grid);
}

#[test]
fn particles_spread_over_many_cells() {
    let gpu = gpu();
    let mut rng = Rng::new(13);
    // Long thin box: 400 cells along x, few particles per cell, some cells empty.
    let pts = random_points(&mut rng, 3000, [40.0, 0.3, 0.3]);
    let grid = Grid::new([40.0, 0.3, 0.3], [false; 3], 0.1).unwrap();
    check(&gpu, "many cells", &pts, grid);
}

#[test]
fn particles_exactly_on_cell_faces() {
    let gpu = gpu();
    let mut rng = Rng::new(17);
    // A radius just under two cell edges (the grid's reach) keeps lattice distances off the
    // radius itself; the edge, 1/16, is exact in binary, so faces are exact in f32 too.
    let grid = Grid::new([1.0; 3], [false; 3], 0.12).unwrap();
    assert_eq!(grid.reach, 2);
    assert_eq!(grid.dims, [16, 16, 16]);
    let cell = 1.0 / 16.0;
    // Random points with a random subset of their coordinates moved onto the nearest face.
    let pts: Vec<[f64; 3]> = (0..3000)
        .map(|_| {
            let mask = rng.next_u64();
            [0, 1, 2].map(|k| {
                let v = rng.f64();
                if mask >> k & 1 == 1 {
                    ((v / cell).round() * cell).min(0.999)
                } else {
                    v
                }
            })
        })
        .collect();
    check(&gpu, "cell faces", &pts, grid);
}

#[test]
fn periodic_axes() {
    let gpu = gpu();
    let mut rng = Rng::new(19);
    let len = [1.0, 0.25, 0.15];
    let radius = 0.12;
    let pts = random_points(&mut rng, 2000, len);
    // One periodic axis at a time, then all three (y has 4 cells, z 2: as few as a periodic
    // axis may have, so its cells within reach wrap once).
    for periodic in [
        [true, false, false],
        [false, true, false],
        [false, false, true],
        [true, true, true],
    ] {
        let grid = Grid::new(len, periodic, radius).unwrap();
        check(&gpu, &format!("periodic {periodic:?}"), &pts, grid);
    }
}

#[test]
fn periodic_domain_shorter_than_radius_is_refused() {
    assert!(Grid::new([1.0, 0.05, 1.0], [false, true, false], 0.1).is_err());
}

#[test]
fn prefix_scan_matches_cpu() {
    let gpu = gpu();
    let kernels = ScanKernels::new(&gpu);
    let mut rng = Rng::new(23);
    for &n in &[1usize, 255, 256, 257, 65536, 1_000_003] {
        let data: Vec<u32> = (0..n).map(|_| (rng.next_u64() % 1000) as u32).collect();
        let buf = buffer::storage_init(&gpu, "scan data", &data);
        let scan = Scan::new(&gpu, &kernels, &buf, n as u32);
        let mut rec = Recorder::new(&gpu, None);
        scan.record(&mut rec, &kernels);
        rec.submit();
        let got: Vec<u32> = buffer::read(&gpu, &buf, 0, n as u64);
        let mut acc = 0u32;
        for (i, (&g, &d)) in got.iter().zip(&data).enumerate() {
            assert_eq!(g, acc, "scan of length {n} differs at {i}");
            acc += d;
        }
        println!("scan of {n} elements matches the CPU");
    }
}
