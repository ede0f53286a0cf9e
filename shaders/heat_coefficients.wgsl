// The linear system of one nonlinear pass of the implicit heat step, for the temperature
// change x over the step (backward Euler on the enthalpy form, eq. 5 of the seed):
//   (m_i c_i + sum_j G_ij) x_i - sum_j G_ij x_j = b_i,
//   b_i = -m_i (H_i - H_i^n) + dt Q_i + gamma m_i c_prev_i + sum_j G_ij (T_j - T_i),
// with G_ij = beta dt chi_ij geo_ij (beta, gamma: time_weights in heat.wgsl; 1, 0 for backward
// Euler) (geo from heat_geometry.wgsl; chi_ij the seed's modified
// harmonic mean of conductivities). The matrix is symmetric and each pair's fluxes are
// opposite, so energy is conserved. A fixed-temperature neighbour moves to the right-hand side.
// system[i] = (diagonal, b_i, sum over fixed neighbours of G, of G T_b); coef[k] = G of entry k
// (0 for fixed and removed neighbours).
// A neighbour is read from pair_state (its T, chi and flags in one vec2: pair_state.wgsl); its
// flags word only where the case has several materials (MIXED).
#import index
#import cells
#import chunk
#import flags
#import material
#import heat
#import chunk_entry
#import heat_system
#import pair_state

override MIXED: bool = true;

@group(0) @binding(11) var<storage, read_write> guard: array<atomic<u32>>;
@group(1) @binding(2) var<storage, read_write> coef: array<f32>;
@group(1) @binding(3) var<storage, read> geo: array<f32>;
@group(0) @binding(13) var<storage, read> pair_state: array<vec2<f32>>;

fn per_particle(i: u32) {
    let span = chunk_entries(nbr_offset[i], nbr_offset[i + 1u]);
    let inf = info[i];
    if (has(inf, FIXED) || has(inf, REMOVED)) {
        for (var k = span.x; k < span.y; k = k + 1u) {
            coef[k] = 0.0;
        }
        system[i] = vec4<f32>(1.0, 0.0, 0.0, 0.0);
        return;
    }
    let weights = time_weights(sim.dt_heat, sim.dt_history);
    let dt = weights.x * sim.dt_heat;
    let ti = thermal[i];
    let mi = materials[material_of(inf)];
    let mass = pos[i].w;
    let piece = conductivity_piece(mi, ti.x);
    var diag = mass * ti.y;
    var flux = 0.0;
    var g_fixed = 0.0;
    var gt_fixed = 0.0;
    for (var k = span.x; k < span.y; k = k + 1u) {
        let j = entry_index(nbr_list[k]);
        let sj = pair_state[j];
        if (pair_removed(sj)) {
            coef[k] = 0.0;
            continue;
        }
        let tj = sj.x;
        // Most neighbours share the particle's material: load another only when needed.
        var mj = mi;
        if (MIXED) {
            let infj = info[j];
            if (material_of(infj) != material_of(inf)) {
                mj = materials[material_of(infj)];
            }
        }
        let g = dt * geo[k] * pair_conductivity(mi, ti.x, ti.z, piece, mj, tj, pair_chi(sj));
        if (pair_fixed(sj)) {
            g_fixed = g_fixed + g;
            gt_fixed = gt_fixed + g * tj;
            coef[k] = 0.0;
        } else {
            coef[k] = g;
        }
        diag = diag + g;
        flux = flux + g * (tj - ti.x);
    }
    var q = 0.0;
    if (sim.beam_mass > 0.0) {
        q = sim.beam_power * beam_share[i] / sim.beam_mass;
    }
    let h = enthalpy[i];
    let rhs = with_history(-mass * (h.x - h.y) + sim.dt_heat * q + flux, i, weights.y, mass);
    // The particle's own terms, before any neighbour's: where a non-finite value starts. (The
    // solve spreads it to every particle within a step.)
    if (!finite(h.x) || !finite(h.y) || !finite(q) || !finite(mass * ti.y)) {
        atomicMin(&guard[0], i);
    }
    system[i] = vec4<f32>(diag, rhs, g_fixed, gt_fixed);
}
