//! A small RGB canvas for the PNG pictures: rectangles, lines, antialiased text (DejaVu Sans,
//! embedded, rendered by ab_glyph), and saving. The plots are drawn by plotters (output::plot).

use crate::error::{Error, Result};
use ab_glyph::{Font, FontRef, PxScale, ScaleFont};
use std::sync::OnceLock;

pub type Rgb = [u8; 3];

pub const WHITE: Rgb = [255, 255, 255];
pub const BLACK: Rgb = [0, 0, 0];
pub const GREY: Rgb = [200, 200, 200];

pub struct Canvas {
    pub width: u32,
    pub height: u32,
    pub pixels: Vec<Rgb>,
}

impl Canvas {
    pub fn new(width: u32, height: u32, background: Rgb) -> Canvas {
        Canvas {
            width,
            height,
            pixels: vec![background; (width * height) as usize],
        }
    }

    /// A canvas from packed RGB bytes (a plotters bitmap).
    pub fn from_rgb(width: u32, height: u32, bytes: &[u8]) -> Canvas {
        Canvas {
            width,
            height,
            pixels: bytes.chunks_exact(3).map(|p| [p[0], p[1], p[2]]).collect(),
        }
    }

    pub fn set(&mut self, x: i64, y: i64, c: Rgb) {
        if x >= 0 && y >= 0 && (x as u32) < self.width && (y as u32) < self.height {
            self.pixels[(y as u32 * self.width + x as u32) as usize] = c;
        }
    }

    /// Two canvases next to each other on one (the taller one's height, white below the other).
    pub fn side_by_side(a: &Canvas, b: &Canvas) -> Canvas {
        let mut c = Canvas::new(a.width + b.width, a.height.max(b.height), WHITE);
        for (x0, src) in [(0, a), (a.width, b)] {
            for y in 0..src.height {
                for x in 0..src.width {
                    c.set((x0 + x) as i64, y as i64, src.get(x, y));
                }
            }
        }
        c
    }

    pub fn get(&self, x: u32, y: u32) -> Rgb {
        self.pixels[(y * self.width + x) as usize]
    }

    pub fn rect(&mut self, x0: i64, y0: i64, w: i64, h: i64, c: Rgb) {
        for y in y0..y0 + h {
            for x in x0..x0 + w {
                self.set(x, y, c);
            }
        }
    }

    pub fn frame(&mut self, x0: i64, y0: i64, w: i64, h: i64, c: Rgb) {
        self.line(x0, y0, x0 + w - 1, y0, c);
        self.line(x0, y0 + h - 1, x0 + w - 1, y0 + h - 1, c);
        self.line(x0, y0, x0, y0 + h - 1, c);
        self.line(x0 + w - 1, y0, x0 + w - 1, y0 + h - 1, c);
    }

    /// Bresenham line.
    pub fn line(&mut self, x0: i64, y0: i64, x1: i64, y1: i64, c: Rgb) {
        let (dx, dy) = ((x1 - x0).abs(), -(y1 - y0).abs());
        let (sx, sy) = (if x0 < x1 { 1 } else { -1 }, if y0 < y1 { 1 } else { -1 });
        let (mut x, mut y, mut err) = (x0, y0, dx + dy);
        loop {
            self.set(x, y, c);
            if x == x1 && y == y1 {
                break;
            }
            let e2 = 2 * err;
            if e2 >= dy {
                err += dy;
                x += sx;
            }
            if e2 <= dx {
                err += dx;
                y += sy;
            }
        }
    }

    /// Text with its top-left corner at (x, y); `scale` 1 is the pictures' label size (12 px),
    /// each step above it 6 px larger.
    pub fn text(&mut self, x: i64, y: i64, s: &str, scale: i64, c: Rgb) {
        let font = font().as_scaled(px(scale));
        let baseline = y as f32 + font.ascent();
        let mut pen = x as f32;
        let mut last = None;
        for ch in s.chars() {
            let id = font.glyph_id(ch);
            if let Some(prev) = last {
                pen += font.kern(prev, id);
            }
            let glyph = id.with_scale_and_position(px(scale), ab_glyph::point(pen, baseline));
            if let Some(outline) = font.outline_glyph(glyph) {
                let b = outline.px_bounds();
                outline.draw(|gx, gy, cover| {
                    let (px, py) = (b.min.x as i64 + gx as i64, b.min.y as i64 + gy as i64);
                    if px >= 0 && py >= 0 && (px as u32) < self.width && (py as u32) < self.height {
                        let bg = self.get(px as u32, py as u32);
                        let a = cover.clamp(0.0, 1.0);
                        let mix = |k: usize| {
                            (bg[k] as f32 + a * (c[k] as f32 - bg[k] as f32)).round() as u8
                        };
                        self.set(px, py, [mix(0), mix(1), mix(2)]);
                    }
                });
            }
            pen += font.h_advance(id);
            last = Some(id);
        }
    }

    /// Width in pixels of `s` at `scale`.
    pub fn text_width(s: &str, scale: i64) -> i64 {
        let font = font().as_scaled(px(scale));
        let mut w = 0.0;
        let mut last = None;
        for ch in s.chars() {
            let id = font.glyph_id(ch);
            if let Some(prev) = last {
                w += font.kern(prev, id);
            }
            w += font.h_advance(id);
            last = Some(id);
        }
        w.ceil() as i64
    }

    pub fn save(&self, path: &std::path::Path) -> Result<()> {
        let mut img = image::RgbImage::new(self.width, self.height);
        for (i, p) in self.pixels.iter().enumerate() {
            img.put_pixel(i as u32 % self.width, i as u32 / self.width, image::Rgb(*p));
        }
        let mut png = std::io::Cursor::new(Vec::new());
        img.write_to(&mut png, image::ImageFormat::Png)
            .map_err(|e| Error::Io {
                path: path.display().to_string(),
                source: std::io::Error::other(e.to_string()),
            })?;
        super::write_atomic(path, png.get_ref())
    }
}

/// The embedded font (DejaVu Sans, from the `dejavu` crate).
pub fn font() -> &'static FontRef<'static> {
    static FONT: OnceLock<FontRef<'static>> = OnceLock::new();
    FONT.get_or_init(|| {
        FontRef::try_from_slice(dejavu::sans::regular()).expect("DejaVu Sans parses")
    })
}

fn px(scale: i64) -> PxScale {
    PxScale::from(12.0 + 6.0 * (scale.max(1) - 1) as f32)
}
