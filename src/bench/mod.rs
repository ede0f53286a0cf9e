//! `ebweld bench`: how fast the kernels run on this adapter. Timings are wall-clock around a
//! submitted and finished piece of GPU work (after a warm-up run), the best of a few repeats.

mod report;
pub mod vs_pysph;

pub use report::{Report, Row, Scaling};

use crate::gpu::{buffer, Gpu, Recorder};
use crate::neighbours::{Grid, Neighbours};
use crate::sph::density::DensitySum;
use serde::Serialize;
use std::time::Instant;

/// Best wall time of `repeats` runs of `f` (which must wait for the GPU).
pub fn best_of(repeats: usize, mut f: impl FnMut()) -> f64 {
    (0..repeats)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min)
}

/// A cubic lattice block of about `n` particles at spacing dx, h = 1.3 dx, shuffled so that the
/// sort has real work to do.
pub fn lattice_block(n: u64, dx: f64) -> (Vec<[f32; 4]>, f64) {
    let side = (n as f64).cbrt().round().max(1.0) as u64;
    let mut pos = Vec::with_capacity((side * side * side) as usize);
    for k in 0..side {
        for j in 0..side {
            for i in 0..side {
                let c = [i, j, k].map(|v| ((v as f64 + 0.5) * dx) as f32);
                pos.push([c[0], c[1], c[2], 1.0]);
            }
        }
    }
    // Deterministic shuffle (linear congruential), so the sort starts from disorder.
    let mut s = 0x2545F4914F6CDD1Du64;
    for i in (1..pos.len()).rev() {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        pos.swap(i, (s >> 33) as usize % (i + 1));
    }
    (pos, side as f64 * dx)
}

/// Neighbour build and density pass at each size.
pub fn neighbours(gpu: &Gpu, sizes: &[u64], report: &mut Report, progress: &dyn Fn(&str)) {
    let dx = 1e-3;
    let h = 1.3 * dx;
    for &n in sizes {
        progress(&format!("neighbour search, {n} particles"));
        let (pos, len) = lattice_block(n, dx);
        let n = pos.len() as u64;
        let pos_b = buffer::storage_init(gpu, "pos", &pos);
        let rho_b = buffer::storage_zeroed(gpu, "density", n * 4);
        let grid = Grid::new([len; 3], [false; 3], 2.0 * h).unwrap();
        // Every particle at level 0: the info words are only read where smoothing lengths mix.
        let info_b = buffer::storage_zeroed(gpu, "info", n * 4);
        let mut nb = Neighbours::new(
            gpu,
            grid,
            h,
            dx,
            None,
            n as u32,
            &pos_b,
            &info_b,
            false,
            &[(&pos_b, 4)],
        );
        nb.rebuild(gpu, None);
        let pairs = nb.list.entries;
        let sort_t = best_of(3, || {
            let mut rec = Recorder::new(gpu, None);
            nb.sort.record(&mut rec);
            rec.submit();
            gpu.wait();
        });
        let list_t = best_of(3, || {
            nb.list.build(gpu, None);
            gpu.wait();
        });
        let mut dens = DensitySum::new(gpu, &nb, &pos_b, &rho_b);
        let timer = crate::gpu::Timer::new(gpu, true);
        let dens_t = best_of(3, || {
            let mut rec = Recorder::new(gpu, Some(&timer));
            dens.record(gpu, &nb, &mut rec);
            rec.submit();
            gpu.wait();
        });
        if timer.enabled() {
            let p = timer.profile();
            progress(&format!(
                "density pass: {:.2} ms wall, {:.2} ms by timestamps (mean of 3)",
                dens_t * 1e3,
                p.total_seconds() / 3.0 * 1e3
            ));
        }
        // The counting pass tests every particle in the (2 reach + 1)^3 cells around a
        // particle's own; report candidates per second from the measured cell occupancy.
        let cells = nb.grid.cells() as f64;
        let scanned = (2 * nb.grid.reach + 1).pow(3) as f64;
        let candidates = (n as f64 * scanned * n as f64 / cells) as u64;
        report.push("cell sort (count, scan, scatter)", n, 0, sort_t);
        report.push("neighbour list (count + fill)", n, pairs, list_t);
        if let Some(r) = report.rows.last_mut() {
            r.note = Some(format!(
                "two cell scans testing ~{:.2e} candidates each: {:.2e} candidates/s",
                candidates as f64,
                2.0 * candidates as f64 / list_t
            ));
        }
        report.push("build total (sort + list)", n, pairs, sort_t + list_t);
        report.push("density pass (list)", n, pairs, dens_t);
    }
}

/// A block of about n particles of a constant-property material, with a beam so the heat
/// system is not trivial.
fn heat_block_case(n: u64, solver: &str) -> String {
    let dx = 1e-4;
    let side = (n as f64).cbrt().round().max(2.0) * dx;
    format!(
        r#"
[domain]
min = [0.0, 0.0, {zlo}]
max = [{side}, {side}, 0.0]

{material}

[[body]]
min = [0.0, 0.0, {zlo}]
max = [{side}, {side}, 0.0]
material = "m"
initial_temperature = 300.0

[beam]
power = 100.0
speed = 0.0
spot_radius = {r}
depth = {r}
start = [{c}, {c}]

[numerics]
dx = {dx}
end_time = 1.0
heat_dt = 1e-3
heat_solver = "{solver}"
tolerance = 1e-6
max_iterations = 200
"#,
        zlo = -side,
        r = side / 4.0,
        c = side / 2.0,
        material = crate::validation::materials::constant_steel("m"),
    )
}

/// Particle-iterations per second of one linear-solver iteration (CG and Jacobi).
pub fn heat_iterations(
    gpu: &Gpu,
    sizes: &[u64],
    report: &mut Report,
    progress: &dyn Fn(&str),
) -> crate::Result<()> {
    for &n in sizes {
        for solver in ["cg", "jacobi"] {
            progress(&format!("heat solver ({solver}), {n} particles"));
            let c = crate::case::from_str(&heat_block_case(n, solver), "bench block")?;
            let mut sim = crate::sim::Simulation::new(gpu, c)?;
            // One real step first, so the system to time has a temperature field.
            sim.step(gpu, 1e-3, None)?;
            let count = sim.particles() as u64;
            let pairs = sim.nb.list.entries;
            let iters = if gpu.info.device_type == wgpu::DeviceType::Cpu {
                10
            } else {
                50
            };
            // Warm-up, then the best of three.
            sim.heat
                .time_iterations(gpu, &sim.case, &sim.state, &sim.nb, 2);
            let t = (0..3)
                .map(|_| {
                    sim.heat
                        .time_iterations(gpu, &sim.case, &sim.state, &sim.nb, iters)
                })
                .fold(f64::INFINITY, f64::min)
                / iters as f64;
            report.push(&format!("{solver} iteration (heat)"), count, pairs, t);
        }
    }
    Ok(())
}

/// One row of the conduction speed-versus-error table.
#[derive(Debug, Clone, Serialize)]
pub struct AccuracyRow {
    pub particles_per_diffusion_length: u32,
    pub diffusion_number: f64,
    pub dx_m: f64,
    pub dt_s: f64,
    pub steps: u64,
    pub iterations: u64,
    pub wall_s: f64,
    pub relative_l2_error: f64,
}

/// The 1D conduction case (validation::erfc_bar) at several resolutions and step sizes.
pub fn heat_accuracy(
    gpu: &Gpu,
    resolutions: &[u32],
    diffusion_numbers: &[f64],
    progress: &dyn Fn(&str),
) -> crate::Result<Vec<AccuracyRow>> {
    use crate::validation::erfc_bar;
    let mut rows = Vec::new();
    for &res in resolutions {
        for &fo in diffusion_numbers {
            progress(&format!(
                "1D conduction, {res} per diffusion length, dt = {fo} dx^2/alpha"
            ));
            let c = crate::case::from_str(
                &erfc_bar::case_text(res, erfc_bar::Sides::Periodic, "cg", fo),
                "bar",
            )?;
            let dx = c.dx();
            let t_end = c.spec.numerics.end_time;
            let mut sim = crate::sim::Simulation::new(gpu, c)?;
            let start = Instant::now();
            sim.advance_to(gpu, t_end, None, &mut |_| {})?;
            let wall = start.elapsed().as_secs_f64();
            let (err, _) = erfc_bar::error(&sim.snapshot(gpu), t_end);
            rows.push(AccuracyRow {
                particles_per_diffusion_length: res,
                diffusion_number: fo,
                dx_m: dx,
                dt_s: t_end / sim.counters.steps as f64,
                steps: sim.counters.steps,
                iterations: sim.counters.iterations_total,
                wall_s: wall,
                relative_l2_error: err,
            });
        }
    }
    Ok(rows)
}

pub fn accuracy_table(rows: &[AccuracyRow]) -> String {
    let mut s = "1D conduction (erfc), speed against error:\n".to_string();
    s += &format!(
        "{:>8} {:>6} {:>10} {:>10} {:>7} {:>10} {:>9} {:>10}\n",
        "per len", "Fo", "dx (m)", "dt (s)", "steps", "iterations", "wall (s)", "L2 error"
    );
    for r in rows {
        s += &format!(
            "{:>8} {:>6} {:>10.3e} {:>10.3e} {:>7} {:>10} {:>9.2} {:>10.3e}\n",
            r.particles_per_diffusion_length,
            r.diffusion_number,
            r.dx_m,
            r.dt_s,
            r.steps,
            r.iterations,
            r.wall_s,
            r.relative_l2_error
        );
    }
    s
}

/// Error against wall time, log-log, one line per step size.
pub fn accuracy_plot(rows: &[AccuracyRow], path: &std::path::Path) -> crate::Result<()> {
    use crate::output::plot::{Plot, Series, PALETTE};
    let mut fos: Vec<f64> = rows.iter().map(|r| r.diffusion_number).collect();
    fos.sort_by(f64::total_cmp);
    fos.dedup();
    let series = fos
        .iter()
        .enumerate()
        .map(|(k, &fo)| Series {
            label: format!("dt = {fo} dx^2/alpha"),
            points: rows
                .iter()
                .filter(|r| r.diffusion_number == fo)
                .map(|r| (r.wall_s, r.relative_l2_error))
                .collect(),
            color: PALETTE[k % PALETTE.len()],
            markers: true,
        })
        .collect();
    Plot {
        title: "1D conduction: error against wall time".into(),
        x_label: "wall time (s)".into(),
        y_label: "relative L2 error".into(),
        log_x: true,
        log_y: true,
        series,
        width: 800,
        height: 560,
    }
    .save(path)
}

/// The 3D dam break's spacing (four significant digits) whose case holds about `n` particles:
/// bisected on the case's own particle count (walls three spacings thick make it fall short of
/// dx^-3 scaling).
pub fn dam_break_dx_for(n: u64) -> crate::Result<f64> {
    let count = |dx: f64| -> crate::Result<u64> {
        let text = crate::validation::dambreak3d::case_text(dx, 10.0);
        Ok(crate::case::from_str(&text, "dam break 3D")?.particles())
    };
    // The count falls as dx grows: 962,446 particles at 0.0103 m.
    let guess = 0.0103 * (962_446.0 / n as f64).cbrt();
    let (mut lo, mut hi) = (0.5 * guess, 1.5 * guess);
    for _ in 0..40 {
        let mid = 0.5 * (lo + hi);
        if count(mid)? > n {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let scale = 10f64.powi(3 - hi.log10().floor() as i32);
    Ok((hi * scale).round() / scale)
}

/// A liquid block with the same mix at every size, for the flow step's scaling: about `n` water
/// particles filling a box periodic on all three axes, no walls, no gravity, no surface, the
/// whole block moving at 1 m/s along x (so the lists rebuild as it travels). Every particle
/// moves and has a full kernel, whatever n; the dam break's mix changes with its spacing.
pub fn flow_block_case(n: u64) -> String {
    use crate::validation::materials::WATER;
    let side = (n as f64).cbrt().round().max(4.0);
    let dx = 0.01;
    let len = side * dx;
    format!(
        r#"
title = "periodic liquid block, {side} particles a side"
[domain]
min = [0.0, 0.0, 0.0]
max = [{len}, {len}, {len}]
periodic = ["x", "y", "z"]

{WATER}

[[body]]
name = "water"
min = [0.0, 0.0, 0.0]
max = [{len}, {len}, {len}]
material = "water"
initial_temperature = 300.0
velocity = [1.0, 0.0, 0.0]

[physics]
conduction = false
flow = true
gravity = false

[numerics]
dx = {dx}
end_time = 10.0

[flow]
expected_velocity = 1.0
"#
    )
}

/// The full predictor-corrector flow step on the 3D dam break at spacing dx, timed over
/// `steps` steps after a warm-up; with the kernel table where the adapter has timestamps.
pub fn flow_step(
    gpu: &Gpu,
    dx: f64,
    steps: u64,
    report: &mut Report,
    progress: &dyn Fn(&str),
) -> crate::Result<String> {
    let text = crate::validation::dambreak3d::case_text(dx, 10.0);
    let label = format!("dam break dx = {dx} m");
    flow_step_of(
        gpu,
        &text,
        "flow step (3D dam break)",
        &label,
        steps,
        report,
        progress,
    )
}

/// The flow step on the periodic liquid block of about `n` particles ([`flow_block_case`]).
pub fn flow_step_block(
    gpu: &Gpu,
    n: u64,
    steps: u64,
    report: &mut Report,
    progress: &dyn Fn(&str),
) -> crate::Result<String> {
    let text = flow_block_case(n);
    let label = format!("periodic block of {n} particles");
    flow_step_of(
        gpu,
        &text,
        "flow step (periodic block)",
        &label,
        steps,
        report,
        progress,
    )
}

/// Times `steps` flow steps of the case `text` after a warm-up, as the report's row `what`.
#[allow(clippy::too_many_arguments)]
fn flow_step_of(
    gpu: &Gpu,
    text: &str,
    what: &str,
    label: &str,
    steps: u64,
    report: &mut Report,
    progress: &dyn Fn(&str),
) -> crate::Result<String> {
    let c = crate::case::from_str(text, what)?;
    let mut sim = crate::sim::Simulation::new(gpu, c)?;
    let n = sim.particles() as u64;
    progress(&format!("{what}, {label}, {n} particles"));
    sim.flow_steps_exactly(gpu, 3, None)?;
    let timer = crate::gpu::Timer::new(gpu, true);
    let (t0, s0) = (sim.counters.time, sim.counters.flow_steps);
    let start = Instant::now();
    sim.flow_steps_exactly(gpu, steps, Some(&timer))?;
    let wall = start.elapsed().as_secs_f64();
    let done = sim.counters.flow_steps - s0;
    let mobile = sim.flow.as_ref().map_or(0, |f| f.mobile) as u64;
    // Pairs the two force passes visit: the moving particles' list entries.
    let per_particle = sim.nb.list.entries as f64 / n as f64;
    let pairs = (2.0 * mobile as f64 * per_particle) as u64 * done;
    report.push(what, n, pairs / done.max(1), wall / done as f64);
    if let Some(r) = report.rows.last_mut() {
        r.note = Some(format!(
            "{label}: {:.3e} particle-steps/s, {:.3e} simulated s per wall s, \
             {:.3e} interactions/s, {} moving particles, {} rebuilds in {} steps",
            n as f64 * done as f64 / wall,
            (sim.counters.time - t0) / wall,
            pairs as f64 / wall,
            mobile,
            sim.counters.rebuilds,
            done
        ));
    }
    Ok(if timer.enabled() {
        format!(
            "time per kernel, {label}, {done} steps:\n{}",
            timer.profile().table()
        )
    } else {
        "no timestamp queries on this adapter\n".into()
    })
}
