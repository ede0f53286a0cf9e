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
    let s = if s.is_finite() {
        s.clamp(0.0, 1.0)
    } else {
        0.0
    };
    for w in STOPS.windows(2) {
        let ((a, ca), (b, cb)) = (w[0], w[1]);
        if s <= b {
            let t = (s - a) / (b - a);
            return [0, 1, 2]
                .map(|k| (ca[k] as f64 + t * (cb[k] as f64 - ca[k] as f64)).round() as u8);
        }
    }
    STOPS[STOPS.len() - 1].1
}

/// The hot end of the map.
pub const HOT: Rgb = STOPS[STOPS.len() - 1].1;
/// The cold end.
pub const COLD: Rgb = STOPS[0].1;
