//! A material of the case resolved and checked: its tables, phase temperatures and latent
//! heats, each rule naming the key it checks.

use super::material::{self, Material};
use super::spec;
use super::validate::Checker;

pub(super) fn resolve_material(
    c: &mut Checker,
    name: &str,
    m: &spec::MaterialSpec,
) -> Option<Material> {
    let key = |f: &str| format!("materials.{name}.{f}");
    let base = match &m.base {
        Some(b) => match material::builtin(b) {
            Some(mat) => Some(mat),
            None => {
                c.fail(
                    key("base"),
                    format!("unknown built-in material {b:?} (known: iron)"),
                );
                return None;
            }
        },
        None => None,
    };
    let mut missing = false;
    let mut get = |c: &mut Checker, f: &str, v: Option<f64>, b: Option<f64>| -> f64 {
        match v.or(b) {
            Some(x) => x,
            None => {
                c.fail(key(f), "missing (give it, or `base` a built-in material)");
                missing = true;
                0.0
            }
        }
    };
    let b = base.as_ref();
    // Each property from the case, else from the base material, else missing.
    macro_rules! prop {
        ($f:ident) => {
            get(c, stringify!($f), m.$f, b.map(|b| b.$f))
        };
    }
    let mat = Material {
        name: name.to_owned(),
        solid_density: prop!(solid_density),
        solid: Vec::new(),
        liquid_cp: prop!(liquid_cp),
        liquid_conductivity: prop!(liquid_conductivity),
        liquid_density: prop!(liquid_density),
        liquid_density_slope: prop!(liquid_density_slope),
        melting_temperature: prop!(melting_temperature),
        latent_heat_fusion: prop!(latent_heat_fusion),
        boiling_temperature: prop!(boiling_temperature),
        latent_heat_vaporisation: prop!(latent_heat_vaporisation),
        gas_cp: prop!(gas_cp),
        gas_conductivity: prop!(gas_conductivity),
        molar_mass: prop!(molar_mass),
        liquid_viscosity: m.liquid_viscosity.or(b.and_then(|b| b.liquid_viscosity)),
        surface_tension: m.surface_tension.or(b.and_then(|b| b.surface_tension)),
        surface_tension_slope: m
            .surface_tension_slope
            .or(b.map(|b| b.surface_tension_slope))
            .unwrap_or(0.0),
    };
    let solid = m.solid.clone().or(base.map(|b| b.solid));
    if solid.is_none() {
        c.fail(
            key("solid"),
            "missing: a table of { T, cp, conductivity } rows",
        );
    }
    if missing || solid.is_none() {
        return None;
    }
    let mat = Material {
        solid: solid.unwrap(),
        ..mat
    };
    check(c, &key, &mat).then_some(mat)
}

/// The rules a resolved material must meet; false if any fails.
fn check(c: &mut Checker, key: &dyn Fn(&str) -> String, mat: &Material) -> bool {
    let mut ok = true;
    if mat.solid.is_empty() {
        c.fail(key("solid"), "needs at least one row");
        ok = false;
    }
    for (i, r) in mat.solid.iter().enumerate() {
        ok &= c.positive(&key(&format!("solid[{i}].T")), r.t);
        ok &= c.positive(&key(&format!("solid[{i}].cp")), r.cp);
        ok &= c.positive(&key(&format!("solid[{i}].conductivity")), r.conductivity);
        if i > 0 && r.t <= mat.solid[i - 1].t {
            c.fail(
                key(&format!("solid[{i}].T")),
                format!(
                    "the table must be strictly increasing in T: {} K follows {} K",
                    r.t,
                    mat.solid[i - 1].t
                ),
            );
            ok = false;
        }
    }
    for (f, v) in [
        ("solid_density", mat.solid_density),
        ("liquid_cp", mat.liquid_cp),
        ("liquid_conductivity", mat.liquid_conductivity),
        ("liquid_density", mat.liquid_density),
        ("melting_temperature", mat.melting_temperature),
        ("latent_heat_fusion", mat.latent_heat_fusion),
        ("boiling_temperature", mat.boiling_temperature),
        ("latent_heat_vaporisation", mat.latent_heat_vaporisation),
        ("gas_cp", mat.gas_cp),
        ("gas_conductivity", mat.gas_conductivity),
        ("molar_mass", mat.molar_mass),
    ] {
        ok &= c.positive(&key(f), v);
    }
    if mat.melting_temperature >= mat.boiling_temperature {
        c.fail(
            key("melting_temperature"),
            format!(
                "must be below boiling_temperature ({} K >= {} K)",
                mat.melting_temperature, mat.boiling_temperature
            ),
        );
        ok = false;
    }
    for (f, v) in [
        ("liquid_viscosity", mat.liquid_viscosity),
        ("surface_tension", mat.surface_tension),
    ] {
        if let Some(v) = v.filter(|v| !(v.is_finite() && *v >= 0.0)) {
            c.fail(key(f), format!("must be a finite number >= 0, got {v}"));
            ok = false;
        }
    }
    if !mat.surface_tension_slope.is_finite() {
        c.fail(key("surface_tension_slope"), "must be a finite number");
        ok = false;
    }
    let rho_at_boil = mat.liquid_density
        - mat.liquid_density_slope * (mat.boiling_temperature - mat.melting_temperature);
    if ok && rho_at_boil <= 0.0 {
        c.fail(
            key("liquid_density_slope"),
            format!("makes the liquid density {rho_at_boil} kg/m^3 at boiling"),
        );
        ok = false;
    }
    ok
}

/// `[flow] model = "metal"` needs the viscosity and surface tension of every material that can
/// flow (a body that is not rigid).
pub(super) fn check_melt_properties(
    c: &mut Checker,
    spec: &spec::CaseFile,
    bodies: &[super::Body],
    mats: &[Material],
) {
    if !(spec.physics.flow && spec.flow.physical_melt()) {
        return;
    }
    let mut seen = Vec::new();
    for b in bodies.iter().filter(|b| !b.rigid) {
        if seen.contains(&b.material) {
            continue;
        }
        seen.push(b.material);
        let m = &mats[b.material];
        for (f, v) in [
            ("liquid_viscosity", m.liquid_viscosity),
            ("surface_tension", m.surface_tension),
        ] {
            if v.is_none() {
                c.fail(
                    format!("materials.{}.{f}", m.name),
                    "missing: [flow] model = \"metal\" needs it for every material that can melt (or use model = \"seed\")",
                );
            }
        }
    }
}
