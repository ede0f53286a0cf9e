// Parameters every particle kernel shares (Rust: `sph::params::Params`). Importing this file binds
// `params` at group 0, binding 0.

struct Params {
    // x: particles, y: cells, z, w: unused
    counts: vec4<u32>,
    // cells along x, y, z; w: 1 if any axis is periodic
    dims: vec4<u32>,
    // 1 on periodic axes
    periodic: vec4<u32>,
    // domain edge lengths (m); positions are relative to the domain's minimum corner
    length: vec4<f32>,
    // 1 / cell edge along each axis (1/m)
    inv_cell: vec4<f32>,
    // x: smoothing length h (m), y: neighbour search radius squared (m^2),
    // z: kernel normalisation 1/(pi h^3) (1/m^3), w: 1/h (1/m)
    sph: vec4<f32>,
}

@group(0) @binding(0) var<uniform> params: Params;
