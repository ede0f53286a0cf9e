//! Density by summation, rho_i = sum_j m_j W_ij, over the neighbour list.

use crate::gpu::{Gpu, Kernel, Recorder};
use crate::neighbours::{list::PairBindings, Neighbours};
use std::rc::Rc;

pub struct DensitySum {
    kernel: Rc<Kernel>,
    bindings: PairBindings,
    pos: wgpu::Buffer,
    density: wgpu::Buffer,
}

impl DensitySum {
    /// `pos.w` holds masses; results go to `density`.
    pub fn new(gpu: &Gpu, nb: &Neighbours, pos: &wgpu::Buffer, density: &wgpu::Buffer) -> Self {
        let kernel = gpu.kernel("density_list", &[]);
        let bindings = Self::bind(gpu, &kernel, nb, pos, density);
        DensitySum {
            kernel,
            bindings,
            pos: pos.clone(),
            density: density.clone(),
        }
    }

    fn bind(
        gpu: &Gpu,
        k: &Kernel,
        nb: &Neighbours,
        pos: &wgpu::Buffer,
        density: &wgpu::Buffer,
    ) -> PairBindings {
        nb.list.bind_pairs(
            gpu,
            k,
            &[
                ("params", (&nb.params_buf).into()),
                ("pos", pos.into()),
                ("nbr_offset", (&nb.list.offsets).into()),
                ("density", density.into()),
            ],
        )
    }

    /// Records one density pass; rebinds first if the list was reallocated or re-chunked.
    pub fn record(&mut self, gpu: &Gpu, nb: &Neighbours, rec: &mut Recorder) {
        if self.bindings.is_stale(&nb.list) {
            self.bindings = Self::bind(gpu, &self.kernel, nb, &self.pos, &self.density);
        }
        self.bindings.record(rec, &self.kernel);
    }
}
