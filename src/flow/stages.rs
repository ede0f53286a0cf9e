//! The flow step as data. Every dispatch the flow solver makes is a [`Stage`]; a step and a
//! compaction of the index lists are the lists below, run in order by `gpu::stages::run`
//! (`FlowSolver::record` maps a stage to its kernel, bindings and size, and skips the stages a
//! scene does not run: the summation density without `density = "summation"`, the surface
//! normals without `model = "metal"`). A new stage is its WGSL file, a variant here with its
//! name, its entry in a list and its arm in `record`.
//!
//! ```text
//! Heun step:             RATES (at the start) then ADVANCE
//! Verlet step:           the same at a batch's first step, else ADVANCE only (the rates of
//!                        the last step's end carry over)
//! density by continuity: RATES at a batch's first step, else RATES_AFTER_CORRECT; in
//!                        ADVANCE the predictor evaluates the equation of state and its
//!                        Eos stage is skipped (two dispatches less a Heun step)
//! after a phase change:  COMPACTION (which particles move, which solids touch them)
//! ```

use crate::gpu::{Gpu, Kernel};
use std::rc::Rc;

/// Where a rate stage sits in a step: at its start, or at the predicted state after the
/// clock (a pipeline each: the first waits on a pending rebuild, the second on a halt).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum At {
    Start,
    Predicted,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stage {
    /// density by summation (flow_density.wgsl)
    Density(At),
    /// pressure and sound speed of each moving particle (flow_eos.wgsl)
    Eos(At),
    /// the pressure solids next to the melt present to it (flow_wall_pressure.wgsl)
    WallPressure(At),
    /// surface normals, for the capillary force (flow_normal.wgsl)
    Normal(At),
    /// their directions smoothed over the neighbours (flow_normal_smooth.wgsl)
    NormalSmooth(At),
    /// accelerations and the density rate (flow_forces.wgsl)
    Forces(At),
    /// the step size's partials (flow_dt.wgsl)
    Dt,
    /// the step size, the clock, halt on a target or a pending rebuild (flow_clock.wgsl)
    Clock,
    /// Euler predictor (flow_predict.wgsl)
    Predict,
    /// trapezoidal corrector, the audit and the skin test (flow_correct.wgsl)
    Correct,
    /// which particles move, from their enthalpies (phase.wgsl)
    Phase,
    /// solids with a moving neighbour (flow_near.wgsl)
    NearLiquid,
    /// the index lists' marks (flow_mark.wgsl), after clearing them
    Mark,
    /// prefix sums of the marks (scan_blocks.wgsl, scan_add.wgsl)
    Scan,
    /// the index lists (flow_scatter.wgsl)
    Scatter,
}

impl crate::gpu::stages::Stage for Stage {
    fn name(self) -> &'static str {
        match self {
            Stage::Density(At::Start) => "flow_density:start",
            Stage::Density(At::Predicted) => "flow_density:predicted",
            Stage::Eos(At::Start) => "flow_eos:start",
            Stage::Eos(At::Predicted) => "flow_eos:predicted",
            Stage::WallPressure(At::Start) => "flow_wall_pressure:start",
            Stage::WallPressure(At::Predicted) => "flow_wall_pressure:predicted",
            Stage::Normal(At::Start) => "flow_normal:start",
            Stage::Normal(At::Predicted) => "flow_normal:predicted",
            Stage::NormalSmooth(At::Start) => "flow_normal_smooth:start",
            Stage::NormalSmooth(At::Predicted) => "flow_normal_smooth:predicted",
            Stage::Forces(At::Start) => "flow_forces:start",
            Stage::Forces(At::Predicted) => "flow_forces:predicted",
            Stage::Dt => "flow_dt",
            Stage::Clock => "flow_clock",
            Stage::Predict => "flow_predict",
            Stage::Correct => "flow_correct",
            Stage::Phase => "phase",
            Stage::NearLiquid => "flow_near",
            Stage::Mark => "flow_mark",
            Stage::Scan => "flow_scan",
            Stage::Scatter => "flow_scatter",
        }
    }
}

/// The rates at a step's start.
pub const RATES: &[Stage] = &[
    Stage::Density(At::Start),
    Stage::Eos(At::Start),
    Stage::WallPressure(At::Start),
    Stage::Normal(At::Start),
    Stage::NormalSmooth(At::Start),
    Stage::Forces(At::Start),
];
/// The rates at a step's start when the last corrector left the pressures (density by
/// continuity: flow_correct.wgsl evaluates the equation of state).
pub const RATES_AFTER_CORRECT: &[Stage] = &[
    Stage::WallPressure(At::Start),
    Stage::Normal(At::Start),
    Stage::NormalSmooth(At::Start),
    Stage::Forces(At::Start),
];
/// The step from its start's rates: size, clock, predictor, the rates there, corrector.
pub const ADVANCE: &[Stage] = &[
    Stage::Dt,
    Stage::Clock,
    Stage::Predict,
    Stage::Density(At::Predicted),
    Stage::Eos(At::Predicted),
    Stage::WallPressure(At::Predicted),
    Stage::Normal(At::Predicted),
    Stage::NormalSmooth(At::Predicted),
    Stage::Forces(At::Predicted),
    Stage::Correct,
];
pub const COMPACTION: &[Stage] = &[Stage::NearLiquid, Stage::Mark, Stage::Scan, Stage::Scatter];

/// A kernel used before and after the clock in a step: two pipelines.
pub struct Twice {
    before: Rc<Kernel>,
    after: Rc<Kernel>,
}

impl Twice {
    pub fn new(gpu: &Gpu, stage: &str) -> Twice {
        Twice::with(gpu, stage, &[])
    }

    /// With further pipeline constants (the physics a stage includes).
    pub fn with(gpu: &Gpu, stage: &str, constants: &[(&str, f64)]) -> Twice {
        let pick = |after: f64| {
            let mut c = vec![("AFTER_CLOCK", after)];
            c.extend_from_slice(constants);
            gpu.kernel(stage, &c)
        };
        Twice {
            before: pick(0.0),
            after: pick(1.0),
        }
    }

    /// The pipeline of a stage at `at`.
    pub fn at(&self, at: At) -> &Rc<Kernel> {
        match at {
            At::Start => &self.before,
            At::Predicted => &self.after,
        }
    }
}
