//! Cases for the physical melt of `[flow] model = "metal"` with analytic answers: plane
//! Poiseuille flow (the laminar viscous term), a drop at rest (Laplace's pressure jump) and an
//! oscillating drop (Rayleigh's period). Shared by the tests and the README's figures.

use super::materials::test_liquid;

/// Plane Poiseuille flow: liquid between two rigid walls at x = +-`half_width`, driven down
/// by gravity, in the plane x-z (`dimensions = 2`) and periodic in z, `per_width` particles
/// across the channel, from rest for
/// `end` seconds. Its steady profile is u_z(x) = -g (L^2 - x^2) / (2 nu).
pub fn poiseuille_case(half_width: f64, per_width: u32, viscosity: f64, end: f64) -> String {
    let dx = 2.0 * half_width / per_width as f64;
    let wall = 3.0 * dx;
    let (l, y, z) = (half_width, dx, 6.0 * dx);
    let nu = viscosity / 1000.0;
    let u_max = crate::estimate::GRAVITY * l * l / (2.0 * nu);
    format!(
        r#"
title = "plane Poiseuille flow, {per_width} particles across"
[domain]
min = [{mw}, 0.0, 0.0]
max = [{pw}, {y}, {z}]
periodic = ["z"]
dimensions = 2

{liquid}

[[body]]
name = "liquid"
min = [{ml}, 0.0, 0.0]
max = [{l}, {y}, {z}]
material = "liquid"
initial_temperature = 300.0

[[body]]
name = "left wall"
min = [{mw}, 0.0, 0.0]
max = [{ml}, {y}, {z}]
material = "liquid"
initial_temperature = 300.0
rigid = true

[[body]]
name = "right wall"
min = [{l}, 0.0, 0.0]
max = [{pw}, {y}, {z}]
material = "liquid"
initial_temperature = 300.0
rigid = true

{tail}"#,
        mw = -l - wall,
        pw = l + wall,
        ml = -l,
        liquid = test_liquid("liquid", viscosity, 0.0),
        tail = super::flow_only_tail(
            dx,
            end,
            "gravity = true",
            &format!(
                "model = \"metal\"\nalpha = 0.0\nsound_speed = {}",
                10.0 * u_max
            ),
        ),
    )
}

/// The steady Poiseuille velocity (m/s, along z) at x for the case above.
pub fn poiseuille_velocity(half_width: f64, viscosity: f64, x: f64) -> f64 {
    let nu = viscosity / 1000.0;
    -crate::estimate::GRAVITY * (half_width * half_width - x * x) / (2.0 * nu)
}

/// A free drop in zero gravity: the ellipsoid with semi-axes `semi` (m) centred in a domain
/// twice its size, spacing `dx`, of a liquid with the given viscosity and surface tension, for
/// `end` seconds. The artificial sound speed keeps the Laplace pressure 2 sigma / R at 1% of
/// the liquid's stiffness rho c0^2.
pub fn drop_case(semi: [f64; 3], dx: f64, viscosity: f64, sigma: f64, end: f64) -> String {
    let r = semi.iter().cloned().fold(f64::INFINITY, f64::min);
    let c0 = (100.0 * 2.0 * sigma / (r * 1000.0)).sqrt();
    let half = semi.map(|s| 2.0 * s);
    format!(
        r#"
title = "free drop, semi-axes {semi:?} m, dx = {dx} m"
[domain]
min = [{mx}, {my}, {mz}]
max = [{px}, {py}, {pz}]

{liquid}

[[body]]
name = "drop"
min = [{dx0}, {dy0}, {dz0}]
max = [{dx1}, {dy1}, {dz1}]
material = "liquid"
initial_temperature = 300.0
shape = "ellipsoid"

{tail}"#,
        mx = -half[0],
        my = -half[1],
        mz = -half[2],
        px = half[0],
        py = half[1],
        pz = half[2],
        dx0 = -semi[0],
        dy0 = -semi[1],
        dz0 = -semi[2],
        dx1 = semi[0],
        dy1 = semi[1],
        dz1 = semi[2],
        liquid = test_liquid("liquid", viscosity, sigma),
        tail = super::flow_only_tail(
            dx,
            end,
            "gravity = false",
            &format!("model = \"metal\"\nsound_speed = {c0}"),
        ),
    )
}

/// Rayleigh's period (s) of the l = 2 oscillation of an inviscid drop of radius `r`:
/// omega^2 = l (l - 1) (l + 2) sigma / (rho r^3) = 8 sigma / (rho r^3).
pub fn rayleigh_period(r: f64, sigma: f64, rho: f64) -> f64 {
    2.0 * std::f64::consts::PI / (8.0 * sigma / (rho * r.powi(3))).sqrt()
}

/// A liquid layer over a rigid support with a slot one spacing wide in it, closed below by a
/// rigid floor: the melt must bridge (or fill) the slot without a particle escaping. Periodic
/// along the layer (x, 19 spacings: one slot per period) and across it (y, 3 spacings), so the
/// layer has no free ends: a free end is a hard case of its own (see the test).
/// Spacing `dx`, gravity on, for `end` seconds, at the sound speed `ebweld check` advises.
pub fn slot_bridge_case(dx: f64, viscosity: f64, sigma: f64, end: f64) -> String {
    let text = periodic_layer_case(
        dx,
        viscosity,
        sigma,
        end,
        Some((9.0 * dx, 10.0 * dx)),
        0.0,
        4.0,
    );
    // The sound speed `ebweld check` advises, which keeps the capillary compression within 1%
    // (24.8 m/s at dx = 0.25 mm and sigma = 1 N/m, where the default 10 m/s swung it 6.2%).
    let case = crate::case::from_str(&text, "slot_bridge.toml").expect("the slot bridge case");
    match crate::flow::gpu_types::capillary_sound_speed(&case) {
        Some(c0) => crate::study::keys::set(&text, "flow.sound_speed", c0)
            .expect("the slot bridge's sound speed"),
        None => text,
    }
}

/// The slot bridge's layer (19 spacings along x, 3 across y, periodic in both), `layers`
/// spacings thick, on a support without a slot, set moving along x at `speed`: a flat face
/// whose particles cross the periodic seams, shear flow against the no-slip support
/// (`sheared_layer_mean_velocity`).
pub fn sheared_layer_case(
    dx: f64,
    viscosity: f64,
    sigma: f64,
    end: f64,
    speed: f64,
    layers: f64,
) -> String {
    periodic_layer_case(dx, viscosity, sigma, end, None, speed, layers)
}

/// The mean velocity of a layer of thickness `depth` set moving at `speed` at t = 0 over a
/// no-slip floor, with a free top (u_z = 0 at z = 0, du/dz = 0 at z = depth), after `t`: the
/// diffusion equation's series, sum over odd modes of 8 / (k pi)^2 exp(-nu (k pi / 2H)^2 t).
pub fn sheared_layer_mean_velocity(speed: f64, nu: f64, depth: f64, t: f64) -> f64 {
    let pi = std::f64::consts::PI;
    (0..4000)
        .map(|n| {
            let k = (2 * n + 1) as f64;
            8.0 / (k * k * pi * pi) * (-nu * (k * pi / (2.0 * depth)).powi(2) * t).exp()
        })
        .sum::<f64>()
        * speed
}

fn periodic_layer_case(
    dx: f64,
    viscosity: f64,
    sigma: f64,
    end: f64,
    gap: Option<(f64, f64)>,
    speed: f64,
    layers: f64,
) -> String {
    let (x1, y) = (19.0 * dx, 3.0 * dx);
    let support = |name: &str, a: f64, b: f64| {
        format!(
            "[[body]]\nname = \"{name}\"\nmin = [{a}, 0.0, {z0}]\nmax = [{b}, {y}, 0.0]\nmaterial = \"liquid\"\ninitial_temperature = 300.0\nrigid = true\n\n",
            z0 = -4.0 * dx
        )
    };
    let supports = match gap {
        Some(g) => {
            support("support left of the slot", 0.0, g.0)
                + &support("support right of the slot", g.1, x1)
        }
        None => support("support", 0.0, x1),
    };
    let velocity = if speed != 0.0 {
        format!("velocity = [{speed}, 0.0, 0.0]\n")
    } else {
        String::new()
    };
    format!(
        r#"
title = "{title}"
[domain]
min = [0.0, 0.0, {zmin}]
max = [{x1}, {y}, {zmax}]
periodic = ["x", "y"]

{liquid}

[[body]]
name = "liquid"
min = [0.0, 0.0, 0.0]
max = [{x1}, {y}, {top}]
material = "liquid"
initial_temperature = 300.0
{velocity}
{supports}[[body]]
name = "floor"
min = [0.0, 0.0, {zmin}]
max = [{x1}, {y}, {floor}]
material = "liquid"
initial_temperature = 300.0
rigid = true

{tail}"#,
        title = if gap.is_some() {
            "liquid bridging a slot one spacing wide"
        } else {
            "a liquid layer sheared over a rigid support"
        },
        zmin = -6.0 * dx,
        zmax = (layers + 8.0) * dx,
        top = layers * dx,
        floor = -4.0 * dx,
        liquid = test_liquid("liquid", viscosity, sigma),
        tail = super::flow_only_tail(dx, end, "gravity = true", "model = \"metal\""),
    )
}
