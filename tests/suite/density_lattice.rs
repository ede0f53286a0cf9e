//! SPH density summation on the GPU against the exact lattice sum of the kernel (f64, CPU).

use crate::common;

use ebweld::gpu::{buffer, Recorder};
use ebweld::neighbours::{Grid, Neighbours};
use ebweld::sph::{density::DensitySum, kernel};

/// A cube of side^3 particles at spacing dx; returns the density of every particle.
fn lattice_density(
    gpu: &ebweld::gpu::Gpu,
    side: u32,
    dx: f64,
    h: f64,
    mass: f32,
    binding_limit: Option<u64>,
) -> (Vec<f32>, Vec<u32>) {
    let mut pos = Vec::new();
    for k in 0..side {
        for j in 0..side {
            for i in 0..side {
                let c = [i, j, k].map(|v| ((v as f64 + 0.5) * dx) as f32);
                pos.push([c[0], c[1], c[2], mass]);
            }
        }
    }
    let n = pos.len() as u32;
    let ids: Vec<u32> = (0..n).collect();
    let pos_b = buffer::storage_init(gpu, "pos", &pos);
    let id_b = buffer::storage_init(gpu, "id", &ids);
    let rho_b = buffer::storage_zeroed(gpu, "rho", n as u64 * 4);
    // every particle at level 0 (one smoothing length)
    let info_b = buffer::storage_zeroed(gpu, "info", n as u64 * 4);
    let len = side as f64 * dx;
    let grid = Grid::new([len; 3], [false; 3], 2.0 * h).unwrap();
    let mut nb = Neighbours::new(
        gpu,
        grid,
        h,
        dx,
        None,
        n,
        &pos_b,
        &info_b,
        false,
        &[(&pos_b, 4), (&id_b, 1)],
    );
    if let Some(l) = binding_limit {
        nb.list.binding_limit = l;
    }
    nb.rebuild(gpu, None);
    let mut d = DensitySum::new(gpu, &nb, &pos_b, &rho_b);
    let mut rec = Recorder::new(gpu, None);
    d.record(gpu, &nb, &mut rec);
    rec.submit();
    println!("  {} chunk(s) of the neighbour list", nb.list.chunks.len());
    (
        buffer::read(gpu, &rho_b, 0, n as u64),
        buffer::read(gpu, &id_b, 0, n as u64),
    )
}

#[test]
fn interior_density_equals_exact_lattice_sum() {
    let gpu = common::gpu();
    let dx = 1e-3;
    let rho0 = 7800.0;
    let mass = (rho0 * dx * dx * dx) as f32;
    for &hr in &[1.2, 1.3, 2.0] {
        let h = hr * dx;
        let side = 11;
        let (rho, ids) = lattice_density(&gpu, side, dx, h, mass, None);
        let centre = side / 2 + side * (side / 2 + side * (side / 2));
        let slot = ids.iter().position(|&i| i == centre).unwrap();
        let exact = mass as f64 * kernel::lattice_sum(dx, h);
        let got = rho[slot] as f64;
        let rel = (got - exact).abs() / exact;
        println!(
            "h/dx = {hr}: GPU {got:.6} kg/m^3, exact lattice sum {exact:.6}, rel. error {rel:.2e}"
        );
        assert!(rel < 1e-5, "h/dx = {hr}: relative error {rel:e}");
    }
}

#[test]
fn chunked_list_gives_the_same_densities() {
    let gpu = common::gpu();
    let dx = 1e-3;
    let (a, ida) = lattice_density(&gpu, 14, dx, 1.3 * dx, 1.0, None);
    // A binding limit of 160000 entries splits the ~190000-entry list in two.
    let (b, idb) = lattice_density(&gpu, 14, dx, 1.3 * dx, 1.0, Some(160_000));
    assert_eq!(ida, idb);
    assert_eq!(a, b, "chunked density differs");
}
