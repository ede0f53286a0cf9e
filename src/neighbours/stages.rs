//! A neighbour rebuild as data: every dispatch it makes is a [`SortStage`] or a [`ListStage`], and a rebuild is the
//! lists below, run by `gpu::stages::run`. Between LIST_COUNT and LIST_FILL the CPU reads the
//! list's length to size its pages.
//!
//! ```text
//! rebuild: CELL_SORT (CellSort::record), LIST_COUNT, read the length, LIST_FILL
//! ```

/// The stages of the cell sort.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SortStage {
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
}

/// The stages of the list build.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ListStage {
    /// neighbours per particle (neighbours.wgsl, FILL = false)
    ListCount,
    /// their prefix sum: each particle's first entry
    ListScan,
    /// the entries (neighbours.wgsl, FILL = true), chunk by chunk
    ListFill,
}

impl crate::gpu::stages::Stage for SortStage {
    fn name(self) -> &'static str {
        match self {
            SortStage::CellCount => "cells_count",
            SortStage::CellScan => "cells_scan",
            SortStage::CellScatter => "cells_scatter",
            SortStage::SortWithinCells => "cells_sort_within",
            SortStage::Gather => "gather",
        }
    }
}

impl crate::gpu::stages::Stage for ListStage {
    fn name(self) -> &'static str {
        match self {
            ListStage::ListCount => "neighbours:count",
            ListStage::ListScan => "neighbours:scan",
            ListStage::ListFill => "neighbours:fill",
        }
    }
}

pub const CELL_SORT: &[SortStage] = &[
    SortStage::CellCount,
    SortStage::CellScan,
    SortStage::CellScatter,
    SortStage::SortWithinCells,
    SortStage::Gather,
];
pub const LIST_COUNT: &[ListStage] = &[ListStage::ListCount, ListStage::ListScan];
pub const LIST_FILL: &[ListStage] = &[ListStage::ListFill];
