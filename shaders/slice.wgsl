// SPH interpolation of the particle fields onto the pixels of a plane, for the PNG slices.
// Pixel (i, j) samples origin + (i + 0.5) / W * axis_u + (j + 0.5) / H * axis_v. Out, per pixel:
// x = temperature (K, Shepard), y = occupancy sum_j V_j W (about 1 inside material, 0 in empty
// space), z = liquid fraction now and w = fraction of fused material (both Shepard).
#import index
#import cells
#import kernel
#import flags

struct SliceParams {
    origin: vec4<f32>,
    axis_u: vec4<f32>,
    axis_v: vec4<f32>,
    // x: width, y: height (pixels)
    size: vec4<u32>,
}

@group(0) @binding(1) var<storage, read> pos: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read> vel: array<vec4<f32>>;
@group(0) @binding(3) var<storage, read> info: array<u32>;
@group(0) @binding(4) var<storage, read> thermal: array<vec4<f32>>;
@group(0) @binding(5) var<uniform> slice: SliceParams;
@group(0) @binding(6) var<storage, read_write> pixels: array<vec4<f32>>;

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
    var out = vec4<f32>(0.0);
    // Points outside the domain are empty.
    if (all(x >= vec3<f32>(0.0)) && all(x <= params.length.xyz)) {
        let c = cell_coord(x);
        var den = 0.0;
        let segments = segment_count();
        for (var s = 0u; s < segments; s = s + 1u) {
            let seg = cell_segment(c, s);
            for (var j = seg.a; j < seg.b; j = j + 1u) {
                let inf = info[j];
                if (has(inf, REMOVED)) {
                    continue;
                }
                let pj = pos[j];
                let wk = kernel_w(length(x - (pj.xyz + seg.offset)));
                if (wk > 0.0) {
                    let vw = pj.w / vel[j].w * wk;
                    let th = thermal[j];
                    den = den + vw;
                    out.x = out.x + vw * th.x;
                    out.z = out.z + vw * th.w;
                    out.w = out.w + vw * select(0.0, 1.0, has(inf, FUSED));
                }
            }
        }
        if (den > 0.0) {
            out = vec4<f32>(out.x / den, den, out.z / den, out.w / den);
        }
    }
    pixels[k] = out;
}
