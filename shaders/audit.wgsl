// Partials for outputs: x = sum of m (H - H0) over present particles (the stored energy change),
// y = liquid particles, z = fused particles, w = the highest temperature now.
#import index
#import params
#import flags
#import reduce
#import reduce_entry

@group(0) @binding(1) var<storage, read> pos: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read> enthalpy: array<vec2<f32>>;
@group(0) @binding(3) var<storage, read> enthalpy0: array<f32>;
@group(0) @binding(4) var<storage, read> info: array<u32>;
@group(0) @binding(5) var<storage, read> thermal: array<vec4<f32>>;
@group(0) @binding(7) var<storage, read_write> partials: array<vec4<f32>>;

fn reduce_skipped() -> bool {
    return false;
}

fn per_particle(i: u32) -> vec4<f32> {
    var c = REDUCE_ZERO;
    let inf = info[i];
    if (!has(inf, REMOVED)) {
        c.x = pos[i].w * (enthalpy[i].x - enthalpy0[i]);
        if (thermal[i].w >= 0.5 && !has(inf, FIXED)) {
            c.y = 1.0;
        }
    }
    if (has(inf, FUSED)) {
        c.z = 1.0;
    }
    if (!has(inf, REMOVED)) {
        c.w = thermal[i].x;
    }
    return c;
}
