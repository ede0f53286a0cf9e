//! Line plots to PNG: one or more series on linear or logarithmic axes, with ticks and labels.

use super::canvas::{Canvas, Rgb, BLACK, GREY, WHITE};
use crate::error::Result;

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

/// Distinct colours for series.
pub const PALETTE: [Rgb; 6] = [
    [31, 119, 180],
    [214, 39, 40],
    [44, 160, 44],
    [148, 103, 189],
    [255, 127, 14],
    [23, 190, 207],
];

fn ticks(lo: f64, hi: f64, log: bool) -> Vec<f64> {
    if log {
        let (a, b) = (lo.log10().floor() as i32, hi.log10().ceil() as i32);
        return (a..=b)
            .map(|e| 10f64.powi(e))
            .filter(|v| *v >= lo * 0.999 && *v <= hi * 1.001)
            .collect();
    }
    let span = (hi - lo).max(1e-300);
    let raw = span / 5.0;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| span / s <= 6.0)
        .unwrap_or(10.0 * mag);
    let mut v = (lo / step).ceil() * step;
    let mut out = Vec::new();
    while v <= hi + 1e-9 * step {
        out.push(if v.abs() < 1e-12 * step { 0.0 } else { v });
        v += step;
    }
    out
}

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

impl Plot {
    pub fn draw(&self) -> Canvas {
        let mut c = Canvas::new(self.width, self.height, WHITE);
        let (left, right, top, bottom) = (90i64, 20i64, 56i64, 60i64);
        let (w, h) = (
            self.width as i64 - left - right,
            self.height as i64 - top - bottom,
        );
        let tr = |v: f64, log: bool| if log { v.max(1e-300).log10() } else { v };
        let all: Vec<(f64, f64)> = self
            .series
            .iter()
            .flat_map(|s| s.points.iter().copied())
            .filter(|p| p.0.is_finite() && p.1.is_finite())
            .filter(|p| (!self.log_x || p.0 > 0.0) && (!self.log_y || p.1 > 0.0))
            .collect();
        let range = |f: &dyn Fn(&(f64, f64)) -> f64, log: bool| {
            let (mut lo, mut hi) = all
                .iter()
                .map(f)
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                    (a.min(v), b.max(v))
                });
            if !lo.is_finite() {
                (lo, hi) = (if log { 1.0 } else { 0.0 }, if log { 10.0 } else { 1.0 });
            }
            if log {
                let (a, b) = (
                    lo.log10().floor(),
                    hi.log10().ceil().max(lo.log10().floor() + 1.0),
                );
                (10f64.powf(a), 10f64.powf(b))
            } else {
                let pad = ((hi - lo) * 0.05).max(1e-12 * hi.abs().max(1.0));
                (lo - pad, hi + pad)
            }
        };
        let (x0, x1) = range(&|p| p.0, self.log_x);
        let (y0, y1) = range(&|p| p.1, self.log_y);
        let px = |x: f64| {
            left + ((tr(x, self.log_x) - tr(x0, self.log_x))
                / (tr(x1, self.log_x) - tr(x0, self.log_x))
                * w as f64) as i64
        };
        let py = |y: f64| {
            top + h
                - ((tr(y, self.log_y) - tr(y0, self.log_y))
                    / (tr(y1, self.log_y) - tr(y0, self.log_y))
                    * h as f64) as i64
        };
        for t in ticks(x0, x1, self.log_x) {
            let x = px(t);
            c.line(x, top, x, top + h, GREY);
            let l = fmt_tick(t);
            c.text(x - Canvas::text_width(&l, 1) / 2, top + h + 6, &l, 1, BLACK);
        }
        for t in ticks(y0, y1, self.log_y) {
            let y = py(t);
            c.line(left, y, left + w, y, GREY);
            let l = fmt_tick(t);
            c.text(left - 6 - Canvas::text_width(&l, 1), y - 4, &l, 1, BLACK);
        }
        c.frame(left, top, w, h, BLACK);
        for s in &self.series {
            let pts: Vec<(i64, i64)> = s
                .points
                .iter()
                .filter(|p| p.0.is_finite() && p.1.is_finite())
                .filter(|p| (!self.log_x || p.0 > 0.0) && (!self.log_y || p.1 > 0.0))
                .map(|p| (px(p.0), py(p.1)))
                .collect();
            if s.markers {
                for &(x, y) in &pts {
                    c.rect(x - 3, y - 3, 7, 7, s.color);
                }
            }
            for w2 in pts.windows(2) {
                c.line(w2[0].0, w2[0].1, w2[1].0, w2[1].1, s.color);
            }
        }
        c.text(left, 8, &self.title, 2, BLACK);
        let xl = &self.x_label;
        c.text(
            left + w / 2 - Canvas::text_width(xl, 1) / 2,
            top + h + 28,
            xl,
            1,
            BLACK,
        );
        c.text(8, top - 16, &self.y_label, 1, BLACK);
        // Legend, top right inside the frame.
        for (k, s) in self.series.iter().enumerate() {
            let y = top + 8 + 14 * k as i64;
            let x = left + w - 10 - Canvas::text_width(&s.label, 1) - 20;
            c.rect(x, y + 1, 12, 6, s.color);
            c.text(x + 18, y, &s.label, 1, BLACK);
        }
        c
    }

    pub fn save(&self, path: &std::path::Path) -> Result<()> {
        self.draw().save(path)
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
