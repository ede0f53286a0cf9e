// Counting sort, step 3 (after the scan of the counts): the sorted slot of every particle.
// perm[slot] = old index.
#import index
#import params

@group(0) @binding(1) var<storage, read> cell_start: array<u32>;
@group(0) @binding(2) var<storage, read> cell_of: array<u32>;
@group(0) @binding(3) var<storage, read> rank: array<u32>;
@group(0) @binding(4) var<storage, read_write> perm: array<u32>;

@compute @workgroup_size(WG)
fn main(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let i = thread_index(gid, nwg);
    if (i >= params.particles) {
        return;
    }
    perm[cell_start[cell_of[i]] + rank[i]] = i;
}
