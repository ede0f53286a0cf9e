// The geometric part of every pair's conductance, computed once per neighbour list:
//   geo_ij = -2 V_i V_j F_ij c_ij  (F = W'/r; c_ij the free-surface correction),
// so that a nonlinear pass only multiplies by the pair conductivity and the step.
// A fixed-temperature neighbour's pair is scaled by |r| / (part of r outside the fixed body):
// the boundary then sits at the body's face, not half a spacing inside it (exact for a
// linear profile: the ghost value is extrapolated to the face).
// SCOPE (prepare_scope.wgsl): all pairs, or only those with a particle whose correction may
// have changed (see heat_moments.wgsl); the rest keep their conductances.
#import index
#import cells
#import chunk
#import kernel
#import flags
#import heat
#import correction
#import chunk_entry
#import prepare_scope

@group(0) @binding(1) var<storage, read> pos: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read> vel: array<vec4<f32>>;
@group(0) @binding(3) var<storage, read> info: array<u32>;
@group(0) @binding(4) var<storage, read> corr: array<vec4<f32>>;
@group(0) @binding(5) var<storage, read> nbr_offset: array<u32>;
@group(0) @binding(6) var<storage, read> corr_cross: array<vec2<f32>>;
@group(1) @binding(1) var<storage, read> nbr_list: array<u32>;
@group(0) @binding(7) var<storage, read> near_removed: array<f32>;
@group(1) @binding(2) var<storage, read_write> geo: array<f32>;

// Fraction of the segment from p (outside the box) to q (inside it) that lies outside.
fn outside_fraction(p: vec3<f32>, q: vec3<f32>, lo: vec3<f32>, hi: vec3<f32>) -> f32 {
    let d = q - p;
    var t_in = 0.0;
    for (var a = 0; a < 3; a = a + 1) {
        if (abs(d[a]) > 1e-30) {
            let t0 = (lo[a] - p[a]) / d[a];
            let t1 = (hi[a] - p[a]) / d[a];
            t_in = max(t_in, min(t0, t1));
        }
    }
    return clamp(t_in, 0.05, 1.0);
}

fn per_particle(i: u32) {
    if (!may_touch_changed(i)) {
        return;
    }
    let span = chunk_entries(nbr_offset[i], nbr_offset[i + 1u]);
    let pi = pos[i];
    // V_i (-W'/r), grouped so that no partial product underflows f32 at micrometre spacings.
    let vi = pi.w / vel[i].w;
    let ai0 = corr[i];
    let ai1 = corr_cross[i];
    let inf_i = info[i];
    let fixed_i = has(inf_i, FIXED);
    let changed_i = may_have_changed(i);
    for (var k = span.x; k < span.y; k = k + 1u) {
        let e = nbr_list[k];
        let j = entry_index(e);
        if (!changed_i && !may_have_changed(j)) {
            continue;
        }
        let pj = pos[j];
        let shift = entry_shift(e);
        let qj = pj.xyz + shift;
        let r = pi.xyz - qj;
        let len = length(r);
        let dir = r / len;
        let cf = clamp(0.5 * (directional(ai0, ai1, dir)
                              + directional(corr[j], corr_cross[j], dir)),
                       0.0, MAX_PAIR_FACTOR);
        let vj = pj.w / vel[j].w;
        let infj = info[j];
        var g = -2.0 * (vi * kernel_dw_h(len, pair_h(inf_i, infj)) / len) * vj * cf;
        // The face correction applies to pairs of one free and one fixed particle, from
        // either side, so that geo stays symmetric.
        if (has(infj, FIXED) && !fixed_i) {
            let box = bodies[body_of(infj)];
            g = g / outside_fraction(pi.xyz, qj, box.min + shift, box.max + shift);
        } else if (fixed_i && !has(infj, FIXED)) {
            // i is the fixed one: its box is where i is, and the segment runs from j's image.
            let box = bodies[body_of(inf_i)];
            g = g / outside_fraction(qj, pi.xyz, box.min, box.max);
        }
        geo[k] = g;
    }
}
