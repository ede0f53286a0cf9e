// Density by summation over a particle's entries in the chunk's part of the neighbour list:
// rho_i = sum_j m_j W_ij, self included, removed particles left out (pos.w holds the mass).
// The stage declares pos, info, nbr_offset and nbr_list.
#import kernel
#import chunk
#import list_neighbour

fn summed_density(i: u32) -> f32 {
    let pi = pos[i];
    var rho = pi.w * kernel_w(0.0);
    let span = chunk_entries(nbr_offset[i], nbr_offset[i + 1u]);
    for (var k = span.x; k < span.y; k = k + 1u) {
        let nb = list_neighbour(k, pi.xyz);
        if (nb.live) {
            rho = rho + nb.p.w * kernel_w(nb.len);
        }
    }
    return rho;
}
