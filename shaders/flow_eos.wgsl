// Pressure and sound speed of the moving particles (see equation_of_state), against their
// current reference density (which flow_correct.wgsl moves); solids keep what flow_mark.wgsl
// and flow_wall_pressure.wgsl give them.
#import index
#import params
#import flags
#import material
#import flow

// Two pipelines: before the clock in a step (a pending rebuild stops it) and after.
override AFTER_CLOCK: bool = false;

@group(0) @binding(1) var<storage, read> vel: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read> info: array<u32>;
@group(0) @binding(3) var<storage, read> thermal: array<vec4<f32>>;
@group(0) @binding(4) var<storage, read_write> pc: array<vec2<f32>>;
@group(0) @binding(5) var<storage, read> rho_ref: array<f32>;
@group(0) @binding(16) var<storage, read> mobile_idx: array<u32>;

@compute @workgroup_size(WG)
fn main(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    if ((AFTER_CLOCK && halted()) || (!AFTER_CLOCK && step_blocked())) {
        return;
    }
    let t = thread_index(gid, nwg);
    if (t >= flow.mobile) {
        return;
    }
    let i = mobile_idx[t];
    pc[i] = equation_of_state(materials[material_of(info[i])], vel[i].w, thermal[i].x, rho_ref[i],
                              true);
}
