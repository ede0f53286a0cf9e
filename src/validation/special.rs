//! Special functions for analytic references (f64).

use std::f64::consts::PI;

/// The error function: Taylor series below 3, else 1 - erfc by continued fraction.
pub fn erf(x: f64) -> f64 {
    if x < 0.0 {
        return -erf(-x);
    }
    if x < 3.0 {
        let mut sum = x;
        let mut term = x;
        for n in 1..200 {
            term *= -x * x / n as f64;
            let add = term / (2 * n + 1) as f64;
            sum += add;
            if add.abs() < 1e-17 * sum.abs() {
                break;
            }
        }
        2.0 / PI.sqrt() * sum
    } else {
        1.0 - erfc_tail(x)
    }
}

fn erfc_tail(x: f64) -> f64 {
    let mut f = 0.0;
    for n in (1..80).rev() {
        f = n as f64 / 2.0 / (x + f);
    }
    (-x * x).exp() / PI.sqrt() / (x + f)
}

/// The complementary error function, accurate in the tail too.
pub fn erfc(x: f64) -> f64 {
    if x < 3.0 {
        1.0 - erf(x)
    } else {
        erfc_tail(x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn known_values() {
        // erf(0.5), erf(1), erfc(3), erfc(4) from tables.
        assert!((erf(0.5) - 0.520_499_877_813_046_5).abs() < 1e-15);
        assert!((erf(1.0) - 0.842_700_792_949_714_9).abs() < 1e-15);
        assert!((erfc(3.0) / 2.209_049_699_858_544e-5 - 1.0).abs() < 1e-12);
        assert!((erfc(4.0) / 1.541_725_790_028_002e-8 - 1.0).abs() < 1e-12);
    }
}
