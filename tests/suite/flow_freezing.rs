//! A liquid drop on a cold plate: it slumps, freezes from below, and once frozen stays put.

use crate::common;

use ebweld::case;
use ebweld::sim::Simulation;

fn drop_case() -> String {
    let dx = 0.001;
    // In the plane: one layer in y.
    let y = dx;
    format!(
        r#"
title = "freezing drop"
[domain]
min = [-0.02, 0.0, -0.004]
max = [0.02, {y}, 0.015]
dimensions = 2
{mat}
[[body]]
name = "drop"
min = [-0.003, 0.0, 0.0]
max = [0.003, {y}, 0.006]
material = "wax"
initial_temperature = 330.0

[[body]]
name = "cold plate"
min = [-0.02, 0.0, -0.004]
max = [0.02, {y}, 0.0]
material = "wax"
initial_temperature = 280.0
fixed_temperature = 280.0

[physics]
conduction = true
flow = true

[numerics]
dx = {dx}
end_time = 2.0

[flow]
expected_velocity = 0.35
"#,
        mat = common::constant_material_phases(
            "wax",
            1000.0,
            (1000.0, 50.0),
            (1000.0, 50.0),
            320.0,
            1e4
        ),
    )
}

#[test]
fn frozen_drop_stops_and_stays_where_it_froze() {
    let gpu = common::gpu();
    let mut sim =
        Simulation::new(&gpu, case::from_str(&drop_case(), "drop.toml").unwrap()).unwrap();
    let drop =
        |s: &ebweld::state::Snapshot| (0..s.len()).filter(|&i| s.body(i) == 0).collect::<Vec<_>>();
    let mut t = 0.0;
    let mut frozen_at = None;
    let mut moved_while_liquid = 0.0f64;
    let start = sim.snapshot(&gpu);
    while t < 2.0 {
        t += 0.05;
        sim.advance_to(&gpu, t, None, &mut |_| {}).unwrap();
        let s = sim.snapshot(&gpu);
        let idx = drop(&s);
        for &i in &idx {
            let d: f64 = (0..3)
                .map(|k| (s.pos[i][k] - start.pos[i][k]).powi(2))
                .sum::<f64>()
                .sqrt();
            moved_while_liquid = moved_while_liquid.max(d);
        }
        if idx.iter().all(|&i| !s.mobile(i)) {
            frozen_at = Some((t, s));
            break;
        }
    }
    let (t_freeze, frozen) = frozen_at.expect("the drop never froze");
    sim.advance_to(&gpu, t_freeze + 0.3, None, &mut |_| {})
        .unwrap();
    let later = sim.snapshot(&gpu);
    let idx = drop(&later);
    let drift = idx
        .iter()
        .map(|&i| {
            (0..3)
                .map(|k| (later.pos[i][k] - frozen.pos[i][k]).powi(2))
                .sum::<f64>()
                .sqrt()
        })
        .fold(0.0, f64::max);
    let speed = idx
        .iter()
        .map(|&i| later.velocity[i].iter().map(|v| v * v).sum::<f64>().sqrt())
        .fold(0.0, f64::max);
    let hottest = idx
        .iter()
        .map(|&i| later.temperature[i])
        .fold(0.0, f64::max);
    println!(
        "the drop slumped up to {:.2} mm while liquid and was frozen by t = {t_freeze:.2} s \
         ({} flow steps); 0.3 s later its particles had moved {drift:.2e} m at most, top speed \
         {speed:.2e} m/s, hottest {hottest:.1} K",
        moved_while_liquid * 1e3,
        sim.counters.flow_steps
    );
    assert!(
        moved_while_liquid > 1e-4,
        "the liquid should have flowed before freezing"
    );
    assert!(hottest < 320.0);
    assert_eq!(drift, 0.0, "frozen particles moved");
    assert_eq!(speed, 0.0, "frozen particles still have velocity");
}
