// Rates of the moving particles (seed eq. 3): acceleration from pressure, Monaghan's artificial
// viscosity, gravity and the repulsive Lennard-Jones force of solid neighbours (decision 3);
// density rate by continuity, d rho_i/dt = sum_j m_j (u_i - u_j) . grad W_ij.
// Solid neighbours push through their wall pressure (flow_wall_pressure.wgsl) and the
// Lennard-Jones force only: artificial
// viscosity against fixed particles would be a wall friction of order alpha c0 h, far above a
// melt's real viscosity (with it the dam-break front lagged the experiment by 23% at T = 3.3).
// Model "metal" adds (pipeline constants, so the seed's model pays nothing for them):
// - VISCOUS: the laminar viscous term of Morris, Fox and Zhu (1997),
//   du_i/dt += sum_j m_j (mu_i + mu_j) r.grad W / (rho_i rho_j (r^2 + 0.001 h^2)) (u_i - u_j)
//   (Morris takes 0.01 h^2; on our lattice, h = 1.3 dx, it lowers the viscosity by 1.5%, and
//   W'(r) / r stays finite at r = 0 without it),
//   with a solid neighbour's velocity its no-slip ghost (flow_wall_pressure.wgsl);
// - CAPILLARY: surface tension as a continuum surface force (Brackbill et al. 1992),
//   du_i/dt += sigma_i kappa_i n_i / rho_i, with n_i the kernel-sum normal of flow_normal.wgsl
//   (its free-surface factor makes the force integrate to sigma kappa through the face), its
//   direction smoothed over the neighbours (flow_normal_smooth.wgsl), and
//   kappa_i = -div n^ from the neighbours' unit normals, weighted by how much of a face each
//   is, normalised by the tangential second moment so that a one-sided neighbourhood still
//   gives the curvature, and taken out from the particle's layer to the face. Not the
//   momentum-conserving stress form: in a drop at rest that form's noise in the bulk
//   (|n| h ~ 0.1 where no face is) disordered the lattice and left the Laplace pressure 31%
//   low; this form keeps the bulk at rest and the pressure within 5% (tests/suite/flow_melt.rs).
//   The slope of sigma with T changes the force's size, not its direction: Marangoni's
//   tangential force is not modelled.
// acc[i] = (du/dt, d rho/dt), for the moving particles (the index list mobile_idx).
#import index
#import cells
#import chunk
#import kernel
#import flags
#import flow
#import mobile_chunk_entry

override VISCOUS: bool = false;
override CAPILLARY: bool = false;

@group(0) @binding(1) var<storage, read> pos: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read> vel: array<vec4<f32>>;
@group(0) @binding(3) var<storage, read> info: array<u32>;
@group(0) @binding(4) var<storage, read> pc: array<vec2<f32>>;
@group(0) @binding(5) var<storage, read> nbr_offset: array<u32>;
@group(0) @binding(6) var<storage, read_write> acc: array<vec4<f32>>;
@group(0) @binding(7) var<storage, read> wall_vel: array<vec4<f32>>;
@group(0) @binding(8) var<storage, read> normal: array<vec4<f32>>;
@group(0) @binding(9) var<storage, read> thermal: array<vec4<f32>>;
@group(1) @binding(1) var<storage, read> nbr_list: array<u32>;

fn per_particle(i: u32) {
    let pi = pos[i];
    let vi = vel[i];
    let pci = pc[i];
    let h = params.h;
    let support = 2.0 * h;
    // The seed's mu_ij: h u.r / (r^2 + eps^2 h^2).
    let eps2 = flow.eps * flow.eps * h * h;
    let pi_term = pci.x / (vi.w * vi.w);
    let r0 = flow.lj_range;
    var mu_i = 0.0;
    if (VISCOUS) {
        mu_i = materials[material_of(info[i])].viscosity;
    }
    var ni = vec4<f32>(0.0);
    var ui = vec3<f32>(0.0);
    var si = vec3<f32>(0.0);
    var curv_d = 0.0;
    var curv_t = 0.0;
    if (CAPILLARY) {
        ni = normal[i];
        ui = ni.xyz / max(length(ni.xyz), 1e-30);
    }
    var a = vec3<f32>(0.0);
    var drho = 0.0;
    let span = chunk_entries(nbr_offset[i], nbr_offset[i + 1u]);
    for (var k = span.x; k < span.y; k = k + 1u) {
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
        if (VISCOUS) {
            var uj = vj.xyz;
            var mu_j = mu_i;
            var rho_j = vj.w;
            if (has(infj, MOBILE)) {
                mu_j = materials[material_of(infj)].viscosity;
            } else {
                uj = wall_vel[j].xyz;
                rho_j = vi.w;
            }
            a = a + pj.w * (mu_i + mu_j) * dot(r, grad) / (vi.w * rho_j * (len * len + 0.001 * h * h))
                * (vi.xyz - uj);
        }
        if (CAPILLARY && has(infj, MOBILE)) {
            let nj = normal[j];
            let lj = length(nj.xyz);
            let wj = min(lj * h, 1.0);
            if (wj > 0.05) {
                let vol = wj * pj.w / vj.w;
                curv_d = curv_d + vol * dot(nj.xyz / lj - ui, grad);
                let rn = dot(r, ui);
                curv_t = curv_t - vol * kernel_dw(len) / len * (len * len - rn * rn);
            }
        }
        // Only metal that has never melted repels: a particle that froze a moment ago may sit
        // closer to its liquid neighbours than r0, and a Lennard-Jones kick then throws them
        // out; the wall pressure alone holds liquid off resolidified metal.
        if (!has(infj, MOBILE) && !has(infj, FUSED) && len < r0) {
            let q2 = (r0 / len) * (r0 / len);
            let q6 = q2 * q2 * q2;
            a = a + flow.lj_strength * (q6 * q6 - q6) / (len * len) * r;
        }
    }
    if (CAPILLARY && curv_t > 0.0 && length(ni.xyz) * h > 0.05) {
        // n points into the liquid: the curvature of a convex face is positive.
        // The curvature at the particle's own layer, taken out to the face ni.w deeper,
        // k / (1 + k d / 2): a particle one layer inside a drop of radius R sees 2 / (R - d).
        let local = -2.0 * curv_d / curv_t;
        let kappa = clamp(local / max(1.0 + 0.5 * local * ni.w, 0.5), -2.0 / h, 2.0 / h);
        let sigma = surface_tension(materials[material_of(info[i])], thermal[i].x);
        si = sigma * kappa * ni.xyz / vi.w;
    }
    acc[i] = vec4<f32>(a + si + flow.gravity, drho);
}

