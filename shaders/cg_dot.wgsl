// Partials of p.q (for alpha).
#import index
#import params
#import reduce

@group(0) @binding(1) var<storage, read> p: array<f32>;
@group(0) @binding(2) var<storage, read> q: array<f32>;
@group(0) @binding(3) var<storage, read_write> partials: array<vec4<f32>>;
@group(0) @binding(4) var<storage, read> solver: Solver;

@compute @workgroup_size(RWG)
fn main(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>,
        @builtin(num_workgroups) nwg: vec3<u32>) {
    if (solver.done != 0u) {
        return;
    }
    let g = group_index(wid, nwg);
    var v = vec4<f32>(0.0);
    for (var e = 0u; e < RSPAN; e = e + 1u) {
        let i = span_index(g, e, lid.x);
        if (i < params.particles) {
            v.x = v.x + p[i] * q[i];
        }
    }
    let total = workgroup_reduce(lid.x, v);
    if (lid.x == 0u) {
        partials[g] = total;
    }
}
