//! `Params`, the uniform block every particle kernel reads (declared here for Rust and WGSL).

use super::Grid;
use std::f64::consts::PI;

crate::shared_struct! {
    pub struct Params as "Params" {
        /// x: particles, y: cells, z, w: unused
        pub counts: [u32; 4],
        /// cells along x, y, z; w: 1 if any axis is periodic
        pub dims: [u32; 4],
        /// 1 on periodic axes
        pub periodic: [u32; 4],
        /// domain edge lengths (m); positions are relative to the domain's minimum corner
        pub length: [f32; 4],
        /// 1 / cell edge along each axis (1/m)
        pub inv_cell: [f32; 4],
        /// x: smoothing length h (m), y: neighbour search radius squared (m^2),
        /// z: kernel normalisation 1/(pi h^3) (1/m^3), w: 1/h (1/m)
        pub sph: [f32; 4],
    }
}

impl Params {
    pub fn new(particles: u32, grid: &Grid, h: f64) -> Params {
        let p = |b: bool| b as u32;
        Params {
            counts: [particles, grid.cells(), 0, 0],
            dims: [
                grid.dims[0],
                grid.dims[1],
                grid.dims[2],
                p(grid.periodic.iter().any(|&b| b)),
            ],
            periodic: [
                p(grid.periodic[0]),
                p(grid.periodic[1]),
                p(grid.periodic[2]),
                0,
            ],
            length: [
                grid.length[0] as f32,
                grid.length[1] as f32,
                grid.length[2] as f32,
                0.0,
            ],
            inv_cell: [
                (grid.dims[0] as f64 / grid.length[0]) as f32,
                (grid.dims[1] as f64 / grid.length[1]) as f32,
                (grid.dims[2] as f64 / grid.length[2]) as f32,
                0.0,
            ],
            sph: [
                h as f32,
                (grid.radius * grid.radius) as f32,
                (1.0 / (PI * h * h * h)) as f32,
                (1.0 / h) as f32,
            ],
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
