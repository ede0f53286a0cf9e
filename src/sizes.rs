//! The size table: every GPU array whose size grows with the particles or their pairs, with
//! its label, its bytes per element and when a run holds it. The allocations take their sizes
//! from here (`Array::zeroed`, `Array::init`) and `ebweld check`'s estimate sums the same
//! entries (`estimate::gpu_memory_bytes`), so the two cannot drift apart; the test
//! `memory_estimate` checks that nothing large is allocated outside the table.

use crate::gpu::{buffer, Gpu};
use bytemuck::Pod;

/// When a run holds an array.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Held {
    /// every run
    Always,
    /// runs whose melt flows
    Flow,
    /// runs whose melt flows under `[flow] model = "metal"`
    Melt,
}

/// What an array is made of: elements per particle (or per neighbour-list entry) of `bytes`
/// each, plus `extra` elements (the n + 1 of a scan's input).
#[derive(Debug, Clone, Copy)]
pub struct Array {
    pub label: &'static str,
    pub bytes: u64,
    pub extra: u64,
    pub held: Held,
}

const fn array(label: &'static str, bytes: u64, held: Held) -> Array {
    Array {
        label,
        bytes,
        extra: 0,
        held,
    }
}

const fn scan_input(label: &'static str, held: Held) -> Array {
    Array {
        label,
        bytes: 4,
        extra: 1,
        held,
    }
}

use Held::{Always, Flow, Melt};

// The particle state (state/particle_state.rs).
pub const POS: Array = array("pos", 16, Always);
pub const VEL: Array = array("vel", 16, Always);
pub const ENTHALPY: Array = array("enthalpy", 8, Always);
pub const ENTHALPY0: Array = array("enthalpy0", 4, Always);
pub const INFO: Array = array("info", 4, Always);
pub const THERMAL: Array = array("thermal", 16, Always);
pub const PEAK: Array = array("peak", 4, Always);
pub const EXCHANGE: Array = array("exchange", 8, Always);
pub const ID: Array = array("id", 4, Always);
pub const RHO_REF: Array = array("rho_ref", 4, Always);
pub const DH_PREV: Array = array("dh_prev", 8, Always);
pub const CORR: Array = array("corr", 16, Always);
pub const CORR_CROSS: Array = array("corr cross", 8, Always);
// The heat solver (heat/solver.rs).
pub const CG_X: Array = array("cg x", 4, Always);
pub const CG_R: Array = array("cg r", 4, Always);
pub const CG_Z: Array = array("cg z", 4, Always);
pub const CG_P: Array = array("cg p", 4, Always);
pub const CG_Q: Array = array("cg q", 4, Always);
pub const BEAM_SHARE: Array = array("beam share", 4, Always);
pub const HEAT_SYSTEM: Array = array("heat system", 16, Always);
/// (T, conductivity) with the neighbour's flags folded in, for the conductances' gather
/// (heat_state.wgsl writes it at a step's first pass, heat_coefficients.wgsl reads it)
pub const HEAT_PAIR_STATE: Array = array("heat pair state", 8, Always);
// The cell sort and the list offsets (neighbours/).
pub const CELL_OF: Array = array("cell_of", 4, Always);
pub const RANK: Array = array("rank", 4, Always);
pub const PERM: Array = array("perm", 4, Always);
/// the widest array the sort keeps in cell order (pos, 16 B) gathered before its copy back
pub const SORT_SCRATCH: Array = array("sort scratch", 16, Always);
pub const NBR_OFFSET: Array = scan_input("nbr_offset", Always);
// The melt flow (flow/solver.rs).
pub const PRESSURE: Array = array("pressure, sound speed", 8, Flow);
pub const ACC: Array = array("acc", 16, Flow);
pub const ACC0: Array = array("acc0", 16, Flow);
pub const VEL0: Array = array("vel0", 16, Flow);
pub const POS0: Array = array("pos0", 16, Flow);
pub const POS_BUILD: Array = array("pos at build", 16, Flow);
pub const MARK_MOBILE: Array = scan_input("mark mobile", Flow);
pub const MARK_WALL: Array = scan_input("mark wall", Flow);
pub const MOBILE_IDX: Array = array("mobile indices", 4, Flow);
pub const WALL_IDX: Array = array("wall indices", 4, Flow);
/// offsets of the wall list (flow/wall_list.rs), one a particle and one more (scan input)
pub const WALL_NBR_OFFSET: Array = scan_input("wall nbr offset", Flow);
pub const WALL_VEL: Array = array("wall ghost velocity", 16, Melt);
pub const NORMAL: Array = array("surface normal", 16, Melt);
/// the normal before its direction is smoothed (flow_normal_smooth.wgsl)
pub const NORMAL_RAW: Array = array("surface normal, unsmoothed", 16, Melt);

/// Every per-particle array.
pub const PER_PARTICLE: &[Array] = &[
    POS,
    VEL,
    ENTHALPY,
    ENTHALPY0,
    INFO,
    THERMAL,
    PEAK,
    EXCHANGE,
    ID,
    RHO_REF,
    DH_PREV,
    CORR,
    CORR_CROSS,
    CG_X,
    CG_R,
    CG_Z,
    CG_P,
    CG_Q,
    BEAM_SHARE,
    HEAT_SYSTEM,
    HEAT_PAIR_STATE,
    CELL_OF,
    RANK,
    PERM,
    SORT_SCRATCH,
    NBR_OFFSET,
    PRESSURE,
    ACC,
    ACC0,
    VEL0,
    POS0,
    POS_BUILD,
    MARK_MOBILE,
    MARK_WALL,
    MOBILE_IDX,
    WALL_IDX,
    WALL_NBR_OFFSET,
    WALL_VEL,
    NORMAL,
    NORMAL_RAW,
];

// Per neighbour-list entry (neighbours/list.rs): the entry and the heat solver's pair arrays.
pub const NBR_LIST: Array = array("nbr_list", 4, Always);
pub const HEAT_COEF: Array = array("heat coef", 4, Always);
pub const HEAT_GEO: Array = array("heat geo", 4, Always);

/// Every per-pair array.
pub const PER_PAIR: &[Array] = &[NBR_LIST, HEAT_COEF, HEAT_GEO];

/// One word per grid cell, and one more (the sort's scan input).
pub const CELL_START: Array = scan_input("cell_start", Always);

/// The wall list's entries (flow/wall_list.rs): the moving neighbours of the solids next to the
/// melt. It grows with the melt pool, from nothing in a run that starts solid, so the estimate
/// (which counts a run's first allocations) leaves it out, as it does the neighbour list's
/// growth.
pub const WALL_NBR: Array = array("wall nbr", 4, Flow);

impl Array {
    /// Bytes for `n` elements (particles or entries).
    pub const fn bytes_for(&self, n: u64) -> u64 {
        (n + self.extra) * self.bytes
    }

    /// Whether a run with melt flow `flow` (and the "metal" model: `melt`) holds it.
    pub fn held_by(&self, flow: bool, melt: bool) -> bool {
        match self.held {
            Always => true,
            Flow => flow,
            Melt => flow && melt,
        }
    }

    /// The array for `n` elements, zero-filled.
    pub fn zeroed(&self, gpu: &Gpu, n: u64) -> wgpu::Buffer {
        buffer::storage_zeroed(gpu, self.label, self.bytes_for(n))
    }

    /// The array holding `data`, one element each (`T` of the table's size).
    pub fn init<T: Pod>(&self, gpu: &Gpu, data: &[T]) -> wgpu::Buffer {
        assert_eq!(
            std::mem::size_of::<T>() as u64,
            self.bytes,
            "{}: element size against the size table",
            self.label
        );
        assert_eq!(self.extra, 0, "{}: has extra elements", self.label);
        buffer::storage_init(gpu, self.label, data)
    }
}

/// Bytes a run of `n` particles with `entries` neighbour-list entries and `cells` grid cells
/// holds in the arrays of the table.
pub fn total_bytes(n: u64, entries: u64, cells: u64, flow: bool, melt: bool) -> u64 {
    let held = |a: &&Array| a.held_by(flow, melt);
    PER_PARTICLE
        .iter()
        .filter(held)
        .map(|a| a.bytes_for(n))
        .sum::<u64>()
        + PER_PAIR
            .iter()
            .filter(held)
            .map(|a| a.bytes_for(entries))
            .sum::<u64>()
        + CELL_START.bytes_for(cells)
}

/// Widest per-particle array (bytes a particle): the widest are bound in two ranges
/// (gpu::paging), so this is what twice one binding limits the particle count by.
pub fn widest_per_particle() -> u64 {
    PER_PARTICLE.iter().map(|a| a.bytes).max().unwrap_or(0)
}

/// Labels of the table (the memory test holds every large allocation to them); the pages of a
/// paged list are labelled "<label> page k".
pub fn knows(label: &str) -> bool {
    let base = label.split(" page ").next().unwrap_or(label);
    PER_PARTICLE
        .iter()
        .chain(PER_PAIR)
        .chain([&CELL_START, &WALL_NBR])
        .any(|a| a.label == base)
}

#[cfg(test)]
mod tests {
    #[test]
    fn labels_are_unique() {
        let mut labels: Vec<&str> = super::PER_PARTICLE
            .iter()
            .chain(super::PER_PAIR)
            .map(|a| a.label)
            .collect();
        labels.sort();
        let n = labels.len();
        labels.dedup();
        assert_eq!(labels.len(), n, "two arrays share a label");
    }
}
