//! What a run holds at a moment: the energy balance (beam in, stored, through fixed bodies,
//! evaporated, carried out of the domain) and the whole-set counts, for outputs and
//! summary.json.

use super::Simulation;
use crate::gpu::{buffer, Gpu, Recorder};
use crate::shared_constants::flags;
use crate::state::SimState;

/// Energy bookkeeping at one moment (J, kg).
#[derive(Debug, Clone, Copy, Default, serde::Serialize)]
pub struct Energy {
    pub absorbed_j: f64,
    pub transmitted_j: f64,
    pub enthalpy_change_j: f64,
    pub boundary_j: f64,
    pub evaporated_j: f64,
    pub evaporated_mass_kg: f64,
    /// what left the domain with the flow: the enthalpy it carried over its start (J), its mass
    pub outflow_j: f64,
    pub outflow_mass_kg: f64,
    /// |absorbed + boundary - enthalpy change - evaporated - outflow| / the largest of them
    pub balance_rel_error: f64,
}

/// Whole-set reductions at an output.
#[derive(Debug, Clone, Copy, Default)]
pub struct Audit {
    pub energy: Energy,
    pub liquid_particles: u64,
    pub fused_particles: u64,
    /// highest peak temperature any particle has reached (K)
    pub peak_temperature: f64,
    /// highest temperature now (K)
    pub max_temperature_now: f64,
}

impl Simulation {
    /// Energy balance and whole-set counts, reduced on the GPU, summed in f64 here.
    pub fn audit(&self, gpu: &Gpu) -> Audit {
        let mut rec = Recorder::new(gpu, None);
        rec.dispatch_reduce(&self.audit, &self.audit_b, self.state.n);
        rec.submit();
        let parts: Vec<[f32; 4]> = buffer::read_all(gpu, &self.heat.partials);
        let count = crate::gpu::dispatch::reduce_groups(self.state.n) as usize;
        let mut a = Audit::default();
        let mut stored = 0.0f64;
        let mut now = f64::NEG_INFINITY;
        for p in &parts[..count] {
            stored += p[0] as f64;
            a.liquid_particles += p[1] as u64;
            a.fused_particles += p[2] as u64;
            now = now.max(p[3] as f64);
        }
        let s = self.read_sim(gpu);
        let e = &mut a.energy;
        e.absorbed_j = SimState::value(s.absorbed);
        e.transmitted_j = SimState::value(s.transmitted);
        e.boundary_j = SimState::value(s.boundary);
        e.evaporated_j = SimState::value(s.evaporated);
        e.evaporated_mass_kg = SimState::value(s.evaporated_mass);
        (e.outflow_j, e.outflow_mass_kg) = self.outflow(gpu);
        e.enthalpy_change_j = stored;
        let scale = e
            .absorbed_j
            .abs()
            .max(e.boundary_j.abs())
            .max(stored.abs())
            .max(1e-300);
        e.balance_rel_error =
            (e.absorbed_j + e.boundary_j - stored - e.evaporated_j - e.outflow_j).abs() / scale;
        a.max_temperature_now = now;
        a.peak_temperature = (s.peak_temperature as f64).max(now);
        a
    }

    /// What left the domain with the flow (flag OUTFLOW): its enthalpy over its start (J) and
    /// its mass (kg), summed on the CPU (removed particles keep their state where they left).
    fn outflow(&self, gpu: &Gpu) -> (f64, f64) {
        if self.flow.is_none() {
            return (0.0, 0.0);
        }
        let n = self.state.n as u64;
        let info: Vec<u32> = buffer::read(gpu, &self.state.info, 0, n);
        let out: Vec<usize> = (0..info.len())
            .filter(|&i| info[i] & flags::OUTFLOW != 0)
            .collect();
        if out.is_empty() {
            return (0.0, 0.0);
        }
        let pos: Vec<[f32; 4]> = buffer::read(gpu, &self.state.pos, 0, n);
        let h: Vec<[f32; 2]> = buffer::read(gpu, &self.state.enthalpy, 0, n);
        let h0: Vec<f32> = buffer::read(gpu, &self.state.enthalpy0, 0, n);
        out.iter().fold((0.0, 0.0), |(e, m), &i| {
            let mass = pos[i][3] as f64;
            (e + mass * (h[i][0] as f64 - h0[i] as f64), m + mass)
        })
    }

    /// Energy each body has given to the rest through its fixed temperature so far (J); zero
    /// for bodies without one.
    pub fn boundary_by_body(&self, gpu: &Gpu) -> Vec<f64> {
        let n = self.state.n as u64;
        let ex: Vec<[f32; 2]> = buffer::read(gpu, &self.state.exchange, 0, n);
        let info: Vec<u32> = buffer::read(gpu, &self.state.info, 0, n);
        let mut out = vec![0.0; self.case.bodies.len()];
        for (e, inf) in ex.iter().zip(&info) {
            if inf & flags::FIXED != 0 {
                let b = (inf >> flags::BODY_SHIFT & 0xff) as usize;
                out[b] += e[0] as f64 - e[1] as f64;
            }
        }
        out
    }
}
