//! A neighbour rebuild as data: every dispatch it makes is a [`Stage`], and a rebuild is the
//! lists below, run by `gpu::stages::run`. Between LIST_COUNT and LIST_FILL the CPU reads the
//! list's length to size its pages.
//!
//! ```text
//! rebuild: CELL_SORT (CellSort::record), LIST_COUNT, read the length, LIST_FILL
//! ```

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stage {
    /// particles per cell (cells_count.wgsl), after clearing the counts
    CellCount,
    /// their prefix sum: each cell's first slot (scan_blocks.wgsl, scan_add.wgsl)
    CellScan,
    /// the permutation into cell order (cells_scatter.wgsl)
    CellScatter,
    /// a fixed order within each cell (cells_sort_within.wgsl)
    SortWithinCells,
    /// every particle array reordered (gather.wgsl), copied back
    Gather,
    /// neighbours per particle (neighbours.wgsl, FILL = false)
    ListCount,
    /// their prefix sum: each particle's first entry
    ListScan,
    /// the entries (neighbours.wgsl, FILL = true), chunk by chunk
    ListFill,
}

impl crate::gpu::stages::Stage for Stage {
    fn name(self) -> &'static str {
        match self {
            Stage::CellCount => "cells_count",
            Stage::CellScan => "cells_scan",
            Stage::CellScatter => "cells_scatter",
            Stage::SortWithinCells => "cells_sort_within",
            Stage::Gather => "gather",
            Stage::ListCount => "neighbours:count",
            Stage::ListScan => "neighbours:scan",
            Stage::ListFill => "neighbours:fill",
        }
    }
}

pub const CELL_SORT: &[Stage] = &[
    Stage::CellCount,
    Stage::CellScan,
    Stage::CellScatter,
    Stage::SortWithinCells,
    Stage::Gather,
];
pub const LIST_COUNT: &[Stage] = &[Stage::ListCount, Stage::ListScan];
pub const LIST_FILL: &[Stage] = &[Stage::ListFill];
