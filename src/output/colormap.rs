//! The temperature colour map: dark (cold) through red and orange to pale yellow (hot), close
//! to matplotlib's "inferno", by linear interpolation between its control points.

use super::canvas::Rgb;

const STOPS: [(f64, Rgb); 6] = [
    (0.0, [0, 0, 4]),
    (0.25, [87, 16, 110]),
    (0.5, [188, 55, 84]),
    (0.7, [249, 142, 9]),
    (0.85, [245, 219, 76]),
    (1.0, [252, 255, 164]),
];

/// The colour of s in [0, 1] (clamped).
pub fn color(s: f64) -> Rgb {
    interpolate(&STOPS, if s.is_finite() { s } else { 0.0 })
}

/// Linear interpolation between control points, s clamped to their range.
fn interpolate(stops: &[(f64, Rgb)], s: f64) -> Rgb {
    let s = s.clamp(stops[0].0, stops[stops.len() - 1].0);
    for w in stops.windows(2) {
        let ((a, ca), (b, cb)) = (w[0], w[1]);
        if s <= b {
            let t = (s - a) / (b - a);
            return [0, 1, 2]
                .map(|k| (ca[k] as f64 + t * (cb[k] as f64 - ca[k] as f64)).round() as u8);
        }
    }
    stops[stops.len() - 1].1
}

/// The hot end of the map.
pub const HOT: Rgb = STOPS[STOPS.len() - 1].1;
/// The cold end.
pub const COLD: Rgb = STOPS[0].1;

const DIVERGING: [(f64, Rgb); 5] = [
    (0.0, [59, 76, 192]),
    (0.25, [141, 176, 254]),
    (0.5, [236, 236, 236]),
    (0.75, [244, 154, 123]),
    (1.0, [180, 4, 38]),
];

/// A diverging map for signed values: s in [-1, 1] (clamped) from blue (below) through pale grey
/// (0) to red (above), close to matplotlib's "coolwarm".
pub fn diverging(s: f64) -> Rgb {
    interpolate(&DIVERGING, if s.is_finite() { 0.5 + 0.5 * s } else { 0.5 })
}
