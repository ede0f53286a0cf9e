//! A small RGB canvas for the PNG outputs: rectangles, lines, 8x8 bitmap text, and saving.

use crate::error::{Error, Result};
use font8x8::UnicodeFonts;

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

    /// Text with its top-left corner at (x, y), each glyph `scale` x 8 pixels.
    pub fn text(&mut self, x: i64, y: i64, s: &str, scale: i64, c: Rgb) {
        for (k, ch) in s.chars().enumerate() {
            let glyph = font8x8::BASIC_FONTS
                .get(ch)
                .or_else(|| font8x8::BASIC_FONTS.get('?'))
                .unwrap();
            let gx = x + k as i64 * 8 * scale;
            for (row, bits) in glyph.iter().enumerate() {
                for col in 0..8 {
                    if bits >> col & 1 == 1 {
                        self.rect(gx + col * scale, y + row as i64 * scale, scale, scale, c);
                    }
                }
            }
        }
    }

    /// Width in pixels of `s` at `scale`.
    pub fn text_width(s: &str, scale: i64) -> i64 {
        s.chars().count() as i64 * 8 * scale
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
