//! Validation of a parsed case and its resolution into what the solver runs. Every rule names
//! the key path it checks; all violations are reported together.

use super::locate;
use super::material::{self, Material};
use super::spec::{self, CaseFile};
use super::validate_domain::{
    check_box, check_dimensions, check_domain_size, lattice, within_domain,
};
use super::validate_material::resolve_material;
use crate::error::{Error, Result};

pub use super::resolved::{Body, Case};

pub(super) const AXES: [&str; 3] = ["x", "y", "z"];

pub(super) struct Checker {
    pub(super) errors: Vec<(String, String)>,
}

impl Checker {
    pub(super) fn fail(&mut self, key: impl Into<String>, reason: impl Into<String>) {
        self.errors.push((key.into(), reason.into()));
    }
    pub(super) fn positive(&mut self, key: &str, v: f64) -> bool {
        if v > 0.0 {
            return true;
        }
        self.fail(key, format!("must be > 0, got {v}"));
        false
    }
    pub(super) fn non_negative(&mut self, key: &str, v: f64) {
        if v < 0.0 {
            self.fail(key, format!("must be >= 0, got {v}"));
        }
    }
    /// A value in (0, 1); `note` follows "must be < 1" in the message.
    pub(super) fn fraction(&mut self, key: &str, v: f64, note: &str) {
        if self.positive(key, v) && v >= 1.0 {
            self.fail(key, format!("must be < 1{note}, got {v}"));
        }
    }

    pub(super) fn within(&mut self, key: &str, v: f64, lo: f64, hi: f64) {
        if !(lo..=hi).contains(&v) {
            self.fail(key, format!("must be in [{lo}, {hi}], got {v}"));
        }
    }
}

/// Every float of the document must be finite: TOML allows nan and inf.
fn non_finite(v: &toml::Value, path: String, out: &mut Vec<(String, String)>) {
    match v {
        toml::Value::Float(f) if !f.is_finite() => {
            out.push((path, format!("must be a finite number, got {f}")))
        }
        toml::Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                non_finite(x, format!("{path}[{i}]"), out);
            }
        }
        toml::Value::Table(t) => {
            for (k, x) in t {
                let p = if path.is_empty() {
                    k.clone()
                } else {
                    format!("{path}.{k}")
                };
                non_finite(x, p, out);
            }
        }
        _ => {}
    }
}

/// The numerics section; whether dx is usable for the lattice.
fn check_numerics(c: &mut Checker, n: &spec::Numerics) -> bool {
    let dx_ok = c.positive("numerics.dx", n.dx);
    c.within("numerics.h_over_dx", n.h_over_dx, 1.0, 2.5);
    if c.positive("numerics.courant", n.courant) && n.courant > 1.0 {
        c.fail(
            "numerics.courant",
            format!("must be <= 1, got {}", n.courant),
        );
    }
    if c.positive("numerics.end_time", n.end_time) && n.end_time > MAX_END_TIME_S {
        c.fail(
            "numerics.end_time",
            format!(
                "must be <= {MAX_END_TIME_S} s (an hour of welding), got {:e}",
                n.end_time
            ),
        );
    }
    c.fraction("numerics.tolerance", n.tolerance, "");
    if n.max_iterations == 0 {
        c.fail("numerics.max_iterations", "must be >= 1, got 0");
    }
    if let Some(dt) = n.heat_dt {
        c.positive("numerics.heat_dt", dt);
    }
    c.positive("numerics.diffusion_number", n.diffusion_number);
    c.positive("numerics.beam_step_fraction", n.beam_step_fraction);
    c.fraction("numerics.time_error", n.time_error, " (a relative error)");
    if n.nonlinear_passes == 0 {
        c.fail("numerics.nonlinear_passes", "must be >= 1, got 0");
    }
    c.positive("numerics.pass_tolerance", n.pass_tolerance);

    dx_ok
}

/// Flow, physics, weld and output keys.
fn check_flow_and_outputs(c: &mut Checker, spec: &CaseFile) {
    spec.flow.check(c);
    c.non_negative("physics.ambient_pressure", spec.physics.ambient_pressure);

    if let Some(t) = spec.weld.thickness {
        c.positive("weld.thickness", t);
    }
    c.positive("weld.haz_temperature", spec.weld.haz_temperature);
    if let Some(i) = spec.output.interval {
        c.positive("output.interval", i);
    }
    if let Some(i) = spec.output.series_interval {
        c.positive("output.series_interval", i);
    }
    if let Some(i) = spec.output.checkpoint_interval {
        c.positive("output.checkpoint_interval", i);
    }
    c.non_negative(
        "output.checkpoint_wall_minutes",
        spec.output.checkpoint_wall_minutes,
    );
    if !(64..=8192).contains(&spec.output.image_width) {
        c.fail(
            "output.image_width",
            format!("must be in [64, 8192], got {}", spec.output.image_width),
        );
    }
}

/// The longest simulated time a case may ask (s).
pub const MAX_END_TIME_S: f64 = 3600.0;

/// The most beam power a case may ask (W): ten times the largest electron-beam guns built.
pub const MAX_BEAM_POWER_W: f64 = 1e7;

fn check_beam(c: &mut Checker, b: &spec::Beam, dx: f64) {
    if c.positive("beam.power", b.power) && b.power > MAX_BEAM_POWER_W {
        c.fail(
            "beam.power",
            format!("must be <= {MAX_BEAM_POWER_W:e} W (ten times the largest electron-beam guns), got {:e}", b.power),
        );
    }
    // A cone much narrower than a particle puts its power into one column of particles: the
    // answers would say nothing about the cone.
    if c.positive("beam.spot_radius", b.spot_radius)
        && dx.is_finite()
        && dx > 0.0
        && b.spot_radius < 0.25 * dx
    {
        c.fail(
            "beam.spot_radius",
            format!(
                "{} m is under a quarter of numerics.dx = {dx} m: the cone falls inside one particle; refine dx or widen the spot",
                b.spot_radius
            ),
        );
    }
    if c.positive("beam.efficiency", b.efficiency) && b.efficiency > 1.0 {
        c.fail(
            "beam.efficiency",
            format!("must be <= 1, got {}", b.efficiency),
        );
    }
    c.non_negative("beam.speed", b.speed);
    c.positive("beam.depth", b.depth);
    if b.stop_x.is_some() && b.stop_time.is_some() {
        c.fail("beam.stop_time", "give stop_x or stop_time, not both");
    }
    if let Some(t) = b.stop_time {
        c.positive("beam.stop_time", t);
    }
}

/// Whether a `refine` key is within [`spec::MAX_REFINE`] levels; a failure naming `key` if not.
fn refine_within_limit(c: &mut Checker, key: &str, refine: u32) -> bool {
    if refine > spec::MAX_REFINE {
        c.fail(
            key,
            format!("at most {} levels, got {refine}", spec::MAX_REFINE),
        );
        return false;
    }
    true
}

/// `beam.refine`: the bodies with the band along the beam's path cut out and refined
/// (refine_band.rs).
fn refine_along_beam(c: &mut Checker, b: &spec::Beam, bodies: Vec<Body>) -> Vec<Body> {
    if b.refine == 0 {
        return bodies;
    }
    if !refine_within_limit(c, "beam.refine", b.refine) {
        return bodies;
    }
    let w = b.refine_half_width();
    if !c.positive("beam.refine_half_width", w) {
        return bodies;
    }
    let (bodies, cut) = super::refine_band::split_along_beam(bodies, b.start[1], w, b.refine);
    if cut == 0 && !bodies.is_empty() {
        c.fail(
            "beam.refine",
            format!(
                "no box body of free metal crosses the band |y - {}| < {w} m along the beam's path",
                b.start[1]
            ),
        );
    }
    bodies
}

/// Refined bodies (`refine`) are for conduction: the heat kernels take a pair's smoothing length
/// as the mean of its two, but the melt's kernels, the gas and the planar kernel keep one.
fn check_refinement(c: &mut Checker, spec: &CaseFile, bodies: &[Body]) {
    if !bodies.iter().any(|b| b.level > 0) {
        return;
    }
    // Name the key the file wrote: a body's own refine, else the beam's band.
    let key = match spec.bodies.iter().position(|b| b.refine > 0) {
        Some(i) => format!("body[{i}].refine"),
        None => "beam.refine".to_owned(),
    };
    if spec.physics.flow {
        c.fail(
            &key,
            "refined bodies run conduction only: set physics.flow = false or refine = 0",
        );
    }
    if spec.physics.vapour == spec::Vapour::Gas {
        c.fail(&key, "refined bodies need physics.vapour = \"remove\"");
    }
    if spec.domain.dimensions == 2 {
        c.fail(
            &key,
            "a planar case (domain.dimensions = 2) has one layer: refine = 0",
        );
    }
}

/// Every body with its material resolved (built-ins added to `materials` as they are named)
/// and its lattice fixed.
fn resolve_bodies(
    c: &mut Checker,
    spec: &CaseFile,
    materials: &mut Vec<Material>,
    domain_ok: bool,
    finite: bool,
) -> Vec<Body> {
    let (d, n) = (&spec.domain, &spec.numerics);
    let dx_ok = n.dx.is_finite() && n.dx > 0.0;
    if spec.bodies.is_empty() {
        c.fail("body", "a case needs at least one [[body]]");
    }
    let mut bodies = Vec::new();
    for (i, b) in spec.bodies.iter().enumerate() {
        let key = format!("body[{i}]");
        let mat = body_material(c, spec, materials, &key, &b.material);
        let boiling = mat.map(|m| materials[m].boiling_temperature);
        temperature_in_range(
            c,
            &format!("{key}.initial_temperature"),
            b.initial_temperature,
            boiling,
        );
        if let Some(t) = b.fixed_temperature {
            temperature_in_range(c, &format!("{key}.fixed_temperature"), t, boiling);
        }
        if !finite || !check_box(c, &key, b.min, b.max) {
            continue;
        }
        if domain_ok {
            within_domain(c, &key, b, d);
        }
        refine_within_limit(c, &format!("{key}.refine"), b.refine);
        let level = b.refine.min(spec::MAX_REFINE);
        let body_dx = n.dx * super::resolved::level_scale(level);
        let (counts, spacing) = lattice(c, &key, b, body_dx, dx_ok);
        if b.shape == spec::Shape::Ellipsoid && b.fixed_temperature.is_some() {
            // The fixed-temperature face correction (heat_geometry.wgsl) knows boxes only.
            c.fail(
                format!("body[{i}].shape"),
                "an ellipsoid cannot hold a fixed_temperature (give a box)",
            );
        }
        if let Some(mi) = mat {
            bodies.push(Body {
                name: b.name.clone().unwrap_or_else(|| format!("body {i}")),
                min: b.min,
                max: b.max,
                material: mi,
                initial_temperature: b.initial_temperature,
                fixed_temperature: b.fixed_temperature,
                rigid: b.rigid,
                velocity: b.velocity.unwrap_or([0.0; 3]),
                counts,
                spacing,
                shape: b.shape,
                level,
            });
        }
    }
    bodies
}

/// The index of a body's material: one given in the case, else a built-in one (added to
/// `materials`); none for an unknown name, which is an error naming the known ones.
fn body_material(
    c: &mut Checker,
    spec: &CaseFile,
    materials: &mut Vec<Material>,
    key: &str,
    name: &str,
) -> Option<usize> {
    let index = materials.iter().position(|m| m.name == name).or_else(|| {
        let m = material::builtin(name)?;
        materials.push(m);
        Some(materials.len() - 1)
    });
    if index.is_none() && !spec.materials.contains_key(name) {
        let mut known: Vec<&str> = spec.materials.keys().map(String::as_str).collect();
        known.push("iron");
        c.fail(
            format!("{key}.material"),
            format!("unknown material {:?} (known: {})", name, known.join(", ")),
        );
    }
    index
}

/// How far past boiling a temperature may go: the gas phase's constant heat capacity means
/// nothing beyond it (a body may start as hot vapour, which the beam would make).
pub const MAX_TEMPERATURE_OVER_BOILING: f64 = 10.0;

/// A body's temperature: above 0 K and within what the material's phases cover.
fn temperature_in_range(c: &mut Checker, key: &str, t: f64, boiling: Option<f64>) {
    if c.positive(key, t) {
        if let Some(tb) = boiling.filter(|&tb| t > MAX_TEMPERATURE_OVER_BOILING * tb) {
            c.fail(
                key,
                format!(
                    "{t:e} K is past {MAX_TEMPERATURE_OVER_BOILING} x the material's boiling \
                     temperature ({tb} K), beyond what its phases describe"
                ),
            );
        }
    }
}

fn check_overlaps_and_probes(c: &mut Checker, spec: &CaseFile, bodies: &[Body], domain_ok: bool) {
    let (d, n) = (&spec.domain, &spec.numerics);
    // Bodies may touch but not overlap.
    for i in 0..bodies.len() {
        for j in i + 1..bodies.len() {
            let (a, b) = (&bodies[i], &bodies[j]);
            let tol = 1e-9 * n.dx;
            if (0..3).all(|k| a.min[k] < b.max[k] - tol && b.min[k] < a.max[k] - tol) {
                c.fail(
                    format!("body[{j}]"),
                    format!("overlaps body[{i}] ({} and {})", b.name, a.name),
                );
            }
        }
    }
    let total: u64 = bodies.iter().map(Body::particles).sum();
    if total >= 1 << 27 {
        c.fail(
            "numerics.dx",
            format!("gives {total} particles; at most 134217727 are supported"),
        );
    }
    for (i, p) in spec.probes.iter().enumerate() {
        if domain_ok && (0..3).any(|a| p.position[a] < d.min[a] || p.position[a] > d.max[a]) {
            c.fail(format!("probe[{i}].position"), "lies outside the domain");
        }
        if spec.probes[..i].iter().any(|q| q.name == p.name) {
            c.fail(
                format!("probe[{i}].name"),
                format!("{:?} is used twice", p.name),
            );
        }
    }
}

impl Checker {
    /// The errors found, each with the line of its key in the file.
    fn into_error(mut self, text: &str, file: &str) -> Error {
        // One message per key: a NaN need not also be reported as not positive.
        let mut seen = std::collections::HashSet::new();
        self.errors.retain(|(k, _)| seen.insert(k.clone()));
        let mut errs: Vec<Error> = self
            .errors
            .into_iter()
            .map(|(key, reason)| {
                let line = locate::line_of(text, &key).map(|l| (file.to_owned(), l));
                Error::Invalid { key, reason, line }
            })
            .collect();
        if errs.len() == 1 {
            errs.pop().unwrap()
        } else {
            Error::Many(errs)
        }
    }
}

pub fn resolve(spec: CaseFile, text: &str, file: &str) -> Result<Case> {
    let mut c = Checker { errors: Vec::new() };
    if let Ok(v) = text.parse::<toml::Table>() {
        non_finite(&toml::Value::Table(v), String::new(), &mut c.errors);
    }
    let finite = c.errors.is_empty();
    let d = &spec.domain;
    let domain_ok = finite && check_box(&mut c, "domain", d.min, d.max);
    let mut periodic = [false; 3];
    for (i, p) in d.periodic.iter().enumerate() {
        match AXES.iter().position(|a| a == p) {
            Some(a) => periodic[a] = true,
            None => c.fail(
                format!("domain.periodic[{i}]"),
                format!("unknown axis {p:?}: use \"x\", \"y\" or \"z\""),
            ),
        }
    }

    // Materials: the case's own, then built-ins referenced by name.
    let mut materials: Vec<Material> = Vec::new();
    for (name, m) in &spec.materials {
        if let Some(mat) = resolve_material(&mut c, name, m) {
            materials.push(mat);
        }
    }

    let n = &spec.numerics;
    if check_numerics(&mut c, n) && domain_ok && n.dx.is_finite() {
        check_domain_size(&mut c, d, n);
    }
    check_flow_and_outputs(&mut c, &spec);
    if let Some(b) = &spec.beam {
        check_beam(&mut c, b, n.dx);
    }
    let mut bodies = resolve_bodies(&mut c, &spec, &mut materials, finite && domain_ok, finite);
    if let Some(b) = &spec.beam {
        bodies = refine_along_beam(&mut c, b, bodies);
    }
    check_overlaps_and_probes(&mut c, &spec, &bodies, domain_ok);
    check_dimensions(&mut c, &spec, periodic, domain_ok && n.dx.is_finite());
    check_refinement(&mut c, &spec, &bodies);
    super::validate_material::check_melt_properties(&mut c, &spec, &bodies, &materials);

    if !c.errors.is_empty() {
        return Err(c.into_error(text, file));
    }
    let h = n.h_over_dx * n.dx;
    let gravity = spec.physics.gravity.unwrap_or(spec.physics.flow);
    let case = Case {
        file: file.to_owned(),
        domain_min: d.min,
        domain_max: d.max,
        periodic,
        materials,
        bodies,
        h,
        gravity,
        spec,
    };
    // What a valid case would cost: refused when no answer would come in any sensible time.
    super::validate_cost::check_cost(&mut c, &case);
    if !c.errors.is_empty() {
        return Err(c.into_error(text, file));
    }
    Ok(case)
}
