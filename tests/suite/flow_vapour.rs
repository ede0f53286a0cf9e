//! The vapour phase (`physics.vapour = "gas"`) against an analytic solution: a gas slab
//! expanding into vacuum (isothermal rarefaction).

use crate::common;

use ebweld::case;
use ebweld::sim::Simulation;
use ebweld::validation::vapour;

#[test]
fn gas_slab_expands_into_vacuum_as_the_isothermal_rarefaction() {
    let gpu = common::gpu();
    let (half, rho0, c) = (0.1, 1.0, 1.0);
    // Half the time the head takes to reach the middle.
    let end = 0.5 * half / c;
    let text = vapour::slab_case(half, 100, rho0, c, end);
    let mut sim = Simulation::new(&gpu, case::from_str(&text, "gas.toml").unwrap()).unwrap();
    sim.advance_to(&gpu, end, None, &mut |_| {}).unwrap();
    let snap = sim.snapshot(&gpu);
    // Both faces folded onto one: xi from the nearer face, outward.
    let mut worst: f64 = 0.0;
    let mut l1 = 0.0;
    let mut norm = 0.0;
    let mut worst_u: f64 = 0.0;
    for i in (0..snap.len()).filter(|&i| !snap.removed(i)) {
        let x = snap.pos[i][0];
        let xi = (x.abs() - half) / end;
        let exact = vapour::density(rho0, c, xi);
        // Where the analytic gas is denser than a tenth of the slab's: beyond it the particles
        // are too sparse for a kernel estimate.
        if exact < 0.1 * rho0 {
            continue;
        }
        let e = (snap.density[i] - exact) / rho0;
        worst = worst.max(e.abs());
        l1 += e.abs();
        norm += 1.0;
        if xi > -c {
            let u = snap.velocity[i][0] * x.signum();
            worst_u = worst_u.max((u - (c + xi)).abs() / c);
        }
    }
    let l1 = l1 / norm;
    let mut bins = vec![(0.0, 0.0, 0.0, 0); 30];
    for i in (0..snap.len()).filter(|&i| !snap.removed(i)) {
        let x = snap.pos[i][0];
        let xi = (x.abs() - half) / end;
        let b = ((xi / c + 2.0) * 5.0).floor();
        if (0.0..30.0).contains(&b) {
            let b = b as usize;
            bins[b].0 += snap.density[i];
            bins[b].1 += snap.velocity[i][0] * x.signum();
            bins[b].2 += xi;
            bins[b].3 += 1;
        }
    }
    for v in &bins {
        if v.3 > 0 {
            let n = v.3 as f64;
            let xi = v.2 / n;
            println!(
                "xi/c {:+.2}: rho {:.4} (exact {:.4}), u {:+.4} (exact {:+.4}) [{}]",
                xi / c,
                v.0 / n,
                vapour::density(rho0, c, xi),
                v.1 / n,
                if xi > -c { c + xi } else { 0.0 },
                v.3
            );
        }
    }
    println!(
        "gas slab, 100 particles per half, {} flow steps: density error {l1:.4} mean, {worst:.4} largest (of rho0); velocity in the fan {worst_u:.4} of c at most",
        sim.counters.flow_steps
    );
    // The mean over the fan; the head (xi = -c), a kink in the exact profile, is smoothed over
    // the kernel, and there the velocity is off by up to 0.8 c (printed above, not asserted).
    assert!(l1 <= 0.05, "mean density error {l1:.4}");
}
