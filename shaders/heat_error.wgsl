// The time error of a heat step, estimated from the step itself: backward Euler's local error
// is -dt^2/2 H'', and the difference of this step's enthalpy change from the last one's (scaled
// by the steps' ratio w) measures it: e_i = (dH_i - w dH_prev_i) / 2. The beam's deposit is
// taken out of both: it enters exactly (its energy, at the step's middle position), and where
// metal boils off the cone's share jumps from one step to the next, which no step length
// resolves. Partials: x the mass-weighted sum of e_i^2, y that of dH_i^2 (the whole change), so
// the ledger (LEDGER_TIME_ERROR) can form the step's relative error |e| / |dH|. Particles about
// to boil off are left out. dh_prev takes this step's change less the deposit, and keeps the
// last one's (BDF2's history and its error estimate, bdf2_error).
#import index
#import params
#import flags
#import material
#import reduce
#import heat
#import reduce_entry

@group(0) @binding(1) var<storage, read> pos: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read> enthalpy: array<vec2<f32>>;
@group(0) @binding(3) var<storage, read> info: array<u32>;
@group(0) @binding(4) var<storage, read> sim: SimState;
@group(0) @binding(5) var<storage, read_write> dh_prev: array<vec2<f32>>;
@group(0) @binding(6) var<storage, read_write> partials: array<vec4<f32>>;
@group(0) @binding(7) var<storage, read> beam_share: array<f32>;

fn reduce_skipped() -> bool {
    return false;
}

// BDF2's local error, -h^3 H''' (1 + w)^2 / (6 w (1 + 2w)) with w = h / k (h, k, l: this step
// and the two before), H''' from the third divided difference of the conducted enthalpy over
// the last four step ends (exact for a cubic); 0 (not known) without two earlier steps.
fn bdf2_error(conducted: f32, last: vec2<f32>) -> f32 {
    let h = sim.dt_heat;
    let k = sim.dt_heat_prev;
    let l = sim.dt_heat_prev2;
    if (k <= 0.0 || l <= 0.0) {
        return 0.0;
    }
    let s2 = (conducted / h - last.x / k) / (k + h);
    let s1 = (last.x / k - last.y / l) / (l + k);
    let third = (s2 - s1) / (l + k + h);
    let w = h / k;
    return h * h * h * (1.0 + w) * (1.0 + w) / (w * (1.0 + 2.0 * w)) * third;
}

fn per_particle(i: u32) -> vec4<f32> {
    var w = 0.0;
    if (sim.dt_heat_prev > 0.0) {
        w = sim.dt_heat / sim.dt_heat_prev;
    }
    // The beam's energy per kg of cone share this step (J/kg).
    var deposit = 0.0;
    if (sim.beam_mass > 0.0) {
        deposit = sim.dt_heat * sim.beam_power / sim.beam_mass;
    }
    var c = vec4<f32>(0.0);
    let inf = info[i];
    if (!has(inf, FIXED) && !has(inf, REMOVED)) {
        let h = enthalpy[i];
        let m = pos[i].w;
        let dh = h.x - h.y;
        let conducted = dh - deposit * beam_share[i] / m;
        let last = dh_prev[i];
        if (h.x < h_boil_end(materials[material_of(inf)])) {
            var err = 0.5 * (conducted - w * last.x);
            if (heat.bdf2 == 1u) {
                err = bdf2_error(conducted, last);
            }
            c.x = m * err * err;
            c.y = m * dh * dh;
        }
        dh_prev[i] = vec2<f32>(conducted, last.x);
    }
    return c;
}
