//! The fusion zone as a field: phi = peak enthalpy - the fused threshold (half the latent heat
//! of melting past its start), read from the particles at any point (weld.reading: the kernel
//! mean, Shepard's, or a least-squares quadratic through the cell means), and its zero contour
//! found with linear interpolation between samples a quarter spacing apart.
//! So the depth, width and fused area move smoothly with the resolution instead of by whole
//! particles, and converge as dx -> 0.

use crate::case::spec::Reading;
use crate::case::Case;
use crate::sph::kernel;
use crate::state::Snapshot;
use std::collections::HashMap;

/// Samples per particle spacing along a line or plane.
pub const SAMPLES_PER_DX: f64 = 4.0;
/// A point is inside the material where the particles' kernel sum sum_j V_j W reaches this.
const INSIDE: f64 = 0.5;
/// The quadratic reading fits where the kernel sum reaches this, more than about a spacing
/// inside the material: nearer a surface the fit extrapolates from one side and overshot (fitted
/// everywhere, it found a fused point at the default weld's backing-strip bottom face, a depth of
/// 3.500 mm where the kernel mean reads 3.01 mm), so there the reading stays the kernel mean.
const SURROUNDED: f64 = 0.9;

pub struct FusionField<'a> {
    s: &'a Snapshot,
    /// peak enthalpy minus the fused threshold (J/kg)
    phi: Vec<f64>,
    volume: Vec<f64>,
    cells: HashMap<[i64; 3], Vec<usize>>,
    /// the largest smoothing length (m): the cells' edge is its support
    h: f64,
    /// each particle's smoothing length over h (1 but in refined bodies: 2^-level)
    h_scale: Vec<f64>,
    /// the finest spacing (m): samples are a quarter of it apart
    pub dx: f64,
    /// numerics.dx, the spacing of unrefined bodies (m)
    case_dx: f64,
    /// the axes the particles span: all three, or x and z in a planar case
    axes: &'static [usize],
    pub(crate) reading: Reading,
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
        let axes: &'static [usize] = if case.layer().is_some() {
            &[0, 2]
        } else {
            &[0, 1, 2]
        };
        let reading = case.spec.weld.reading;
        let h_scale = (0..s.len())
            .map(|i| crate::case::level_scale(s.level(i)))
            .collect();
        FusionField {
            s,
            phi,
            volume,
            cells,
            h,
            h_scale,
            dx: case.finest_dx(),
            case_dx: case.dx(),
            axes,
            reading,
        }
    }

    fn key(p: [f64; 3], size: f64) -> [i64; 3] {
        [0, 1, 2].map(|a| (p[a] / size).floor() as i64)
    }

    /// phi at p (J/kg), or None outside the material.
    pub fn sample(&self, p: [f64; 3]) -> Option<f64> {
        let c = Self::key(p, 2.0 * self.h);
        // The neighbours and their weights, kept only for a fit.
        let keep = self.reading == Reading::Quadratic;
        let mut near: Vec<(usize, f64)> = Vec::new();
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
                        // Each particle's own smoothing length (refined bodies: finer).
                        let w = self.volume[j] * kernel::w(r, self.h * self.h_scale[j]);
                        if keep && w > 0.0 {
                            near.push((j, w));
                        }
                        den += w;
                        num += w * self.phi[j];
                    }
                }
            }
        }
        if den < INSIDE {
            return None;
        }
        let shepard = num / den;
        if self.reading == Reading::Shepard || den < SURROUNDED {
            return Some(shepard);
        }
        Some(
            self.fit(p, &near, true)
                .or_else(|| self.fit(p, &near, false))
                .unwrap_or(shepard),
        )
    }

    /// The weighted least-squares polynomial (quadratic, else linear) through the neighbours'
    /// values read at p; None where the neighbours do not determine it.
    fn fit(&self, p: [f64; 3], near: &[(usize, f64)], quadratic: bool) -> Option<f64> {
        let mut basis = [0.0; MAX_TERMS];
        let n = self.terms(quadratic);
        if near.len() < 2 * n {
            return None;
        }
        let mut m = [[0.0; MAX_TERMS]; MAX_TERMS];
        let mut rhs = [0.0; MAX_TERMS];
        for &(j, w) in near {
            let q = self.s.pos[j];
            let u = [0, 1, 2].map(|a| (q[a] - p[a]) / self.dx);
            // The particle's cell, in finest spacings (h scales with the spacing).
            let cell = self.case_dx * self.h_scale[j] / self.dx;
            self.basis(u, quadratic, cell * cell, &mut basis);
            for r in 0..n {
                let wb = w * basis[r];
                rhs[r] += wb * self.phi[j];
                for (col, b) in basis.iter().enumerate().take(r + 1) {
                    m[r][col] += wb * b;
                }
            }
        }
        solve_first(&mut m, &mut rhs, n)
    }

    fn terms(&self, quadratic: bool) -> usize {
        let k = self.axes.len();
        if quadratic {
            1 + k + k * (k + 1) / 2
        } else {
            1 + k
        }
    }

    /// The polynomial's terms at u (in spacings from the point): 1, u_a, and for a quadratic
    /// u_a^2 + c^2/12 (the mean of u_a^2 over the particle's cell of edge c, in spacings,
    /// centred at u: `cell2` = c^2) and u_a u_b.
    fn basis(&self, u: [f64; 3], quadratic: bool, cell2: f64, out: &mut [f64; MAX_TERMS]) {
        out[0] = 1.0;
        let mut k = 1;
        for &a in self.axes {
            out[k] = u[a];
            k += 1;
        }
        if quadratic {
            for (i, &a) in self.axes.iter().enumerate() {
                out[k] = u[a] * u[a] + cell2 / 12.0;
                k += 1;
                for &b in &self.axes[i + 1..] {
                    out[k] = u[a] * u[b];
                    k += 1;
                }
            }
        }
    }

    /// The sample spacing (m).
    pub fn step(&self) -> f64 {
        self.dx / SAMPLES_PER_DX
    }
}

const MAX_TERMS: usize = 10;

/// The first unknown of the symmetric positive definite system m x = rhs (the lower triangle of
/// m filled), by Cholesky; None where a pivot falls below 1e-9 of its diagonal (the points do
/// not determine the polynomial).
fn solve_first(
    m: &mut [[f64; MAX_TERMS]; MAX_TERMS],
    rhs: &mut [f64; MAX_TERMS],
    n: usize,
) -> Option<f64> {
    let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
    for k in 0..n {
        let diag = m[k][k];
        let d = diag - dot(&m[k][..k], &m[k][..k]);
        if d.is_nan() || d <= 1e-9 * diag {
            return None;
        }
        let d = d.sqrt();
        m[k][k] = d;
        for r in k + 1..n {
            let v = m[r][k] - dot(&m[r][..k], &m[k][..k]);
            m[r][k] = v / d;
        }
    }
    // L y = rhs, then L^T x = y.
    for r in 0..n {
        let v = rhs[r] - dot(&m[r][..r], &rhs[..r]);
        rhs[r] = v / m[r][r];
    }
    for r in (0..n).rev() {
        let v = rhs[r] - (r + 1..n).map(|c| m[c][r] * rhs[c]).sum::<f64>();
        rhs[r] = v / m[r][r];
    }
    Some(rhs[0])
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

#[cfg(test)]
mod reading_tests {
    use super::{FusionField, Reading};
    use crate::state::Snapshot;

    /// A 4 mm iron cube of 0.5 mm particles whose values are the cell means of a quadratic: the
    /// quadratic reading gives the quadratic itself wherever the kernel sees material all
    /// round, where the kernel mean is off by its smoothing; at the surface both are the
    /// kernel mean.
    #[test]
    fn the_quadratic_reading_recovers_a_quadratic_from_its_cell_means() {
        let text = r#"
            [domain]
            min = [0.0, 0.0, -0.004]
            max = [0.004, 0.004, 0.0]
            [[body]]
            min = [0.0, 0.0, -0.004]
            max = [0.004, 0.004, 0.0]
            material = "iron"
            initial_temperature = 300.0
            [numerics]
            dx = 0.0005
            end_time = 0.1
        "#;
        let case = crate::case::from_str(text, "cube.toml").unwrap();
        let dx = case.dx();
        let m = &case.materials[0];
        let threshold = m.h_melt_start() + 0.5 * m.latent_heat_fusion;
        // phi (J/kg), x y z in mm: a bowl with a tilt and a twist.
        let f = |p: [f64; 3]| {
            let [x, y, z] = p.map(|v| v * 1e3);
            1e5 * (1.0 - (x - 2.0).powi(2) - 0.5 * (y - 1.5).powi(2) + 0.8 * z * z + 0.3 * x * y
                - 0.2 * y * z
                + 0.1 * x)
        };
        // The mean of u^2 over a cell of side dx centred at c is c^2 + dx^2/12.
        let mean = |c: [f64; 3]| {
            let k = dx * dx / 12.0 * 1e6;
            f(c) + 1e5 * (-k - 0.5 * k + 0.8 * k)
        };
        let per_side = 8;
        let mut s = Snapshot::default();
        for i in 0..per_side {
            for j in 0..per_side {
                for k in 0..per_side {
                    let c = [
                        (i as f64 + 0.5) * dx,
                        (j as f64 + 0.5) * dx,
                        -0.004 + (k as f64 + 0.5) * dx,
                    ];
                    s.pos.push(c);
                    s.mass.push(m.solid_density * dx * dx * dx);
                    s.density.push(m.solid_density);
                    s.peak_enthalpy.push(threshold + mean(c));
                    s.info.push(0);
                }
            }
        }
        let mut field = FusionField::new(&s, &case);
        let mut read = |p: [f64; 3], how: Reading| {
            field.reading = how;
            field.sample(p).unwrap()
        };
        // More than the kernel's reach (1.3 mm) from every face.
        for p in [[0.0021, 0.0017, -0.0023], [0.0014, 0.0026, -0.0019]] {
            let q = read(p, Reading::Quadratic);
            let mean = read(p, Reading::Shepard);
            let (eq, em) = ((q - f(p)).abs() / 1e5, (mean - f(p)).abs() / 1e5);
            println!(
                "{p:?}: quadratic reading off by {eq:.2e}, kernel mean by {em:.2e} (x 1e5 J/kg)"
            );
            assert!(eq < 1e-9, "{p:?}: {eq:e}");
            assert!(em > 1e-3, "{p:?}: the kernel mean is as good ({em:e})");
        }
        // On the top face: the kernel mean either way.
        let p = [0.0013, 0.0026, -0.0001];
        assert_eq!(read(p, Reading::Quadratic), read(p, Reading::Shepard));
    }
}
