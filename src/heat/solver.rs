//! The implicit heat step on the GPU: the beam, a few nonlinear (Picard) passes of a linear
//! solve for the temperature change, the enthalpy update, and the ledger.
//!
//! Each pass linearises H(T) about the current state (Voller and Swaminathan's scheme): it
//! solves (m c + dt L) x = b for the temperature change x, then sets H += c x, so the energy
//! a pass moves is exactly what the symmetric system moved: energy is conserved whatever the
//! number of passes, and a step may cross a whole latent plateau. Passes repeat until T(H)
//! agrees with the solved temperature to `numerics.pass_tolerance`. The pairs' conductivities are
//! evaluated once a step, at its start (heat_coefficients.wgsl); later passes keep them and
//! rebuild only the capacities and the right-hand side (heat_relinearise.wgsl), a sixth of the
//! first pass's cost. CG's first solve of a step starts from the change the last two steps
//! extrapolate to (cg_guess.wgsl), a later pass's (a correction) from 0.

use super::gpu_types::{self, Solver};
use super::params::{body_boxes, heat_params};
use super::stages;
use super::StepStats;
use crate::case::{spec::HeatSolver as Kind, Case};
use crate::gpu::{buffer, buffer::Staging, Bindings, Gpu, Kernel, Res};
use crate::neighbours::{list::PairArray, list::PairBindings, Neighbours};
use crate::shared_constants::{Ledger, Mode, PerMode, PrepareScope, SolveReduce};
use crate::sizes;
use crate::state::{ParticleState, SimState};
use std::rc::Rc;

mod benchmark;
mod step;

struct Kernels {
    moments: PerMode<PrepareScope, Rc<Kernel>>,
    geometry: PerMode<PrepareScope, Rc<Kernel>>,
    /// the rings around evaporated particles: marked 1, then beside them 2
    near_removed: [Rc<Kernel>; 2],
    state: Rc<Kernel>,
    state_first: Rc<Kernel>,
    coefficients: Rc<Kernel>,
    relinearise: Rc<Kernel>,
    beam_share: Rc<Kernel>,
    beam_share_sum: Rc<Kernel>,
    /// beam.void = "wall": the weights at evaporated particles, then the wall's shares
    beam_wall: [Rc<Kernel>; 2],
    ledger: PerMode<Ledger, Rc<Kernel>>,
    time_error: Rc<Kernel>,
    update: Rc<Kernel>,
    exchange: Rc<Kernel>,
    finish: Rc<Kernel>,
    cg_init: Rc<Kernel>,
    guess: Rc<Kernel>,
    spmv_guess: Rc<Kernel>,
    cg_init_guess: Rc<Kernel>,
    cg_reduce: PerMode<SolveReduce, Rc<Kernel>>,
    spmv: Rc<Kernel>,
    dot: Rc<Kernel>,
    cg_update: Rc<Kernel>,
    direction: Rc<Kernel>,
    jacobi_sweep: Rc<Kernel>,
    jacobi_norm: Rc<Kernel>,
}

struct Bound {
    state: Bindings,
    state_first: Bindings,
    beam_share: Bindings,
    beam_share_sum: Bindings,
    beam_wall: [PairBindings; 2],
    ledger: PerMode<Ledger, Bindings>,
    time_error: Bindings,
    update: Bindings,
    finish: Bindings,
    cg_init: Bindings,
    guess: Bindings,
    cg_init_guess: Bindings,
    cg_reduce: PerMode<SolveReduce, Bindings>,
    dot: Bindings,
    cg_update: Bindings,
    direction: Bindings,
    jacobi_norm: Bindings,
    moments: PerMode<PrepareScope, PairBindings>,
    geometry: PerMode<PrepareScope, PairBindings>,
    near_removed: [PairBindings; 2],
    coefficients: PairBindings,
    relinearise: PairBindings,
    spmv: PairBindings,
    spmv_guess: PairBindings,
    jacobi_sweep: PairBindings,
    exchange: PairBindings,
}

pub struct HeatSolver {
    n: u32,
    kind: Kind,
    /// beam.void = "wall" (beam_wall.wgsl)
    void_wall: bool,
    max_iterations: u32,
    max_passes: u32,
    /// passes stop once T(H) and the solved T agree to this (K)
    pass_tolerance: f32,
    /// the linear solve's relative tolerance, squared (as the GPU compares it)
    tolerance2: f32,
    /// true when heat steps advance the clock (no flow)
    owns_clock: bool,
    pub sim: wgpu::Buffer,
    pub solver: wgpu::Buffer,
    pub heat_params: wgpu::Buffer,
    pub bodies: wgpu::Buffer,
    pub materials: wgpu::Buffer,
    pub material_rows: wgpu::Buffer,
    pub partials: wgpu::Buffer,
    n_partials: u32,
    x: wgpu::Buffer,
    r: wgpu::Buffer,
    z: wgpu::Buffer,
    p: wgpu::Buffer,
    q: wgpu::Buffer,
    pub system: wgpu::Buffer,
    /// each particle's (T, conductivity) with its flags folded in (heat_state.wgsl)
    pair_state: wgpu::Buffer,
    /// the lowest slot whose own terms of the heat equation were not finite (u32::MAX: none;
    /// heat_coefficients.wgsl), read only when a step went non-finite
    pub guard: wgpu::Buffer,
    /// the beam's share of each particle this step (kg; beam_share.wgsl)
    pub beam_share: wgpu::Buffer,
    /// each pair's conductance this pass (see heat_coefficients.wgsl)
    coef: PairArray,
    /// geometric part of each pair's conductance (see heat_geometry.wgsl)
    geo: PairArray,
    k: Kernels,
    b: Option<Bound>,
    solver_staging: Staging,
    partial_staging: Staging,
    sim_staging: Staging,
    /// iterations of the last solve of a step's first pass, and of a later pass: the first
    /// batch of the next solve of its kind (a later pass needs far fewer)
    last_iterations: [u32; 2],
}

impl HeatSolver {
    pub fn new(gpu: &Gpu, case: &Case, n: u32, owns_clock: bool) -> HeatSolver {
        let (mats, rows) = gpu_types::materials_gpu(&case.materials);
        let n_partials = crate::gpu::dispatch::reduce_groups(n);
        let sim = buffer::storage_init(gpu, "sim state", &[SimState::default()]);
        let k = Kernels {
            moments: PerMode::new(|m: PrepareScope| {
                gpu.kernel("heat_moments", &[("SCOPE", m.value() as f64)])
            }),
            geometry: PerMode::new(|m: PrepareScope| {
                gpu.kernel("heat_geometry", &[("SCOPE", m.value() as f64)])
            }),
            near_removed: [1.0, 2.0].map(|ring| gpu.kernel("heat_near_removed", &[("RING", ring)])),
            state: gpu.kernel("heat_state", &[]),
            state_first: gpu.kernel("heat_state", &[("FIRST", 1.0)]),
            // One material: a neighbour's flags word is not loaded (heat_coefficients.wgsl).
            coefficients: gpu.kernel(
                "heat_coefficients",
                &[("MIXED", f64::from(u8::from(case.materials.len() > 1)))],
            ),
            relinearise: gpu.kernel("heat_relinearise", &[]),
            beam_share: gpu.kernel("beam_share", &[]),
            beam_share_sum: gpu.kernel("beam_share", &[("SUM", 1.0)]),
            beam_wall: [1.0, 2.0].map(|pass| gpu.kernel("beam_wall", &[("PASS", pass)])),
            ledger: PerMode::new(|m: Ledger| {
                gpu.kernel("heat_ledger", &[("MODE", m.value() as f64)])
            }),
            time_error: gpu.kernel("heat_error", &[]),
            update: gpu.kernel("heat_update", &[]),
            exchange: gpu.kernel("heat_exchange", &[]),
            finish: gpu.kernel("heat_finish", &[]),
            cg_init: gpu.kernel("cg_init", &[]),
            guess: gpu.kernel("cg_guess", &[]),
            spmv_guess: gpu.kernel("cg_spmv", &[("GUESS", 1.0)]),
            cg_init_guess: gpu.kernel("cg_init", &[("GUESS", 1.0)]),
            cg_reduce: PerMode::new(|m: SolveReduce| {
                gpu.kernel("cg_reduce", &[("MODE", m.value() as f64)])
            }),
            spmv: gpu.kernel("cg_spmv", &[]),
            dot: gpu.kernel("cg_dot", &[]),
            cg_update: gpu.kernel("cg_update", &[]),
            direction: gpu.kernel("cg_direction", &[]),
            jacobi_sweep: gpu.kernel("jacobi_sweep", &[]),
            jacobi_norm: gpu.kernel("jacobi_norm", &[]),
        };
        HeatSolver {
            n,
            kind: case.spec.numerics.heat_solver,
            void_wall: case
                .beam()
                .is_some_and(|b| b.void == crate::case::spec::BeamVoid::Wall),
            max_iterations: case.spec.numerics.max_iterations,
            max_passes: case.spec.numerics.nonlinear_passes,
            pass_tolerance: case.spec.numerics.pass_tolerance as f32,
            tolerance2: (case.spec.numerics.tolerance * case.spec.numerics.tolerance) as f32,
            owns_clock,
            sim,
            solver: buffer::storage_init(gpu, "solver", &[Solver::default()]),
            heat_params: buffer::uniform(gpu, "heat params", &heat_params(case, owns_clock)),
            bodies: buffer::storage_init(gpu, "bodies", &body_boxes(case)),
            materials: buffer::storage_init(gpu, "materials", &mats),
            material_rows: buffer::storage_init(gpu, "material rows", &rows),
            partials: buffer::storage_zeroed(gpu, "partials", n_partials as u64 * 16),
            n_partials,
            x: sizes::CG_X.zeroed(gpu, n as u64),
            r: sizes::CG_R.zeroed(gpu, n as u64),
            z: sizes::CG_Z.zeroed(gpu, n as u64),
            p: sizes::CG_P.zeroed(gpu, n as u64),
            q: sizes::CG_Q.zeroed(gpu, n as u64),
            system: sizes::HEAT_SYSTEM.zeroed(gpu, n as u64),
            pair_state: sizes::HEAT_PAIR_STATE.zeroed(gpu, n as u64),
            guard: buffer::storage_init(gpu, "heat guard", &[u32::MAX]),
            beam_share: sizes::BEAM_SHARE.zeroed(gpu, n as u64),
            coef: PairArray::new(gpu, &sizes::HEAT_COEF),
            geo: PairArray::new(gpu, &sizes::HEAT_GEO),
            k,
            b: None,
            solver_staging: Staging::new(gpu, std::mem::size_of::<Solver>() as u64),
            partial_staging: Staging::new(gpu, n_partials as u64 * 16),
            sim_staging: Staging::new(gpu, std::mem::size_of::<SimState>() as u64),
            last_iterations: [step::BATCH; 2],
        }
    }

    /// What other stages bind of the heat solver: the materials, the clock and ledger, the
    /// reduction partials.
    pub fn shared_resources(&self) -> Vec<(&'static str, Res<'_>)> {
        vec![
            ("materials", (&self.materials).into()),
            ("material_rows", (&self.material_rows).into()),
            ("sim", (&self.sim).into()),
            ("partials", (&self.partials).into()),
        ]
    }

    /// What every stage from the heat solver up binds by name: the particles', the neighbour
    /// lists' and the heat solver's shared resources.
    pub fn common_pool<'a>(
        &'a self,
        st: &'a ParticleState,
        nb: &'a Neighbours,
    ) -> Vec<(&'static str, Res<'a>)> {
        let mut pool = st.resources();
        pool.extend(nb.resources());
        pool.extend(self.shared_resources());
        pool
    }

    /// Every named resource the heat kernels use.
    fn pool<'a>(
        &'a self,
        st: &'a ParticleState,
        nb: &'a Neighbours,
    ) -> Vec<(&'static str, Res<'a>)> {
        let mut pool = self.common_pool(st, nb);
        pool.extend([
            ("heat", (&self.heat_params).into()),
            ("bodies", (&self.bodies).into()),
            ("solver", (&self.solver).into()),
            ("system", (&self.system).into()),
            ("pair_state", (&self.pair_state).into()),
            ("guard", (&self.guard).into()),
            ("beam_share", (&self.beam_share).into()),
            ("x", (&self.x).into()),
            ("r", (&self.r).into()),
            ("z", (&self.z).into()),
            ("x_next", (&self.z).into()),
            // scratch between solves (heat_near_removed.wgsl)
            ("near_removed", (&self.z).into()),
            ("p", (&self.p).into()),
            ("q", (&self.q).into()),
            // scratch until the step's first solve (beam_wall.wgsl)
            ("wall_weight", (&self.q).into()),
        ]);
        pool
    }

    /// (Re)binds after the neighbour list changed; reallocates the per-pair coefficients.
    fn refresh(&mut self, gpu: &Gpu, st: &ParticleState, nb: &Neighbours) {
        if let Some(b) = &self.b {
            if !b.coefficients.is_stale(&nb.list) {
                return;
            }
        }
        self.coef.fit(gpu, &nb.list);
        self.geo.fit(gpu, &nb.list);
        let pool = self.pool(st, nb);
        let k = &self.k;
        let one = |kern: &Kernel| kern.bind(gpu, &pool);
        let per_pair = [("coef", &self.coef), ("geo", &self.geo)];
        let b = Bound {
            state: one(&k.state),
            state_first: one(&k.state_first),
            beam_share: one(&k.beam_share),
            beam_share_sum: one(&k.beam_share_sum),
            beam_wall: [0, 1].map(|r| nb.list.bind_pairs(gpu, &k.beam_wall[r], &pool)),
            ledger: k.ledger.map(|k| one(k)),
            time_error: one(&k.time_error),
            update: one(&k.update),
            finish: one(&k.finish),
            cg_init: one(&k.cg_init),
            guess: one(&k.guess),
            cg_init_guess: one(&k.cg_init_guess),
            cg_reduce: k.cg_reduce.map(|k| one(k)),
            dot: one(&k.dot),
            cg_update: one(&k.cg_update),
            direction: one(&k.direction),
            jacobi_norm: one(&k.jacobi_norm),
            moments: k.moments.map(|k| nb.list.bind_pairs(gpu, k, &pool)),
            geometry: k
                .geometry
                .map(|k| nb.list.bind_pairs_with(gpu, k, &pool, &per_pair)),
            near_removed: [0, 1].map(|r| nb.list.bind_pairs(gpu, &k.near_removed[r], &pool)),
            coefficients: nb
                .list
                .bind_pairs_with(gpu, &k.coefficients, &pool, &per_pair),
            relinearise: nb
                .list
                .bind_pairs_with(gpu, &k.relinearise, &pool, &per_pair),
            spmv: nb.list.bind_pairs_with(gpu, &k.spmv, &pool, &per_pair),
            spmv_guess: nb
                .list
                .bind_pairs_with(gpu, &k.spmv_guess, &pool, &per_pair),
            jacobi_sweep: nb
                .list
                .bind_pairs_with(gpu, &k.jacobi_sweep, &pool, &per_pair),
            exchange: nb.list.bind_pairs_with(gpu, &k.exchange, &pool, &per_pair),
        };
        self.b = Some(b);
    }

    /// Iterations of the last first-pass solve: the first batch of the next (a checkpoint keeps
    /// it; the batch sizes change no answer, only how often the solver state is read back).
    pub fn last_iterations(&self) -> u32 {
        self.last_iterations[0]
    }
    pub fn set_last_iterations(&mut self, n: u32) {
        self.last_iterations = [n; 2];
    }

    /// Each pair's geometric conductance, in the list's order (for tests and diagnostics).
    pub fn read_geometry(&self, gpu: &Gpu, nb: &Neighbours) -> Vec<f32> {
        nb.list.read_pairs(gpu, &self.geo)
    }

    /// How many particles the last near-removed prepare marked (heat_near_removed.wgsl; valid
    /// until the next solve, which reuses the scratch).
    pub fn marked_near_removed(&self, gpu: &Gpu) -> usize {
        let marks: Vec<f32> = buffer::read(gpu, &self.z, 0, self.n as u64);
        marks.iter().filter(|&&m| m == 1.0).count()
    }

    /// The residual of the last linear solve, per particle slot.
    pub fn residual(&self) -> &wgpu::Buffer {
        &self.r
    }

    /// Reads the clock and ledger.
    pub fn read_sim(&self, gpu: &Gpu) -> SimState {
        buffer::read::<SimState>(gpu, &self.sim, 0, 1)[0]
    }

    pub fn owns_clock(&self) -> bool {
        self.owns_clock
    }
}
