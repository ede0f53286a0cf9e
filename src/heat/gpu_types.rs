//! Rust twins of the heat solver's WGSL structures (shaders/shared/material.wgsl, heat.wgsl,
//! solver.wgsl); their layouts are checked against the shaders in the tests below.

use crate::case::Material;
use bytemuck::{Pod, Zeroable};

#[repr(C)]
#[derive(Clone, Copy, Debug, Default, Pod, Zeroable)]
pub struct MaterialGpu {
    pub table: [u32; 4],
    pub melt: [f32; 4],
    pub liquid: [f32; 4],
    pub gas: [f32; 4],
    pub extra: [f32; 4],
    pub fluid: [f32; 4],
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
            table: [first, m.solid.len() as u32, 0, 0],
            melt: [
                m.melting_temperature as f32,
                m.boiling_temperature as f32,
                m.h_melt_start() as f32,
                m.latent_heat_fusion as f32,
            ],
            liquid: [
                m.liquid_cp as f32,
                m.liquid_conductivity as f32,
                m.latent_heat_vaporisation as f32,
                m.h_boil_start() as f32,
            ],
            gas: [
                m.gas_cp as f32,
                m.gas_conductivity as f32,
                m.solid_density as f32,
                m.liquid_density as f32,
            ],
            extra: [
                m.liquid_density_slope as f32,
                (crate::case::material::GAS_CONSTANT / m.molar_mass) as f32,
                0.0,
                0.0,
            ],
            fluid: [
                m.liquid_viscosity.unwrap_or(0.0) as f32,
                m.surface_tension.unwrap_or(0.0) as f32,
                m.surface_tension_slope as f32,
                0.0,
            ],
        });
    }
    (mats, rows)
}

#[repr(C)]
#[derive(Clone, Copy, Debug, Default, Pod, Zeroable)]
pub struct HeatParams {
    pub beam_start: [f32; 3],
    pub beam_depth: f32,
    pub beam_speed: f32,
    pub beam_radius: f32,
    pub beam_power: f32,
    pub beam_on: u32,
    pub beam_stop_x: f32,
    pub beam_stop_time: f32,
    pub tolerance2: f32,
    pub max_iterations: u32,
    pub vapour_gas: u32,
    pub owns_clock: u32,
    pub void_transmits: u32,
    pub _pad: u32,
}

#[repr(C)]
#[derive(Clone, Copy, Debug, Default, Pod, Zeroable)]
pub struct BodyBox {
    /// xyz (m, domain-relative), w: fixed temperature (K) or -1
    pub min: [f32; 4],
    pub max: [f32; 4],
    /// xyz: lattice spacing (m), the edges of each particle's cell
    pub spacing: [f32; 4],
}

#[repr(C)]
#[derive(Clone, Copy, Debug, Default, Pod, Zeroable)]
pub struct Solver {
    pub rz: f32,
    pub rr: f32,
    pub rr0: f32,
    pub alpha: f32,
    pub beta: f32,
    pub iter: u32,
    pub done: u32,
    pub _pad: u32,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::assert_wgsl_layout;

    #[test]
    fn layouts_match_wgsl() {
        assert_wgsl_layout!(
            MaterialGpu,
            "heat_state",
            "Material",
            [table, melt, liquid, gas, extra, fluid]
        );
        assert_wgsl_layout!(
            HeatParams,
            "heat_coefficients",
            "HeatParams",
            [
                beam_start,
                beam_depth,
                beam_speed,
                beam_radius,
                beam_power,
                beam_on,
                beam_stop_x,
                beam_stop_time,
                tolerance2,
                max_iterations,
                vapour_gas,
                owns_clock,
                void_transmits,
                _pad
            ]
        );
        assert_wgsl_layout!(BodyBox, "heat_coefficients", "BodyBox", [min, max, spacing]);
        assert_wgsl_layout!(
            Solver,
            "cg_reduce",
            "Solver",
            [rz, rr, rr0, alpha, beta, iter, done, _pad]
        );
    }
}
