// Partials for outputs: x = sum of m (H - H0) over present particles (the stored energy change),
// y = liquid particles, z = fused particles, w = the highest temperature now.
#import index
#import params
#import flags
#import reduce

@group(0) @binding(1) var<storage, read> pos: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read> enthalpy: array<vec2<f32>>;
@group(0) @binding(3) var<storage, read> enthalpy0: array<f32>;
@group(0) @binding(4) var<storage, read> info: array<u32>;
@group(0) @binding(5) var<storage, read> thermal: array<vec4<f32>>;
@group(0) @binding(7) var<storage, read_write> partials: array<vec4<f32>>;

@compute @workgroup_size(RWG)
fn main(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>,
        @builtin(num_workgroups) nwg: vec3<u32>) {
    let g = group_index(wid, nwg);
    var v = REDUCE_ZERO;
    for (var e = 0u; e < RSPAN; e = e + 1u) {
        let i = span_index(g, e, lid.x);
        if (i < params.particles) {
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
            v = combine(v, c);
        }
    }
    let total = workgroup_reduce(lid.x, v);
    if (lid.x == 0u) {
        partials[g] = total;
    }
}
