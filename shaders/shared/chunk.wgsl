// Neighbour lists can exceed one storage binding (128 MiB on lavapipe), so pair kernels run over
// chunks of particles, each binding the part of the list (and of per-pair arrays) it needs.

// struct Chunk: declared in Rust (src/neighbours/list.rs), emitted by the composer.

@group(1) @binding(0) var<uniform> chunk: Chunk;

// The entries of the chunk's part of the neighbour list that belong to a particle whose list
// runs from `start` to `end` (offsets into the whole list): [x, y).
fn chunk_entries(start: u32, end: u32) -> vec2<u32> {
    return vec2<u32>(start - chunk.base, end - chunk.base);
}
