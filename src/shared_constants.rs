//! What Rust and WGSL must agree on, written once: particle flag bits, the modes of the kernels
//! that run in several modes, the slots of the flow flags. The shader composer emits all of
//! them as WGSL constants at the top of every stage (`gpu::shaders::compose`), so a shader
//! names them and never spells a number.

/// Bits of a particle's `info` word; the body index sits in bits 8..16, the material index in
/// bits 16..24, the refinement level in bits 24..27.
pub mod flags {
    /// held at its body's fixed temperature (Dirichlet boundary)
    pub const FIXED: u32 = 1;
    /// never moves or melts (walls)
    pub const RIGID: u32 = 2;
    /// has been liquid (fusion zone)
    pub const FUSED: u32 = 4;
    /// evaporated and removed from the simulation
    pub const REMOVED: u32 = 8;
    /// moves with the flow (liquid or gas)
    pub const MOBILE: u32 = 16;
    /// a solid particle with a moving neighbour (it carries a wall pressure)
    pub const NEAR_LIQUID: u32 = 32;
    /// left the domain moving with the flow: removed (with REMOVED), its mass and energy
    /// booked as outflow
    pub const OUTFLOW: u32 = 64;
    /// evaporated in the last heat step (with REMOVED; heat_finish.wgsl clears it a step
    /// later): its neighbours' free-surface correction must be redone
    pub const LEFT_NOW: u32 = 128;
    pub const BODY_SHIFT: u32 = 8;
    pub const MATERIAL_SHIFT: u32 = 16;
    /// the body's refinement level (bits 24..27): smoothing length h / 2^level
    pub const LEVEL_SHIFT: u32 = 24;
}

/// The hottest-particle partial of the end of a heat step reads this where an enthalpy or a
/// temperature is not a finite number: above any temperature, and finite so that every max()
/// keeps it.
pub const NOT_FINITE_MARK: f32 = 3.0e38;

/// A kernel that runs in several modes: one pipeline per mode (WGSL `override MODE`), each
/// named by a variant; the WGSL side compares `MODE` with the emitted constants.
pub trait Mode: Copy + 'static {
    /// every mode, in the order of their values
    const ALL: &'static [Self];
    /// (WGSL constant name, value) of each mode
    const WGSL: &'static [(&'static str, u32)];
    fn value(self) -> u32;
}

macro_rules! modes {
    ($(#[$doc:meta])* $name:ident { $($(#[$vdoc:meta])* $v:ident = $wgsl:literal),* $(,)? }) => {
        $(#[$doc])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        pub enum $name { $($(#[$vdoc])* $v),* }
        impl Mode for $name {
            const ALL: &'static [Self] = &[$($name::$v),*];
            const WGSL: &'static [(&'static str, u32)] = &[$(($wgsl, $name::$v as u32)),*];
            fn value(self) -> u32 {
                self as u32
            }
        }
    };
}

modes! {
    /// The modes of `heat_ledger.wgsl`, the one-thread bookkeeping of a heat step.
    Ledger {
        /// before the solve: the beam's power shared over the cone
        BeamIn = "LEDGER_BEAM_IN",
        /// after the last pass: energy exchanged with fixed-temperature bodies
        Boundary = "LEDGER_BOUNDARY",
        /// after the step: evaporated energy and mass, peak temperature, the clock
        AfterStep = "LEDGER_AFTER_STEP",
        /// before a step that follows flow steps: the step covers the flow time since the last
        FlowTime = "LEDGER_FLOW_TIME",
        /// after the last pass: the step's estimated time error
        TimeError = "LEDGER_TIME_ERROR",
    }
}

modes! {
    /// Where `heat_moments.wgsl` and `heat_geometry.wgsl` recompute the free-surface correction
    /// and the pairs' geometric conductances (prepare_scope.wgsl).
    PrepareScope {
        /// everywhere: at the start, after a neighbour rebuild, when particles left in a flow run
        All = "SCOPE_ALL",
        /// where the melt moves (moving particles and the solids beside them)
        NearMelt = "SCOPE_NEAR_MELT",
        /// around the particles that boiled off in the last heat step (heat_near_removed.wgsl)
        NearRemoved = "SCOPE_NEAR_REMOVED",
    }
}

modes! {
    /// The modes of `cg_reduce.wgsl`, which folds a linear solve's partial sums.
    SolveReduce {
        /// the start of a step's first solve: r.z and r.r, the residual's reference |b|
        Start = "REDUCE_START",
        /// CG: alpha = r.z / p.q
        CgAlpha = "REDUCE_CG_ALPHA",
        /// CG: beta and the convergence test
        CgBeta = "REDUCE_CG_BETA",
        /// Jacobi: the convergence test
        JacobiNorm = "REDUCE_JACOBI_NORM",
        /// the start of a later pass's solve (a correction): r.z and r.r; the reference stays
        /// the first pass's |b|, so a correction is solved to the step's accuracy, not its own
        StartLater = "REDUCE_START_LATER",
    }
}

/// Slots of the flow flags (`flow_flags` in WGSL): a rebuild is pending; halted; error code
/// (1: not a number); 1 + the input index of the particle at fault; the clock reached its
/// target; the particles that left the domain in this batch; the largest speed of a moving
/// particle at the start of a step of this batch (the bits of a non-negative f32, which order as
/// the values do, so an atomic max of u32 finds it).
pub mod flow_flags {
    pub const PENDING: u32 = 0;
    pub const HALT: u32 = 1;
    pub const ERROR: u32 = 2;
    pub const PARTICLE: u32 = 3;
    pub const TARGET: u32 = 4;
    pub const OUTFLOWS: u32 = 5;
    pub const PEAK_SPEED: u32 = 6;
}

/// One value per mode of `M`, indexed by the mode.
pub struct PerMode<M: Mode, T> {
    items: Vec<T>,
    _mode: std::marker::PhantomData<M>,
}

impl<M: Mode, T> PerMode<M, T> {
    pub fn new(f: impl FnMut(M) -> T) -> PerMode<M, T> {
        PerMode {
            items: M::ALL.iter().copied().map(f).collect(),
            _mode: std::marker::PhantomData,
        }
    }
    pub fn map<U>(&self, mut f: impl FnMut(&T) -> U) -> PerMode<M, U> {
        PerMode {
            items: self.items.iter().map(&mut f).collect(),
            _mode: std::marker::PhantomData,
        }
    }
}

impl<M: Mode, T> std::ops::Index<M> for PerMode<M, T> {
    type Output = T;
    fn index(&self, m: M) -> &T {
        &self.items[m.value() as usize]
    }
}

/// The WGSL declarations of every shared constant.
pub fn wgsl_prelude() -> String {
    use flags::*;
    let mut s = String::new();
    let mut line = |name: &str, v: u32| s.push_str(&format!("const {name}: u32 = {v}u;\n"));
    for (n, v) in [
        ("FIXED", FIXED),
        ("RIGID", RIGID),
        ("FUSED", FUSED),
        ("REMOVED", REMOVED),
        ("MOBILE", MOBILE),
        ("NEAR_LIQUID", NEAR_LIQUID),
        ("OUTFLOW", OUTFLOW),
        ("LEFT_NOW", LEFT_NOW),
        ("BODY_SHIFT", BODY_SHIFT),
        ("MATERIAL_SHIFT", MATERIAL_SHIFT),
        ("LEVEL_SHIFT", LEVEL_SHIFT),
        ("FLAG_PENDING", flow_flags::PENDING),
        ("FLAG_HALT", flow_flags::HALT),
        ("FLAG_ERROR", flow_flags::ERROR),
        ("FLAG_PARTICLE", flow_flags::PARTICLE),
        ("FLAG_TARGET", flow_flags::TARGET),
        ("FLAG_OUTFLOWS", flow_flags::OUTFLOWS),
        ("FLAG_PEAK_SPEED", flow_flags::PEAK_SPEED),
    ] {
        line(n, v);
    }
    for &(n, v) in Ledger::WGSL
        .iter()
        .chain(SolveReduce::WGSL)
        .chain(PrepareScope::WGSL)
    {
        line(n, v);
    }
    s.push_str(&format!(
        "const NOT_FINITE_MARK: f32 = {NOT_FINITE_MARK:e};\n"
    ));
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn modes_index_in_order() {
        let p = PerMode::<Ledger, u32>::new(|m| m.value() * 10);
        assert_eq!(p[Ledger::TimeError], 40);
        assert_eq!(p[Ledger::BeamIn], 0);
        assert_eq!(Ledger::WGSL[2], ("LEDGER_AFTER_STEP", 2));
        assert!(wgsl_prelude().contains("const REDUCE_JACOBI_NORM: u32 = 3u;"));
    }
}
