// SPH density by summation over the neighbour list: rho_i = sum_j m_j W_ij (self included).
// pos.w holds the particle mass.
#import index
#import cells
#import chunk
#import kernel
#import chunk_entry

@group(0) @binding(1) var<storage, read> pos: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read> nbr_offset: array<u32>;
@group(0) @binding(3) var<storage, read_write> density: array<f32>;
@group(1) @binding(1) var<storage, read> nbr_list: array<u32>;

fn per_particle(i: u32) {
    let pi = pos[i];
    var rho = pi.w * kernel_w(0.0);
    let span = chunk_entries(nbr_offset[i], nbr_offset[i + 1u]);
    for (var k = span.x; k < span.y; k = k + 1u) {
        let e = nbr_list[k];
        let pj = pos[entry_index(e)];
        let d = pi.xyz - (pj.xyz + entry_shift(e));
        rho = rho + pj.w * kernel_w(length(d));
    }
    density[i] = rho;
}
