// Predictor: u* = u^n + dt a^n, rho* = rho^n + dt (d rho/dt)^n, r* = r^n + dt u^n; the state at
// the step's start is kept for the corrector. VERLET: r* = r^n + dt u^n + dt^2/2 a^n, the
// step's final position (velocity Verlet; the corrector keeps it). With the density by
// continuity the predicted particle's pressure and sound speed follow here (flow_eos.wgsl's
// equation of state, one dispatch less a step).
#import index
#import material
#import params
#import heat
#import flow
#import mobile_entry

@group(0) @binding(1) var<storage, read_write> pos: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read_write> vel: array<vec4<f32>>;
@group(0) @binding(3) var<storage, read> info: array<u32>;
@group(0) @binding(4) var<storage, read_write> pc: array<vec2<f32>>;
@group(0) @binding(5) var<storage, read> rho_ref: array<f32>;
@group(0) @binding(7) var<storage, read> thermal: array<vec4<f32>>;
@group(0) @binding(6) var<storage, read> acc: array<vec4<f32>>;
@group(0) @binding(8) var<storage, read> sim: SimState;
@group(0) @binding(9) var<storage, read_write> pos0: array<vec4<f32>>;
@group(0) @binding(10) var<storage, read_write> vel0: array<vec4<f32>>;
@group(0) @binding(11) var<storage, read_write> acc0: array<vec4<f32>>;

override VERLET: bool = false;

fn per_particle(i: u32) {
    // Stopped, or left the domain (flow_correct.wgsl): it stays where it crossed the boundary.
    if (halted() || has(info[i], REMOVED)) {
        return;
    }
    let dt = sim.dt_flow;
    let p = pos[i];
    let v = vel[i];
    let a = acc[i];
    pos0[i] = p;
    vel0[i] = v;
    acc0[i] = a;
    var rho = v.w;
    if (flow.summation == 0u) {
        rho = rho + dt * a.w;
        pc[i] = equation_of_state(materials[material_of(info[i])], rho, thermal[i].x, rho_ref[i],
                                  true);
    }
    vel[i] = vec4<f32>(v.xyz + dt * a.xyz, rho);
    var r = p.xyz + dt * v.xyz;
    if (VERLET) {
        r = r + (0.5 * dt * dt) * a.xyz;
    }
    pos[i] = vec4<f32>(r, p.w);
}
