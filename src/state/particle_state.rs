//! Per-particle GPU arrays shared by the solvers and the outputs.

use super::ParticleSet;
use crate::case::Case;
use crate::gpu::Gpu;
use crate::sizes;

pub struct ParticleState {
    pub n: u32,
    /// xyz (m, domain-relative), w = mass (kg)
    pub pos: wgpu::Buffer,
    /// xyz velocity (m/s), w = density (kg/m^3)
    pub vel: wgpu::Buffer,
    /// x: specific enthalpy H (J/kg), y: H at the start of the heat step
    pub enthalpy: wgpu::Buffer,
    /// initial H (J/kg), for the energy audit
    pub enthalpy0: wgpu::Buffer,
    /// flags | body << 8 | material << 16
    pub info: wgpu::Buffer,
    /// x: T (K), y: dH/dT (J/(kg K)), z: conductivity (W/(m K)), w: liquid fraction
    pub thermal: wgpu::Buffer,
    /// highest specific enthalpy reached (J/kg): peak temperature and peak liquid fraction
    pub peak: wgpu::Buffer,
    /// fixed particles: energy given to free neighbours so far (J, Kahan pair)
    pub exchange: wgpu::Buffer,
    /// index in the input order, so outputs can undo the cell sort
    pub id: wgpu::Buffer,
    /// the liquid's reference density (kg/m^3), following its thermal state (flow_eos.wgsl)
    pub rho_ref: wgpu::Buffer,
    /// conducted enthalpy change (less the beam's deposit) of the last heat step and of the one
    /// before (J/kg): BDF2's history and the time-error estimates (heat_error.wgsl); a fixed
    /// particle keeps its last step's exchange (J) in x
    pub dh_prev: wgpu::Buffer,
    /// free-surface correction tensor per particle, (Axx, Ayy, Azz, Axy) here and (Axz, Ayz)
    /// in `corr_cross` (not kept in cell order: recomputed after every sort)
    pub corr: wgpu::Buffer,
    pub corr_cross: wgpu::Buffer,
}

impl ParticleState {
    /// Every particle array by the name the WGSL stages give it: what their bindings are
    /// looked up in (with the neighbours' and the solvers' own).
    pub fn resources(&self) -> Vec<(&'static str, crate::gpu::Res<'_>)> {
        vec![
            ("pos", (&self.pos).into()),
            ("vel", (&self.vel).into()),
            ("enthalpy", (&self.enthalpy).into()),
            ("enthalpy0", (&self.enthalpy0).into()),
            ("info", (&self.info).into()),
            ("thermal", (&self.thermal).into()),
            ("peak", (&self.peak).into()),
            ("exchange", (&self.exchange).into()),
            ("id", (&self.id).into()),
            ("rho_ref", (&self.rho_ref).into()),
            ("dh_prev", (&self.dh_prev).into()),
            ("corr", (&self.corr).into()),
            ("corr_cross", (&self.corr_cross).into()),
        ]
    }

    pub fn upload(gpu: &Gpu, case: &Case, set: &ParticleSet) -> ParticleState {
        let n = set.len() as u32;
        let material =
            |info: u32| &case.materials[(info >> super::flags::MATERIAL_SHIFT & 0xff) as usize];
        let h: Vec<[f32; 2]> = set
            .info
            .iter()
            .zip(&set.temperature)
            .map(|(&info, &t)| {
                let h = material(info).enthalpy(t as f64) as f32;
                [h, h]
            })
            .collect();
        let h0: Vec<f32> = h.iter().map(|v| v[0]).collect();
        // The heat kernels refine dH/dT and the conductivity; T and the liquid fraction matter
        // from the start (phases, the equation of state).
        let thermal: Vec<[f32; 4]> = set
            .info
            .iter()
            .zip(&h0)
            .zip(&set.temperature)
            .map(|((&info, &h), &t)| [t, 1.0, 1.0, material(info).liquid_fraction(h as f64) as f32])
            .collect();
        // The liquid's reference density starts where the initial state puts it.
        let rho_ref: Vec<f32> = set
            .info
            .iter()
            .zip(&thermal)
            .map(|(&info, th)| material(info).reference_density(th[0] as f64, th[3] as f64) as f32)
            .collect();
        let ids: Vec<u32> = (0..n).collect();
        ParticleState {
            n,
            pos: sizes::POS.init(gpu, &set.pos),
            vel: sizes::VEL.init(gpu, &set.vel),
            enthalpy: sizes::ENTHALPY.init(gpu, &h),
            enthalpy0: sizes::ENTHALPY0.init(gpu, &h0),
            info: sizes::INFO.init(gpu, &set.info),
            thermal: sizes::THERMAL.init(gpu, &thermal),
            peak: sizes::PEAK.init(gpu, &h0),
            exchange: sizes::EXCHANGE.zeroed(gpu, n as u64),
            id: sizes::ID.init(gpu, &ids),
            rho_ref: sizes::RHO_REF.init(gpu, &rho_ref),
            dh_prev: sizes::DH_PREV.zeroed(gpu, n as u64),
            corr: sizes::CORR.zeroed(gpu, n as u64),
            corr_cross: sizes::CORR_CROSS.zeroed(gpu, n as u64),
        }
    }

    /// The arrays the cell sort keeps in cell order, with their 32-bit words per particle.
    /// The arrays that carry a run from step to step, by name (what a checkpoint holds; the
    /// surface correction is recomputed from them).
    pub fn persistent(&self) -> Vec<(&'static str, &wgpu::Buffer)> {
        vec![
            ("pos", &self.pos),
            ("vel", &self.vel),
            ("enthalpy", &self.enthalpy),
            ("enthalpy0", &self.enthalpy0),
            ("info", &self.info),
            ("thermal", &self.thermal),
            ("peak", &self.peak),
            ("exchange", &self.exchange),
            ("rho_ref", &self.rho_ref),
            ("dh_prev", &self.dh_prev),
            ("id", &self.id),
        ]
    }

    pub fn reordered(&self) -> Vec<(&wgpu::Buffer, u32)> {
        vec![
            (&self.pos, 4),
            (&self.vel, 4),
            (&self.enthalpy, 2),
            (&self.enthalpy0, 1),
            (&self.info, 1),
            (&self.thermal, 4),
            (&self.peak, 1),
            (&self.exchange, 2),
            (&self.rho_ref, 1),
            (&self.dh_prev, 2),
            (&self.id, 1),
        ]
    }
}
