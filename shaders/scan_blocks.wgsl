// Exclusive prefix sum of each block of RWG elements, in place; the block's total goes to
// `block_sums`. Longer arrays scan the block sums the same way and add them back (scan_add).
#import scan

@group(0) @binding(2) var<storage, read_write> block_sums: array<u32>;

var<workgroup> tmp: array<u32, RWG>;

@compute @workgroup_size(RWG)
fn main(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>,
        @builtin(num_workgroups) nwg: vec3<u32>) {
    let block = group_index(wid, nwg);
    // A dispatch split over two dimensions may have a few spare workgroups.
    if (block * RWG >= sp.n) {
        return;
    }
    let i = block * RWG + lid.x;
    var v = 0u;
    if (i < sp.n) {
        v = data[i];
    }
    tmp[lid.x] = v;
    workgroupBarrier();
    for (var off = 1u; off < RWG; off = off << 1u) {
        var t = 0u;
        if (lid.x >= off) {
            t = tmp[lid.x - off];
        }
        workgroupBarrier();
        tmp[lid.x] = tmp[lid.x] + t;
        workgroupBarrier();
    }
    if (i < sp.n) {
        data[i] = tmp[lid.x] - v;
    }
    if (lid.x == RWG - 1u) {
        block_sums[block] = tmp[lid.x];
    }
}
