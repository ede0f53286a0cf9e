//! The beam: energy conservation in an adiabatic block, the moving line source in a thin plate
//! against its exact solution, and a hard case at twenty times a nominal power.

use crate::common;

use ebweld::case;
use ebweld::sim::Simulation;
use ebweld::validation::cone;

fn iron_block(power: f64, dx: f64, end: f64) -> String {
    format!(
        r#"
[domain]
min = [0.0, -0.001, -0.0015]
max = [0.003, 0.001, 0.0]

[[body]]
name = "block"
min = [0.0, -0.001, -0.0015]
max = [0.003, 0.001, 0.0]
material = "iron"
initial_temperature = 300.0

[beam]
power = {power}
efficiency = 0.8
speed = 0.01
spot_radius = 0.0004
depth = 0.001
start = [0.0005, 0.0]

[numerics]
dx = {dx}
end_time = {end}
# The energy balance holds whatever the step: a loose time error keeps these runs short.
time_error = 0.05
"#
    )
}

#[test]
fn adiabatic_block_conserves_the_beam_energy() {
    let gpu = common::gpu();
    let c = case::from_str(&iron_block(150.0, 2.5e-4, 0.2), "block.toml").unwrap();
    let mut sim = Simulation::new(&gpu, c).unwrap();
    sim.advance_to(&gpu, 0.2, None, &mut |_| {}).unwrap();
    let a = sim.audit(&gpu);
    let e = a.energy;
    let rel = (e.absorbed_j - e.enthalpy_change_j - e.evaporated_j).abs() / e.absorbed_j;
    println!(
        "absorbed {:.6} J, enthalpy change {:.6} J, evaporated {:.3e} J, transmitted {:.3e} J: \
         |absorbed - change| / absorbed = {rel:.2e}; peak {:.0} K, {} particles fused, {} steps",
        e.absorbed_j,
        e.enthalpy_change_j,
        e.evaporated_j,
        e.transmitted_j,
        a.peak_temperature,
        a.fused_particles,
        sim.counters.steps
    );
    // 150 W x 0.8 for 0.2 s
    assert!(
        (e.absorbed_j - 24.0).abs() < 1e-3 * 24.0,
        "absorbed {}",
        e.absorbed_j
    );
    assert!(a.fused_particles > 0, "the beam should melt something");
    assert!(rel <= 1e-3, "energy imbalance {rel:.2e}");
}

#[test]
fn hard_case_twenty_times_nominal_power() {
    let gpu = common::gpu();
    // 150 W melts a little of this block; 3000 W boils through it.
    let c = case::from_str(&iron_block(3000.0, 2.0e-4, 0.1), "hard.toml").unwrap();
    let mut sim = Simulation::new(&gpu, c).unwrap();
    sim.advance_to(&gpu, 0.1, None, &mut |_| {}).unwrap();
    let a = sim.audit(&gpu);
    let e = a.energy;
    println!(
        "absorbed {:.4} J, transmitted {:.4} J, stored {:.4} J, evaporated {:.4} J ({:.3e} kg); \
         balance {:.2e}; peak {:.0} K; {} steps, at most {} iterations a step",
        e.absorbed_j,
        e.transmitted_j,
        e.enthalpy_change_j,
        e.evaporated_j,
        e.evaporated_mass_kg,
        e.balance_rel_error,
        a.peak_temperature,
        sim.counters.steps,
        sim.counters.iterations_max
    );
    assert!(a.peak_temperature.is_finite() && a.peak_temperature > 3000.0);
    assert!(e.evaporated_mass_kg > 0.0, "this power must boil metal off");
    assert!(
        e.balance_rel_error <= 1e-3,
        "energy imbalance {:.2e}",
        e.balance_rel_error
    );
    let s = sim.snapshot(&gpu);
    assert!(s.temperature.iter().all(|t| t.is_finite()));
}

#[test]
fn geometry_after_evaporation_is_redone_only_around_the_holes_and_equals_a_full_recompute() {
    use ebweld::gpu::buffer;
    use ebweld::shared_constants::PrepareScope;
    let gpu = common::gpu();
    let c = case::from_str(&iron_block(3000.0, 2.0e-4, 0.1), "hard.toml").unwrap();
    let mut sim = Simulation::new(&gpu, c).unwrap();
    let n = sim.particles() as usize;
    let mut steps = 0;
    while sim.counters.removed == 0 {
        let dt = sim.heat_dt();
        sim.step(&gpu, dt, None).unwrap();
        steps += 1;
        assert!(steps < 200, "no metal boiled off in {steps} steps");
    }
    let removed = sim.counters.removed;
    // What a heat-only run does before its next step, then the whole geometry again.
    let read = |sim: &Simulation| {
        let corr: Vec<f32> = buffer::read_all(&gpu, &sim.state.corr);
        let cross: Vec<f32> = buffer::read_all(&gpu, &sim.state.corr_cross);
        let geo = sim.heat.read_geometry(&gpu, &sim.nb);
        (corr, cross, geo)
    };
    sim.heat
        .prepare(&gpu, &sim.state, &sim.nb, PrepareScope::NearRemoved, None);
    let marked = sim.heat.marked_near_removed(&gpu);
    let near = read(&sim);
    sim.heat
        .prepare(&gpu, &sim.state, &sim.nb, PrepareScope::All, None);
    let full = read(&sim);
    let differ = |a: &[f32], b: &[f32]| {
        a.iter()
            .zip(b)
            .filter(|(x, y)| x.to_bits() != y.to_bits())
            .count()
    };
    let (dc, dx, dg) = (
        differ(&near.0, &full.0),
        differ(&near.1, &full.1),
        differ(&near.2, &full.2),
    );
    println!(
        "after step {steps}: {removed} of {n} particles boiled off, {marked} marked near them; \
         values that differ from the full recompute: {dc} of {} tensor components, {dx} of {}, \
         {dg} of {} pair conductances",
        near.0.len(),
        near.1.len(),
        near.2.len()
    );
    assert!(
        marked > removed as usize && marked < n / 2,
        "marked {marked}"
    );
    assert_eq!((dc, dx, dg), (0, 0, 0));
}

/// Temperature rise of the exact moving line source in an infinite adiabatic plate of thickness
/// d: the time integral, from the beam's start, of instantaneous line sources of strength
/// q dtau / d at the axis positions x0 + v tau. With `spot` > 0 each instant's line sources are
/// spread over the beam's footprint as the cone deposits them: the cone of radius R(L + z)/L
/// puts the same energy per unit area at every depth it covers, so through the thickness the
/// footprint's density falls off as (1 - rho/R).
/// The thin-plate problem: absorbed power q (W), rho c (J/(m^3 K)), diffusivity (m^2/s),
/// thickness d (m), beam start x0 (m) and speed v (m/s), spot radius (m; 0 for a line source).
#[derive(Clone, Copy)]
struct Plate {
    q: f64,
    rho_c: f64,
    alpha: f64,
    d: f64,
    x0: f64,
    v: f64,
    spot: f64,
}

fn line_source_rise(pl: &Plate, p: [f64; 2], t: f64) -> f64 {
    // Footprint quadrature: midpoint rule in rho and theta, weights (1 - rho/R) rho.
    let Plate {
        q,
        rho_c,
        alpha,
        d,
        x0,
        v,
        spot,
    } = *pl;
    let (nr, nt) = if spot > 0.0 { (8, 16) } else { (1, 1) };
    let mut pts = Vec::new();
    let mut wsum = 0.0;
    for a in 0..nr {
        let rho = if spot > 0.0 {
            (a as f64 + 0.5) / nr as f64 * spot
        } else {
            0.0
        };
        let w = if spot > 0.0 {
            (1.0 - rho / spot) * rho
        } else {
            1.0
        };
        for b in 0..nt {
            let th = (b as f64 + 0.5) / nt as f64 * std::f64::consts::TAU;
            pts.push((rho * th.cos(), rho * th.sin(), w));
            wsum += w;
        }
    }
    let n = 4000;
    // Integrate over u = t - tau with points clustered towards u = 0 (u = t s^2).
    let mut sum = 0.0;
    for k in 0..n {
        let s = (k as f64 + 0.5) / n as f64;
        let u = t * s * s;
        let du = 2.0 * t * s / n as f64;
        let xb = x0 + v * (t - u);
        let mut g = 0.0;
        for &(ox, oy, w) in &pts {
            let r2 = (p[0] - xb - ox).powi(2) + (p[1] - oy).powi(2);
            g += w * (-r2 / (4.0 * alpha * u)).exp();
        }
        sum += q / (rho_c * d) / (4.0 * std::f64::consts::PI * alpha * u) * g / wsum * du;
    }
    sum
}

#[test]
fn moving_line_source_in_a_thin_plate_matches_the_exact_solution() {
    let gpu = common::gpu();
    let dx: f64 = 1.0 / 3.0 * 1e-3;
    let d = 4.0 * dx;
    let (rho, cp, k) = (8000.0, 500.0, 30.0);
    let alpha = k / (rho * cp);
    let (power, speed, x0, spot) = (200.0, 0.01, 0.004, 0.0005);
    let t_end = 1.2;
    let probe_y = [0.002, 0.003, 0.004, 0.005];
    let probes: String = probe_y
        .iter()
        .map(|y| {
            format!(
                "[[probe]]\nname = \"y{y}\"\nposition = [0.01, {y}, {}]\n",
                -d / 2.0
            )
        })
        .collect();
    // A plate 20 x 24 mm, four particles thick; its edges lie far enough from the probes
    // (an image source across the nearest edge adds < 0.2%) to stand for an infinite plate.
    let text = format!(
        r#"
[domain]
min = [0.0, -0.012, {zlo}]
max = [0.02, 0.012, 0.0]
{mat}
[[body]]
name = "plate"
min = [0.0, -0.012, {zlo}]
max = [0.02, 0.012, 0.0]
material = "m"
initial_temperature = 300.0

[beam]
power = {power}
speed = {speed}
spot_radius = {spot}
depth = {d}
start = [{x0}, 0.0]

[numerics]
dx = {dx}
end_time = {t_end}
# The plate's field against the exact one: a time error of 20% of a step's change keeps the
# 17,000 particles' run short (the deviations printed include it: 0.95% to 0.71% at the
# default 1%).
time_error = 0.2

{probes}
"#,
        zlo = -d,
        mat = common::constant_material("m", rho, cp, k),
    );
    let c = case::from_str(&text, "plate.toml").unwrap();
    let mut sim = Simulation::new(&gpu, c).unwrap();
    sim.advance_to(&gpu, t_end, None, &mut |_| {}).unwrap();
    println!(
        "{} particles, {} steps",
        sim.particles(),
        sim.counters.steps
    );
    for (series, &y) in sim.probes.series.iter().zip(&probe_y) {
        // Against the line source on the axis, and against line sources spread over the
        // beam's footprint (the problem actually posed).
        let mut peak = [0.0f64; 2];
        let mut worst = [0.0f64; 2];
        for (&t, temp) in series.times.iter().zip(&series.temperatures) {
            if t <= 0.0 {
                continue;
            }
            for (m, r) in [0.0, spot].iter().enumerate() {
                let plate = Plate {
                    q: power,
                    rho_c: rho * cp,
                    alpha,
                    d,
                    x0,
                    v: speed,
                    spot: *r,
                };
                let exact = line_source_rise(&plate, [0.01, y], t);
                peak[m] = peak[m].max(exact);
                worst[m] = worst[m].max((temp.unwrap() - 300.0 - exact).abs());
            }
        }
        println!(
            "probe {} mm beside the path: peak rise {:.1} K; largest deviation {:.2} K = {:.2}% \
             of it (line source on the axis: {:.2}%)",
            y * 1e3,
            peak[1],
            worst[1],
            100.0 * worst[1] / peak[1],
            100.0 * worst[0] / peak[0]
        );
        assert!(
            worst[1] <= 0.03 * peak[1],
            "probe at y = {y}: {:.2} K off, peak {:.2} K",
            worst[1],
            peak[1]
        );
    }
}

/// The volume that the lattice cell of edge dx centred at p shares with the cone of the given
/// radius and depth whose axis passes through (axis[0], axis[1]) and hangs from z = 0 (m^3): the
/// f64 integral the GPU's shares are checked against.
fn cell_in_cone(p: [f64; 3], axis: [f64; 2], radius: f64, depth: f64, dx: f64) -> f64 {
    let c = [p[0] - axis[0], p[1] - axis[1], p[2]];
    cone::cone_box_volume(
        radius,
        depth,
        c.map(|v| v - 0.5 * dx),
        c.map(|v| v + 0.5 * dx),
    )
}

/// A block with a cone as narrow as 1.2 spacings, its axis between particle rows in y and off
/// them in x: the power each particle receives against the exact share of its lattice cell of
/// the continuum cone.
#[test]
fn deposited_power_per_particle_matches_the_exact_cone_integral() {
    let gpu = common::gpu();
    let dx = 2.5e-4;
    let (radius, depth) = (1.2 * dx, 1.0e-3);
    for (x_off, y_axis) in [(0.37 * dx, 0.0), (0.0, 0.5 * dx), (0.21 * dx, 0.13 * dx)] {
        let start_x = 1.0e-3 + x_off;
        let text = format!(
            r#"
[domain]
min = [0.0, -0.001, -0.0015]
max = [0.002, 0.001, 0.0]

[[body]]
name = "block"
min = [0.0, -0.001, -0.0015]
max = [0.002, 0.001, 0.0]
material = "iron"
initial_temperature = 300.0

[beam]
power = 100.0
speed = 0.0
spot_radius = {radius}
depth = {depth}
start = [{start_x}, {y_axis}]

[numerics]
dx = {dx}
end_time = 1e-4
heat_dt = 1e-4
"#
        );
        let c = case::from_str(&text, "cone.toml").unwrap();
        let rho = c.materials[0].solid_density;
        let mut sim = Simulation::new(&gpu, c).unwrap();
        sim.advance_to(&gpu, 1e-4, None, &mut |_| {}).unwrap();
        let share = sim.beam_shares(&gpu);
        let snap = sim.snapshot(&gpu);
        let total: f64 = share.iter().sum();
        let cone_mass = rho * std::f64::consts::PI * radius * radius * depth / 3.0;
        // The exact share of each cell (edges dx, the block fills the lattice exactly).
        let (mut l1, mut worst, mut inside) = (0.0f64, 0.0f64, 0);
        for (p, &s) in snap.pos.iter().zip(&share) {
            let exact = cell_in_cone(*p, [start_x, y_axis], radius, depth, dx)
                / (radius * radius * std::f64::consts::PI * depth / 3.0);
            // The power fraction the GPU gives particle i.
            let got = s / total;
            l1 += (got - exact).abs();
            worst = worst.max((got - exact).abs());
            inside += (exact > 0.0) as usize;
        }
        let mass_error = (total / cone_mass - 1.0).abs();
        println!(
            "axis offset ({:.2}, {:.2}) dx, cone radius 1.2 dx: {inside} cells touch the cone; \
             power per particle against the exact cone integral: L1 {l1:.2e} of the power, \
             worst particle {worst:.2e}; cone mass {:.3e} kg, exact {:.3e} kg ({mass_error:.1e})",
            x_off / dx,
            y_axis / dx,
            total,
            cone_mass
        );
        assert!(l1 < 2e-5, "power distribution off by {l1:.2e}");
        assert!(mass_error < 1e-5, "cone mass off by {mass_error:.2e}");
    }
}

/// beam.void = "wall" once metal has boiled off: every evaporated particle's share of the cone
/// goes to the metal within its kernel, in proportion to m_k W, and the rest keep their own;
/// the GPU's shares against the same sums in f64, and the shares' total against the whole cone's.
#[test]
fn with_void_wall_the_cavity_wall_takes_the_share_of_what_boiled_off() {
    use ebweld::sph::kernel;
    let gpu = common::gpu();
    // dx divides the block, so that every lattice cell is dx on a side.
    let text =
        iron_block(3000.0, 2.5e-4, 0.1).replace("speed = 0.01", "speed = 0.0\nvoid = \"wall\"");
    let c = case::from_str(&text, "wall.toml").unwrap();
    let (h, dx, rho) = (c.h, c.dx(), c.materials[0].solid_density);
    let b = c.beam().unwrap().clone();
    let mut sim = Simulation::new(&gpu, c).unwrap();
    let mut steps = 0;
    while sim.counters.removed < 4 {
        let dt = sim.heat_dt();
        sim.step(&gpu, dt, None).unwrap();
        steps += 1;
        assert!(steps < 400, "no metal boiled off in {steps} steps");
    }
    // The shares of the next step are computed at its start, from this state.
    let s = sim.snapshot(&gpu);
    let dt = sim.heat_dt();
    sim.step(&gpu, dt, None).unwrap();
    let got = sim.beam_shares(&gpu);
    let n = s.len();
    let cone_volume = std::f64::consts::PI * b.spot_radius * b.spot_radius * b.depth / 3.0;
    let own: Vec<f64> = (0..n)
        .map(|i| {
            let v = cell_in_cone(s.pos[i], b.start, b.spot_radius, b.depth, dx);
            s.mass[i] * v / (dx * dx * dx)
        })
        .collect();
    let dist = |i: usize, j: usize| {
        let (a, b) = (s.pos[i], s.pos[j]);
        ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
    };
    let mut expected: Vec<f64> = (0..n)
        .map(|i| if s.removed(i) { 0.0 } else { own[i] })
        .collect();
    let (mut voids, mut moved) = (0, 0.0);
    for j in (0..n).filter(|&j| s.removed(j) && own[j] > 0.0) {
        let around: Vec<(usize, f64)> = (0..n)
            .filter(|&k| !s.removed(k) && k != j)
            .map(|k| (k, s.mass[k] * kernel::w(dist(j, k), h)))
            .filter(|&(_, w)| w > 0.0)
            .collect();
        let sum: f64 = around.iter().map(|a| a.1).sum();
        voids += 1;
        if sum > 0.0 {
            moved += own[j];
            for (k, w) in around {
                expected[k] += own[j] * w / sum;
            }
        }
    }
    let total: f64 = expected.iter().sum();
    let l1: f64 = got
        .iter()
        .zip(&expected)
        .map(|(g, e)| (g - e).abs())
        .sum::<f64>()
        / total;
    let got_total: f64 = got.iter().sum();
    let cone_mass = rho * cone_volume;
    let removed_kept: f64 = (0..n).filter(|&i| s.removed(i)).map(|i| got[i]).sum();
    println!(
        "after {steps} steps {} particles boiled off, {voids} of them in the cone; their share \
         {:.3e} kg of the cone's {:.3e} kg goes to the wall: GPU shares against f64, L1 {l1:.2e} \
         of the total; total {got_total:.4e} kg against {total:.4e}",
        sim.counters.removed, moved, cone_mass
    );
    assert!(
        voids > 0 && moved > 0.0,
        "no evaporated particle in the cone"
    );
    assert!(l1 < 1e-4, "wall shares off by {l1:.2e}");
    assert_eq!(removed_kept, 0.0, "an evaporated particle kept a share");
    assert!(
        (got_total / cone_mass - 1.0).abs() < 1e-4,
        "shares total {got_total:.4e} kg, cone {cone_mass:.4e} kg"
    );
}
