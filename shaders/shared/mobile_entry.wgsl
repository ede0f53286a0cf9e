// The entry point of a kernel over the moving particles: one thread a slot of the mobile list
// (flow.mobile of them), each calling the stage's `fn per_particle(i: u32)` with the particle
// i = mobile_idx[slot].
#import index
#import flow

@group(0) @binding(16) var<storage, read> mobile_idx: array<u32>;

@compute @workgroup_size(WG)
fn main(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let t = thread_index(gid, nwg);
    if (t < flow.mobile) {
        per_particle(mobile_idx[t]);
    }
}
