//! The executor of a step's stages. A solver names every dispatch it makes as a variant of its
//! stage enum and writes its step as lists of them (`heat::stages`, `flow::stages`); this runs
//! a list in order, each stage under its name, so that the profile table (`--profile`) and the
//! debug labels of a GPU capture show the stage, not only its WGSL file.

use super::Recorder;

/// A named stage of a step.
pub trait Stage: Copy {
    /// the stage's row in the profile
    fn name(self) -> &'static str;
}

/// Records `stages` in order, each by `record` under the stage's name.
pub fn run<S: Stage>(rec: &mut Recorder, stages: &[S], mut record: impl FnMut(&mut Recorder, S)) {
    for &s in stages {
        rec.set_stage(Some(s.name()));
        record(rec, s);
        rec.set_stage(None);
    }
}
