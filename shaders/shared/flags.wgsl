// A particle's `info` word: flag bits, body index (bits 8..16), material index (bits 16..24).
// Rust: particles::flags.

const FIXED: u32 = 1u;
const RIGID: u32 = 2u;
const FUSED: u32 = 4u;
const REMOVED: u32 = 8u;
const MOBILE: u32 = 16u;
const NEAR_LIQUID: u32 = 32u;

fn body_of(info: u32) -> u32 {
    return (info >> 8u) & 0xffu;
}

fn material_of(info: u32) -> u32 {
    return (info >> 16u) & 0xffu;
}

fn has(info: u32, flag: u32) -> bool {
    return (info & flag) != 0u;
}

// Moves with the melt or borders it: where positions and volumes change between neighbour
// rebuilds.
fn moved_near(info: u32) -> bool {
    return (info & (MOBILE | NEAR_LIQUID)) != 0u;
}
