//! The fusion zone as a field: phi = peak enthalpy - the fused threshold (half the latent heat
//! of melting past its start), SPH-interpolated (Shepard) from the particles to any point, and
//! its zero contour found with linear interpolation between samples a quarter spacing apart.
//! So the depth, width and fused area move smoothly with the resolution instead of by whole
//! particles, and converge as dx -> 0.

use crate::case::Case;
use crate::sph::kernel;
use crate::state::Snapshot;
use std::collections::HashMap;

/// Samples per particle spacing along a line or plane.
pub const SAMPLES_PER_DX: f64 = 4.0;
/// A point is inside the material where the particles' kernel sum sum_j V_j W reaches this.
const INSIDE: f64 = 0.5;

pub struct FusionField<'a> {
    s: &'a Snapshot,
    /// peak enthalpy minus the fused threshold (J/kg)
    phi: Vec<f64>,
    volume: Vec<f64>,
    cells: HashMap<[i64; 3], Vec<usize>>,
    h: f64,
    pub dx: f64,
}

impl<'a> FusionField<'a> {
    pub fn new(s: &'a Snapshot, case: &Case) -> FusionField<'a> {
        let phi = (0..s.len())
            .map(|i| {
                let m = &case.materials[s.material(i)];
                s.peak_enthalpy[i] - (m.h_melt_start() + 0.5 * m.latent_heat_fusion)
            })
            .collect();
        let h = case.h;
        // kernel::w is normalised in 3D; a planar case's kernel sums carry its own normalisation.
        let norm = case.kernel_norm() / kernel::norm(h, None);
        let volume = (0..s.len())
            .map(|i| norm * s.mass[i] / s.density[i])
            .collect();
        let mut cells: HashMap<[i64; 3], Vec<usize>> = HashMap::new();
        for i in 0..s.len() {
            if !s.removed(i) {
                cells
                    .entry(Self::key(s.pos[i], 2.0 * h))
                    .or_default()
                    .push(i);
            }
        }
        FusionField {
            s,
            phi,
            volume,
            cells,
            h,
            dx: case.dx(),
        }
    }

    fn key(p: [f64; 3], size: f64) -> [i64; 3] {
        [0, 1, 2].map(|a| (p[a] / size).floor() as i64)
    }

    /// phi at p (J/kg), or None outside the material.
    pub fn sample(&self, p: [f64; 3]) -> Option<f64> {
        let c = Self::key(p, 2.0 * self.h);
        let (mut den, mut num) = (0.0, 0.0);
        for a in -1..=1 {
            for b in -1..=1 {
                for d in -1..=1 {
                    let Some(list) = self.cells.get(&[c[0] + a, c[1] + b, c[2] + d]) else {
                        continue;
                    };
                    for &j in list {
                        let q = self.s.pos[j];
                        let r =
                            ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2))
                                .sqrt();
                        let w = self.volume[j] * kernel::w(r, self.h);
                        den += w;
                        num += w * self.phi[j];
                    }
                }
            }
        }
        (den >= INSIDE).then(|| num / den)
    }

    /// The sample spacing (m).
    pub fn step(&self) -> f64 {
        self.dx / SAMPLES_PER_DX
    }
}

/// Where a linear function with values a > 0 >= b at 0 and 1 crosses zero.
fn crossing(a: f64, b: f64) -> f64 {
    if a - b > 0.0 {
        (a / (a - b)).clamp(0.0, 1.0)
    } else {
        0.5
    }
}

/// Along a line from `from` in unit direction `dir`, up to `length`: the distances of the first
/// and the last fused point (see [`extent`]).
pub fn fused_extent(
    f: &FusionField,
    from: [f64; 3],
    dir: [f64; 3],
    length: f64,
) -> Option<(f64, f64)> {
    let step = f.step();
    let n = (length / step).ceil() as usize;
    let values: Vec<Option<f64>> = (0..=n)
        .map(|k| {
            let t = k as f64 * step;
            f.sample([0, 1, 2].map(|a| from[a] + t * dir[a]))
        })
        .collect();
    extent(&values, step)
}

/// Samples of phi a step apart (None: outside the material): the distances from the first
/// sample of the first and the last fused point, each edge placed where phi crosses zero
/// between samples (half a step past a fused sample where the material ends). None if no
/// sample is fused.
pub fn extent(values: &[Option<f64>], step: f64) -> Option<(f64, f64)> {
    let n = values.len().checked_sub(1)?;
    let fused = |k: usize| values[k].is_some_and(|v| v >= 0.0);
    let first = (0..=n).find(|&k| fused(k))?;
    let last = (0..=n).rev().find(|&k| fused(k))?;
    // The edge between fused sample k and its neighbour k2 (one step away).
    let edge = |k: usize, k2: usize| -> f64 {
        let t = match values[k2] {
            Some(v) => crossing(values[k].unwrap(), v),
            None => 0.5,
        };
        (k as f64 + t * (k2 as f64 - k as f64)) * step
    };
    let start = if first > 0 {
        edge(first, first - 1)
    } else {
        0.0
    };
    let end = if last < n {
        edge(last, last + 1)
    } else {
        n as f64 * step
    };
    Some((start, end))
}

/// The material's top surface along a line across y at x, sampled a step apart from y0 for
/// `width`: per sample, the height of the topmost point inside the material (scanning down from
/// `z_top` to `z_bottom`) and phi there; None where a column holds no material.
pub fn top_surface(
    f: &FusionField,
    x: f64,
    y0: f64,
    width: f64,
    z_top: f64,
    z_bottom: f64,
) -> Vec<Option<(f64, f64)>> {
    let step = f.step();
    let n = (width / step).ceil() as usize;
    let rows = ((z_top - z_bottom) / step).ceil() as usize;
    (0..=n)
        .map(|k| {
            let y = y0 + k as f64 * step;
            (0..=rows).find_map(|r| {
                let z = z_top - r as f64 * step;
                f.sample([x, y, z]).map(|phi| (z, phi))
            })
        })
        .collect()
}

/// Area where phi >= 0 on the rectangle origin + [0, lu] u + [0, lv] v (m^2): each square of
/// samples split into two triangles, phi linear on each, its positive part's area exact.
/// Samples outside the material count as unfused.
pub fn fused_area(
    f: &FusionField,
    origin: [f64; 3],
    u: [f64; 3],
    v: [f64; 3],
    lu: f64,
    lv: f64,
) -> f64 {
    let step = f.step();
    let (nu, nv) = ((lu / step).ceil() as usize, (lv / step).ceil() as usize);
    let at = |i: usize, j: usize| {
        let (a, b) = (i as f64 * step, j as f64 * step);
        [0, 1, 2].map(|k| origin[k] + a * u[k] + b * v[k])
    };
    // Outside the material phi is taken as far below the threshold.
    let mut grid = vec![0.0; (nu + 1) * (nv + 1)];
    let mut any = false;
    for j in 0..=nv {
        for i in 0..=nu {
            let val = f.sample(at(i, j)).unwrap_or(-1e30);
            any |= val >= 0.0;
            grid[j * (nu + 1) + i] = val;
        }
    }
    if !any {
        return 0.0;
    }
    let g = |i: usize, j: usize| grid[j * (nu + 1) + i];
    let half = 0.5 * step * step;
    let mut area = 0.0;
    for j in 0..nv {
        for i in 0..nu {
            let (a, b, c, d) = (g(i, j), g(i + 1, j), g(i + 1, j + 1), g(i, j + 1));
            area += half * (positive_fraction(a, b, c) + positive_fraction(a, c, d));
        }
    }
    area
}

/// The part of a triangle where a linear function with these vertex values is >= 0.
fn positive_fraction(a: f64, b: f64, c: f64) -> f64 {
    let pos = [a, b, c].iter().filter(|v| **v >= 0.0).count();
    // One vertex on its own side: the corner triangle it cuts off is (a/(a-b)) (a/(a-c)).
    let corner = |p: f64, q: f64, r: f64| (p / (p - q)) * (p / (p - r));
    match pos {
        0 => 0.0,
        3 => 1.0,
        1 => {
            let (p, q, r) = if a >= 0.0 {
                (a, b, c)
            } else if b >= 0.0 {
                (b, a, c)
            } else {
                (c, a, b)
            };
            corner(p, q, r)
        }
        _ => {
            let (p, q, r) = if a < 0.0 {
                (a, b, c)
            } else if b < 0.0 {
                (b, a, c)
            } else {
                (c, a, b)
            };
            1.0 - corner(p, q, r)
        }
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn triangle_fractions() {
        assert_eq!(super::positive_fraction(1.0, 1.0, 1.0), 1.0);
        assert_eq!(super::positive_fraction(-1.0, -1.0, -1.0), 0.0);
        // phi = 1 at one vertex, -1 at the others: the zero line halves both edges.
        assert!((super::positive_fraction(1.0, -1.0, -1.0) - 0.25).abs() < 1e-15);
        assert!((super::positive_fraction(-1.0, 1.0, 1.0) - 0.75).abs() < 1e-15);
    }
}
