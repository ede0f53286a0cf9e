//! The heat solver's benchmark entry: the linear solver's iterations timed alone.

use super::{heat_params, stages, HeatSolver, Solver};
use crate::case::Case;
use crate::gpu::{buffer, Gpu, Recorder};
use crate::neighbours::Neighbours;
use crate::state::ParticleState;

impl HeatSolver {
    /// Benchmark: sets up the current step's system, then times `iterations` iterations of the
    /// configured linear solver (s), with the convergence test switched off so every one runs.
    pub fn time_iterations(
        &mut self,
        gpu: &Gpu,
        case: &Case,
        st: &ParticleState,
        nb: &Neighbours,
        iterations: u32,
    ) -> f64 {
        self.refresh(gpu, st, nb);
        let mut never = heat_params(case, self.owns_clock);
        never.tolerance2 = 0.0;
        never.max_iterations = u32::MAX;
        buffer::write(gpu, &self.heat_params, &[never]);
        // The step's own opening lists, up to the solve's start.
        let mut rec = Recorder::new(gpu, None);
        self.run_opening(&mut rec);
        for list in [stages::FIRST_PASS, stages::SOLVE_START] {
            self.run(&mut rec, list);
        }
        rec.copy(&self.solver, self.solver_staging.buffer(), 32);
        rec.submit();
        let s: Solver = self.solver_staging.read::<Solver>(gpu, 32)[0];
        assert!(
            s.done == 0 && s.rr0 > 0.0,
            "benchmark system is trivial: {s:?}"
        );
        let start = std::time::Instant::now();
        let mut rec = Recorder::new(gpu, None);
        for _ in 0..iterations {
            self.run(&mut rec, self.iteration());
        }
        rec.submit();
        gpu.wait();
        let t = start.elapsed().as_secs_f64();
        buffer::write(
            gpu,
            &self.heat_params,
            &[heat_params(case, self.owns_clock)],
        );
        t
    }
}
