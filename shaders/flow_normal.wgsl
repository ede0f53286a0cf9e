// Surface normals for surface tension (model "metal"): the gradient of the kernel sum,
// n_i = 2 sum_j (m_j / rho_j) grad_i W_ij over every neighbour (solids too: the melt wets its
// own metal, so only a face towards vacuum is pulled by surface tension), pointing into the
// material.
// Across a free surface next to vacuum the particles see only the inner half of the colour
// jump (the kernel sum falls from 1 inside to 1/2 at the face), so the sum integrates to 1/2
// through the face: the factor 2 restores the full jump.
// Each particle's depth below the face, from its kernel sum S_i = sum_j (m_j / rho_j) W_ij
// (self included) read against a flat face: S = 1/2 + G(d / h), G the cubic spline's mass
// between the face and depth d (closed form below). flow_forces.wgsl takes the curvature of
// the face, not of the particle's own layer, from it.
// normal_raw[i] = (n_i, depth_i), for the moving particles (the index list mobile_idx);
// flow_normal_smooth.wgsl then smooths its direction into normal.
#import index
#import cells
#import chunk
#import kernel
#import flags
#import flow
#import mobile_chunk_entry
#import list_neighbour

@group(0) @binding(1) var<storage, read> pos: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read> vel: array<vec4<f32>>;
@group(0) @binding(3) var<storage, read> info: array<u32>;
@group(0) @binding(5) var<storage, read> nbr_offset: array<u32>;
@group(0) @binding(6) var<storage, read_write> normal_raw: array<vec4<f32>>;
@group(1) @binding(1) var<storage, read> nbr_list: array<u32>;

const FREE_SURFACE_FACTOR: f32 = 2.0;

fn per_particle(i: u32) {
    let pi = pos[i].xyz;
    let support = 2.0 * params.h;
    var n = vec3<f32>(0.0);
    let self_vol = pos[i].w / vel[i].w;
    var sum = self_vol * kernel_w(0.0);
    let span = chunk_entries(nbr_offset[i], nbr_offset[i + 1u]);
    for (var k = span.x; k < span.y; k = k + 1u) {
        let nb = list_neighbour(k, pi);
        if (nb.live && nb.len < support && nb.len > 0.0) {
            let vol = nb.p.w / vel[nb.j].w;
            n = n + vol * kernel_dw(nb.len) / nb.len * nb.r;
            sum = sum + vol * kernel_w(nb.len);
        }
    }
    normal_raw[i] = vec4<f32>(FREE_SURFACE_FACTOR * n, params.h * depth_of(sum));
}

// Kernel mass between a flat face and depth s h inside it: G(s), G(2) = 1/2.
fn face_mass(s: f32) -> f32 {
    let s2 = s * s;
    let s3 = s2 * s;
    if (s < 1.0) {
        return -s3 * s3 / 20.0 + 3.0 * s3 * s2 / 20.0 - s3 / 3.0 + 0.7 * s;
    }
    return s3 * s3 / 60.0 - 3.0 * s3 * s2 / 20.0 + 0.5 * s2 * s2 - 2.0 * s3 / 3.0 + 0.8 * s
        - 1.0 / 30.0;
}

// The depth (in h) at which a flat face leaves the kernel sum S: G(s) = S - 1/2, by bisection
// (G rises monotonically from 0 to 1/2 over [0, 2]).
fn depth_of(sum: f32) -> f32 {
    let goal = clamp(sum, 0.5, 1.0) - 0.5;
    var lo = 0.0;
    var hi = 2.0;
    for (var k = 0; k < 16; k = k + 1) {
        let mid = 0.5 * (lo + hi);
        if (face_mass(mid) < goal) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    return 0.5 * (lo + hi);
}
