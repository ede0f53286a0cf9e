// The entry point of a kernel over the particles of a chunk (chunk.wgsl): one thread a
// particle, each calling the stage's `fn per_particle(slot: u32)` with its slot, chunk.first +
// its thread, in the array the chunk counts (the particles themselves, or the mobile or wall
// list that the stage reads the particle from).
#import index
#import chunk

@compute @workgroup_size(WG)
fn main(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let t = thread_index(gid, nwg);
    if (t < chunk.count) {
        per_particle(chunk.first + t);
    }
}

// The entries of the chunk's part of the neighbour list that belong to a particle whose list
// runs from `start` to `end` (offsets into the whole list): [x, y).
fn chunk_entries(start: u32, end: u32) -> vec2<u32> {
    return vec2<u32>(start - chunk.base, end - chunk.base);
}
