//! Stefan problem: a solid below its melting point, melted from a wall held above it; the melt
//! front against Neumann's two-phase similarity solution, at two step sizes.

use crate::common;

use ebweld::case;
use ebweld::sim::Simulation;
use ebweld::validation::special::{erf, erfc};

const RHO: f64 = 1000.0;
const SOLID: (f64, f64) = (1000.0, 2.0); // cp, k: alpha_s = 2e-6 m^2/s
const LIQUID: (f64, f64) = (1200.0, 1.2); // alpha_l = 1e-6 m^2/s
const T_MELT: f64 = 1000.0;
const LATENT: f64 = 2e5;
const T_WALL: f64 = 1200.0;
const T_INITIAL: f64 = 900.0;

/// Root lambda of Neumann's two-phase equation for melting.
fn neumann_lambda() -> f64 {
    let (alpha_s, alpha_l) = (SOLID.1 / (RHO * SOLID.0), LIQUID.1 / (RHO * LIQUID.0));
    let nu = (alpha_l / alpha_s).sqrt();
    let st_l = LIQUID.0 * (T_WALL - T_MELT) / LATENT;
    let st_s = SOLID.0 * (T_MELT - T_INITIAL) / LATENT;
    let f = |l: f64| {
        st_l * (-l * l).exp() / erf(l)
            - st_s / nu * (-nu * nu * l * l).exp() / erfc(nu * l)
            - l * std::f64::consts::PI.sqrt()
    };
    let (mut a, mut b) = (1e-6, 3.0);
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if f(m) > 0.0 {
            a = m;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

fn stefan_case(dx: f64, t_end: f64, steps: u32) -> String {
    let side = 3.0 * dx;
    let len = 170.0 * dx;
    let wall = 4.0 * dx;
    format!(
        r#"
[domain]
min = [{lo}, 0.0, 0.0]
max = [{len}, {side}, {side}]
periodic = ["y", "z"]
{mat}
[[body]]
name = "hot wall"
min = [{lo}, 0.0, 0.0]
max = [0.0, {side}, {side}]
material = "pcm"
initial_temperature = {T_WALL}
fixed_temperature = {T_WALL}

[[body]]
name = "solid"
min = [0.0, 0.0, 0.0]
max = [{len}, {side}, {side}]
material = "pcm"
initial_temperature = {T_INITIAL}

[numerics]
dx = {dx}
end_time = {t_end}
heat_dt = {dt}
tolerance = 1e-7
nonlinear_passes = 12
"#,
        lo = -wall,
        mat = common::constant_material_phases("pcm", RHO, SOLID, LIQUID, T_MELT, LATENT),
        dt = t_end / steps as f64,
    )
}

/// Melted length: dx times the liquid fractions summed along the bar (per unit cross-section).
fn front(sim: &Simulation, gpu: &ebweld::gpu::Gpu, dx: f64) -> (f64, usize) {
    let s = sim.snapshot(gpu);
    let mut sum = 0.0;
    let mut fully = 0;
    for i in 0..s.len() {
        if s.body(i) == 1 {
            sum += s.liquid_fraction[i];
            if s.liquid_fraction[i] >= 1.0 {
                fully += 1;
            }
        }
    }
    (sum * dx / 9.0, fully / 9)
}

#[test]
fn melt_front_follows_neumann_at_two_step_sizes() {
    let gpu = common::gpu();
    let lambda = neumann_lambda();
    let alpha_l = LIQUID.1 / (RHO * LIQUID.0);
    let dx: f64 = 1e-4;
    // Liquid diffusion length of 20 dx at the end: the front is then about 2 lambda 20 dx away.
    let t_end = (20.0 * dx).powi(2) / alpha_l;
    let exact = 2.0 * lambda * (alpha_l * t_end).sqrt();
    println!(
        "Neumann: lambda = {lambda:.5}, front at {:.4} mm after {t_end} s",
        exact * 1e3
    );
    for &steps in &[200u32, 20] {
        let c = case::from_str(&stefan_case(dx, t_end, steps), "stefan.toml").unwrap();
        let mut sim = Simulation::new(&gpu, c).unwrap();
        sim.step(&gpu, t_end / steps as f64, None).unwrap();
        let (_, melted_in_first_step) = front(&sim, &gpu, dx);
        sim.advance_to(&gpu, t_end, None, &mut |_| {}).unwrap();
        let (s, _) = front(&sim, &gpu, dx);
        let a = sim.audit(&gpu);
        let rel = (s / exact - 1.0).abs();
        println!(
            "{steps} steps: front {:.4} mm, relative error {rel:.2e}; the first step melted {} \
             particles completely; {} solver iterations; energy balance {:.1e}",
            s * 1e3,
            melted_in_first_step,
            sim.counters.iterations_total,
            a.energy.balance_rel_error
        );
        assert!(
            rel <= 0.02,
            "{steps} steps: front off by {:.2}%",
            rel * 100.0
        );
        if steps == 20 {
            assert!(
                melted_in_first_step >= 1,
                "the large step must take particles across the whole latent heat"
            );
        }
    }
}
