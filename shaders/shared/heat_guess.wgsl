// The step's enthalpy change (J/kg) as the steps before predict it: the beam's deposit this step
// (known exactly) plus the conducted change extrapolated from the last two steps' (dh_prev,
// heat_error.wgsl). cg_guess.wgsl starts the first solve from it; heat_state.wgsl (FIRST)
// linearises H(T) over it. The stage declares pos, sim, beam_share and dh_prev.

// This step's conducted change (J/kg) from the last two: their rates (at their middles)
// extrapolated linearly to this step's middle (the last rate alone, without the one before:
// at 0.6 s of the conduction weld at dx 0.5 mm, 626 first-pass iterations against 714, and
// 929 from 0).
fn conducted_guess(last: vec2<f32>) -> f32 {
    let h = sim.dt_heat;
    let k = sim.dt_heat_prev;
    let l = sim.dt_heat_prev2;
    if (k <= 0.0) {
        return 0.0;
    }
    let r1 = last.x / k;
    if (l <= 0.0) {
        return h * r1;
    }
    let r2 = last.y / l;
    return h * (r1 + (r1 - r2) * (k + h) / (k + l));
}

// Particle i's predicted change (free particles only).
fn enthalpy_guess(i: u32) -> f32 {
    var deposit = 0.0;
    if (sim.beam_mass > 0.0) {
        deposit = sim.dt_heat * sim.beam_power * beam_share[i] / (sim.beam_mass * pos[i].w);
    }
    return deposit + conducted_guess(dh_prev[i]);
}
