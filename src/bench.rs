//! `ebweld bench`: how fast the kernels run on this adapter. Timings are wall-clock around a
//! submitted and finished piece of GPU work (after a warm-up run), the best of a few repeats.

use crate::gpu::{buffer, Gpu, Recorder};
use crate::neighbours::{Grid, Neighbours};
use crate::sph::density::DensitySum;
use serde::Serialize;
use std::time::Instant;

/// One measured row.
#[derive(Debug, Clone, Serialize)]
pub struct Row {
    pub what: String,
    pub particles: u64,
    /// neighbour pairs (directed) the stage visits
    pub pairs: u64,
    pub seconds: f64,
    pub particles_per_second: f64,
    pub pairs_per_second: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
}

#[derive(Debug, Clone, Serialize)]
pub struct Report {
    pub adapter: String,
    pub rows: Vec<Row>,
}

impl Report {
    pub fn push(&mut self, what: &str, particles: u64, pairs: u64, seconds: f64) {
        self.rows.push(Row {
            what: what.to_owned(),
            particles,
            pairs,
            seconds,
            particles_per_second: particles as f64 / seconds,
            pairs_per_second: pairs as f64 / seconds,
            note: None,
        });
    }

    pub fn table(&self) -> String {
        let mut s = format!("adapter: {}\n", self.adapter);
        s += &format!(
            "{:<34} {:>10} {:>12} {:>10} {:>12} {:>12}\n",
            "stage", "particles", "pairs", "ms", "particles/s", "pairs/s"
        );
        for r in &self.rows {
            s += &format!(
                "{:<34} {:>10} {:>12} {:>10.2} {:>12.3e} {:>12.3e}\n",
                r.what,
                r.particles,
                r.pairs,
                r.seconds * 1e3,
                r.particles_per_second,
                r.pairs_per_second
            );
            if let Some(n) = &r.note {
                s += &format!("    {n}\n");
            }
        }
        s
    }
}

/// Best wall time of `repeats` runs of `f` (which must wait for the GPU).
pub fn best_of(repeats: usize, mut f: impl FnMut()) -> f64 {
    (0..repeats)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min)
}

/// A cubic lattice block of about `n` particles at spacing dx, h = 1.3 dx, shuffled so that the
/// sort has real work to do.
pub fn lattice_block(n: u64, dx: f64) -> (Vec<[f32; 4]>, f64) {
    let side = (n as f64).cbrt().round().max(1.0) as u64;
    let mut pos = Vec::with_capacity((side * side * side) as usize);
    for k in 0..side {
        for j in 0..side {
            for i in 0..side {
                let c = [i, j, k].map(|v| ((v as f64 + 0.5) * dx) as f32);
                pos.push([c[0], c[1], c[2], 1.0]);
            }
        }
    }
    // Deterministic shuffle (linear congruential), so the sort starts from disorder.
    let mut s = 0x2545F4914F6CDD1Du64;
    for i in (1..pos.len()).rev() {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        pos.swap(i, (s >> 33) as usize % (i + 1));
    }
    (pos, side as f64 * dx)
}

/// Neighbour build and density pass at each size.
pub fn neighbours(gpu: &Gpu, sizes: &[u64], report: &mut Report, progress: &dyn Fn(&str)) {
    let dx = 1e-3;
    let h = 1.3 * dx;
    for &n in sizes {
        progress(&format!("neighbour search, {n} particles"));
        let (pos, len) = lattice_block(n, dx);
        let n = pos.len() as u64;
        let pos_b = buffer::storage_init(gpu, "pos", &pos);
        let rho_b = buffer::storage_zeroed(gpu, "density", n * 4);
        let grid = Grid::new([len; 3], [false; 3], 2.0 * h).unwrap();
        let mut nb = Neighbours::new(gpu, grid, h, n as u32, &pos_b, &[(&pos_b, 4)]);
        nb.rebuild(gpu, None);
        let pairs = nb.list.entries;
        let sort_t = best_of(3, || {
            let mut rec = Recorder::new(gpu, None);
            nb.sort.record(&mut rec);
            rec.submit();
            gpu.wait();
        });
        let list_t = best_of(3, || {
            nb.list.build(gpu, None);
            gpu.wait();
        });
        let mut dens = DensitySum::new(gpu, &nb, &pos_b, &rho_b);
        let dens_t = best_of(3, || {
            let mut rec = Recorder::new(gpu, None);
            dens.record(gpu, &nb, &mut rec);
            rec.submit();
            gpu.wait();
        });
        // The counting pass tests every particle in the 27 cells: about 27 * 2.6^3 / 1.3^3 ... per
        // particle; report candidates per second from the measured cell occupancy.
        let cells = nb.grid.cells() as f64;
        let candidates = (n as f64 * 27.0 * n as f64 / cells) as u64;
        report.push("cell sort (count, scan, scatter)", n, 0, sort_t);
        report.push("neighbour list (count + fill)", n, pairs, list_t);
        if let Some(r) = report.rows.last_mut() {
            r.note = Some(format!(
                "two cell scans testing ~{:.2e} candidates each: {:.2e} candidates/s",
                candidates as f64,
                2.0 * candidates as f64 / list_t
            ));
        }
        report.push("build total (sort + list)", n, pairs, sort_t + list_t);
        report.push("density pass (list)", n, pairs, dens_t);
    }
}
