//! `Params`, the uniform block every particle kernel reads (declared here for Rust and WGSL).

use super::Grid;

crate::shared_struct! {
    pub struct Params as "Params" {
        /// cells along x, y, z
        pub dims: [u32; 3],
        /// 1 if any axis is periodic
        pub any_periodic: u32,
        /// 1 on periodic axes
        pub periodic: [u32; 3],
        /// particles
        pub particles: u32,
        /// domain edge lengths (m); positions are relative to the domain's minimum corner
        pub length: [f32; 3],
        /// cells of the grid
        pub cells: u32,
        /// 1 / cell edge along each axis (1/m)
        pub inv_cell: [f32; 3],
        /// smoothing length h (m)
        pub h: f32,
        /// neighbour search radius squared (m^2)
        pub radius2: f32,
        /// kernel normalisation (1/m^3): 1/(pi h^3) in 3D (crate::sph::kernel::norm)
        pub kernel_norm: f32,
        /// 1/h (1/m)
        pub inv_h: f32,
        /// cells scanned on each side of a particle's own along each axis (Grid::reach)
        pub reach: u32,
        /// 1 where refined bodies give particles smoothing lengths h / 2^level (kernel.wgsl),
        /// 0 where every particle has h
        pub mixed_h: u32,
        pub _pad0: u32,
        pub _pad1: u32,
        pub _pad2: u32,
    }
}

impl Params {
    /// `kernel_norm`: crate::sph::kernel::norm for the case's dimensions.
    pub fn new(particles: u32, grid: &Grid, h: f64, kernel_norm: f64, mixed_h: bool) -> Params {
        let p = |b: bool| b as u32;
        Params {
            dims: grid.dims,
            any_periodic: p(grid.periodic.iter().any(|&b| b)),
            periodic: grid.periodic.map(p),
            particles,
            length: grid.length.map(|l| l as f32),
            cells: grid.cells(),
            inv_cell: [0, 1, 2].map(|a| (grid.dims[a] as f64 / grid.length[a]) as f32),
            h: h as f32,
            radius2: (grid.radius * grid.radius) as f32,
            kernel_norm: kernel_norm as f32,
            inv_h: (1.0 / h) as f32,
            reach: grid.reach,
            mixed_h: mixed_h as u32,
            _pad0: 0,
            _pad1: 0,
            _pad2: 0,
        }
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn layout_matches_wgsl() {
        crate::gpu::shared_struct::assert_shared_layout::<super::Params>("density_list");
    }
}
