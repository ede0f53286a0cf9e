// Free-surface correction of the SPH Laplacian, per particle. The plain operator
// sum_j K_ij (T_j - T_i) reproduces the conductivity only where the kernel support is full. We
// scale each pair by c_ij = (e.A_i.e + e.A_j.e) / 2, e the pair direction, with the symmetric
// tensor A_i chosen so that the particle's second moment, sum_j V_j (-F_ij) r r^T (e.A_i.e),
// equals the identity (F = W'/r). A is found from a 6x6 system of fourth moments; where that
// system is singular (too few neighbours) A stays the identity, i.e. no correction.
// corr[i] = (Axx, Ayy, Azz, Axy), corr_cross[i] = (Axz, Ayz): two arrays, so that no
// per-particle binding is wider than 16 bytes (the limit allows twice the particles).
// SCOPE (prepare_scope.wgsl): everywhere, or only where a neighbourhood may have changed since
// the last pass (where the melt moves, or around evaporated particles); the rest keep their
// tensors.
#import index
#import cells
#import chunk
#import kernel
#import flags
#import chunk_entry
#import list_neighbour
#import prepare_scope

@group(0) @binding(1) var<storage, read> pos: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read> vel: array<vec4<f32>>;
@group(0) @binding(3) var<storage, read> info: array<u32>;
@group(0) @binding(4) var<storage, read> nbr_offset: array<u32>;
@group(0) @binding(5) var<storage, read_write> corr: array<vec4<f32>>;
@group(0) @binding(6) var<storage, read_write> corr_cross: array<vec2<f32>>;
@group(0) @binding(7) var<storage, read> near_removed: array<f32>;
@group(1) @binding(1) var<storage, read> nbr_list: array<u32>;

fn components(d: vec3<f32>) -> array<f32, 6> {
    return array<f32, 6>(d.x * d.x, d.y * d.y, d.z * d.z, d.x * d.y, d.x * d.z, d.y * d.z);
}

// Whether component q of (xx, yy, zz, xy, xz, yz) has axis a in it.
fn involves(q: u32, a: u32) -> bool {
    var axes = array<vec2<u32>, 6>(vec2<u32>(0u, 0u), vec2<u32>(1u, 1u), vec2<u32>(2u, 2u),
                                   vec2<u32>(0u, 1u), vec2<u32>(0u, 2u), vec2<u32>(1u, 2u));
    return axes[q].x == a || axes[q].y == a;
}

fn per_particle(i: u32) {
    if (!may_have_changed(i)) {
        return;
    }
    corr[i] = vec4<f32>(1.0, 1.0, 1.0, 0.0);
    corr_cross[i] = vec2<f32>(0.0);
    let inf_i = info[i];
    if (has(inf_i, REMOVED)) {
        return;
    }
    let pi = pos[i].xyz;
    // (params.inv_h only scales the system: with refined bodies each pair's W' has its own h.)
    let inv_h = params.inv_h;
    // m[6 p + q] = sum_j w_j rr_p(d) rr_q(d) s_q / |d|^2, d = r / h (dimensionless), s_q = 1 on
    // the diagonal components and 2 off it (e.A.e counts Axy twice).
    var m: array<f32, 36>;
    let span = chunk_entries(nbr_offset[i], nbr_offset[i + 1u]);
    for (var k = span.x; k < span.y; k = k + 1u) {
        let nb = list_neighbour(k, pi);
        if (!nb.live) {
            continue;
        }
        let vj = nb.p.w / vel[nb.j].w;
        let w = -vj * kernel_dw_h(nb.len, pair_h(inf_i, nb.info)) / nb.len;
        let d = nb.r * inv_h;
        let rr = components(d);
        let inv_d2 = 1.0 / dot(d, d);
        for (var p = 0u; p < 6u; p = p + 1u) {
            for (var q = 0u; q < 6u; q = q + 1u) {
                var s = 1.0;
                if (q >= 3u) { s = 2.0; }
                m[6u * p + q] = m[6u * p + q] + w * rr[p] * rr[q] * s * inv_d2;
            }
        }
    }
    // With r = h d the condition reads m a = I / h^2.
    var rhs = array<f32, 6>(1.0, 1.0, 1.0, 0.0, 0.0, 0.0);
    for (var p = 0u; p < 3u; p = p + 1u) {
        rhs[p] = inv_h * inv_h;
    }
    // Gaussian elimination with partial pivoting.
    var scale = 0.0;
    for (var p = 0u; p < 6u; p = p + 1u) {
        scale = max(scale, abs(m[7u * p]));
    }
    if (scale <= 0.0) {
        return;
    }
    // An axis no neighbour lies along (a planar case's y: every particle in one layer) has no
    // second moment to correct: A keeps 1 on it and 0 across it, the rest is the plane's system.
    for (var a = 0u; a < 3u; a = a + 1u) {
        if (m[7u * a] == 0.0) {
            for (var q = 0u; q < 6u; q = q + 1u) {
                if (involves(q, a)) {
                    for (var r = 0u; r < 6u; r = r + 1u) {
                        m[6u * q + r] = 0.0;
                        m[6u * r + q] = 0.0;
                    }
                    m[7u * q] = scale;
                    rhs[q] = select(0.0, scale, q == a);
                }
            }
        }
    }
    for (var c = 0u; c < 6u; c = c + 1u) {
        var piv = c;
        for (var r = c + 1u; r < 6u; r = r + 1u) {
            if (abs(m[6u * r + c]) > abs(m[6u * piv + c])) { piv = r; }
        }
        if (abs(m[6u * piv + c]) < 1e-5 * scale) {
            return;
        }
        if (piv != c) {
            for (var q = 0u; q < 6u; q = q + 1u) {
                let tmp = m[6u * c + q];
                m[6u * c + q] = m[6u * piv + q];
                m[6u * piv + q] = tmp;
            }
            let tr = rhs[c];
            rhs[c] = rhs[piv];
            rhs[piv] = tr;
        }
        for (var r = c + 1u; r < 6u; r = r + 1u) {
            let f = m[6u * r + c] / m[6u * c + c];
            for (var q = c; q < 6u; q = q + 1u) {
                m[6u * r + q] = m[6u * r + q] - f * m[6u * c + q];
            }
            rhs[r] = rhs[r] - f * rhs[c];
        }
    }
    var x: array<f32, 6>;
    for (var cc = 0u; cc < 6u; cc = cc + 1u) {
        let c = 5u - cc;
        var s = rhs[c];
        for (var q = c + 1u; q < 6u; q = q + 1u) {
            s = s - m[6u * c + q] * x[q];
        }
        x[c] = s / m[6u * c + c];
    }
    corr[i] = vec4<f32>(x[0], x[1], x[2], x[3]);
    corr_cross[i] = vec2<f32>(x[4], x[5]);
}
