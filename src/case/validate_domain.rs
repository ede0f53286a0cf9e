//! The geometry rules of a case: boxes, bodies within the domain, their lattices, the domain's
//! size against the grid's and pictures' memory, and what a planar case must be.

use super::spec::{self, CaseFile};
use super::validate::{Checker, AXES};

/// A box's extent: max above min along every axis.
pub(super) fn check_box(c: &mut Checker, key: &str, min: [f64; 3], max: [f64; 3]) -> bool {
    let mut ok = true;
    for a in 0..3 {
        if max[a] <= min[a] {
            c.fail(
                format!("{key}.max"),
                format!(
                    "must exceed {key}.min along {}: {} <= {}",
                    AXES[a], max[a], min[a]
                ),
            );
            ok = false;
        }
    }
    ok
}

/// A body must lie in the domain (to a rounding of its size).
pub(super) fn within_domain(c: &mut Checker, key: &str, b: &spec::BodySpec, d: &spec::Domain) {
    let tol = 1e-9 * (0..3).map(|a| d.max[a] - d.min[a]).fold(0.0, f64::max);
    let outside = (0..3).find(|&a| b.min[a] < d.min[a] - tol || b.max[a] > d.max[a] + tol);
    if let Some(a) = outside {
        c.fail(
            key,
            format!(
                "lies outside the domain along {}: [{}, {}] not within [{}, {}]",
                AXES[a], b.min[a], b.max[a], d.min[a], d.max[a]
            ),
        );
    }
}

/// `domain.dimensions`: 3, or 2 for a plane in x and z one layer thick in y. A planar case's
/// domain is one spacing thick in y, every body spans it (one layer), y is not periodic (its
/// images would stand a spacing apart, the quasi-2D slab's 3D kernel) and there is no beam (the
/// cone is a 3D source).
pub(super) fn check_dimensions(c: &mut Checker, spec: &CaseFile, periodic: [bool; 3], sized: bool) {
    let d = &spec.domain;
    match d.dimensions {
        3 => return,
        2 => {}
        k => {
            c.fail("domain.dimensions", format!("must be 2 or 3, got {k}"));
            return;
        }
    }
    let dx = spec.numerics.dx;
    let thick = d.max[1] - d.min[1];
    if periodic[1] {
        c.fail(
            "domain.periodic",
            "a planar case (dimensions = 2) is one layer thick in y: y cannot be periodic",
        );
    }
    if sized && !(thick >= 0.5 * dx && thick < 1.5 * dx) {
        c.fail(
            "domain.max",
            format!(
                "a planar case (dimensions = 2) is one layer thick in y: the domain's y extent \
                 must be one spacing ({dx} m), got {thick} m"
            ),
        );
    }
    let tol = 1e-9 * thick.abs();
    for (i, b) in spec.bodies.iter().enumerate() {
        if (b.min[1] - d.min[1]).abs() > tol || (b.max[1] - d.max[1]).abs() > tol {
            c.fail(
                format!("body[{i}]"),
                format!(
                    "in a planar case (dimensions = 2) every body spans the domain's layer in \
                     y, [{}, {}]; got [{}, {}]",
                    d.min[1], d.max[1], b.min[1], b.max[1]
                ),
            );
        }
    }
    if spec.beam.is_some() {
        c.fail(
            "beam",
            "a planar case (dimensions = 2) has no beam: the cone is a 3D source",
        );
    }
}

/// A body's lattice: particles along each axis and their spacing, the nearest to dx that fills
/// it; a body thinner than dx is an error.
pub(super) fn lattice(
    c: &mut Checker,
    key: &str,
    b: &spec::BodySpec,
    dx: f64,
    dx_ok: bool,
) -> ([u32; 3], [f64; 3]) {
    let mut counts = [1u32; 3];
    let mut spacing = [dx; 3];
    if dx_ok {
        for (a, axis) in AXES.iter().enumerate() {
            let ext = b.max[a] - b.min[a];
            if ext < dx * (1.0 - 1e-9) {
                c.fail(
                    key,
                    format!("is thinner than dx along {axis}: {ext} m < {dx} m"),
                );
            }
            let k = (ext / dx).round().clamp(1.0, 1e7);
            counts[a] = k as u32;
            spacing[a] = ext / k;
        }
    }
    (counts, spacing)
}

/// Most spacings a domain may span along an axis, and most cells of its cell grid: beyond them
/// the grid and the pictures' sampling outgrow any memory.
pub const MAX_DOMAIN_SPACINGS: f64 = 1e5;
pub const MAX_GRID_CELLS: f64 = 1e9;

pub(super) fn check_domain_size(c: &mut Checker, d: &spec::Domain, n: &spec::Numerics) {
    let mut cells = 1.0;
    for (a, axis) in AXES.iter().enumerate() {
        let len = d.max[a] - d.min[a];
        let spacings = len / n.dx;
        if spacings > MAX_DOMAIN_SPACINGS {
            c.fail(
                "domain.max",
                format!(
                    "the domain spans {spacings:.3e} spacings along {} ({len} m at dx = {} m); at most {MAX_DOMAIN_SPACINGS:e}",
                    axis, n.dx
                ),
            );
            return;
        }
        cells *= (len / (2.0 * n.h_over_dx * n.dx)).floor().max(1.0);
    }
    if cells > MAX_GRID_CELLS {
        c.fail(
            "domain.max",
            format!("the domain's cell grid would hold {cells:.3e} cells; at most {MAX_GRID_CELLS:e}: shrink the domain to the bodies"),
        );
    }
}
