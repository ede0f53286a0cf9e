// Pressure and sound speed of the moving particles (see equation_of_state), against their
// current reference density (which flow_correct.wgsl moves); solids keep what flow_mark.wgsl
// and flow_wall_pressure.wgsl give them.
#import index
#import params
#import flags
#import material
#import flow
#import mobile_entry

@group(0) @binding(1) var<storage, read> vel: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read> info: array<u32>;
@group(0) @binding(3) var<storage, read> thermal: array<vec4<f32>>;
@group(0) @binding(4) var<storage, read_write> pc: array<vec2<f32>>;
@group(0) @binding(5) var<storage, read> rho_ref: array<f32>;

fn per_particle(i: u32) {
    if (rate_stage_skipped()) {
        return;
    }
    pc[i] = equation_of_state(materials[material_of(info[i])], vel[i].w, thermal[i].x, rho_ref[i],
                              true);
}
