// SPH interpolation of the particle fields onto the pixels of a plane, for the PNG slices.
// Pixel (i, j) samples origin + (i + 0.5) / W * axis_u + (j + 0.5) / H * axis_v. Out, per pixel
// (a SlicePixel, Rust output::slices::SlicePixel): the occupancy sum_j V_j W (about 1 inside
// material, 0 in empty space) and, Shepard-averaged, the temperature, the liquid fraction, the
// fusion margin (peak enthalpy minus the fused threshold, over the latent heat: >= 0 where the
// metal has been molten) and the peak temperature.
#import index
#import slice_sample

@group(0) @binding(5) var<uniform> slice: SliceParams;
@group(0) @binding(6) var<storage, read_write> pixels: array<SlicePixel>;

@compute @workgroup_size(WG)
fn main(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let k = thread_index(gid, nwg);
    let w = slice.size.x;
    if (k >= w * slice.size.y) {
        return;
    }
    let u = (f32(k % w) + 0.5) / f32(w);
    let v = (f32(k / w) + 0.5) / f32(slice.size.y);
    let x = slice.origin.xyz + u * slice.axis_u.xyz + v * slice.axis_v.xyz;
    pixels[k] = sample_at(x);
}
