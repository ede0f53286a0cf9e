// Material properties on the GPU. Importing this file binds
// `materials` at group 0 binding 20 and `material_rows` at 21.
//
// Specific enthalpy H (J/kg) counts from 0 K with the first row's cp below it. Melting and
// boiling are isothermal: between h_melt_start and + latent fusion the temperature is T_m.

// struct Material: declared once in Rust (src/heat/gpu_types.rs, MaterialGpu), emitted by the
// composer.

fn surface_tension(m: Material, t: f32) -> f32 {
    let dt = t - m.melting_temperature;
    return max(m.surface_tension_at_melt + m.surface_tension_slope * dt, 0.0);
}

@group(0) @binding(20) var<storage, read> materials: array<Material>;
// rows: T (K), cp (J/(kg K)), conductivity (W/(m K)), H at T (J/kg)
@group(0) @binding(21) var<storage, read> material_rows: array<vec4<f32>>;

// Apparent heat capacity used to linearise across a latent plateau: the latent heat spread
// over this many kelvin.
const PLATEAU_WIDTH: f32 = 1.0;

fn h_melt_end(m: Material) -> f32 {
    return m.h_melt_start + m.latent_fusion;
}

fn h_boil_end(m: Material) -> f32 {
    return m.h_boil_start + m.latent_vaporisation;
}

fn solid_temperature(m: Material, h: f32) -> f32 {
    let first = material_rows[m.first_row];
    if (h <= first.w) {
        return h / first.y;
    }
    let n = m.row_count;
    for (var k = 1u; k < n; k = k + 1u) {
        let b = material_rows[m.first_row + k];
        if (h <= b.w) {
            let a = material_rows[m.first_row + k - 1u];
            let s = (b.y - a.y) / (b.x - a.x);
            let dh = h - a.w;
            return a.x + 2.0 * dh / (a.y + sqrt(max(a.y * a.y + 2.0 * s * dh, 0.0)));
        }
    }
    let last = material_rows[m.first_row + n - 1u];
    return last.x + (h - last.w) / last.y;
}

// Where T lies in the solid table: 0 at or below the first row, the row count past the last,
// else the row k with row k-1 < T <= row k.
fn solid_row(m: Material, t: f32) -> u32 {
    if (t <= material_rows[m.first_row].x) {
        return 0u;
    }
    let n = m.row_count;
    for (var k = 1u; k < n; k = k + 1u) {
        if (t <= material_rows[m.first_row + k].x) {
            return k;
        }
    }
    return n;
}

// Solid cp (x) and conductivity (y) at T: linear between rows, constant beyond.
fn solid_props(m: Material, t: f32) -> vec2<f32> {
    let k = solid_row(m, t);
    if (k == 0u) {
        return material_rows[m.first_row].yz;
    }
    if (k == m.row_count) {
        return material_rows[m.first_row + k - 1u].yz;
    }
    let a = material_rows[m.first_row + k - 1u];
    let b = material_rows[m.first_row + k];
    return mix(a.yz, b.yz, (t - a.x) / (b.x - a.x));
}

fn temperature_of(m: Material, h: f32) -> f32 {
    if (h >= h_boil_end(m)) {
        return m.boiling_temperature + (h - h_boil_end(m)) / m.gas_cp;
    }
    if (h >= m.h_boil_start) {
        return m.boiling_temperature;
    }
    if (h >= h_melt_end(m)) {
        return m.melting_temperature + (h - h_melt_end(m)) / m.liquid_cp;
    }
    if (h >= m.h_melt_start) {
        return m.melting_temperature;
    }
    return solid_temperature(m, h);
}

fn liquid_fraction(m: Material, h: f32) -> f32 {
    return clamp((h - m.h_melt_start) / m.latent_fusion, 0.0, 1.0);
}

// dH/dT at state H (J/(kg K)); on a latent plateau, the latent heat over PLATEAU_WIDTH.
fn capacity_of(m: Material, h: f32) -> f32 {
    if (h >= h_boil_end(m)) {
        return m.gas_cp;
    }
    if (h >= m.h_boil_start) {
        return m.latent_vaporisation / PLATEAU_WIDTH;
    }
    if (h >= h_melt_end(m)) {
        return m.liquid_cp;
    }
    if (h >= m.h_melt_start) {
        return m.latent_fusion / PLATEAU_WIDTH;
    }
    return solid_props(m, solid_temperature(m, h)).x;
}

// Conductivity of a particle in state H: by phase, blended by the fraction on a plateau.
fn conductivity_of(m: Material, h: f32) -> f32 {
    if (h >= h_boil_end(m)) {
        return m.gas_conductivity;
    }
    if (h >= m.h_boil_start) {
        let f = (h - m.h_boil_start) / m.latent_vaporisation;
        return mix(m.liquid_conductivity, m.gas_conductivity, f);
    }
    if (h >= h_melt_end(m)) {
        return m.liquid_conductivity;
    }
    if (h >= m.h_melt_start) {
        let f = (h - m.h_melt_start) / m.latent_fusion;
        return mix(conductivity_at(m, m.melting_temperature), m.liquid_conductivity, f);
    }
    return conductivity_at(m, solid_temperature(m, h));
}

// A piece of the seed's chi(T), the material's conductivity by phase: linear in T on (lo, hi],
// chi = k0 + slope (T - t0). A particle finds its own piece once; most of its pairs' mean
// temperatures lie in it, and then chi(T_ij) needs no search of the table.
struct ChiPiece {
    lo: f32,
    hi: f32,
    t0: f32,
    k0: f32,
    slope: f32,
}

fn conductivity_piece(m: Material, t: f32) -> ChiPiece {
    if (t > m.boiling_temperature) {
        let tb = m.boiling_temperature;
        return ChiPiece(tb, 3.4e38, tb, m.gas_conductivity, 0.0);
    }
    if (t > m.melting_temperature) {
        let tm = m.melting_temperature;
        return ChiPiece(tm, m.boiling_temperature, tm, m.liquid_conductivity, 0.0);
    }
    let k = solid_row(m, t);
    if (k == 0u) {
        let first = material_rows[m.first_row];
        return ChiPiece(-3.4e38, first.x, first.x, first.z, 0.0);
    }
    let a = material_rows[m.first_row + k - 1u];
    if (k == m.row_count) {
        return ChiPiece(a.x, m.melting_temperature, a.x, a.z, 0.0);
    }
    let b = material_rows[m.first_row + k];
    return ChiPiece(a.x, b.x, a.x, a.z, (b.z - a.z) / (b.x - a.x));
}

fn piece_value(p: ChiPiece, t: f32) -> f32 {
    return p.k0 + p.slope * (t - p.t0);
}

// chi(T) of a material whose piece at some nearby temperature is p.
fn conductivity_near(m: Material, p: ChiPiece, t: f32) -> f32 {
    if (t > p.lo && t <= p.hi) {
        return piece_value(p, t);
    }
    return piece_value(conductivity_piece(m, t), t);
}

// Conductivity of the material at temperature T (the seed's chi(T)), by phase.
fn conductivity_at(m: Material, t: f32) -> f32 {
    return piece_value(conductivity_piece(m, t), t);
}

// The seed's modified harmonic mean of two particles' conductivities, with T_ij their mean
// temperature: a_i = chi_i(T_i) + chi_i(T_ij); chi_ij = a_i a_j / (a_i + a_j). Arguments: each
// particle's material, temperature and own conductivity, and the piece of chi that holds T_i.
// Two particles of one material (one property table) share chi(T_ij): one evaluation, not two.
fn pair_conductivity(mi: Material, ti: f32, ki: f32, pi: ChiPiece, mj: Material, tj: f32,
                     kj: f32) -> f32 {
    let tij = 0.5 * (ti + tj);
    var ai = ki + ki;
    var aj = kj + kj;
    if (mi.first_row == mj.first_row) {
        if (tij != ti || tij != tj) {
            let kij = conductivity_near(mi, pi, tij);
            if (tij != ti) {
                ai = ki + kij;
            }
            if (tij != tj) {
                aj = kj + kij;
            }
        }
    } else {
        if (tij != ti) {
            ai = ki + conductivity_near(mi, pi, tij);
        }
        if (tij != tj) {
            aj = kj + conductivity_at(mj, tij);
        }
    }
    return ai * aj / (ai + aj);
}
