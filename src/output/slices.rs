//! Field samples for the pictures, computed on the GPU: SPH interpolations of the particles onto
//! the pixels of a plane (shaders/slice.wgsl: side view, cross-section), and the visible surface
//! seen from above (shaders/slice_surface.wgsl: top view, height map). A pixel is material only
//! where the particles' kernel sum sum_j V_j W reaches 1/2, so faces sit where the material's
//! faces are, not a kernel's reach beyond them. The pictures themselves: output::pictures.

use crate::gpu::{buffer, Bindings, Gpu, Kernel, Recorder, Res};
use std::rc::Rc;

crate::shared_struct! {
    pub struct SliceParams as "SliceParams" {
        pub origin: [f32; 4],
        pub axis_u: [f32; 4],
        pub axis_v: [f32; 4],
        /// the whole grid's width and height (pixels)
        pub width: u32,
        pub height: u32,
        /// the first row sampled now, and how many (a band, when the grid is larger than one
        /// binding)
        pub first_row: u32,
        pub rows: u32,
    }
}

crate::shared_struct! {
    /// One pixel's sample (shaders/shared/slice_sample.wgsl).
    pub struct SlicePixel as "SlicePixel" {
        /// temperature now (K)
        pub temperature: f32,
        /// sum_j V_j W: about 1 inside material, below 1/2 outside
        pub occupancy: f32,
        pub liquid_fraction: f32,
        /// (peak enthalpy - the fused threshold) / latent heat of fusion: >= 0 where the metal
        /// has been molten (the fusion zone of the weld answers)
        pub fusion_margin: f32,
        /// the highest temperature reached (K)
        pub peak_temperature: f32,
        /// of the surface views: the surface's height above the domain's floor (m), -1 where the
        /// column holds no material
        pub height: f32,
        pub pad0: f32,
        pub pad1: f32,
    }
}

/// A pixel between four samples: the occupancy interpolated with the weights `w`; the fields
/// from the corners inside the material (their weights renormalised), else the heaviest corner.
fn bilinear(c: [SlicePixel; 4], w: [f32; 4]) -> SlicePixel {
    let occupancy: f32 = (0..4).map(|k| w[k] * c[k].occupancy).sum();
    let inside: f32 = (0..4).filter(|&k| c[k].inside()).map(|k| w[k]).sum();
    let mut p = if inside > 0.0 {
        let mix = |f: &dyn Fn(&SlicePixel) -> f32| -> f32 {
            (0..4)
                .filter(|&k| c[k].inside())
                .map(|k| w[k] * f(&c[k]))
                .sum::<f32>()
                / inside
        };
        SlicePixel {
            temperature: mix(&|p| p.temperature),
            liquid_fraction: mix(&|p| p.liquid_fraction),
            fusion_margin: mix(&|p| p.fusion_margin),
            peak_temperature: mix(&|p| p.peak_temperature),
            height: mix(&|p| p.height),
            ..SlicePixel::default()
        }
    } else {
        let k = (0..4).max_by(|&a, &b| w[a].total_cmp(&w[b])).unwrap();
        c[k]
    };
    p.occupancy = occupancy;
    p
}

/// A pixel is material where the kernel sum reaches this.
pub const INSIDE: f32 = 0.5;

impl SlicePixel {
    pub fn inside(&self) -> bool {
        self.occupancy >= INSIDE
    }
    pub fn fused(&self) -> bool {
        self.inside() && self.fusion_margin >= 0.0
    }
}

/// A rectangle in space: origin (m, absolute) and two edges; u runs left to right, v bottom to
/// top in the picture.
#[derive(Debug, Clone)]
pub struct Plane {
    pub origin: [f64; 3],
    pub u: [f64; 3],
    pub v: [f64; 3],
    /// the axes' names and the coordinate (m) at u = 0 and v = 0 of each
    pub u_name: &'static str,
    pub v_name: &'static str,
    pub u0: f64,
    pub v0: f64,
}

impl Plane {
    fn len(a: [f64; 3]) -> f64 {
        (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
    }
    pub fn width(&self) -> f64 {
        Self::len(self.u)
    }
    pub fn height(&self) -> f64 {
        Self::len(self.v)
    }
}

/// What a sample grid shows: the fields on the plane, or the surface seen from above it (the
/// plane then horizontal, at the height the columns start from).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum View {
    Plane,
    SurfaceFromAbove,
}

/// A grid of samples: `plane` in w x h pixels, showing `view`.
#[derive(Debug, Clone)]
pub struct Raster {
    pub plane: Plane,
    pub view: View,
    pub w: u32,
    pub h: u32,
}

/// Samples fields on planes; bound to the particle arrays of one simulation.
pub struct Sampler {
    fields_kernel: Rc<Kernel>,
    plane: Rc<Kernel>,
    surface: Rc<Kernel>,
    params: wgpu::Buffer,
    pixels: wgpu::Buffer,
    capacity: u64,
    /// per particle: the fields the pixels average (shaders/slice_fields.wgsl)
    fields: wgpu::Buffer,
    particles: u64,
    bindings: Option<[Bindings; 3]>,
    domain_min: [f64; 3],
}

impl Sampler {
    pub fn new(gpu: &Gpu, domain_min: [f64; 3]) -> Sampler {
        Sampler {
            fields_kernel: gpu.kernel("slice_fields", &[]),
            plane: gpu.kernel("slice", &[]),
            surface: gpu.kernel("slice_surface", &[]),
            params: buffer::uniform(gpu, "slice params", &SliceParams::default()),
            pixels: buffer::storage_zeroed(gpu, "slice pixels", 32),
            capacity: 0,
            fields: buffer::storage_zeroed(gpu, "slice fields", 16),
            particles: 0,
            bindings: None,
            domain_min,
        }
    }

    /// Samples `plane` on a w x h grid, row 0 at v = 0, from the `particles` in the pool.
    /// Every sample scans the particles of the cells within a search radius (the surface view
    /// marches a column down through them), and the fields vary over the kernel's width, 1.3 dx
    /// and more: so samples are no closer than a quarter of the spacing `dx`, and the pixels
    /// between them are interpolated (bilinear in the occupancy, the fields from the corners
    /// inside the material).
    pub fn sample(
        &mut self,
        gpu: &Gpu,
        pool: &[(&str, Res)],
        particles: u64,
        raster: &Raster,
        dx: f64,
    ) -> Vec<SlicePixel> {
        let &Raster {
            ref plane,
            view,
            w,
            h,
        } = raster;
        let pixel = plane.width() / w as f64;
        let f = ((dx / 4.0 / pixel).floor() as u32).max(1);
        if f == 1 {
            return self.sample_grid(gpu, pool, particles, raster);
        }
        // Coarse sample (a, b) sits on the centre of fine pixel (a f, b f); one more row and
        // column than needed so that every fine pixel has four corners.
        let (wc, hc) = ((w - 1) / f + 2, (h - 1) / f + 2);
        let mut coarse = Raster {
            plane: plane.clone(),
            view,
            w: wc,
            h: hc,
        };
        let (fu, fv) = (f as f64 / w as f64, f as f64 / h as f64);
        for a in 0..3 {
            coarse.plane.origin[a] +=
                (0.5 - 0.5 * f as f64) * (plane.u[a] / w as f64 + plane.v[a] / h as f64);
            coarse.plane.u[a] = plane.u[a] * fu * wc as f64;
            coarse.plane.v[a] = plane.v[a] * fv * hc as f64;
        }
        let px = self.sample_grid(gpu, pool, particles, &coarse);
        let mut out = Vec::with_capacity((w * h) as usize);
        for j in 0..h {
            for i in 0..w {
                let (a, b) = (i / f, j / f);
                let (s, t) = ((i % f) as f32 / f as f32, (j % f) as f32 / f as f32);
                let at = |da: u32, db: u32| px[((b + db) * wc + a + da) as usize];
                out.push(bilinear(
                    [at(0, 0), at(1, 0), at(0, 1), at(1, 1)],
                    [(1.0 - s) * (1.0 - t), s * (1.0 - t), (1.0 - s) * t, s * t],
                ));
            }
        }
        out
    }

    fn sample_grid(
        &mut self,
        gpu: &Gpu,
        pool: &[(&str, Res)],
        particles: u64,
        raster: &Raster,
    ) -> Vec<SlicePixel> {
        let &Raster {
            ref plane,
            view,
            w,
            h,
        } = raster;
        let count = (w * h) as u64;
        let bytes = std::mem::size_of::<SlicePixel>() as u64;
        // More pixels than one binding holds: the grid in bands of whole rows (the shader
        // places each row by its index in the whole grid, so the bands change no pixel).
        let fit = gpu
            .limits
            .max_storage_buffer_binding_size
            .min(gpu.limits.max_buffer_size)
            / bytes;
        let rows = ((fit / w as u64).max(1) as u32).min(h);
        let band_pixels = (w * rows) as u64;
        if band_pixels > self.capacity {
            self.pixels = buffer::storage_zeroed(gpu, "slice pixels", band_pixels * bytes);
            self.capacity = band_pixels;
            self.bindings = None;
        }
        if particles > self.particles {
            self.fields = buffer::storage_zeroed(gpu, "slice fields", particles.max(1) * 16);
            self.particles = particles;
            self.bindings = None;
        }
        let o = self.domain_min;
        let rel = |p: [f64; 3]| {
            [
                (p[0] - o[0]) as f32,
                (p[1] - o[1]) as f32,
                (p[2] - o[2]) as f32,
                0.0,
            ]
        };
        let f = |a: [f64; 3]| [a[0] as f32, a[1] as f32, a[2] as f32, 0.0];
        if self.bindings.is_none() {
            let mut res = pool.to_vec();
            res.push(("slice", (&self.params).into()));
            res.push(("pixels", (&self.pixels).into()));
            res.push(("slice_fields", (&self.fields).into()));
            self.bindings = Some([
                self.fields_kernel.bind(gpu, &res),
                self.plane.bind(gpu, &res),
                self.surface.bind(gpu, &res),
            ]);
        }
        let [on_particles, on_plane, on_surface] = self.bindings.as_ref().unwrap();
        let mut rec = Recorder::new(gpu, None);
        rec.dispatch(&self.fields_kernel, on_particles, particles as u32);
        rec.submit();
        let mut px: Vec<SlicePixel> = Vec::with_capacity(count as usize);
        let mut first = 0;
        while first < h {
            let band = rows.min(h - first);
            let params = SliceParams {
                origin: rel(plane.origin),
                axis_u: f(plane.u),
                axis_v: f(plane.v),
                width: w,
                height: h,
                first_row: first,
                rows: band,
            };
            buffer::write(gpu, &self.params, &[params]);
            let mut rec = Recorder::new(gpu, None);
            match view {
                View::Plane => rec.dispatch(&self.plane, on_plane, w * band),
                View::SurfaceFromAbove => rec.dispatch(&self.surface, on_surface, w * band),
            }
            rec.submit();
            px.extend(buffer::read::<SlicePixel>(
                gpu,
                &self.pixels,
                0,
                (w * band) as u64,
            ));
            first += band;
        }
        if view == View::SurfaceFromAbove {
            for p in px.iter_mut().filter(|p| p.inside()) {
                p.height += o[2] as f32;
            }
        }
        px
    }

    /// Frees the pixel samples and the per-particle fields until the next picture (they are
    /// needed a few times per run; the memory estimate counts them apart).
    pub fn release(&mut self, gpu: &Gpu) {
        self.pixels = buffer::storage_zeroed(gpu, "slice pixels", 32);
        self.fields = buffer::storage_zeroed(gpu, "slice fields", 16);
        self.capacity = 0;
        self.particles = 0;
        self.bindings = None;
    }

    /// Forget bindings (the particle arrays were reallocated).
    pub fn unbind(&mut self) {
        self.bindings = None;
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn layout_matches_wgsl() {
        crate::gpu::shared_struct::assert_shared_layout::<super::SliceParams>("slice");
        crate::gpu::shared_struct::assert_shared_layout::<super::SlicePixel>("slice");
    }
}
