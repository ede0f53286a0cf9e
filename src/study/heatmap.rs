//! The process map as a picture: one cell per grid point, coloured by penetration depth and
//! labelled with it, and the contour where the depth is 3/4 of the thickness (the seed's
//! criterion) drawn between the cells' centres.

use super::grid::{Grid, Row};
use crate::error::Result;
use crate::output::canvas::{Canvas, Rgb, BLACK, WHITE};
use crate::output::colormap;
use std::path::Path;

const CONTOUR: Rgb = [0, 200, 255];

pub fn draw(grid: &Grid, data: &(String, Vec<Row>), path: &Path) -> Result<()> {
    let rows = &data.1;
    let nx = grid.values[0].len();
    let ny = grid.values.get(1).map_or(1, Vec::len);
    let (w, h) = (760u32, 560u32);
    let mut c = Canvas::new(w, h, WHITE);
    let (left, top, right, bottom) = (110i64, 50i64, 120i64, 70i64);
    let (pw, ph) = (w as i64 - left - right, h as i64 - top - bottom);
    let (cw, ch) = (pw / nx as i64, ph / ny as i64);
    let thickness = rows.iter().map(|r| r.thickness).fold(0.0, f64::max);
    let dmax = rows
        .iter()
        .map(|r| r.depth)
        .fold(thickness, f64::max)
        .max(1e-12);
    // depth[iy][ix], row index = ix * ny + iy (the first key varies slowest)
    let depth = |ix: usize, iy: usize| rows.get(ix * ny + iy).map_or(f64::NAN, |r| r.depth);
    for ix in 0..nx {
        for iy in 0..ny {
            let d = depth(ix, iy);
            let x = left + ix as i64 * cw;
            let y = top + (ny - 1 - iy) as i64 * ch;
            // A point that failed is grey and says so.
            let (col, label) = if d.is_finite() {
                (colormap::color(d / dmax), format!("{:.2} mm", d * 1e3))
            } else {
                ([150, 150, 150], "failed".to_owned())
            };
            c.rect(x, y, cw, ch, col);
            c.frame(x, y, cw, ch, WHITE);
            let tc = if d.is_finite() && d / dmax > 0.6 {
                BLACK
            } else {
                WHITE
            };
            c.text(
                x + cw / 2 - Canvas::text_width(&label, 1) / 2,
                y + ch / 2 - 4,
                &label,
                1,
                tc,
            );
        }
    }
    // The 3/4-thickness contour by marching squares over the cells' centres.
    let level = 0.75 * thickness;
    let centre = |ix: usize, iy: usize| {
        (
            (left + ix as i64 * cw + cw / 2) as f64,
            (top + (ny - 1 - iy) as i64 * ch + ch / 2) as f64,
        )
    };
    let seg = |a: (usize, usize), b: (usize, usize)| -> Option<(f64, f64)> {
        let (da, db) = (depth(a.0, a.1) - level, depth(b.0, b.1) - level);
        if da * db < 0.0 {
            let t = da / (da - db);
            let (pa, pb) = (centre(a.0, a.1), centre(b.0, b.1));
            Some((pa.0 + t * (pb.0 - pa.0), pa.1 + t * (pb.1 - pa.1)))
        } else {
            None
        }
    };
    let mut lines = Vec::new();
    if ny == 1 {
        for ix in 0..nx.saturating_sub(1) {
            if let Some(p) = seg((ix, 0), (ix + 1, 0)) {
                lines.push(((p.0, top as f64), (p.0, (top + ph) as f64)));
            }
        }
    } else {
        for ix in 0..nx - 1 {
            for iy in 0..ny - 1 {
                let pts: Vec<(f64, f64)> = [
                    ((ix, iy), (ix + 1, iy)),
                    ((ix + 1, iy), (ix + 1, iy + 1)),
                    ((ix + 1, iy + 1), (ix, iy + 1)),
                    ((ix, iy + 1), (ix, iy)),
                ]
                .iter()
                .filter_map(|&(a, b)| seg(a, b))
                .collect();
                for pair in pts.chunks(2).filter(|p| p.len() == 2) {
                    lines.push((pair[0], pair[1]));
                }
            }
        }
    }
    for (a, b) in lines {
        for d in -1..=1 {
            c.line(
                a.0 as i64 + d,
                a.1 as i64,
                b.0 as i64 + d,
                b.1 as i64,
                CONTOUR,
            );
        }
    }
    // Axes: the varied values at the cells' centres.
    for (ix, v) in grid.values[0].iter().enumerate() {
        let s = crate::output::plot::fmt_tick(*v);
        let x = left + ix as i64 * cw + cw / 2;
        c.text(
            x - Canvas::text_width(&s, 1) / 2,
            top + ph + 8,
            &s,
            1,
            BLACK,
        );
    }
    c.text(
        left + pw / 2 - Canvas::text_width(&grid.keys[0], 1) / 2,
        top + ph + 26,
        &grid.keys[0],
        1,
        BLACK,
    );
    if let Some(vals) = grid.values.get(1) {
        for (iy, v) in vals.iter().enumerate() {
            let s = crate::output::plot::fmt_tick(*v);
            let y = top + (ny - 1 - iy) as i64 * ch + ch / 2;
            c.text(left - 8 - Canvas::text_width(&s, 1), y - 4, &s, 1, BLACK);
        }
        c.text(8, top - 16, &grid.keys[1], 1, BLACK);
    }
    let title = format!(
        "penetration depth; contour: 3/4 of the thickness ({:.2} mm){}",
        level * 1e3,
        if grid.keys.len() > 2 {
            "; first two keys shown"
        } else {
            ""
        }
    );
    c.text(left, 16, &title, 1, BLACK);
    // Colour bar.
    let x = w as i64 - right + 24;
    for k in 0..ph {
        c.rect(
            x,
            top + k,
            16,
            1,
            colormap::color(1.0 - k as f64 / (ph - 1) as f64),
        );
    }
    c.frame(x - 1, top - 1, 18, ph + 2, BLACK);
    for k in 0..=4 {
        let d = dmax * k as f64 / 4.0;
        let y = top + ph - 1 - ((ph - 1) as f64 * k as f64 / 4.0) as i64;
        c.text(x + 22, y - 4, &format!("{:.2}", d * 1e3), 1, BLACK);
    }
    c.text(x - 4, top - 16, "mm", 1, BLACK);
    c.save(path)
}
