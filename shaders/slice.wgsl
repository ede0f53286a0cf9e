// SPH interpolation of the particle fields onto the pixels of a plane, for the PNG slices.
// Pixel (i, j) samples origin + (i + 0.5) / W * axis_u + (j + 0.5) / H * axis_v. Out, per pixel
// (a SlicePixel, Rust output::slices::SlicePixel): the occupancy sum_j V_j W (about 1 inside
// material, 0 in empty space) and, Shepard-averaged, the temperature, the liquid fraction, the
// fusion margin (peak enthalpy minus the fused threshold, over the latent heat: >= 0 where the
// metal has been molten) and the peak temperature.
#import index
#import slice_sample

@compute @workgroup_size(WG)
fn main(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let k = thread_index(gid, nwg);
    if (k >= pixel_count()) {
        return;
    }
    let x = pixel_point(k);
    pixels[k] = sample_at(x);
}
