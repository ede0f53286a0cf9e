//! The 3D dam break of SPHERIC benchmark test 2 as PySPH's `dam_break_3d` example sets it up:
//! a tank 3.22 x 1.0 x 1.0 m, a water column 1.228 m long and 0.55 m high at one end, a box
//! obstacle 0.16 x 0.4 x 0.161 m centred at x = 2.5 m. Used by `ebweld bench`.

/// The case at spacing dx (PySPH: 0.02 m), h = 1.3 dx, run for `end` seconds.
pub fn case_text(dx: f64, end: f64) -> String {
    let w = 3.0 * dx;
    let (len, half, height) = (3.22, 0.5, 1.0);
    let (ox0, ox1, oy, oh) = (2.42, 2.58, 0.2, 0.161);
    format!(
        r#"
title = "3D dam break (SPHERIC test 2, PySPH dam_break_3d geometry), dx = {dx} m"
[domain]
min = [{xl}, {yl}, {zl}]
max = [{xh}, {yh}, 1.5]

{water}

[[body]]
name = "water"
min = [0.0, -{half}, 0.0]
max = [1.228, {half}, 0.55]
material = "water"
initial_temperature = 300.0

[[body]]
name = "floor"
min = [{xl}, {yl}, {zl}]
max = [{xh}, {yh}, 0.0]
material = "water"
initial_temperature = 300.0
rigid = true

[[body]]
name = "end wall x-"
min = [{xl}, {yl}, 0.0]
max = [0.0, {yh}, {height}]
material = "water"
initial_temperature = 300.0
rigid = true

[[body]]
name = "end wall x+"
min = [{len}, {yl}, 0.0]
max = [{xh}, {yh}, {height}]
material = "water"
initial_temperature = 300.0
rigid = true

[[body]]
name = "side wall y-"
min = [0.0, {yl}, 0.0]
max = [{len}, -{half}, {height}]
material = "water"
initial_temperature = 300.0
rigid = true

[[body]]
name = "side wall y+"
min = [0.0, {half}, 0.0]
max = [{len}, {yh}, {height}]
material = "water"
initial_temperature = 300.0
rigid = true

[[body]]
name = "obstacle"
min = [{ox0}, -{oy}, 0.0]
max = [{ox1}, {oy}, {oh}]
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
# PySPH's own estimate: free fall from the column height, sqrt(2 g 0.55)
expected_velocity = 3.285
"#,
        xl = -w,
        yl = -half - w,
        zl = -w,
        xh = len + w,
        yh = half + w,
        water = super::materials::WATER,
    )
}
