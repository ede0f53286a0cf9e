// Melt-flow parameters and the flow's control flags (Rust: flow::gpu_types). Importing this file
// binds the parameters at group 0 binding 25 and the flags at 26.
#import flags
#import material

struct FlowParams {
    // artificial sound speed c0 (m/s), Courant number K
    sound_speed: f32,
    courant: f32,
    // Lennard-Jones strength D (m^2/s^2) and range r0 (m)
    lj_strength: f32,
    lj_range: f32,
    // (m/s^2); ambient pressure p0 (Pa)
    gravity: vec3<f32>,
    ambient_pressure: f32,
    // the artificial viscosity's alpha, beta, eps
    alpha: f32,
    beta: f32,
    eps: f32,
    // (skin / 2)^2: the squared displacement after which neighbour lists are rebuilt (m^2)
    rebuild_displacement2: f32,
    // density by summation (1) or continuity (0); vapour as gas (1)
    summation: u32,
    vapour_gas: u32,
    // Tait exponent of the liquid; ratio of specific heats of the vapour
    tait_gamma: f32,
    gas_gamma: f32,
    // time over which a particle's reference density follows a change of its thermal state
    // (s): 20 acoustic times h / c0, whatever the heat step
    relax_time: f32,
    // moving particles, solid particles next to them (the lengths of the index lists the flow
    // kernels run over)
    mobile: u32,
    walls: u32,
    // the viscous and capillary step limit (s), 0: none (model "metal": 0.125 h^2 / nu and
    // 0.25 sqrt(rho h^3 / (2 pi sigma)))
    dt_limit: f32,
    // the vapour's squared sound speed at boiling (m^2/s^2): its gas constant is capped at
    // vapour_c2 / (gamma T_b)
    vapour_c2: f32,
    _pad0: u32,
    _pad1: u32,
    _pad2: u32,
}

// flow_flags[0]: a rebuild is pending (set during a step by the corrector); [1]: halted (no
// further flow kernel of this submission runs); [2]: error code (1: not a number); [3]: 1 + the
// input index of the particle at fault; [4]: the clock reached its target; [5]: particles
// that left the domain in this submission (outflow, flow_correct.wgsl). A step's kernels before the clock do not start while a rebuild is pending, the
// target reached or an error raised; the clock then halts the rest, so a step either runs
// whole or not at all. The slots (FLAG_PENDING, FLAG_HALT, FLAG_ERROR, FLAG_PARTICLE,
// FLAG_TARGET, FLAG_OUTFLOWS) come from Rust (shared_constants.rs) in the composed prelude.

@group(0) @binding(25) var<uniform> flow: FlowParams;
@group(0) @binding(26) var<storage, read_write> flow_flags: array<atomic<u32>, 8>;

// For kernels after the clock in a step.
fn halted() -> bool {
    return atomicLoad(&flow_flags[FLAG_HALT]) != 0u || atomicLoad(&flow_flags[FLAG_ERROR]) != 0u;
}

// For kernels before the clock: also a pending rebuild or a reached target stops them.
fn step_blocked() -> bool {
    return halted() || atomicLoad(&flow_flags[FLAG_PENDING]) != 0u
        || atomicLoad(&flow_flags[FLAG_TARGET]) != 0u;
}

// Particle index of thread t of a kernel over the moving particles.

// Reference density of the liquid (DESIGN decision 2): rho* - A (T - T_m) above melting. On the
// melting plateau, where a particle starts to flow at half molten, it goes from the solid
// density to rho* as the second half of its latent heat goes in, so melting swells the melt
// gradually instead of releasing the solid-liquid density difference as a pressure jump.
fn reference_density(m: Material, t: f32, f: f32) -> f32 {
    let rho_star = m.gas.w;
    if (f < 1.0) {
        let s = clamp(2.0 * f - 1.0, 0.0, 1.0);
        return mix(m.gas.z, rho_star, s);
    }
    return rho_star - m.extra.x * max(t - m.melt.x, 0.0);
}

// Pressure (x, Pa) and sound speed (y, m/s) of a particle. Liquid: Tait in density against the
// particle's current reference density (see flow_eos.wgsl),
//   p = B ((rho / rho_ref)^gamma - 1) + p0,  B = rho* c0^2 / gamma.
// Vapour (vapour = "gas"): ideal gas p = rho R_s T, R_s capped (see below). Solid: p0.
fn equation_of_state(m: Material, rho: f32, t: f32, rho_ref: f32, mobile: bool) -> vec2<f32> {
    let p0 = flow.ambient_pressure;
    let c0 = flow.sound_speed;
    if (!mobile) {
        return vec2<f32>(p0, c0);
    }
    if (flow.vapour_gas == 1u && t > m.melt.y) {
        // A softened ideal gas: at liquid-like densities the real vapour's pressure (GPa) and
        // sound speed (~900 m/s for iron) would shrink the step 100-fold; its gas constant is
        // capped so that its sound speed at boiling is flow.vapour_c2's.
        let rs = min(m.extra.y, flow.vapour_c2 / (flow.gas_gamma * m.melt.y));
        return vec2<f32>(rho * rs * t, sqrt(flow.gas_gamma * rs * t));
    }
    let gamma = flow.tait_gamma;
    let b = m.gas.w * c0 * c0 / gamma;
    return vec2<f32>(b * (pow(rho / rho_ref, gamma) - 1.0) + p0, c0);
}

// Whether a particle in state H moves with the flow: liquid (at least half molten) or vapour,
// unless it belongs to a fixed or rigid body.
fn is_mobile(m: Material, h: f32, inf: u32) -> bool {
    if (has(inf, FIXED) || has(inf, RIGID)) {
        return false;
    }
    return liquid_fraction(m, h) >= 0.5;
}
