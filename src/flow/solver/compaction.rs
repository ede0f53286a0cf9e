//! The index lists the flow kernels run over, remade after every neighbour rebuild and phase
//! change: which particles move, the solids next to them, the wall list (wall_list.rs), and the
//! pair kernels' bindings over them.

use super::{FlowInputs, FlowSolver, SubsetBound};
use crate::flow::stages::{self, At, Stage, Twice};
use crate::gpu::{buffer, Kernel, Recorder};
use crate::neighbours::list::Subset;

impl FlowSolver {
    /// Marks which particles move (from their enthalpies), at the start of a run.
    pub fn init_phases(&mut self, inp: FlowInputs) {
        self.refresh(inp);
        let mut rec = Recorder::new(inp.gpu, None);
        self.run_stages(&mut rec, &[Stage::Phase]);
        rec.submit();
        self.phases_changed(inp);
    }

    /// After a phase change (a heat step) or a rebuild: marks the solids next to the liquid
    /// and compacts the index lists the flow kernels run over.
    pub fn phases_changed(&mut self, inp: FlowInputs) {
        let gpu = inp.gpu;
        self.refresh(inp);
        let mut rec = Recorder::new(gpu, None);
        self.run_stages(&mut rec, stages::COMPACTION);
        rec.copy_range(
            &self.mark_mobile,
            self.n as u64 * 4,
            self.staging.buffer(),
            0,
            4,
        );
        rec.copy_range(
            &self.mark_wall,
            self.n as u64 * 4,
            self.staging.buffer(),
            4,
            4,
        );
        rec.submit();
        let counts: Vec<u32> = self.staging.read(gpu, 8);
        self.mobile = counts[0];
        self.walls = counts[1];
        self.params.mobile = self.mobile;
        self.params.walls = self.walls;
        buffer::write(gpu, &self.params_buf, &[self.params]);
        // Read back once (only where the list is chunked): the wall list and the bindings
        // both split the walls by chunk.
        let walls = self.wall_indices(inp);
        self.build_wall_list(inp, &walls);
        self.bind_subsets(inp, &walls);
    }

    /// The wall indices where the list is chunked (a subset is split by them), else none.
    pub(super) fn wall_indices(&self, inp: FlowInputs) -> Vec<u32> {
        if inp.nb.list.chunks.len() > 1 {
            buffer::read(inp.gpu, &self.wall_idx, 0, self.walls as u64)
        } else {
            Vec::new()
        }
    }

    /// Remakes the wall list for the walls just compacted (wall_list.rs); `walls`: their
    /// indices from `wall_indices`.
    fn build_wall_list(&mut self, inp: FlowInputs, walls: &[u32]) {
        let (gpu, nb) = (inp.gpu, inp.nb);
        let chunked = nb.list.chunks.len() > 1;
        let bind = |s: &Self, k: &Kernel| {
            nb.list
                .bind_pairs_subset(gpu, k, &s.pool(inp), subset(chunked, walls, s.walls))
        };
        let count = bind(self, &self.wall_list.count);
        let entries =
            self.wall_list
                .count_entries(gpu, &self.scan_kernels, &count, self.n, &self.staging);
        self.wall_list.in_use = self.wall_list.reserve(gpu, entries);
        if self.wall_list.in_use {
            let fill = bind(self, &self.wall_list.fill);
            self.wall_list.fill_entries(gpu, &fill);
        }
    }

    /// The wall pressure's pipelines: over the wall list where it is in use.
    pub(super) fn wall_kernels(&self) -> &Twice {
        if self.wall_list.in_use {
            &self.k.wall_compact
        } else {
            &self.k.wall
        }
    }

    /// Binds the pair kernels over the index lists; `walls`: the wall indices from
    /// `wall_indices`.
    pub(super) fn bind_subsets(&mut self, inp: FlowInputs, walls: &[u32]) {
        let (gpu, nb) = (inp.gpu, inp.nb);
        let chunked = nb.list.chunks.len() > 1;
        let mobile: Vec<u32> = if chunked {
            buffer::read(gpu, &self.mobile_idx, 0, self.mobile as u64)
        } else {
            Vec::new()
        };
        let pool = self.pool(inp);
        let both = |t: &Twice, idx: &[u32], n: u32| {
            [
                nb.list
                    .bind_pairs_subset(gpu, t.at(At::Start), &pool, subset(chunked, idx, n)),
                nb.list
                    .bind_pairs_subset(gpu, t.at(At::Predicted), &pool, subset(chunked, idx, n)),
            ]
        };
        self.sb = Some(SubsetBound {
            density: both(&self.k.density, &mobile, self.mobile),
            forces: both(&self.k.forces, &mobile, self.mobile),
            wall: both(self.wall_kernels(), walls, self.walls),
            normal: self.k.normal.as_ref().map(|t| {
                [
                    both(&t.raw, &mobile, self.mobile),
                    both(&t.smooth, &mobile, self.mobile),
                ]
            }),
        });
    }

    /// After a neighbour rebuild: positions are the new reference for the skin test; flags
    /// clear; the index lists are remade for the new particle order.
    pub fn after_rebuild(&mut self, inp: FlowInputs) {
        self.refresh(inp);
        let mut rec = Recorder::new(inp.gpu, None);
        rec.copy(&inp.st.pos, &self.pos_build, self.n as u64 * 16);
        rec.clear(&self.flags);
        rec.submit();
        self.batch.rebuilt();
        self.phases_changed(inp);
    }
}

fn subset(chunked: bool, idx: &[u32], n: u32) -> Subset<'_> {
    if chunked {
        Subset::Indices(idx)
    } else {
        Subset::Len(n)
    }
}
