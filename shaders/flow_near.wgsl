// Marks the solid particles that have a moving neighbour (NEAR_LIQUID): only they need a wall
// pressure each flow step. Run after every neighbour rebuild and every phase change.
#import index
#import cells
#import chunk
#import flags
#import chunk_entry

@group(0) @binding(3) var<storage, read_write> info: array<u32>;
@group(0) @binding(5) var<storage, read> nbr_offset: array<u32>;
@group(1) @binding(1) var<storage, read> nbr_list: array<u32>;

fn per_particle(i: u32) {
    let inf = info[i];
    var near = false;
    if (!has(inf, MOBILE)) {
        let span = chunk_entries(nbr_offset[i], nbr_offset[i + 1u]);
        for (var k = span.x; k < span.y; k = k + 1u) {
            let infj = info[entry_index(nbr_list[k])];
            if (has(infj, MOBILE) && !has(infj, REMOVED)) {
                near = true;
                break;
            }
        }
    }
    if (near) {
        info[i] = inf | NEAR_LIQUID;
    } else {
        info[i] = inf & ~NEAR_LIQUID;
    }
}
