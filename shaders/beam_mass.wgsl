// Partials of the mass inside the beam cone this heat step (free, present particles only).
#import index
#import params
#import flags
#import reduce
#import heat

@group(0) @binding(1) var<storage, read> pos: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read> info: array<u32>;
@group(0) @binding(3) var<storage, read> sim: SimState;
@group(0) @binding(4) var<storage, read_write> partials: array<vec4<f32>>;

@compute @workgroup_size(RWG)
fn main(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>,
        @builtin(num_workgroups) nwg: vec3<u32>) {
    let g = group_index(wid, nwg);
    var v = vec4<f32>(0.0);
    for (var e = 0u; e < RSPAN; e = e + 1u) {
        let i = span_index(g, e, lid.x);
        if (i < params.counts.x) {
            var c = vec4<f32>(0.0);
            let inf = info[i];
            let p = pos[i];
            let t0 = step_start(sim.time, sim.dt_heat);
            let xc = beam_axis_at(t0, sim.dt_heat);
            if (!has(inf, FIXED) && !has(inf, REMOVED) && in_cone(p.xyz, xc)) {
                c.x = p.w;
            }
            v = combine(v, c);
        }
    }
    let total = workgroup_reduce(lid.x, v);
    if (lid.x == 0u) {
        partials[g] = total;
    }
}
