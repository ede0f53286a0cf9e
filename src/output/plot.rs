//! Line plots to PNG, drawn by plotters: one or more series on linear or logarithmic axes, with
//! ticks, grid, labels and a legend.

use super::canvas::{Canvas, Rgb};
use crate::error::{Error, Result};
use plotters::prelude::*;

pub struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    pub color: Rgb,
    /// draw markers at the points (else a line)
    pub markers: bool,
}

pub struct Plot {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub log_x: bool,
    pub log_y: bool,
    pub series: Vec<Series>,
    pub width: u32,
    pub height: u32,
}

/// Distinct colours for series (matplotlib's "tab10").
pub const PALETTE: [Rgb; 10] = [
    [31, 119, 180],
    [214, 39, 40],
    [44, 160, 44],
    [148, 103, 189],
    [255, 127, 14],
    [23, 190, 207],
    [140, 86, 75],
    [227, 119, 194],
    [127, 127, 127],
    [188, 189, 34],
];

/// A number for a tick label: plain decimals with trailing zeros dropped, or an exponent.
pub fn fmt_tick(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 {
        return "0".into();
    }
    if !(1e-3..1e5).contains(&a) {
        return format!("{v:.0e}");
    }
    let s = format!("{v:.6}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    s.to_owned()
}

/// Registers the embedded font with plotters once (it has no system fonts to find).
pub fn register_font() {
    static DONE: std::sync::Once = std::sync::Once::new();
    DONE.call_once(|| {
        let font = dejavu::sans::regular();
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, font);
    });
}

/// The span of the finite (and, on a log axis, positive) values, padded; decades on a log axis.
fn range(values: impl Iterator<Item = f64>, log: bool) -> (f64, f64) {
    let (mut lo, mut hi) = values
        .filter(|v| v.is_finite() && (!log || *v > 0.0))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if !lo.is_finite() {
        (lo, hi) = if log { (1.0, 10.0) } else { (0.0, 1.0) };
    }
    if log {
        // A margin of a quarter of the span (in log), at least a factor 1.2 each side.
        let pad = (0.25 * (hi / lo).log10()).max(1.2f64.log10());
        (lo / 10f64.powf(pad), hi * 10f64.powf(pad))
    } else {
        let pad = ((hi - lo) * 0.05).max(1e-12 * hi.abs().max(1.0));
        (lo - pad, hi + pad)
    }
}

/// Ticks of a log axis: the decades, and 2 and 5 times them; only the decades where those
/// would be more than ten, every digit where fewer than three.
fn log_ticks(lo: f64, hi: f64) -> Vec<f64> {
    let (a, b) = (lo.log10().floor() as i32, hi.log10().ceil() as i32);
    let pick = |digits: &[f64]| -> Vec<f64> {
        (a..=b)
            .flat_map(|e| digits.iter().map(move |d| d * 10f64.powi(e)))
            .filter(|v| *v >= lo && *v <= hi)
            .collect()
    };
    let coarse = pick(&[1.0, 2.0, 5.0]);
    if coarse.len() > 10 {
        pick(&[1.0])
    } else if coarse.len() >= 3 {
        coarse
    } else {
        pick(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0])
    }
}

fn colour(c: Rgb) -> RGBColor {
    RGBColor(c[0], c[1], c[2])
}

impl Plot {
    /// The plot drawn by plotters: frame, grid, ticks on linear or log axes, labels, legend.
    pub fn draw(&self) -> Result<Canvas> {
        register_font();
        let (w, h) = (self.width, self.height);
        let mut buf = vec![255u8; (w * h * 3) as usize];
        let points = |s: &Series| -> Vec<(f64, f64)> {
            s.points
                .iter()
                .copied()
                .filter(|p| p.0.is_finite() && p.1.is_finite())
                .filter(|p| (!self.log_x || p.0 > 0.0) && (!self.log_y || p.1 > 0.0))
                .collect()
        };
        let all: Vec<(f64, f64)> = self.series.iter().flat_map(points).collect();
        let xr = range(all.iter().map(|p| p.0), self.log_x);
        let yr = range(all.iter().map(|p| p.1), self.log_y);
        let err = |e: &dyn std::fmt::Display| Error::Other(format!("plot {}: {e}", self.title));
        {
            let root = BitMapBackend::with_buffer(&mut buf, (w, h)).into_drawing_area();
            root.fill(&WHITE).map_err(|e| err(&e))?;
            let mut b = ChartBuilder::on(&root);
            b.caption(&self.title, ("sans-serif", 18))
                .margin(12)
                .x_label_area_size(42)
                .y_label_area_size(64);
            // The four axis kinds are four chart types: one macro body for all of them.
            macro_rules! finish {
                ($chart:expr) => {{
                    let mut chart = $chart.map_err(|e| err(&e))?;
                    chart
                        .configure_mesh()
                        .x_desc(&self.x_label)
                        .y_desc(&self.y_label)
                        .x_label_formatter(&|v| fmt_tick(*v))
                        .y_label_formatter(&|v| fmt_tick(*v))
                        .label_style(("sans-serif", 12))
                        .light_line_style(RGBColor(235, 235, 235))
                        .draw()
                        .map_err(|e| err(&e))?;
                    for s in &self.series {
                        let c = colour(s.color);
                        let pts = points(s);
                        chart
                            .draw_series(LineSeries::new(pts.clone(), c.stroke_width(2)))
                            .map_err(|e| err(&e))?
                            .label(&s.label)
                            .legend(move |(x, y)| {
                                PathElement::new(vec![(x, y), (x + 18, y)], c.stroke_width(2))
                            });
                        if s.markers {
                            chart
                                .draw_series(pts.iter().map(|&p| Circle::new(p, 3, c.filled())))
                                .map_err(|e| err(&e))?;
                        }
                    }
                    chart
                        .configure_series_labels()
                        .position(SeriesLabelPosition::UpperRight)
                        .background_style(WHITE.mix(0.85))
                        .border_style(BLACK)
                        .label_font(("sans-serif", 12))
                        .draw()
                        .map_err(|e| err(&e))?;
                }};
            }
            let (x, y) = (xr.0..xr.1, yr.0..yr.1);
            let log = |r: std::ops::Range<f64>| {
                let keys = log_ticks(r.start, r.end);
                r.log_scale().with_key_points(keys)
            };
            match (self.log_x, self.log_y) {
                (false, false) => finish!(b.build_cartesian_2d(x, y)),
                (true, false) => finish!(b.build_cartesian_2d(log(x), y)),
                (false, true) => finish!(b.build_cartesian_2d(x, log(y))),
                (true, true) => finish!(b.build_cartesian_2d(log(x), log(y))),
            }
            root.present().map_err(|e| err(&e))?;
        }
        Ok(Canvas::from_rgb(w, h, &buf))
    }

    pub fn save(&self, path: &std::path::Path) -> Result<()> {
        self.draw()?.save(path)
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn tick_labels() {
        assert_eq!(super::fmt_tick(0.001), "0.001");
        assert_eq!(super::fmt_tick(0.25), "0.25");
        assert_eq!(super::fmt_tick(1500.0), "1500");
        assert_eq!(super::fmt_tick(1e-4), "1e-4");
    }
}
