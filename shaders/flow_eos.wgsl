// Pressure and sound speed of the moving particles (see equation_of_state); solids keep what
// flow_mark.wgsl and flow_wall_pressure.wgsl give them. A moving particle's
// reference density follows the one its temperature and liquid fraction give with the time
// constant flow.relax.x: a heat step may melt a particle whole, and the solid-liquid density
// difference (13% for the seed's iron) released at once is a pressure jump of order B that
// throws melt out at the sound speed; spread over a heat step it swells the melt.
#import index
#import params
#import flags
#import material
#import heat
#import flow

// Two pipelines: before the clock in a step (a pending rebuild stops it) and after.
override AFTER_CLOCK: bool = false;

@group(0) @binding(1) var<storage, read> vel: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read> info: array<u32>;
@group(0) @binding(3) var<storage, read> thermal: array<vec4<f32>>;
@group(0) @binding(4) var<storage, read_write> pc: array<vec2<f32>>;
@group(0) @binding(5) var<storage, read_write> rho_ref: array<f32>;
@group(0) @binding(8) var<storage, read> sim: SimState;
@group(0) @binding(16) var<storage, read> mobile_idx: array<u32>;

@compute @workgroup_size(WG)
fn main(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    if ((AFTER_CLOCK && halted()) || (!AFTER_CLOCK && step_blocked())) {
        return;
    }
    let t = thread_index(gid, nwg);
    if (t >= flow.counts.x) {
        return;
    }
    let i = mobile_idx[t];
    let m = materials[material_of(info[i])];
    let th = thermal[i];
    let goal = reference_density(m, th.x, th.w);
    let r = rho_ref[i] + (goal - rho_ref[i]) * min(sim.dt_flow / flow.relax.x, 1.0);
    rho_ref[i] = r;
    pc[i] = equation_of_state(m, vel[i].w, th.x, r, true);
}
