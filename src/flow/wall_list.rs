//! The wall list: for each solid next to the melt, the neighbour-list entries of its moving
//! neighbours (flow_wall_list.wgsl), remade at every compaction, so that the wall pressure of
//! every flow step visits only them. In a weld most of a wall particle's neighbours are solid,
//! and scanning them all cost two loads an entry at every evaluation: in the gap CI case the wall
//! pressure took 37% of the run, twice the forces. Where the list would not fit one storage
//! binding, the wall pressure scans the whole neighbour list instead; the sums are the same to
//! the bit either way (the entries keep their order).

use crate::gpu::scan::{Scan, ScanKernels};
use crate::gpu::{buffer, Gpu, Kernel, Recorder, Res};
use crate::neighbours::list::PairBindings;
use crate::sizes;
use std::rc::Rc;

/// `EBWELD_WALL_LIST=off`: the wall pressure always scans the whole neighbour list (a developer
/// switch, so that the test `limits` runs that path too and compares it with the wall list's).
pub const WALL_LIST_ENV: &str = "EBWELD_WALL_LIST";

pub struct WallList {
    /// per wall slot, its first entry (after the scan; the count before it), n + 1 words
    offset: wgpu::Buffer,
    entries: wgpu::Buffer,
    /// entries `entries` holds
    capacity: u64,
    scan: Scan,
    pub count: Rc<Kernel>,
    pub fill: Rc<Kernel>,
    /// whether the last build fitted, so the wall pressure reads it (else the whole list)
    pub in_use: bool,
    /// false under `EBWELD_WALL_LIST=off`
    allowed: bool,
}

impl WallList {
    pub fn new(gpu: &Gpu, scan_kernels: &ScanKernels, n: u32) -> WallList {
        let offset = sizes::WALL_NBR_OFFSET.zeroed(gpu, n as u64);
        let scan = Scan::new(gpu, scan_kernels, &offset, n + 1);
        WallList {
            offset,
            entries: sizes::WALL_NBR.zeroed(gpu, 1),
            capacity: 1,
            scan,
            count: gpu.kernel("flow_wall_list", &[("FILL", 0.0)]),
            fill: gpu.kernel("flow_wall_list", &[("FILL", 1.0)]),
            in_use: false,
            allowed: std::env::var(WALL_LIST_ENV).map_or(true, |v| v != "off"),
        }
    }

    pub fn resources(&self) -> [(&'static str, Res<'_>); 2] {
        [
            ("wall_nbr_offset", (&self.offset).into()),
            ("wall_nbr", (&self.entries).into()),
        ]
    }

    /// Counts each wall's moving neighbours (`count`: the count kernel bound over the walls) and
    /// scans the counts into offsets; returns the entries the list needs (waits for the GPU).
    pub fn count_entries(
        &self,
        gpu: &Gpu,
        scan_kernels: &ScanKernels,
        count: &PairBindings,
        n: u32,
        staging: &buffer::Staging,
    ) -> u64 {
        let mut rec = Recorder::new(gpu, None);
        rec.clear(&self.offset);
        count.record(&mut rec, &self.count);
        self.scan.record(&mut rec, scan_kernels);
        rec.copy_range(&self.offset, n as u64 * 4, staging.buffer(), 0, 4);
        rec.submit();
        staging.read::<u32>(gpu, 4)[0] as u64
    }

    /// Whether `entries` fit one binding; if so, room for them (the old entries are dropped).
    pub fn reserve(&mut self, gpu: &Gpu, entries: u64) -> bool {
        let limit = gpu
            .limits
            .max_storage_buffer_binding_size
            .min(gpu.limits.max_buffer_size)
            / sizes::WALL_NBR.bytes;
        if entries > limit || !self.allowed {
            return false;
        }
        if entries > self.capacity {
            // A quarter more than asked: the pool grows over many compactions.
            self.capacity = (entries + entries / 4).min(limit);
            self.entries = sizes::WALL_NBR.zeroed(gpu, self.capacity);
        }
        true
    }

    /// Copies the entries (`fill`: the fill kernel bound over the walls, after `reserve`).
    pub fn fill_entries(&self, gpu: &Gpu, fill: &PairBindings) {
        let mut rec = Recorder::new(gpu, None);
        fill.record(&mut rec, &self.fill);
        rec.submit();
    }
}
