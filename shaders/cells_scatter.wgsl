// Counting sort, step 3 (after the scan of the counts): the sorted slot of every particle.
// perm[slot] = old index.
#import index
#import params
#import particle_entry

@group(0) @binding(1) var<storage, read> cell_start: array<u32>;
@group(0) @binding(2) var<storage, read> cell_of: array<u32>;
@group(0) @binding(3) var<storage, read> rank: array<u32>;
@group(0) @binding(4) var<storage, read_write> perm: array<u32>;

fn per_particle(i: u32) {
    perm[cell_start[cell_of[i]] + rank[i]] = i;
}
