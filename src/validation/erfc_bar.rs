//! The 1D transient conduction case: a bar whose end face is held at a fixed temperature, with
//! periodic (or free) side faces and constant properties, against erf/erfc. Used by the tests
//! and by `ebweld bench` (speed against error).

use super::special::erfc;
use crate::state::Snapshot;

/// alpha = k / (rho cp) = 50 / (8000 * 500) (m^2/s)
pub const ALPHA: f64 = 1.25e-5;
pub const T_INITIAL: f64 = 300.0;
pub const T_WALL: f64 = 400.0;
/// diffusion length sqrt(alpha t) at the end (m)
pub const DIFFUSION_LENGTH: f64 = 1e-3;

/// The end time: one diffusion length (s).
pub fn end_time() -> f64 {
    DIFFUSION_LENGTH * DIFFUSION_LENGTH / ALPHA
}

/// The bar's side faces.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Sides {
    /// a 3D bar 4 x 4 spacings across, periodic in y and z
    Periodic,
    /// the same with free (adiabatic) side faces
    Free,
    /// in the plane (`domain.dimensions = 2`): one layer in y, 4 spacings periodic in z
    Planar,
    /// the same with free side faces in z
    PlanarFree,
}

/// Case text: `per_length` particles per diffusion length, the side faces, the
/// solver ("cg" or "jacobi"), the step as a diffusion number dt alpha / dx^2 (a fixed step, so
/// that the spatial order is measured with the time error following dx^2).
pub fn case_text(per_length: u32, sides: Sides, solver: &str, diffusion_number: f64) -> String {
    case_text_refined(per_length, sides, solver, diffusion_number, None)
}

/// The same bar with its part nearest the held face, up to x = `refined` (m), a body of its
/// own refined once (`refine = 1`: spacing and smoothing length halved), and the held wall
/// with it, so that the heat front crosses one interface between the two lattices.
pub fn case_text_refined(
    per_length: u32,
    sides: Sides,
    solver: &str,
    diffusion_number: f64,
    refined: Option<f64>,
) -> String {
    let dx = DIFFUSION_LENGTH / per_length as f64;
    // erfc(x / 2) at x = 6 diffusion lengths is 2e-5: the adiabatic far end is as good as an
    // infinite bar at the errors measured here (at 5 lengths, 4e-4, it is not: the error at
    // 40 per length rose by a third). 7 lengths give the same errors as 6.
    let len = 6.0 * DIFFUSION_LENGTH;
    let side = 4.0 * dx;
    let wall = 4.0 * dx;
    let (periodic, across, dimensions) = match sides {
        Sides::Periodic => (r#"["y", "z"]"#, side, 3),
        Sides::Free => ("[]", side, 3),
        Sides::Planar => (r#"["z"]"#, dx, 2),
        Sides::PlanarFree => ("[]", dx, 2),
    };
    let bar = |name: &str, x0: f64, x1: f64, refine: u32| {
        format!(
            "[[body]]\nname = \"{name}\"\nmin = [{x0}, 0.0, 0.0]\nmax = [{x1}, {across}, {side}]\n\
             material = \"bar\"\ninitial_temperature = {T_INITIAL}\nrefine = {refine}\n"
        )
    };
    let bars = match refined {
        None => bar("bar", 0.0, len, 0),
        Some(cut) => bar("bar, refined", 0.0, cut, 1) + "\n" + &bar("bar", cut, len, 0),
    };
    format!(
        r#"
title = "1D conduction from a face held at {T_WALL} K"

[domain]
min = [{xmin}, 0.0, 0.0]
max = [{len}, {across}, {side}]
periodic = {periodic}
dimensions = {dimensions}

{material}

[[body]]
name = "wall"
min = [{xmin}, 0.0, 0.0]
max = [0.0, {across}, {side}]
material = "bar"
initial_temperature = {T_WALL}
fixed_temperature = {T_WALL}
refine = {wall_refine}

{bars}
[numerics]
dx = {dx}
end_time = {t_end}
heat_solver = "{solver}"
tolerance = 1e-6
heat_dt = {dt}
"#,
        xmin = -wall,
        wall_refine = u32::from(refined.is_some()),
        dt = diffusion_number * dx * dx / ALPHA,
        t_end = end_time(),
        material = super::materials::constant_steel("bar"),
    )
}

/// Relative L2 error (volume-weighted) of the bar's profile against erfc(x / (2 sqrt(alpha t))), x measured from
/// the held face; and the profile (x, (T - T_i) / (T_wall - T_i)) along the bar (every body
/// but the held wall, body 0: a bar may be cut into bodies of different refinement).
pub fn error(snap: &Snapshot, t: f64) -> (f64, Vec<(f64, f64)>) {
    let mut num = 0.0;
    let mut den = 0.0;
    let mut profile = Vec::new();
    for i in 0..snap.len() {
        if snap.body(i) == 0 {
            continue;
        }
        let x = snap.pos[i][0];
        let theta = (snap.temperature[i] - T_INITIAL) / (T_WALL - T_INITIAL);
        let exact = erfc(x / (2.0 * (ALPHA * t).sqrt()));
        // Weighted by volume, so that a refined part counts for its length, not its particles.
        let v = snap.mass[i] / snap.density[i];
        num += v * (theta - exact).powi(2);
        den += v * exact * exact;
        profile.push((x, theta));
    }
    ((num / den).sqrt(), profile)
}
