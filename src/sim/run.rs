//! `ebweld run`: the time loop with outputs, a progress bar and the final report.

use super::outputs::{self, SeriesRow, SERIES_HEADER};
use super::summary::{EnergySummary, FlowSummary, HeatSummary, Summary};
use super::{checkpoint, Simulation};
use crate::case::Case;
use crate::error::{Error, Result};
use crate::gpu::{Gpu, Timer};
use crate::output::plot::{Plot, Series, PALETTE};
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

/// Everything a run produces at one output time. The CSVs are kept whole and rewritten
/// atomically at every row, so a reader (or a killed run) never sees half a file; a checkpoint
/// holds this whole, so a resumed run continues them without a duplicate or missing row.
#[derive(serde::Serialize, serde::Deserialize)]
struct Output {
    series: String,
    #[serde(skip)]
    series_path: PathBuf,
    /// the weld answers at every output (with a beam)
    weld: Option<String>,
    #[serde(skip)]
    weld_path: PathBuf,
    frame: usize,
    vtk_frames: Vec<(f64, PathBuf)>,
    /// melt depth at the last output (m), for the progress line
    depth: f64,
    /// the weld answers at the last frame
    weld_answers: Option<crate::weld::WeldAnswers>,
    rows: Vec<SeriesRow>,
}

impl Output {
    /// A row of series.csv, once per simulated time.
    fn row(&mut self, gpu: &Gpu, sim: &Simulation) -> Result<()> {
        if self.rows.last().is_some_and(|r| r.time == sim.time) {
            return Ok(());
        }
        let a = sim.audit(gpu);
        let snap = sim.snapshot(gpu);
        let pool = outputs::melt_pool(sim, &snap);
        let row = SeriesRow {
            time: sim.time,
            beam_x: sim.beam_track().map_or(0.0, |b| b.now_x),
            max_temperature: a.max_temperature_now,
            pool,
            absorbed: a.energy.absorbed_j,
            stored: a.energy.enthalpy_change_j,
            dt: sim.last_dt,
            iterations: sim.last_step.iterations,
        };
        self.series += &row.csv();
        self.series.push('\n');
        crate::output::write_atomic(&self.series_path, self.series.as_bytes())?;
        self.depth = pool.depth;
        self.rows.push(row);
        Ok(())
    }

    /// A frame: its series row, the weld answers, pictures and VTK.
    fn frame(&mut self, gpu: &Gpu, sim: &mut Simulation, out: &Path) -> Result<()> {
        self.row(gpu, sim)?;
        let a = sim.audit(gpu);
        let snap = sim.snapshot(gpu);
        if let (Some(f), Some(b)) = (&mut self.weld, sim.beam_track()) {
            let e = &a.energy;
            let w =
                crate::weld::measure(&sim.case, &snap, &b, e.evaporated_mass_kg, e.transmitted_j);
            f.push_str(&weld_row(sim.time, b.now_x, &w));
            f.push('\n');
            crate::output::write_atomic(&self.weld_path, f.as_bytes())?;
            self.weld_answers = Some(w);
        }
        let (slices, vtk) = (sim.case.spec.output.slices, sim.case.spec.output.vtk);
        if slices {
            outputs::pictures(
                gpu,
                sim,
                &out.join("slices"),
                &format!("_{:04}", self.frame),
            )?;
        }
        if vtk {
            let p = outputs::vtk_frame(sim, &snap, &out.join("vtk"), self.frame)?;
            self.vtk_frames.push((sim.time, p));
            outputs::vtk_collection(&out.join("vtk"), &self.vtk_frames)?;
        }
        self.frame += 1;
        Ok(())
    }

    /// Melt-pool depth and peak temperature over time.
    fn plot(&self, path: &Path) -> Result<()> {
        let depth = self
            .rows
            .iter()
            .map(|r| (r.time, r.pool.depth * 1e3))
            .collect();
        let peak = self
            .rows
            .iter()
            .map(|r| (r.time, r.max_temperature / 1000.0))
            .collect();
        Plot {
            title: "melt pool depth and peak temperature".into(),
            x_label: "time (s)".into(),
            y_label: "depth (mm), temperature (1000 K)".into(),
            log_x: false,
            log_y: false,
            series: vec![
                Series {
                    label: "melt depth (mm)".into(),
                    points: depth,
                    color: PALETTE[0],
                    markers: self.rows.len() <= 30,
                },
                Series {
                    label: "max temperature (1000 K)".into(),
                    points: peak,
                    color: PALETTE[1],
                    markers: self.rows.len() <= 30,
                },
            ],
            width: 800,
            height: 500,
        }
        .save(path)
    }
}

const WELD_HEADER: &str = "time_s,beam_x_m,penetration_depth_m,width_m,fusion_area_m2,achieved,\
gap_bridged_fraction,gap_open_ahead,evaporated_mass_kg";

fn weld_row(t: f64, beam_x: f64, w: &crate::weld::WeldAnswers) -> String {
    format!(
        "{t:.9e},{beam_x:.6e},{:.6e},{:.6e},{:.6e},{},{},{},{:.6e}",
        w.penetration_depth_m,
        w.width_m,
        w.fusion_area_m2,
        w.achieved,
        w.gap_bridged_fraction
            .map_or(String::new(), |g| format!("{g:.4}")),
        w.gap_open_ahead.map_or(String::new(), |g| g.to_string()),
        w.evaporated_mass_kg
    )
}

impl Output {
    /// Opens series.csv (and weld.csv for a case with a beam) in `dir`, headers written.
    fn open(dir: &Path, has_beam: bool) -> Result<Output> {
        let series_path = dir.join("series.csv");
        let series = format!("{SERIES_HEADER}\n");
        crate::output::write_atomic(&series_path, series.as_bytes())?;
        let weld_path = dir.join("weld.csv");
        let weld = if has_beam {
            let f = format!("{WELD_HEADER}\n");
            crate::output::write_atomic(&weld_path, f.as_bytes())?;
            Some(f)
        } else {
            None
        };
        Ok(Output {
            series,
            series_path,
            weld,
            weld_path,
            frame: 0,
            vtk_frames: Vec::new(),
            depth: 0.0,
            weld_answers: None,
            rows: Vec::new(),
        })
    }

    /// Takes the state a checkpoint saved, and writes its CSVs as they were then.
    fn restore(&mut self, saved: Output) -> Result<()> {
        let (series_path, weld_path) = (self.series_path.clone(), self.weld_path.clone());
        *self = Output {
            series_path,
            weld_path,
            ..saved
        };
        crate::output::write_atomic(&self.series_path, self.series.as_bytes())?;
        if let Some(w) = &self.weld {
            crate::output::write_atomic(&self.weld_path, w.as_bytes())?;
        }
        Ok(())
    }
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

/// Writes a checkpoint of `sim` with the loop's outputs and position.
fn write_checkpoint(
    gpu: &Gpu,
    sim: &Simulation,
    out: &Output,
    state: &LoopState,
    dir: &Path,
) -> Result<()> {
    let run = serde_json::json!({ "output": out, "loop": state });
    let c = sim.checkpoint(gpu, &checkpoint::case_hash(&sim.case), state.sequence, run);
    checkpoint::write(dir, &c)?;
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
        eprintln!("resuming from {} at t = {:.6e} s", path.display(), sim.time);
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
        steps: sim.steps,
        sim_time: sim.time,
        wall_time: wall,
        particle_steps_per_second: sim.particles() as f64 * sim.steps as f64 / wall,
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
            balance_rel_error: e.balance_rel_error,
        },
        heat: HeatSummary {
            solver: format!("{:?}", sim.case.spec.numerics.heat_solver).to_lowercase(),
            iterations_total: sim.iterations_total,
            iterations_max: sim.iterations_max,
            steps: sim.heat_steps,
            dt: sim.time / sim.heat_steps.max(1) as f64,
            time_error: sim.control.summary(),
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
        warnings: sim.warnings,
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
    if opts.profile && timer.enabled() {
        eprint!("time per kernel:\n{}", timer.profile().table());
    }
    Ok(summary)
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
        None => {
            out.frame(gpu, sim, &opts.out)?;
            LoopState {
                next: interval.min(end),
                next_row: every,
                next_checkpoint: ck_every,
                sequence: 0,
            }
        }
    };
    let mut last_ck_wall = Instant::now();
    let mut row_error = None;
    loop {
        let target = st.next;
        let stepped = sim.advance_to(gpu, target, timer, &mut |s: &Simulation| {
            if s.time >= st.next_row * (1.0 - 1e-9) && row_error.is_none() {
                row_error = out.row(gpu, s).err();
                st.next_row = (s.time / every).floor() * every + every;
            }
            // A checkpoint by wall time, between steps.
            if ck_wall > 0.0
                && last_ck_wall.elapsed().as_secs_f64() >= ck_wall
                && row_error.is_none()
                && s.time < end * (1.0 - 1e-12)
            {
                row_error = write_checkpoint(gpu, s, out, &st, &opts.out).err();
                st.sequence += 1;
                last_ck_wall = Instant::now();
            }
            pb.set_position((1000.0 * s.time / end) as u64);
            pb.set_message(format!(
                "t = {:.4} / {end:.4} s, step {}, dt {:.2e} s, melt depth {:.2} mm",
                s.time,
                s.steps,
                s.last_dt,
                out.depth * 1e3
            ));
        });
        if let Err(e) = stepped {
            // The state at a fault, for inspection; --resume takes the last good checkpoint.
            if matches!(e, Error::Numerical(_)) {
                let run = serde_json::json!({ "output": &*out, "loop": st });
                let c = sim.checkpoint(gpu, &checkpoint::case_hash(&sim.case), st.sequence, run);
                let _ = checkpoint::write_named(&opts.out, "checkpoint_fault.ebck", &c);
            }
            return Err(e);
        }
        if let Some(e) = row_error.take() {
            return Err(e);
        }
        if let Some(sig) = super::interrupt::received() {
            pb.finish_and_clear();
            write_checkpoint(gpu, sim, out, &st, &opts.out)?;
            return Err(Error::Interrupted {
                time: sim.time,
                what: format!(
                    "{sig} received; a checkpoint and the outputs so far are written (continue with --resume)"
                ),
            });
        }
        out.frame(gpu, sim, &opts.out)?;
        if st.next >= end * (1.0 - 1e-12) {
            break;
        }
        st.next = (st.next + interval).min(end);
        if sim.time >= st.next_checkpoint * (1.0 - 1e-9) {
            write_checkpoint(gpu, sim, out, &st, &opts.out)?;
            st.sequence += 1;
            st.next_checkpoint = (sim.time / ck_every).floor() * ck_every + ck_every;
            last_ck_wall = Instant::now();
        }
        let wall = start.elapsed().as_secs_f64();
        write_summary(
            &summary_path,
            &summary_at(gpu, sim, out, wall, timer, false, None),
        )?;
    }
    pb.finish_and_clear();
    Ok(())
}

/// The short report printed at the end of a run.
pub fn report(s: &Summary, out: &Path) -> String {
    let e = &s.energy;
    let mut r = String::new();
    r += &format!("case: {}\n", s.case);
    r += &format!("adapter: {}\n", s.adapter);
    if let Some(w) = &s.weld {
        r += &format!(
            "weld: penetration {:.3} mm of {:.3} mm ({}), width {:.3} mm, fused area {:.3} mm^2 at x = {:.2} mm\n",
            w.penetration_depth_m * 1e3,
            w.thickness_m * 1e3,
            if w.achieved { "achieved: >= 3/4 of the thickness" } else { "not achieved: < 3/4 of the thickness" },
            w.width_m * 1e3,
            w.fusion_area_m2 * 1e6,
            w.section_x_m * 1e3
        );
        if let Some(g) = w.gap_bridged_fraction {
            r += &format!(
                "gap: {:.0}% of the gap plane in the fused zone behind the beam is filled; ahead of the beam it is {}\n",
                g * 100.0,
                match w.gap_open_ahead {
                    Some(true) => "open",
                    Some(false) => "not open",
                    None => "not measured (the beam is at the end of the gap)",
                }
            );
        }
        r += &format!(
            "evaporated: {:.3e} kg, a layer of {:.4} mm; transmitted {:.3e} J\n",
            w.evaporated_mass_kg,
            w.evaporated_depth_m * 1e3,
            w.transmitted_j
        );
    }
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
    let te = &s.heat.time_error;
    r += &format!(
        "heat steps: {} of {:.3e} to {:.3e} s; time error per step {:.2e} mean, {:.2e} at most{}\n",
        s.heat.steps,
        te.dt_min_s,
        te.dt_max_s,
        te.mean,
        te.max,
        te.target.map_or(" (fixed step)".to_owned(), |t| format!(
            " (tolerance {t:.0e})"
        ))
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
