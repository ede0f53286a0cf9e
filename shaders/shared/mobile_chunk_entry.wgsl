// The entry point of a rate stage's pair kernel over the moving particles of a chunk
// (chunk.wgsl): nothing where the step's clock skips the stage (rate_stage_skipped, flow.wgsl);
// else one thread a slot, chunk.first + its thread, of the mobile list, each calling the stage's
// `fn per_particle(i: u32)` with the particle i = mobile_idx[slot].
#import index
#import chunk
#import flow

@group(0) @binding(16) var<storage, read> mobile_idx: array<u32>;

@compute @workgroup_size(WG)
fn main(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let t = thread_index(gid, nwg);
    if (t < chunk.count) {
        if (rate_stage_skipped()) {
            return;
        }
        per_particle(mobile_idx[chunk.first + t]);
    }
}
