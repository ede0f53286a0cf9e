//! `ebweld run`: the time loop with outputs, a progress bar and the final report.

use super::outputs::{self, SeriesRow, SERIES_HEADER};
use super::summary::{EnergySummary, FlowSummary, HeatSummary, Summary};
use super::Simulation;
use crate::case::Case;
use crate::error::{Error, Result};
use crate::gpu::{Gpu, Timer};
use crate::output::plot::{Plot, Series, PALETTE};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Instant;

pub struct RunOptions {
    pub out: PathBuf,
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

/// Everything a run produces at one output time.
struct Output {
    series: std::fs::File,
    series_path: PathBuf,
    /// the weld answers at every output (with a beam)
    weld: Option<(std::fs::File, PathBuf)>,
    frame: usize,
    vtk_frames: Vec<(f64, PathBuf)>,
    /// melt depth at the last output (m), for the progress line
    depth: f64,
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
        writeln!(self.series, "{}", row.csv()).map_err(|e| io_err(&self.series_path, e))?;
        self.depth = pool.depth;
        self.rows.push(row);
        Ok(())
    }

    /// A frame: its series row, the weld answers, pictures and VTK.
    fn frame(&mut self, gpu: &Gpu, sim: &mut Simulation, out: &Path) -> Result<()> {
        self.row(gpu, sim)?;
        let a = sim.audit(gpu);
        let snap = sim.snapshot(gpu);
        if let (Some((f, path)), Some(b)) = (&mut self.weld, sim.beam_track()) {
            let e = &a.energy;
            let w =
                crate::weld::measure(&sim.case, &snap, &b, e.evaporated_mass_kg, e.transmitted_j);
            writeln!(f, "{}", weld_row(sim.time, b.now_x, &w)).map_err(|e| io_err(path, e))?;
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
        let mut series =
            std::fs::File::create(&series_path).map_err(|e| io_err(&series_path, e))?;
        writeln!(series, "{SERIES_HEADER}").map_err(|e| io_err(&series_path, e))?;
        let weld = if has_beam {
            let path = dir.join("weld.csv");
            let mut f = std::fs::File::create(&path).map_err(|e| io_err(&path, e))?;
            writeln!(f, "{WELD_HEADER}").map_err(|e| io_err(&path, e))?;
            Some((f, path))
        } else {
            None
        };
        Ok(Output {
            series,
            series_path,
            weld,
            frame: 0,
            vtk_frames: Vec::new(),
            depth: 0.0,
            rows: Vec::new(),
        })
    }
}

/// The run's answers and costs at its end.
fn summarise(gpu: &Gpu, sim: &Simulation, wall: f64, timer: Option<&Timer>) -> Summary {
    let a = sim.audit(gpu);
    let e = a.energy;
    let snap = sim.snapshot(gpu);
    let weld = sim
        .beam_track()
        .map(|b| crate::weld::measure(&sim.case, &snap, &b, e.evaporated_mass_kg, e.transmitted_j));
    Summary {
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

/// Runs a case to its end time, writing outputs under `opts.out`.
pub fn run(gpu: &Gpu, case: Case, opts: &RunOptions) -> Result<Summary> {
    std::fs::create_dir_all(&opts.out).map_err(|e| io_err(&opts.out, e))?;
    let end = case.spec.numerics.end_time;
    let interval = case.output_interval();
    let timer = Timer::new(gpu, opts.profile);
    let start = Instant::now();
    let mut sim = Simulation::new(gpu, case)?;
    let mut out = Output::open(&opts.out, sim.case.beam().is_some())?;
    let pb = progress_bar(opts.quiet, end);
    let mut next = interval.min(end);
    out.frame(gpu, &mut sim, &opts.out)?;
    let timer_ref = opts.profile.then_some(&timer);
    // Series rows after the first step past each series interval: the steps follow the frames
    // only, so how often the series is written does not change the answer.
    let every = sim.case.series_interval();
    let mut next_row = every;
    let mut row_error = None;
    loop {
        sim.advance_to(gpu, next, timer_ref, &mut |s: &Simulation| {
            if s.time >= next_row * (1.0 - 1e-9) && row_error.is_none() {
                row_error = out.row(gpu, s).err();
                next_row = (s.time / every).floor() * every + every;
            }
            pb.set_position((1000.0 * s.time / end) as u64);
            pb.set_message(format!(
                "t = {:.4} / {end:.4} s, step {}, dt {:.2e} s, melt depth {:.2} mm",
                s.time,
                s.steps,
                s.last_dt,
                out.depth * 1e3
            ));
        })?;
        if let Some(e) = row_error.take() {
            return Err(e);
        }
        out.frame(gpu, &mut sim, &opts.out)?;
        if next >= end * (1.0 - 1e-12) {
            break;
        }
        next = (next + interval).min(end);
    }
    pb.finish_and_clear();
    if sim.case.spec.output.slices {
        outputs::pictures(gpu, &mut sim, &opts.out, "")?;
    }
    if !out.vtk_frames.is_empty() {
        outputs::vtk_collection(&opts.out.join("vtk"), &out.vtk_frames)?;
    }
    out.plot(&opts.out.join("series.png"))?;
    let wall = start.elapsed().as_secs_f64();
    let summary = summarise(gpu, &sim, wall, opts.profile.then_some(&timer));
    let path = opts.out.join("summary.json");
    let text = serde_json::to_string_pretty(&summary).unwrap();
    std::fs::write(&path, text).map_err(|e| io_err(&path, e))?;
    if opts.profile && timer.enabled() {
        eprint!("time per kernel:\n{}", timer.profile().table());
    }
    Ok(summary)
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
