//! The vapour of `physics.vapour = "gas"` with an analytic answer: a slab of gas released into
//! vacuum on both sides. ebweld's vapour keeps its temperature (the flow has no energy equation
//! for the gas's expansion work), so the slab expands isothermally; in each direction the
//! self-similar solution is, with c the isothermal sound speed sqrt(R_s T) and xi = (x - x0)/t
//! measured from the slab's face, rho = rho0 exp(-(1 + xi / c)) and u = c + xi for xi >= -c,
//! undisturbed gas inside the head xi = -c.

/// The slab: gas of density `rho0` (kg/m^3) over |x| <= `half`, `per_half` particles across
/// each half, in the plane x-z (`dimensions = 2`) and periodic in z, its isothermal sound
/// speed `c` (m/s), in a domain three
/// times as wide, for `end` seconds. No gravity, no conduction.
pub fn slab_case(half: f64, per_half: u32, rho0: f64, c: f64, end: f64) -> String {
    let dx = half / per_half as f64;
    let (y, z) = (dx, 3.0 * dx);
    // T above boiling makes it vapour; the molar mass sets R_s T = c^2.
    let t = 1000.0;
    let molar_mass = crate::case::material::GAS_CONSTANT * t / (c * c);
    format!(
        r#"
title = "gas slab expanding into vacuum, {per_half} particles per half"
[domain]
min = [{d0}, 0.0, 0.0]
max = [{d1}, {y}, {z}]
periodic = ["z"]
dimensions = 2

[materials.gas]
solid_density = {rho0}
solid = [{{ T = 100.0, cp = 1000.0, conductivity = 0.01 }}]
liquid_cp = 1000.0
liquid_conductivity = 0.01
liquid_density = {rho0}
liquid_density_slope = 0.0
melting_temperature = 200.0
latent_heat_fusion = 1e3
boiling_temperature = 300.0
latent_heat_vaporisation = 1e3
gas_cp = 1000.0
gas_conductivity = 0.01
molar_mass = {molar_mass:e}

[[body]]
name = "gas"
min = [{m}, 0.0, 0.0]
max = [{half}, {y}, {z}]
material = "gas"
initial_temperature = {t}

{tail}"#,
        d0 = -3.0 * half,
        d1 = 3.0 * half,
        m = -half,
        // No cap: the gas is the ideal gas its molar mass makes.
        tail = super::flow_only_tail(
            dx,
            end,
            "gravity = false\nvapour = \"gas\"",
            &format!("sound_speed = {c}\nvapour_sound_speed = {}", 100.0 * c),
        ),
    )
}

/// The isothermal rarefaction's density (kg/m^3) at `xi` = (x - face) / t (m/s, positive
/// outward).
pub fn density(rho0: f64, c: f64, xi: f64) -> f64 {
    if xi <= -c {
        rho0
    } else {
        rho0 * (-(1.0 + xi / c)).exp()
    }
}
