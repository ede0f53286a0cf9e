// Corrector: u = u^n + dt/2 (a^n + a*), rho likewise, r = r^n + dt/2 (u^n + u); on periodic
// axes positions wrap at the next cell sort (cells_count.wgsl), not here. VERLET: r stays
// where the predictor put it (r^n + dt u^n + dt^2/2 a^n, velocity Verlet), and a* serves as
// the next step's a^n. The reference density moves towards the one the particle's temperature and
// liquid fraction give, with the time constant flow.relax_time: a heat step may melt a particle
// whole, and the solid-liquid density difference (13% for the seed's iron) released at once is
// a pressure jump of order B that throws melt out at the sound speed; spread over 20 acoustic
// times it swells the melt. A particle that is not a number stops the run. One that leaves the
// domain is an outflow (spatter, or melt running out of an open side): it stays where it
// crossed the boundary, removed, and the run books its mass and energy (Simulation::audit).
// One that moved more than half the list's skin since the lists were built asks for a rebuild.
// With the density by continuity the pressure and sound speed at the new state follow here, so
// the next step's rates need no flow_eos.wgsl.
#import index
#import params
#import heat
#import material
#import flags
#import flow
#import mobile_entry

@group(0) @binding(1) var<storage, read_write> pos: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read_write> vel: array<vec4<f32>>;
@group(0) @binding(3) var<storage, read_write> info: array<u32>;
@group(0) @binding(4) var<storage, read_write> pc: array<vec2<f32>>;
@group(0) @binding(5) var<storage, read_write> rho_ref: array<f32>;
@group(0) @binding(7) var<storage, read> thermal: array<vec4<f32>>;
@group(0) @binding(6) var<storage, read> acc: array<vec4<f32>>;
@group(0) @binding(8) var<storage, read> sim: SimState;
@group(0) @binding(9) var<storage, read> pos0: array<vec4<f32>>;
@group(0) @binding(10) var<storage, read> vel0: array<vec4<f32>>;
@group(0) @binding(11) var<storage, read> acc0: array<vec4<f32>>;
@group(0) @binding(12) var<storage, read> pos_build: array<vec4<f32>>;
@group(0) @binding(13) var<storage, read> id: array<u32>;

// A value that is not a finite number (error code 1), and the particle.
fn fail(i: u32) {
    if (atomicCompareExchangeWeak(&flow_flags[FLAG_ERROR], 0u, 1u).exchanged) {
        atomicStore(&flow_flags[FLAG_PARTICLE], id[i] + 1u);
    }
}

override VERLET: bool = false;

fn per_particle(i: u32) {
    // Stopped, or left the domain earlier in this batch (the lists drop it after the batch).
    if (halted() || has(info[i], REMOVED)) {
        return;
    }
    let dt = sim.dt_flow;
    let v0 = vel0[i];
    let a0 = acc0[i];
    let a = acc[i];
    let u = v0.xyz + 0.5 * dt * (a0.xyz + a.xyz);
    var rho = vel[i].w;
    if (flow.summation == 0u) {
        rho = v0.w + 0.5 * dt * (a0.w + a.w);
    }
    var p = pos0[i].xyz + 0.5 * dt * (v0.xyz + u);
    if (VERLET) {
        p = pos[i].xyz;
    }
    let len = params.length.xyz;
    vel[i] = vec4<f32>(u, rho);
    pos[i] = vec4<f32>(p, pos0[i].w);
    let th = thermal[i];
    let mat = materials[material_of(info[i])];
    let goal = reference_density(mat, th.x, th.w);
    let reference = rho_ref[i] + (goal - rho_ref[i]) * min(dt / flow.relax_time, 1.0);
    rho_ref[i] = reference;
    if (flow.summation == 0u) {
        pc[i] = equation_of_state(mat, rho, th.x, reference, true);
    }
    let ok = finite(p.x) && finite(p.y) && finite(p.z) && finite(u.x) && finite(u.y)
        && finite(u.z) && finite(rho) && rho > 0.0;
    if (!ok) {
        fail(i);
        return;
    }
    // Periodic axes wrap at the next sort (cells_count.wgsl), not here: only the others bound.
    var outside = false;
    for (var k = 0; k < 3; k = k + 1) {
        outside = outside || (params.periodic[k] == 0u && (p[k] < 0.0 || p[k] > len[k]));
    }
    if (outside) {
        info[i] = info[i] | REMOVED | OUTFLOW;
        pos[i] = vec4<f32>(clamp(p, vec3<f32>(0.0), len), pos0[i].w);
        vel[i] = vec4<f32>(0.0, 0.0, 0.0, rho);
        atomicAdd(&flow_flags[FLAG_OUTFLOWS], 1u);
        return;
    }
    // Displacement since the lists were built (no particle wraps in between).
    let d = p - pos_build[i].xyz;
    if (dot(d, d) > flow.rebuild_displacement2) {
        atomicStore(&flow_flags[FLAG_PENDING], 1u);
    }
}
