// Neighbour lists can exceed one storage binding (128 MiB on lavapipe), so pair kernels run over
// chunks of particles, each binding the part of the list (and of per-pair arrays) it needs.

struct Chunk {
    // first particle of the chunk, particles in it, first list entry of the bound range
    first: u32,
    count: u32,
    base: u32,
    _pad: u32,
}

@group(1) @binding(0) var<uniform> chunk: Chunk;
