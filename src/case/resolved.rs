//! A case as the solver runs it: bodies with their lattices fixed, materials resolved, and what
//! follows from the file (spacings, the output and checkpoint intervals, the search radius).

use super::material::Material;
use super::spec::{self, CaseFile};
use serde::Serialize;

/// The share of numerics.dx and h a refinement level keeps: 1 / 2^level.
pub fn level_scale(level: u32) -> f64 {
    1.0 / f64::from(1u32 << level)
}

/// A body resolved: material by index, lattice counts and spacing fixed.
#[derive(Debug, Clone, Serialize)]
pub struct Body {
    pub name: String,
    pub min: [f64; 3],
    pub max: [f64; 3],
    pub material: usize,
    pub initial_temperature: f64,
    pub fixed_temperature: Option<f64>,
    pub rigid: bool,
    pub velocity: [f64; 3],
    /// particles along each axis
    pub counts: [u32; 3],
    /// lattice spacing along each axis (m): the extent over the count, within half a spacing
    /// of the body's nominal spacing, dx / 2^level
    pub spacing: [f64; 3],
    pub shape: spec::Shape,
    /// refinement level: nominal spacing dx / 2^level, smoothing length h / 2^level
    pub level: u32,
}

impl Body {
    pub fn particles(&self) -> u64 {
        match self.shape {
            spec::Shape::Box => self.counts.iter().map(|&c| c as u64).product(),
            spec::Shape::Ellipsoid => self.lattice().count() as u64,
        }
    }

    /// The body's particle centres (m) in input order (x fastest): its box's lattice, half a
    /// spacing inside the faces, and of an ellipsoid the points inside it.
    pub fn lattice(&self) -> impl Iterator<Item = [f64; 3]> + '_ {
        let [nx, ny, nz] = self.counts;
        let centre: [f64; 3] = [0, 1, 2].map(|a| 0.5 * (self.min[a] + self.max[a]));
        let semi: [f64; 3] = [0, 1, 2].map(|a| 0.5 * (self.max[a] - self.min[a]));
        (0..nz)
            .flat_map(move |k| (0..ny).flat_map(move |j| (0..nx).map(move |i| [i, j, k])))
            .map(move |c| [0, 1, 2].map(|a| self.min[a] + (c[a] as f64 + 0.5) * self.spacing[a]))
            .filter(move |x| match self.shape {
                spec::Shape::Box => true,
                spec::Shape::Ellipsoid => {
                    (0..3)
                        .map(|a| ((x[a] - centre[a]) / semi[a]).powi(2))
                        .sum::<f64>()
                        <= 1.0
                }
            })
    }
    pub fn thickness(&self) -> f64 {
        self.max[2] - self.min[2]
    }
}

/// A validated case.
#[derive(Debug, Clone)]
pub struct Case {
    /// where it was read from
    pub file: String,
    /// the file as written
    pub spec: CaseFile,
    pub domain_min: [f64; 3],
    pub domain_max: [f64; 3],
    pub periodic: [bool; 3],
    pub materials: Vec<Material>,
    pub bodies: Vec<Body>,
    /// smoothing length (m)
    pub h: f64,
    /// gravity on (resolved default)
    pub gravity: bool,
}

/// Spot radius, in spacings, from which the penetration depth is resolved: on the narrow-cone
/// plates (tests/cases/narrow_cone.toml, 1.5 kW, L = 3 mm) the depths at dx = 0.5 mm and dx/2
/// differ by 6.0% at a radius of 1.2 spacings, 5.9% at 1.6, 4.5% at 2.0 and 2.7% at 2.4 under
/// beam.void = "wall" (7.5%, 6.4%, 4.7% and 2.7% under "share"; 2026-12-24): the depth is
/// decided at the cone's tip, about a third of its radius wide.
pub const RESOLVED_CONE_SPACINGS: f64 = 2.0;

/// A cone of `spacings` spot radii per spacing is under [`RESOLVED_CONE_SPACINGS`], beyond
/// rounding: a spacing reached through a ratio (converge's levels, `--ratio 1.41421356`) lands a
/// few parts in 1e9 off 2.0.
pub fn cone_under_resolved(spacings: f64) -> bool {
    spacings < RESOLVED_CONE_SPACINGS * (1.0 - 1e-6)
}

/// Levels of refinement below the present spacing that bring a cone of `spacings` spot radii
/// per spacing to [`RESOLVED_CONE_SPACINGS`] (at least one; `beam.refine`).
fn levels_to_resolve(spacings: f64) -> u32 {
    (1..=spec::MAX_REFINE)
        .find(|&l| !cone_under_resolved(spacings / level_scale(l)))
        .unwrap_or(spec::MAX_REFINE)
}

impl Case {
    pub fn dx(&self) -> f64 {
        self.spec.numerics.dx
    }
    /// Whether some body is refined, so that smoothing lengths differ between particles.
    pub fn mixed_h(&self) -> bool {
        self.bodies.iter().any(|b| b.level > 0)
    }
    /// The finest nominal spacing of any body (m): dx / 2^(deepest level).
    pub fn finest_dx(&self) -> f64 {
        let level = self.bodies.iter().map(|b| b.level).max().unwrap_or(0);
        self.dx() * level_scale(level)
    }
    pub fn particles(&self) -> u64 {
        self.bodies.iter().map(Body::particles).sum()
    }
    pub fn domain_length(&self) -> [f64; 3] {
        [0, 1, 2].map(|a| self.domain_max[a] - self.domain_min[a])
    }
    /// A planar case's layer thickness (m): the domain's y extent; None in 3D.
    pub fn layer(&self) -> Option<f64> {
        (self.spec.domain.dimensions == 2).then(|| self.domain_length()[1])
    }
    /// The kernel's normalisation (1/m^3) for this case's dimensions (crate::sph::kernel::norm).
    pub fn kernel_norm(&self) -> f64 {
        crate::sph::kernel::norm(self.h, self.layer())
    }
    /// Radius of the neighbour search (m): the kernel support 2h, plus the flow's skin where
    /// particles move so that lists last a few steps.
    pub fn list_radius(&self) -> f64 {
        let skin = if self.spec.physics.flow {
            self.spec.flow.skin * self.h
        } else {
            0.0
        };
        2.0 * self.h + skin
    }
    pub fn beam(&self) -> Option<&spec::Beam> {
        self.spec.beam.as_ref()
    }
    /// The beam's spot radius in particle spacings: the spacing of the finest body at the
    /// surface whose y-range holds the beam's axis (refined bodies along the joint), else dx.
    pub fn cone_radius_spacings(&self) -> Option<f64> {
        self.beam().map(|b| b.spot_radius / self.beam_dx())
    }
    /// The nominal spacing under the beam (m): see [`Case::cone_radius_spacings`].
    pub fn beam_dx(&self) -> f64 {
        self.dx() * level_scale(self.beam_level())
    }
    /// The refinement level under the beam: the finest body at the surface whose y-range holds
    /// the beam's axis, else 0.
    fn beam_level(&self) -> u32 {
        let Some(b) = self.beam() else {
            return 0;
        };
        let top = b.surface_z.unwrap_or_else(|| self.top());
        let y = b.start[1];
        self.bodies
            .iter()
            .filter(|body| (body.max[2] - top).abs() < 0.5 * self.dx())
            .filter(|body| body.min[1] <= y && y <= body.max[1])
            .map(|body| body.level)
            .max()
            .unwrap_or(0)
    }
    /// A warning when the cone is too narrow for its spacing to resolve the penetration depth
    /// (under [`RESOLVED_CONE_SPACINGS`]), with what to do; None otherwise.
    pub fn narrow_cone_warning(&self) -> Option<String> {
        let r = self.cone_radius_spacings()?;
        cone_under_resolved(r).then(|| {
            format!(
                "the beam's spot radius is {r:.2} spacings (under {RESOLVED_CONE_SPACINGS}): \
                 the pool's tip is narrower than a particle and the penetration depth moves with \
                 numerics.dx (on 4 mm plates from dx to dx/2: 6.0% at 1.2 spacings, 5.9% at 1.6, \
                 4.5% at 2.0, 2.7% at 2.4); `ebweld converge` gives its error; \
                 numerics.dx <= {:.3e} m brings the radius to {RESOLVED_CONE_SPACINGS} spacings, \
                 and so does beam.refine = {} at this dx (the metal along the beam's path \
                 refined)",
                self.dx() * r / RESOLVED_CONE_SPACINGS,
                (self.beam_level() + levels_to_resolve(r)).min(spec::MAX_REFINE)
            )
        })
    }
    /// Top of the highest body (m): the default surface of the beam cone.
    pub fn top(&self) -> f64 {
        self.bodies
            .iter()
            .map(|b| b.max[2])
            .fold(f64::NEG_INFINITY, f64::max)
    }
    /// Output interval (s).
    pub fn output_interval(&self) -> f64 {
        self.spec
            .output
            .interval
            .unwrap_or(self.spec.numerics.end_time / 10.0)
    }
    /// Simulated time between checkpoints (s).
    pub fn checkpoint_interval(&self) -> f64 {
        self.spec
            .output
            .checkpoint_interval
            .unwrap_or_else(|| self.output_interval())
    }
    /// Interval between time-series rows (s): never longer than the output interval.
    pub fn series_interval(&self) -> f64 {
        let frames = self.output_interval();
        self.spec
            .output
            .series_interval
            .map_or(frames / 10.0, |s| s.min(frames))
    }
}
