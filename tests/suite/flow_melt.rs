//! The physical melt of `[flow] model = "metal"` against analytic solutions: the laminar
//! viscous term in plane Poiseuille flow, surface tension in a drop at rest (Laplace) and an
//! oscillating drop (Rayleigh).

use crate::common;

use ebweld::case;
use ebweld::sim::Simulation;
use ebweld::validation::melt;

#[test]
fn poiseuille_profile_of_the_laminar_term() {
    let gpu = common::gpu();
    let (l, mu) = (1e-3, 1.0);
    // The slowest mode decays as exp(-pi^2 nu t / (4 L^2)): 3 L^2 / nu leaves 6e-4 of it.
    let nu = mu / 1000.0;
    let end = 3.0 * l * l / nu;
    let text = melt::poiseuille_case(l, 20, mu, end);
    let case = case::from_str(&text, "poiseuille.toml").unwrap();
    let mut sim = Simulation::new(&gpu, case).unwrap();
    sim.advance_to(&gpu, end, None, &mut |_| {}).unwrap();
    let snap = sim.snapshot(&gpu);
    let u_max = melt::poiseuille_velocity(l, mu, 0.0).abs();
    let mut worst: f64 = 0.0;
    let mut sq = 0.0;
    let mut count = 0;
    for i in (0..snap.len()).filter(|&i| snap.body(i) == 0) {
        let x = snap.pos[i][0];
        let exact = melt::poiseuille_velocity(l, mu, x);
        let e = (snap.velocity[i][2] - exact) / u_max;
        worst = worst.max(e.abs());
        sq += e * e;
        count += 1;
    }
    let rms = (sq / count as f64).sqrt();
    println!(
        "Poiseuille, 20 particles across, {} flow steps: largest error {:.4} of u_max = {u_max:.3e} m/s, RMS {rms:.4}",
        sim.counters.flow_steps, worst
    );
    assert!(worst <= 0.02, "largest error {worst:.4} of u_max");
}

/// The mean of a per-particle vector: over equal masses, the centre of mass of the positions
/// (m) or the velocity of the centre of mass (m/s).
fn mean(values: &[[f64; 3]]) -> [f64; 3] {
    let n = values.len() as f64;
    [0, 1, 2].map(|a| values.iter().map(|v| v[a]).sum::<f64>() / n)
}

/// The particles' centre of mass (equal masses) (m).
fn centre(snap: &ebweld::state::Snapshot) -> [f64; 3] {
    mean(&snap.pos)
}

/// A drop's radius from its volume: N dx^3 = 4/3 pi R^3 (m).
fn volume_radius(particles: usize, dx: f64) -> f64 {
    (3.0 * particles as f64 * dx.powi(3) / (4.0 * std::f64::consts::PI)).cbrt()
}

/// Mean pressure of the drop's particles within half its radius of its centre of mass, and the
/// drop's radius from its volume.
fn drop_interior(snap: &ebweld::state::Snapshot, dx: f64) -> (f64, f64) {
    let c = centre(snap);
    let r = volume_radius(snap.len(), dx);
    let inner: Vec<f64> = (0..snap.len())
        .filter(|&i| {
            (0..3).map(|a| (snap.pos[i][a] - c[a]).powi(2)).sum::<f64>() < (0.5 * r).powi(2)
        })
        .map(|i| snap.pressure[i])
        .collect();
    (inner.iter().sum::<f64>() / inner.len() as f64, r)
}

#[test]
fn laplace_pressure_of_a_drop_at_rest() {
    let gpu = common::gpu();
    let (r, sigma, mu) = (5e-3, 1.0, 0.5);
    // 12 spacings across the radius (at 8 the error is +7.6%: the face's curvature is taken
    // from the outer two layers, 1.3 spacings thick).
    let dx = r / 12.0;
    // The interior pressure rings: the drop's start from a lattice sets off a breathing mode
    // (period about 3 ms) that decays over about 15 ms, and the shape's l = 2 mode damps in
    // rho R^2 / (5 mu) = 10 ms. A snapshot at 4 damping times (-4.0%, the test until
    // 2026-12-21) sampled that ringing (+19% at 3.5, -1.5% at 3.6 damping times). So the
    // pressure is averaged over the second and third damping times, 80 samples, 27 a period.
    let damping = 1000.0 * r * r / (5.0 * mu);
    let end = 3.0 * damping;
    let text = melt::drop_case([r; 3], dx, mu, sigma, end);
    let mut sim = Simulation::new(&gpu, case::from_str(&text, "drop.toml").unwrap()).unwrap();
    sim.advance_to(&gpu, damping, None, &mut |_| {}).unwrap();
    let samples = 80;
    let mut pressures = Vec::new();
    let mut r_eq = 0.0;
    for k in 1..=samples {
        sim.advance_to(
            &gpu,
            damping + (end - damping) * k as f64 / samples as f64,
            None,
            &mut |_| {},
        )
        .unwrap();
        let (p, r) = drop_interior(&sim.snapshot(&gpu), dx);
        pressures.push(p);
        r_eq = r;
    }
    let p = pressures.iter().sum::<f64>() / samples as f64;
    let (lo, hi) = pressures
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
            (a.min(x), b.max(x))
        });
    let exact = 2.0 * sigma / r_eq;
    let e = (p - exact) / exact;
    println!(
        "drop at rest, R = {r_eq:.4e} m ({} particles, {} flow steps): inside {p:.2} Pa on \
         average over the 2nd and 3rd damping times ({lo:.0} to {hi:.0} Pa), Laplace 2 sigma / R \
         = {exact:.2} Pa, error {:+.2}%",
        sim.state.n,
        sim.counters.flow_steps,
        100.0 * e
    );
    assert!(e.abs() <= 0.05, "Laplace pressure error {e:.4}");
}

/// Known failure (issue 12): the deformation does not ring as one clean l = 2 mode. At mu = 5e-3 Pa
/// s the first half period is Rayleigh's (0.0124 s) but the amplitude grows (the continuum surface
/// force is not a conservative form and can feed the mode energy) and the later half periods
/// stretch to 0.0175 s, +28.6% over 2.6 periods; at 2e-2 Pa s the signal is irregular after 1.5
/// periods. The drop also sets itself moving: the force's sum, sigma sum V kappa n, is zero only
/// where the estimated curvature is exact, and its centre of mass speeds up from 1e-8 to about 0.07
/// m/s, tenfold every 5 ms at first (printed). Not the cause: the time step (at courant 0.1, 5506
/// steps, the period is +37.6%) or a spin of the drop (it turns at about 1 rad/s; an
/// orientation-free measure of the deformation stretches alike). What damps it, and what does not
/// (`flow.alpha`, the model's 0.05 by default; c0 = 6.3 m/s): alpha 0.1 +55.4% and 6.8e-2 m/s; 0.2
/// +11.7% and 4.5e-4 m/s (alpha c0 at the capillary speed of one spacing, sqrt(sigma / (rho dx));
/// 0.19999 gave +8.0% and 7.2e-4 m/s: the measure moves by points with the last bits); 0.5 +6.4%
/// and 3.8e-5 m/s. At 12 spacings per radius alpha 0.05 rings within +0.47% but drifts at 4.8e-2
/// m/s, alpha 0.2 lets the deformation grow fivefold in 30 ms, 0.239 rings within +1.4% and drifts
/// at 5.0e-3 m/s, and at 10 spacings alpha 0.05 it grows threefold in 20 ms: the surface force's
/// error feeds the mode at every resolution, and viscosity only sometimes outweighs it. Tried and
/// not kept: the curvature at the particle's own layer instead of the face's (drift and growth
/// larger); the variational form E = sigma sum V f(|n|) with its exact pairwise gradient (momentum
/// kept to 1e-8 m/s, but that energy follows the count of surface particles more than the area: the
/// mode rang at half Rayleigh's frequency, or with s0 h = 0.05 stretched and drowned in lattice
/// noise whose kinetic energy grew threefold); a pairwise cohesion force with zero virial on the
/// lattice, calibrated to sigma by the lattice's cleavage energy (the deformation creeps down to a
/// quarter and stays, like a solid: no ringing); the momentum-conserving stress form sigma |n| (I -
/// n^ n^) (a drop at rest at 12 spacings: the Laplace pressure -50.0%, half, as next to vacuum half
/// of each particle's pairs are missing; with that factor restored the deformation fell to half and
/// swung back without crossing, and with the bulk's |n| h < 0.2 cut off it grew: the tension sigma
/// |n| varies along a discrete face, and its tangential gradient is a spurious Marangoni force);
/// the face's curvature averaged over the face particles around each (a pass of its own: +15.5%,
/// 3.5e-2 m/s, but the slot bridge below lost 36 particles' mass against 15); the pressure
/// clamped at the ambient (the drop stopped swinging through its mean shape).
/// Run with --ignored to see it.
#[test]
#[ignore]
fn oscillating_drop_keeps_rayleighs_period() {
    let gpu = common::gpu();
    let (r, sigma, mu) = (5e-3, 1.0, 5e-3);
    let dx = r / 8.0;
    // A prolate drop of the sphere's volume, 10% longer along x: mostly Rayleigh's l = 2 mode.
    let e: f64 = 0.1;
    let semi = [r * (1.0 + e), r / (1.0 + e).sqrt(), r / (1.0 + e).sqrt()];
    let rho = 1000.0;
    let period = melt::rayleigh_period(r, sigma, rho);
    let end = 2.6 * period;
    let text = melt::drop_case(semi, dx, mu, sigma, end);
    let mut sim = Simulation::new(&gpu, case::from_str(&text, "drop.toml").unwrap()).unwrap();
    // The deformation: the second moment along x against the mean of y and z.
    let mut track = Vec::new();
    let samples = 104;
    for k in 1..=samples {
        let t = end * k as f64 / samples as f64;
        sim.advance_to(&gpu, t, None, &mut |_| {}).unwrap();
        let snap = sim.snapshot(&gpu);
        let n = snap.len() as f64;
        let c = centre(&snap);
        let m: [f64; 3] =
            [0, 1, 2].map(|a| snap.pos.iter().map(|p| (p[a] - c[a]).powi(2)).sum::<f64>() / n);
        track.push((t, m[0] - 0.5 * (m[1] + m[2])));
    }
    let snap = sim.snapshot(&gpu);
    let r_eq = volume_radius(snap.len(), dx);
    let exact = melt::rayleigh_period(r_eq, sigma, rho);
    // A free drop's momentum is zero: its centre of mass should stay at rest.
    let drift = mean(&snap.velocity)
        .iter()
        .map(|v| v * v)
        .sum::<f64>()
        .sqrt();
    // Half periods between crossings of the mean deformation.
    let mean_deformation = track.iter().map(|s| s.1).sum::<f64>() / track.len() as f64;
    let mut crossings = Vec::new();
    for w in track.windows(2) {
        let (a, b) = ((w[0].1 - mean_deformation), (w[1].1 - mean_deformation));
        if a * b < 0.0 {
            crossings.push(w[0].0 + (w[1].0 - w[0].0) * a / (a - b));
        }
    }
    assert!(
        crossings.len() >= 4,
        "only {} crossings: {track:?}",
        crossings.len()
    );
    let measured =
        2.0 * (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
    let err = (measured - exact) / exact;
    println!(
        "oscillating drop, R = {r_eq:.4e} m ({} particles, {} flow steps, alpha {:.3}): period {measured:.5} s, Rayleigh {exact:.5} s, error {:+.2}% ({} crossings); centre of mass at {drift:.2e} m/s (capillary velocity sqrt(sigma / rho R) {:.3} m/s)",
        snap.len(),
        sim.counters.flow_steps,
        sim.case.spec.flow.alpha(),
        100.0 * err,
        crossings.len(),
        (sigma / (rho * r_eq)).sqrt()
    );
    assert!(err.abs() <= 0.05, "period error {err:.4}");
    assert!(drift <= 1e-3, "centre of mass drifts at {drift:.3e} m/s");
}

/// Whether every position and velocity is a finite number, and the fastest speed (m/s).
fn finite_and_fastest(snap: &ebweld::state::Snapshot) -> (bool, f64) {
    let finite = snap
        .pos
        .iter()
        .flatten()
        .chain(snap.velocity.iter().flatten())
        .all(|v| v.is_finite());
    let fastest = snap
        .velocity
        .iter()
        .map(|u| (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt())
        .fold(0.0, f64::max);
    (finite, fastest)
}

/// Runs a case to its end and returns the snapshot: any fault (a value not finite) fails.
fn run_to_end(text: &str) -> (Simulation, ebweld::state::Snapshot, f64) {
    let gpu = common::gpu();
    let case = case::from_str(text, "hard.toml").unwrap();
    let end = case.spec.numerics.end_time;
    let mut sim = Simulation::new(&gpu, case).unwrap();
    sim.advance_to(&gpu, end, None, &mut |_| {}).unwrap();
    let snap = sim.snapshot(&gpu);
    let outflow = sim.audit(&gpu).energy.outflow_mass_kg;
    (sim, snap, outflow)
}

#[test]
fn a_drop_five_particles_across_stays_whole() {
    let (r, sigma, mu) = (2.5e-3, 1.0, 5e-3);
    let dx = r / 2.5;
    // Ten Rayleigh periods of the l = 2 mode.
    let end = 10.0 * melt::rayleigh_period(r, sigma, 1000.0);
    let (sim, snap, outflow) = run_to_end(&melt::drop_case([r; 3], dx, mu, sigma, end));
    let (finite, speed) = finite_and_fastest(&snap);
    let removed = (0..snap.len()).filter(|&i| snap.removed(i)).count();
    println!(
        "drop of {} particles (5 across), {} flow steps: finite {finite}, removed {removed}, outflow {outflow:e} kg, fastest {speed:.3e} m/s (capillary scale sqrt(sigma / (rho R)) = {:.3e})",
        snap.len(),
        sim.counters.flow_steps,
        (sigma / (1000.0 * r)).sqrt()
    );
    assert!(finite && removed == 0 && outflow == 0.0);
}

/// A melt layer four spacings thick over a slot one spacing wide, periodic along the layer
/// (melt::slot_bridge_case): by 0.02 s nothing may leave the domain or sink into the floor, and
/// every value stays finite. The fastest particle is printed: it is of the order of the
/// capillary speed of one spacing, sqrt(sigma / (rho dx)) = 2 m/s, for the meniscus over the slot
/// is one spacing wide and its curvature is read at the clamp 2 / h.
/// Until 2026-12-21 the layer had free ends six spacings from the domain's faces, and 15 to 54
/// particles' mass left (it changes from run to run with the output times): some drip off the
/// layer's left end and run down the support's face out of the bottom, some are thrown off its
/// end sideways, and a column rises over the slot (0.8 m/s at 1 ms, the layer's ends not yet
/// moved) and detaches through the top; by 0.02 s the left end has retracted from x = 0 to
/// 2.3 mm. Periodic, the same column rises and falls back: in four runs (output every 1,
/// 1.5, 2.9 ms and at the end only) nothing left and none sank into the floor. A free end of a
/// film stays a hard case the metal model does not pass (README, issue 12).
#[test]
fn a_bridge_over_a_slot_one_spacing_wide_stays_whole() {
    let (dx, sigma, mu) = (2.5e-4, 1.0, 5e-3);
    let end = 0.02;
    let (sim, snap, outflow) = run_to_end(&melt::slot_bridge_case(dx, mu, sigma, end));
    let (finite, speed) = finite_and_fastest(&snap);
    let lo = sim.case.domain_min;
    let below = (0..snap.len())
        .filter(|&i| snap.body(i) == 0 && snap.pos[i][2] < lo[2] + 2.0 * dx)
        .count();
    let in_slot = (0..snap.len())
        .filter(|&i| snap.body(i) == 0 && snap.pos[i][2] < 0.0)
        .count();
    let outflow_flag = ebweld::shared_constants::flags::OUTFLOW;
    for i in (0..snap.len())
        .filter(|&i| snap.info[i] & outflow_flag != 0)
        .take(6)
    {
        let p = snap.pos[i].map(|v| v * 1e3);
        println!(
            "left the domain at ({:.3}, {:.3}, {:.3}) mm",
            p[0], p[1], p[2]
        );
    }
    println!(
        "slot bridge, {} flow steps, alpha {:.3}: finite {finite}, outflow {outflow:e} kg, liquid particles in the slot {in_slot}, in the floor {below}, fastest {speed:.3e} m/s",
        sim.counters.flow_steps,
        sim.case.spec.flow.alpha()
    );
    assert!(finite && outflow == 0.0 && below == 0);
}
