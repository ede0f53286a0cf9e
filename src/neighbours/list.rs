//! Neighbour lists in CSR form: `offsets[i] .. offsets[i + 1]` index the entries of particle i in
//! `list`. Built by a counting pass, a scan of the counts, and a filling pass. A list longer than
//! one storage binding allows is split in chunks of particles, each on its own page (buffer), so
//! that no buffer passes the adapter's largest either; per-pair arrays (`PairArray`) have the
//! same pages.

pub use super::pages::PairArray;
use super::pages::{new_page, page_label, Page, MAX_PAIR_BYTES};
use super::stages::{ListStage, LIST_COUNT, LIST_FILL};
use crate::gpu::{buffer, scan::Scan, scan::ScanKernels, Bindings, Gpu, Kernel, Recorder, Res};
use crate::sizes;
use std::rc::Rc;

/// The particles a subset pair kernel visits: their sorted indices, or only their number when
/// the list has a single chunk.
pub enum Subset<'a> {
    Len(u32),
    Indices(&'a [u32]),
}

/// Particles `first .. first + count`, whose entries `base .. base + entries` lie on the page
/// of the same index as the chunk, from its first entry.
pub struct Chunk {
    pub first: u32,
    pub count: u32,
    pub base: u64,
    pub entries: u64,
    uniform: wgpu::Buffer,
}

crate::shared_struct! {
    pub struct ChunkParams as "Chunk" {
        /// first particle of the chunk, particles in it, first list entry of the bound range
        pub first: u32,
        pub count: u32,
        pub base: u32,
        pub _pad: u32,
    }
}

pub struct NeighbourList {
    n: u32,
    pub offsets: wgpu::Buffer,
    /// One page while the list fits one binding (it then binds whole, valid from build to
    /// build); else one page per chunk.
    pub(super) pages: Vec<Page>,
    pub chunks: Vec<Chunk>,
    /// Increases whenever a page is remade or the chunks change: bindings made before are
    /// stale.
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
    info: wgpu::Buffer,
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
    /// Dispatches `kernel` once per chunk, one thread per particle.
    pub fn record(&self, rec: &mut Recorder, kernel: &Kernel) {
        for (b, count) in &self.per_chunk {
            if *count > 0 {
                rec.dispatch(kernel, b, *count);
            }
        }
    }
}

/// (first, count, base, entries) of a chunk.
type ChunkPlan = (u32, u32, u64, u64);

fn chunk(gpu: &Gpu, plan: ChunkPlan) -> Chunk {
    let (first, count, base, entries) = plan;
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

/// Most entries one binding of the list (or of a per-pair array) may hold.
fn max_binding_entries(gpu: &Gpu) -> u64 {
    gpu.limits
        .max_storage_buffer_binding_size
        .min(gpu.limits.max_buffer_size)
        / MAX_PAIR_BYTES
}

/// Most entries one page may hold.
fn max_page_entries(gpu: &Gpu) -> u64 {
    gpu.limits.max_buffer_size / MAX_PAIR_BYTES
}

/// The counting pass runs over all particles at once; it binds the list without writing it.
#[allow(clippy::too_many_arguments)]
fn bind_count(
    gpu: &Gpu,
    k: &Kernel,
    params: &wgpu::Buffer,
    pos: &wgpu::Buffer,
    info: &wgpu::Buffer,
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
            ("info", info.into()),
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
        info: &wgpu::Buffer,
        cell_start: &wgpu::Buffer,
        expected_per_particle: u32,
    ) -> NeighbourList {
        let offsets = sizes::NBR_OFFSET.zeroed(gpu, n as u64);
        let expected = (n as u64 * expected_per_particle as u64).max(64);
        // A list that will not fit one binding gets its pages at the first build.
        let capacity = if expected <= max_binding_entries(gpu) {
            expected
        } else {
            64
        };
        let page = new_page(gpu, 0, capacity);
        let scan_kernels = ScanKernels::new(gpu);
        let scan = Scan::new(gpu, &scan_kernels, &offsets, n + 1);
        let count = gpu.kernel("neighbours", &[("FILL", 0.0)]);
        let fill = gpu.kernel("neighbours", &[("FILL", 1.0)]);
        let whole = chunk(gpu, (0, n, 0, 0));
        let count_b = bind_count(
            gpu, &count, params, pos, info, cell_start, &offsets, &whole, &page.buf,
        );
        NeighbourList {
            n,
            offsets,
            pages: vec![page],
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
            info: info.clone(),
            cell_start: cell_start.clone(),
            whole,
        }
    }

    /// Builds the lists for the current (sorted) positions. Waits for the GPU: the list's length
    /// must be known to size it.
    pub fn build(&mut self, gpu: &Gpu, timer: Option<&crate::gpu::Timer>) {
        let mut rec = Recorder::new(gpu, timer);
        crate::gpu::stages::run(&mut rec, LIST_COUNT, |rec, s| match s {
            ListStage::ListCount => rec.dispatch(&self.count, &self.count_b, self.n),
            ListStage::ListScan => self.scan.record(rec, &self.scan_kernels),
            ListStage::ListFill => unreachable!("the fill is LIST_FILL, after the length is read"),
        });
        rec.submit();
        let total = buffer::read::<u32>(gpu, &self.offsets, self.n as u64, 1)[0] as u64;
        self.entries = total;
        let plan = self.plan_chunks(gpu, total);
        let page0 = self.pages[0].buf.clone();
        self.fit_pages(gpu, &plan);
        if self.pages[0].buf != page0 {
            self.count_b = bind_count(
                gpu,
                &self.count,
                &self.params,
                &self.pos,
                &self.info,
                &self.cell_start,
                &self.offsets,
                &self.whole,
                &self.pages[0].buf,
            );
        }
        let fill = self.fill.clone();
        let fill_b = self.bind_pairs(gpu, &fill, &self.fill_resources());
        let mut rec = Recorder::new(gpu, timer);
        crate::gpu::stages::run(&mut rec, LIST_FILL, |rec, _| fill_b.record(rec, &fill));
        rec.submit();
    }

    fn fill_resources(&self) -> Vec<(&'static str, Res<'_>)> {
        vec![
            ("params", (&self.params).into()),
            ("pos", (&self.pos).into()),
            ("info", (&self.info).into()),
            ("cell_start", (&self.cell_start).into()),
            ("nbr_offset", (&self.offsets).into()),
        ]
    }

    /// The chunks of a list of `total` entries: one, binding the whole page, while it fits one
    /// binding; else runs of particles whose entries fill a binding at most, each on its own
    /// page (no pair kernel reduces across particles, so a chunk may start anywhere).
    fn plan_chunks(&self, gpu: &Gpu, total: u64) -> Vec<ChunkPlan> {
        let max = self.binding_limit.min(max_binding_entries(gpu));
        if total <= max {
            let capacity = if total <= self.pages[0].capacity && self.pages.len() == 1 {
                self.pages[0].capacity
            } else {
                (total + total / 4 + 64).min(max)
            };
            return vec![(0, self.n, 0, capacity)];
        }
        let offsets: Vec<u32> = buffer::read(gpu, &self.offsets, 0, self.n as u64 + 1);
        let n = self.n as usize;
        let mut plan = Vec::new();
        let mut first = 0usize;
        while first < n {
            let base = offsets[first] as u64;
            // the last particle boundary within one binding of `base`
            let end = offsets[first..=n].partition_point(|&o| o as u64 - base <= max) + first - 1;
            if end == first {
                gpu.abort(&format!(
                    "particle {first} has {} neighbour entries, more than one storage binding takes ({max}); the adapter's binding limit is too small for this case",
                    offsets[first + 1] as u64 - base
                ));
            }
            let entries = offsets[end] as u64 - base;
            plan.push((first as u32, (end - first) as u32, base, entries));
            first = end;
        }
        plan
    }

    /// Makes the pages the plan needs (a page is remade when too small, or more than twice
    /// too large) and the chunks; bumps `generation` when anything changed. For one chunk the
    /// planned `entries` is the page's capacity, all of it bound.
    fn fit_pages(&mut self, gpu: &Gpu, plan: &[ChunkPlan]) {
        let mut changed = false;
        let single = plan.len() == 1;
        for (k, c) in plan.iter().enumerate() {
            let need = c.3.max(1);
            let fits = |p: &Page| {
                p.capacity >= need
                    && if single {
                        p.capacity <= max_binding_entries(gpu)
                    } else {
                        p.capacity <= 2 * need + 1024
                    }
            };
            if k < self.pages.len() && fits(&self.pages[k]) {
                continue;
            }
            let capacity = if single {
                need
            } else {
                (need + need / 4 + 64).min(max_page_entries(gpu))
            };
            let page = new_page(gpu, k, capacity);
            if k < self.pages.len() {
                self.pages[k] = page;
            } else {
                self.pages.push(page);
            }
            changed = true;
        }
        for k in plan.len()..self.pages.len() {
            gpu.forget_storage(&page_label(sizes::NBR_LIST.label, k));
            changed = true;
        }
        self.pages.truncate(plan.len());
        let mut plan = plan.to_vec();
        if single {
            plan[0].3 = self.pages[0].capacity;
        }
        let same = plan.len() == self.chunks.len()
            && plan
                .iter()
                .zip(&self.chunks)
                .all(|(w, c)| *w == (c.first, c.count, c.base, c.entries));
        if changed || !same {
            self.chunks = plan.into_iter().map(|p| chunk(gpu, p)).collect();
            self.generation += 1;
        }
    }

    /// Bind groups of a pair kernel for every chunk: `shared` holds the group-0 resources; the
    /// chunk, `nbr_list` and `per_pair` arrays are bound per chunk.
    pub fn bind_pairs(&self, gpu: &Gpu, kernel: &Kernel, shared: &[(&str, Res)]) -> PairBindings {
        self.bind_pairs_with(gpu, kernel, shared, &[])
    }

    /// Chunk k's own resources: its parameters, its part of the list and of every per-pair
    /// array (on page k).
    fn chunk_resources<'a>(
        &'a self,
        k: usize,
        uniform: &'a wgpu::Buffer,
        per_pair: &[(&'a str, &'a PairArray)],
    ) -> Vec<(&'a str, Res<'a>)> {
        let len = self.chunks[k].entries.max(1);
        let mut res = vec![
            ("chunk", uniform.into()),
            ("nbr_list", Res::Range(&self.pages[k].buf, 0, len * 4)),
        ];
        for &(name, arr) in per_pair {
            let bpe = arr.bytes_per_entry;
            res.push((name, Res::Range(&arr.pages[k], 0, len * bpe)));
        }
        res
    }

    pub fn bind_pairs_with(
        &self,
        gpu: &Gpu,
        kernel: &Kernel,
        shared: &[(&str, Res)],
        per_pair: &[(&str, &PairArray)],
    ) -> PairBindings {
        let per_chunk = self
            .chunks
            .iter()
            .enumerate()
            .map(|(k, c)| {
                let mut res: Vec<(&str, Res)> = shared.to_vec();
                res.extend(self.chunk_resources(k, &c.uniform, per_pair));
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
        let uniforms: Vec<wgpu::Buffer> = self
            .chunks
            .iter()
            .zip(&ranges)
            .map(|(c, &(first, count))| chunk(gpu, (first, count, c.base, c.entries)).uniform)
            .collect();
        let per_chunk = uniforms
            .iter()
            .zip(&ranges)
            .enumerate()
            .map(|(k, (u, &(_, count)))| {
                let mut res: Vec<(&str, Res)> = shared.to_vec();
                res.extend(self.chunk_resources(k, u, &[]));
                (kernel.bind(gpu, &res), count)
            })
            .collect();
        PairBindings {
            generation: self.generation,
            per_chunk,
            _uniforms: uniforms,
        }
    }

    /// The whole list after the last build, in CSR order (waits for the GPU; for tests and
    /// diagnostics).
    pub fn read_entries(&self, gpu: &Gpu) -> Vec<u32> {
        if self.chunks.len() == 1 {
            return buffer::read(gpu, &self.pages[0].buf, 0, self.entries);
        }
        let mut v = Vec::with_capacity(self.entries as usize);
        for (c, p) in self.chunks.iter().zip(&self.pages) {
            v.extend(buffer::read::<u32>(gpu, &p.buf, 0, c.entries));
        }
        v
    }

    /// A per-pair array on this list's pages, in CSR order (waits for the GPU; for tests and
    /// diagnostics).
    pub fn read_pairs(&self, gpu: &Gpu, a: &super::pages::PairArray) -> Vec<f32> {
        let mut v = Vec::with_capacity(self.entries as usize);
        for (c, p) in self.chunks.iter().zip(&a.pages) {
            v.extend(buffer::read::<f32>(gpu, p, 0, c.entries));
        }
        v
    }

    /// Pages of the list (one buffer each; per-pair arrays have as many).
    pub fn pages(&self) -> usize {
        self.pages.len()
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn layout_matches_wgsl() {
        crate::gpu::shared_struct::assert_shared_layout::<super::ChunkParams>("density_list");
    }
}
