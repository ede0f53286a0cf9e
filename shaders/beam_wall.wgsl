// beam.void = "wall": the cone's share of an evaporated particle goes to the metal around the
// cavity it left, the particles within its kernel, not to all the metal left in the cone
// ("share"). So each depth of the cone keeps its part of the power, absorbed by the cavity's wall
// there, and the power per unit area of the wall does not grow as the spacing shrinks.
// PASS 1, at each evaporated particle j: wall_weight[j] = s_j / sum_k m_k W_jk over the present
//   metal k around it (s_j its cell's mass in the cone, beam_share.wgsl; 0 with none around).
// PASS 2, at each present particle i: beam_share[i] += m_i sum_j wall_weight[j] W_ij over the
//   evaporated j around it. The shares still sum to the cone's whole share, less that of
//   evaporated particles with no metal within their kernel, which the metal left in the cone
//   takes as under "share" (heat_ledger.wgsl divides by the sum, beam_share.wgsl SUM).
// wall_weight is the solve's scratch q, free until the first solve of the step.
#import index
#import cells
#import chunk
#import kernel
#import flags
#import params
#import heat
#import chunk_entry
#import list_neighbour

override PASS: u32 = 1u;

@group(0) @binding(1) var<storage, read> pos: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read> info: array<u32>;
@group(0) @binding(3) var<storage, read> nbr_offset: array<u32>;
@group(0) @binding(4) var<storage, read> sim: SimState;
@group(0) @binding(5) var<storage, read_write> wall_weight: array<f32>;
@group(0) @binding(6) var<storage, read_write> beam_share: array<f32>;
@group(1) @binding(1) var<storage, read> nbr_list: array<u32>;

// Metal that takes the beam: present and not held at a fixed temperature.
fn absorbs(inf: u32) -> bool {
    return !has(inf, REMOVED) && !has(inf, FIXED);
}

// PASS 1: the weight of evaporated particle i (0 for any other).
fn wall_weight_of(i: u32, inf: u32) -> f32 {
    if (!has(inf, REMOVED)) {
        return 0.0;
    }
    let p = pos[i];
    let share = cone_cell_mass(p, inf, sim.time, sim.dt_heat);
    if (share <= 0.0) {
        return 0.0;
    }
    let span = chunk_entries(nbr_offset[i], nbr_offset[i + 1u]);
    var around = 0.0;
    for (var k = span.x; k < span.y; k = k + 1u) {
        let n = list_neighbour(k, p.xyz);
        if (absorbs(n.info)) {
            around = around + n.p.w * kernel_w_h(n.len, pair_h(inf, n.info));
        }
    }
    if (around > 0.0) {
        return share / around;
    }
    return 0.0;
}

fn per_particle(i: u32) {
    let inf = info[i];
    if (PASS == 1u) {
        wall_weight[i] = wall_weight_of(i, inf);
        return;
    }
    if (!absorbs(inf)) {
        return;
    }
    let p = pos[i];
    let span = chunk_entries(nbr_offset[i], nbr_offset[i + 1u]);
    var gathered = 0.0;
    for (var k = span.x; k < span.y; k = k + 1u) {
        let e = nbr_list[k];
        let j = entry_index(e);
        let infj = info[j];
        if (has(infj, REMOVED)) {
            let w = wall_weight[j];
            if (w > 0.0) {
                let r = p.xyz - (pos[j].xyz + entry_shift(e));
                gathered = gathered + w * kernel_w_h(length(r), pair_h(inf, infj));
            }
        }
    }
    beam_share[i] = beam_share[i] + p.w * gathered;
}
