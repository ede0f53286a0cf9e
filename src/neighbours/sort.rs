//! Counting sort of particles into cells, and the reordering of particle arrays into cell order.

use super::stages::{SortStage as Stage, CELL_SORT};
use crate::gpu::{scan::Scan, scan::ScanKernels, Bindings, Gpu, Kernel, Recorder};
use crate::sizes;
use std::rc::Rc;

/// A particle array the sort keeps in cell order, with the scratch copy it is gathered into.
struct Reordered {
    target: wgpu::Buffer,
    bytes: u64,
    words: u32,
    gather: Rc<Kernel>,
    bindings: Bindings,
}

pub struct CellSort {
    n: u32,
    cells: u32,
    /// Sorted slot range of cell c: cell_start[c] .. cell_start[c + 1].
    pub cell_start: wgpu::Buffer,
    /// perm[slot] = index before the sort
    pub perm: wgpu::Buffer,
    scratch: wgpu::Buffer,
    scan_kernels: ScanKernels,
    scan: Scan,
    count: Rc<Kernel>,
    scatter: Rc<Kernel>,
    sort_within: Rc<Kernel>,
    count_b: Bindings,
    scatter_b: Bindings,
    sort_b: Bindings,
    reordered: Vec<Reordered>,
    _cell_of: wgpu::Buffer,
    _rank: wgpu::Buffer,
}

impl CellSort {
    /// `pos` gives the cells; `arrays` (buffer, 32-bit words per particle: 1 or 4) are the
    /// particle arrays kept in cell order, `pos` among them if it should move too.
    pub fn new(
        gpu: &Gpu,
        params: &wgpu::Buffer,
        n: u32,
        cells: u32,
        pos: &wgpu::Buffer,
        arrays: &[(&wgpu::Buffer, u32)],
    ) -> CellSort {
        let cell_start = sizes::CELL_START.zeroed(gpu, cells as u64);
        let cell_of = sizes::CELL_OF.zeroed(gpu, n as u64);
        let rank = sizes::RANK.zeroed(gpu, n as u64);
        let perm = sizes::PERM.zeroed(gpu, n as u64);
        let widest = arrays.iter().map(|a| a.1).max().unwrap_or(1) as u64;
        assert!(
            widest * 4 <= sizes::SORT_SCRATCH.bytes,
            "a sorted array is wider than the sort's scratch in the size table"
        );
        let scratch = sizes::SORT_SCRATCH.zeroed(gpu, n as u64);
        let scan_kernels = ScanKernels::new(gpu);
        let scan = Scan::new(gpu, &scan_kernels, &cell_start, cells + 1);
        let count = gpu.kernel("cells_count", &[]);
        let scatter = gpu.kernel("cells_scatter", &[]);
        let sort_within = gpu.kernel("cells_sort_within", &[]);
        let count_b = count.bind(
            gpu,
            &[
                ("params", params.into()),
                ("pos", pos.into()),
                ("cell_count", (&cell_start).into()),
                ("cell_of", (&cell_of).into()),
                ("rank", (&rank).into()),
            ],
        );
        let scatter_b = scatter.bind(
            gpu,
            &[
                ("params", params.into()),
                ("cell_start", (&cell_start).into()),
                ("cell_of", (&cell_of).into()),
                ("rank", (&rank).into()),
                ("perm", (&perm).into()),
            ],
        );
        let sort_b = sort_within.bind(
            gpu,
            &[
                ("params", params.into()),
                ("cell_start", (&cell_start).into()),
                ("perm", (&perm).into()),
            ],
        );
        let reordered = arrays
            .iter()
            .map(|&(buf, width)| {
                let gather = gpu.kernel("gather", &[("WIDTH", width as f64)]);
                let bindings = gather.bind(
                    gpu,
                    &[
                        ("params", params.into()),
                        ("perm", (&perm).into()),
                        ("src", buf.into()),
                        ("dst", (&scratch).into()),
                    ],
                );
                Reordered {
                    target: buf.clone(),
                    bytes: n as u64 * 4 * width as u64,
                    words: n * width,
                    gather,
                    bindings,
                }
            })
            .collect();
        CellSort {
            n,
            cells,
            cell_start,
            perm,
            scratch,
            scan_kernels,
            scan,
            count,
            scatter,
            sort_within,
            count_b,
            scatter_b,
            sort_b,
            reordered,
            _cell_of: cell_of,
            _rank: rank,
        }
    }

    /// Records the sort: cell counts, their scan into `cell_start`, the permutation, and the
    /// reordering of every registered array.
    pub fn record(&self, rec: &mut Recorder) {
        crate::gpu::stages::run(rec, CELL_SORT, |rec, s| self.record_stage(rec, s));
    }

    fn record_stage(&self, rec: &mut Recorder, stage: Stage) {
        match stage {
            Stage::CellCount => {
                rec.clear(&self.cell_start);
                rec.dispatch(&self.count, &self.count_b, self.n);
            }
            Stage::CellScan => self.scan.record(rec, &self.scan_kernels),
            Stage::CellScatter => rec.dispatch(&self.scatter, &self.scatter_b, self.n),
            Stage::SortWithinCells => rec.dispatch(&self.sort_within, &self.sort_b, self.cells),
            Stage::Gather => {
                for r in &self.reordered {
                    rec.dispatch(&r.gather, &r.bindings, r.words);
                    rec.copy(&self.scratch, &r.target, r.bytes);
                }
            }
        }
    }
}
