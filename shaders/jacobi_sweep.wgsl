// One Jacobi sweep: r = b - A x, x_next = x + r / diag (written to `x_next`).
#import index
#import cells
#import chunk
#import chunk_entry

@group(0) @binding(1) var<storage, read> system: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read> nbr_offset: array<u32>;
@group(0) @binding(3) var<storage, read> x: array<f32>;
@group(0) @binding(4) var<storage, read_write> r: array<f32>;
@group(0) @binding(5) var<storage, read_write> x_next: array<f32>;
@group(0) @binding(6) var<storage, read> solver: Solver;
@group(1) @binding(1) var<storage, read> nbr_list: array<u32>;
@group(1) @binding(2) var<storage, read> coef: array<f32>;

fn per_particle(i: u32) {
    if (solver.done != 0u) {
        return;
    }
    let s = system[i];
    var ax = s.x * x[i];
    let span = chunk_entries(nbr_offset[i], nbr_offset[i + 1u]);
    for (var k = span.x; k < span.y; k = k + 1u) {
        ax = ax - coef[k] * x[entry_index(nbr_list[k])];
    }
    let ri = s.y - ax;
    r[i] = ri;
    x_next[i] = x[i] + ri / s.x;
}
