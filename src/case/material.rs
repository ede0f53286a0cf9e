//! Materials: property tables, enthalpy H(T) and its inverse T(H), and the built-in iron.
//!
//! Specific enthalpy (J/kg) is measured from 0 K with the solid table's cp held constant below its
//! first row: H(T) = integral of cp (piecewise linear in T) plus the latent heat of melting at
//! T_m and of boiling at T_b. Melting and boiling are isothermal: between H_s(T_m) and
//! H_s(T_m) + L_f the temperature is T_m and the liquid fraction rises from 0 to 1.

use serde::{Deserialize, Serialize};

/// One row of a solid property table.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Row {
    /// temperature (K)
    #[serde(rename = "T")]
    pub t: f64,
    /// specific heat (J/(kg K))
    pub cp: f64,
    /// thermal conductivity (W/(m K))
    pub conductivity: f64,
}

/// A fully resolved material, SI units.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Material {
    pub name: String,
    /// solid density (kg/m^3)
    pub solid_density: f64,
    /// solid cp and conductivity against T, strictly increasing in T
    pub solid: Vec<Row>,
    /// liquid specific heat (J/(kg K))
    pub liquid_cp: f64,
    /// liquid conductivity (W/(m K))
    pub liquid_conductivity: f64,
    /// liquid density at the melting point (kg/m^3)
    pub liquid_density: f64,
    /// A: liquid density falls by A per kelvin above melting (kg/(m^3 K))
    pub liquid_density_slope: f64,
    /// melting temperature (K)
    pub melting_temperature: f64,
    /// latent heat of fusion (J/kg)
    pub latent_heat_fusion: f64,
    /// boiling temperature (K)
    pub boiling_temperature: f64,
    /// latent heat of vaporisation (J/kg)
    pub latent_heat_vaporisation: f64,
    /// vapour specific heat at constant pressure (J/(kg K))
    pub gas_cp: f64,
    /// vapour conductivity (W/(m K))
    pub gas_conductivity: f64,
    /// molar mass (kg/mol)
    pub molar_mass: f64,
    /// liquid dynamic viscosity (Pa s), if known (needed by `[flow] model = "metal"`)
    pub liquid_viscosity: Option<f64>,
    /// surface tension at the melting point (N/m), if known (needed by model "metal")
    pub surface_tension: Option<f64>,
    /// d sigma / dT (N/(m K))
    pub surface_tension_slope: f64,
}

/// Universal gas constant (J/(mol K)).
pub const GAS_CONSTANT: f64 = 8.314_462_618;

/// Iron as the seed gives it (MODEL.md, "Test problem"), converted to SI. The seed does not give
/// the vapour's cp: we take a monatomic ideal gas, cp = 5/2 R/M = 372 J/(kg K).
pub fn iron() -> Material {
    let rows = [
        (250.0, 0.422, 0.87),
        (400.0, 0.489, 0.70),
        (600.0, 0.574, 0.55),
        (1000.0, 0.975, 0.32),
        (1500.0, 0.654, 0.25),
        (1800.0, 0.654, 0.25),
    ];
    let molar_mass = 0.055_845;
    Material {
        name: "iron".into(),
        solid_density: 7800.0,
        // J/(g K) -> J/(kg K): x 1000; W/(cm K) -> W/(m K): x 100
        solid: rows
            .iter()
            .map(|&(t, cp, k)| Row {
                t,
                cp: cp * 1000.0,
                conductivity: k * 100.0,
            })
            .collect(),
        liquid_cp: 840.0,
        liquid_conductivity: 26.0,
        liquid_density: 6900.0,
        // 1.6e-4 g/(cm^3 K) = 0.16 kg/(m^3 K)
        liquid_density_slope: 0.16,
        melting_temperature: 1800.0,
        latent_heat_fusion: 272e3,
        boiling_temperature: 3045.0,
        latent_heat_vaporisation: 6.7e6,
        gas_cp: 2.5 * GAS_CONSTANT / molar_mass,
        gas_conductivity: 26.0,
        molar_mass,
        // Not in the seed (MODEL.md's handbook notes): liquid iron near its melting point.
        liquid_viscosity: Some(5.8e-3),
        surface_tension: Some(1.9),
        // The slope depends on the sulphur and oxygen content (it even changes sign), so the
        // built-in iron has none.
        surface_tension_slope: 0.0,
    }
}

/// The built-in materials by name.
pub fn builtin(name: &str) -> Option<Material> {
    match name {
        "iron" => Some(iron()),
        _ => None,
    }
}

impl Material {
    /// Solid cp at T: linear between rows, constant beyond.
    pub fn solid_cp(&self, t: f64) -> f64 {
        interp(&self.solid, t, |r| r.cp)
    }

    pub fn solid_conductivity(&self, t: f64) -> f64 {
        interp(&self.solid, t, |r| r.conductivity)
    }

    /// Enthalpy of the solid at T (no latent heat), integrating cp from 0 K.
    pub fn solid_enthalpy(&self, t: f64) -> f64 {
        let rows = &self.solid;
        let first = rows[0];
        if t <= first.t {
            return first.cp * t;
        }
        let mut h = first.cp * first.t;
        for w in rows.windows(2) {
            let (a, b) = (w[0], w[1]);
            if t <= b.t {
                let s = (b.cp - a.cp) / (b.t - a.t);
                let d = t - a.t;
                return h + a.cp * d + 0.5 * s * d * d;
            }
            h += 0.5 * (a.cp + b.cp) * (b.t - a.t);
        }
        let last = rows[rows.len() - 1];
        h + last.cp * (t - last.t)
    }

    /// H at the start of melting (solid at T_m).
    pub fn h_melt_start(&self) -> f64 {
        self.solid_enthalpy(self.melting_temperature)
    }
    pub fn h_melt_end(&self) -> f64 {
        self.h_melt_start() + self.latent_heat_fusion
    }
    pub fn h_boil_start(&self) -> f64 {
        self.h_melt_end() + self.liquid_cp * (self.boiling_temperature - self.melting_temperature)
    }
    pub fn h_boil_end(&self) -> f64 {
        self.h_boil_start() + self.latent_heat_vaporisation
    }

    /// Specific enthalpy of the material at T, as a solid below T_m, liquid up to T_b and
    /// vapour above; at T_m and T_b exactly, the start of the transition.
    pub fn enthalpy(&self, t: f64) -> f64 {
        let (tm, tb) = (self.melting_temperature, self.boiling_temperature);
        if t <= tm {
            self.solid_enthalpy(t)
        } else if t <= tb {
            self.h_melt_end() + self.liquid_cp * (t - tm)
        } else {
            self.h_boil_end() + self.gas_cp * (t - tb)
        }
    }

    /// Temperature at specific enthalpy H.
    pub fn temperature(&self, h: f64) -> f64 {
        let (tm, tb) = (self.melting_temperature, self.boiling_temperature);
        if h >= self.h_boil_end() {
            return tb + (h - self.h_boil_end()) / self.gas_cp;
        }
        if h >= self.h_boil_start() {
            return tb;
        }
        if h >= self.h_melt_end() {
            return tm + (h - self.h_melt_end()) / self.liquid_cp;
        }
        if h >= self.h_melt_start() {
            return tm;
        }
        // Solid: invert the piecewise quadratic segment by segment.
        let rows = &self.solid;
        let first = rows[0];
        if h <= first.cp * first.t {
            return h / first.cp;
        }
        let mut hk = first.cp * first.t;
        for w in rows.windows(2) {
            let (a, b) = (w[0], w[1]);
            let hb = hk + 0.5 * (a.cp + b.cp) * (b.t - a.t);
            if h <= hb {
                let s = (b.cp - a.cp) / (b.t - a.t);
                let dh = h - hk;
                return a.t + 2.0 * dh / (a.cp + (a.cp * a.cp + 2.0 * s * dh).max(0.0).sqrt());
            }
            hk = hb;
        }
        let last = rows[rows.len() - 1];
        last.t + (h - hk) / last.cp
    }

    /// Liquid fraction at H: 0 solid, 1 fully molten (and above).
    pub fn liquid_fraction(&self, h: f64) -> f64 {
        ((h - self.h_melt_start()) / self.latent_heat_fusion).clamp(0.0, 1.0)
    }

    /// The liquid's reference density at T with liquid fraction f (kg/m^3): CPU twin of
    /// `reference_density` in shaders/shared/flow.wgsl.
    pub fn reference_density(&self, t: f64, f: f64) -> f64 {
        if f < 1.0 {
            let s = (2.0 * f - 1.0).clamp(0.0, 1.0);
            self.solid_density + s * (self.liquid_density - self.solid_density)
        } else {
            self.liquid_density
                - self.liquid_density_slope * (t - self.melting_temperature).max(0.0)
        }
    }

    /// Surface tension at T (N/m): sigma_m + slope (T - T_m), never below 0.
    pub fn surface_tension_at(&self, t: f64) -> f64 {
        let s = self.surface_tension.unwrap_or(0.0);
        (s + self.surface_tension_slope * (t - self.melting_temperature)).max(0.0)
    }

    /// Largest thermal diffusivity over the table and the liquid (m^2/s): sets the step size.
    pub fn max_diffusivity(&self) -> f64 {
        let solid = self
            .solid
            .iter()
            .map(|r| r.conductivity / (self.solid_density * r.cp))
            .fold(0.0, f64::max);
        solid.max(self.liquid_conductivity / (self.liquid_density * self.liquid_cp))
    }
}

fn interp(rows: &[Row], t: f64, f: impl Fn(&Row) -> f64) -> f64 {
    if t <= rows[0].t {
        return f(&rows[0]);
    }
    for w in rows.windows(2) {
        if t <= w[1].t {
            let u = (t - w[0].t) / (w[1].t - w[0].t);
            return f(&w[0]) * (1.0 - u) + f(&w[1]) * u;
        }
    }
    f(&rows[rows.len() - 1])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn enthalpy_and_temperature_are_inverse() {
        let m = iron();
        for i in 0..4000 {
            let t = 1.0 + i as f64;
            if (t - m.melting_temperature).abs() < 1e-9 || (t - m.boiling_temperature).abs() < 1e-9
            {
                continue;
            }
            let back = m.temperature(m.enthalpy(t));
            assert!((back - t).abs() < 1e-9 * t, "T {t} -> {back}");
        }
    }

    #[test]
    fn enthalpy_integrates_cp() {
        let m = iron();
        // Numerical integral of cp between two temperatures against the closed form.
        let (a, b) = (300.0, 1700.0);
        let n = 100_000;
        let dt = (b - a) / n as f64;
        let s: f64 = (0..n)
            .map(|i| m.solid_cp(a + (i as f64 + 0.5) * dt) * dt)
            .sum();
        let exact = m.solid_enthalpy(b) - m.solid_enthalpy(a);
        assert!((s - exact).abs() < 1e-6 * exact, "{s} vs {exact}");
    }

    #[test]
    fn latent_heat_is_a_plateau() {
        let m = iron();
        let h0 = m.h_melt_start();
        assert_eq!(m.temperature(h0 + 0.5 * m.latent_heat_fusion), 1800.0);
        assert!((m.liquid_fraction(h0 + 0.25 * m.latent_heat_fusion) - 0.25).abs() < 1e-12);
        assert_eq!(m.temperature(m.h_boil_start() + 1.0), 3045.0);
    }
}
