// Pressure that solid particles present to the liquid (after Adami, Hu and Adams 2012): the
// Shepard average of the moving neighbours' pressures, extrapolated hydrostatically to the solid
// particle, p_w = sum_f (p_f + rho_f g . (r_w - r_f)) W_wf / sum_f W_wf, never below p0: a
// wall that cannot hold the liquid's tension, as in the seed's model, where tension is only
// numerical. The solid itself does not move or compress; this is the boundary condition its
// liquid neighbours feel, for the solids next to moving particles (the index list wall_idx).
// WETTING (model "metal", where surface tension puts the melt in tension at a wetted solid,
// e.g. the suction of a meniscus): a solid that never melted presents the tension too. Clamped
// at p0 while its liquid neighbours pull, it pushed them off: the pair force from a uniform
// tension cancels only when the wall presents the same pressure, and with the wall at p0 the
// rest pulls the liquid away from it. A melt layer over a slot lost 61% of its mass out of
// the top that way at c0 = 10 m/s, 0.4% without the clamp (tests/suite/flow_melt.rs, which now
// runs at the sound speed `ebweld check` advises: nothing leaves). Resolidified metal
// keeps the clamp: its only guard against liquid coming too close is this pressure (the
// Lennard-Jones force acts from metal that never melted only), and a pull there let liquid in.
// With the laminar viscous term (VISCOUS) the same average of the velocities gives the no-slip
// ghost velocity a solid presents to its liquid neighbours (Adami et al. 2012):
// u_w = 2 u_solid - sum_f u_f W_wf / sum_f W_wf, with u_solid = 0.
// COMPACT: the moving neighbours come from the wall list (flow_wall_list.wgsl), in the order of
// the neighbour list, so the sums are the same to the bit; else from the whole neighbour list.
#import index
#import cells
#import chunk
#import kernel
#import flags
#import flow
#import chunk_entry

override VISCOUS: bool = false;
override COMPACT: bool = false;
override WETTING: bool = false;

@group(0) @binding(1) var<storage, read> pos: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read> vel: array<vec4<f32>>;
@group(0) @binding(3) var<storage, read> info: array<u32>;
@group(0) @binding(4) var<storage, read_write> pc: array<vec2<f32>>;
@group(0) @binding(5) var<storage, read> nbr_offset: array<u32>;
@group(0) @binding(7) var<storage, read_write> wall_vel: array<vec4<f32>>;
@group(0) @binding(17) var<storage, read> wall_idx: array<u32>;
@group(0) @binding(27) var<storage, read> wall_nbr_offset: array<u32>;
@group(0) @binding(28) var<storage, read> wall_nbr: array<u32>;
@group(1) @binding(1) var<storage, read> nbr_list: array<u32>;

fn per_particle(slot: u32) {
    if (rate_stage_skipped()) {
        return;
    }
    let i = wall_idx[slot];
    let pi = pos[i].xyz;
    var sw = 0.0;
    var sp = 0.0;
    var su = vec3<f32>(0.0);
    var span: vec2<u32>;
    if (COMPACT) {
        span = vec2<u32>(wall_nbr_offset[slot], wall_nbr_offset[slot + 1u]);
    } else {
        span = chunk_entries(nbr_offset[i], nbr_offset[i + 1u]);
    }
    for (var k = span.x; k < span.y; k = k + 1u) {
        var e = 0u;
        if (COMPACT) {
            e = wall_nbr[k];
        } else {
            e = nbr_list[k];
        }
        let j = entry_index(e);
        let infj = info[j];
        if (!has(infj, MOBILE) || has(infj, REMOVED)) {
            continue;
        }
        let d = pi - (pos[j].xyz + entry_shift(e));
        let w = kernel_w(length(d));
        if (w > 0.0) {
            sw = sw + w;
            let vj = vel[j];
            sp = sp + (pc[j].x + vj.w * dot(flow.gravity, d)) * w;
            if (VISCOUS) {
                su = su + vj.xyz * w;
            }
        }
    }
    let p0 = flow.ambient_pressure;
    var p = p0;
    if (sw > 0.0) {
        p = sp / sw;
        if (!WETTING || has(info[i], FUSED)) {
            p = max(p, p0);
        }
        if (VISCOUS) {
            wall_vel[i] = vec4<f32>(-su / sw, 0.0);
        }
    }
    pc[i] = vec2<f32>(p, pc[i].y);
}
