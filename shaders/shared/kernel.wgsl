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
