// The visible surface seen from above, for the top view and the height map: per pixel column
// (x, y) = origin + u axis_u + v axis_v, the topmost point inside the material (occupancy
// sum_j V_j W reaching 1/2) below the height origin.z, and the fields there; a column with no
// surface reports the largest occupancy it met (below 1/2). The column is
// marched down cell layer by cell layer, SAMPLES heights per layer from one pass over the
// layer's neighbour cells (every particle loaded once per layer, not once per height); empty
// layers cost only their cell ranges. The height is placed between the last empty and the first
// inside sample by linear interpolation of the occupancy.
#import index
#import slice_sample

const SAMPLES: u32 = 8u;
const INSIDE: f32 = 0.5;

@compute @workgroup_size(WG)
fn main(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let k = thread_index(gid, nwg);
    if (k >= pixel_count()) {
        return;
    }
    let top = pixel_point(k);
    var none: SlicePixel;
    none.height = -1.0;
    if (any(top.xy < vec2<f32>(0.0)) || any(top.xy > params.length.xy)) {
        pixels[k] = none;
        return;
    }
    let z_top = clamp(top.z, 0.0, params.length.z);
    let cell_h = 1.0 / params.inv_cell.z;
    let dz = cell_h / f32(SAMPLES);
    let support = 2.0 / params.inv_h;
    var c = cell_coord(vec3<f32>(top.xy, z_top));
    // the last sample above the surface: its height and occupancy
    var above_z = z_top;
    var above_occ = 0.0;
    // the largest occupancy met on the way down: a column that finds no surface reports it, so
    // that it falls smoothly through 1/2 across a side face and coarse columns interpolate
    var most = 0.0;
    for (var cz = c.z; cz >= 0; cz = cz - 1) {
        c.z = cz;
        // the SAMPLES heights of this layer as two vec4s (low: n = 0..3, high: n = 4..7), and
        // their weighted sums as matrices (column n: the fields' sums at height n): all in
        // registers, no indexed arrays
        let base = f32(cz) * cell_h;
        let z_low = base + (vec4<f32>(0.0, 1.0, 2.0, 3.0) + 0.5) * dz;
        let z_high = z_low + 4.0 * dz;
        let keep_low = select(vec4<f32>(0.0), vec4<f32>(1.0), z_low <= vec4<f32>(z_top));
        let keep_high = select(vec4<f32>(0.0), vec4<f32>(1.0), z_high <= vec4<f32>(z_top));
        var occ_low = vec4<f32>(0.0);
        var occ_high = vec4<f32>(0.0);
        var sums_low = mat4x4<f32>();
        var sums_high = mat4x4<f32>();
        var any_particle = false;
        let segments = segment_count();
        for (var s = 0u; s < segments; s = s + 1u) {
            let seg = cell_segment(c, s);
            for (var j = seg.a; j < seg.b; j = j + 1u) {
                let nb = neighbour_image(j, seg.offset, top);
                if (!nb.live) {
                    continue;
                }
                any_particle = true;
                let d = nb.r.xy;
                let d2 = dot(d, d);
                let pz = nb.p.z + seg.offset.z;
                // Most candidates are out of reach of the column or of this layer's heights.
                if (d2 >= support * support || pz < z_low.x - support || pz > z_high.w + support) {
                    continue;
                }
                let vol = nb.p.w / vel[j].w;
                let hj = particle_h(nb.info);
                let zl = z_low - pz;
                let zh = z_high - pz;
                let wl = vol * keep_low * kernel_w4_h(sqrt(d2 + zl * zl), hj);
                let wh = vol * keep_high * kernel_w4_h(sqrt(d2 + zh * zh), hj);
                if (any(wl > vec4<f32>(0.0)) || any(wh > vec4<f32>(0.0))) {
                    let f = slice_fields[j];
                    occ_low = occ_low + wl;
                    occ_high = occ_high + wh;
                    sums_low = sums_low + mat4x4<f32>(f * wl.x, f * wl.y, f * wl.z, f * wl.w);
                    sums_high = sums_high + mat4x4<f32>(f * wh.x, f * wh.y, f * wh.z, f * wh.w);
                }
            }
        }
        if (!any_particle) {
            above_z = min(z_top, z_low.x);
            above_occ = 0.0;
            continue;
        }
        // From the top sample of the layer down.
        for (var m = 0u; m < SAMPLES; m = m + 1u) {
            let n = SAMPLES - 1u - m;
            let high = n >= 4u;
            let q = n % 4u;
            let z = select(z_low[q], z_high[q], high);
            if (z > z_top) {
                continue;
            }
            let occ = select(occ_low[q], occ_high[q], high);
            if (occ >= INSIDE) {
                let sums = select(sums_low[q], sums_high[q], high);
                var out = pixel_from(occ, sums);
                let t = clamp((INSIDE - above_occ) / max(occ - above_occ, 1e-6), 0.0, 1.0);
                out.height = above_z - t * (above_z - z);
                pixels[k] = out;
                return;
            }
            above_z = z;
            above_occ = occ;
            most = max(most, occ);
        }
    }
    none.occupancy = most;
    pixels[k] = none;
}
