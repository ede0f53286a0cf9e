//! What a case will cost before it runs: memory, time steps, sound speed.

use crate::case::Case;

/// Standard gravity (m/s^2), along -z.
pub const GRAVITY: f64 = 9.81;

/// Neighbours of an interior lattice particle within the kernel support 2h.
pub fn lattice_neighbours(h_over_dx: f64) -> u64 {
    let n = (2.0 * h_over_dx).ceil() as i64;
    let r2 = (2.0 * h_over_dx).powi(2);
    let mut c = 0;
    for i in -n..=n {
        for j in -n..=n {
            for k in -n..=n {
                let d2 = (i * i + j * j + k * k) as f64;
                if d2 > 0.0 && d2 < r2 {
                    c += 1;
                }
            }
        }
    }
    c
}

/// Bytes of GPU memory a case needs, roughly: particle arrays, the sort, neighbour lists and
/// per-pair heat coefficients, solver vectors.
pub fn gpu_memory_bytes(case: &Case) -> u64 {
    let n = case.particles();
    let skin = if case.spec.physics.flow {
        1.0 + case.spec.flow.skin / 2.0
    } else {
        1.0
    };
    let pairs = (lattice_neighbours(case.spec.numerics.h_over_dx) as f64 * skin.powi(3)) as u64;
    // per particle: pos, vel (16 each), 8 scalars of state, sort (4 words + 16 scratch),
    // list offsets, 8 solver vectors, flow state (48)
    let per_particle = 32 + 32 + 32 + 4 + 32 + if case.spec.physics.flow { 48 } else { 0 };
    // per pair: the list entry and a heat coefficient
    let per_pair = 8;
    let cells: u64 = {
        let l = case.domain_length();
        let c = 2.0 * case.h;
        (0..3).map(|a| (l[a] / c).floor().max(1.0) as u64).product()
    };
    n * per_particle + n * pairs * per_pair + cells * 8
}

/// The heat step (s): a fixed `numerics.heat_dt`, else the smaller of the diffusion limit
/// (`diffusion_number` dx^2 / largest diffusivity) and the beam limit (the axis moves
/// `beam_step_fraction` of the spot radius per step), capped at the output interval.
pub fn heat_dt(case: &Case) -> f64 {
    let n = &case.spec.numerics;
    if let Some(dt) = n.heat_dt {
        return dt;
    }
    let alpha = case
        .materials
        .iter()
        .map(|m| m.max_diffusivity())
        .fold(0.0, f64::max);
    let mut dt = n.diffusion_number * n.dx * n.dx / alpha.max(1e-30);
    if let Some(b) = case.beam() {
        if b.speed > 0.0 {
            dt = dt.min(n.beam_step_fraction * b.spot_radius / b.speed);
        }
    }
    dt.min(case.output_interval()).min(n.end_time)
}

/// The fastest flow expected (m/s): `flow.expected_velocity`, else free fall over the height
/// of the liquid (or of the domain), at least 1 m/s.
pub fn expected_velocity(case: &Case) -> f64 {
    if let Some(v) = case.spec.flow.expected_velocity {
        return v;
    }
    let height = case.domain_length()[2];
    (2.0 * GRAVITY * height).sqrt().max(1.0)
}

/// Artificial sound speed c0 (m/s): `flow.sound_speed`, else 10 x the expected velocity.
pub fn sound_speed(case: &Case) -> f64 {
    case.spec
        .flow
        .sound_speed
        .unwrap_or_else(|| 10.0 * expected_velocity(case))
}

/// The flow step at rest (s): Courant K h / c0.
pub fn flow_dt(case: &Case) -> f64 {
    case.spec.numerics.courant * case.h / sound_speed(case)
}

#[cfg(test)]
mod tests {
    #[test]
    fn lattice_neighbour_counts() {
        // h = 1.3 dx: radius 2.6 dx holds 80 lattice neighbours.
        assert_eq!(super::lattice_neighbours(1.3), 80);
    }
}
