// Index lists for the flow, step 1 (after rebuilds and phase changes): marks the moving
// particles and the solids next to them; solids get the ambient pressure, which
// flow_wall_pressure.wgsl then replaces next to the liquid.
#import index
#import params
#import flags
#import flow
#import particle_entry

@group(0) @binding(3) var<storage, read> info: array<u32>;
@group(0) @binding(4) var<storage, read_write> pc: array<vec2<f32>>;
@group(0) @binding(14) var<storage, read_write> mark_mobile: array<u32>;
@group(0) @binding(15) var<storage, read_write> mark_wall: array<u32>;

fn per_particle(i: u32) {
    let inf = info[i];
    let present = !has(inf, REMOVED);
    let mobile = present && has(inf, MOBILE);
    mark_mobile[i] = select(0u, 1u, mobile);
    mark_wall[i] = select(0u, 1u, present && !mobile && has(inf, NEAR_LIQUID));
    if (!mobile) {
        pc[i] = vec2<f32>(flow.ambient_pressure, flow.sound_speed);
    }
}
