//! Free surfaces: a plate four particles thick, held at two temperatures at its ends, must
//! carry the heat flux of the bulk material at steady state (the plain SPH Laplacian carries
//! about 12% too little at h = 1.3 dx).

use crate::common;

use ebweld::case;
use ebweld::sim::Simulation;

/// The plate, its domain `headroom` taller than it.
fn plate_case(h_over_dx: f64, headroom: f64) -> (String, f64) {
    let dx = 2.5e-4;
    let len = 24.0 * dx;
    let thick = 4.0 * dx;
    let width = 6.0 * dx;
    let wall = 4.0 * dx;
    let alpha = 50.0 / (8000.0 * 500.0);
    let dt = 100.0 * len * len / alpha;
    let text = format!(
        r#"
[domain]
min = [{lo}, 0.0, 0.0]
max = [{hi}, {width}, {domain_top}]
periodic = ["y"]
{mat}
[[body]]
name = "hot end"
min = [{lo}, 0.0, 0.0]
max = [0.0, {width}, {thick}]
material = "m"
initial_temperature = 400.0
fixed_temperature = 400.0

[[body]]
name = "plate"
min = [0.0, 0.0, 0.0]
max = [{len}, {width}, {thick}]
material = "m"
initial_temperature = 350.0

[[body]]
name = "cold end"
min = [{len}, 0.0, 0.0]
max = [{hi}, {width}, {thick}]
material = "m"
initial_temperature = 300.0
fixed_temperature = 300.0

[numerics]
dx = {dx}
h_over_dx = {h_over_dx}
end_time = {end}
heat_dt = {dt}
tolerance = 1e-7
max_iterations = 5000
"#,
        lo = -wall,
        hi = len + wall,
        mat = common::constant_material("m", 8000.0, 500.0, 50.0),
        end = 4.0 * dt,
        domain_top = thick + headroom,
    );
    let q_bulk = 50.0 * (400.0 - 300.0) / len * thick * width;
    (text, q_bulk)
}

#[test]
fn thin_plate_carries_the_bulk_heat_flux() {
    let gpu = common::gpu();
    for &hr in &[1.0, 1.3, 2.0] {
        let (text, q_bulk) = plate_case(hr, 0.0);
        let c = case::from_str(&text, "plate.toml").unwrap();
        let dt = c.spec.numerics.heat_dt.unwrap();
        let mut sim = Simulation::new(&gpu, c).unwrap();
        sim.advance_to(&gpu, 3.0 * dt, None, &mut |_| {}).unwrap();
        let before = sim.boundary_by_body(&gpu);
        sim.advance_to(&gpu, 4.0 * dt, None, &mut |_| {}).unwrap();
        let after = sim.boundary_by_body(&gpu);
        let q_hot = (after[0] - before[0]) / dt;
        let q_cold = (after[2] - before[2]) / dt;
        let rel = (q_hot / q_bulk - 1.0).abs();
        println!(
            "h/dx = {hr}: plate flux {q_hot:.5} W (cold end {q_cold:.5} W), bulk {q_bulk:.5} W, \
             relative error {rel:.2e}"
        );
        assert!(
            (q_hot + q_cold).abs() < 1e-3 * q_bulk,
            "not at steady state"
        );
        assert!(
            rel <= 0.02,
            "h/dx = {hr}: plate flux off by {:.2}%",
            rel * 100.0
        );
    }
}

/// The same plate with a fifth layer on top that boils off in the first step: afterwards the
/// plate's top is a new free surface, and the surface correction must follow it (a correction
/// computed for the full kernel of the layer below would conduct too little along the face).
#[test]
fn plate_that_loses_its_top_layer_conducts_along_the_new_face() {
    let gpu = common::gpu();
    let dx = 2.5e-4;
    let (text, q_bulk) = plate_case(1.3, dx);
    let (len, thick, width) = (24.0 * dx, 4.0 * dx, 6.0 * dx);
    // A layer of a volatile material, far above its boiling point from the start and a poor
    // conductor, so it stays there through the first step and boils off at its end.
    let layer = format!(
        r#"
[materials.volatile]
solid_density = 8000.0
solid = [{{ T = 300.0, cp = 500.0, conductivity = 1e-6 }}]
liquid_cp = 500.0
liquid_conductivity = 1e-6
liquid_density = 8000.0
liquid_density_slope = 0.0
melting_temperature = 310.0
latent_heat_fusion = 1000.0
boiling_temperature = 320.0
latent_heat_vaporisation = 1000.0
gas_cp = 500.0
gas_conductivity = 1e-6
molar_mass = 0.05

[[body]]
name = "volatile layer"
min = [0.0, 0.0, {thick}]
max = [{len}, {width}, {top}]
material = "volatile"
initial_temperature = 2000.0
"#,
        top = thick + dx
    );
    let text = text.replace("[numerics]", &format!("{layer}\n[numerics]"));
    let c = case::from_str(&text, "plate_layer.toml").unwrap();
    let dt = c.spec.numerics.heat_dt.unwrap();
    let mut sim = Simulation::new(&gpu, c).unwrap();
    sim.advance_to(&gpu, 3.0 * dt, None, &mut |_| {}).unwrap();
    let snap = sim.snapshot(&gpu);
    let gone = (0..snap.len()).filter(|&i| snap.removed(i)).count();
    let before = sim.boundary_by_body(&gpu);
    sim.advance_to(&gpu, 4.0 * dt, None, &mut |_| {}).unwrap();
    let after = sim.boundary_by_body(&gpu);
    let q_hot = (after[0] - before[0]) / dt;
    let rel = (q_hot / q_bulk - 1.0).abs();
    println!(
        "plate after its top layer boiled off ({gone} particles): flux {q_hot:.5} W, bulk \
         {q_bulk:.5} W, relative error {rel:.2e}"
    );
    assert_eq!(gone, 24 * 6, "the layer must have left");
    assert!(rel <= 0.02, "plate flux off by {:.2}%", rel * 100.0);
}
