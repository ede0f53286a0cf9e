//! A water column in a rigid tank: the flow validation cases (hydrostatic tank, dam break).
//! Quasi-2D: a slab three spacings thick, periodic in y; floor and side walls three spacings
//! thick, of the same water material so that wall particles have the fluid's mass.

/// A tank `length` long inside and `height` tall, the water column `column` = (width, height)
/// standing at its left wall; flow only, spacing `dx`, for `end` seconds. `flow` is appended
/// after `[numerics]` (a `[flow]` section, for example).
pub fn case_text(
    title: &str,
    dx: f64,
    length: f64,
    height: f64,
    column: (f64, f64),
    end: f64,
    flow: &str,
) -> String {
    let wall = 3.0 * dx;
    let slab = 3.0 * dx;
    format!(
        r#"
title = "{title}"
[domain]
min = [{mw}, 0.0, {mw}]
max = [{lw}, {slab}, {height}]
periodic = ["y"]

{water}

[[body]]
name = "water"
min = [0.0, 0.0, 0.0]
max = [{cw}, {slab}, {ch}]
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
max = [0.0, {slab}, {height}]
material = "water"
initial_temperature = 300.0
rigid = true

[[body]]
name = "right wall"
min = [{length}, 0.0, 0.0]
max = [{lw}, {slab}, {height}]
material = "water"
initial_temperature = 300.0
rigid = true

[physics]
conduction = false
flow = true

[numerics]
dx = {dx}
end_time = {end}
{flow}
"#,
        mw = -wall,
        lw = length + wall,
        cw = column.0,
        ch = column.1,
        water = super::materials::WATER,
    )
}
