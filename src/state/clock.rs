//! The clock and ledger of a run on the GPU (`SimState`): time, steps, the beam's state and
//! the energy booked, written by the heat ledger and the flow clock, read back at outputs.

crate::shared_struct! {
    /// Simulation clock and energy ledger, on the GPU so no step needs a readback. Ledger entries
    /// are Kahan pairs (sum, compensation).
    pub struct SimState as "SimState" {
        pub time: f32,
        pub time_c: f32,
        pub dt_heat: f32,
        pub dt_flow: f32,
        pub heat_elapsed: f32,
        pub step: u32,
        pub halt: u32,
        /// mass of the particles in the beam cone this heat step (kg)
        pub beam_mass: f32,
        /// power into the cone this heat step (W), averaged over the step
        pub beam_power: f32,
        /// beam axis x at the middle of the step's beam-on time (m, domain-relative)
        pub beam_x: f32,
        /// highest temperature of any present particle: over the run, and after the last step (K)
        pub peak_temperature: f32,
        pub max_temperature: f32,
        pub absorbed: [f32; 2],
        pub transmitted: [f32; 2],
        pub boundary: [f32; 2],
        pub evaporated: [f32; 2],
        pub evaporated_mass: [f32; 2],
        /// the flow step the stability criteria allowed last, before any cut to land on a target (s)
        pub dt_allowed: f32,
        /// particles evaporated (removed) so far
        pub removed: u32,
        /// flow: the clock stops at this time (s), flow steps taken, kinetic energy of the moving
        /// particles (J) and their number, after the last flow step
        pub target_time: f32,
        pub flow_steps: u32,
        pub kinetic: f32,
        pub mobile: f32,
        /// the last heat step's estimated time error: the backward-Euler local error against the
        /// step's own enthalpy change (heat_error.wgsl), 0 when not known yet; that step's length (s)
        pub time_error: f32,
        pub dt_heat_prev: f32,
        /// the length of the step before that one (s; 0: none), for BDF2's error estimate
        pub dt_heat_prev2: f32,
        /// the last step's length where BDF2 may carry its history into the next step, else 0
        /// (the first step, and the step after metal boiled off: the removed particles took
        /// their share of the history with them)
        pub dt_history: f32,
    }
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

    #[test]
    fn layout_matches_wgsl() {
        crate::gpu::shared_struct::assert_shared_layout::<SimState>("heat_ledger");
    }
}
