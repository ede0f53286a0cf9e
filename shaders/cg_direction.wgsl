// p = z + beta p.
#import index
#import params

@group(0) @binding(1) var<storage, read> z: array<f32>;
@group(0) @binding(2) var<storage, read_write> p: array<f32>;
@group(0) @binding(3) var<storage, read> solver: Solver;

@compute @workgroup_size(WG)
fn main(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    if (solver.done != 0u) {
        return;
    }
    let i = thread_index(gid, nwg);
    if (i < params.particles) {
        p[i] = z[i] + solver.beta * p[i];
    }
}
