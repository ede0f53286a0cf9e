// The entry point of a kernel over all particles: one thread a particle, each calling the
// stage's `fn per_particle(i: u32)`.
#import index
#import params

@compute @workgroup_size(WG)
fn main(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let i = thread_index(gid, nwg);
    if (i < params.particles) {
        per_particle(i);
    }
}
