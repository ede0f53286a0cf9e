// The surface normals' directions smoothed once over the moving neighbours (model "metal"):
// normal[i] = (|n_i| d_i / |d_i|, depth_i), d_i = sum_j (m_j / rho_j) W_ij n_j over the moving
// particles around i (itself included), n the kernel-sum gradient of flow_normal.wgsl
// (normal_raw). The magnitude, and with it how much of the face a particle carries, stays the
// particle's own; only the direction is smoothed. Why: on a face cut from the particles' lattice
// (or disordered by the flow) each n_i leans by about 8 degrees rms from the face's normal
// whatever the spacing, and the curvature, a divergence of the unit normals over one smoothing
// length, scatters by about 0.1 / h: on the oscillating drop's first lattice 138 /m at 8
// spacings per radius (196 /m at 12), more than the l = 2 shape's whole variation of 116 /m.
// Smoothed once, the directions lean 4.3 degrees and the curvature scatters 85 /m (105 /m).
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
@group(0) @binding(6) var<storage, read_write> normal: array<vec4<f32>>;
@group(0) @binding(7) var<storage, read> normal_raw: array<vec4<f32>>;
@group(1) @binding(1) var<storage, read> nbr_list: array<u32>;

fn per_particle(i: u32) {
    let pi = pos[i].xyz;
    let support = 2.0 * params.h;
    let own = normal_raw[i];
    var d = pos[i].w / vel[i].w * kernel_w(0.0) * own.xyz;
    let span = chunk_entries(nbr_offset[i], nbr_offset[i + 1u]);
    for (var k = span.x; k < span.y; k = k + 1u) {
        let nb = list_neighbour(k, pi);
        if (nb.live && has(nb.info, MOBILE) && nb.len < support && nb.len > 0.0) {
            d = d + nb.p.w / vel[nb.j].w * kernel_w(nb.len) * normal_raw[nb.j].xyz;
        }
    }
    let ld = length(d);
    var n = own.xyz;
    if (ld > 0.0) {
        n = length(own.xyz) / ld * d;
    }
    normal[i] = vec4<f32>(n, own.w);
}
