// Surface normals for surface tension (model "metal"): the gradient of the kernel sum,
// n_i = 2 sum_j (m_j / rho_j) grad_i W_ij over every neighbour (solids too: the melt wets its
// own metal, so only a face towards vacuum carries surface stress), pointing into the material.
// Across a free surface next to vacuum the particles see only the inner half of the colour
// jump (the kernel sum falls from 1 inside to 1/2 at the face), so the sum integrates to 1/2
// through the face: the factor 2 restores the full jump. normal[i] = (n_i, sigma(T_i)), for the
// moving particles (the index list mobile_idx); flow_forces.wgsl turns them into the
// continuum surface stress.
#import index
#import cells
#import chunk
#import kernel
#import flags
#import material
#import flow

// Two pipelines: before the clock in a step (a pending rebuild stops it) and after.
override AFTER_CLOCK: bool = false;

@group(0) @binding(1) var<storage, read> pos: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read> vel: array<vec4<f32>>;
@group(0) @binding(3) var<storage, read> info: array<u32>;
@group(0) @binding(4) var<storage, read> thermal: array<vec4<f32>>;
@group(0) @binding(5) var<storage, read> nbr_offset: array<u32>;
@group(0) @binding(6) var<storage, read_write> normal: array<vec4<f32>>;
@group(0) @binding(16) var<storage, read> mobile_idx: array<u32>;
@group(1) @binding(1) var<storage, read> nbr_list: array<u32>;

const FREE_SURFACE_FACTOR: f32 = 2.0;

@compute @workgroup_size(WG)
fn main(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    if ((AFTER_CLOCK && halted()) || (!AFTER_CLOCK && step_blocked())) {
        return;
    }
    let t = thread_index(gid, nwg);
    if (t >= chunk.count) {
        return;
    }
    let i = mobile_idx[chunk.first + t];
    let pi = pos[i].xyz;
    let support = 2.0 * params.sph.x;
    var n = vec3<f32>(0.0);
    let a = nbr_offset[i] - chunk.base;
    let b = nbr_offset[i + 1u] - chunk.base;
    for (var k = a; k < b; k = k + 1u) {
        let e = nbr_list[k];
        let j = entry_index(e);
        if (has(info[j], REMOVED)) {
            continue;
        }
        let pj = pos[j];
        let r = pi - (pj.xyz + entry_shift(e));
        let len = length(r);
        if (len < support && len > 0.0) {
            n = n + pj.w / vel[j].w * kernel_dw(len) / len * r;
        }
    }
    let sigma = surface_tension(materials[material_of(info[i])], thermal[i].x);
    normal[i] = vec4<f32>(FREE_SURFACE_FACTOR * n, sigma);
}
