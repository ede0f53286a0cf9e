// Rates of the moving particles (seed eq. 3): acceleration from pressure, Monaghan's artificial
// viscosity, gravity and the repulsive Lennard-Jones force of solid neighbours (decision 3);
// density rate by continuity, d rho_i/dt = sum_j m_j (u_i - u_j) . grad W_ij.
// Solid neighbours push through their wall pressure (flow_wall_pressure.wgsl) and the
// Lennard-Jones force only: artificial
// viscosity against fixed particles would be a wall friction of order alpha c0 h, far above a
// melt's real viscosity (with it the dam-break front lagged the experiment by 23% at T = 3.3).
// acc[i] = (du/dt, d rho/dt), for the moving particles (the index list mobile_idx).
#import index
#import cells
#import chunk
#import kernel
#import flags
#import flow

// Two pipelines: before the clock in a step (a pending rebuild stops it) and after.
override AFTER_CLOCK: bool = false;

@group(0) @binding(1) var<storage, read> pos: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read> vel: array<vec4<f32>>;
@group(0) @binding(3) var<storage, read> info: array<u32>;
@group(0) @binding(4) var<storage, read> pc: array<vec2<f32>>;
@group(0) @binding(5) var<storage, read> nbr_offset: array<u32>;
@group(0) @binding(6) var<storage, read_write> acc: array<vec4<f32>>;
@group(0) @binding(16) var<storage, read> mobile_idx: array<u32>;
@group(1) @binding(1) var<storage, read> nbr_list: array<u32>;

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
    let pi = pos[i];
    let vi = vel[i];
    let pci = pc[i];
    let h = params.sph.x;
    let support = 2.0 * h;
    // The seed's mu_ij: h u.r / (r^2 + eps^2 h^2).
    let eps2 = flow.eps * flow.eps * h * h;
    let pi_term = pci.x / (vi.w * vi.w);
    let r0 = flow.lj_range;
    var a = vec3<f32>(0.0);
    var drho = 0.0;
    let first = nbr_offset[i] - chunk.base;
    let last = nbr_offset[i + 1u] - chunk.base;
    for (var k = first; k < last; k = k + 1u) {
        let e = nbr_list[k];
        let j = entry_index(e);
        let infj = info[j];
        if (has(infj, REMOVED)) {
            continue;
        }
        let pj = pos[j];
        let r = pi.xyz - (pj.xyz + entry_shift(e));
        let len = length(r);
        if (len >= support || len <= 0.0) {
            continue;
        }
        let vj = vel[j];
        let pcj = pc[j];
        let grad = kernel_dw(len) / len * r;
        let du = vi.xyz - vj.xyz;
        let ur = dot(du, r);
        var visc = 0.0;
        if (ur < 0.0 && has(infj, MOBILE)) {
            let mu = h * ur / (len * len + eps2);
            let c = 0.5 * (pci.y + pcj.y);
            let rho = 0.5 * (vi.w + vj.w);
            visc = (-flow.alpha * c * mu + flow.beta * mu * mu) / rho;
        }
        // A solid neighbour presents its wall pressure at the liquid's own density.
        var pj_term = pcj.x / (vj.w * vj.w);
        if (!has(infj, MOBILE)) {
            pj_term = pcj.x / (vi.w * vi.w);
        }
        a = a - pj.w * (pi_term + pj_term + visc) * grad;
        drho = drho + pj.w * dot(du, grad);
        // Only metal that has never melted repels: a particle that froze a moment ago may sit
        // closer to its liquid neighbours than r0, and a Lennard-Jones kick then throws them
        // out; the wall pressure alone holds liquid off resolidified metal.
        if (!has(infj, MOBILE) && !has(infj, FUSED) && len < r0) {
            let q2 = (r0 / len) * (r0 / len);
            let q6 = q2 * q2 * q2;
            a = a + flow.lj_strength * (q6 * q6 - q6) / (len * len) * r;
        }
    }
    acc[i] = vec4<f32>(a + flow.gravity, drho);
}
