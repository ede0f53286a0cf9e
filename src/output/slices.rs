//! PNG slices: temperature on the joint plane (side view, the seed's fig. 3), on the top surface
//! (fig. 4) and on a cross-section through the beam, and a phase map; each with a colour bar in
//! kelvin, axes in mm, the time and the beam position, and the melting isotherm. Field values
//! are SPH interpolations onto the pixels, computed on the GPU (shaders/slice.wgsl).

use super::canvas::{Canvas, Rgb, BLACK, WHITE};
use super::colormap;
use super::plot::fmt_tick;
use crate::error::Result;
use crate::gpu::{buffer, Bindings, Gpu, Kernel, Recorder, Res};
use std::path::Path;
use std::rc::Rc;

#[repr(C)]
#[derive(Clone, Copy, Debug, Default, bytemuck::Pod, bytemuck::Zeroable)]
pub struct SliceParams {
    pub origin: [f32; 4],
    pub axis_u: [f32; 4],
    pub axis_v: [f32; 4],
    pub size: [u32; 4],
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

/// Samples fields on planes; bound to the particle arrays of one simulation.
pub struct Sampler {
    kernel: Rc<Kernel>,
    params: wgpu::Buffer,
    pixels: wgpu::Buffer,
    capacity: u64,
    bindings: Option<Bindings>,
    domain_min: [f64; 3],
}

/// Pixels per picture: its width, and three quarters of it in height.
pub fn picture_size(width: u32) -> (u32, u32) {
    (width, width * 3 / 4)
}

const MARGIN_LEFT: i64 = 72;
const MARGIN_RIGHT: i64 = 118;
const MARGIN_TOP: i64 = 34;
const MARGIN_BOTTOM: i64 = 44;
const EMPTY: Rgb = [232, 232, 232];
const ISOTHERM: Rgb = [0, 230, 230];

impl Sampler {
    pub fn new(gpu: &Gpu, domain_min: [f64; 3]) -> Sampler {
        Sampler {
            kernel: gpu.kernel("slice", &[]),
            params: buffer::uniform(gpu, "slice params", &SliceParams::default()),
            pixels: buffer::storage_zeroed(gpu, "slice pixels", 16),
            capacity: 0,
            bindings: None,
            domain_min,
        }
    }

    /// Samples the plane on a w x h grid: per pixel (T, occupancy, liquid fraction, fused),
    /// row 0 at v = 0.
    pub fn sample(
        &mut self,
        gpu: &Gpu,
        pool: &[(&str, Res)],
        plane: &Plane,
        w: u32,
        h: u32,
    ) -> Vec<[f32; 4]> {
        let count = (w * h) as u64;
        if count > self.capacity {
            self.pixels = buffer::storage_zeroed(gpu, "slice pixels", count * 16);
            self.capacity = count;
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
        let params = SliceParams {
            origin: rel(plane.origin),
            axis_u: f(plane.u),
            axis_v: f(plane.v),
            size: [w, h, 0, 0],
        };
        buffer::write(gpu, &self.params, &[params]);
        if self.bindings.is_none() {
            let mut res = pool.to_vec();
            res.push(("slice", (&self.params).into()));
            res.push(("pixels", (&self.pixels).into()));
            self.bindings = Some(self.kernel.bind(gpu, &res));
        }
        let mut rec = Recorder::new(gpu, None);
        rec.dispatch(&self.kernel, self.bindings.as_ref().unwrap(), w * h);
        rec.submit();
        buffer::read(gpu, &self.pixels, 0, count)
    }

    /// Forget bindings (the particle arrays were reallocated).
    pub fn unbind(&mut self) {
        self.bindings = None;
    }
}

/// What a picture says about the moment it shows.
pub struct Caption {
    pub title: String,
    /// (K) range of the colour bar
    pub t_min: f64,
    pub t_max: f64,
    /// the melting temperature (K), drawn as an isotherm
    pub t_melt: f64,
    pub t_boil: f64,
    /// beam axis in the picture's (u, v) coordinates (m), and its spot radius (m)
    pub beam: Option<(f64, f64, f64)>,
}

/// The plot area inside a picture, and where the field goes in it.
struct Layout {
    width: u32,
    height: u32,
    fx: i64,
    fy: i64,
    fw: u32,
    fh: u32,
    scale: f64,
}

fn layout(width: u32, plane: &Plane) -> Layout {
    let (w, h) = picture_size(width);
    let pw = w as i64 - MARGIN_LEFT - MARGIN_RIGHT;
    let ph = h as i64 - MARGIN_TOP - MARGIN_BOTTOM;
    let scale = (pw as f64 / plane.width()).min(ph as f64 / plane.height());
    let fw = ((plane.width() * scale) as u32).max(1);
    let fh = ((plane.height() * scale) as u32).max(1);
    Layout {
        width: w,
        height: h,
        fx: MARGIN_LEFT + (pw - fw as i64) / 2,
        fy: MARGIN_TOP + (ph - fh as i64) / 2,
        fw,
        fh,
        scale,
    }
}

/// The pixel of a picture of `width` that shows the point (u, v) of `plane` (m, in the plane's
/// own coordinates, as its axes label them).
pub fn pixel_of(width: u32, plane: &Plane, u: f64, v: f64) -> (i64, i64) {
    let l = layout(width, plane);
    (
        l.fx + ((u - plane.u0) * l.scale) as i64,
        l.fy + l.fh as i64 - 1 - ((v - plane.v0) * l.scale) as i64,
    )
}

/// The sample grid a picture of `width` needs for `plane`.
pub fn grid_for(width: u32, plane: &Plane) -> (u32, u32) {
    let l = layout(width, plane);
    (l.fw, l.fh)
}

fn axes(c: &mut Canvas, l: &Layout, plane: &Plane) {
    c.frame(l.fx - 1, l.fy - 1, l.fw as i64 + 2, l.fh as i64 + 2, BLACK);
    let mm = |v: f64| v * 1e3;
    let ticks = |lo: f64, hi: f64| {
        let span = hi - lo;
        let raw = span / 6.0;
        let mag = 10f64.powf(raw.log10().floor());
        let step = [1.0, 2.0, 5.0, 10.0]
            .iter()
            .map(|m| m * mag)
            .find(|s| span / s <= 7.0)
            .unwrap_or(10.0 * mag);
        let mut t = (lo / step).ceil() * step;
        let mut v = Vec::new();
        while t <= hi + 1e-9 * step {
            v.push(t);
            t += step;
        }
        v
    };
    let (u0, u1) = (mm(plane.u0), mm(plane.u0 + plane.width()));
    for t in ticks(u0, u1) {
        let x = l.fx + ((t - u0) / (u1 - u0) * l.fw as f64) as i64;
        c.line(x, l.fy + l.fh as i64 + 1, x, l.fy + l.fh as i64 + 5, BLACK);
        let s = fmt_tick(t);
        c.text(
            x - Canvas::text_width(&s, 1) / 2,
            l.fy + l.fh as i64 + 8,
            &s,
            1,
            BLACK,
        );
    }
    let label = format!("{} (mm)", plane.u_name);
    c.text(
        l.fx + l.fw as i64 / 2 - Canvas::text_width(&label, 1) / 2,
        l.fy + l.fh as i64 + 22,
        &label,
        1,
        BLACK,
    );
    let (v0, v1) = (mm(plane.v0), mm(plane.v0 + plane.height()));
    for t in ticks(v0, v1) {
        let y = l.fy + l.fh as i64 - ((t - v0) / (v1 - v0) * l.fh as f64) as i64;
        c.line(l.fx - 5, y, l.fx - 1, y, BLACK);
        let s = fmt_tick(t);
        c.text(l.fx - 8 - Canvas::text_width(&s, 1), y - 4, &s, 1, BLACK);
    }
    let label = format!("{} (mm)", plane.v_name);
    c.text(4, l.fy - 14, &label, 1, BLACK);
}

fn beam_marker(c: &mut Canvas, l: &Layout, plane: &Plane, cap: &Caption, top_view: bool) {
    let Some((bu, bv, r)) = cap.beam else { return };
    let x = l.fx + ((bu - plane.u0) * l.scale) as i64;
    if top_view {
        let y = l.fy + l.fh as i64 - ((bv - plane.v0) * l.scale) as i64;
        let rp = (r * l.scale).max(2.0);
        for k in 0..64 {
            let a = k as f64 / 64.0 * std::f64::consts::TAU;
            c.set(x + (rp * a.cos()) as i64, y + (rp * a.sin()) as i64, WHITE);
        }
    } else {
        // A small arrow above the plot pointing down at the axis.
        for d in 0..6 {
            c.line(x - d, l.fy - 8 - d, x + d, l.fy - 8 - d, BLACK);
        }
    }
}

fn colour_bar(c: &mut Canvas, l: &Layout, cap: &Caption) {
    let x = l.width as i64 - MARGIN_RIGHT + 18;
    let (y0, h) = (
        MARGIN_TOP + 10,
        l.height as i64 - MARGIN_TOP - MARGIN_BOTTOM - 20,
    );
    for k in 0..h {
        let s = 1.0 - k as f64 / (h - 1) as f64;
        c.rect(x, y0 + k, 18, 1, colormap::color(s));
    }
    c.frame(x - 1, y0 - 1, 20, h + 2, BLACK);
    let n = 6;
    for k in 0..=n {
        let t = cap.t_min + (cap.t_max - cap.t_min) * k as f64 / n as f64;
        let y = y0 + h - 1 - ((h - 1) as f64 * k as f64 / n as f64) as i64;
        c.line(x + 19, y, x + 23, y, BLACK);
        c.text(x + 26, y - 4, &format!("{t:.0}"), 1, BLACK);
    }
    let ym =
        y0 + h - 1 - ((cap.t_melt - cap.t_min) / (cap.t_max - cap.t_min) * (h - 1) as f64) as i64;
    if ym >= y0 && ym < y0 + h {
        c.line(x - 4, ym, x + 22, ym, ISOTHERM);
    }
    c.text(x - 6, y0 - 14, "T (K)", 1, BLACK);
}

/// A temperature picture from samples (row 0 at v = 0).
pub fn temperature_picture(
    width: u32,
    plane: &Plane,
    px: &[[f32; 4]],
    cap: &Caption,
    top_view: bool,
) -> Canvas {
    let l = layout(width, plane);
    let mut c = Canvas::new(l.width, l.height, WHITE);
    let inside = |p: &[f32; 4]| p[1] >= 0.5;
    let at = |i: u32, j: u32| &px[(j * l.fw + i) as usize];
    for j in 0..l.fh {
        for i in 0..l.fw {
            let p = at(i, j);
            let col = if inside(p) {
                colormap::color((p[0] as f64 - cap.t_min) / (cap.t_max - cap.t_min))
            } else {
                EMPTY
            };
            c.set(l.fx + i as i64, l.fy + (l.fh - 1 - j) as i64, col);
        }
    }
    // The melting isotherm: material pixels at or above T_m with a colder material neighbour.
    let tm = cap.t_melt as f32;
    for j in 1..l.fh.saturating_sub(1) {
        for i in 1..l.fw.saturating_sub(1) {
            let p = at(i, j);
            if inside(p) && p[0] >= tm {
                let colder = [(i - 1, j), (i + 1, j), (i, j - 1), (i, j + 1)]
                    .iter()
                    .any(|&(a, b)| inside(at(a, b)) && at(a, b)[0] < tm);
                if colder {
                    c.set(l.fx + i as i64, l.fy + (l.fh - 1 - j) as i64, ISOTHERM);
                }
            }
        }
    }
    axes(&mut c, &l, plane);
    colour_bar(&mut c, &l, cap);
    beam_marker(&mut c, &l, plane, cap, top_view);
    c.text(MARGIN_LEFT, 8, &cap.title, 1, BLACK);
    c
}

/// Phase colours: solid, liquid, gas (vapour), resolidified (fused, now solid).
pub const PHASES: [(&str, Rgb); 4] = [
    ("solid", [150, 150, 160]),
    ("liquid", [230, 90, 30]),
    ("gas", [250, 230, 120]),
    ("resolidified", [60, 110, 200]),
];

/// The phase map from the same samples.
pub fn phase_picture(width: u32, plane: &Plane, px: &[[f32; 4]], cap: &Caption) -> Canvas {
    let l = layout(width, plane);
    let mut c = Canvas::new(l.width, l.height, WHITE);
    for j in 0..l.fh {
        for i in 0..l.fw {
            let p = &px[(j * l.fw + i) as usize];
            let col = if p[1] < 0.5 {
                EMPTY
            } else if p[0] as f64 > cap.t_boil {
                PHASES[2].1
            } else if p[2] >= 0.5 {
                PHASES[1].1
            } else if p[3] >= 0.5 {
                PHASES[3].1
            } else {
                PHASES[0].1
            };
            c.set(l.fx + i as i64, l.fy + (l.fh - 1 - j) as i64, col);
        }
    }
    axes(&mut c, &l, plane);
    beam_marker(&mut c, &l, plane, cap, false);
    let widest = PHASES
        .iter()
        .map(|p| Canvas::text_width(p.0, 1))
        .max()
        .unwrap_or(0);
    let x = l.width as i64 - widest - 24;
    for (k, (name, col)) in PHASES.iter().enumerate() {
        let y = MARGIN_TOP + 12 + 18 * k as i64;
        c.rect(x, y, 12, 12, *col);
        c.frame(x, y, 12, 12, BLACK);
        c.text(x + 16, y + 2, name, 1, BLACK);
    }
    c.text(MARGIN_LEFT, 8, &cap.title, 1, BLACK);
    c
}

pub fn save(c: &Canvas, path: &Path) -> Result<()> {
    c.save(path)
}

#[cfg(test)]
mod tests {
    #[test]
    fn layout_matches_wgsl() {
        crate::assert_wgsl_layout!(
            super::SliceParams,
            "slice",
            "SliceParams",
            [origin, axis_u, axis_v, size]
        );
    }
}
