// One workgroup folds flow_dt's partials: the step is the smallest any moving particle allows,
// cut so the clock lands exactly on its target (an output or a heat step); then the clock
// advances. With nothing moving, the clock jumps to its target.
#import params
#import fold
#import kahan
#import heat
#import flow

@group(0) @binding(1) var<storage, read> partials: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read_write> sim: SimState;

var<workgroup> stop: u32;

@compute @workgroup_size(RWG)
fn main(@builtin(local_invocation_id) lid: vec3<u32>) {
    if (lid.x == 0u) {
        stop = 0u;
        if (step_blocked()) {
            // The step does not run: halt the kernels after the clock too.
            atomicStore(&flow_flags[FLAG_HALT], 1u);
            stop = 1u;
        }
    }
    if (workgroupUniformLoad(&stop) != 0u) {
        return;
    }
    let s = fold(lid.x, partial_count(flow.mobile));
    if (lid.x != 0u) {
        return;
    }
    let left = sim.target_time - sim.time;
    var dt = left;
    if (s.y > 0.0) {
        sim.dt_allowed = -s.w;
        dt = min(-s.w, left);
    }
    // Within a thousandth of a step of the target counts as there.
    if (dt >= left * 0.999) {
        dt = left;
        atomicStore(&flow_flags[FLAG_TARGET], 1u);
    }
    dt = max(dt, 0.0);
    sim.dt_flow = dt;
    let tc = kahan_add(vec2<f32>(sim.time, sim.time_c), dt);
    sim.time = tc.x;
    sim.time_c = tc.y;
    sim.heat_elapsed = sim.heat_elapsed + dt;
    sim.flow_steps = sim.flow_steps + 1u;
    sim.kinetic = s.x;
    sim.mobile = s.y;
}
