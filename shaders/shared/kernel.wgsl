// The seed's cubic spline (M4), support 2h, normalised in 3D by 1/(pi h^3).
#import params

fn kernel_w(r: f32) -> f32 {
    let q = r * params.inv_h;
    if (q < 1.0) {
        return params.kernel_norm * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    }
    if (q < 2.0) {
        let t = 2.0 - q;
        return params.kernel_norm * 0.25 * t * t * t;
    }
    return 0.0;
}

// kernel_w at four distances at once.
fn kernel_w4(r: vec4<f32>) -> vec4<f32> {
    let q = r * params.inv_h;
    let t = max(vec4<f32>(2.0) - q, vec4<f32>(0.0));
    let outer = 0.25 * t * t * t;
    let inner = 1.0 - 1.5 * q * q + 0.75 * q * q * q;
    return params.kernel_norm * select(outer, inner, q < vec4<f32>(1.0));
}

// dW/dr (1/m^4); negative inside the support.
fn kernel_dw(r: f32) -> f32 {
    let q = r * params.inv_h;
    let s = params.kernel_norm * params.inv_h;
    if (q < 1.0) {
        return s * (-3.0 * q + 2.25 * q * q);
    }
    if (q < 2.0) {
        let t = 2.0 - q;
        return -0.75 * s * t * t;
    }
    return 0.0;
}

// Refined bodies (a case's `refine`, conduction only) give their particles the smoothing length
// h / 2^level, the level in bits LEVEL_SHIFT.. of the info word; a pair takes the mean of its
// two, so every pair sum stays symmetric. Where no body is refined (params.mixed_h = 0) every
// particle has params.h and these read nothing.
fn h_of(inf: u32) -> f32 {
    return params.h * exp2(-f32((inf >> LEVEL_SHIFT) & 7u));
}

// A particle's own smoothing length, for sums at a point (probes, pictures).
fn particle_h(inf: u32) -> f32 {
    if (params.mixed_h == 0u) {
        return params.h;
    }
    return h_of(inf);
}

fn pair_h(inf_i: u32, inf_j: u32) -> f32 {
    if (params.mixed_h == 0u) {
        return params.h;
    }
    return 0.5 * (h_of(inf_i) + h_of(inf_j));
}

// kernel_w and kernel_dw for smoothing length h (3D: refinement is refused in a planar case).
fn kernel_w_h(r: f32, h: f32) -> f32 {
    let s = params.h / h;
    return s * s * s * kernel_w(r * s);
}

fn kernel_dw_h(r: f32, h: f32) -> f32 {
    let s = params.h / h;
    return s * s * s * s * kernel_dw(r * s);
}

fn kernel_w4_h(r: vec4<f32>, h: f32) -> vec4<f32> {
    let s = params.h / h;
    return s * s * s * kernel_w4(r * s);
}
