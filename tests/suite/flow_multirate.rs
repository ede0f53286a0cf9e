//! Decision 9: heat may take a longer step than the flow. A small weld with a flowing melt pool,
//! heat steps of 40 us (about two flow steps each) as the reference against the default ones,
//! which `numerics.time_error` chooses: what the default steps cost, with the melt flowing and
//! without it (the step length alone). The default must meet its tolerance, and the
//! penetration must not change beyond one particle spacing.

use crate::common;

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
/// Returns the final snapshot, the fused count and the run's mean time-error estimate.
fn run(flow: bool, heat_dt: Option<f64>) -> (ebweld::state::Snapshot, u64, f64) {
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
    let te = sim.counters.control.summary();
    println!(
        "flow {flow}, heat step {}: {} heat steps ({:.2e} to {:.2e} s), estimated time error \
         {:.2e} per step (mean), {} flow steps, {:.1} s wall; {} fused, peak {:.0} K, energy \
         balance {:.1e}",
        heat_dt.map_or("default".into(), |d| format!("{d} s")),
        sim.counters.heat_steps,
        te.dt_min_s,
        te.dt_max_s,
        te.mean,
        sim.counters.flow_steps,
        start.elapsed().as_secs_f64(),
        a.fused_particles,
        a.peak_temperature,
        a.energy.balance_rel_error
    );
    (sim.snapshot(&gpu), a.fused_particles, te.mean)
}

/// Relative L2 difference of the temperature rise, outside the fusion zone of either run.
fn difference(a: &ebweld::state::Snapshot, b: &ebweld::state::Snapshot) -> f64 {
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
fn default_heat_steps_meet_their_time_error_with_and_without_flow() {
    // The reference: heat steps of 40 us, about two flow steps each.
    let reference = 4.0e-5;
    let tolerance = case::from_str(WELD, "weld.toml")
        .unwrap()
        .spec
        .numerics
        .time_error;
    let (flow_ref, fused_ref, _) = run(true, Some(reference));
    let (flow_default, fused_default, flow_estimate) = run(true, None);
    let (heat_ref, _, _) = run(false, Some(reference));
    let (heat_default, _, heat_estimate) = run(false, None);
    let coupled = difference(&flow_ref, &flow_default);
    let alone = difference(&heat_ref, &heat_default);
    // Penetration: the deepest particle that has been liquid, below the top face (z = 0).
    let depth = |s: &ebweld::state::Snapshot| {
        (0..s.len())
            .filter(|&i| s.fused(i))
            .map(|i| -s.pos[i][2])
            .fold(0.0, f64::max)
    };
    let (d_ref, d_default) = (depth(&flow_ref), depth(&flow_default));
    println!(
        "default heat steps against the reference, outside the fusion zone: {coupled:.2e} with \
         the melt flowing (estimated {flow_estimate:.2e}), {alone:.2e} without flow (estimated \
         {heat_estimate:.2e}; the step length alone); tolerance {tolerance:.0e}; the multi-rate \
         coupling adds {:.2e}; fused particles {fused_ref} against {fused_default}; deepest \
         fused particle {:.3} mm against {:.3} mm below the surface",
        coupled - alone,
        d_ref * 1e3,
        d_default * 1e3
    );
    assert!(fused_ref > 0);
    assert!(
        alone <= tolerance,
        "without flow the default steps err by {alone:.2e}"
    );
    assert!(
        coupled <= tolerance,
        "with flow the default steps err by {coupled:.2e}"
    );
    // The weld answer must not depend on it beyond the resolution: one particle spacing.
    assert!(
        (d_ref - d_default).abs() <= 0.25e-3 * 1.001,
        "depths differ"
    );
}
