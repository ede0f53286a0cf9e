// The entry point of a reduction over all particles (reduce.wgsl): each thread combines the
// values `fn per_particle(i: u32) -> vec4<f32>` of the stage returns for RSPAN particles, the
// workgroup combines its threads', and invocation 0 writes the result to the stage's
// `partials[group]`. The stage's `fn reduce_skipped() -> bool` (uniform) skips the whole
// dispatch, partials untouched (a converged solve).
#import index
#import params
#import reduce

@compute @workgroup_size(RWG)
fn main(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>,
        @builtin(num_workgroups) nwg: vec3<u32>) {
    if (reduce_skipped()) {
        return;
    }
    let g = group_index(wid, nwg);
    var v = REDUCE_ZERO;
    for (var e = 0u; e < RSPAN; e = e + 1u) {
        let i = span_index(g, e, lid.x);
        if (i < params.particles) {
            v = combine(v, per_particle(i));
        }
    }
    let total = workgroup_reduce(lid.x, v);
    if (lid.x == 0u) {
        partials[g] = total;
    }
}
