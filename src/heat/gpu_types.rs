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
        });
    }
    (mats, rows)
}

#[repr(C)]
#[derive(Clone, Copy, Debug, Default, Pod, Zeroable)]
pub struct HeatParams {
    pub beam_origin: [f32; 4],
    pub beam: [f32; 4],
    pub beam_stop: [f32; 4],
    pub solver: [f32; 4],
    pub options: [u32; 4],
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
pub struct SimState {
    pub time: f32,
    pub time_c: f32,
    pub dt_heat: f32,
    pub dt_flow: f32,
    pub heat_elapsed: f32,
    pub step: u32,
    pub halt: u32,
    pub beam_mass: f32,
    pub beam_power: f32,
    pub beam_x: f32,
    pub peak_temperature: f32,
    pub max_temperature: f32,
    pub absorbed: [f32; 2],
    pub transmitted: [f32; 2],
    pub boundary: [f32; 2],
    pub evaporated: [f32; 2],
    pub evaporated_mass: [f32; 2],
    pub dt_allowed: f32,
    pub removed: u32,
    pub target_time: f32,
    pub flow_steps: u32,
    pub kinetic: f32,
    pub mobile: f32,
    pub time_error: f32,
    pub dt_heat_prev: f32,
}

impl SimState {
    /// A Kahan pair's value.
    pub fn value(pair: [f32; 2]) -> f64 {
        pair[0] as f64 - pair[1] as f64
    }
}

/// Byte offset of `dt_heat` in [`SimState`], for writing it alone.
pub const DT_HEAT_OFFSET: u64 = std::mem::offset_of!(SimState, dt_heat) as u64;

/// Byte offset of `target_time` in [`SimState`].
pub const TARGET_TIME_OFFSET: u64 = std::mem::offset_of!(SimState, target_time) as u64;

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
            [table, melt, liquid, gas, extra]
        );
        assert_wgsl_layout!(
            HeatParams,
            "heat_coefficients",
            "HeatParams",
            [beam_origin, beam, beam_stop, solver, options]
        );
        assert_wgsl_layout!(BodyBox, "heat_coefficients", "BodyBox", [min, max, spacing]);
        assert_wgsl_layout!(
            SimState,
            "heat_ledger",
            "SimState",
            [
                time,
                time_c,
                dt_heat,
                dt_flow,
                heat_elapsed,
                step,
                halt,
                beam_mass,
                beam_power,
                beam_x,
                peak_temperature,
                max_temperature,
                absorbed,
                transmitted,
                boundary,
                evaporated,
                evaporated_mass,
                dt_allowed,
                removed,
                target_time,
                flow_steps,
                kinetic,
                mobile,
                time_error,
                dt_heat_prev
            ]
        );
        assert_wgsl_layout!(
            Solver,
            "cg_reduce",
            "Solver",
            [rz, rr, rr0, alpha, beta, iter, done]
        );
    }
}
