// Density by summation for the moving particles (flow.density = "summation"):
// rho_i = sum_j m_j W_ij over the neighbour list, self included; solids keep theirs.
#import index
#import cells
#import chunk
#import kernel
#import flow
#import mobile_chunk_entry
#import density_sum

@group(0) @binding(1) var<storage, read> pos: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read_write> vel: array<vec4<f32>>;
@group(0) @binding(3) var<storage, read> info: array<u32>;
@group(0) @binding(5) var<storage, read> nbr_offset: array<u32>;
@group(1) @binding(1) var<storage, read> nbr_list: array<u32>;

fn per_particle(i: u32) {
    vel[i].w = summed_density(i);
}
