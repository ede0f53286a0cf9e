//! Recording a heat step: the geometry it needs, its passes and their linear solves, each
//! solve in batches of iterations with the solver state read back between them.

use super::stages::{self, Stage};
use super::{HeatSolver, Kind, Solver, StepStats};
use crate::gpu::{Gpu, Recorder, Timer};
use crate::neighbours::Neighbours;
use crate::shared_constants::PrepareScope;
use crate::state::{ParticleState, SimState};
use bytemuck::bytes_of;

/// CG/Jacobi iterations recorded per submission before the solver state is read back.
pub(super) const BATCH: u32 = 8;

impl HeatSolver {
    /// Computes the free-surface correction and the pairs' geometric conductances as far as
    /// `scope` says (everywhere after a neighbour list that is new to the solver).
    pub fn prepare(
        &mut self,
        gpu: &Gpu,
        st: &ParticleState,
        nb: &Neighbours,
        scope: PrepareScope,
        timer: Option<&Timer>,
    ) {
        let stale = self
            .b
            .as_ref()
            .is_none_or(|b| b.coefficients.is_stale(&nb.list));
        self.refresh(gpu, st, nb);
        let mut rec = Recorder::new(gpu, timer);
        let scope = if stale { PrepareScope::All } else { scope };
        self.run(&mut rec, stages::prepare(scope));
        rec.submit();
    }

    /// Sets the step length heat-only runs use (flow runs accumulate it on the GPU).
    pub fn set_dt(&self, gpu: &Gpu, dt: f64) {
        gpu.queue.write_buffer(
            &self.sim,
            crate::state::clock::DT_HEAT_OFFSET,
            bytes_of(&(dt as f32)),
        );
    }

    /// Records one linear solve after `cg_init`'s inputs are ready (`first`: the step's first
    /// pass; a later pass solves for a correction, against the first pass's right-hand side);
    /// returns (iterations, residual relative to that right-hand side, converged). Submits
    /// `rec` and reads the solver state between batches.
    fn solve<'g>(
        &mut self,
        gpu: &'g Gpu,
        mut rec: Recorder<'g>,
        timer: Option<&'g Timer>,
        first: bool,
    ) -> (u32, f32, bool) {
        // CG starts a step from the extrapolated change; Jacobi (a reference) from 0.
        let start = if first && self.kind == Kind::Cg {
            stages::SOLVE_START_GUESS
        } else if first {
            stages::SOLVE_START
        } else {
            stages::SOLVE_START_LATER
        };
        self.run(&mut rec, start);
        let kind = (!first) as usize;
        let mut batch = (self.last_iterations[kind] + 2).clamp(2, self.max_iterations.max(1));
        let mut recorded = 0;
        loop {
            for _ in 0..batch {
                self.run(&mut rec, self.iteration());
            }
            recorded += batch;
            let bytes = std::mem::size_of::<Solver>() as u64;
            rec.copy(&self.solver, self.solver_staging.buffer(), bytes);
            rec.submit();
            let s: Solver = self.solver_staging.read::<Solver>(gpu, bytes)[0];
            // NaN stays NaN: the caller must see it (f32::max would drop it).
            let residual = if s.rr.is_nan() || s.rr0.is_nan() {
                f32::NAN
            } else if s.rr0 > 0.0 && s.rr >= 0.0 {
                (s.rr / s.rr0).sqrt()
            } else {
                0.0
            };
            if s.done != 0 || recorded >= self.max_iterations {
                self.last_iterations[kind] = s.iter;
                return (s.iter, residual, s.rr <= self.tolerance2 * s.rr0);
            }
            batch = BATCH.min(self.max_iterations - recorded);
            rec = Recorder::new(gpu, timer);
        }
    }

    /// One heat step: of the length last given to `set_dt` when heat owns the clock, else over
    /// the flow time since the last heat step.
    pub fn step<'g>(
        &mut self,
        gpu: &'g Gpu,
        st: &ParticleState,
        nb: &Neighbours,
        timer: Option<&'g Timer>,
    ) -> StepStats {
        self.refresh(gpu, st, nb);
        let mut stats = StepStats::default();
        let mut rec = Recorder::new(gpu, timer);
        self.run_opening(&mut rec);
        for pass in 0..self.max_passes {
            let system = if pass == 0 {
                stages::FIRST_PASS
            } else {
                stages::LATER_PASS
            };
            self.run(&mut rec, system);
            let (iters, residual, converged) = self.solve(gpu, rec, timer, pass == 0);
            stats.unconverged_solves += u32::from(!converged);
            stats.iterations += iters;
            stats.residual = residual;
            stats.passes = pass + 1;
            let mut r2 = Recorder::new(gpu, timer);
            self.run(&mut r2, stages::PASS_END);
            let bytes = self.n_partials as u64 * 16;
            r2.copy(&self.partials, self.partial_staging.buffer(), bytes);
            r2.submit();
            let parts: Vec<[f32; 4]> = self.partial_staging.read(gpu, bytes);
            // A NaN mismatch must not fold away.
            stats.mismatch = parts.iter().map(|p| p[3]).fold(0.0, |a, b| {
                if a.is_nan() || b.is_nan() {
                    f32::NAN
                } else {
                    a.max(b)
                }
            });
            rec = Recorder::new(gpu, timer);
            if stats.mismatch <= self.pass_tolerance || pass + 1 == self.max_passes {
                self.run(&mut rec, stages::AFTER_LAST_PASS);
                break;
            }
        }
        self.run(&mut rec, stages::CLOSING);
        let bytes = std::mem::size_of::<SimState>() as u64;
        rec.copy(&self.sim, self.sim_staging.buffer(), bytes);
        rec.submit();
        let s: SimState = self.sim_staging.read::<SimState>(gpu, bytes)[0];
        stats.time_error = s.time_error;
        stats.removed = s.removed;
        stats.dt = s.dt_heat_prev;
        stats.max_temperature = s.max_temperature;
        stats
    }

    /// The step's opening: the flow steps' time when flow owns the clock, then the beam's
    /// shares (moved to the cavity's wall with beam.void = "wall") and the ledger.
    pub(super) fn run_opening(&self, rec: &mut Recorder) {
        if !self.owns_clock {
            self.run(rec, stages::AFTER_FLOW);
        }
        let opening = if self.void_wall {
            stages::OPENING_WALL
        } else {
            stages::OPENING
        };
        self.run(rec, opening);
    }

    /// One iteration of the configured linear solver.
    pub(super) fn iteration(&self) -> &'static [Stage] {
        match self.kind {
            Kind::Cg => stages::CG_ITERATION,
            Kind::Jacobi => stages::JACOBI_ITERATION,
        }
    }

    /// Records `list`, each stage under its name (the profile's rows).
    pub(super) fn run(&self, rec: &mut Recorder, list: &[Stage]) {
        crate::gpu::stages::run(rec, list, |rec, s| self.record(rec, s));
    }

    /// One stage: its kernel, bindings and dispatch size.
    fn record(&self, rec: &mut Recorder, stage: Stage) {
        let (k, b, n) = (&self.k, self.b.as_ref().unwrap(), self.n);
        match stage {
            Stage::Ledger(m) => rec.dispatch_groups(&k.ledger[m], &b.ledger[m], (1, 1, 1)),
            Stage::Reduce(m) => rec.dispatch_groups(&k.cg_reduce[m], &b.cg_reduce[m], (1, 1, 1)),
            Stage::BeamShare => rec.dispatch_reduce(&k.beam_share, &b.beam_share, n),
            Stage::BeamWallWeight => b.beam_wall[0].record(rec, &k.beam_wall[0]),
            Stage::BeamWall => b.beam_wall[1].record(rec, &k.beam_wall[1]),
            Stage::BeamShareSum => rec.dispatch_reduce(&k.beam_share_sum, &b.beam_share_sum, n),
            Stage::State => rec.dispatch(&k.state, &b.state, n),
            Stage::StateFirst => rec.dispatch(&k.state_first, &b.state_first, n),
            Stage::Coefficients => b.coefficients.record(rec, &k.coefficients),
            Stage::Relinearise => b.relinearise.record(rec, &k.relinearise),
            Stage::SolveInit => rec.dispatch_reduce(&k.cg_init, &b.cg_init, n),
            Stage::Guess => rec.dispatch(&k.guess, &b.guess, n),
            Stage::GuessProduct => b.spmv_guess.record(rec, &k.spmv_guess),
            Stage::SolveInitGuess => rec.dispatch_reduce(&k.cg_init_guess, &b.cg_init_guess, n),
            Stage::Product => b.spmv.record(rec, &k.spmv),
            Stage::Dot => rec.dispatch_reduce(&k.dot, &b.dot, n),
            Stage::CgUpdate => rec.dispatch_reduce(&k.cg_update, &b.cg_update, n),
            Stage::Direction => rec.dispatch(&k.direction, &b.direction, n),
            Stage::JacobiSweep => b.jacobi_sweep.record(rec, &k.jacobi_sweep),
            Stage::JacobiNorm => rec.dispatch_reduce(&k.jacobi_norm, &b.jacobi_norm, n),
            Stage::Update => rec.dispatch_reduce(&k.update, &b.update, n),
            Stage::Exchange => b.exchange.record(rec, &k.exchange),
            Stage::TimeError => rec.dispatch_reduce(&k.time_error, &b.time_error, n),
            Stage::Finish => rec.dispatch_reduce(&k.finish, &b.finish, n),
            Stage::MarkNearRemoved => {
                rec.clear(&self.z);
                b.near_removed[0].record(rec, &k.near_removed[0]);
            }
            Stage::MarkBesideRemoved => b.near_removed[1].record(rec, &k.near_removed[1]),
            Stage::Moments(m) => b.moments[m].record(rec, &k.moments[m]),
            Stage::Geometry(m) => b.geometry[m].record(rec, &k.geometry[m]),
        }
    }
}
