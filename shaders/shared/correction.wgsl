// The pair factor of the free-surface correction (see heat_moments.wgsl): e.A.e for the pair
// direction e and a particle's tensor A.

fn directional(a0: vec4<f32>, a1: vec2<f32>, e: vec3<f32>) -> f32 {
    return a0.x * e.x * e.x + a0.y * e.y * e.y + a0.z * e.z * e.z
        + 2.0 * (a0.w * e.x * e.y + a1.x * e.x * e.z + a1.y * e.y * e.z);
}

// Pair factors are kept within [0, MAX_PAIR_FACTOR] so the conductances stay positive.
const MAX_PAIR_FACTOR: f32 = 5.0;
