// Partials of p.q (for alpha).
#import index
#import params
#import reduce
#import reduce_entry

@group(0) @binding(1) var<storage, read> p: array<f32>;
@group(0) @binding(2) var<storage, read> q: array<f32>;
@group(0) @binding(3) var<storage, read_write> partials: array<vec4<f32>>;
@group(0) @binding(4) var<storage, read> solver: Solver;

fn reduce_skipped() -> bool {
    return solver.done != 0u;
}

fn per_particle(i: u32) -> vec4<f32> {
    return vec4<f32>(p[i] * q[i], 0.0, 0.0, 0.0);
}
