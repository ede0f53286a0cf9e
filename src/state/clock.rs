//! The clock and ledger of a run on the GPU (`SimState`): time, steps, the beam's state and
//! the energy booked, written by the heat ledger and the flow clock, read back at outputs.

use bytemuck::{Pod, Zeroable};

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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::assert_wgsl_layout;
    #[test]
    fn layout_matches_wgsl() {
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
    }
}
