// p = z + beta p.
#import index
#import params
#import particle_entry

@group(0) @binding(1) var<storage, read> z: array<f32>;
@group(0) @binding(2) var<storage, read_write> p: array<f32>;
@group(0) @binding(3) var<storage, read> solver: Solver;

fn per_particle(i: u32) {
    if (solver.done != 0u) {
        return;
    }
    p[i] = z[i] + solver.beta * p[i];
}
