// q = A p for the heat system: A_ii = diagonal, A_ij = -coef (per neighbour-list entry).
#import index
#import cells
#import chunk

@group(0) @binding(1) var<storage, read> system: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read> nbr_offset: array<u32>;
@group(0) @binding(3) var<storage, read> p: array<f32>;
@group(0) @binding(4) var<storage, read_write> q: array<f32>;
@group(0) @binding(5) var<storage, read> solver: Solver;
@group(1) @binding(1) var<storage, read> nbr_list: array<u32>;
@group(1) @binding(2) var<storage, read> coef: array<f32>;

@compute @workgroup_size(WG)
fn main(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    if (solver.done != 0u) {
        return;
    }
    let t = thread_index(gid, nwg);
    if (t >= chunk.count) {
        return;
    }
    let i = chunk.first + t;
    var s = system[i].x * p[i];
    let a = nbr_offset[i] - chunk.base;
    let b = nbr_offset[i + 1u] - chunk.base;
    for (var k = a; k < b; k = k + 1u) {
        s = s - coef[k] * p[entry_index(nbr_list[k])];
    }
    q[i] = s;
}
