//! The heat solver's structs shared with WGSL (declared here once, `shared_struct!`; the
//! composer emits their WGSL) and the values a case gives them.

use crate::case::Material;

crate::shared_struct! {
    /// A material as the GPU reads it. Enthalpies H are specific (J/kg) and count from 0 K.
    pub struct MaterialGpu as "Material" {
        /// the first of its rows in material_rows (T, cp, conductivity, H at T)
        pub first_row: u32,
        /// how many rows its solid table has
        pub row_count: u32,
        /// T_m (K)
        pub melting_temperature: f32,
        /// T_b (K)
        pub boiling_temperature: f32,
        /// H at the start of melting (J/kg)
        pub h_melt_start: f32,
        /// latent heat of fusion (J/kg)
        pub latent_fusion: f32,
        /// liquid cp (J/(kg K))
        pub liquid_cp: f32,
        /// liquid conductivity (W/(m K))
        pub liquid_conductivity: f32,
        /// latent heat of vaporisation (J/kg)
        pub latent_vaporisation: f32,
        /// H at the start of boiling (J/kg)
        pub h_boil_start: f32,
        /// gas cp (J/(kg K))
        pub gas_cp: f32,
        /// gas conductivity (W/(m K))
        pub gas_conductivity: f32,
        /// solid density (kg/m^3)
        pub solid_density: f32,
        /// liquid density at T_m (kg/m^3)
        pub liquid_density: f32,
        /// thermal slope A of the liquid density (kg/(m^3 K))
        pub liquid_density_slope: f32,
        /// gas constant R/M (J/(kg K))
        pub gas_constant: f32,
        /// liquid dynamic viscosity (Pa s), 0 under model "seed"
        pub viscosity: f32,
        /// surface tension at T_m (N/m)
        pub surface_tension_at_melt: f32,
        /// its slope d sigma / dT (N/(m K))
        pub surface_tension_slope: f32,
    }
}

/// Materials and their table rows (T, cp, conductivity, H at T) as the GPU reads them.
pub fn materials_gpu(materials: &[Material]) -> (Vec<MaterialGpu>, Vec<[f32; 4]>) {
    let mut mats = Vec::new();
    let mut rows = Vec::new();
    for m in materials {
        let first = rows.len() as u32;
        for r in &m.solid {
            rows.push([
                r.t as f32,
                r.cp as f32,
                r.conductivity as f32,
                m.solid_enthalpy(r.t) as f32,
            ]);
        }
        mats.push(MaterialGpu {
            first_row: first,
            row_count: m.solid.len() as u32,
            melting_temperature: m.melting_temperature as f32,
            boiling_temperature: m.boiling_temperature as f32,
            h_melt_start: m.h_melt_start() as f32,
            latent_fusion: m.latent_heat_fusion as f32,
            liquid_cp: m.liquid_cp as f32,
            liquid_conductivity: m.liquid_conductivity as f32,
            latent_vaporisation: m.latent_heat_vaporisation as f32,
            h_boil_start: m.h_boil_start() as f32,
            gas_cp: m.gas_cp as f32,
            gas_conductivity: m.gas_conductivity as f32,
            solid_density: m.solid_density as f32,
            liquid_density: m.liquid_density as f32,
            liquid_density_slope: m.liquid_density_slope as f32,
            gas_constant: (crate::case::material::GAS_CONSTANT / m.molar_mass) as f32,
            viscosity: m.liquid_viscosity.unwrap_or(0.0) as f32,
            surface_tension_at_melt: m.surface_tension.unwrap_or(0.0) as f32,
            surface_tension_slope: m.surface_tension_slope as f32,
        });
    }
    (mats, rows)
}

crate::shared_struct! {
    pub struct HeatParams as "HeatParams" {
        /// the beam axis at t = 0 and the surface the cone hangs from (m, relative to the domain's
        /// minimum corner); absorption depth L (m)
        pub beam_start: [f32; 3],
        pub beam_depth: f32,
        /// travel speed (m/s), spot radius R (m), absorbed power eta P (W), 1 with a beam
        pub beam_speed: f32,
        pub beam_radius: f32,
        pub beam_power: f32,
        pub beam_on: u32,
        /// the beam is off once its axis passes this x (m), or after this time (s)
        pub beam_stop_x: f32,
        pub beam_stop_time: f32,
        /// relative residual tolerance squared of the linear solve; its iteration cap
        pub tolerance2: f32,
        pub max_iterations: u32,
        /// vapour mode (0 remove, 1 gas); 1 if the heat step advances the clock; beam.void (0 share,
        /// 1 transmit)
        pub vapour_gas: u32,
        pub owns_clock: u32,
        pub void_transmits: u32,
        /// 1: the step is BDF2 (numerics.time_scheme), 0: backward Euler
        pub bdf2: u32,
    }
}

crate::shared_struct! {
    /// A body's box and its fixed temperature.
    pub struct BodyBox as "BodyBox" {
        /// lowest corner (m, domain-relative)
        pub min: [f32; 3],
        /// the body's fixed temperature (K), or -1: none
        pub fixed_temperature: f32,
        /// highest corner (m, domain-relative)
        pub max: [f32; 3],
        pub _pad0: f32,
        /// lattice spacing (m): the edges of each particle's cell
        pub spacing: [f32; 3],
        pub _pad1: f32,
    }
}

crate::shared_struct! {
    /// State of one linear solve (conjugate gradients or Jacobi).
    pub struct Solver as "Solver" {
        pub rz: f32,
        pub rr: f32,
        pub rr0: f32,
        pub alpha: f32,
        pub beta: f32,
        pub iter: u32,
        pub done: u32,
        pub _pad: u32,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layouts_match_wgsl() {
        crate::gpu::shared_struct::assert_shared_layout::<MaterialGpu>("heat_state");
        crate::gpu::shared_struct::assert_shared_layout::<HeatParams>("heat_coefficients");
        crate::gpu::shared_struct::assert_shared_layout::<BodyBox>("heat_coefficients");
        crate::gpu::shared_struct::assert_shared_layout::<Solver>("cg_reduce");
    }
}
