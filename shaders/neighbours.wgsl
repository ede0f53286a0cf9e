// Neighbour lists (CSR) from the cell grid. Two pipelines from this file: FILL = false counts each
// particle's neighbours into `nbr_offset[i]` (then scanned into offsets); FILL = true writes the
// entries of particle i from `nbr_offset[i]` on. A neighbour is any other particle, or periodic
// image, closer than the search radius (with refined bodies, params.mixed_h: closer than the
// support of the pair's mean smoothing length, kernel.wgsl). Candidate order is fixed (cell segments in order, cell
// contents in sorted order), so lists are reproducible.
#import index
#import cells
#import chunk
#import chunk_entry
#import kernel

override FILL: bool = false;

@group(0) @binding(1) var<storage, read> pos: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read> info: array<u32>;
@group(0) @binding(3) var<storage, read_write> nbr_offset: array<u32>;
@group(1) @binding(1) var<storage, read_write> nbr_list: array<u32>;

fn per_particle(i: u32) {
    let pi = pos[i].xyz;
    let c = cell_coord(pi);
    let r2max = params.radius2;
    let mixed = params.mixed_h != 0u;
    var inf_i = 0u;
    if (mixed) {
        inf_i = info[i];
    }
    var k = 0u;
    if (FILL) {
        k = nbr_offset[i] - chunk.base;
    }
    var count = 0u;
    let segments = segment_count();
    for (var s = 0u; s < segments; s = s + 1u) {
        let seg = cell_segment(c, s);
        for (var j = seg.a; j < seg.b; j = j + 1u) {
            let d = pi - (pos[j].xyz + seg.offset);
            var r2 = r2max;
            if (mixed) {
                let support = 2.0 * pair_h(inf_i, info[j]);
                r2 = support * support;
            }
            if (dot(d, d) < r2 && j != i) {
                if (FILL) {
                    nbr_list[k] = j | seg.code;
                    k = k + 1u;
                }
                count = count + 1u;
            }
        }
    }
    if (!FILL) {
        nbr_offset[i] = count;
    }
}
