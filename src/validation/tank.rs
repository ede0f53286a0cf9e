//! A water column in a rigid tank: the flow validation cases (hydrostatic tank, dam break).
//! Planar (`domain.dimensions = 2`): one layer of particles in y, the 2D kernel; floor and side
//! walls three spacings thick, of the same water material so that wall particles have the
//! fluid's mass. (Until 2026-12-21 a slab three spacings thick, periodic in y, with the 3D
//! kernel: about 100 list entries a particle against 27 in the plane, on three times the
//! particles.)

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
    use super::materials::{flow_only, water_body, WATER};
    let (mw, lw, slab) = (-3.0 * dx, length + 3.0 * dx, dx);
    let bodies = [
        water_body("water", [0.0, 0.0, 0.0], [column.0, slab, column.1], false),
        water_body("floor", [mw, 0.0, mw], [lw, slab, 0.0], true),
        water_body("left wall", [mw, 0.0, 0.0], [0.0, slab, height], true),
        water_body("right wall", [length, 0.0, 0.0], [lw, slab, height], true),
    ]
    .concat();
    let numerics = flow_only(dx, end);
    format!(
        r#"
title = "{title}"
[domain]
min = [{mw}, 0.0, {mw}]
max = [{lw}, {slab}, {height}]
dimensions = 2

{WATER}

{bodies}
{numerics}{flow}
"#
    )
}

#[cfg(test)]
mod tests {
    /// The tank and the 3D dam break are valid cases with the bodies they name.
    #[test]
    fn the_case_texts_resolve() {
        let tank = super::case_text("t", 0.01, 0.4, 0.3, (0.2, 0.1), 0.1, "");
        let c = crate::case::from_str(&tank, "tank").unwrap();
        let tank_particles = c.particles();
        let names: Vec<_> = c.bodies.iter().map(|b| b.name.as_str()).collect();
        assert_eq!(names, ["water", "floor", "left wall", "right wall"]);
        assert!(c.bodies[1..].iter().all(|b| b.rigid) && !c.bodies[0].rigid);
        let dam = super::super::dambreak3d::case_text(0.02, 0.1);
        let c = crate::case::from_str(&dam, "dam").unwrap();
        assert_eq!(c.bodies.len(), 7);
        assert_eq!(c.bodies[6].name, "obstacle");
        println!(
            "tank {tank_particles} particles, dam break {}",
            c.particles()
        );
    }
}
