// The first pass's starting temperature change, from the steps before: the beam's deposit this
// step (known exactly) plus the conducted change extrapolated from the last two steps' (dh_prev,
// heat_error.wgsl), divided by the linearised capacity: x = p = that; cg_spmv (GUESS) then
// forms q = A x and cg_init (GUESS) r = b - q. Where the field changes smoothly from step to step
// the solve starts close to its answer and needs fewer iterations to reach the same
// |r| <= tol |b|. 0 at fixed and removed particles.
#import index
#import params
#import flags
#import particle_entry
#import heat_guess

@group(0) @binding(1) var<storage, read> pos: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read> info: array<u32>;
@group(0) @binding(3) var<storage, read> thermal: array<vec4<f32>>;
@group(0) @binding(4) var<storage, read> sim: SimState;
@group(0) @binding(5) var<storage, read> beam_share: array<f32>;
@group(0) @binding(6) var<storage, read> dh_prev: array<vec2<f32>>;
@group(0) @binding(7) var<storage, read_write> x: array<f32>;
@group(0) @binding(8) var<storage, read_write> p: array<f32>;

fn per_particle(i: u32) {
    var xi = 0.0;
    let inf = info[i];
    if (!has(inf, FIXED) && !has(inf, REMOVED)) {
        xi = enthalpy_guess(i) / thermal[i].y;
    }
    x[i] = xi;
    p[i] = xi;
}
