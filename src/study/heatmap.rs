//! The process map as a picture, drawn by plotters: one cell per grid point, coloured by
//! penetration depth and labelled with it, the contour where the depth is 3/4 of the thickness
//! (the seed's criterion) drawn between the cells' centres, the varied values as ticks, and a
//! colour bar in mm.

use super::grid::{Grid, Row};
use crate::error::{Error, Result};
use crate::output::canvas::{Canvas, Rgb};
use crate::output::colormap;
use crate::output::plot::{fmt_tick, register_font};
use plotters::prelude::*;
use std::path::Path;

const CONTOUR: RGBColor = RGBColor(0, 200, 255);
const FAILED: Rgb = [150, 150, 150];

fn rgb(c: Rgb) -> RGBColor {
    RGBColor(c[0], c[1], c[2])
}

/// Segments of the contour depth = level between the centres of the cells (ix, iy), in cell
/// coordinates; with one row, vertical lines where the level is crossed along it.
fn contour(
    depth: &dyn Fn(usize, usize) -> f64,
    nx: usize,
    ny: usize,
    level: f64,
) -> Vec<[(f64, f64); 2]> {
    let seg = |a: (usize, usize), b: (usize, usize)| -> Option<(f64, f64)> {
        let (da, db) = (depth(a.0, a.1) - level, depth(b.0, b.1) - level);
        (da * db < 0.0).then(|| {
            let t = da / (da - db);
            let p = |q: (usize, usize)| (q.0 as f64, q.1 as f64);
            let (pa, pb) = (p(a), p(b));
            (pa.0 + t * (pb.0 - pa.0), pa.1 + t * (pb.1 - pa.1))
        })
    };
    let mut lines = Vec::new();
    if ny == 1 {
        for ix in 0..nx.saturating_sub(1) {
            if let Some(p) = seg((ix, 0), (ix + 1, 0)) {
                lines.push([(p.0, -0.5), (p.0, 0.5)]);
            }
        }
        return lines;
    }
    for ix in 0..nx.saturating_sub(1) {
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
                lines.push([pair[0], pair[1]]);
            }
        }
    }
    lines
}

pub fn draw(grid: &Grid, data: &(String, Vec<Row>), path: &Path) -> Result<()> {
    register_font();
    let rows = &data.1;
    let nx = grid.values[0].len();
    let ny = grid.values.get(1).map_or(1, Vec::len);
    let (w, h) = (760u32, 560u32);
    let thickness = rows.iter().map(|r| r.thickness).fold(0.0, f64::max);
    let dmax = rows
        .iter()
        .map(|r| r.depth)
        .fold(thickness, f64::max)
        .max(1e-12);
    // the first key varies slowest: row index = ix * ny + iy
    let depth = |ix: usize, iy: usize| rows.get(ix * ny + iy).map_or(f64::NAN, |r| r.depth);
    let level = 0.75 * thickness;
    let title = format!(
        "penetration depth; contour: 3/4 of the thickness ({:.2} mm){}",
        level * 1e3,
        if grid.keys.len() > 2 {
            "; first two keys shown"
        } else {
            ""
        }
    );
    let mut buf = vec![255u8; (w * h * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut buf, (w, h)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_err)?;
        let (map_area, bar_area) = root.split_horizontally(w - 110);
        let xs = grid.values[0].clone();
        let ys = grid.values.get(1).cloned().unwrap_or_default();
        let mut chart = ChartBuilder::on(&map_area)
            .caption(&title, ("sans-serif", 15))
            .margin(12)
            .x_label_area_size(44)
            .y_label_area_size(if ys.is_empty() { 12 } else { 70 })
            .build_cartesian_2d(-0.5..nx as f64 - 0.5, -0.5..ny as f64 - 0.5)
            .map_err(plot_err)?;
        let at = |v: &[f64], k: f64| {
            let i = k.round();
            if (k - i).abs() < 1e-6 && i >= 0.0 && (i as usize) < v.len() {
                fmt_tick(v[i as usize])
            } else {
                String::new()
            }
        };
        let x_label = |k: &f64| at(&xs, *k);
        let y_label = |k: &f64| at(&ys, *k);
        let mut mesh = chart.configure_mesh();
        mesh.disable_mesh()
            .x_labels(nx.max(1))
            .x_label_formatter(&x_label)
            .x_desc(&grid.keys[0])
            .label_style(("sans-serif", 12));
        if let Some(k) = grid.keys.get(1) {
            mesh.y_labels(ny.max(1))
                .y_label_formatter(&y_label)
                .y_desc(k);
        } else {
            mesh.y_labels(0);
        }
        mesh.draw().map_err(plot_err)?;
        draw_cells(&mut chart, &depth, nx, ny, dmax)?;
        for seg in contour(&depth, nx, ny, level) {
            chart
                .draw_series(LineSeries::new(seg.to_vec(), CONTOUR.stroke_width(3)))
                .map_err(plot_err)?;
        }
        colour_bar(&bar_area, dmax * 1e3)?;
        root.present().map_err(plot_err)?;
    }
    Canvas::from_rgb(w, h, &buf).save(path)
}

fn plot_err(e: impl std::fmt::Display) -> Error {
    Error::Other(format!("process map: {e}"))
}

type Map<'a, 'b> = ChartContext<
    'a,
    BitMapBackend<'b>,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

/// One cell per grid point, coloured by its depth and labelled with it; a failed point grey.
fn draw_cells(
    chart: &mut Map<'_, '_>,
    depth: &impl Fn(usize, usize) -> f64,
    nx: usize,
    ny: usize,
    dmax: f64,
) -> Result<()> {
    for ix in 0..nx {
        for iy in 0..ny {
            let d = depth(ix, iy);
            // A point that failed is grey and says so.
            let (col, label) = if d.is_finite() {
                (colormap::color(d / dmax), format!("{:.2} mm", d * 1e3))
            } else {
                (FAILED, "failed".to_owned())
            };
            let (x, y) = (ix as f64, iy as f64);
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(x - 0.5, y - 0.5), (x + 0.5, y + 0.5)],
                    rgb(col).filled(),
                )))
                .map_err(plot_err)?;
            let text = if d.is_finite() && d / dmax > 0.6 {
                BLACK
            } else {
                WHITE
            };
            let style = ("sans-serif", 12).into_font().color(&text).pos(
                plotters::style::text_anchor::Pos::new(
                    plotters::style::text_anchor::HPos::Center,
                    plotters::style::text_anchor::VPos::Center,
                ),
            );
            chart
                .draw_series(std::iter::once(Text::new(label, (x, y), style)))
                .map_err(plot_err)?;
        }
    }
    Ok(())
}

/// The colour bar: depth in mm, from 0 to `top`.
fn colour_bar(
    area: &DrawingArea<BitMapBackend<'_>, plotters::coord::Shift>,
    top: f64,
) -> Result<()> {
    let mut bar = ChartBuilder::on(area)
        .margin_top(28)
        .margin_bottom(56)
        .margin_right(40)
        .y_label_area_size(0)
        .right_y_label_area_size(40)
        .caption("depth (mm)", ("sans-serif", 12))
        .build_cartesian_2d(0.0..1.0, 0.0..top)
        .map_err(plot_err)?;
    bar.configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_label_formatter(&|v| format!("{v:.2}"))
        .label_style(("sans-serif", 12))
        .draw()
        .map_err(plot_err)?;
    let steps = 100;
    bar.draw_series((0..steps).map(|k| {
        let (a, b) = (
            top * k as f64 / steps as f64,
            top * (k + 1) as f64 / steps as f64,
        );
        Rectangle::new(
            [(0.0, a), (1.0, b)],
            rgb(colormap::color((k as f64 + 0.5) / steps as f64)).filled(),
        )
    }))
    .map_err(plot_err)?;
    Ok(())
}
