//! A readback of every particle, in the input order, for outputs and tests.

use super::flags;
use super::ParticleState;
use crate::case::Case;
use crate::gpu::{buffer, Gpu};

#[derive(Debug, Clone, Default)]
pub struct Snapshot {
    /// absolute position (m)
    pub pos: Vec<[f64; 3]>,
    pub mass: Vec<f64>,
    pub velocity: Vec<[f64; 3]>,
    pub density: Vec<f64>,
    pub temperature: Vec<f64>,
    pub liquid_fraction: Vec<f64>,
    /// highest temperature reached (K)
    pub peak: Vec<f64>,
    /// highest specific enthalpy reached (J/kg)
    pub peak_enthalpy: Vec<f64>,
    pub enthalpy: Vec<f64>,
    pub info: Vec<u32>,
    /// pressure (Pa), where the melt flows
    pub pressure: Vec<f64>,
}

impl Snapshot {
    /// `pc`: the flow solver's (pressure, sound speed) per particle, if the melt flows.
    pub fn read(gpu: &Gpu, case: &Case, st: &ParticleState, pc: Option<&wgpu::Buffer>) -> Snapshot {
        let n = st.n as u64;
        let id: Vec<u32> = buffer::read(gpu, &st.id, 0, n);
        let pos: Vec<[f32; 4]> = buffer::read(gpu, &st.pos, 0, n);
        let vel: Vec<[f32; 4]> = buffer::read(gpu, &st.vel, 0, n);
        let th: Vec<[f32; 4]> = buffer::read(gpu, &st.thermal, 0, n);
        let peak: Vec<f32> = buffer::read(gpu, &st.peak, 0, n);
        let h: Vec<[f32; 2]> = buffer::read(gpu, &st.enthalpy, 0, n);
        let info: Vec<u32> = buffer::read(gpu, &st.info, 0, n);
        let pc: Option<Vec<[f32; 2]>> = pc.map(|b| buffer::read(gpu, b, 0, n));
        let o = case.domain_min;
        let len = case.domain_length();
        let mut s = Snapshot {
            pos: vec![[0.0; 3]; n as usize],
            mass: vec![0.0; n as usize],
            velocity: vec![[0.0; 3]; n as usize],
            density: vec![0.0; n as usize],
            temperature: vec![0.0; n as usize],
            liquid_fraction: vec![0.0; n as usize],
            peak: vec![0.0; n as usize],
            peak_enthalpy: vec![0.0; n as usize],
            enthalpy: vec![0.0; n as usize],
            info: vec![0; n as usize],
            pressure: vec![case.spec.physics.ambient_pressure; n as usize],
        };
        for (slot, &i) in id.iter().enumerate() {
            let i = i as usize;
            let p = pos[slot];
            // On a periodic axis a moving particle wraps at the next cell sort
            // (cells_count.wgsl): until then it may lie up to a skin outside the domain.
            s.pos[i] = [0, 1, 2].map(|a| {
                let mut x = p[a] as f64;
                if case.periodic[a] {
                    x = x.rem_euclid(len[a]);
                }
                x + o[a]
            });
            s.mass[i] = p[3] as f64;
            let v = vel[slot];
            s.velocity[i] = [v[0] as f64, v[1] as f64, v[2] as f64];
            s.density[i] = v[3] as f64;
            s.temperature[i] = th[slot][0] as f64;
            s.liquid_fraction[i] = th[slot][3] as f64;
            let m = &case.materials[(info[slot] >> flags::MATERIAL_SHIFT & 0xff) as usize];
            s.peak_enthalpy[i] = peak[slot] as f64;
            s.peak[i] = m.temperature(peak[slot] as f64);
            s.enthalpy[i] = h[slot][0] as f64;
            s.info[i] = info[slot];
            if let Some(pc) = &pc {
                s.pressure[i] = pc[slot][0] as f64;
            }
        }
        s
    }

    pub fn len(&self) -> usize {
        self.pos.len()
    }
    pub fn is_empty(&self) -> bool {
        self.pos.is_empty()
    }
    pub fn has(&self, i: usize, flag: u32) -> bool {
        self.info[i] & flag != 0
    }
    pub fn mobile(&self, i: usize) -> bool {
        self.has(i, flags::MOBILE)
    }
    pub fn removed(&self, i: usize) -> bool {
        self.has(i, flags::REMOVED)
    }
    pub fn fused(&self, i: usize) -> bool {
        self.has(i, flags::FUSED)
    }
    /// The refinement level of the particle's body (smoothing length h / 2^level).
    pub fn level(&self, i: usize) -> u32 {
        self.info[i] >> flags::LEVEL_SHIFT & 7
    }
    pub fn material(&self, i: usize) -> usize {
        (self.info[i] >> flags::MATERIAL_SHIFT & 0xff) as usize
    }
    pub fn body(&self, i: usize) -> usize {
        (self.info[i] >> flags::BODY_SHIFT & 0xff) as usize
    }
}
