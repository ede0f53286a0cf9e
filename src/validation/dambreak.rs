//! The dam break of Martin and Moyce (1952): a water column of width a and height 2a released
//! onto a dry floor, in a slab periodic in y (quasi-2D). Its surge front against the
//! experiment, used by the tests and the benchmark.

/// The case: column `a` wide and `2a` high at the left wall of a tank 5a long, `per_width`
/// particles across the column, for `end` seconds. The tank is 4a tall so that the run-up on
/// the far wall stays inside the domain in long runs.
pub fn case_text(a: f64, per_width: u32, end: f64, extra: &str) -> String {
    let dx = a / per_width as f64;
    let wall = 3.0 * dx;
    let slab = 3.0 * dx;
    let len = 5.0 * a;
    let top = 4.0 * a;
    format!(
        r#"
title = "dam break, column {a} m wide, {per_width} particles across"
[domain]
min = [{mw}, 0.0, {mw}]
max = [{lw}, {slab}, {top}]
periodic = ["y"]

{water}

[[body]]
name = "water column"
min = [0.0, 0.0, 0.0]
max = [{a}, {slab}, {h}]
material = "water"
initial_temperature = 300.0

[[body]]
name = "floor"
min = [{mw}, 0.0, {mw}]
max = [{lw}, {slab}, 0.0]
material = "water"
initial_temperature = 300.0
rigid = true

[[body]]
name = "left wall"
min = [{mw}, 0.0, 0.0]
max = [0.0, {slab}, {top}]
material = "water"
initial_temperature = 300.0
rigid = true

[[body]]
name = "right wall"
min = [{len}, 0.0, 0.0]
max = [{lw}, {slab}, {top}]
material = "water"
initial_temperature = 300.0
rigid = true

[physics]
conduction = false
flow = true

[numerics]
dx = {dx}
end_time = {end}

[flow]
# free fall over the column's height: sqrt(2 g 2a)
expected_velocity = {v}
{extra}
"#,
        mw = -wall,
        lw = len + wall,
        h = 2.0 * a,
        v = (2.0 * 9.81 * 2.0 * a).sqrt(),
        water = super::materials::WATER,
    )
}

/// The experiment: (T = t sqrt(2 g / a), Z = x_front / a).
pub fn experiment(csv: &str) -> Vec<(f64, f64)> {
    csv.lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with('T'))
        .filter_map(|l| {
            let mut it = l.split(',').map(|v| v.trim().parse::<f64>());
            Some((it.next()?.ok()?, it.next()?.ok()?))
        })
        .collect()
}

/// The front: the largest x of any water particle (m).
pub fn front(snap: &crate::sim::Snapshot) -> f64 {
    (0..snap.len())
        .filter(|&i| snap.body(i) == 0 && !snap.removed(i))
        .map(|i| snap.pos[i][0])
        .fold(f64::NEG_INFINITY, f64::max)
}
