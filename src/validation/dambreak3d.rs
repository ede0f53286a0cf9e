//! The 3D dam break of SPHERIC benchmark test 2 as PySPH's `dam_break_3d` example sets it up:
//! a tank 3.22 x 1.0 x 1.0 m, a water column 1.228 m long and 0.55 m high at one end, a box
//! obstacle 0.16 x 0.4 x 0.161 m centred at x = 2.5 m. Used by `ebweld bench`.

/// The case at spacing dx (PySPH: 0.02 m), h = 1.3 dx, run for `end` seconds.
pub fn case_text(dx: f64, end: f64) -> String {
    use super::materials::{flow_only, water_body, WATER};
    let w = 3.0 * dx;
    let (len, half, height) = (3.22, 0.5, 1.0);
    let (xl, yl, zl, xh, yh) = (-w, -half - w, -w, len + w, half + w);
    let bodies = [
        water_body("water", [0.0, -half, 0.0], [1.228, half, 0.55], false),
        water_body("floor", [xl, yl, zl], [xh, yh, 0.0], true),
        water_body("end wall x-", [xl, yl, 0.0], [0.0, yh, height], true),
        water_body("end wall x+", [len, yl, 0.0], [xh, yh, height], true),
        water_body("side wall y-", [0.0, yl, 0.0], [len, -half, height], true),
        water_body("side wall y+", [0.0, half, 0.0], [len, yh, height], true),
        water_body("obstacle", [2.42, -0.2, 0.0], [2.58, 0.2, 0.161], true),
    ]
    .concat();
    let numerics = flow_only(dx, end);
    format!(
        r#"
title = "3D dam break (SPHERIC test 2, PySPH dam_break_3d geometry), dx = {dx} m"
[domain]
min = [{xl}, {yl}, {zl}]
max = [{xh}, {yh}, 1.5]

{WATER}

{bodies}
{numerics}
[flow]
# PySPH's own estimate: free fall from the column height, sqrt(2 g 0.55)
expected_velocity = 3.285
"#
    )
}
