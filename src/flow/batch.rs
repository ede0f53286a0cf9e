//! How many flow steps one submission records. A batch halts itself on the GPU when the
//! neighbour lists need a rebuild or the clock reaches its target, but the steps recorded past
//! the halt still run, each kernel returning at once, and on lavapipe such an empty dispatch
//! costs about 0.1 ms: a small dam break whose lists last 8 steps ran 6.8 steps' dispatches for
//! each step it took with batches of 64. So a batch is aimed at the target with the current step
//! size and is no longer than the lists are expected to last (as long as the last ones did).

use crate::state::SimState;

/// The most flow steps recorded in one submission.
const MAX_BATCH: u32 = 64;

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

pub struct BatchPlan {
    /// steps the next submission records
    pub steps: u32,
    /// the clock's flow step count when the last batch ended (to count a batch's steps)
    steps_read: u32,
    /// flow steps since the last neighbour rebuild, and how many the last lists lasted
    since_rebuild: u32,
    list_life: u32,
}

impl Default for BatchPlan {
    fn default() -> BatchPlan {
        BatchPlan {
            steps: 4,
            steps_read: 0,
            since_rebuild: 0,
            list_life: MAX_BATCH,
        }
    }
}

impl BatchPlan {
    /// The lists were rebuilt.
    pub fn rebuilt(&mut self) {
        self.since_rebuild = 0;
    }

    /// Sizes the next batch from the clock after a batch of `recorded` steps that ended so.
    pub fn after_batch(&mut self, sim: &SimState, target: f64, recorded: u32, end: BatchEnd) {
        let done = sim.flow_steps.saturating_sub(self.steps_read).min(recorded);
        self.steps_read = sim.flow_steps;
        self.since_rebuild += done;
        if end == BatchEnd::Rebuild {
            // the caller rebuilds the lists before the next batch
            self.list_life = self.since_rebuild.max(1);
            self.since_rebuild = 0;
        }
        let mut next = MAX_BATCH;
        if sim.dt_flow > 0.0 {
            let left = ((target - sim.time as f64) / sim.dt_flow as f64).ceil();
            next = left.clamp(1.0, MAX_BATCH as f64) as u32;
        }
        let life_left = match self.list_life.checked_sub(self.since_rebuild) {
            Some(l) if l > 0 => l,
            // the lists outlived the estimate: go on in quarters of it
            _ => self.list_life.div_ceil(4),
        };
        self.steps = next.min(life_left).max(1);
    }
}
