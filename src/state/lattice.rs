//! The particle set on the CPU: every body filled with a lattice before upload.

use crate::case::Case;

/// Bits of a particle's `info` word (shared with WGSL: crate::shared_constants).
pub use crate::shared_constants::flags;

/// Particles in input order (body by body, x fastest), positions relative to the domain minimum.
#[derive(Debug, Clone, Default)]
pub struct ParticleSet {
    /// xyz (m, relative to the domain minimum), w = mass (kg)
    pub pos: Vec<[f32; 4]>,
    /// xyz velocity (m/s), w = density (kg/m^3)
    pub vel: Vec<[f32; 4]>,
    /// initial temperature (K)
    pub temperature: Vec<f32>,
    /// flags | body << 8 | material << 16
    pub info: Vec<u32>,
    /// per body: first particle and count
    pub body_ranges: Vec<(u32, u32)>,
}

impl ParticleSet {
    pub fn len(&self) -> usize {
        self.pos.len()
    }
    pub fn is_empty(&self) -> bool {
        self.pos.is_empty()
    }
}

/// Fills every body with particles on a lattice: body extent / count along each axis (within
/// half a spacing of dx), particle centres half a spacing inside the faces, so that a gap between
/// two bodies is kept exactly. Mass = density x the particle's lattice cell volume; a liquid
/// under gravity starts at its hydrostatic density.
pub fn fill(case: &Case) -> ParticleSet {
    let mut p = ParticleSet::default();
    let o = case.domain_min;
    for (bi, b) in case.bodies.iter().enumerate() {
        let m = &case.materials[b.material];
        let t0 = b.fixed_temperature.unwrap_or(b.initial_temperature);
        let volume: f64 = b.spacing.iter().product();
        // Solid below melting, else liquid density at its temperature.
        let rho = if t0 < m.melting_temperature || b.rigid {
            m.solid_density
        } else {
            m.liquid_density - m.liquid_density_slope * (t0 - m.melting_temperature)
        };
        // A liquid column under gravity starts in hydrostatic balance: the Tait density for the
        // pressure rho g (depth below the body's top), so it need not settle from a jolt.
        let liquid = !(t0 < m.melting_temperature || b.rigid || b.fixed_temperature.is_some());
        // (Periodic in z, a column has no top: it falls freely, and no hydrostatic state.)
        let hydrostatic = liquid && case.spec.physics.flow && case.gravity && !case.periodic[2];
        let c0 = crate::estimate::sound_speed(case);
        let gamma = crate::estimate::TAIT_GAMMA;
        let tait_b = m.liquid_density * c0 * c0 / gamma;
        let density_at = |z: f64| {
            if hydrostatic {
                let p = rho * crate::estimate::GRAVITY * (b.max[2] - z);
                rho * (1.0 + p / tait_b).powf(1.0 / gamma)
            } else {
                rho
            }
        };
        let mut f = 0;
        if b.fixed_temperature.is_some() {
            f |= flags::FIXED;
        }
        if b.rigid {
            f |= flags::RIGID;
        }
        let info = f
            | (bi as u32) << flags::BODY_SHIFT
            | (b.material as u32) << flags::MATERIAL_SHIFT
            | b.level << flags::LEVEL_SHIFT;
        let first = p.pos.len() as u32;
        for xa in b.lattice() {
            let x: [f64; 3] = [0, 1, 2].map(|a| xa[a] - o[a]);
            let r = density_at(xa[2]);
            let mass = (r * volume) as f32;
            p.pos.push([x[0] as f32, x[1] as f32, x[2] as f32, mass]);
            p.vel.push([
                b.velocity[0] as f32,
                b.velocity[1] as f32,
                b.velocity[2] as f32,
                r as f32,
            ]);
            p.temperature.push(t0 as f32);
            p.info.push(info);
        }
        p.body_ranges.push((first, p.pos.len() as u32 - first));
    }
    p
}
