// One Jacobi sweep: r = b - A x, x_next = x + r / diag (written to `x_next`).
#import index
#import cells
#import chunk

@group(0) @binding(1) var<storage, read> system: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read> nbr_offset: array<u32>;
@group(0) @binding(3) var<storage, read> x: array<f32>;
@group(0) @binding(4) var<storage, read_write> r: array<f32>;
@group(0) @binding(5) var<storage, read_write> x_next: array<f32>;
@group(0) @binding(6) var<storage, read> solver: Solver;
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
    let s = system[i];
    var ax = s.x * x[i];
    let a = nbr_offset[i] - chunk.base;
    let b = nbr_offset[i + 1u] - chunk.base;
    for (var k = a; k < b; k = k + 1u) {
        ax = ax - coef[k] * x[entry_index(nbr_list[k])];
    }
    let ri = s.y - ax;
    r[i] = ri;
    x_next[i] = x[i] + ri / s.x;
}
