//! The beam's cone against a box, integrated numerically in f64: the reference the GPU's
//! closed-form deposition (shaders/shared/cone.wgsl) is tested against. Deliberately another
//! method: the disc's chord, clipped to the box, integrated over x by Gauss-Legendre on pieces
//! split where the integrand has kinks, and the section integrated over z the same way.

/// 8-point Gauss-Legendre nodes and weights on [-1, 1].
const GL8: [(f64, f64); 8] = [
    (-0.960_289_856_497_536_3, 0.101_228_536_290_376_26),
    (-0.796_666_477_413_626_7, 0.222_381_034_453_374_47),
    (-0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (-0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (0.796_666_477_413_626_7, 0.222_381_034_453_374_47),
    (0.960_289_856_497_536_3, 0.101_228_536_290_376_26),
];

/// Integral of f over [a, b], split at `cuts` (any order; outside ones ignored), each piece
/// subdivided `sub` times, 8-point Gauss-Legendre on each.
fn integrate(f: &dyn Fn(f64) -> f64, a: f64, b: f64, cuts: &[f64], sub: usize) -> f64 {
    if b <= a {
        return 0.0;
    }
    let mut pts: Vec<f64> = std::iter::once(a)
        .chain(cuts.iter().copied().filter(|&c| c > a && c < b))
        .chain(std::iter::once(b))
        .collect();
    pts.sort_by(f64::total_cmp);
    let mut sum = 0.0;
    for w in pts.windows(2) {
        let h = (w[1] - w[0]) / sub as f64;
        for k in 0..sub {
            let lo = w[0] + k as f64 * h;
            let (mid, half) = (lo + 0.5 * h, 0.5 * h);
            sum += half
                * GL8
                    .iter()
                    .map(|(x, wt)| wt * f(mid + half * x))
                    .sum::<f64>();
        }
    }
    sum
}

/// Area of the disc of radius r about the origin inside [x0, x1] x [y0, y1]: the clipped chord
/// integrated over x = r sin(theta), which takes away the square-root ends of the chord.
pub fn disc_rectangle(r: f64, x0: f64, x1: f64, y0: f64, y1: f64) -> f64 {
    if r <= 0.0 {
        return 0.0;
    }
    let chord = |theta: f64| {
        let (x, c) = (r * theta.sin(), r * theta.cos());
        let s = (r * r - x * x).max(0.0).sqrt();
        (s.min(y1) - (-s).max(y0)).max(0.0) * c
    };
    let angle = |x: f64| (x / r).clamp(-1.0, 1.0).asin();
    // Kinks: where the chord's ends cross y0 or y1.
    let mut cuts = Vec::new();
    for y in [y0, y1] {
        if y.abs() < r {
            let x = (r * r - y * y).sqrt();
            cuts.extend([angle(-x), angle(x)]);
        }
    }
    integrate(&chord, angle(x0), angle(x1), &cuts, 16)
}

/// Volume of the cone (spot radius `big_r`, depth `l`, axis through the origin, surface at
/// z = 0) inside the box lo..hi.
pub fn cone_box_volume(big_r: f64, l: f64, lo: [f64; 3], hi: [f64; 3]) -> f64 {
    let (z0, z1) = (lo[2].max(-l), hi[2].min(0.0));
    let slope = big_r / l;
    let area = |z: f64| disc_rectangle(slope * (l + z), lo[0], hi[0], lo[1], hi[1]);
    let mut cuts = Vec::new();
    for x in [lo[0], hi[0]] {
        for y in [lo[1], hi[1]] {
            cuts.push((x * x + y * y).sqrt() / slope - l);
        }
        cuts.push(x.abs() / slope - l);
    }
    for y in [lo[1], hi[1]] {
        cuts.push(y.abs() / slope - l);
    }
    integrate(&area, z0, z1, &cuts, 64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn whole_cone_and_known_pieces() {
        let (r, l) = (0.3e-3, 1e-3);
        let whole = std::f64::consts::PI * r * r * l / 3.0;
        let v = cone_box_volume(r, l, [-1e-3, -1e-3, -2e-3], [1e-3, 1e-3, 1e-3]);
        assert!((v / whole - 1.0).abs() < 1e-9, "whole cone {v} vs {whole}");
        // A quadrant of it: a quarter by symmetry.
        let q = cone_box_volume(r, l, [0.0, 0.0, -2e-3], [1e-3, 1e-3, 1e-3]);
        assert!((q / (0.25 * whole) - 1.0).abs() < 1e-9, "quadrant {q}");
        // The disc against a half-plane box: half the disc.
        let h = disc_rectangle(1.0, -2.0, 0.0, -2.0, 2.0);
        assert!(
            (h - 0.5 * std::f64::consts::PI).abs() < 1e-9,
            "half disc {h}"
        );
    }
}
