// Marks the solid particles that have a moving neighbour (NEAR_LIQUID): only they need a wall
// pressure each flow step. Run after every neighbour rebuild and every phase change.
#import index
#import cells
#import chunk
#import flags

@group(0) @binding(3) var<storage, read_write> info: array<u32>;
@group(0) @binding(5) var<storage, read> nbr_offset: array<u32>;
@group(1) @binding(1) var<storage, read> nbr_list: array<u32>;

@compute @workgroup_size(WG)
fn main(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let t = thread_index(gid, nwg);
    if (t >= chunk.count) {
        return;
    }
    let i = chunk.first + t;
    let inf = info[i];
    var near = false;
    if (!has(inf, MOBILE)) {
        let a = nbr_offset[i] - chunk.base;
        let b = nbr_offset[i + 1u] - chunk.base;
        for (var k = a; k < b; k = k + 1u) {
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
