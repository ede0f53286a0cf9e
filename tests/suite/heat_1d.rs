//! 1D transient conduction against the erfc solution: a bar whose end face is held at a fixed
//! temperature, periodic (or free) side faces, constant properties; in 3D and in the plane.

use crate::common;

use ebweld::case;
use ebweld::sim::Simulation;
use ebweld::validation::erfc_bar::{self, Sides};

struct Outcome {
    error: f64,
    iterations: u64,
    steps: u64,
    wall: f64,
    profile: Vec<(f64, f64)>,
    /// the energy balance's relative error: all the bar's heat comes through the held face
    balance: f64,
}

fn run_bar(per_length: u32, sides: Sides, solver: &str) -> Outcome {
    run_bar_with(&erfc_bar::case_text(per_length, sides, solver, 1.0))
}

/// The bar in the plane at 20 particles per diffusion length with a fixed step of `diffusion_number`
/// dx^2 / alpha under the time scheme `scheme` ("backward_euler" or "bdf2").
fn run_bar_stepped(diffusion_number: f64, scheme: &str) -> Outcome {
    let text = erfc_bar::case_text(20, Sides::Planar, "cg", diffusion_number);
    // [numerics] is the text's last table.
    run_bar_with(&format!("{text}time_scheme = \"{scheme}\"\n"))
}

fn run_bar_with(text: &str) -> Outcome {
    let gpu = common::gpu();
    let c = case::from_str(text, "bar.toml").unwrap();
    let t_end = c.spec.numerics.end_time;
    let mut sim = Simulation::new(&gpu, c).unwrap();
    let start = std::time::Instant::now();
    sim.advance_to(&gpu, t_end, None, &mut |_| {}).unwrap();
    let wall = start.elapsed().as_secs_f64();
    let (error, profile) = erfc_bar::error(&sim.snapshot(&gpu), t_end);
    let balance = sim.audit(&gpu).energy.balance_rel_error;
    Outcome {
        balance,
        error,
        iterations: sim.counters.iterations_total,
        steps: sim.counters.steps,
        wall,
        profile,
    }
}

/// In the plane (one layer in y, periodic in z): the same operator as in 3D with the 2D kernel
/// (and a quarter of the particles with a third of the neighbours each); the 3D bars are below.
#[test]
fn planar_bar_matches_erfc_with_second_order() {
    let mut errs = Vec::new();
    for &n in &[10u32, 20, 40] {
        let o = run_bar(n, Sides::Planar, "cg");
        println!(
            "bar in the plane, {n} particles per diffusion length: relative L2 error {:.3e} ({} steps, {} CG iterations, {:.2} s)",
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

/// The kernel at h = dx (`numerics.h_over_dx = 1.0`, as the conduction-only weld
/// cases/iron_nogap.toml runs): 26 neighbours on the lattice instead of 80, with free side faces
/// in 3D, against erfc, and its order.
#[test]
fn bar_at_h_equal_dx_matches_erfc_with_second_order() {
    let mut errs = Vec::new();
    for &n in &[10u32, 20] {
        let text = erfc_bar::case_text(n, Sides::Free, "cg", 1.0);
        // [numerics] is the text's last table.
        let o = run_bar_with(&format!("{text}h_over_dx = 1.0\n"));
        println!(
            "free-faced 3D bar at h = dx, {n} particles per diffusion length: relative L2 error \
             {:.3e} ({} steps, {} CG iterations, {:.2} s)",
            o.error, o.steps, o.iterations, o.wall
        );
        errs.push(o.error);
    }
    let order = (errs[0] / errs[1]).log2();
    println!("observed order {order:.2}");
    assert!(
        errs[1] <= 1e-3,
        "error at 20 per diffusion length {:.3e}",
        errs[1]
    );
    assert!(order >= 1.5, "observed order {order:.2}: errors {errs:.3?}");
}

/// Free side faces (the free-surface correction of the Laplacian at work) against periodic
/// ones, in 3D and in the plane (where the correction solves the plane's moments only).
#[test]
fn free_side_faces_match_erfc_as_well_as_periodic_ones() {
    for (label, periodic_sides, free_sides) in [
        ("3D", Sides::Periodic, Sides::Free),
        ("planar", Sides::Planar, Sides::PlanarFree),
    ] {
        let periodic = run_bar(20, periodic_sides, "cg");
        let free = run_bar(20, free_sides, "cg");
        println!(
            "{label}, 20 particles per diffusion length: periodic bar error {:.3e}, free-faced bar \
             error {:.3e}",
            periodic.error, free.error
        );
        assert!(
            free.error <= 0.01,
            "{label} free-faced bar error {:.3e}",
            free.error
        );
        assert!(
            free.error <= 1.25 * periodic.error,
            "{label} free faces {:.3e} vs periodic {:.3e}",
            free.error,
            periodic.error
        );
    }
}

/// A refined body (`refine = 1`: spacing and smoothing length halved) beside an unrefined one,
/// the heat front crossing their interface: the free-faced 3D bar at 10 particles per diffusion
/// length with its first diffusion length refined to 20, against erfc and against the same bar
/// uniform at 10 and at 20 per length, all at one step (that of 20 per length at diffusion
/// number 1). Pairs across the interface take the mean of their two smoothing lengths
/// (kernel.wgsl), and the free-surface correction's moments are taken with it. Measured
/// (2026-12-24): 1.98e-3 against 1.10e-3 and 6.3e-4 uniform: the interface costs more than the
/// refinement gains on this bar, whose front crosses it; with the pairs' conductances taken at
/// the coarse h instead, the refined bar is 1.46e-2 off, which the 1% bound catches.
#[test]
fn a_refined_body_conducts_across_its_interface_as_erfc_says() {
    let run = |n: u32, refined: Option<f64>| {
        let number = (n as f64 / 20.0).powi(2);
        run_bar_with(&erfc_bar::case_text_refined(
            n,
            Sides::Free,
            "cg",
            number,
            refined,
        ))
    };
    let coarse = run(10, None);
    let fine = run(20, None);
    let mixed = run(10, Some(erfc_bar::DIFFUSION_LENGTH));
    println!(
        "free-faced 3D bar against erfc: relative L2 error {:.3e} uniform at 10 per diffusion \
         length, {:.3e} uniform at 20, {:.3e} at 10 with its first length refined to 20 \
         (energy balance {:.1e}; {:.2} s, {:.2} s, {:.2} s)",
        coarse.error, fine.error, mixed.error, mixed.balance, coarse.wall, fine.wall, mixed.wall
    );
    // Within the 1% every free-faced bar must meet (above), and all its heat through the held
    // face: no energy made or lost at the interface.
    assert!(mixed.error <= 0.01, "refined bar error {:.3e}", mixed.error);
    assert!(
        mixed.balance <= 1e-4,
        "energy balance {:.1e}",
        mixed.balance
    );
    // Where the error is: each part of the bar against erfc (the interface resists the flux a
    // little, so the front beyond it is colder than on either uniform lattice: README).
    let part = |o: &Outcome, from: f64, to: f64| {
        let t = erfc_bar::end_time();
        let (mut num, mut den) = (0.0, 0.0);
        for &(x, theta) in o.profile.iter().filter(|p| p.0 >= from && p.0 < to) {
            let exact = ebweld::validation::special::erfc(x / (2.0 * (erfc_bar::ALPHA * t).sqrt()));
            num += (theta - exact).powi(2);
            den += exact * exact;
        }
        (num / den).sqrt()
    };
    let cut = erfc_bar::DIFFUSION_LENGTH;
    let (mixed_in, fine_in) = (part(&mixed, 0.0, cut), part(&fine, 0.0, cut));
    let (mixed_out, coarse_out) = (part(&mixed, cut, 1.0), part(&coarse, cut, 1.0));
    println!(
        "refined part: {mixed_in:.3e} against {fine_in:.3e} uniform at 20; beyond the \
         interface: {mixed_out:.3e} against {coarse_out:.3e} uniform at 10"
    );
}

#[test]
fn jacobi_and_cg_agree_and_cg_needs_fewer_iterations() {
    let cg = run_bar(10, Sides::Periodic, "cg");
    let jacobi = run_bar(10, Sides::Periodic, "jacobi");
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

/// The relative L2 distance between two profiles of the same particles.
fn profile_distance(a: &[(f64, f64)], b: &[(f64, f64)]) -> f64 {
    let (mut num, mut den) = (0.0, 0.0);
    for (p, q) in a.iter().zip(b) {
        assert_eq!(p.0, q.0);
        num += (p.1 - q.1).powi(2);
        den += q.1 * q.1;
    }
    (num / den).sqrt()
}

#[test]
fn bdf2_time_error_falls_as_the_step_squared_and_backward_eulers_as_the_step() {
    // The time error alone: each run against the same bar stepped 8x finer than the finest
    // (BDF2, its own time error there about 1e-6), so the spatial error, the same in all, drops
    // out. Steps of 8 to 32 dx^2 / alpha: at smaller ones BDF2's error meets a floor of about
    // 1.5e-5 (the solves' tolerance and f32 over the steps; 2.1e-5 at 4, 1.5e-5 at 2).
    let reference = run_bar_stepped(1.0, "bdf2");
    println!(
        "reference: BDF2 at diffusion number 1, {} steps, error against erfc {:.3e}",
        reference.steps, reference.error
    );
    let mut orders = Vec::new();
    let mut at_largest = Vec::new();
    for scheme in ["backward_euler", "bdf2"] {
        let mut errs = Vec::new();
        for d in [32.0, 16.0, 8.0] {
            let o = run_bar_stepped(d, scheme);
            let e = profile_distance(&o.profile, &reference.profile);
            println!(
                "{scheme} at diffusion number {d}: {} steps, time error {e:.3e}, error against \
                 erfc {:.3e}, energy balance {:.2e}",
                o.steps, o.error, o.balance
            );
            // BDF2's history carries the face's last exchange: booked, or the balance would
            // be off by about a third (backward Euler here: 2e-5, f32 over the steps).
            assert!(o.balance <= 1e-4, "energy balance {:.2e}", o.balance);
            errs.push(e);
        }
        let ord: Vec<f64> = errs.windows(2).map(|w| (w[0] / w[1]).log2()).collect();
        println!("{scheme}: observed orders in time {ord:.2?}");
        orders.push(ord);
        at_largest.push(errs[0]);
    }
    for o in &orders[0] {
        assert!(
            (0.8..=1.3).contains(o),
            "backward Euler's order in time {o:.2}, not about 1"
        );
    }
    for o in &orders[1] {
        assert!(*o >= 1.7, "BDF2's order in time {o:.2} < 1.7");
    }
    assert!(
        at_largest[1] < 0.25 * at_largest[0],
        "BDF2's time error at the largest step {:.3e} not below a quarter of backward \
         Euler's {:.3e}",
        at_largest[1],
        at_largest[0]
    );
}
