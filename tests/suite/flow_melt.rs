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

/// A prolate drop (10% longer along x) of 10 spacings per radius rings in Rayleigh's l = 2 mode:
/// its period within 5% of Rayleigh's and its centre of mass at rest within 1e-3 m/s (a free
/// drop's momentum is zero). Measured 2026-12-21: +3.60% and 8.3e-4 m/s over 2.6 periods (4182
/// particles); at 8 spacings per radius +6.06% and 1.0e-3 m/s. The surface normals' directions
/// are smoothed once over the neighbours (flow_normal_smooth.wgsl); before that the curvature
/// scattered by more than the shape's own variation and fed motion at the particles' scale: at
/// 8 spacings the deformation swung irregularly, +28.8%, and the drop sped itself up to 4.3e-2
/// m/s (docs/model.md has what was tried before).
#[test]
fn oscillating_drop_keeps_rayleighs_period() {
    let gpu = common::gpu();
    let (r, sigma, mu) = (5e-3, 1.0, 5e-3);
    let dx = r / 10.0;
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

/// A melt layer under surface tension, periodic along x and y, set sliding along x over a
/// no-slip support (melt::sheared_layer_case): its face is flat, so surface tension must do
/// nothing, and the mean velocity must decay as the viscous analytic solution of a layer on a
/// no-slip floor with a free top. Particles cross the periodic seams all along. Until
/// 2026-12-22 positions wrapped onto the domain in the corrector, between two list builds, while
/// the list entries still named the neighbour's image of the last build: pairs across the seam
/// dropped out, each particle that crossed looked like a free face to its neighbours, and the
/// surface force blew this layer apart within 2 ms of the first crossing (fastest 1.27 m/s at
/// 4 ms, the face 2.5 spacings above its place by 8 ms, the mean velocity 159% off by 18 ms).
/// Now 2.6% at most (4 spacings thick: 5.9%, so a resolution error), the face within 0.01 dx.
#[test]
fn a_sheared_layer_slides_across_the_periodic_seams_as_the_viscous_solution() {
    let (dx, sigma, mu, speed) = (2.5e-4, 1.0, 5e-3, 0.05);
    let layers = 8.0;
    let (rho, depth) = (1000.0, layers * dx);
    let gpu = common::gpu();
    let end = 0.02;
    let text = melt::sheared_layer_case(dx, mu, sigma, end, speed, layers);
    let mut sim = Simulation::new(&gpu, case::from_str(&text, "sheared.toml").unwrap()).unwrap();
    let (mut worst_mean, mut worst_lift, mut fastest) = (0.0f64, 0.0f64, 0.0f64);
    let top0 = depth - 0.5 * dx;
    for k in 1..=10 {
        let t = end * k as f64 / 10.0;
        sim.advance_to(&gpu, t, None, &mut |_| {}).unwrap();
        let snap = sim.snapshot(&gpu);
        let liquid: Vec<usize> = (0..snap.len()).filter(|&i| snap.body(i) == 0).collect();
        assert!(
            liquid.iter().all(|&i| !snap.removed(i)),
            "a particle left at t = {t}"
        );
        let mass: f64 = liquid.iter().map(|&i| snap.mass[i]).sum();
        let mean = liquid
            .iter()
            .map(|&i| snap.mass[i] * snap.velocity[i][0])
            .sum::<f64>()
            / mass;
        let exact = melt::sheared_layer_mean_velocity(speed, mu / rho, depth, t);
        let lift = liquid
            .iter()
            .map(|&i| (snap.pos[i][2] - top0).max(0.0))
            .fold(0.0, f64::max);
        let (_, speed_now) = finite_and_fastest(&snap);
        println!(
            "t {:.3} s: mean velocity {mean:.5} m/s, viscous solution {exact:.5} m/s ({:+.2}%), face {:.2e} dx above its start, fastest {speed_now:.4} m/s",
            t,
            (mean / exact - 1.0) * 100.0,
            lift / dx
        );
        worst_mean = worst_mean.max((mean / exact - 1.0).abs());
        worst_lift = worst_lift.max(lift / dx);
        fastest = fastest.max(speed_now);
    }
    println!(
        "sheared layer, {} flow steps: mean velocity within {:.2}% of the viscous solution, face at most {:.2e} dx above its start, fastest {fastest:.4} m/s",
        sim.counters.flow_steps,
        worst_mean * 100.0,
        worst_lift
    );
    assert!(
        worst_mean <= 0.05,
        "mean velocity {:.2}% off",
        worst_mean * 100.0
    );
    assert!(worst_lift <= 0.1, "the face rose {worst_lift:.3} dx");
    assert!(fastest <= 1.05 * speed, "fastest {fastest} m/s");
}

/// A melt layer four spacings thick over a slot one spacing wide, periodic along the layer
/// (melt::slot_bridge_case), at the sound speed `ebweld check` advises (24.8 m/s: the
/// capillary compression within 1%), keeps every particle inside the domain and out of the
/// solid for 0.02 s, every value finite. Watched at 20 frames: no liquid particle's centre
/// may lie more than a quarter spacing inside a rigid body's box (its outer particle rows sit
/// half a spacing inside). The slot wets (the solid counts as liquid in the colour: a contact
/// angle of zero), and filling it frees the surface energy of its walls and mouth, sigma 30
/// dx^2 = 1.9e-6 J, an rms speed of 1.0 m/s over the layer's 3.56e-6 kg: the layer stirs. With
/// the Lennard-Jones range at half a spacing a liquid particle met no force in the holes of
/// the solid's cubic lattice (the centre of a face is 0.71 dx from its corners, of a cell 0.87
/// dx), wandered through the supports and the floor (0.47 to 1.36 dx deep) and failed this
/// test; at 0.8 dx (flow::gpu_types::LJ_RANGE) a face's centre holds it: deepest 0.10 dx,
/// nothing leaves, fastest 1.91 m/s (2026-12-24). History in docs/model.md.
#[test]
fn a_bridge_over_a_slot_one_spacing_wide_stays_whole() {
    let (dx, sigma, mu) = (2.5e-4, 1.0, 5e-3);
    let end = 0.02;
    let gpu = common::gpu();
    let case = case::from_str(&melt::slot_bridge_case(dx, mu, sigma, end), "slot.toml").unwrap();
    let mut sim = Simulation::new(&gpu, case).unwrap();
    let solids: Vec<([f64; 3], [f64; 3])> = sim
        .case
        .bodies
        .iter()
        .filter(|b| b.rigid)
        .map(|b| (b.min, b.max))
        .collect();
    // How far a point lies inside a box (negative: outside). Snapshots hold positions wrapped
    // onto the periodic domain.
    let inside = |p: [f64; 3], b: &([f64; 3], [f64; 3])| {
        (0..3)
            .map(|a| (p[a] - b.0[a]).min(b.1[a] - p[a]))
            .fold(f64::INFINITY, f64::min)
    };
    let (mut deepest, mut fastest, mut finite) = (f64::NEG_INFINITY, 0.0f64, true);
    let frames = 20;
    let mut last = None;
    for k in 1..=frames {
        sim.advance_to(&gpu, end * k as f64 / frames as f64, None, &mut |_| {})
            .unwrap();
        let snap = sim.snapshot(&gpu);
        let (ok, speed) = finite_and_fastest(&snap);
        finite &= ok;
        fastest = fastest.max(speed);
        for i in (0..snap.len()).filter(|&i| snap.body(i) == 0 && !snap.removed(i)) {
            for b in &solids {
                deepest = deepest.max(inside(snap.pos[i], b));
            }
        }
        last = Some(snap);
    }
    let snap = last.expect("at least one frame");
    let outflow = sim.audit(&gpu).energy.outflow_mass_kg;
    let in_slot = (0..snap.len())
        .filter(|&i| snap.body(i) == 0 && snap.pos[i][2] < -0.5 * dx)
        .count();
    let layer: f64 = (0..snap.len())
        .filter(|&i| snap.body(i) == 0)
        .map(|i| snap.mass[i])
        .sum();
    println!(
        "slot bridge, {} flow steps, alpha {:.3}: finite {finite}, outflow {outflow:e} kg ({:.1}% of the layer), deepest liquid centre {:.3} dx inside a solid's box (asked <= 0.25), liquid particles in the slot at the end {in_slot}, fastest {fastest:.3e} m/s",
        sim.counters.flow_steps,
        sim.case.spec.flow.alpha(),
        100.0 * outflow / layer,
        deepest / dx
    );
    assert!(finite, "a value is not finite");
    assert_eq!(outflow, 0.0, "melt left the domain");
    assert!(
        deepest <= 0.25 * dx,
        "a liquid particle went {:.3} dx into the solid",
        deepest / dx
    );
}
