// x += alpha p, r -= alpha q, z = r / diag; partials of r.z and r.r (for beta and the test).
#import index
#import params
#import reduce
#import reduce_entry

@group(0) @binding(1) var<storage, read> system: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read_write> x: array<f32>;
@group(0) @binding(3) var<storage, read_write> r: array<f32>;
@group(0) @binding(4) var<storage, read_write> z: array<f32>;
@group(0) @binding(5) var<storage, read> p: array<f32>;
@group(0) @binding(6) var<storage, read> q: array<f32>;
@group(0) @binding(7) var<storage, read_write> partials: array<vec4<f32>>;
@group(0) @binding(8) var<storage, read> solver: Solver;

fn reduce_skipped() -> bool {
    return solver.done != 0u;
}

fn per_particle(i: u32) -> vec4<f32> {
    let al = solver.alpha;
    x[i] = x[i] + al * p[i];
    let ri = r[i] - al * q[i];
    r[i] = ri;
    let zi = ri / system[i].x;
    z[i] = zi;
    return vec4<f32>(ri * zi, ri * ri, 0.0, 0.0);
}
