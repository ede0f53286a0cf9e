//! 1D transient conduction against the erfc solution: a bar whose end face is held at a fixed
//! temperature, periodic (or free) side faces, constant properties.

mod common;

use ebweld::case;
use ebweld::sim::Simulation;

/// alpha = k / (rho cp) = 50 / (8000 * 500) = 1.25e-5 m^2/s
const ALPHA: f64 = 1.25e-5;
const T_INITIAL: f64 = 300.0;
const T_WALL: f64 = 400.0;
/// diffusion length sqrt(alpha t) at the end (m)
const DIFFUSION_LENGTH: f64 = 1e-3;

fn bar_case(per_length: u32, periodic: bool, solver: &str, diffusion_number: f64) -> String {
    let dx = DIFFUSION_LENGTH / per_length as f64;
    let t_end = DIFFUSION_LENGTH * DIFFUSION_LENGTH / ALPHA;
    // erfc(x / 2) at x = 5 diffusion lengths is 4e-4: the far end is as good as infinite.
    let len = 5.0 * DIFFUSION_LENGTH;
    let side = 4.0 * dx;
    let wall = 4.0 * dx;
    let periodic = if periodic { r#"["y", "z"]"# } else { "[]" };
    format!(
        r#"
[domain]
min = [{xmin}, 0.0, 0.0]
max = [{len}, {side}, {side}]
periodic = {periodic}

[materials.bar]
solid_density = 8000.0
solid = [{{ T = 300.0, cp = 500.0, conductivity = 50.0 }}]
liquid_cp = 500.0
liquid_conductivity = 50.0
liquid_density = 8000.0
liquid_density_slope = 0.0
melting_temperature = 1e5
latent_heat_fusion = 1e5
boiling_temperature = 2e5
latent_heat_vaporisation = 1e6
gas_cp = 500.0
gas_conductivity = 1.0
molar_mass = 0.05

[[body]]
name = "wall"
min = [{xmin}, 0.0, 0.0]
max = [0.0, {side}, {side}]
material = "bar"
initial_temperature = {T_WALL}
fixed_temperature = {T_WALL}

[[body]]
name = "bar"
min = [0.0, 0.0, 0.0]
max = [{len}, {side}, {side}]
material = "bar"
initial_temperature = {T_INITIAL}

[numerics]
dx = {dx}
end_time = {t_end}
heat_solver = "{solver}"
tolerance = 1e-6
diffusion_number = {diffusion_number}
"#,
        xmin = -wall
    )
}

struct Outcome {
    error: f64,
    iterations: u64,
    steps: u64,
    wall: f64,
    profile: Vec<(f64, f64)>,
}

fn run_bar(per_length: u32, periodic: bool, solver: &str) -> Outcome {
    let gpu = common::gpu();
    let text = bar_case(per_length, periodic, solver, 1.0);
    let c = case::from_str(&text, "bar.toml").unwrap();
    let t_end = c.spec.numerics.end_time;
    let mut sim = Simulation::new(&gpu, c).unwrap();
    let start = std::time::Instant::now();
    sim.advance_to(&gpu, t_end, None, &mut |_| {}).unwrap();
    let wall = start.elapsed().as_secs_f64();
    let snap = sim.snapshot(&gpu);
    let mut num = 0.0;
    let mut den = 0.0;
    let mut profile = Vec::new();
    for i in 0..snap.len() {
        if snap.body(i) != 1 {
            continue;
        }
        let x = snap.pos[i][0];
        let theta = (snap.temperature[i] - T_INITIAL) / (T_WALL - T_INITIAL);
        let exact = libm_erfc(x / (2.0 * (ALPHA * t_end).sqrt()));
        num += (theta - exact).powi(2);
        den += exact * exact;
        profile.push((x, theta));
    }
    Outcome {
        error: (num / den).sqrt(),
        iterations: sim.iterations_total,
        steps: sim.steps,
        wall,
        profile,
    }
}

/// erfc by the Numerical Recipes Chebyshev fit (relative error < 1.2e-7).
fn libm_erfc(x: f64) -> f64 {
    let z = x.abs();
    let t = 1.0 / (1.0 + 0.5 * z);
    let r = t
        * (-z * z - 1.26551223
            + t * (1.00002368
                + t * (0.37409196
                    + t * (0.09678418
                        + t * (-0.18628806
                            + t * (0.27886807
                                + t * (-1.13520398
                                    + t * (1.48851587 + t * (-0.82215223 + t * 0.17087277)))))))))
            .exp();
    if x >= 0.0 {
        r
    } else {
        2.0 - r
    }
}

#[test]
fn periodic_bar_matches_erfc_with_second_order() {
    let mut errs = Vec::new();
    for &n in &[10u32, 20, 40] {
        let o = run_bar(n, true, "cg");
        println!(
            "periodic bar, {n} particles per diffusion length: relative L2 error {:.3e} ({} steps, {} CG iterations, {:.2} s)",
            o.error, o.steps, o.iterations, o.wall
        );
        errs.push(o.error);
    }
    let orders: Vec<f64> = errs.windows(2).map(|w| (w[0] / w[1]).log2()).collect();
    println!("observed orders {orders:.2?}");
    assert!(
        errs[1] <= 0.01,
        "error at 20 per diffusion length {:.3e} > 1%",
        errs[1]
    );
    for o in &orders {
        assert!(*o >= 1.5, "observed order {o:.2} < 1.5: errors {errs:.3?}");
    }
}

#[test]
#[ignore]
fn profile_probe() {
    let gpu = common::gpu();
    let text = bar_case(40, true, "cg", 1.0);
    let c = case::from_str(&text, "bar.toml").unwrap();
    let mut sim = Simulation::new(&gpu, c).unwrap();
    let timer = ebweld::gpu::Timer::new(&gpu, true);
    let start = std::time::Instant::now();
    sim.advance_to(&gpu, 0.02, Some(&timer), &mut |_| {})
        .unwrap();
    println!(
        "wall {:.3} s, steps {}, iters {}",
        start.elapsed().as_secs_f64(),
        sim.steps,
        sim.iterations_total
    );
    println!("{}", timer.profile().table());
    println!("gpu total {:.3}", timer.profile().total_seconds());
    let start = std::time::Instant::now();
    sim.advance_to(&gpu, 0.04, None, &mut |_| {}).unwrap();
    println!(
        "untimed wall {:.3} s, steps {}",
        start.elapsed().as_secs_f64(),
        sim.steps
    );
}

#[test]
fn free_side_faces_match_erfc_as_well_as_periodic_ones() {
    let periodic = run_bar(20, true, "cg");
    let free = run_bar(20, false, "cg");
    println!(
        "20 particles per diffusion length: periodic bar error {:.3e}, free-faced bar error {:.3e}",
        periodic.error, free.error
    );
    assert!(
        free.error <= 0.01,
        "free-faced bar error {:.3e}",
        free.error
    );
    assert!(
        free.error <= 1.25 * periodic.error,
        "free faces {:.3e} vs periodic {:.3e}",
        free.error,
        periodic.error
    );
}

#[test]
fn jacobi_and_cg_agree_and_cg_needs_fewer_iterations() {
    let cg = run_bar(10, true, "cg");
    let jacobi = run_bar(10, true, "jacobi");
    let diff = cg
        .profile
        .iter()
        .zip(&jacobi.profile)
        .map(|(a, b)| {
            assert_eq!(a.0, b.0);
            (a.1 - b.1).abs()
        })
        .fold(0.0, f64::max);
    println!(
        "CG: {} iterations, error {:.3e}; Jacobi: {} iterations, error {:.3e}; \
         largest difference {:.2e} of the temperature step",
        cg.iterations, cg.error, jacobi.iterations, jacobi.error, diff
    );
    // Both solve each step to a relative residual of 1e-6; over 100 steps their profiles may
    // differ by a few times that.
    assert!(diff <= 1e-4, "CG and Jacobi differ by {diff:.2e}");
    assert!(cg.iterations < jacobi.iterations);
}
