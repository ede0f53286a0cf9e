// Counting sort, step 1: each particle's cell, and its arrival rank within that cell.
#import index
#import cells
#import particle_entry

@group(0) @binding(1) var<storage, read> pos: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read_write> cell_count: array<atomic<u32>>;
@group(0) @binding(3) var<storage, read_write> cell_of: array<u32>;
@group(0) @binding(4) var<storage, read_write> rank: array<u32>;

fn per_particle(i: u32) {
    let c = cell_id(cell_coord(pos[i].xyz));
    cell_of[i] = c;
    rank[i] = atomicAdd(&cell_count[c], 1u);
}
