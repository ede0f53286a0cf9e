//! `beam.refine`: the metal along the beam's path refined without cutting the plates by hand.
//! Each box body that the band |y - y_beam| < half width crosses is cut along its own lattice
//! lines in y into up to three bodies; the part in the band gets the level, with every spacing
//! of the body divided by 2^level, so its lattice nests in the coarse one and the parts left
//! outside keep exactly the particles the whole body had there. This is what a case that cuts
//! the plates itself (tests/cases/narrow_cone_refined.toml) writes out.

use super::resolved::Body;
use super::spec;

/// The bodies with those the band crosses cut, in order (each cut body's parts in increasing
/// y), and how many were cut. Ellipsoids, fixed-temperature and rigid bodies, and bodies already
/// at the level or finer, are left whole.
pub fn split_along_beam(
    bodies: Vec<Body>,
    y_beam: f64,
    half_width: f64,
    level: u32,
) -> (Vec<Body>, usize) {
    let mut out = Vec::with_capacity(bodies.len() + 2);
    let mut cut = 0;
    for b in bodies {
        let whole = b.shape != spec::Shape::Box
            || b.fixed_temperature.is_some()
            || b.rigid
            || b.level >= level;
        let rows = if whole {
            None
        } else {
            band_rows(&b, y_beam, half_width)
        };
        let Some((lo, hi)) = rows else {
            out.push(b);
            continue;
        };
        cut += 1;
        let ny = b.counts[1];
        let sy = b.spacing[1];
        let part = |from: u32, to: u32, name: String, level: u32| {
            let mut p = b.clone();
            p.name = name;
            p.min[1] = b.min[1] + f64::from(from) * sy;
            p.max[1] = if to == ny {
                b.max[1]
            } else {
                b.min[1] + f64::from(to) * sy
            };
            p.counts[1] = to - from;
            let times = 1u32 << (level - b.level);
            p.counts = p.counts.map(|n| n * times);
            p.spacing = p.spacing.map(|s| s / f64::from(times));
            p.level = level;
            p
        };
        let sides = u32::from(lo > 0) + u32::from(hi < ny);
        let side_name = |which: &str| {
            if sides == 2 {
                format!("{}, {which} the band", b.name)
            } else {
                b.name.clone()
            }
        };
        if lo > 0 {
            out.push(part(0, lo, side_name("below"), b.level));
        }
        out.push(part(lo, hi, format!("{}, along the beam", b.name), level));
        if hi < ny {
            out.push(part(hi, ny, side_name("above"), b.level));
        }
    }
    (out, cut)
}

/// The body's lattice rows in y that the band covers, its edges moved out to the body's lattice
/// lines: rows lo..hi, or none where the band misses the body.
fn band_rows(b: &Body, y_beam: f64, half_width: f64) -> Option<(u32, u32)> {
    let ny = b.counts[1];
    let sy = b.spacing[1];
    // A band edge within 1e-6 of a spacing of a lattice line is on it.
    let line = |y: f64| (y - b.min[1]) / sy;
    let lo = (line(y_beam - half_width) + 1e-6).floor().max(0.0);
    let hi = (line(y_beam + half_width) - 1e-6).ceil().min(f64::from(ny));
    (lo < hi).then_some((lo as u32, hi as u32))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn plate(name: &str, ymin: f64, ymax: f64) -> Body {
        Body {
            name: name.into(),
            min: [0.0, ymin, -0.004],
            max: [0.006, ymax, 0.0],
            material: 0,
            initial_temperature: 300.0,
            fixed_temperature: None,
            rigid: false,
            velocity: [0.0; 3],
            counts: [12, ((ymax - ymin) / 0.0005f64).round() as u32, 8],
            spacing: [0.0005; 3],
            shape: spec::Shape::Box,
            level: 0,
        }
    }

    #[test]
    fn a_band_across_one_plate_cuts_it_in_three_on_its_lattice_lines() {
        let (b, cut) = split_along_beam(vec![plate("p", -0.0025, 0.0025)], 0.0, 0.0012, 1);
        assert_eq!(cut, 1);
        let names: Vec<&str> = b.iter().map(|b| b.name.as_str()).collect();
        assert_eq!(
            names,
            [
                "p, below the band",
                "p, along the beam",
                "p, above the band"
            ]
        );
        // 1.2 mm moves out to the lines at -1.5 and 1.5 mm.
        assert!((b[1].min[1] + 0.0015).abs() < 1e-12 && (b[1].max[1] - 0.0015).abs() < 1e-12);
        assert_eq!(b[1].counts, [24, 12, 16]);
        assert_eq!(b[1].level, 1);
        assert_eq!(b[0].counts, [12, 2, 8]);
        let particles: u64 = b.iter().map(Body::particles).sum();
        assert_eq!(particles, 2 * 192 + 24 * 12 * 16);
        // The coarse parts keep the whole plate's particles where they are.
        let whole: Vec<[f64; 3]> = plate("p", -0.0025, 0.0025).lattice().collect();
        for p in b[0].lattice().chain(b[2].lattice()) {
            assert!(whole
                .iter()
                .any(|q| (0..3).all(|a| (p[a] - q[a]).abs() < 1e-12)));
        }
    }

    #[test]
    fn a_band_on_a_lattice_line_stays_on_it_and_a_band_beside_a_body_misses_it() {
        let bodies = vec![plate("y-", -0.0025, 0.0), plate("y+", 0.0, 0.0025)];
        let (b, cut) = split_along_beam(bodies.clone(), 0.0, 0.001, 2);
        assert_eq!(cut, 2);
        assert_eq!(b.len(), 4);
        assert!((b[1].min[1] + 0.001).abs() < 1e-12 && b[1].max[1] == 0.0);
        assert_eq!(b[1].counts, [48, 8, 32]);
        let (b, cut) = split_along_beam(bodies, 0.004, 0.001, 1);
        assert_eq!(cut, 0);
        assert_eq!(b.len(), 2);
    }
}
