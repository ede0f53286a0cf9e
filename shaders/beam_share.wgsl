// The beam's share of every particle this heat step: the mass of its lattice cell inside the
// cone (kg), m_i |cell_i and cone| / |cell_i|, so the source, uniform per unit mass in the
// cone as the seed has it, is integrated over the particle's volume. Partials: x the shares of
// the particles present, y those of evaporated ones (still where they left), which
// beam.void = "transmit" lets the beam pass through. SUM (beam.void = "wall", after
// beam_wall.wgsl moved evaporated particles' shares to the cavity's wall): only the partials of
// the shares as they now stand.
#import index
#import params
#import flags
#import reduce
#import heat
#import reduce_entry

@group(0) @binding(1) var<storage, read> pos: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read> info: array<u32>;
@group(0) @binding(3) var<storage, read> sim: SimState;
@group(0) @binding(4) var<storage, read_write> partials: array<vec4<f32>>;
@group(0) @binding(5) var<storage, read_write> beam_share: array<f32>;

override SUM: bool = false;

fn reduce_skipped() -> bool {
    return false;
}

fn per_particle(i: u32) -> vec4<f32> {
    if (SUM) {
        return vec4<f32>(beam_share[i], 0.0, 0.0, 0.0);
    }
    let inf = info[i];
    let share = cone_cell_mass(pos[i], inf, sim.time, sim.dt_heat);
    if (has(inf, REMOVED)) {
        beam_share[i] = 0.0;
        return vec4<f32>(0.0, share, 0.0, 0.0);
    }
    beam_share[i] = share;
    return vec4<f32>(share, 0.0, 0.0, 0.0);
}
