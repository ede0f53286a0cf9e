// Density by summation for the moving particles (flow.density = "summation"):
// rho_i = sum_j m_j W_ij over the neighbour list, self included; solids keep theirs.
#import index
#import cells
#import chunk
#import kernel
#import flow
#import chunk_entry

@group(0) @binding(1) var<storage, read> pos: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read_write> vel: array<vec4<f32>>;
@group(0) @binding(3) var<storage, read> info: array<u32>;
@group(0) @binding(5) var<storage, read> nbr_offset: array<u32>;
@group(0) @binding(16) var<storage, read> mobile_idx: array<u32>;
@group(1) @binding(1) var<storage, read> nbr_list: array<u32>;

fn per_particle(slot: u32) {
    if (rate_stage_skipped()) {
        return;
    }
    let i = mobile_idx[slot];
    let pi = pos[i];
    var rho = pi.w * kernel_w(0.0);
    let span = chunk_entries(nbr_offset[i], nbr_offset[i + 1u]);
    for (var k = span.x; k < span.y; k = k + 1u) {
        let e = nbr_list[k];
        let j = entry_index(e);
        if (!has(info[j], REMOVED)) {
            let pj = pos[j];
            rho = rho + pj.w * kernel_w(length(pi.xyz - (pj.xyz + entry_shift(e))));
        }
    }
    vel[i].w = rho;
}
