// Bindings shared by the two halves of the multi-level prefix scan.
#import index

// struct ScanParams: declared in Rust (src/gpu/scan.rs), emitted by the composer.

@group(0) @binding(0) var<uniform> sp: ScanParams;
@group(0) @binding(1) var<storage, read_write> data: array<u32>;
