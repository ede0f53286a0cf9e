// Counting sort, step 1: each particle's cell, and its arrival rank within that cell.
#import index
#import cells

@group(0) @binding(1) var<storage, read> pos: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read_write> cell_count: array<atomic<u32>>;
@group(0) @binding(3) var<storage, read_write> cell_of: array<u32>;
@group(0) @binding(4) var<storage, read_write> rank: array<u32>;

@compute @workgroup_size(WG)
fn main(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let i = thread_index(gid, nwg);
    if (i >= params.particles) {
        return;
    }
    let c = cell_id(cell_coord(pos[i].xyz));
    cell_of[i] = c;
    rank[i] = atomicAdd(&cell_count[c], 1u);
}
