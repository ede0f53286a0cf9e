// Counting sort, step 4: atomics give arrival order, which varies from run to run; sorting each
// cell's slots by old index makes the order, and so every sum over neighbours, reproducible.
#import index
#import params

@group(0) @binding(1) var<storage, read> cell_start: array<u32>;
@group(0) @binding(2) var<storage, read_write> perm: array<u32>;

@compute @workgroup_size(WG)
fn main(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let c = thread_index(gid, nwg);
    if (c >= params.cells) {
        return;
    }
    let a = cell_start[c];
    let b = cell_start[c + 1u];
    for (var k = a + 1u; k < b; k = k + 1u) {
        let v = perm[k];
        var m = k;
        loop {
            if (m <= a) { break; }
            let u = perm[m - 1u];
            if (u <= v) { break; }
            perm[m] = u;
            m = m - 1u;
        }
        perm[m] = v;
    }
}
