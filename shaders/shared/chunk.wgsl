// Neighbour lists can exceed one storage binding (128 MiB on lavapipe), so pair kernels run over
// chunks of particles, each binding the part of the list (and of per-pair arrays) it needs.

// struct Chunk: declared in Rust (src/neighbours/list.rs), emitted by the composer.

@group(1) @binding(0) var<uniform> chunk: Chunk;
