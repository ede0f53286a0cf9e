// Temperature at each probe point by Shepard interpolation over the particles within 2h:
// T(x) = sum_j V_j T_j W(x - x_j) / sum_j V_j W(x - x_j). NaN where no particle is near.
#import index
#import cells
#import kernel
#import flags

@group(0) @binding(1) var<storage, read> pos: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read> vel: array<vec4<f32>>;
@group(0) @binding(3) var<storage, read> info: array<u32>;
@group(0) @binding(4) var<storage, read> thermal: array<vec4<f32>>;
@group(0) @binding(5) var<storage, read> probe_pos: array<vec4<f32>>;
@group(0) @binding(6) var<storage, read_write> probe_value: array<f32>;

@compute @workgroup_size(WG)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let k = gid.x;
    if (k >= arrayLength(&probe_pos)) {
        return;
    }
    let x = probe_pos[k].xyz;
    let c = cell_coord(x);
    var num = 0.0;
    var den = 0.0;
    let segments = segment_count();
    for (var s = 0u; s < segments; s = s + 1u) {
        let seg = cell_segment(c, s);
        for (var j = seg.a; j < seg.b; j = j + 1u) {
            let infj = info[j];
            if (has(infj, REMOVED)) {
                continue;
            }
            let pj = pos[j];
            let w = kernel_w_h(length(x - (pj.xyz + seg.offset)), particle_h(infj));
            if (w > 0.0) {
                let vw = pj.w / vel[j].w * w;
                num = num + vw * thermal[j].x;
                den = den + vw;
            }
        }
    }
    var v = bitcast<f32>(0x7fc00000u);
    if (den > 0.0) {
        v = num / den;
    }
    probe_value[k] = v;
}
