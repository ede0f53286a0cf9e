//! Decision 9: heat may take a longer step than the flow. A small weld with a flowing melt pool,
//! short heat steps (about 8 flow steps each) against the default ones (some 170): what the
//! long steps cost, with the melt flowing and without it (the step length alone), and that the
//! penetration does not change beyond one particle spacing.

mod common;

use ebweld::case;
use ebweld::sim::Simulation;

const WELD: &str = r#"
[domain]
min = [-0.001, -0.002, -0.002]
max = [0.005, 0.002, 0.0015]

[[body]]
name = "plate"
min = [0.0, -0.0015, -0.0015]
max = [0.004, 0.0015, 0.0]
material = "iron"
initial_temperature = 300.0

[beam]
power = 400.0
efficiency = 0.9
speed = 0.02
spot_radius = 0.0005
depth = 0.001
start = [0.001, 0.0]

[physics]
flow = true

[numerics]
dx = 0.00025
end_time = 0.04

[flow]
expected_velocity = 0.5
"#;

/// Runs the weld to 0.04 s; `flow` on or off, a fixed heat step or the default.
/// Returns the final snapshot and the fused count.
fn run(flow: bool, heat_dt: Option<f64>) -> (ebweld::sim::Snapshot, u64) {
    let gpu = common::gpu();
    let mut text = WELD.to_owned();
    if !flow {
        text = text.replace("[physics]\nflow = true", "[physics]\nflow = false");
    }
    if let Some(dt) = heat_dt {
        text = text.replace(
            "end_time = 0.04",
            &format!("end_time = 0.04\nheat_dt = {dt}"),
        );
    }
    let c = case::from_str(&text, "weld.toml").unwrap();
    let mut sim = Simulation::new(&gpu, c).unwrap();
    let start = std::time::Instant::now();
    sim.advance_to(&gpu, 0.04, None, &mut |_| {}).unwrap();
    let a = sim.audit(&gpu);
    println!(
        "flow {flow}, heat step {}: {} heat steps, {} flow steps, {:.1} s wall; {} fused, \
         peak {:.0} K, energy balance {:.1e}",
        heat_dt.map_or("default".into(), |d| format!("{d} s")),
        sim.heat_steps,
        sim.flow_steps,
        start.elapsed().as_secs_f64(),
        a.fused_particles,
        a.peak_temperature,
        a.energy.balance_rel_error
    );
    (sim.snapshot(&gpu), a.fused_particles)
}

/// Relative L2 difference of the temperature rise, outside the fusion zone of either run.
fn difference(a: &ebweld::sim::Snapshot, b: &ebweld::sim::Snapshot) -> f64 {
    let (mut num, mut den) = (0.0, 0.0);
    for i in 0..a.len() {
        if !(a.fused(i) || b.fused(i)) {
            num += (a.temperature[i] - b.temperature[i]).powi(2);
            den += (a.temperature[i] - 300.0).powi(2);
        }
    }
    (num / den).sqrt()
}

#[test]
fn heat_steps_spanning_many_flow_steps_cost_little_beyond_their_length() {
    // Short heat steps (0.16 ms, about 8 flow steps) against the default (about 4 ms, some 170
    // flow steps), with the melt flowing and, for the step-length error alone, without.
    let short = 1.6e-4;
    let (flow_short, fused_short) = run(true, Some(short));
    let (flow_long, fused_long) = run(true, None);
    let (heat_short, _) = run(false, Some(short));
    let (heat_long, _) = run(false, None);
    let coupled = difference(&flow_short, &flow_long);
    let alone = difference(&heat_short, &heat_long);
    // Penetration: the deepest particle that has been liquid, below the top face (z = 0).
    let depth = |s: &ebweld::sim::Snapshot| {
        (0..s.len())
            .filter(|&i| s.fused(i))
            .map(|i| -s.pos[i][2])
            .fold(0.0, f64::max)
    };
    let (d_short, d_long) = (depth(&flow_short), depth(&flow_long));
    println!(
        "long heat steps against short ones, outside the fusion zone: {coupled:.2e} with the melt \
         flowing, {alone:.2e} without flow (the step length alone); the multi-rate coupling adds \
         {:.2e}; fused particles {fused_short} against {fused_long}; deepest fused particle \
         {:.3} mm against {:.3} mm below the surface",
        coupled - alone,
        d_short * 1e3,
        d_long * 1e3
    );
    assert!(fused_short > 0);
    // The weld answer must not depend on it beyond the resolution: one particle spacing.
    assert!((d_short - d_long).abs() <= 0.25e-3 * 1.001, "depths differ");
}
