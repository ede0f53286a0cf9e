//! The weld answers from a snapshot of the particles: penetration depth, width, fused area,
//! whether the joint gap closed, what evaporated. Computed at outputs only.
//!
//! Particles stand for cells of the lattice they were filled on. The fusion boundary is placed
//! between the last fused particle and the next unfused one by linear interpolation of the peak
//! enthalpy, whose fused threshold is half the latent heat of melting (the liquid fraction at
//! which a particle counts as molten).

use crate::case::Case;
use crate::sim::Snapshot;
use serde::Serialize;

#[derive(Debug, Clone, Serialize, Default)]
pub struct WeldAnswers {
    /// deepest point below the top surface that has been liquid (m)
    pub penetration_depth_m: f64,
    /// fused width at the top surface (m)
    pub width_m: f64,
    /// fused cross-section at the plane x = section_x (m^2)
    pub fusion_area_m2: f64,
    /// x of that plane (m)
    pub section_x_m: f64,
    /// the seed's criterion: fused depth >= 3/4 of the thickness
    pub achieved: bool,
    /// the thickness the criterion uses (m)
    pub thickness_m: f64,
    /// part of the gap plane inside the fused zone, behind the beam, filled by metal; absent
    /// without a gap
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gap_bridged_fraction: Option<f64>,
    /// no particle in the gap ahead of the beam; absent without a gap or with less than a
    /// spacing of it left ahead
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gap_open_ahead: Option<bool>,
    pub evaporated_mass_kg: f64,
    /// evaporated volume (at solid density) over the bead's top area (m)
    pub evaporated_depth_m: f64,
    /// beam energy that found no particle in the cone (J)
    #[serde(rename = "transmitted_J")]
    pub transmitted_j: f64,
}

/// Where the beam is and has been.
pub struct BeamTrack {
    /// x of the axis at the start and now (m)
    pub start_x: f64,
    pub now_x: f64,
    pub y: f64,
    pub spot_radius: f64,
}

/// The beam's track at time t: the axis moves from its start at the travel speed until its
/// stop.
pub fn beam_track(case: &Case, t: f64) -> Option<BeamTrack> {
    let b = case.beam()?;
    let mut t = t;
    if let Some(ts) = b.stop_time {
        t = t.min(ts);
    }
    let mut x = b.start[0] + b.speed * t;
    if let Some(xs) = b.stop_x {
        x = x.min(xs);
    }
    Some(BeamTrack {
        start_x: b.start[0],
        now_x: x,
        y: b.start[1],
        spot_radius: b.spot_radius,
    })
}

/// The joint gap between two bodies: the slot y_lo < y < y_hi over x, z ranges.
#[derive(Debug, Clone, Copy)]
pub struct Gap {
    pub y_lo: f64,
    pub y_hi: f64,
    pub x: [f64; 2],
    pub z: [f64; 2],
}

/// A gap between two bodies facing each other across y, overlapping in x and z.
pub fn find_gap(case: &Case) -> Option<Gap> {
    let b = &case.bodies;
    for i in 0..b.len() {
        for j in 0..b.len() {
            let (l, r) = (&b[i], &b[j]);
            let g = r.min[1] - l.max[1];
            let overlap = |a: usize| l.min[a].max(r.min[a]) < l.max[a].min(r.max[a]);
            if g > 1e-12 && g < 4.0 * case.dx() && overlap(0) && overlap(2) {
                return Some(Gap {
                    y_lo: l.max[1],
                    y_hi: r.min[1],
                    x: [l.min[0].max(r.min[0]), l.max[0].min(r.max[0])],
                    z: [l.min[2].max(r.min[2]), l.max[2].min(r.max[2])],
                });
            }
        }
    }
    None
}

/// The surface the beam enters (m).
pub fn surface(case: &Case) -> f64 {
    case.beam()
        .and_then(|b| b.surface_z)
        .unwrap_or_else(|| case.top())
}

/// Thickness for the criterion: `weld.thickness`, else that of the plate the beam enters: of
/// the bodies whose top is the surface, the one nearest the beam's start in the xy plane.
pub fn thickness(case: &Case) -> f64 {
    if let Some(t) = case.spec.weld.thickness {
        return t;
    }
    let top = surface(case);
    let (x0, y0) = case.beam().map_or((0.0, 0.0), |b| (b.start[0], b.start[1]));
    let dist = |b: &crate::case::Body| {
        let dx = (b.min[0] - x0).max(x0 - b.max[0]).max(0.0);
        let dy = (b.min[1] - y0).max(y0 - b.max[1]).max(0.0);
        dx * dx + dy * dy
    };
    case.bodies
        .iter()
        .filter(|b| b.fixed_temperature.is_none() && !b.rigid)
        .filter(|b| (b.max[2] - top).abs() < 0.5 * case.dx())
        .min_by(|a, b| dist(a).total_cmp(&dist(b)))
        .map_or(0.0, |b| top - b.min[2])
}

struct Fusion<'a> {
    s: &'a Snapshot,
    /// peak enthalpy minus the fused threshold, per particle
    phi: Vec<f64>,
    /// particles by lattice cell of one spacing, for neighbour lookups
    cells: std::collections::HashMap<[i64; 3], Vec<usize>>,
    dx: f64,
}

impl<'a> Fusion<'a> {
    fn new(s: &'a Snapshot, case: &Case) -> Fusion<'a> {
        let phi = (0..s.len())
            .map(|i| {
                let m = &case.materials[s.material(i)];
                s.peak_enthalpy[i] - (m.h_melt_start() + 0.5 * m.latent_heat_fusion)
            })
            .collect();
        let dx = case.dx();
        let mut cells: std::collections::HashMap<[i64; 3], Vec<usize>> = Default::default();
        for i in 0..s.len() {
            if !s.removed(i) {
                cells.entry(Self::key(s.pos[i], dx)).or_default().push(i);
            }
        }
        Fusion { s, phi, cells, dx }
    }

    fn key(p: [f64; 3], dx: f64) -> [i64; 3] {
        [0, 1, 2].map(|a| (p[a] / dx).floor() as i64)
    }

    fn fused(&self, i: usize) -> bool {
        self.s.fused(i) && !self.s.removed(i)
    }

    /// Position along one axis of the boundary between fused particle i and unfused j.
    fn boundary(&self, i: usize, j: usize, axis: usize) -> f64 {
        let (a, b) = (self.phi[i].max(0.0), self.phi[j].min(0.0));
        let t = if a - b > 0.0 { a / (a - b) } else { 0.5 };
        let (xi, xj) = (self.s.pos[i][axis], self.s.pos[j][axis]);
        xi + t.clamp(0.0, 1.0) * (xj - xi)
    }

    /// The unfused particle nearest to i along `axis` in direction `dir`, within `lateral` of i
    /// on the other axes and `reach` along the axis (both at most two spacings).
    fn next_unfused(
        &self,
        i: usize,
        axis: usize,
        dir: f64,
        lateral: f64,
        reach: f64,
    ) -> Option<usize> {
        let p = self.s.pos[i];
        let c = Self::key(p, self.dx);
        let mut best: Option<(f64, usize)> = None;
        for a in -2..=2i64 {
            for b in -2..=2i64 {
                for d in -2..=2i64 {
                    let Some(list) = self.cells.get(&[c[0] + a, c[1] + b, c[2] + d]) else {
                        continue;
                    };
                    for &j in list {
                        if self.fused(j) {
                            continue;
                        }
                        let q = self.s.pos[j];
                        let along = (q[axis] - p[axis]) * dir;
                        let near = (0..3).all(|k| k == axis || (q[k] - p[k]).abs() < lateral);
                        if along > 0.0
                            && along < reach
                            && near
                            && best.is_none_or(|(x, _)| along < x)
                        {
                            best = Some((along, j));
                        }
                    }
                }
            }
        }
        best.map(|b| b.1)
    }
}

/// Computes the answers at the current state.
pub fn measure(
    case: &Case,
    s: &Snapshot,
    beam: &BeamTrack,
    evaporated_kg: f64,
    transmitted_j: f64,
) -> WeldAnswers {
    let f = Fusion::new(s, case);
    let dx = case.dx();
    let top = surface(case);
    let thickness = thickness(case);
    let fused: Vec<usize> = (0..s.len()).filter(|&i| f.fused(i)).collect();
    let mut a = WeldAnswers {
        thickness_m: thickness,
        evaporated_mass_kg: evaporated_kg,
        transmitted_j,
        ..Default::default()
    };
    // Depth: the deepest fused particle, refined towards the unfused one below it.
    if let Some(&deep) = fused
        .iter()
        .min_by(|&&a, &&b| s.pos[a][2].total_cmp(&s.pos[b][2]))
    {
        let z = match f.next_unfused(deep, 2, -1.0, 0.6 * dx, 1.6 * dx) {
            Some(j) => f.boundary(deep, j, 2),
            None => s.pos[deep][2] - 0.5 * dx,
        };
        a.penetration_depth_m = (top - z).max(0.0);
    }
    // Width: in the top layer, for every lattice column along x, the fused span in y refined at
    // both edges; the widest.
    let layer: Vec<usize> = fused
        .iter()
        .copied()
        .filter(|&i| s.pos[i][2] > top - dx)
        .collect();
    let mut columns: std::collections::BTreeMap<i64, (usize, usize)> = Default::default();
    for &i in &layer {
        let key = (s.pos[i][0] / dx).floor() as i64;
        let e = columns.entry(key).or_insert((i, i));
        if s.pos[i][1] < s.pos[e.0][1] {
            e.0 = i;
        }
        if s.pos[i][1] > s.pos[e.1][1] {
            e.1 = i;
        }
    }
    for (lo, hi) in columns.values() {
        let edge = |i: usize, dir: f64| match f.next_unfused(i, 1, dir, 0.6 * dx, 1.6 * dx) {
            Some(j) => f.boundary(i, j, 1),
            None => s.pos[i][1] + dir * 0.5 * dx,
        };
        a.width_m = a.width_m.max(edge(*hi, 1.0) - edge(*lo, -1.0));
    }
    // Fused area at the section: fused cells within half a spacing of the plane.
    let section = case
        .spec
        .weld
        .section_x
        .unwrap_or(0.5 * (beam.start_x + beam.now_x));
    a.section_x_m = section;
    let cell = |i: usize| {
        let b = &case.bodies[s.body(i)];
        (b.spacing[0], b.spacing[1] * b.spacing[2])
    };
    // The lattice column of fused particles nearest the plane, then its cells.
    let nearest = fused
        .iter()
        .map(|&i| s.pos[i][0])
        .min_by(|a, b| (a - section).abs().total_cmp(&(b - section).abs()));
    if let Some(xc) = nearest {
        a.fusion_area_m2 = fused
            .iter()
            .filter(|&&i| (s.pos[i][0] - xc).abs() < 0.25 * cell(i).0)
            .map(|&i| cell(i).1)
            .sum();
    }
    a.achieved = thickness > 0.0 && a.penetration_depth_m >= 0.75 * thickness;
    // Evaporated depth: the evaporated volume over the bead's top area so far.
    let rho = case
        .bodies
        .first()
        .map_or(1.0, |b| case.materials[b.material].solid_density);
    let travel = (beam.now_x - beam.start_x).abs() + 2.0 * beam.spot_radius;
    let area = a.width_m.max(2.0 * beam.spot_radius) * travel;
    a.evaporated_depth_m = evaporated_kg / rho / area;
    if let Some(g) = find_gap(case) {
        let (bridged, open) = gap_state(case, s, &f, &g, beam, a.penetration_depth_m);
        a.gap_bridged_fraction = Some(bridged);
        a.gap_open_ahead = open;
    }
    a
}

/// Bridged fraction of the gap plane behind the beam, and whether it is empty ahead of it.
/// The plane is cut into cells of one spacing in x and z. A cell is inside the fused zone when
/// the fused zone spans the gap there: fused particles within one and a half spacings of both
/// faces, or resolidified metal in the slot itself, which is what bridges it. Cells where any
/// of that is still liquid are left out: the weld has not set there yet. Behind the beam: from a spot radius past the start to a spot radius behind
/// the axis; ahead: from two spot radii before the axis to a spacing before the gap's end.
fn gap_state(
    case: &Case,
    s: &Snapshot,
    f: &Fusion,
    g: &Gap,
    beam: &BeamTrack,
    depth: f64,
) -> (f64, Option<bool>) {
    let dx = case.dx();
    let top = surface(case);
    let nx = ((g.x[1] - g.x[0]) / dx).ceil() as usize;
    let nz = (depth / dx).ceil().max(1.0) as usize;
    let cell_of = |p: [f64; 3]| {
        let ix = ((p[0] - g.x[0]) / dx).floor();
        let iz = ((top - p[2]) / dx).floor();
        (ix >= 0.0 && iz >= 0.0 && (ix as usize) < nx && (iz as usize) < nz)
            .then(|| ix as usize * nz + iz as usize)
    };
    let mut sides = vec![[false; 2]; nx * nz];
    let mut filled = vec![false; nx * nz];
    let mut liquid = vec![false; nx * nz];
    let mut open_ahead = true;
    let ahead = (beam.now_x + 2.0 * beam.spot_radius, g.x[1] - dx);
    let window = (g.y_lo - 1.5 * dx, g.y_hi + 1.5 * dx);
    for i in 0..s.len() {
        if s.removed(i) {
            continue;
        }
        let p = s.pos[i];
        let in_slot = p[1] > g.y_lo && p[1] < g.y_hi;
        // The slot is bounded in z by the faces: a backing strip below is not in it.
        let in_slot_z = p[2] > g.z[0] && p[2] < g.z[1];
        if in_slot && in_slot_z && p[0] > ahead.0 && p[0] < ahead.1 {
            open_ahead = false;
        }
        if p[1] < window.0 || p[1] > window.1 {
            continue;
        }
        let Some(c) = cell_of(p) else { continue };
        liquid[c] |= s.mobile(i);
        if !in_slot && f.fused(i) {
            sides[c][(p[1] > g.y_hi) as usize] = true;
        }
        filled[c] |= in_slot && s.fused(i) && !s.mobile(i);
    }
    let (x_from, x_to) = (
        beam.start_x + beam.spot_radius,
        beam.now_x - beam.spot_radius,
    );
    let mut zone = 0usize;
    let mut bridged = 0usize;
    for ix in 0..nx {
        let xc = g.x[0] + (ix as f64 + 0.5) * dx;
        if xc < x_from || xc > x_to {
            continue;
        }
        for iz in 0..nz {
            let c = ix * nz + iz;
            let spans = (sides[c][0] && sides[c][1]) || filled[c];
            if spans && !liquid[c] {
                zone += 1;
                bridged += filled[c] as usize;
            }
        }
    }
    let fraction = if zone > 0 {
        bridged as f64 / zone as f64
    } else {
        0.0
    };
    // No answer once less than a spacing of gap is left ahead of the beam.
    let open = (ahead.1 - ahead.0 >= dx).then_some(open_ahead);
    (fraction, open)
}
