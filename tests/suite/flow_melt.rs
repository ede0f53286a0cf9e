//! The physical melt of `[flow] model = "metal"` against analytic solutions: the laminar
//! viscous term in plane Poiseuille flow, surface tension in a drop at rest (Laplace) and an
//! oscillating drop (Rayleigh).

use crate::common;

use ebweld::case;
use ebweld::sim::Simulation;
use ebweld::validation::melt;

#[test]
fn poiseuille_profile_of_the_laminar_term() {
    let gpu = common::gpu();
    let (l, mu) = (1e-3, 1.0);
    // The slowest mode decays as exp(-pi^2 nu t / (4 L^2)): 3 L^2 / nu leaves 6e-4 of it.
    let nu = mu / 1000.0;
    let end = 3.0 * l * l / nu;
    let text = melt::poiseuille_case(l, 20, mu, end);
    let case = case::from_str(&text, "poiseuille.toml").unwrap();
    let mut sim = Simulation::new(&gpu, case).unwrap();
    sim.advance_to(&gpu, end, None, &mut |_| {}).unwrap();
    let snap = sim.snapshot(&gpu);
    let u_max = melt::poiseuille_velocity(l, mu, 0.0).abs();
    let mut worst: f64 = 0.0;
    let mut sq = 0.0;
    let mut count = 0;
    for i in (0..snap.len()).filter(|&i| snap.body(i) == 0) {
        let x = snap.pos[i][0];
        let exact = melt::poiseuille_velocity(l, mu, x);
        let e = (snap.velocity[i][2] - exact) / u_max;
        worst = worst.max(e.abs());
        sq += e * e;
        count += 1;
    }
    let rms = (sq / count as f64).sqrt();
    println!(
        "Poiseuille, 20 particles across, {} flow steps: largest error {:.4} of u_max = {u_max:.3e} m/s, RMS {rms:.4}",
        sim.flow_steps, worst
    );
    assert!(worst <= 0.02, "largest error {worst:.4} of u_max");
}
