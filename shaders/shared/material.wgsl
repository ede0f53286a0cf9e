// Material properties on the GPU (Rust: heat::gpu_types::MaterialGpu). Importing this file binds
// `materials` at group 0 binding 20 and `material_rows` at 21.
//
// Specific enthalpy H (J/kg) counts from 0 K with the first row's cp below it. Melting and
// boiling are isothermal: between h_melt_start and + latent fusion the temperature is T_m.

struct Material {
    // x: first row in material_rows, y: number of rows
    table: vec4<u32>,
    // x: T_m (K), y: T_b (K), z: H at the start of melting, w: latent heat of fusion (J/kg)
    melt: vec4<f32>,
    // x: liquid cp, y: liquid conductivity, z: latent heat of vaporisation, w: H at boiling start
    liquid: vec4<f32>,
    // x: gas cp, y: gas conductivity, z: solid density, w: liquid density at T_m
    gas: vec4<f32>,
    // x: thermal slope A of the liquid density (kg/(m^3 K)), y: gas constant R/M (J/(kg K))
    extra: vec4<f32>,
    // x: liquid dynamic viscosity (Pa s), y: surface tension at T_m (N/m), z: its slope
    // d sigma / dT (N/(m K))
    fluid: vec4<f32>,
}

fn surface_tension(m: Material, t: f32) -> f32 {
    return max(m.fluid.y + m.fluid.z * (t - m.melt.x), 0.0);
}

@group(0) @binding(20) var<storage, read> materials: array<Material>;
// rows: T (K), cp (J/(kg K)), conductivity (W/(m K)), H at T (J/kg)
@group(0) @binding(21) var<storage, read> material_rows: array<vec4<f32>>;

// Apparent heat capacity used to linearise across a latent plateau: the latent heat spread
// over this many kelvin.
const PLATEAU_WIDTH: f32 = 1.0;

fn h_melt_end(m: Material) -> f32 {
    return m.melt.z + m.melt.w;
}

fn h_boil_end(m: Material) -> f32 {
    return m.liquid.w + m.liquid.z;
}

fn solid_temperature(m: Material, h: f32) -> f32 {
    let first = material_rows[m.table.x];
    if (h <= first.w) {
        return h / first.y;
    }
    let n = m.table.y;
    for (var k = 1u; k < n; k = k + 1u) {
        let b = material_rows[m.table.x + k];
        if (h <= b.w) {
            let a = material_rows[m.table.x + k - 1u];
            let s = (b.y - a.y) / (b.x - a.x);
            let dh = h - a.w;
            return a.x + 2.0 * dh / (a.y + sqrt(max(a.y * a.y + 2.0 * s * dh, 0.0)));
        }
    }
    let last = material_rows[m.table.x + n - 1u];
    return last.x + (h - last.w) / last.y;
}

// Where T lies in the solid table: 0 at or below the first row, the row count past the last,
// else the row k with row k-1 < T <= row k.
fn solid_row(m: Material, t: f32) -> u32 {
    if (t <= material_rows[m.table.x].x) {
        return 0u;
    }
    let n = m.table.y;
    for (var k = 1u; k < n; k = k + 1u) {
        if (t <= material_rows[m.table.x + k].x) {
            return k;
        }
    }
    return n;
}

// Solid cp (x) and conductivity (y) at T: linear between rows, constant beyond.
fn solid_props(m: Material, t: f32) -> vec2<f32> {
    let k = solid_row(m, t);
    if (k == 0u) {
        return material_rows[m.table.x].yz;
    }
    if (k == m.table.y) {
        return material_rows[m.table.x + k - 1u].yz;
    }
    let a = material_rows[m.table.x + k - 1u];
    let b = material_rows[m.table.x + k];
    return mix(a.yz, b.yz, (t - a.x) / (b.x - a.x));
}

fn temperature_of(m: Material, h: f32) -> f32 {
    if (h >= h_boil_end(m)) {
        return m.melt.y + (h - h_boil_end(m)) / m.gas.x;
    }
    if (h >= m.liquid.w) {
        return m.melt.y;
    }
    if (h >= h_melt_end(m)) {
        return m.melt.x + (h - h_melt_end(m)) / m.liquid.x;
    }
    if (h >= m.melt.z) {
        return m.melt.x;
    }
    return solid_temperature(m, h);
}

fn liquid_fraction(m: Material, h: f32) -> f32 {
    return clamp((h - m.melt.z) / m.melt.w, 0.0, 1.0);
}

// dH/dT at state H (J/(kg K)); on a latent plateau, the latent heat over PLATEAU_WIDTH.
fn capacity_of(m: Material, h: f32) -> f32 {
    if (h >= h_boil_end(m)) {
        return m.gas.x;
    }
    if (h >= m.liquid.w) {
        return m.liquid.z / PLATEAU_WIDTH;
    }
    if (h >= h_melt_end(m)) {
        return m.liquid.x;
    }
    if (h >= m.melt.z) {
        return m.melt.w / PLATEAU_WIDTH;
    }
    return solid_props(m, solid_temperature(m, h)).x;
}

// Conductivity of a particle in state H: by phase, blended by the fraction on a plateau.
fn conductivity_of(m: Material, h: f32) -> f32 {
    if (h >= h_boil_end(m)) {
        return m.gas.y;
    }
    if (h >= m.liquid.w) {
        let f = (h - m.liquid.w) / m.liquid.z;
        return mix(m.liquid.y, m.gas.y, f);
    }
    if (h >= h_melt_end(m)) {
        return m.liquid.y;
    }
    if (h >= m.melt.z) {
        let f = (h - m.melt.z) / m.melt.w;
        return mix(conductivity_at(m, m.melt.x), m.liquid.y, f);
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
    if (t > m.melt.y) {
        return ChiPiece(m.melt.y, 3.4e38, m.melt.y, m.gas.y, 0.0);
    }
    if (t > m.melt.x) {
        return ChiPiece(m.melt.x, m.melt.y, m.melt.x, m.liquid.y, 0.0);
    }
    let k = solid_row(m, t);
    if (k == 0u) {
        let first = material_rows[m.table.x];
        return ChiPiece(-3.4e38, first.x, first.x, first.z, 0.0);
    }
    let a = material_rows[m.table.x + k - 1u];
    if (k == m.table.y) {
        return ChiPiece(a.x, m.melt.x, a.x, a.z, 0.0);
    }
    let b = material_rows[m.table.x + k];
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
    if (mi.table.x == mj.table.x) {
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
