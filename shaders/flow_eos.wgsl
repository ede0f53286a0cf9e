// Pressure and sound speed of every particle (see equation_of_state).
#import index
#import params
#import flags
#import material
#import flow

@group(0) @binding(1) var<storage, read> vel: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read> info: array<u32>;
@group(0) @binding(3) var<storage, read> thermal: array<vec4<f32>>;
@group(0) @binding(4) var<storage, read_write> pc: array<vec2<f32>>;

@compute @workgroup_size(WG)
fn main(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    if (halted()) {
        return;
    }
    let i = thread_index(gid, nwg);
    if (i >= params.counts.x) {
        return;
    }
    let inf = info[i];
    pc[i] = equation_of_state(materials[material_of(inf)], vel[i].w, thermal[i].x, has(inf, MOBILE));
}
