// Marks where the free-surface geometry may have changed after the last heat step boiled
// particles off (LEFT_NOW, heat_finish.wgsl), by scatter from the few that left, not by a
// search of every list: RING 1, each particle that left marks itself and its neighbours 1 (only
// their corrections changed); RING 2, each particle marked 1 marks its unmarked neighbours 2
// (their own correction stands, but a pair with a 1 changed). The rest, 0, keep every pair.
// near_removed is cleared before RING 1 and is the linear solve's scratch z, free between
// solves (prepare_scope.wgsl reads it). Lists are symmetric, so "a neighbour of" is both ways;
// every write in a pass stores the same value, and RING 2 never overwrites a 1, so no order of
// threads changes the marks.
#import index
#import cells
#import chunk
#import flags
#import chunk_entry

override RING: u32 = 1u;

@group(0) @binding(1) var<storage, read> info: array<u32>;
@group(0) @binding(2) var<storage, read> nbr_offset: array<u32>;
@group(0) @binding(3) var<storage, read_write> near_removed: array<f32>;
@group(1) @binding(1) var<storage, read> nbr_list: array<u32>;

fn per_particle(i: u32) {
    let span = chunk_entries(nbr_offset[i], nbr_offset[i + 1u]);
    if (RING == 1u) {
        if (!has(info[i], LEFT_NOW)) {
            return;
        }
        near_removed[i] = 1.0;
        for (var k = span.x; k < span.y; k = k + 1u) {
            near_removed[entry_index(nbr_list[k])] = 1.0;
        }
        return;
    }
    if (near_removed[i] != 1.0) {
        return;
    }
    for (var k = span.x; k < span.y; k = k + 1u) {
        let j = entry_index(nbr_list[k]);
        if (near_removed[j] == 0.0) {
            near_removed[j] = 2.0;
        }
    }
}
