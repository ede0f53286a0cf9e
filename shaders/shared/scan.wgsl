// Bindings shared by the two halves of the multi-level prefix scan.
#import index

struct ScanParams {
    // elements at this level
    n: u32,
    _pad0: u32,
    _pad1: u32,
    _pad2: u32,
}

@group(0) @binding(0) var<uniform> sp: ScanParams;
@group(0) @binding(1) var<storage, read_write> data: array<u32>;
