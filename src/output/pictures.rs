//! The PNG pictures drawn from field samples (output::slices): temperature on the joint plane
//! (side view, the seed's fig. 3), on the visible top surface (fig. 4) and on a cross-section
//! through the beam, each with the melting isotherm and the fusion line; the phase map; the top
//! surface's height map; the cross-section as a macrosection (base metal, heat-affected zone,
//! fused zone, voids). Each with axes in mm, a colour bar or legend, the time and the beam.

use super::canvas::{Canvas, Rgb, BLACK, WHITE};
use super::colormap;
use super::plot::fmt_tick;
use super::slices::{Plane, SlicePixel};
use crate::error::Result;
use std::path::Path;

/// Pixels per picture: its width, and three quarters of it in height.
pub fn picture_size(width: u32) -> (u32, u32) {
    (width, width * 3 / 4)
}

const MARGIN_LEFT: i64 = 72;
const MARGIN_RIGHT: i64 = 118;
const MARGIN_TOP: i64 = 34;
const MARGIN_BOTTOM: i64 = 44;
/// Where there is no material.
pub const EMPTY: Rgb = [232, 232, 232];
/// Where a column from above meets no material (the height map's pale grey is zero).
pub const NO_SURFACE: Rgb = [120, 120, 120];
/// The melting isotherm (where the metal is molten now).
pub const ISOTHERM: Rgb = [0, 230, 230];
/// The fusion line (where the metal has been molten).
pub const FUSION_LINE: Rgb = [255, 255, 255];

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

/// Round tick values covering [lo, hi], about six of them.
fn ticks(lo: f64, hi: f64) -> Vec<f64> {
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
}

fn axes(c: &mut Canvas, l: &Layout, plane: &Plane) {
    c.frame(l.fx - 1, l.fy - 1, l.fw as i64 + 2, l.fh as i64 + 2, BLACK);
    let mm = |v: f64| v * 1e3;
    let (u0, u1) = (mm(plane.u0), mm(plane.u0 + plane.width()));
    let bottom = l.fy + l.fh as i64;
    for t in ticks(u0, u1) {
        let x = l.fx + ((t - u0) / (u1 - u0) * l.fw as f64) as i64;
        c.line(x, bottom + 1, x, bottom + 5, BLACK);
        let s = fmt_tick(t);
        c.text(x - Canvas::text_width(&s, 1) / 2, bottom + 8, &s, 1, BLACK);
    }
    let label = format!("{} (mm)", plane.u_name);
    let mid = l.fx + l.fw as i64 / 2;
    c.text(
        mid - Canvas::text_width(&label, 1) / 2,
        bottom + 22,
        &label,
        1,
        BLACK,
    );
    let (v0, v1) = (mm(plane.v0), mm(plane.v0 + plane.height()));
    for t in ticks(v0, v1) {
        let y = bottom - ((t - v0) / (v1 - v0) * l.fh as f64) as i64;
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

/// A vertical colour bar at the right: `map` over s in [0, 1] for values lo..hi, ticks printed
/// with `decimals`, and an optional marked value.
fn colour_bar(
    c: &mut Canvas,
    l: &Layout,
    (lo, hi): (f64, f64),
    label: &str,
    decimals: usize,
    map: &dyn Fn(f64) -> Rgb,
    mark: Option<(f64, Rgb)>,
) {
    let x = l.width as i64 - MARGIN_RIGHT + 18;
    let (y0, h) = (
        MARGIN_TOP + 10,
        l.height as i64 - MARGIN_TOP - MARGIN_BOTTOM - 20,
    );
    for k in 0..h {
        let s = 1.0 - k as f64 / (h - 1) as f64;
        c.rect(x, y0 + k, 18, 1, map(s));
    }
    c.frame(x - 1, y0 - 1, 20, h + 2, BLACK);
    let n = 6;
    for k in 0..=n {
        let t = lo + (hi - lo) * k as f64 / n as f64;
        let y = y0 + h - 1 - ((h - 1) as f64 * k as f64 / n as f64) as i64;
        c.line(x + 19, y, x + 23, y, BLACK);
        c.text(x + 26, y - 4, &format!("{t:.decimals$}"), 1, BLACK);
    }
    if let Some((v, col)) = mark {
        let ym = y0 + h - 1 - ((v - lo) / (hi - lo) * (h - 1) as f64) as i64;
        if ym >= y0 && ym < y0 + h {
            c.line(x - 4, ym, x + 22, ym, col);
        }
    }
    c.text(x - 6, y0 - 14, label, 1, BLACK);
}

/// A legend of coloured squares, top right.
fn legend(c: &mut Canvas, l: &Layout, entries: &[(&str, Rgb)]) {
    let widest = entries
        .iter()
        .map(|p| Canvas::text_width(p.0, 1))
        .max()
        .unwrap_or(0);
    let x = l.width as i64 - widest - 24;
    for (k, (name, col)) in entries.iter().enumerate() {
        let y = MARGIN_TOP + 12 + 18 * k as i64;
        c.rect(x, y, 12, 12, *col);
        c.frame(x, y, 12, 12, BLACK);
        c.text(x + 16, y + 2, name, 1, BLACK);
    }
}

/// Fills the plot area pixel by pixel (row 0 of the samples at v = 0, the bottom).
fn fill(c: &mut Canvas, l: &Layout, px: &[SlicePixel], colour: &dyn Fn(&SlicePixel) -> Rgb) {
    for j in 0..l.fh {
        for i in 0..l.fw {
            let p = &px[(j * l.fw + i) as usize];
            c.set(l.fx + i as i64, l.fy + (l.fh - 1 - j) as i64, colour(p));
        }
    }
}

/// Marks the material pixels where `side` holds and a material 4-neighbour's does not: the
/// boundary of a region inside the material.
fn contour(
    c: &mut Canvas,
    l: &Layout,
    px: &[SlicePixel],
    side: &dyn Fn(&SlicePixel) -> bool,
    col: Rgb,
) {
    let at = |i: u32, j: u32| &px[(j * l.fw + i) as usize];
    for j in 1..l.fh.saturating_sub(1) {
        for i in 1..l.fw.saturating_sub(1) {
            let p = at(i, j);
            if p.inside() && side(p) {
                let edge = [(i - 1, j), (i + 1, j), (i, j - 1), (i, j + 1)]
                    .iter()
                    .any(|&(a, b)| at(a, b).inside() && !side(at(a, b)));
                if edge {
                    c.set(l.fx + i as i64, l.fy + (l.fh - 1 - j) as i64, col);
                }
            }
        }
    }
}

/// A temperature picture from samples: the melting isotherm (molten now, cyan) and the fusion
/// line (molten at some time, white). `top_view`: the samples are of the surface seen from above.
pub fn temperature_picture(
    width: u32,
    plane: &Plane,
    px: &[SlicePixel],
    cap: &Caption,
    top_view: bool,
) -> Canvas {
    let l = layout(width, plane);
    let mut c = Canvas::new(l.width, l.height, WHITE);
    let span = cap.t_max - cap.t_min;
    fill(&mut c, &l, px, &|p| {
        if p.inside() {
            colormap::color((p.temperature as f64 - cap.t_min) / span)
        } else {
            EMPTY
        }
    });
    contour(&mut c, &l, px, &|p| p.fusion_margin >= 0.0, FUSION_LINE);
    let tm = cap.t_melt as f32;
    contour(&mut c, &l, px, &|p| p.temperature >= tm, ISOTHERM);
    axes(&mut c, &l, plane);
    colour_bar(
        &mut c,
        &l,
        (cap.t_min, cap.t_max),
        "T (K)",
        0,
        &colormap::color,
        Some((cap.t_melt, ISOTHERM)),
    );
    beam_marker(&mut c, &l, plane, cap, top_view);
    c.text(MARGIN_LEFT, 8, &cap.title, 1, BLACK);
    let key = "cyan: melting isotherm  white: fusion line";
    c.text(MARGIN_LEFT, l.height as i64 - 12, key, 1, BLACK);
    c
}

/// Phase colours: solid, liquid, gas (vapour), resolidified (fused, now solid).
pub const PHASES: [(&str, Rgb); 4] = [
    ("solid", [150, 150, 160]),
    ("liquid", [230, 90, 30]),
    ("gas", [250, 230, 120]),
    ("resolidified", [60, 110, 200]),
];

/// The phase map from plane samples.
pub fn phase_picture(width: u32, plane: &Plane, px: &[SlicePixel], cap: &Caption) -> Canvas {
    let l = layout(width, plane);
    let mut c = Canvas::new(l.width, l.height, WHITE);
    fill(&mut c, &l, px, &|p| {
        if !p.inside() {
            EMPTY
        } else if p.temperature as f64 > cap.t_boil {
            PHASES[2].1
        } else if p.liquid_fraction >= 0.5 {
            PHASES[1].1
        } else if p.fusion_margin >= 0.0 {
            PHASES[3].1
        } else {
            PHASES[0].1
        }
    });
    axes(&mut c, &l, plane);
    beam_marker(&mut c, &l, plane, cap, false);
    legend(&mut c, &l, &PHASES);
    c.text(MARGIN_LEFT, 8, &cap.title, 1, BLACK);
    c
}

/// The height of the visible surface against the original top `top_z` (m), from surface
/// samples: blue below it (underfill, sag), red above (reinforcement), the fusion line in black.
pub fn height_picture(
    width: u32,
    plane: &Plane,
    px: &[SlicePixel],
    top_z: f64,
    cap: &Caption,
) -> Canvas {
    let l = layout(width, plane);
    let mut c = Canvas::new(l.width, l.height, WHITE);
    let dz = |p: &SlicePixel| (p.height as f64 - top_z) * 1e3;
    // A symmetric range in mm that holds 95% of the bead's heights (the fused surface; all of
    // it before anything fused), at least 0.1 mm; deeper views (down an open gap or the pool's
    // crater under the beam) saturate.
    let fused = px.iter().any(|p| p.fused());
    let mut depths: Vec<f64> = px
        .iter()
        .filter(|p| if fused { p.fused() } else { p.inside() })
        .map(|p| dz(p).abs())
        .collect();
    depths.sort_by(f64::total_cmp);
    let reach = depths
        .get((depths.len() as f64 * 0.95) as usize)
        .copied()
        .unwrap_or(0.0)
        .max(0.1);
    let reach = ticks(0.0, reach)
        .last()
        .map_or(reach, |&t| if t < reach { t + reach / 6.0 } else { t });
    fill(&mut c, &l, px, &|p| {
        if p.inside() {
            colormap::diverging(dz(p) / reach)
        } else {
            NO_SURFACE
        }
    });
    contour(&mut c, &l, px, &|p| p.fusion_margin >= 0.0, BLACK);
    axes(&mut c, &l, plane);
    colour_bar(
        &mut c,
        &l,
        (-reach, reach),
        "dz (mm)",
        2,
        &|s| colormap::diverging(2.0 * s - 1.0),
        None,
    );
    beam_marker(&mut c, &l, plane, cap, true);
    c.text(MARGIN_LEFT, 8, &cap.title, 1, BLACK);
    let key = "vs the original top, clamped to the bar; black: fusion line; grey: none";
    c.text(MARGIN_LEFT, l.height as i64 - 12, key, 1, BLACK);
    c
}

/// Macrosection colours, as an etched section reads: base metal, heat-affected zone, fused zone,
/// voids.
pub const ZONES: [(&str, Rgb); 4] = [
    ("base metal", [196, 196, 190]),
    ("HAZ", [150, 132, 104]),
    ("fused zone", [84, 70, 60]),
    ("void", [255, 255, 255]),
];

/// The cross-section as a macrosection from plane samples: the fused zone (has been molten),
/// the heat-affected zone (peak temperature at or above `haz_temperature`, K), base metal and
/// voids in flat colours, with a scale bar.
pub fn macrosection_picture(
    width: u32,
    plane: &Plane,
    px: &[SlicePixel],
    haz_temperature: f64,
    cap: &Caption,
) -> Canvas {
    let l = layout(width, plane);
    let mut c = Canvas::new(l.width, l.height, WHITE);
    fill(&mut c, &l, px, &|p| {
        if !p.inside() {
            ZONES[3].1
        } else if p.fusion_margin >= 0.0 {
            ZONES[2].1
        } else if p.peak_temperature as f64 >= haz_temperature {
            ZONES[1].1
        } else {
            ZONES[0].1
        }
    });
    axes(&mut c, &l, plane);
    legend(&mut c, &l, &ZONES);
    scale_bar(&mut c, &l);
    c.text(MARGIN_LEFT, 8, &cap.title, 1, BLACK);
    let key = format!("HAZ: peak temperature >= {haz_temperature:.0} K");
    c.text(MARGIN_LEFT, l.height as i64 - 12, &key, 1, BLACK);
    c
}

/// A black bar of a round length (about a fifth of the field's width) in its lower left corner.
fn scale_bar(c: &mut Canvas, l: &Layout) {
    let field_mm = l.fw as f64 / l.scale * 1e3;
    let target = field_mm / 5.0;
    let mag = 10f64.powf(target.log10().floor());
    let len = [1.0, 2.0, 5.0]
        .iter()
        .map(|m| m * mag)
        .rfind(|&v| v <= target)
        .unwrap_or(mag);
    let px = (len * 1e-3 * l.scale).round() as i64;
    let (x, y) = (l.fx + 10, l.fy + l.fh as i64 - 14);
    c.rect(x, y, px, 4, BLACK);
    c.text(x, y - 12, &format!("{} mm", fmt_tick(len)), 1, BLACK);
}

pub fn save(c: &Canvas, path: &Path) -> Result<()> {
    c.save(path)
}
