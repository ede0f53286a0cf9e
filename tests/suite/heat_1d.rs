//! 1D transient conduction against the erfc solution: a bar whose end face is held at a fixed
//! temperature, periodic (or free) side faces, constant properties.

use crate::common;

use ebweld::case;
use ebweld::sim::Simulation;
use ebweld::validation::erfc_bar;

struct Outcome {
    error: f64,
    iterations: u64,
    steps: u64,
    wall: f64,
    profile: Vec<(f64, f64)>,
}

fn run_bar(per_length: u32, periodic: bool, solver: &str) -> Outcome {
    let gpu = common::gpu();
    let text = erfc_bar::case_text(per_length, periodic, solver, 1.0);
    let c = case::from_str(&text, "bar.toml").unwrap();
    let t_end = c.spec.numerics.end_time;
    let mut sim = Simulation::new(&gpu, c).unwrap();
    let start = std::time::Instant::now();
    sim.advance_to(&gpu, t_end, None, &mut |_| {}).unwrap();
    let wall = start.elapsed().as_secs_f64();
    let (error, profile) = erfc_bar::error(&sim.snapshot(&gpu), t_end);
    Outcome {
        error,
        iterations: sim.counters.iterations_total,
        steps: sim.counters.steps,
        wall,
        profile,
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
