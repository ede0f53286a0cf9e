// A particle's `info` word: flag bits, body index (bits 8..16), material index (bits 16..24).
// The bits and shifts (FIXED, RIGID, FUSED, REMOVED, MOBILE, NEAR_LIQUID, BODY_SHIFT,
// MATERIAL_SHIFT) come from Rust (shared_constants.rs) in the composed prelude.

fn body_of(info: u32) -> u32 {
    return (info >> BODY_SHIFT) & 0xffu;
}

fn material_of(info: u32) -> u32 {
    return (info >> MATERIAL_SHIFT) & 0xffu;
}

fn has(info: u32, flag: u32) -> bool {
    return (info & flag) != 0u;
}

// Moves with the melt or borders it: where positions and volumes change between neighbour
// rebuilds.
fn moved_near(info: u32) -> bool {
    return (info & (MOBILE | NEAR_LIQUID)) != 0u;
}
