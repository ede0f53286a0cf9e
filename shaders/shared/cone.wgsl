// The beam's cone against a particle's lattice cell: the volume they share, so that the source
// is integrated over each particle's share of the volume rather than sampled at its centre.
// The cone (seed): axis vertical, radius r(z) = R (L + z) / L from the surface (z = 0) down to
// the apex at z = -L. Its horizontal section is a disc; the cell's is a rectangle, and the
// area of disc and rectangle is exact (below). Over z the area is smooth between the heights
// where the disc's edge passes a corner or an edge line of the rectangle, so each piece
// between those heights is integrated by 3-point Gauss-Legendre: exact to rounding for all
// practical purposes, whatever the offset of the cell from the axis.

// asin of s in [0, 1] to about 1e-6: Vulkan lets a driver's asin be off by thousands of ulp
// (lavapipe's is, by 2e-4 relative), which the disc's segments would inherit. A least-squares
// polynomial in t^2 for (asin t - t) / t^3 on [0, 1/2] (1.1e-7 relative there), and
// asin(s) = pi/2 - 2 asin(sqrt((1 - s) / 2)) above.
fn asin_series(t: f32) -> f32 {
    let t2 = t * t;
    var p = 0.03013341;
    p = p * t2 + 0.01115927;
    p = p * t2 + 0.02346065;
    p = p * t2 + 0.03028695;
    p = p * t2 + 0.04464673;
    p = p * t2 + 0.07499994;
    p = p * t2 + 0.16666667;
    return t + t * t2 * p;
}

fn asin_unit(s: f32) -> f32 {
    if (s <= 0.5) {
        return asin_series(s);
    }
    return 1.5707964 - 2.0 * asin_series(sqrt(max(0.5 * (1.0 - s), 0.0)));
}

// Integral of sqrt(r^2 - t^2) dt from 0 to x (0 <= x <= r).
fn chord_integral(r: f32, x: f32) -> f32 {
    let s = clamp(x / r, 0.0, 1.0);
    return 0.5 * r * r * (s * sqrt(max(1.0 - s * s, 0.0)) + asin_unit(s));
}

// Area of the disc of radius r about the origin inside 0 <= X <= a, 0 <= Y <= b (a, b >= 0).
fn disc_quadrant(r: f32, a: f32, b: f32) -> f32 {
    let ac = min(a, r);
    let bc = min(b, r);
    if (ac * ac + bc * bc <= r * r) {
        return ac * bc;
    }
    // Below the height bc the chord is cut by Y = b; beyond xb the disc's edge is lower.
    let xb = sqrt(max(r * r - bc * bc, 0.0));
    return bc * xb + chord_integral(r, ac) - chord_integral(r, xb);
}

// The same with signs, so that rectangles anywhere follow by inclusion and exclusion.
fn disc_quadrant_signed(r: f32, a: f32, b: f32) -> f32 {
    return sign(a) * sign(b) * disc_quadrant(r, abs(a), abs(b));
}

// Area of the disc of radius r about the origin inside [x0, x1] x [y0, y1].
fn disc_rectangle(r: f32, x0: f32, x1: f32, y0: f32, y1: f32) -> f32 {
    if (r <= 0.0) {
        return 0.0;
    }
    return disc_quadrant_signed(r, x1, y1) - disc_quadrant_signed(r, x0, y1)
        - disc_quadrant_signed(r, x1, y0) + disc_quadrant_signed(r, x0, y0);
}

// Volume of the cone (spot radius big_r, depth l) inside the box lo..hi, with coordinates
// relative to the cone's axis at the surface (x, y from the axis, z from the surface).
fn cone_box_volume(big_r: f32, l: f32, lo: vec3<f32>, hi: vec3<f32>) -> f32 {
    let z0 = max(lo.z, -l);
    let z1 = min(hi.z, 0.0);
    if (z1 <= z0 || l <= 0.0) {
        return 0.0;
    }
    let slope = big_r / l;
    let r_lo = slope * (l + z0);
    let r_hi = slope * (l + z1);
    // Nearest and farthest point of the rectangle from the axis.
    let near = vec2<f32>(max(max(lo.x, -hi.x), 0.0), max(max(lo.y, -hi.y), 0.0));
    let far = vec2<f32>(max(abs(lo.x), abs(hi.x)), max(abs(lo.y), abs(hi.y)));
    if (dot(near, near) >= r_hi * r_hi) {
        return 0.0;
    }
    let area = (hi.x - lo.x) * (hi.y - lo.y);
    if (dot(far, far) <= r_lo * r_lo) {
        return area * (z1 - z0);
    }
    // Heights at which the disc's edge passes a corner or an edge line: the area's kinks.
    var cuts: array<f32, 10>;
    var n = 0u;
    cuts[n] = z0;
    n = n + 1u;
    var radii = array<f32, 8>(
        length(vec2<f32>(lo.x, lo.y)), length(vec2<f32>(hi.x, lo.y)),
        length(vec2<f32>(lo.x, hi.y)), length(vec2<f32>(hi.x, hi.y)),
        abs(lo.x), abs(hi.x), abs(lo.y), abs(hi.y));
    for (var k = 0u; k < 8u; k = k + 1u) {
        let z = radii[k] / slope - l;
        if (z > z0 && z < z1) {
            // Insertion keeps the cuts sorted.
            var m = n;
            while (m > 0u && cuts[m - 1u] > z) {
                cuts[m] = cuts[m - 1u];
                m = m - 1u;
            }
            cuts[m] = z;
            n = n + 1u;
        }
    }
    cuts[n] = z1;
    n = n + 1u;
    // 5-point Gauss-Legendre on each piece.
    var gx = array<f32, 5>(-0.9061798459, -0.5384693101, 0.0, 0.5384693101, 0.9061798459);
    var gw = array<f32, 5>(0.2369268851, 0.4786286705, 0.5688888889, 0.4786286705, 0.2369268851);
    var v = 0.0;
    for (var k = 0u; k + 1u < n; k = k + 1u) {
        let a = cuts[k];
        let b = cuts[k + 1u];
        let mid = 0.5 * (a + b);
        let half = 0.5 * (b - a);
        if (half <= 0.0) {
            continue;
        }
        var piece = 0.0;
        for (var q = 0u; q < 5u; q = q + 1u) {
            let z = mid + gx[q] * half;
            piece = piece + gw[q] * disc_rectangle(slope * (l + z), lo.x, hi.x, lo.y, hi.y);
        }
        v = v + half * piece;
    }
    return v;
}
