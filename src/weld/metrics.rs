//! The weld answers from a snapshot of the particles: penetration depth, width, fused area,
//! whether the joint gap closed, what evaporated. Computed at outputs only.
//!
//! The fusion zone is where the peak enthalpy passed half the latent heat of melting (the liquid
//! fraction at which a particle counts as molten). Depth, width and fused area come from that
//! field interpolated between the particles (weld::fusion); the gap's state from the particles
//! in and beside it.

use super::fusion::{extent, fused_area, fused_extent, top_surface, FusionField};
use crate::case::Case;
use crate::state::Snapshot;
use serde::Serialize;

#[derive(Debug, Clone, Serialize, serde::Deserialize, Default)]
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
    /// the bead's shape: underfill, reinforcement, root sag, top width; absent before the
    /// beam has moved or where nothing on the surface has fused
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bead: Option<super::bead::Bead>,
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

/// The section a welder would cut: the middle of the track so far, unless the case says (m).
pub fn section_x(case: &Case, beam: &BeamTrack) -> f64 {
    case.spec
        .weld
        .section_x
        .unwrap_or(0.5 * (beam.start_x + beam.now_x))
}

/// Has been liquid and is still present.
fn fused_now(s: &Snapshot, i: usize) -> bool {
    s.fused(i) && !s.removed(i)
}

/// Computes the answers at the current state.
pub fn measure(
    case: &Case,
    s: &Snapshot,
    beam: &BeamTrack,
    evaporated_kg: f64,
    transmitted_j: f64,
) -> WeldAnswers {
    let dx = case.dx();
    let top = surface(case);
    let thickness = thickness(case);
    let fused: Vec<usize> = (0..s.len()).filter(|&i| fused_now(s, i)).collect();
    let mut a = WeldAnswers {
        thickness_m: thickness,
        evaporated_mass_kg: evaporated_kg,
        transmitted_j,
        ..Default::default()
    };
    let section = section_x(case, beam);
    a.section_x_m = section;
    if !fused.is_empty() {
        let field = FusionField::new(s, case);
        let step = field.step();
        let (lo, hi) = (case.domain_min, case.domain_max);
        let down = [0.0, 0.0, -1.0];
        // Depth: the deepest fused point under the track, on the plane of the beam's axis and,
        // across a gap, on the plates' faces.
        let mut planes = vec![beam.y];
        if let Some(g) = find_gap(case) {
            planes.extend([g.y_lo - 0.5 * dx, g.y_hi + 0.5 * dx]);
        }
        let (x0, x1) = (beam.start_x.min(beam.now_x), beam.start_x.max(beam.now_x));
        let columns = ((x1 - x0) / step).ceil() as usize;
        for &y in &planes {
            for k in 0..=columns {
                let x = x0 + k as f64 * step;
                let from = [x, y, top - 0.5 * step];
                if let Some((_, end)) = fused_extent(&field, from, down, top - lo[2]) {
                    a.penetration_depth_m = a.penetration_depth_m.max(0.5 * step + end);
                }
            }
        }
        // Width: the fused span across the joint of the material's top surface at the section
        // (where melt sagged into a gap, the surface is lower).
        let profile = top_surface(&field, section, lo[1], hi[1] - lo[1], hi[2], lo[2]);
        let phi: Vec<Option<f64>> = profile.iter().map(|p| p.map(|p| p.1)).collect();
        if let Some((a0, a1)) = extent(&phi, step) {
            a.width_m = a1 - a0;
        }
        // Fused area of the section.
        a.fusion_area_m2 = fused_area(
            &field,
            [section, lo[1], lo[2]],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
            hi[1] - lo[1],
            top - lo[2],
        );
        a.bead = super::bead::measure(case, &field, beam, top, thickness);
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
        let (bridged, open) = gap_state(case, s, &g, beam, a.penetration_depth_m);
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
        if !in_slot && fused_now(s, i) {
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
