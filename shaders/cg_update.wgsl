// x += alpha p, r -= alpha q, z = r / diag; partials of r.z and r.r (for beta and the test).
#import index
#import params
#import reduce

@group(0) @binding(1) var<storage, read> system: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read_write> x: array<f32>;
@group(0) @binding(3) var<storage, read_write> r: array<f32>;
@group(0) @binding(4) var<storage, read_write> z: array<f32>;
@group(0) @binding(5) var<storage, read> p: array<f32>;
@group(0) @binding(6) var<storage, read> q: array<f32>;
@group(0) @binding(7) var<storage, read_write> partials: array<vec4<f32>>;
@group(0) @binding(8) var<storage, read> solver: Solver;

@compute @workgroup_size(RWG)
fn main(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>,
        @builtin(num_workgroups) nwg: vec3<u32>) {
    if (solver.done != 0u) {
        return;
    }
    let g = group_index(wid, nwg);
    let al = solver.alpha;
    var v = vec4<f32>(0.0);
    for (var e = 0u; e < RSPAN; e = e + 1u) {
        let i = span_index(g, e, lid.x);
        if (i < params.particles) {
            x[i] = x[i] + al * p[i];
            let ri = r[i] - al * q[i];
            r[i] = ri;
            let zi = ri / system[i].x;
            z[i] = zi;
            v = v + vec4<f32>(ri * zi, ri * ri, 0.0, 0.0);
        }
    }
    let total = workgroup_reduce(lid.x, v);
    if (lid.x == 0u) {
        partials[g] = total;
    }
}
