//! The pictures show the material where it is: a block's faces in a plane view and its top in
//! the view from above lie within half a spacing of the true faces (a pixel is material where
//! the particles' kernel sum reaches 1/2, not wherever a kernel reaches).

use crate::common;

use ebweld::case;
use ebweld::output::slices::{Plane, SlicePixel, View};
use ebweld::sim::Simulation;

/// Where the occupancy along `row` (samples a pixel apart, the first at `u0 + pixel / 2`)
/// first and last crosses 1/2, by linear interpolation (m).
fn faces(row: &[SlicePixel], u0: f64, pixel: f64) -> (f64, f64) {
    let occ: Vec<f64> = row.iter().map(|p| p.occupancy as f64).collect();
    let at = |i: usize| u0 + (i as f64 + 0.5) * pixel;
    let cross = |a: usize, b: usize| {
        let t = (0.5 - occ[a]) / (occ[b] - occ[a]);
        at(a) + t * (at(b) - at(a))
    };
    let first = (1..occ.len())
        .find(|&i| occ[i] >= 0.5)
        .expect("no material");
    let last = (0..occ.len() - 1).rev().find(|&i| occ[i] >= 0.5).unwrap();
    (cross(first - 1, first), cross(last + 1, last))
}

#[test]
fn a_blocks_faces_in_the_pictures_lie_within_half_a_spacing_of_its_faces() {
    let gpu = common::gpu();
    let dx = 2.5e-4;
    // A block 3 x 2 x 1.5 mm, offset from the domain's cells, in a domain with room around it.
    let (lo, hi) = ([0.3e-3, 0.2e-3, 0.1e-3], [3.3e-3, 2.2e-3, 1.6e-3]);
    let text = format!(
        r#"
[domain]
min = [0.0, 0.0, 0.0]
max = [3.6e-3, 2.4e-3, 2.4e-3]
{mat}
[[body]]
name = "block"
min = [{}, {}, {}]
max = [{}, {}, {}]
material = "m"
initial_temperature = 300.0

[numerics]
dx = {dx}
end_time = 1e-3
"#,
        lo[0],
        lo[1],
        lo[2],
        hi[0],
        hi[1],
        hi[2],
        mat = common::constant_material("m", 8000.0, 500.0, 50.0),
    );
    let c = case::from_str(&text, "block.toml").unwrap();
    let mut sim = Simulation::new(&gpu, c).unwrap();
    let (w, h) = (360u32, 240u32);
    let ym = 0.5 * (lo[1] + hi[1]);
    // Side view through the block's middle: x across, z up.
    let side = Plane {
        origin: [0.0, ym, 0.0],
        u: [3.6e-3, 0.0, 0.0],
        v: [0.0, 0.0, 2.4e-3],
        u_name: "x",
        v_name: "z",
        u0: 0.0,
        v0: 0.0,
    };
    let px = sim.sample_plane(&gpu, &side, View::Plane, w, h);
    let (pu, pv) = (3.6e-3 / w as f64, 2.4e-3 / h as f64);
    let mut worst: f64 = 0.0;
    let mut report = |what: &str, got: f64, want: f64| {
        let err = (got - want).abs() / dx;
        println!(
            "{what}: at {:.4} mm, the face at {:.4} mm: {err:.3} dx",
            got * 1e3,
            want * 1e3
        );
        worst = worst.max(err);
    };
    // Along x at mid-height, and along z at mid-length.
    let row_j = ((0.5 * (lo[2] + hi[2])) / pv) as u32;
    let row: Vec<SlicePixel> = (0..w).map(|i| px[(row_j * w + i) as usize]).collect();
    let (x0, x1) = faces(&row, 0.0, pu);
    report("side view, left face", x0, lo[0]);
    report("side view, right face", x1, hi[0]);
    let col_i = ((0.5 * (lo[0] + hi[0])) / pu) as u32;
    let col: Vec<SlicePixel> = (0..h).map(|j| px[(j * w + col_i) as usize]).collect();
    let (z0, z1) = faces(&col, 0.0, pv);
    report("side view, bottom face", z0, lo[2]);
    report("side view, top face", z1, hi[2]);
    // From above: the surface's height over the block's middle, and the side faces in y.
    let above = Plane {
        origin: [0.0, 0.0, 2.4e-3],
        u: [3.6e-3, 0.0, 0.0],
        v: [0.0, 2.4e-3, 0.0],
        u_name: "x",
        v_name: "y",
        u0: 0.0,
        v0: 0.0,
    };
    let top = sim.sample_plane(&gpu, &above, View::SurfaceFromAbove, w, h);
    let centre = top[(((ym / pv) as u32) * w + col_i) as usize];
    assert!(centre.inside(), "no surface over the block's middle");
    report("view from above, top surface", centre.height as f64, hi[2]);
    let col: Vec<SlicePixel> = (0..h).map(|j| top[(j * w + col_i) as usize]).collect();
    let inside: Vec<f64> = col.iter().map(|p| p.inside() as u8 as f64).collect();
    let first = inside.iter().position(|&v| v > 0.0).unwrap();
    let last = inside.iter().rposition(|&v| v > 0.0).unwrap();
    // Edges to a pixel: the first and last pixel seen as material.
    report("view from above, y- face", first as f64 * pv, lo[1]);
    report("view from above, y+ face", (last + 1) as f64 * pv, hi[1]);
    println!("worst face error: {worst:.3} dx");
    assert!(
        worst <= 0.5,
        "a face is {worst:.3} spacings from the block's face"
    );
}
