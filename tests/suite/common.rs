//! Helpers shared by the integration tests.
#![allow(dead_code)]

use ebweld::gpu::Gpu;

/// The test adapter. No adapter is a failure, never a skip: CI must run every GPU test.
pub fn gpu() -> Gpu {
    match Gpu::open(None) {
        Ok(g) => {
            eprintln!("adapter: {}", g.describe());
            g
        }
        Err(e) => panic!("GPU tests need an adapter and found none: {e}"),
    }
}

/// A small deterministic random generator (SplitMix64), so tests need no extra crates.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Rng {
        Rng(seed)
    }
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E3779B97F4A7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58476D1CE4E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D049BB133111EB);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    pub fn f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A TOML material with constant properties: one per phase, melting and boiling far away unless
/// given.
pub fn constant_material(name: &str, rho: f64, cp: f64, k: f64) -> String {
    constant_material_phases(name, rho, (cp, k), (cp, k), 1e5, 1e5)
}

/// A TOML material with constant solid (cp, k) and liquid (cp, k), melting at `tm` with latent
/// heat `lf`; boiling far above.
pub fn constant_material_phases(
    name: &str,
    rho: f64,
    solid: (f64, f64),
    liquid: (f64, f64),
    tm: f64,
    lf: f64,
) -> String {
    format!(
        r#"
[materials.{name}]
solid_density = {rho}
solid = [{{ T = 300.0, cp = {scp}, conductivity = {sk} }}]
liquid_cp = {lcp}
liquid_conductivity = {lk}
liquid_density = {rho}
liquid_density_slope = 0.0
melting_temperature = {tm}
latent_heat_fusion = {lf}
boiling_temperature = {tb}
latent_heat_vaporisation = 1e7
gas_cp = {lcp}
gas_conductivity = {lk}
molar_mass = 0.05
"#,
        scp = solid.0,
        sk = solid.1,
        lcp = liquid.0,
        lk = liquid.1,
        tb = tm * 10.0
    )
}
