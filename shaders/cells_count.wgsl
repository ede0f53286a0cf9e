// Counting sort, step 1: each particle's cell, and its arrival rank within that cell.
// Positions wrap onto periodic axes here, at the sort, and nowhere else: a list entry names the
// image (shift) of its neighbour as the build found it, so a particle that wrapped between two
// builds would be seen a whole period away by every entry that names it, and its pairs across
// the seam would drop out until the next build (flow_correct.wgsl keeps positions unwrapped:
// between builds a particle moves less than the skin, so it stays within a skin of the domain).
#import index
#import cells
#import particle_entry

@group(0) @binding(1) var<storage, read_write> pos: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read_write> cell_count: array<atomic<u32>>;
@group(0) @binding(3) var<storage, read_write> cell_of: array<u32>;
@group(0) @binding(4) var<storage, read_write> rank: array<u32>;

fn per_particle(i: u32) {
    var p = pos[i];
    if (params.any_periodic == 1u) {
        let len = params.length.xyz;
        let before = p.xyz;
        for (var k = 0; k < 3; k = k + 1) {
            if (params.periodic[k] == 1u) {
                p[k] = p[k] - len[k] * floor(p[k] / len[k]);
            }
        }
        if (any(p.xyz != before)) {
            pos[i] = p;
        }
    }
    let c = cell_id(cell_coord(p.xyz));
    cell_of[i] = c;
    rank[i] = atomicAdd(&cell_count[c], 1u);
}
