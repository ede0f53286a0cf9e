// What the two kernels that build a heat pass's linear system (heat_coefficients.wgsl for the
// first pass, heat_relinearise.wgsl for later ones) read, and the system they write:
// system[i] = (diagonal, right-hand side, and the fixed neighbours' sums in z and w).
// With BDF2 (time_weights in heat.wgsl) the conductances carry beta dt and the right-hand side
// the history gamma m c_prev; the deposit enters whole either way.

@group(0) @binding(1) var<storage, read> pos: array<vec4<f32>>;
@group(0) @binding(3) var<storage, read> info: array<u32>;
@group(0) @binding(4) var<storage, read> thermal: array<vec4<f32>>;
@group(0) @binding(6) var<storage, read> enthalpy: array<vec2<f32>>;
@group(0) @binding(7) var<storage, read> nbr_offset: array<u32>;
@group(0) @binding(8) var<storage, read> sim: SimState;
@group(0) @binding(9) var<storage, read_write> system: array<vec4<f32>>;
@group(0) @binding(10) var<storage, read> beam_share: array<f32>;
@group(0) @binding(12) var<storage, read> dh_prev: array<vec2<f32>>;
@group(1) @binding(1) var<storage, read> nbr_list: array<u32>;

// Particle i's right-hand side with the BDF2 history's share, gamma m_i c_prev_i (J), added;
// under backward Euler (gamma 0) the right-hand side as it is, dh_prev not read (not even a
// + 0.0, which let the compiler fuse the sum differently: the melt's runs moved in the last bits).
fn with_history(rhs: f32, i: u32, gamma: f32, mass: f32) -> f32 {
    if (gamma == 0.0) {
        return rhs;
    }
    return rhs + gamma * mass * dh_prev[i].x;
}
