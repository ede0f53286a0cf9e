//! `ebweld run`: the time loop with outputs, a progress bar and the final report.

use super::outputs;
use super::record::Output;
use super::summary::{EnergySummary, FlowSummary, HeatSummary, Summary};
use super::{checkpoint, Simulation};
use crate::case::Case;
use crate::error::{Error, Result};
use crate::gpu::{Gpu, Timer};
use std::path::{Path, PathBuf};
use std::time::Instant;

pub struct RunOptions {
    pub out: PathBuf,
    /// continue from the newest valid checkpoint in `out`
    pub resume: bool,
    /// no progress bar
    pub quiet: bool,
    /// time every kernel (timestamp queries) and report where the GPU time went
    pub profile: bool,
}

fn io_err(path: &Path, e: std::io::Error) -> Error {
    Error::Io {
        path: path.display().to_string(),
        source: e,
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

/// Where the time loop stands between steps: what a checkpoint needs beyond the simulation.
#[derive(Debug, Clone, Copy, serde::Serialize, serde::Deserialize)]
struct LoopState {
    /// the output time the loop steps to next (s)
    next: f64,
    /// the next series row (s)
    next_row: f64,
    /// the next checkpoint by simulated time (s)
    next_checkpoint: f64,
    /// the next checkpoint's number
    sequence: u64,
}

impl LoopState {
    fn start(next: f64, next_row: f64, next_checkpoint: f64) -> LoopState {
        LoopState {
            next,
            next_row,
            next_checkpoint,
            sequence: 0,
        }
    }
}

/// Writes a checkpoint of `sim` with the loop's outputs and position: into the rotation, or
/// as `dir/name` outside it.
fn write_checkpoint(
    gpu: &Gpu,
    sim: &Simulation,
    out: &Output,
    state: &LoopState,
    dir: &Path,
    name: Option<&str>,
) -> Result<()> {
    let run = serde_json::json!({ "output": out, "loop": state });
    let c = sim.checkpoint(gpu, &checkpoint::case_hash(&sim.case), state.sequence, run);
    match name {
        None => checkpoint::write(dir, &c)?,
        Some(name) => checkpoint::write_named(dir, name, &c)?,
    };
    Ok(())
}

/// Puts checkpoint `c` (read from `path`) back into the simulation and the outputs.
fn resume(
    gpu: &Gpu,
    sim: &mut Simulation,
    out: &mut Output,
    path: &Path,
    c: checkpoint::Checkpoint,
    quiet: bool,
) -> Result<LoopState> {
    if c.header.adapter != gpu.describe() {
        eprintln!(
            "warning: {} was written on {}; on {} the answers will not be bitwise those of an uninterrupted run",
            path.display(),
            c.header.adapter,
            gpu.describe()
        );
    }
    sim.restore(gpu, &c)?;
    #[derive(serde::Deserialize)]
    struct Saved {
        output: Output,
        #[serde(rename = "loop")]
        state: LoopState,
    }
    let saved: Saved = serde_json::from_value(c.run).map_err(|e| Error::Invalid {
        key: "checkpoint".into(),
        reason: format!("{}: unreadable run state: {e}", path.display()),
        line: None,
    })?;
    out.restore(saved.output)?;
    if !quiet {
        eprintln!(
            "resuming from {} at t = {:.6e} s",
            path.display(),
            sim.counters.time
        );
    }
    Ok(saved.state)
}

/// The run's answers and costs at its end.
/// The summary at the last frame (its weld answers are the frame's): `complete` only at the end
/// of a run; `error` what stopped it early.
fn summary_at(
    gpu: &Gpu,
    sim: &Simulation,
    out: &Output,
    wall: f64,
    timer: Option<&Timer>,
    complete: bool,
    error: Option<String>,
) -> Summary {
    let a = sim.audit(gpu);
    let e = a.energy;
    let weld = out.weld_answers.clone();
    Summary {
        complete,
        error,
        case: sim.case.file.clone(),
        title: sim.case.spec.title.clone(),
        adapter: gpu.describe(),
        particles: sim.particles(),
        steps: sim.counters.steps,
        sim_time: sim.counters.time,
        wall_time: wall,
        particle_steps_per_second: sim.particles() as f64 * sim.counters.steps as f64 / wall,
        peak_temperature: a.peak_temperature,
        fused_particles: a.fused_particles,
        weld,
        energy: EnergySummary {
            absorbed: e.absorbed_j,
            transmitted: e.transmitted_j,
            enthalpy_change: e.enthalpy_change_j,
            boundary: e.boundary_j,
            boundary_by_body: sim.boundary_by_body(gpu),
            evaporated: e.evaporated_j,
            evaporated_mass: e.evaporated_mass_kg,
            outflow: e.outflow_j,
            outflow_mass: e.outflow_mass_kg,
            balance_rel_error: e.balance_rel_error,
        },
        heat: HeatSummary {
            solver: format!("{:?}", sim.case.spec.numerics.heat_solver).to_lowercase(),
            iterations_total: sim.counters.iterations_total,
            iterations_max: sim.counters.iterations_max,
            passes_total: sim.counters.passes_total,
            steps: sim.counters.heat_steps,
            dt: sim.counters.time / sim.counters.heat_steps.max(1) as f64,
            time_error: sim.counters.control.summary(),
        },
        flow: sim.flow.as_ref().map(|_| FlowSummary {
            sound_speed: crate::estimate::sound_speed(&sim.case),
            alpha: sim.case.spec.flow.alpha(),
            dt: sim.counters.last_dt,
            dt_at_rest: crate::estimate::flow_dt(&sim.case),
            dt_mean: sim.counters.time / sim.counters.flow_steps.max(1) as f64,
            steps: sim.counters.flow_steps,
            neighbour_rebuilds: sim.counters.rebuilds,
            density: format!("{:?}", sim.case.spec.flow.density).to_lowercase(),
            heat_steps: sim.counters.heat_steps,
            peak_speed: sim.counters.peak_speed,
            peak_speed_time: sim.counters.peak_speed_time,
        }),
        probes: sim.probes.series.clone(),
        warnings: sim.counters.warnings,
        cone_radius_spacings: sim.case.cone_radius_spacings(),
        narrow_cone_warning: sim.case.narrow_cone_warning(),
        beam_void: sim.case.beam().map(|b| b.void),
        weld_reading: sim.case.beam().map(|_| sim.case.spec.weld.reading),
        kernel_seconds: timer.map(|timer| {
            timer
                .profile()
                .kernels
                .iter()
                .map(|(k, v)| (k.clone(), v.1))
                .collect()
        }),
    }
}

fn write_summary(path: &Path, summary: &Summary) -> Result<()> {
    let text = serde_json::to_string_pretty(summary).unwrap();
    crate::output::write_atomic(path, text.as_bytes())
}

/// Runs a case to its end time, writing outputs under `opts.out`. summary.json is written at
/// every output with `"complete": false`; a fault or a signal stops the run after writing
/// what it has (and pictures through the faulty particle), and returns the error.
pub fn run(gpu: &Gpu, case: Case, opts: &RunOptions) -> Result<Summary> {
    std::fs::create_dir_all(&opts.out).map_err(|e| io_err(&opts.out, e))?;
    super::interrupt::install();
    let timer = Timer::new(gpu, opts.profile);
    let start = Instant::now();
    crate::estimate::check_fits(&case, &gpu.limits)?;
    let mut sim = Simulation::new(gpu, case)?;
    let timer_ref = opts.profile.then_some(&timer);
    let summary_path = opts.out.join("summary.json");
    // A checkpoint is found and checked before any output is touched.
    let loaded = if opts.resume {
        let hash = checkpoint::case_hash(&sim.case);
        Some(checkpoint::newest_valid(&opts.out, &hash, sim.particles())?)
    } else {
        None
    };
    let mut out = Output::open(&opts.out, sim.case.beam().is_some())?;
    let resumed = match loaded {
        Some((path, c)) => Some(resume(gpu, &mut sim, &mut out, &path, c, opts.quiet)?),
        None => None,
    };
    match time_loop(gpu, &mut sim, &mut out, opts, timer_ref, start, resumed) {
        Ok(()) => {}
        Err(e) => {
            // What the run has so far, for the post-mortem; the first error is the one told.
            let wall = start.elapsed().as_secs_f64();
            let _ = out.frame(gpu, &mut sim, &opts.out);
            if let Some(p) = sim.fault_position() {
                let _ = outputs::pictures_through(gpu, &mut sim, &opts.out, "_fault", p);
            }
            let s = summary_at(gpu, &sim, &out, wall, timer_ref, false, Some(e.to_string()));
            let _ = write_summary(&summary_path, &s);
            let _ = super::report_page::write(&opts.out, &s);
            return Err(e);
        }
    }
    if sim.case.spec.output.slices {
        outputs::pictures(gpu, &mut sim, &opts.out, "")?;
    }
    out.plot(&opts.out.join("series.png"))?;
    let wall = start.elapsed().as_secs_f64();
    let summary = summary_at(gpu, &sim, &out, wall, timer_ref, true, None);
    write_summary(&summary_path, &summary)?;
    super::report_page::write(&opts.out, &summary)?;
    if opts.profile && timer.enabled() {
        eprint!("time per kernel:\n{}", timer.profile().table());
    }
    Ok(summary)
}

fn show_progress(pb: &indicatif::ProgressBar, s: &Simulation, end: f64, depth: f64) {
    pb.set_position((1000.0 * s.counters.time / end) as u64);
    pb.set_message(format!(
        "t = {:.4} / {end:.4} s, step {}, dt {:.2e} s, melt depth {:.2} mm",
        s.counters.time,
        s.counters.steps,
        s.counters.last_dt,
        depth * 1e3
    ));
}

/// The error of a run stopped by a signal, after writing a checkpoint (an error writing it
/// is the error instead).
fn interrupted(
    gpu: &Gpu,
    sim: &Simulation,
    out: &Output,
    st: &LoopState,
    dir: &Path,
    sig: &str,
) -> Error {
    if let Err(e) = write_checkpoint(gpu, sim, out, st, dir, None) {
        return e;
    }
    Error::Interrupted {
        time: sim.counters.time,
        what: format!(
            "{sig} received; a checkpoint and the outputs so far are written (continue with --resume)"
        ),
    }
}

/// The steps from the start to the end time with every output on the way.
fn time_loop(
    gpu: &Gpu,
    sim: &mut Simulation,
    out: &mut Output,
    opts: &RunOptions,
    timer: Option<&Timer>,
    start: Instant,
    resumed: Option<LoopState>,
) -> Result<()> {
    let end = sim.case.spec.numerics.end_time;
    let interval = sim.case.output_interval();
    let pb = progress_bar(opts.quiet, end);
    let summary_path = opts.out.join("summary.json");
    // Series rows after the first step past each series interval: the steps follow the frames
    // only, so how often the series is written does not change the answer.
    let every = sim.case.series_interval();
    let ck_every = sim.case.checkpoint_interval();
    let ck_wall = sim.case.spec.output.checkpoint_wall_minutes * 60.0;
    let mut st = match resumed {
        Some(st) => st,
        // A fresh run: the first frame at t = 0.
        None => {
            out.frame(gpu, sim, &opts.out)?;
            LoopState::start(interval.min(end), every, ck_every)
        }
    };
    let mut last_ck_wall = Instant::now();
    let mut row_error = None;
    loop {
        let target = st.next;
        let stepped = sim.advance_to(gpu, target, timer, &mut |s: &Simulation| {
            if s.counters.time >= st.next_row * (1.0 - 1e-9) && row_error.is_none() {
                row_error = out.row(gpu, s).err();
                st.next_row = (s.counters.time / every).floor() * every + every;
            }
            // A checkpoint by wall time, between steps.
            if ck_wall > 0.0
                && last_ck_wall.elapsed().as_secs_f64() >= ck_wall
                && row_error.is_none()
                && s.counters.time < end * (1.0 - 1e-12)
            {
                row_error = write_checkpoint(gpu, s, out, &st, &opts.out, None).err();
                st.sequence += 1;
                last_ck_wall = Instant::now();
            }
            show_progress(&pb, s, end, out.depth);
        });
        if let Err(e) = stepped {
            // The state at a fault, for inspection; --resume takes the last good checkpoint.
            if matches!(e, Error::Numerical(_)) {
                let name = Some("checkpoint_fault.ebck");
                let _ = write_checkpoint(gpu, sim, out, &st, &opts.out, name);
            }
            return Err(e);
        }
        row_error.take().map_or(Ok(()), Err)?;
        if let Some(sig) = super::interrupt::received() {
            pb.finish_and_clear();
            return Err(interrupted(gpu, sim, out, &st, &opts.out, sig));
        }
        out.frame(gpu, sim, &opts.out)?;
        if st.next >= end * (1.0 - 1e-12) {
            break;
        }
        st.next = (st.next + interval).min(end);
        if sim.counters.time >= st.next_checkpoint * (1.0 - 1e-9) {
            write_checkpoint(gpu, sim, out, &st, &opts.out, None)?;
            st.sequence += 1;
            st.next_checkpoint = (sim.counters.time / ck_every).floor() * ck_every + ck_every;
            last_ck_wall = Instant::now();
        }
        // The summary so far, so that a run killed later still has one.
        let partial = summary_at(
            gpu,
            sim,
            out,
            start.elapsed().as_secs_f64(),
            timer,
            false,
            None,
        );
        write_summary(&summary_path, &partial)?;
    }
    pb.finish_and_clear();
    Ok(())
}
