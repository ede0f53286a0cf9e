// The per-particle fields the pictures average (shaders/shared/slice_sample.wgsl), computed
// once per picture set rather than once per pixel and neighbour: temperature, liquid fraction,
// fusion margin ((peak enthalpy - the fused threshold) / latent heat of fusion) and peak
// temperature.
#import index
#import params
#import flags
#import material
#import particle_entry

@group(0) @binding(3) var<storage, read> info: array<u32>;
@group(0) @binding(4) var<storage, read> thermal: array<vec4<f32>>;
@group(0) @binding(5) var<storage, read> peak: array<f32>;
@group(0) @binding(6) var<storage, read_write> slice_fields: array<vec4<f32>>;

fn per_particle(i: u32) {
    let inf = info[i];
    let m = materials[material_of(inf)];
    let hp = peak[i];
    let margin = (hp - m.h_melt_start - 0.5 * m.latent_fusion) / m.latent_fusion;
    slice_fields[i] = vec4<f32>(thermal[i].x, thermal[i].w, margin, temperature_of(m, hp));
}
