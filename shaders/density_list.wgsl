// SPH density by summation over the neighbour list, for every particle (the density benchmark
// and the lattice test; the melt's is flow_density.wgsl): shared/density_sum.wgsl.
#import index
#import chunk_entry
#import density_sum

@group(0) @binding(1) var<storage, read> pos: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read> nbr_offset: array<u32>;
@group(0) @binding(3) var<storage, read_write> density: array<f32>;
@group(0) @binding(4) var<storage, read> info: array<u32>;
@group(1) @binding(1) var<storage, read> nbr_list: array<u32>;

fn per_particle(i: u32) {
    density[i] = summed_density(i);
}
