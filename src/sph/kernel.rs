//! The seed's cubic spline on the CPU, in f64: the reference the GPU kernel is tested against
//! and the source of lattice constants.

use std::f64::consts::PI;

/// The spline's normalisation (1/m^3): 1/(pi h^3) in 3D; in a planar case one layer `layer`
/// thick, the 2D normalisation 10/(7 pi h^2) over the layer's thickness. Masses and volumes stay
/// those of 3D cells (m = rho V, V = dx^2 layer), so every kernel sum over the layer is the 2D sum
/// and the density, gradients and Laplacians need nothing else.
pub fn norm(h: f64, layer: Option<f64>) -> f64 {
    match layer {
        None => 1.0 / (PI * h * h * h),
        Some(t) => 10.0 / (7.0 * PI * h * h * t),
    }
}

/// W(r, h), support 2h, normalised in 3D.
pub fn w(r: f64, h: f64) -> f64 {
    let q = r / h;
    let s = norm(h, None);
    if q < 1.0 {
        s * (1.0 - 1.5 * q * q + 0.75 * q * q * q)
    } else if q < 2.0 {
        s * 0.25 * (2.0 - q).powi(3)
    } else {
        0.0
    }
}

/// dW/dr.
pub fn dw(r: f64, h: f64) -> f64 {
    let q = r / h;
    let s = 1.0 / (PI * h.powi(4));
    if q < 1.0 {
        s * (-3.0 * q + 2.25 * q * q)
    } else if q < 2.0 {
        -0.75 * s * (2.0 - q).powi(2)
    } else {
        0.0
    }
}

/// sum over a full cubic lattice of spacing dx of W(|r_j|), self included: an interior
/// particle's summed density is mass / dx^3 times this times dx^3.
pub fn lattice_sum(dx: f64, h: f64) -> f64 {
    let n = (2.0 * h / dx).ceil() as i64 + 1;
    let mut s = 0.0;
    for i in -n..=n {
        for j in -n..=n {
            for k in -n..=n {
                let r = dx * ((i * i + j * j + k * k) as f64).sqrt();
                s += w(r, h);
            }
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn kernel_integrates_to_one() {
        // Radial quadrature of 4 pi r^2 W.
        let h = 1.0;
        let n = 200_000;
        let dr = 2.0 * h / n as f64;
        let s: f64 = (0..n)
            .map(|i| {
                let r = (i as f64 + 0.5) * dr;
                4.0 * PI * r * r * w(r, h) * dr
            })
            .sum();
        assert!((s - 1.0).abs() < 1e-8, "integral {s}");
    }
    /// In the plane the kernel over a layer t thick integrates to one over the plane times t:
    /// a particle of volume dx^2 t sums to its density.
    #[test]
    fn planar_kernel_integrates_to_one_over_the_layer() {
        let (h, t) = (0.8, 0.3);
        let n = 200_000;
        let dr = 2.0 * h / n as f64;
        let s: f64 = (0..n)
            .map(|i| {
                let r = (i as f64 + 0.5) * dr;
                let planar = norm(h, Some(t)) * w(r, h) / norm(h, None);
                2.0 * PI * r * planar * t * dr
            })
            .sum();
        println!("planar kernel integral over the layer {s}");
        assert!((s - 1.0).abs() < 1e-8, "integral {s}");
    }
    #[test]
    fn derivative_matches_difference() {
        let h = 0.7;
        for &r in &[0.1, 0.5, 0.69, 0.71, 1.0, 1.3] {
            let e = 1e-6;
            let fd = (w(r + e, h) - w(r - e, h)) / (2.0 * e);
            assert!((fd - dw(r, h)).abs() < 1e-6 * dw(0.7, h).abs(), "r {r}");
        }
    }
}
