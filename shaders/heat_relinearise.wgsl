// The linear system of a later nonlinear pass of the heat step (heat_coefficients.wgsl makes the
// first): the pairs' conductances G_ij stay those of the step's start (chi at T^n: conductivity
// lagged, as in semi-implicit enthalpy schemes), and only what the enthalpy's linearisation
// changes is rebuilt from the state after the last pass:
//   diagonal m_i c_i + sum_j G_ij,
//   b_i = -m_i (H_i - H_i^n) + dt Q_i + gamma m_i c_prev_i + sum_j G_ij (T_j - T_i).
// One load of coef, of the list and of T_j per pair (the first pass also evaluates chi_ij and
// reads the geometry): a pass costs about a matrix-vector product instead of six.
// Fixed neighbours keep their sums in system.z and .w (coef is 0 for them and for removed ones).
#import index
#import cells
#import chunk
#import flags
#import heat
#import chunk_entry
#import heat_system

@group(1) @binding(2) var<storage, read> coef: array<f32>;

fn per_particle(i: u32) {
    let inf = info[i];
    if (has(inf, FIXED) || has(inf, REMOVED)) {
        return;
    }
    let span = chunk_entries(nbr_offset[i], nbr_offset[i + 1u]);
    let ti = thermal[i];
    let s = system[i];
    // Differences T_j - T_i summed, not sum G T_j - T_i sum G: in f32 that difference of two
    // sums of ~1000 K terms loses the flux (it broke the energy balance by 5e-3 over a melt).
    var g_sum = s.z;
    var flux = s.w - s.z * ti.x;
    for (var k = span.x; k < span.y; k = k + 1u) {
        let g = coef[k];
        // 0 for a removed neighbour, whose temperature is not read (it may be anything)
        if (g != 0.0) {
            g_sum = g_sum + g;
            flux = flux + g * (thermal[entry_index(nbr_list[k])].x - ti.x);
        }
    }
    var q = 0.0;
    if (sim.beam_mass > 0.0) {
        q = sim.beam_power * beam_share[i] / sim.beam_mass;
    }
    let mass = pos[i].w;
    let h = enthalpy[i];
    let gamma = time_weights(sim.dt_heat, sim.dt_history).y;
    let rhs = with_history(-mass * (h.x - h.y) + sim.dt_heat * q + flux, i, gamma, mass);
    system[i] = vec4<f32>(mass * ti.y + g_sum, rhs, s.z, s.w);
}
