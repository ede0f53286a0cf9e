// The entry point of a kernel over the particles of a chunk (chunk.wgsl): one thread a
// particle, each calling the stage's `fn per_particle(slot: u32)` with its slot, chunk.first +
// its thread, in the array the chunk counts (the particles themselves, or the wall list that the
// stage reads the particle from; the moving particles' rate stages use mobile_chunk_entry).
#import index
#import chunk

@compute @workgroup_size(WG)
fn main(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let t = thread_index(gid, nwg);
    if (t < chunk.count) {
        per_particle(chunk.first + t);
    }
}
