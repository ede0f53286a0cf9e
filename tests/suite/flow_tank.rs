//! Hydrostatic tank: a water column at rest in a box of solid particles.

use crate::common;

use ebweld::case;
use ebweld::sim::Simulation;

/// A tank of inner width `w` holding water `h` deep, 1.3 h tall.
pub fn tank(dx: f64, w: f64, h: f64, end: f64, extra: &str) -> String {
    ebweld::validation::tank::case_text("hydrostatic tank", dx, w, 1.3 * h, (w, h), end, extra)
}

/// Pressure at the floor in the middle of the tank: a line fitted to the particle pressures of
/// the central core (a fifth of the width away from the side walls, 15% of the depth away from
/// the floor and the free surface), taken to z = 0.
fn floor_pressure(snap: &ebweld::state::Snapshot, w: f64, h: f64) -> (f64, f64) {
    let pts: Vec<(f64, f64)> = (0..snap.len())
        .filter(|&i| snap.body(i) == 0)
        .filter(|&i| {
            let p = snap.pos[i];
            p[0] > 0.2 * w && p[0] < 0.8 * w && p[2] > 0.15 * h && p[2] < 0.85 * h
        })
        .map(|i| (snap.pos[i][2], snap.pressure[i]))
        .collect();
    let n = pts.len() as f64;
    let (mx, my) = pts
        .iter()
        .fold((0.0, 0.0), |a, p| (a.0 + p.0 / n, a.1 + p.1 / n));
    let slope = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum::<f64>()
        / pts.iter().map(|p| (p.0 - mx).powi(2)).sum::<f64>();
    (my - slope * mx, -slope)
}

#[test]
fn hydrostatic_tank_settles_to_rho_g_h() {
    let gpu = common::gpu();
    let (dx, w, h) = (0.005, 0.1, 0.1);
    let end = 0.6;
    let c = case::from_str(
        &tank(dx, w, h, end, "[flow]\nexpected_velocity = 1.4"),
        "tank.toml",
    )
    .unwrap();
    let rho = 1000.0;
    let expected = rho * 9.81 * h;
    let mut sim = Simulation::new(&gpu, c).unwrap();
    let mut kinetic = Vec::new();
    let mut floor = Vec::new();
    let samples = 60;
    for k in 1..=samples {
        let t = end * k as f64 / samples as f64;
        sim.advance_to(&gpu, t, None, &mut |_| {}).unwrap();
        kinetic.push(sim.read_sim(&gpu).kinetic as f64);
        // Pressures averaged over the last sixth of the run, once it has settled.
        if k > samples * 5 / 6 {
            floor.push(floor_pressure(&sim.snapshot(&gpu), w, h));
        }
    }
    let p_floor = floor.iter().map(|f| f.0).sum::<f64>() / floor.len() as f64;
    let gradient = floor.iter().map(|f| f.1).sum::<f64>() / floor.len() as f64;
    let snap = sim.snapshot(&gpu);
    let escaped = (0..snap.len())
        .filter(|&i| snap.body(i) == 0)
        .filter(|&i| {
            let p = snap.pos[i];
            p[0] <= 0.0 || p[0] >= w || p[2] <= 0.0
        })
        .count();
    let rel = (p_floor / expected - 1.0).abs();
    let third = samples / 3;
    let early = kinetic[..third].iter().sum::<f64>() / third as f64;
    let late = kinetic[samples - third..].iter().sum::<f64>() / third as f64;
    let potential = rho * w * 3.0 * dx * h * 9.81 * h / 2.0;
    println!(
        "{} flow steps: pressure at the floor (tank centre, mean of the last 0.1 s) {p_floor:.1} Pa, \
         rho g H = {expected:.1} Pa, relative error {rel:.2e}; gradient {gradient:.0} Pa/m \
         (rho g = {:.0}); mean kinetic energy first third {early:.2e} J, last third {late:.2e} J \
         (potential energy scale {potential:.2e} J); {escaped} particles outside the tank",
        sim.counters.flow_steps,
        rho * 9.81
    );
    assert!(
        sim.counters.flow_steps >= 5000,
        "only {} steps",
        sim.counters.flow_steps
    );
    assert_eq!(escaped, 0, "particles went through a wall");
    assert!(rel <= 0.03, "floor pressure off by {:.2}%", rel * 100.0);
    assert!(late < early, "kinetic energy did not decay");
    assert!(late < 1e-4 * potential, "still moving");
}
