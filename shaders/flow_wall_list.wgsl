// The wall list: each solid next to the melt (a slot of wall_idx) and the entries of its moving
// neighbours, in the order of its neighbour list, so that the wall pressure
// (flow_wall_pressure.wgsl, COMPACT) visits only them. Most of a solid's neighbours are solid:
// scanning its whole list cost two loads an entry at every evaluation of every flow step, where
// this list is remade only at a compaction (a rebuild or a phase change). Two pipelines:
// FILL = false counts the entries into wall_nbr_offset[slot] (then scanned into offsets);
// FILL = true copies them from wall_nbr_offset[slot] on.
#import index
#import cells
#import chunk
#import flags
#import chunk_entry

override FILL: bool = false;

@group(0) @binding(3) var<storage, read> info: array<u32>;
@group(0) @binding(5) var<storage, read> nbr_offset: array<u32>;
@group(0) @binding(17) var<storage, read> wall_idx: array<u32>;
@group(0) @binding(27) var<storage, read_write> wall_nbr_offset: array<u32>;
@group(0) @binding(28) var<storage, read_write> wall_nbr: array<u32>;
@group(1) @binding(1) var<storage, read> nbr_list: array<u32>;

fn per_particle(slot: u32) {
    let i = wall_idx[slot];
    var k = 0u;
    if (FILL) {
        k = wall_nbr_offset[slot];
    }
    var count = 0u;
    let span = chunk_entries(nbr_offset[i], nbr_offset[i + 1u]);
    for (var m = span.x; m < span.y; m = m + 1u) {
        let e = nbr_list[m];
        let infj = info[entry_index(e)];
        if (has(infj, MOBILE) && !has(infj, REMOVED)) {
            if (FILL) {
                wall_nbr[k] = e;
                k = k + 1u;
            }
            count = count + 1u;
        }
    }
    if (!FILL) {
        wall_nbr_offset[slot] = count;
    }
}
