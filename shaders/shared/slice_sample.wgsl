// Sampling the particle fields at a point for the pictures (slice.wgsl, slice_surface.wgsl).
// Importing this file binds pos, vel, info and slice_fields (written by slice_fields.wgsl) at
// group 0 bindings 1 to 4, the picture's parameters at 5 and its pixels at 6.
#import cells
#import kernel
#import neighbour

// structs SliceParams and SlicePixel: declared in Rust (src/output/slices.rs), emitted by the
// composer.

@group(0) @binding(1) var<storage, read> pos: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read> vel: array<vec4<f32>>;
@group(0) @binding(3) var<storage, read> info: array<u32>;
// per particle: temperature, liquid fraction, fusion margin, peak temperature
@group(0) @binding(4) var<storage, read> slice_fields: array<vec4<f32>>;
@group(0) @binding(5) var<uniform> slice: SliceParams;
@group(0) @binding(6) var<storage, read_write> pixels: array<SlicePixel>;

// Pixels of the band sampled now; pixel k of the band is pixel k + first_row * width of the grid.
fn pixel_count() -> u32 {
    return slice.width * slice.rows;
}

// The point pixel k samples: origin + (i + 0.5) / W * axis_u + (j + 0.5) / H * axis_v.
fn pixel_point(k: u32) -> vec3<f32> {
    let w = slice.width;
    let u = (f32(k % w) + 0.5) / f32(w);
    let v = (f32(k / w + slice.first_row) + 0.5) / f32(slice.height);
    return slice.origin.xyz + u * slice.axis_u.xyz + v * slice.axis_v.xyz;
}

// The pixel from kernel-weighted sums: occupancy and the fields' weighted sums (Shepard).
fn pixel_from(occupancy: f32, sums: vec4<f32>) -> SlicePixel {
    var out: SlicePixel;
    out.occupancy = occupancy;
    out.height = -1.0;
    if (occupancy > 0.0) {
        let f = sums / occupancy;
        out.temperature = f.x;
        out.liquid_fraction = f.y;
        out.fusion_margin = f.z;
        out.peak_temperature = f.w;
    }
    return out;
}

// The pixel at x.
fn sample_at(x: vec3<f32>) -> SlicePixel {
    var occupancy = 0.0;
    var sums = vec4<f32>(0.0);
    // Points outside the domain are empty.
    if (all(x >= vec3<f32>(0.0)) && all(x <= params.length.xyz)) {
        let c = cell_coord(x);
        let segments = segment_count();
        for (var s = 0u; s < segments; s = s + 1u) {
            let seg = cell_segment(c, s);
            for (var j = seg.a; j < seg.b; j = j + 1u) {
                let nb = neighbour_image(j, seg.offset, x);
                if (!nb.live) {
                    continue;
                }
                let wk = kernel_w_h(nb.len, particle_h(nb.info));
                if (wk > 0.0) {
                    let vw = nb.p.w / vel[j].w * wk;
                    occupancy = occupancy + vw;
                    sums = sums + vw * slice_fields[j];
                }
            }
        }
    }
    return pixel_from(occupancy, sums);
}
