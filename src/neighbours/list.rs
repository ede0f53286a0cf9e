//! Neighbour lists in CSR form: `offsets[i] .. offsets[i + 1]` index the entries of particle i in
//! `list`. Built by a counting pass, a scan of the counts, and a filling pass. A list longer than
//! one storage binding allows is used in chunks of particles.

use crate::gpu::{buffer, scan::Scan, scan::ScanKernels, Bindings, Gpu, Kernel, Recorder, Res};
use std::rc::Rc;

/// The particles a subset pair kernel visits: their sorted indices, or only their number when
/// the list has a single chunk.
pub enum Subset<'a> {
    Len(u32),
    Indices(&'a [u32]),
}

/// Particles `first .. first + count`, whose entries lie in `base .. base + entries`.
pub struct Chunk {
    pub first: u32,
    pub count: u32,
    pub base: u64,
    pub entries: u64,
    uniform: wgpu::Buffer,
}

#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct ChunkParams {
    first: u32,
    count: u32,
    base: u32,
    _pad: u32,
}

pub struct NeighbourList {
    n: u32,
    pub offsets: wgpu::Buffer,
    pub list: wgpu::Buffer,
    capacity: u64,
    pub chunks: Vec<Chunk>,
    /// Increases whenever `list` is reallocated: bindings made before are stale.
    pub generation: u64,
    /// Entries in the list after the last build.
    pub entries: u64,
    /// Most entries one binding may hold: the adapter's limit, or less to test chunking.
    pub binding_limit: u64,
    scan_kernels: ScanKernels,
    scan: Scan,
    count: Rc<Kernel>,
    fill: Rc<Kernel>,
    count_b: Bindings,
    params: wgpu::Buffer,
    pos: wgpu::Buffer,
    cell_start: wgpu::Buffer,
    whole: Chunk,
}

/// One kernel's bind groups for every chunk of a neighbour list.
pub struct PairBindings {
    generation: u64,
    per_chunk: Vec<(Bindings, u32)>,
    /// chunk parameters made for this binding (subsets of particles)
    _uniforms: Vec<wgpu::Buffer>,
}

impl PairBindings {
    pub fn is_stale(&self, list: &NeighbourList) -> bool {
        self.generation != list.generation
    }
    /// Dispatches a reduction kernel once per chunk (RWG * RSPAN particles a workgroup).
    pub fn record_reduce(&self, rec: &mut Recorder, kernel: &Kernel) {
        for (b, count) in &self.per_chunk {
            if *count > 0 {
                rec.dispatch_reduce(kernel, b, *count);
            }
        }
    }

    /// Dispatches `kernel` once per chunk, one thread per particle.
    pub fn record(&self, rec: &mut Recorder, kernel: &Kernel) {
        for (b, count) in &self.per_chunk {
            if *count > 0 {
                rec.dispatch(kernel, b, *count);
            }
        }
    }
}

fn chunk(gpu: &Gpu, first: u32, count: u32, base: u64, entries: u64) -> Chunk {
    let uniform = buffer::uniform(
        gpu,
        "chunk",
        &ChunkParams {
            first,
            count,
            base: base as u32,
            _pad: 0,
        },
    );
    Chunk {
        first,
        count,
        base,
        entries,
        uniform,
    }
}

fn max_binding_entries(gpu: &Gpu) -> u64 {
    gpu.limits
        .max_storage_buffer_binding_size
        .min(gpu.limits.max_buffer_size)
        / 4
}

/// The counting pass runs over all particles at once; it binds the list without writing it.
#[allow(clippy::too_many_arguments)]
fn bind_count(
    gpu: &Gpu,
    k: &Kernel,
    params: &wgpu::Buffer,
    pos: &wgpu::Buffer,
    cell_start: &wgpu::Buffer,
    offsets: &wgpu::Buffer,
    whole: &Chunk,
    list: &wgpu::Buffer,
) -> Bindings {
    let bytes = list.size().min(max_binding_entries(gpu) * 4);
    k.bind(
        gpu,
        &[
            ("params", params.into()),
            ("pos", pos.into()),
            ("cell_start", cell_start.into()),
            ("nbr_offset", offsets.into()),
            ("chunk", (&whole.uniform).into()),
            ("nbr_list", Res::Range(list, 0, bytes)),
        ],
    )
}

impl NeighbourList {
    pub fn new(
        gpu: &Gpu,
        params: &wgpu::Buffer,
        n: u32,
        pos: &wgpu::Buffer,
        cell_start: &wgpu::Buffer,
        expected_per_particle: u32,
    ) -> NeighbourList {
        let offsets = buffer::storage_zeroed(gpu, "nbr_offset", (n as u64 + 1) * 4);
        let capacity = (n as u64 * expected_per_particle as u64).max(64);
        let capacity = capacity.min(gpu.limits.max_buffer_size / 4);
        let list = buffer::storage_zeroed(gpu, "nbr_list", capacity * 4);
        let scan_kernels = ScanKernels::new(gpu);
        let scan = Scan::new(gpu, &scan_kernels, &offsets, n + 1);
        let count = gpu.kernel("neighbours", &[("FILL", 0.0)]);
        let fill = gpu.kernel("neighbours", &[("FILL", 1.0)]);
        let whole = chunk(gpu, 0, n, 0, 0);
        let count_b = bind_count(
            gpu, &count, params, pos, cell_start, &offsets, &whole, &list,
        );
        NeighbourList {
            n,
            offsets,
            list,
            capacity,
            chunks: Vec::new(),
            generation: 0,
            entries: 0,
            binding_limit: max_binding_entries(gpu),
            scan_kernels,
            scan,
            count,
            fill,
            count_b,
            params: params.clone(),
            pos: pos.clone(),
            cell_start: cell_start.clone(),
            whole,
        }
    }

    /// Builds the lists for the current (sorted) positions. Waits for the GPU: the list's length
    /// must be known to size it.
    pub fn build(&mut self, gpu: &Gpu, timer: Option<&crate::gpu::Timer>) {
        let mut rec = Recorder::new(gpu, timer);
        rec.dispatch(&self.count, &self.count_b, self.n);
        self.scan.record(&mut rec, &self.scan_kernels);
        rec.submit();
        let total = buffer::read::<u32>(gpu, &self.offsets, self.n as u64, 1)[0] as u64;
        self.entries = total;
        if total > self.capacity {
            let max = gpu.limits.max_buffer_size / 4;
            if total > max {
                gpu.abort(&format!(
                    "the neighbour list needs {total} entries ({} MiB) in one buffer; the adapter's largest buffer is {} MiB (a coarser numerics.dx, or an adapter with larger buffers)",
                    (total * 4) >> 20,
                    gpu.limits.max_buffer_size >> 20
                ));
            }
            self.capacity = (total + total / 4 + 64).min(max);
            self.list = buffer::storage_zeroed(gpu, "nbr_list", self.capacity * 4);
            self.generation += 1;
            self.count_b = bind_count(
                gpu,
                &self.count,
                &self.params,
                &self.pos,
                &self.cell_start,
                &self.offsets,
                &self.whole,
                &self.list,
            );
        }
        self.split_chunks(gpu, total);
        let fill = self.fill.clone();
        let fill_b = self.bind_pairs(gpu, &fill, &self.fill_resources());
        let mut rec = Recorder::new(gpu, timer);
        fill_b.record(&mut rec, &fill);
        rec.submit();
    }

    fn fill_resources(&self) -> Vec<(&'static str, Res<'_>)> {
        vec![
            ("params", (&self.params).into()),
            ("pos", (&self.pos).into()),
            ("cell_start", (&self.cell_start).into()),
            ("nbr_offset", (&self.offsets).into()),
        ]
    }

    /// Splits the particles into chunks whose entries fit one binding. A single chunk binds the
    /// whole capacity, so it stays valid from build to build; new chunks bump `generation`.
    fn split_chunks(&mut self, gpu: &Gpu, total: u64) {
        let max = self.binding_limit.min(max_binding_entries(gpu));
        let mut want: Vec<(u32, u32, u64, u64)> = Vec::new();
        if total <= max {
            want.push((0, self.n, 0, self.capacity.min(max)));
        } else {
            let align = (gpu.limits.min_storage_buffer_offset_alignment as u64 / 4).max(1);
            let offsets: Vec<u32> = buffer::read(gpu, &self.offsets, 0, self.n as u64 + 1);
            let mut first = 0usize;
            while first < self.n as usize {
                let base = offsets[first] as u64 / align * align;
                // Chunks start on whole reduction blocks, so reduction kernels over pairs
                // write their partials without overlap.
                let block = crate::gpu::dispatch::REDUCE_BLOCK as usize;
                let mut end = (first + block).min(self.n as usize);
                while end < self.n as usize
                    && offsets[(end + block).min(self.n as usize)] as u64 - base <= max
                {
                    end = (end + block).min(self.n as usize);
                }
                let entries = offsets[end] as u64 - base;
                assert!(
                    entries <= max,
                    "one particle's neighbours exceed a storage binding"
                );
                want.push((first as u32, (end - first) as u32, base, entries));
                first = end;
            }
        }
        let same = want.len() == self.chunks.len()
            && want
                .iter()
                .zip(&self.chunks)
                .all(|(w, c)| *w == (c.first, c.count, c.base, c.entries));
        if !same {
            self.chunks = want
                .into_iter()
                .map(|(f, c, b, e)| chunk(gpu, f, c, b, e))
                .collect();
            self.generation += 1;
        }
    }

    /// Bind groups of a pair kernel for every chunk: `shared` holds the group-0 resources; the
    /// chunk, `nbr_list` and `per_pair` arrays (name, buffer, bytes per entry) are bound per chunk.
    pub fn bind_pairs(&self, gpu: &Gpu, kernel: &Kernel, shared: &[(&str, Res)]) -> PairBindings {
        self.bind_pairs_with(gpu, kernel, shared, &[])
    }

    pub fn bind_pairs_with(
        &self,
        gpu: &Gpu,
        kernel: &Kernel,
        shared: &[(&str, Res)],
        per_pair: &[(&str, &wgpu::Buffer, u64)],
    ) -> PairBindings {
        let per_chunk = self
            .chunks
            .iter()
            .map(|c| {
                let mut res: Vec<(&str, Res)> = shared.to_vec();
                res.push(("chunk", (&c.uniform).into()));
                let len = c.entries.max(1);
                res.push(("nbr_list", Res::Range(&self.list, c.base * 4, len * 4)));
                for &(name, buf, bpe) in per_pair {
                    res.push((name, Res::Range(buf, c.base * bpe, len * bpe)));
                }
                (kernel.bind(gpu, &res), c.count)
            })
            .collect();
        PairBindings {
            generation: self.generation,
            per_chunk,
            _uniforms: Vec::new(),
        }
    }

    /// Bind groups of a pair kernel that runs over a subset of the particles, listed by index
    /// (ascending) in a buffer the kernel reads as `idx[chunk.first + t]`: `indices` is that
    /// list (or just its length when the list has one chunk) for splitting it by chunk.
    pub fn bind_pairs_subset(
        &self,
        gpu: &Gpu,
        kernel: &Kernel,
        shared: &[(&str, Res)],
        indices: Subset,
    ) -> PairBindings {
        let ranges: Vec<(u32, u32)> = match indices {
            Subset::Len(n) => {
                assert!(
                    self.chunks.len() <= 1,
                    "a chunked list needs the subset's indices"
                );
                vec![(0, n)]
            }
            Subset::Indices(idx) => self
                .chunks
                .iter()
                .map(|c| {
                    let a = idx.partition_point(|&i| i < c.first);
                    let b = idx.partition_point(|&i| i < c.first + c.count);
                    (a as u32, (b - a) as u32)
                })
                .collect(),
        };
        let mut uniforms = Vec::new();
        let mut per_chunk = Vec::new();
        for (c, &(first, count)) in self.chunks.iter().zip(&ranges) {
            let u = chunk(gpu, first, count, c.base, c.entries).uniform;
            let mut res: Vec<(&str, Res)> = shared.to_vec();
            res.push(("chunk", (&u).into()));
            let len = c.entries.max(1);
            res.push(("nbr_list", Res::Range(&self.list, c.base * 4, len * 4)));
            per_chunk.push((kernel.bind(gpu, &res), count));
            uniforms.push(u);
        }
        PairBindings {
            generation: self.generation,
            per_chunk,
            _uniforms: uniforms,
        }
    }

    /// Capacity of the list in entries (per-pair arrays must be at least this long).
    pub fn capacity(&self) -> u64 {
        self.capacity
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn layout_matches_wgsl() {
        crate::assert_wgsl_layout!(
            super::ChunkParams,
            "density_list",
            "Chunk",
            [first, count, base, _pad]
        );
    }
}
