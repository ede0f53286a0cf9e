//! GPU neighbour search: a counting sort of the particles into a uniform cell grid (their arrays
//! reordered into cell order), then neighbour lists in CSR form built from the grid.

mod grid;
pub mod list;
mod pages;
pub mod params;
mod sort;
pub mod stages;

pub use grid::{cell_dims, Grid};
pub use list::{Chunk, NeighbourList};
pub use sort::CellSort;

use crate::gpu::{buffer, Gpu, Recorder, Timer};
pub use params::Params;

/// The cell sort and the neighbour list of one particle set, wired together.
pub struct Neighbours {
    pub grid: Grid,
    pub params: Params,
    pub params_buf: wgpu::Buffer,
    pub sort: CellSort,
    pub list: NeighbourList,
}

impl Neighbours {
    /// `pos` holds positions (xyz relative to the domain minimum, w free); `arrays` are the
    /// particle arrays (buffer, 32-bit words per particle) to keep in cell order, `pos` included.
    /// `spacing`: the particles' lattice spacing, for the list's first capacity. `info` holds
    /// each particle's flags and refinement level; with `mixed_h` a pair is a neighbour within
    /// the support of its mean smoothing length (kernel.wgsl).
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        gpu: &Gpu,
        grid: Grid,
        h: f64,
        spacing: f64,
        layer: Option<f64>,
        n: u32,
        pos: &wgpu::Buffer,
        info: &wgpu::Buffer,
        mixed_h: bool,
        arrays: &[(&wgpu::Buffer, u32)],
    ) -> Neighbours {
        let params = Params::new(n, &grid, h, crate::sph::kernel::norm(h, layer), mixed_h);
        let params_buf = buffer::uniform(gpu, "params", &params);
        let sort = CellSort::new(gpu, &params_buf, n, grid.cells(), pos, arrays);
        let expected = list_entries_per_particle(grid.radius, spacing, layer.is_some());
        let list = NeighbourList::new(gpu, &params_buf, n, pos, info, &sort.cell_start, expected);
        Neighbours {
            grid,
            params,
            params_buf,
            sort,
            list,
        }
    }

    /// The grid's parameters, cell starts and list offsets by their WGSL names.
    pub fn resources(&self) -> Vec<(&'static str, crate::gpu::Res<'_>)> {
        vec![
            ("params", (&self.params_buf).into()),
            ("cell_start", (&self.sort.cell_start).into()),
            ("nbr_offset", (&self.list.offsets).into()),
        ]
    }

    /// Sorts the particles into cells and rebuilds the neighbour lists.
    pub fn rebuild(&mut self, gpu: &Gpu, timer: Option<&Timer>) {
        let mut rec = Recorder::new(gpu, timer);
        self.sort.record(&mut rec);
        rec.submit();
        self.list.build(gpu, timer);
    }
}

/// The neighbour list's first capacity per particle for a search radius (the list grows when a
/// build needs more): the neighbours of a particle in a full lattice of spacing `dx`, in 3D or
/// in the plane, with some margin. The memory estimate uses it too.
pub fn list_entries_per_particle(radius: f64, dx: f64, planar: bool) -> u32 {
    let r = radius / dx;
    if planar {
        (std::f64::consts::PI * r * r * 1.1) as u32 + 8
    } else {
        (4.2 * r * r * r * 1.1) as u32 + 8
    }
}
