//! `ebweld run`: the time loop with outputs, a progress bar and the final report.

use super::summary::{EnergySummary, FlowSummary, HeatSummary, Summary};
use super::Simulation;
use crate::case::Case;
use crate::error::{Error, Result};
use crate::gpu::{Gpu, Timer};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Instant;

pub struct RunOptions {
    pub out: PathBuf,
    /// no progress bar
    pub quiet: bool,
}

fn io_err(path: &Path, e: std::io::Error) -> Error {
    Error::Io {
        path: path.display().to_string(),
        source: e,
    }
}

/// One row of series.csv.
struct SeriesRow {
    time: f64,
    beam_x: f64,
    peak_now: f64,
    liquid: u64,
    absorbed: f64,
    stored: f64,
    dt: f64,
    iterations: u32,
}

const SERIES_HEADER: &str =
    "time_s,beam_x_m,max_temperature_K,liquid_particles,absorbed_J,stored_J,dt_s,heat_iterations";

impl SeriesRow {
    fn csv(&self) -> String {
        format!(
            "{:.9e},{:.9e},{:.6e},{},{:.9e},{:.9e},{:.6e},{}",
            self.time,
            self.beam_x,
            self.peak_now,
            self.liquid,
            self.absorbed,
            self.stored,
            self.dt,
            self.iterations
        )
    }
}

fn progress_bar(quiet: bool, end: f64) -> indicatif::ProgressBar {
    if quiet {
        return indicatif::ProgressBar::hidden();
    }
    let pb = indicatif::ProgressBar::with_draw_target(
        Some(1000),
        indicatif::ProgressDrawTarget::stderr_with_hz(4),
    );
    pb.set_style(
        indicatif::ProgressStyle::with_template("{elapsed_precise} [{bar:30}] {msg} ETA {eta}")
            .unwrap()
            .progress_chars("=> "),
    );
    pb.set_message(format!("t = 0 / {end:.4} s"));
    pb
}

/// Runs a case to its end time, writing outputs under `opts.out`.
pub fn run(gpu: &Gpu, case: Case, opts: &RunOptions) -> Result<Summary> {
    std::fs::create_dir_all(&opts.out).map_err(|e| io_err(&opts.out, e))?;
    let end = case.spec.numerics.end_time;
    let interval = case.output_interval();
    let timer = Timer::new(gpu, false);
    let start = Instant::now();
    let mut sim = Simulation::new(gpu, case)?;
    let series_path = opts.out.join("series.csv");
    let mut series = std::fs::File::create(&series_path).map_err(|e| io_err(&series_path, e))?;
    writeln!(series, "{SERIES_HEADER}").map_err(|e| io_err(&series_path, e))?;
    let pb = progress_bar(opts.quiet, end);
    let dt = sim.heat_dt();
    let mut next = interval.min(end);
    let write_row = |sim: &Simulation, series: &mut std::fs::File| -> Result<()> {
        let a = sim.audit(gpu);
        let s = sim.read_sim(gpu);
        let row = SeriesRow {
            time: sim.time,
            beam_x: s.beam_x as f64 + sim.case.domain_min[0],
            peak_now: a.max_temperature_now,
            liquid: a.liquid_particles,
            absorbed: a.energy.absorbed_j,
            stored: a.energy.enthalpy_change_j,
            dt: sim.last_dt,
            iterations: sim.last_step.iterations,
        };
        writeln!(series, "{}", row.csv()).map_err(|e| io_err(&series_path, e))
    };
    write_row(&sim, &mut series)?;
    loop {
        sim.advance_to(gpu, next, Some(&timer), &mut |s: &Simulation| {
            pb.set_position((1000.0 * s.time / end) as u64);
            pb.set_message(format!(
                "t = {:.4} / {end:.4} s, step {}, dt {:.2e} s, {} iterations",
                s.time, s.steps, s.last_dt, s.last_step.iterations
            ));
        })?;
        write_row(&sim, &mut series)?;
        if next >= end * (1.0 - 1e-12) {
            break;
        }
        next = (next + interval).min(end);
    }
    pb.finish_and_clear();
    let wall = start.elapsed().as_secs_f64();
    let a = sim.audit(gpu);
    let e = a.energy;
    let summary = Summary {
        case: sim.case.file.clone(),
        title: sim.case.spec.title.clone(),
        adapter: gpu.describe(),
        particles: sim.particles(),
        steps: sim.steps,
        sim_time: sim.time,
        wall_time: wall,
        particle_steps_per_second: sim.particles() as f64 * sim.steps as f64 / wall,
        peak_temperature: a.peak_temperature,
        fused_particles: a.fused_particles,
        energy: EnergySummary {
            absorbed: e.absorbed_j,
            transmitted: e.transmitted_j,
            enthalpy_change: e.enthalpy_change_j,
            boundary: e.boundary_j,
            boundary_by_body: sim.boundary_by_body(gpu),
            evaporated: e.evaporated_j,
            evaporated_mass: e.evaporated_mass_kg,
            balance_rel_error: e.balance_rel_error,
        },
        heat: HeatSummary {
            solver: format!("{:?}", sim.case.spec.numerics.heat_solver).to_lowercase(),
            iterations_total: sim.iterations_total,
            iterations_max: sim.iterations_max,
            dt,
        },
        flow: sim.flow.as_ref().map(|_| FlowSummary {
            sound_speed: crate::estimate::sound_speed(&sim.case),
            dt: sim.last_dt,
            dt_at_rest: crate::estimate::flow_dt(&sim.case),
            dt_mean: sim.time / sim.flow_steps.max(1) as f64,
            steps: sim.flow_steps,
            neighbour_rebuilds: sim.rebuilds,
            density: format!("{:?}", sim.case.spec.flow.density).to_lowercase(),
            heat_steps: sim.heat_steps,
        }),
        probes: sim.probes.series.clone(),
        kernel_seconds: None,
    };
    let path = opts.out.join("summary.json");
    let text = serde_json::to_string_pretty(&summary).unwrap();
    std::fs::write(&path, text).map_err(|e| io_err(&path, e))?;
    Ok(summary)
}

/// The short report printed at the end of a run.
pub fn report(s: &Summary, out: &Path) -> String {
    let e = &s.energy;
    let mut r = String::new();
    r += &format!("case: {}\n", s.case);
    r += &format!("adapter: {}\n", s.adapter);
    r += &format!(
        "particles {}, steps {}, simulated {:.4} s in {:.1} s wall ({:.3e} particle-steps/s)\n",
        s.particles, s.steps, s.sim_time, s.wall_time, s.particle_steps_per_second
    );
    r += &format!("peak temperature: {:.0} K\n", s.peak_temperature);
    r += &format!(
        "energy: absorbed {:.4e} J, stored {:.4e} J, boundary {:.4e} J, evaporated {:.4e} J, \
         transmitted {:.4e} J; balance error {:.2e}\n",
        e.absorbed, e.enthalpy_change, e.boundary, e.evaporated, e.transmitted, e.balance_rel_error
    );
    r += &format!(
        "heat solver ({}): {} iterations in all, at most {} in a step\n",
        s.heat.solver, s.heat.iterations_total, s.heat.iterations_max
    );
    if let Some(f) = &s.flow {
        r += &format!(
            "melt flow: sound speed {:.3} m/s, flow step {:.3e} s (at rest {:.3e} s, mean {:.3e} s), \
             {} flow steps, {} heat steps, {} list rebuilds, density by {}\n",
            f.sound_speed, f.dt, f.dt_at_rest, f.dt_mean, f.steps, f.heat_steps, f.neighbour_rebuilds, f.density
        );
    }
    r += &format!("outputs in {}\n", out.display());
    r
}
