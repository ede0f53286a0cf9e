//! Density by summation, rho_i = sum_j m_j W_ij, over the neighbour list.

use crate::gpu::{Gpu, Kernel, Recorder};
use crate::neighbours::{list::PairBindings, Neighbours};
use std::rc::Rc;

pub struct DensitySum {
    kernel: Rc<Kernel>,
    bindings: PairBindings,
    pos: wgpu::Buffer,
    density: wgpu::Buffer,
    /// flag words, all clear: a plain particle set, none removed
    info: wgpu::Buffer,
}

impl DensitySum {
    /// `pos.w` holds masses; results go to `density`.
    pub fn new(gpu: &Gpu, nb: &Neighbours, pos: &wgpu::Buffer, density: &wgpu::Buffer) -> Self {
        let kernel = gpu.kernel("density_list", &[]);
        let info =
            crate::gpu::buffer::storage_zeroed(gpu, "info", nb.params.particles.max(1) as u64 * 4);
        let bindings = Self::bind(gpu, &kernel, nb, [pos, density, &info]);
        DensitySum {
            kernel,
            bindings,
            pos: pos.clone(),
            density: density.clone(),
            info,
        }
    }

    fn bind(
        gpu: &Gpu,
        k: &Kernel,
        nb: &Neighbours,
        [pos, density, info]: [&wgpu::Buffer; 3],
    ) -> PairBindings {
        nb.list.bind_pairs(
            gpu,
            k,
            &[
                ("params", (&nb.params_buf).into()),
                ("pos", pos.into()),
                ("nbr_offset", (&nb.list.offsets).into()),
                ("density", density.into()),
                ("info", info.into()),
            ],
        )
    }

    /// Records one density pass; rebinds first if the list was reallocated or re-chunked.
    pub fn record(&mut self, gpu: &Gpu, nb: &Neighbours, rec: &mut Recorder) {
        if self.bindings.is_stale(&nb.list) {
            let bufs = [&self.pos, &self.density, &self.info];
            self.bindings = Self::bind(gpu, &self.kernel, nb, bufs);
        }
        self.bindings.record(rec, &self.kernel);
    }
}
