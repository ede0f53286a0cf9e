//! The bead's shape, as a welder gauges it: how far the top surface over the bead lies below
//! (underfill) or above (reinforcement) the original top, how far the fused root hangs below the
//! bottom face (sag), and how wide the bead is on the surface seen from above. Measured on the
//! fusion field (weld::fusion): the surface is where the particles' kernel sum reaches 1/2, the
//! bead is where that surface has been molten, over the middle half of the track (the start and
//! the crater under the beam are not the bead).

use super::fusion::{extent, fused_extent, top_surface, FusionField};
use super::metrics::BeamTrack;
use crate::case::Case;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Bead {
    /// the original top minus the lowest point of the surface over the bead (m); > 0: the bead
    /// lies below the plate (underfill, or the melt sagged into a gap)
    pub top_underfill_m: f64,
    /// the highest point of the surface over the bead minus the original top (m); > 0: the bead
    /// stands proud (reinforcement)
    pub top_reinforcement_m: f64,
    /// the bead's fused width on the surface seen from above, averaged over the stretch (m)
    pub top_width_m: f64,
    /// the bottom face minus the lowest fused point (m); > 0: the root sags or protrudes below
    /// the plate; absent unless the fused zone reaches the bottom face
    #[serde(skip_serializing_if = "Option::is_none")]
    pub root_sag_m: Option<f64>,
    /// the stretch of the track measured (m)
    pub from_x_m: f64,
    pub to_x_m: f64,
}

/// The bead over the middle half of the track so far; None before the beam has moved a spacing
/// or where nothing on the surface there has fused. `top` and `thickness` are the plate's
/// original top and thickness (m).
pub fn measure(
    case: &Case,
    field: &FusionField,
    beam: &BeamTrack,
    top: f64,
    thickness: f64,
) -> Option<Bead> {
    let dx = case.dx();
    let (x0, x1) = (beam.start_x.min(beam.now_x), beam.start_x.max(beam.now_x));
    let length = x1 - x0;
    if length < dx {
        return None;
    }
    let (from, to) = (x0 + 0.25 * length, x0 + 0.75 * length);
    let (lo, hi) = (case.domain_min, case.domain_max);
    let step = field.step();
    let columns = ((to - from) / (0.5 * dx)).ceil().max(1.0) as usize;
    let bottom = top - thickness;
    let mut low = f64::INFINITY;
    let mut high = f64::NEG_INFINITY;
    let mut widths = Vec::new();
    let mut root = f64::INFINITY;
    for k in 0..=columns {
        let x = from + (to - from) * k as f64 / columns as f64;
        let profile = top_surface(field, x, lo[1], hi[1] - lo[1], hi[2], lo[2]);
        let phi: Vec<Option<f64>> = profile.iter().map(|p| p.map(|p| p.1)).collect();
        let Some((a, b)) = extent(&phi, step) else {
            continue;
        };
        widths.push(b - a);
        for (i, p) in profile.iter().enumerate() {
            let Some((z, phi)) = *p else { continue };
            if phi < 0.0 {
                continue;
            }
            let y = lo[1] + i as f64 * step;
            let z = refine_surface(field, x, y, z, step);
            low = low.min(z);
            high = high.max(z);
            // The root under this column: the lowest fused point on the vertical line.
            if let Some((start, _)) = fused_extent(field, [x, y, lo[2]], [0.0, 0.0, 1.0], z - lo[2])
            {
                root = root.min(lo[2] + start);
            }
        }
    }
    if widths.is_empty() {
        return None;
    }
    Some(Bead {
        top_underfill_m: top - low,
        top_reinforcement_m: high - top,
        top_width_m: widths.iter().sum::<f64>() / widths.len() as f64,
        root_sag_m: (root <= bottom + 0.5 * dx).then_some(bottom - root),
        from_x_m: from,
        to_x_m: to,
    })
}

/// The surface between an inside sample at z and the outside one a step above it, placed by
/// bisection to a 32nd of the step.
fn refine_surface(field: &FusionField, x: f64, y: f64, z: f64, step: f64) -> f64 {
    let (mut inside, mut outside) = (z, z + step);
    if field.sample([x, y, outside]).is_some() {
        return z;
    }
    for _ in 0..5 {
        let mid = 0.5 * (inside + outside);
        if field.sample([x, y, mid]).is_some() {
            inside = mid;
        } else {
            outside = mid;
        }
    }
    0.5 * (inside + outside)
}

/// The bead's columns of a CSV row: top_underfill_m, top_reinforcement_m, bead_top_width_m,
/// root_sag_m (empty where there is no bead yet).
pub fn csv_columns(b: Option<&Bead>) -> [String; 4] {
    let f = |v: Option<f64>| v.map_or(String::new(), |v| format!("{v:.6e}"));
    [
        f(b.map(|b| b.top_underfill_m)),
        f(b.map(|b| b.top_reinforcement_m)),
        f(b.map(|b| b.top_width_m)),
        f(b.and_then(|b| b.root_sag_m)),
    ]
}
