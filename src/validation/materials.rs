//! TOML materials of the validation cases, shared by the tests and the benchmark.

/// A water-like material for flow validation: liquid at room temperature, solid density equal
/// to the liquid's so that rigid walls of it hold the same mass per particle.
pub const WATER: &str = r#"
[materials.water]
solid_density = 1000.0
solid = [{ T = 200.0, cp = 2100.0, conductivity = 2.2 }]
liquid_cp = 4180.0
liquid_conductivity = 0.6
liquid_density = 1000.0
liquid_density_slope = 0.0
melting_temperature = 273.15
latent_heat_fusion = 334e3
boiling_temperature = 373.15
latent_heat_vaporisation = 2.26e6
gas_cp = 2000.0
gas_conductivity = 0.02
molar_mass = 0.018
liquid_viscosity = 1e-3
surface_tension = 0.072
"#;

/// A constant-property liquid for the laminar-viscosity and surface-tension tests: liquid at
/// room temperature, density 1000 kg/m^3, the given viscosity (Pa s) and surface tension (N/m).
pub fn test_liquid(name: &str, viscosity: f64, surface_tension: f64) -> String {
    WATER
        .replace("[materials.water]", &format!("[materials.{name}]"))
        .replace(
            "liquid_viscosity = 1e-3",
            &format!("liquid_viscosity = {viscosity:e}"),
        )
        .replace(
            "surface_tension = 0.072",
            &format!("surface_tension = {surface_tension:e}"),
        )
}

/// A steel-like material with constant properties (8000 kg/m^3, cp 500 J/(kg K), conductivity
/// 50 W/(m K), diffusivity 1.25e-5 m^2/s) that never melts at the temperatures of a conduction
/// test, under the name `name`.
pub fn constant_steel(name: &str) -> String {
    format!(
        r#"
[materials.{name}]
solid_density = 8000.0
solid = [{{ T = 300.0, cp = 500.0, conductivity = 50.0 }}]
liquid_cp = 500.0
liquid_conductivity = 50.0
liquid_density = 8000.0
liquid_density_slope = 0.0
melting_temperature = 1e5
latent_heat_fusion = 1e5
boiling_temperature = 2e5
latent_heat_vaporisation = 1e6
gas_cp = 500.0
gas_conductivity = 1.0
molar_mass = 0.05
"#
    )
}

/// A `[[body]]` of the water above, at 300 K, from `min` to `max` (m); `rigid`: a wall of the
/// tank (the fluid's own material, so that wall particles carry the fluid's mass).
pub fn water_body(name: &str, min: [f64; 3], max: [f64; 3], rigid: bool) -> String {
    let rigid = if rigid { "rigid = true\n" } else { "" };
    format!(
        "[[body]]\nname = {name:?}\nmin = {min:?}\nmax = {max:?}\nmaterial = \"water\"\n\
         initial_temperature = 300.0\n{rigid}\n"
    )
}

/// The `[physics]` and `[numerics]` of a flow-only water case at spacing `dx` (m) to `end` (s).
pub fn flow_only(dx: f64, end: f64) -> String {
    format!(
        "[physics]\nconduction = false\nflow = true\n\n[numerics]\ndx = {dx}\nend_time = {end}\n"
    )
}
