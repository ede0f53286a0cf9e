//! Weakly compressible SPH for the melt (and vapour) on the GPU: predictor-corrector steps,
//! the time step reduced on the GPU, steps recorded in batches that halt themselves when the
//! neighbour lists need a rebuild or the clock reaches its target.
//!
//! Only the moving particles, and the solids next to them, take part: index lists of both are
//! compacted on the GPU after every neighbour rebuild and phase change, and every flow kernel
//! runs over them, so a weld whose melt pool is a few thousand particles of millions pays for
//! the melt pool (solver/compaction.rs).

use super::batch::{BatchEnd, BatchPlan};
use super::gpu_types::{flow_params, FlowParams};
use super::stages::{self, At, Stage, Twice};
use super::wall_list::WallList;
use crate::case::{spec::DensityMethod, spec::Integrator, Case};
use crate::gpu::scan::{Scan, ScanKernels};
use crate::gpu::{buffer, buffer::Staging, Bindings, Gpu, Kernel, Recorder, Res, Timer};
use crate::heat::HeatSolver;
use crate::neighbours::list::PairBindings;
use crate::neighbours::Neighbours;
use crate::sizes;
use crate::state::{ParticleState, SimState};
use std::rc::Rc;

mod compaction;

/// What a flow call reads of the rest of the simulation: the particles, their neighbour lists
/// and the heat solver's materials, clock and shared resources.
#[derive(Clone, Copy)]
pub struct FlowInputs<'a> {
    pub gpu: &'a Gpu,
    pub st: &'a ParticleState,
    pub nb: &'a Neighbours,
    pub heat: &'a HeatSolver,
}

impl<'a> FlowInputs<'a> {
    pub fn new(
        gpu: &'a Gpu,
        st: &'a ParticleState,
        nb: &'a Neighbours,
        heat: &'a HeatSolver,
    ) -> Self {
        FlowInputs { gpu, st, nb, heat }
    }
}

/// Flag words (shaders/shared/flow.wgsl).
use crate::shared_constants::flow_flags;
const FLAG_PENDING: usize = flow_flags::PENDING as usize;
const FLAG_ERROR: usize = flow_flags::ERROR as usize;
const FLAG_PARTICLE: usize = flow_flags::PARTICLE as usize;
const FLAG_TARGET: usize = flow_flags::TARGET as usize;
const FLAG_OUTFLOWS: usize = flow_flags::OUTFLOWS as usize;
const FLAG_PEAK_SPEED: usize = flow_flags::PEAK_SPEED as usize;

struct Kernels {
    eos: Twice,
    density: Twice,
    forces: Twice,
    /// the wall pressure over the whole neighbour list, and over the wall list
    wall: Twice,
    wall_compact: Twice,
    /// surface normals and their smoothing, with surface tension only
    normal: Option<NormalKernels>,
    dt: Rc<Kernel>,
    clock: Rc<Kernel>,
    predict: Rc<Kernel>,
    correct: Rc<Kernel>,
    phase: Rc<Kernel>,
    near: Rc<Kernel>,
    mark: Rc<Kernel>,
    scatter: Rc<Kernel>,
}

/// The surface normals' two passes: the kernel-sum gradient (flow_normal.wgsl), then its
/// direction smoothed over the neighbours (flow_normal_smooth.wgsl).
struct NormalKernels {
    raw: Twice,
    smooth: Twice,
}

/// Bindings that follow the particle arrays and the neighbour list.
struct Bound {
    eos: [Bindings; 2],
    dt: Bindings,
    clock: Bindings,
    predict: Bindings,
    correct: Bindings,
    phase: Bindings,
    mark: Bindings,
    scatter: Bindings,
    near: PairBindings,
}

/// Bindings of the pair kernels over the index lists, remade at every compaction.
struct SubsetBound {
    density: [PairBindings; 2],
    forces: [PairBindings; 2],
    wall: [PairBindings; 2],
    /// the two normal passes, as `NormalKernels`
    normal: Option<[[PairBindings; 2]; 2]>,
}

/// A numerical failure found on the GPU (a value not a finite number): the particle's index
/// in the input order.
#[derive(Debug, Clone, Copy)]
pub struct FlowFault {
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
    /// the no-slip velocity solids present to the laminar viscous term (model "metal")
    wall_vel: wgpu::Buffer,
    /// surface normal and surface tension of the moving particles (model "metal")
    normal: wgpu::Buffer,
    normal_raw: wgpu::Buffer,
    mark_mobile: wgpu::Buffer,
    mark_wall: wgpu::Buffer,
    mobile_idx: wgpu::Buffer,
    wall_idx: wgpu::Buffer,
    wall_list: WallList,
    scan_kernels: ScanKernels,
    scans: [Scan; 2],
    /// moving particles, and solids next to them
    pub mobile: u32,
    pub walls: u32,
    summation: bool,
    /// `[flow] integrator = "verlet"`: the rates of a step's end carry to the next step
    verlet: bool,
    k: Kernels,
    b: Option<Bound>,
    sb: Option<SubsetBound>,
    staging: Staging,
    /// steps per submission (batch.rs)
    batch: BatchPlan,
    /// particles that left the domain in the last batch (removed, booked as outflow, dropped
    /// from the index lists by `run`)
    pub outflows: u32,
    /// the largest speed of a moving particle at the start of a step of the last batch (m/s)
    pub peak_speed: f32,
}

const SIM_BYTES: u64 = std::mem::size_of::<SimState>() as u64;

impl FlowSolver {
    pub fn new(gpu: &Gpu, case: &Case, n: u32) -> FlowSolver {
        let params = flow_params(case);
        // The physics a scene runs: model "metal" adds the laminar viscous term and the
        // capillary force; "seed" allocates and dispatches neither.
        let melt = case.spec.flow.physical_melt();
        let verlet = case.spec.flow.integrator == Integrator::Verlet;
        let switch = |on: bool| if on { 1.0 } else { 0.0 };
        // The wall pressure's physics, for both its index-list variants.
        let wall_physics = [("VISCOUS", switch(melt)), ("WETTING", switch(melt))];
        let per_particle = |a: &sizes::Array| a.zeroed(gpu, n as u64);
        let melt_array = |a: &sizes::Array| a.zeroed(gpu, if melt { n as u64 } else { 1 });
        let mark_mobile = per_particle(&sizes::MARK_MOBILE);
        let mark_wall = per_particle(&sizes::MARK_WALL);
        let scan_kernels = ScanKernels::new(gpu);
        let scans = [
            Scan::new(gpu, &scan_kernels, &mark_mobile, n + 1),
            Scan::new(gpu, &scan_kernels, &mark_wall, n + 1),
        ];
        FlowSolver {
            n,
            params,
            params_buf: buffer::uniform(gpu, "flow params", &params),
            flags: buffer::storage_zeroed(gpu, "flow flags", 32),
            pc: per_particle(&sizes::PRESSURE),
            acc: per_particle(&sizes::ACC),
            acc0: per_particle(&sizes::ACC0),
            vel0: per_particle(&sizes::VEL0),
            pos0: per_particle(&sizes::POS0),
            pos_build: per_particle(&sizes::POS_BUILD),
            wall_vel: melt_array(&sizes::WALL_VEL),
            normal: melt_array(&sizes::NORMAL),
            normal_raw: melt_array(&sizes::NORMAL_RAW),
            mark_mobile,
            mark_wall,
            mobile_idx: per_particle(&sizes::MOBILE_IDX),
            wall_idx: per_particle(&sizes::WALL_IDX),
            wall_list: WallList::new(gpu, &scan_kernels, n),
            scan_kernels,
            scans,
            mobile: 0,
            walls: 0,
            summation: case.spec.flow.density == DensityMethod::Summation,
            verlet,
            k: Kernels {
                eos: Twice::new(gpu, "flow_eos"),
                density: Twice::new(gpu, "flow_density"),
                forces: Twice::with(
                    gpu,
                    "flow_forces",
                    &[("VISCOUS", switch(melt)), ("CAPILLARY", switch(melt))],
                ),
                wall: Twice::with(gpu, "flow_wall_pressure", &wall_physics),
                wall_compact: Twice::with(
                    gpu,
                    "flow_wall_pressure",
                    &[wall_physics[0], wall_physics[1], ("COMPACT", 1.0)],
                ),
                normal: melt.then(|| NormalKernels {
                    raw: Twice::new(gpu, "flow_normal"),
                    smooth: Twice::new(gpu, "flow_normal_smooth"),
                }),
                dt: gpu.kernel("flow_dt", &[]),
                clock: gpu.kernel("flow_clock", &[]),
                predict: gpu.kernel("flow_predict", &[("VERLET", switch(verlet))]),
                correct: gpu.kernel("flow_correct", &[("VERLET", switch(verlet))]),
                phase: gpu.kernel("phase", &[]),
                near: gpu.kernel("flow_near", &[]),
                mark: gpu.kernel("flow_mark", &[]),
                scatter: gpu.kernel("flow_scatter", &[]),
            },
            b: None,
            sb: None,
            staging: Staging::new(gpu, 32 + SIM_BYTES),
            batch: BatchPlan::default(),
            outflows: 0,
            peak_speed: 0.0,
        }
    }

    fn pool<'a>(&'a self, inp: FlowInputs<'a>) -> Vec<(&'static str, Res<'a>)> {
        let mut pool = inp.heat.common_pool(inp.st, inp.nb);
        pool.extend([
            ("flow", (&self.params_buf).into()),
            ("flow_flags", (&self.flags).into()),
            ("pc", (&self.pc).into()),
            ("acc", (&self.acc).into()),
            ("acc0", (&self.acc0).into()),
            ("vel0", (&self.vel0).into()),
            ("pos0", (&self.pos0).into()),
            ("pos_build", (&self.pos_build).into()),
            ("wall_vel", (&self.wall_vel).into()),
            ("normal", (&self.normal).into()),
            ("normal_raw", (&self.normal_raw).into()),
            ("mark_mobile", (&self.mark_mobile).into()),
            ("mark_wall", (&self.mark_wall).into()),
            ("mobile_idx", (&self.mobile_idx).into()),
            ("wall_idx", (&self.wall_idx).into()),
        ]);
        pool.extend(self.wall_list.resources());
        pool
    }

    fn refresh(&mut self, inp: FlowInputs) {
        let (gpu, nb) = (inp.gpu, inp.nb);
        if let Some(b) = &self.b {
            if !b.near.is_stale(&nb.list) {
                return;
            }
        }
        let pool = self.pool(inp);
        let one = |k: &Kernel| k.bind(gpu, &pool);
        let b = Bound {
            eos: [
                one(self.k.eos.at(At::Start)),
                one(self.k.eos.at(At::Predicted)),
            ],
            dt: one(&self.k.dt),
            clock: one(&self.k.clock),
            predict: one(&self.k.predict),
            correct: one(&self.k.correct),
            phase: one(&self.k.phase),
            mark: one(&self.k.mark),
            scatter: one(&self.k.scatter),
            near: nb.list.bind_pairs(gpu, &self.k.near, &pool),
        };
        self.b = Some(b);
        self.sb = None;
    }

    /// One flow step. Heun evaluates the rates at the step's start; Verlet only at a batch's
    /// `first` step (the state may have changed since: a heat step, a rebuild's reordering),
    /// later steps reuse the rates the last corrector evaluation left in `acc`.
    /// By continuity the predictor and the corrector leave the pressures at the states they
    /// make, so only a batch's first step runs the equation of state of its own.
    fn record_step(&self, rec: &mut Recorder, first: bool) {
        if first || !self.verlet {
            if first || self.summation {
                self.run_stages(rec, stages::RATES);
            } else {
                self.run_stages(rec, stages::RATES_AFTER_CORRECT);
            }
        }
        self.run_stages(rec, stages::ADVANCE);
    }

    /// Records `list`, each stage under its name (the profile's rows).
    fn run_stages(&self, rec: &mut Recorder, list: &[Stage]) {
        crate::gpu::stages::run(rec, list, |rec, s| self.record(rec, s));
    }

    /// One stage: its kernel, bindings and dispatch size; nothing for a stage the scene does
    /// not run.
    fn record(&self, rec: &mut Recorder, stage: Stage) {
        let (k, b, n, m) = (&self.k, self.b.as_ref().unwrap(), self.n, self.mobile);
        let sb = || self.sb.as_ref().unwrap();
        let half = |at: At| (at == At::Predicted) as usize;
        match stage {
            Stage::Density(at) if self.summation => {
                sb().density[half(at)].record(rec, k.density.at(at))
            }
            Stage::Density(_) => {}
            // By continuity flow_predict.wgsl evaluates the predicted state's pressures.
            Stage::Eos(At::Predicted) if !self.summation => {}
            Stage::Eos(at) => rec.dispatch(k.eos.at(at), &b.eos[half(at)], m),
            Stage::WallPressure(at) => sb().wall[half(at)].record(rec, self.wall_kernels().at(at)),
            Stage::Normal(at) => {
                if let (Some(t), Some(nb)) = (&k.normal, &sb().normal) {
                    nb[0][half(at)].record(rec, t.raw.at(at));
                }
            }
            Stage::NormalSmooth(at) => {
                if let (Some(t), Some(nb)) = (&k.normal, &sb().normal) {
                    nb[1][half(at)].record(rec, t.smooth.at(at));
                }
            }
            Stage::Forces(at) => sb().forces[half(at)].record(rec, k.forces.at(at)),
            Stage::Dt => rec.dispatch_reduce(&k.dt, &b.dt, m),
            Stage::Clock => rec.dispatch_groups(&k.clock, &b.clock, (1, 1, 1)),
            Stage::Predict => rec.dispatch(&k.predict, &b.predict, m),
            Stage::Correct => rec.dispatch(&k.correct, &b.correct, m),
            Stage::Phase => rec.dispatch(&k.phase, &b.phase, n),
            Stage::NearLiquid => b.near.record(rec, &k.near),
            Stage::Mark => {
                rec.clear(&self.mark_mobile);
                rec.clear(&self.mark_wall);
                rec.dispatch(&k.mark, &b.mark, n);
            }
            Stage::Scan => {
                for s in &self.scans {
                    s.record(rec, &self.scan_kernels);
                }
            }
            Stage::Scatter => rec.dispatch(&k.scatter, &b.scatter, n),
        }
    }

    /// Runs flow steps until the clock reaches `target` (s) or the lists need a rebuild, at most
    /// `max_steps`. Returns why it stopped and the clock state; a fault is an error of the run.
    pub fn run(
        &mut self,
        inp: FlowInputs,
        target: f64,
        max_steps: u32,
        timer: Option<&Timer>,
    ) -> Result<(BatchEnd, SimState), FlowFault> {
        let (gpu, heat) = (inp.gpu, inp.heat);
        self.refresh(inp);
        if self.sb.is_none() {
            let walls = self.wall_indices(inp);
            self.bind_subsets(inp, &walls);
        }
        gpu.queue.write_buffer(
            &heat.sim,
            crate::state::clock::TARGET_TIME_OFFSET,
            bytemuck::bytes_of(&(target as f32)),
        );
        // Clear the halt and target flags; a pending rebuild was handled by the caller.
        gpu.queue
            .write_buffer(&self.flags, 0, bytemuck::cast_slice(&[0u32; 8]));
        let steps = self.batch.steps.min(max_steps).max(1);
        let mut rec = Recorder::new(gpu, timer);
        for s in 0..steps {
            self.record_step(&mut rec, s == 0);
        }
        rec.copy_range(&self.flags, 0, self.staging.buffer(), 0, 32);
        rec.copy_range(&heat.sim, 0, self.staging.buffer(), 32, SIM_BYTES);
        rec.submit();
        let words: Vec<u32> = self.staging.read(gpu, 32 + SIM_BYTES);
        let flags = &words[..8];
        let sim: SimState = *bytemuck::from_bytes(bytemuck::cast_slice(&words[8..]));
        self.outflows = flags[FLAG_OUTFLOWS];
        self.peak_speed = f32::from_bits(flags[FLAG_PEAK_SPEED]);
        if flags[FLAG_ERROR] != 0 {
            return Err(FlowFault {
                particle: flags[FLAG_PARTICLE].saturating_sub(1),
            });
        }
        let end = if flags[FLAG_TARGET] != 0 {
            BatchEnd::Target
        } else if flags[FLAG_PENDING] != 0 {
            BatchEnd::Rebuild
        } else {
            BatchEnd::Steps
        };
        self.batch.after_batch(&sim, target, steps, end);
        // Particles that left the domain leave the index lists (a rebuild remakes them anyway).
        if self.outflows > 0 && end != BatchEnd::Rebuild {
            self.phases_changed(inp);
        }
        Ok((end, sim))
    }
}
