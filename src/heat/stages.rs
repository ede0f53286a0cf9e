//! The heat step as data. Every dispatch the heat solver makes is a [`Stage`]; a step is the
//! lists below, run in order by `gpu::stages::run` (`HeatSolver::step` picks the lists,
//! `HeatSolver::record` maps a stage to its kernel, bindings and size). A new stage is its
//! WGSL file, a variant here with its name, its entry in a list and its arm in `record`.
//!
//! ```text
//! step:    AFTER_FLOW where flow owns the clock (the step covers the flow time since the
//!          last), OPENING (OPENING_WALL with beam.void = "wall")
//!          passes: FIRST_PASS or LATER_PASS, solve (first pass: SOLVE_START_GUESS for CG,
//!                  SOLVE_START for Jacobi; later: SOLVE_START_LATER; then CG_ITERATION or
//!                  JACOBI_ITERATION in batches until converged), PASS_END
//!                  ... until T(H) agrees with the solved T: AFTER_LAST_PASS
//!          CLOSING
//! prepare: prepare(scope): everywhere, where the melt moves, or around evaporated particles
//! ```

use crate::shared_constants::{Ledger, PrepareScope, SolveReduce};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stage {
    /// one-thread bookkeeping of the step (heat_ledger.wgsl, one pipeline per mode)
    Ledger(Ledger),
    /// each particle's share of the beam's power (beam_share.wgsl)
    BeamShare,
    /// beam.void = "wall": each evaporated particle's share over the metal around it
    /// (beam_wall.wgsl, PASS 1)
    BeamWallWeight,
    /// the metal around the cavity takes it (PASS 2)
    BeamWall,
    /// the shares' sum, the partials the ledger folds (beam_share.wgsl, SUM)
    BeamShareSum,
    /// T(H), the capacities and the phase of each particle (heat_state.wgsl)
    State,
    /// the same at a step's first pass, the capacity the secant over the predicted change
    StateFirst,
    /// the pairs' conductances at the step's start and the system (heat_coefficients.wgsl)
    Coefficients,
    /// a later pass's capacities and right-hand side with the conductances kept
    /// (heat_relinearise.wgsl)
    Relinearise,
    /// the linear solve's start: x = 0, r = b, z = M^-1 r (cg_init.wgsl)
    SolveInit,
    /// the first pass's starting guess, x = p = the extrapolated change (cg_guess.wgsl)
    Guess,
    /// q = A x of that guess (cg_spmv.wgsl, GUESS)
    GuessProduct,
    /// the solve's start from the guess: r = b - q, z = M^-1 r (cg_init.wgsl, GUESS)
    SolveInitGuess,
    /// one-thread fold of the solve's partial sums (cg_reduce.wgsl, one pipeline per mode)
    Reduce(SolveReduce),
    /// q = A p (cg_spmv.wgsl)
    Product,
    /// p.q partials (cg_dot.wgsl)
    Dot,
    /// x += alpha p, r -= alpha q, z = M^-1 r and the r.z partials (cg_update.wgsl)
    CgUpdate,
    /// p = z + beta p (cg_direction.wgsl)
    Direction,
    /// one Jacobi sweep (jacobi_sweep.wgsl)
    JacobiSweep,
    /// the sweep's change partials (jacobi_norm.wgsl)
    JacobiNorm,
    /// H += c x and the pass's mismatch partials (heat_update.wgsl)
    Update,
    /// the energy exchanged with fixed-temperature bodies (heat_exchange.wgsl)
    Exchange,
    /// the step's time-error partials (heat_error.wgsl)
    TimeError,
    /// evaporation, the peak temperature (heat_finish.wgsl)
    Finish,
    /// the particles next to one that boiled off in the last step, by scatter from those
    /// (heat_near_removed.wgsl, RING 1; the scratch cleared first)
    MarkNearRemoved,
    /// their neighbours, whose pairs with them changed (RING 2)
    MarkBesideRemoved,
    /// free-surface moments and the pairs' geometric conductances (heat_moments.wgsl,
    /// heat_geometry.wgsl), as far as the scope says
    Moments(PrepareScope),
    Geometry(PrepareScope),
}

impl crate::gpu::stages::Stage for Stage {
    fn name(self) -> &'static str {
        match self {
            Stage::Ledger(Ledger::BeamIn) => "heat_ledger:beam_in",
            Stage::Ledger(Ledger::Boundary) => "heat_ledger:boundary",
            Stage::Ledger(Ledger::AfterStep) => "heat_ledger:after_step",
            Stage::Ledger(Ledger::FlowTime) => "heat_ledger:flow_time",
            Stage::Ledger(Ledger::TimeError) => "heat_ledger:time_error",
            Stage::BeamShare => "beam_share",
            Stage::BeamWallWeight => "beam_wall:weight",
            Stage::BeamWall => "beam_wall",
            Stage::BeamShareSum => "beam_share:sum",
            Stage::State => "heat_state",
            Stage::StateFirst => "heat_state:first",
            Stage::Coefficients => "heat_coefficients",
            Stage::Relinearise => "heat_relinearise",
            Stage::SolveInit => "cg_init",
            Stage::Guess => "cg_guess",
            Stage::GuessProduct => "cg_spmv:guess",
            Stage::SolveInitGuess => "cg_init:guess",
            Stage::Reduce(SolveReduce::Start) => "cg_reduce:start",
            Stage::Reduce(SolveReduce::StartLater) => "cg_reduce:start_later",
            Stage::Reduce(SolveReduce::CgAlpha) => "cg_reduce:alpha",
            Stage::Reduce(SolveReduce::CgBeta) => "cg_reduce:beta",
            Stage::Reduce(SolveReduce::JacobiNorm) => "cg_reduce:jacobi_norm",
            Stage::Product => "cg_spmv",
            Stage::Dot => "cg_dot",
            Stage::CgUpdate => "cg_update",
            Stage::Direction => "cg_direction",
            Stage::JacobiSweep => "jacobi_sweep",
            Stage::JacobiNorm => "jacobi_norm",
            Stage::Update => "heat_update",
            Stage::Exchange => "heat_exchange",
            Stage::TimeError => "heat_error",
            Stage::Finish => "heat_finish",
            Stage::MarkNearRemoved => "heat_near_removed",
            Stage::MarkBesideRemoved => "heat_near_removed:beside",
            Stage::Moments(PrepareScope::All) => "heat_moments",
            Stage::Geometry(PrepareScope::All) => "heat_geometry",
            Stage::Moments(PrepareScope::NearMelt) => "heat_moments:near_melt",
            Stage::Geometry(PrepareScope::NearMelt) => "heat_geometry:near_melt",
            Stage::Moments(PrepareScope::NearRemoved) => "heat_moments:near_removed",
            Stage::Geometry(PrepareScope::NearRemoved) => "heat_geometry:near_removed",
        }
    }
}

/// After flow steps, before the opening: the step's length, the flow time since the last heat
/// step.
pub const AFTER_FLOW: &[Stage] = &[Stage::Ledger(Ledger::FlowTime)];
/// Before the passes: the beam's power shared over the cone and booked.
pub const OPENING: &[Stage] = &[Stage::BeamShare, Stage::Ledger(Ledger::BeamIn)];
/// The same with beam.void = "wall": the shares of evaporated particles moved to the cavity's
/// wall before they are booked.
pub const OPENING_WALL: &[Stage] = &[
    Stage::BeamShare,
    Stage::BeamWallWeight,
    Stage::BeamWall,
    Stage::BeamShareSum,
    Stage::Ledger(Ledger::BeamIn),
];
/// The first pass's system: conductances once a step, at its start.
pub const FIRST_PASS: &[Stage] = &[Stage::StateFirst, Stage::Coefficients];
/// A later pass's: only what the linearisation of H(T) changes.
pub const LATER_PASS: &[Stage] = &[Stage::State, Stage::Relinearise];
pub const SOLVE_START: &[Stage] = &[Stage::SolveInit, Stage::Reduce(SolveReduce::Start)];
/// CG's first solve of a step, from the change the last steps extrapolate to.
pub const SOLVE_START_GUESS: &[Stage] = &[
    Stage::Guess,
    Stage::GuessProduct,
    Stage::SolveInitGuess,
    Stage::Reduce(SolveReduce::Start),
];
/// A later pass's solve, for a correction, against the first pass's right-hand side.
pub const SOLVE_START_LATER: &[Stage] = &[Stage::SolveInit, Stage::Reduce(SolveReduce::StartLater)];
pub const CG_ITERATION: &[Stage] = &[
    Stage::Product,
    Stage::Dot,
    Stage::Reduce(SolveReduce::CgAlpha),
    Stage::CgUpdate,
    Stage::Reduce(SolveReduce::CgBeta),
    Stage::Direction,
];
pub const JACOBI_ITERATION: &[Stage] = &[
    Stage::JacobiSweep,
    Stage::JacobiNorm,
    Stage::Reduce(SolveReduce::JacobiNorm),
];
/// After each pass's solve; its mismatch partials are read back.
pub const PASS_END: &[Stage] = &[Stage::Update];
pub const AFTER_LAST_PASS: &[Stage] = &[Stage::Ledger(Ledger::Boundary), Stage::Exchange];
pub const CLOSING: &[Stage] = &[
    Stage::TimeError,
    Stage::Ledger(Ledger::TimeError),
    Stage::Finish,
    Stage::Ledger(Ledger::AfterStep),
];
/// The geometry to recompute for a scope.
pub fn prepare(scope: PrepareScope) -> &'static [Stage] {
    match scope {
        PrepareScope::All => &[
            Stage::Moments(PrepareScope::All),
            Stage::Geometry(PrepareScope::All),
        ],
        PrepareScope::NearMelt => &[
            Stage::Moments(PrepareScope::NearMelt),
            Stage::Geometry(PrepareScope::NearMelt),
        ],
        PrepareScope::NearRemoved => &[
            Stage::MarkNearRemoved,
            Stage::MarkBesideRemoved,
            Stage::Moments(PrepareScope::NearRemoved),
            Stage::Geometry(PrepareScope::NearRemoved),
        ],
    }
}
