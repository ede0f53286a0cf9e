//! Weakly compressible SPH for the melt (and vapour) on the GPU: predictor-corrector steps,
//! the time step reduced on the GPU, steps recorded in batches that halt themselves when the
//! neighbour lists need a rebuild or the clock reaches its target.

use super::gpu_types::{flow_params, FlowParams};
use crate::case::{spec::DensityMethod, Case};
use crate::gpu::{buffer, buffer::Staging, Bindings, Gpu, Kernel, Recorder, Res, Timer};
use crate::heat::{gpu_types::SimState, HeatSolver, ParticleState};
use crate::neighbours::{list::PairBindings, Neighbours};
use std::rc::Rc;

/// Flag words (shaders/shared/flow.wgsl).
const FLAG_PENDING: usize = 0;
const FLAG_ERROR: usize = 2;
const FLAG_PARTICLE: usize = 3;
const FLAG_TARGET: usize = 4;

struct Kernels {
    gate: Rc<Kernel>,
    eos: Rc<Kernel>,
    density: Rc<Kernel>,
    forces: Rc<Kernel>,
    dt: Rc<Kernel>,
    clock: Rc<Kernel>,
    predict: Rc<Kernel>,
    correct: Rc<Kernel>,
    phase: Rc<Kernel>,
    wall: Rc<Kernel>,
    near: Rc<Kernel>,
}

struct Bound {
    gate: Bindings,
    eos: Bindings,
    dt: Bindings,
    clock: Bindings,
    predict: Bindings,
    correct: Bindings,
    phase: Bindings,
    density: PairBindings,
    forces: PairBindings,
    wall: PairBindings,
    near: PairBindings,
}

/// Why a batch of flow steps ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BatchEnd {
    /// the clock reached the target time
    Target,
    /// the neighbour lists must be rebuilt before the next step
    Rebuild,
    /// the batch's steps ran out
    Steps,
}

/// A numerical failure found on the GPU: the code (1: not a number, 2: left the domain) and
/// the particle's index in the input order.
#[derive(Debug, Clone, Copy)]
pub struct FlowFault {
    pub code: u32,
    pub particle: u32,
}

pub struct FlowSolver {
    n: u32,
    pub params: FlowParams,
    params_buf: wgpu::Buffer,
    pub flags: wgpu::Buffer,
    pub pc: wgpu::Buffer,
    pub acc: wgpu::Buffer,
    acc0: wgpu::Buffer,
    vel0: wgpu::Buffer,
    pos0: wgpu::Buffer,
    pos_build: wgpu::Buffer,
    summation: bool,
    k: Kernels,
    b: Option<Bound>,
    staging: Staging,
    /// steps per submission, adapted to the last step size
    batch: u32,
}

const SIM_BYTES: u64 = std::mem::size_of::<SimState>() as u64;

impl FlowSolver {
    pub fn new(gpu: &Gpu, case: &Case, n: u32) -> FlowSolver {
        let params = flow_params(case);
        let v4 = |label: &str| buffer::storage_zeroed(gpu, label, n as u64 * 16);
        FlowSolver {
            n,
            params,
            params_buf: buffer::uniform(gpu, "flow params", &params),
            flags: buffer::storage_zeroed(gpu, "flow flags", 32),
            pc: buffer::storage_zeroed(gpu, "pressure, sound speed", n as u64 * 8),
            acc: v4("acc"),
            acc0: v4("acc0"),
            vel0: v4("vel0"),
            pos0: v4("pos0"),
            pos_build: v4("pos at build"),
            summation: case.spec.flow.density == DensityMethod::Summation,
            k: Kernels {
                gate: gpu.kernel("flow_gate", &[]),
                eos: gpu.kernel("flow_eos", &[]),
                density: gpu.kernel("flow_density", &[]),
                forces: gpu.kernel("flow_forces", &[]),
                dt: gpu.kernel("flow_dt", &[]),
                clock: gpu.kernel("flow_clock", &[]),
                predict: gpu.kernel("flow_predict", &[]),
                correct: gpu.kernel("flow_correct", &[]),
                phase: gpu.kernel("phase", &[]),
                wall: gpu.kernel("flow_wall_pressure", &[]),
                near: gpu.kernel("flow_near", &[]),
            },
            b: None,
            staging: Staging::new(gpu, 32 + SIM_BYTES),
            batch: 4,
        }
    }

    fn pool<'a>(
        &'a self,
        st: &'a ParticleState,
        nb: &'a Neighbours,
        heat: &'a HeatSolver,
    ) -> Vec<(&'static str, Res<'a>)> {
        vec![
            ("params", (&nb.params_buf).into()),
            ("nbr_offset", (&nb.list.offsets).into()),
            ("flow", (&self.params_buf).into()),
            ("flow_flags", (&self.flags).into()),
            ("materials", (&heat.materials).into()),
            ("material_rows", (&heat.material_rows).into()),
            ("sim", (&heat.sim).into()),
            ("partials", (&heat.partials).into()),
            ("pos", (&st.pos).into()),
            ("vel", (&st.vel).into()),
            ("info", (&st.info).into()),
            ("thermal", (&st.thermal).into()),
            ("enthalpy", (&st.enthalpy).into()),
            ("id", (&st.id).into()),
            ("pc", (&self.pc).into()),
            ("acc", (&self.acc).into()),
            ("acc0", (&self.acc0).into()),
            ("vel0", (&self.vel0).into()),
            ("pos0", (&self.pos0).into()),
            ("pos_build", (&self.pos_build).into()),
        ]
    }

    fn refresh(&mut self, gpu: &Gpu, st: &ParticleState, nb: &Neighbours, heat: &HeatSolver) {
        if let Some(b) = &self.b {
            if !b.forces.is_stale(&nb.list) {
                return;
            }
        }
        let pool = self.pool(st, nb, heat);
        let one = |k: &Kernel| k.bind(gpu, &pool);
        let b = Bound {
            gate: one(&self.k.gate),
            eos: one(&self.k.eos),
            dt: one(&self.k.dt),
            clock: one(&self.k.clock),
            predict: one(&self.k.predict),
            correct: one(&self.k.correct),
            phase: one(&self.k.phase),
            density: nb.list.bind_pairs(gpu, &self.k.density, &pool),
            forces: nb.list.bind_pairs(gpu, &self.k.forces, &pool),
            wall: nb.list.bind_pairs(gpu, &self.k.wall, &pool),
            near: nb.list.bind_pairs(gpu, &self.k.near, &pool),
        };
        self.b = Some(b);
    }

    /// Marks which particles move (from their enthalpies), at the start of a run.
    pub fn init_phases(
        &mut self,
        gpu: &Gpu,
        st: &ParticleState,
        nb: &Neighbours,
        heat: &HeatSolver,
    ) {
        self.refresh(gpu, st, nb, heat);
        let mut rec = Recorder::new(gpu, None);
        rec.dispatch(&self.k.phase, &self.b.as_ref().unwrap().phase, self.n);
        rec.submit();
        self.mark_near(gpu, st, nb, heat);
    }

    /// Marks the solid particles next to moving ones; after rebuilds and phase changes.
    pub fn mark_near(&mut self, gpu: &Gpu, st: &ParticleState, nb: &Neighbours, heat: &HeatSolver) {
        self.refresh(gpu, st, nb, heat);
        let mut rec = Recorder::new(gpu, None);
        self.b.as_ref().unwrap().near.record(&mut rec, &self.k.near);
        rec.submit();
    }

    /// After a neighbour rebuild: positions are the new reference for the skin test; flags
    /// clear.
    pub fn after_rebuild(
        &mut self,
        gpu: &Gpu,
        st: &ParticleState,
        nb: &Neighbours,
        heat: &HeatSolver,
    ) {
        self.refresh(gpu, st, nb, heat);
        let mut rec = Recorder::new(gpu, None);
        rec.copy(&st.pos, &self.pos_build, self.n as u64 * 16);
        rec.clear(&self.flags);
        self.b.as_ref().unwrap().near.record(&mut rec, &self.k.near);
        rec.submit();
    }

    fn record_rates(&self, rec: &mut Recorder) {
        let b = self.b.as_ref().unwrap();
        if self.summation {
            b.density.record(rec, &self.k.density);
        }
        rec.dispatch(&self.k.eos, &b.eos, self.n);
        b.wall.record(rec, &self.k.wall);
        b.forces.record(rec, &self.k.forces);
    }

    fn record_step(&self, rec: &mut Recorder) {
        let b = self.b.as_ref().unwrap();
        rec.dispatch_groups(&self.k.gate, &b.gate, (1, 1, 1));
        self.record_rates(rec);
        rec.dispatch_reduce(&self.k.dt, &b.dt, self.n);
        rec.dispatch_groups(&self.k.clock, &b.clock, (1, 1, 1));
        rec.dispatch(&self.k.predict, &b.predict, self.n);
        self.record_rates(rec);
        rec.dispatch(&self.k.correct, &b.correct, self.n);
    }

    /// Runs flow steps until the clock reaches `target` (s) or the lists need a rebuild, at most
    /// `max_steps`. Returns why it stopped and the clock state; a fault is an error of the run.
    #[allow(clippy::too_many_arguments)]
    pub fn run(
        &mut self,
        gpu: &Gpu,
        st: &ParticleState,
        nb: &Neighbours,
        heat: &HeatSolver,
        target: f64,
        max_steps: u32,
        timer: Option<&Timer>,
    ) -> Result<(BatchEnd, SimState), FlowFault> {
        self.refresh(gpu, st, nb, heat);
        gpu.queue.write_buffer(
            &heat.sim,
            crate::heat::gpu_types::TARGET_TIME_OFFSET,
            bytemuck::bytes_of(&(target as f32)),
        );
        // Clear the halt and target flags; a pending rebuild was handled by the caller.
        gpu.queue
            .write_buffer(&self.flags, 0, bytemuck::cast_slice(&[0u32; 8]));
        let steps = self.batch.min(max_steps).max(1);
        let mut rec = Recorder::new(gpu, timer);
        for _ in 0..steps {
            self.record_step(&mut rec);
        }
        rec.copy_range(&self.flags, 0, self.staging.buffer(), 0, 32);
        rec.copy_range(&heat.sim, 0, self.staging.buffer(), 32, SIM_BYTES);
        rec.submit();
        let words: Vec<u32> = self.staging.read(gpu, 32 + SIM_BYTES);
        let flags = &words[..8];
        let sim: SimState = *bytemuck::from_bytes(bytemuck::cast_slice(&words[8..]));
        if flags[FLAG_ERROR] != 0 {
            return Err(FlowFault {
                code: flags[FLAG_ERROR],
                particle: flags[FLAG_PARTICLE].saturating_sub(1),
            });
        }
        // Aim the next batch at the target with the current step size, within [1, 64].
        if sim.dt_flow > 0.0 {
            let left = ((target - sim.time as f64) / sim.dt_flow as f64).ceil();
            self.batch = left.clamp(1.0, 64.0) as u32;
        }
        let end = if flags[FLAG_TARGET] != 0 {
            BatchEnd::Target
        } else if flags[FLAG_PENDING] != 0 {
            BatchEnd::Rebuild
        } else {
            BatchEnd::Steps
        };
        Ok((end, sim))
    }
}
