// Start of a linear solve: x = 0, r = b, z = r / diag, p = z; partials of r.z and r.r.
#import index
#import params
#import reduce

@group(0) @binding(1) var<storage, read> system: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read_write> x: array<f32>;
@group(0) @binding(3) var<storage, read_write> r: array<f32>;
@group(0) @binding(4) var<storage, read_write> z: array<f32>;
@group(0) @binding(5) var<storage, read_write> p: array<f32>;
@group(0) @binding(6) var<storage, read_write> partials: array<vec4<f32>>;

@compute @workgroup_size(RWG)
fn main(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>,
        @builtin(num_workgroups) nwg: vec3<u32>) {
    let g = group_index(wid, nwg);
    var v = vec4<f32>(0.0);
    for (var e = 0u; e < RSPAN; e = e + 1u) {
        let i = span_index(g, e, lid.x);
        if (i < params.particles) {
            let s = system[i];
            let zi = s.y / s.x;
            x[i] = 0.0;
            r[i] = s.y;
            z[i] = zi;
            p[i] = zi;
            v = v + vec4<f32>(s.y * zi, s.y * s.y, 0.0, 0.0);
        }
    }
    let total = workgroup_reduce(lid.x, v);
    if (lid.x == 0u) {
        partials[g] = total;
    }
}
