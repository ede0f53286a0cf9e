// Adds each block's scanned offset to its elements (second half of the multi-level scan).
#import scan

@group(0) @binding(2) var<storage, read> block_sums: array<u32>;

@compute @workgroup_size(RWG)
fn main(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>,
        @builtin(num_workgroups) nwg: vec3<u32>) {
    let block = group_index(wid, nwg);
    let i = block * RWG + lid.x;
    if (i < sp.n) {
        data[i] = data[i] + block_sums[block];
    }
}
