// Compensated (Kahan) summation in f32: acc = (sum, compensation); the value is sum - comp.

fn kahan_add(acc: vec2<f32>, v: f32) -> vec2<f32> {
    let y = v - acc.y;
    let t = acc.x + y;
    return vec2<f32>(t, (t - acc.x) - y);
}
