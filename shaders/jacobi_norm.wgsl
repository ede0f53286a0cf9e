// After a Jacobi sweep: x = x_next, and partials of r.r for the convergence test.
#import index
#import params
#import reduce
#import reduce_entry

@group(0) @binding(1) var<storage, read_write> x: array<f32>;
@group(0) @binding(2) var<storage, read> r: array<f32>;
@group(0) @binding(3) var<storage, read> x_next: array<f32>;
@group(0) @binding(4) var<storage, read_write> partials: array<vec4<f32>>;
@group(0) @binding(5) var<storage, read> solver: Solver;

fn reduce_skipped() -> bool {
    return solver.done != 0u;
}

fn per_particle(i: u32) -> vec4<f32> {
    x[i] = x_next[i];
    let ri = r[i];
    return vec4<f32>(0.0, ri * ri, 0.0, 0.0);
}
