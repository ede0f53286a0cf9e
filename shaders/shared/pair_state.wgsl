// A particle's state as its neighbours' conductances need it, one vec2 gather instead of the
// flags word and the vec4 thermal state (lavapipe pays per loaded component, and a load that
// only decides a branch costs as much as one that feeds the sum): (T, chi) with the flags
// folded into chi's bits. A removed particle holds the NaN pattern REMOVED_CHI; a fixed one its
// chi with the sign bit set (-0.0 for a chi of 0 keeps the flag).
// heat_state.wgsl (FIRST) writes it at a step's first pass; heat_coefficients.wgsl reads it.

const REMOVED_CHI: u32 = 0xffffffffu;

fn pair_state_of(info: u32, t: f32, chi: f32) -> vec2<f32> {
    if (has(info, REMOVED)) {
        return vec2<f32>(0.0, bitcast<f32>(REMOVED_CHI));
    }
    if (has(info, FIXED)) {
        return vec2<f32>(t, bitcast<f32>(bitcast<u32>(chi) | 0x80000000u));
    }
    return vec2<f32>(t, chi);
}

fn pair_removed(s: vec2<f32>) -> bool {
    return bitcast<u32>(s.y) == REMOVED_CHI;
}

fn pair_fixed(s: vec2<f32>) -> bool {
    return (bitcast<u32>(s.y) & 0x80000000u) != 0u;
}

fn pair_chi(s: vec2<f32>) -> f32 {
    return bitcast<f32>(bitcast<u32>(s.y) & 0x7fffffffu);
}
