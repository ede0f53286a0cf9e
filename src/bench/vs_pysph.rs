//! `ebweld bench --vs-pysph`: the peer and ebweld on the same 3D dam break (PySPH's
//! `dam_break_3d` example: SPHERIC test 2 with its obstacle), for the same simulated time, each
//! as a whole run a user would start, one after the other on this machine. PySPH runs from a
//! virtual environment under target/ that `scripts/pysph_env.sh` makes from the registry (run
//! here when it is missing), with OpenMP on every core; its Cython kernels are compiled by a
//! short warm-up run first, so that the timed run is the simulation and not the compiler.

use crate::error::{Error, Result};
use crate::gpu::Gpu;
use std::path::PathBuf;
use std::process::Command;
use std::time::Instant;

/// One ebweld run of the comparison.
#[derive(Debug, Clone, serde::Serialize)]
pub struct EbweldRun {
    /// `[flow] integrator`: "heun" (two force evaluations a step, as PySPH's EPEC) or
    /// "verlet" (one)
    pub integrator: String,
    pub wall_s: f64,
    pub steps: u64,
    pub rebuilds: u64,
    /// its simulated seconds per wall second over PySPH's
    pub speedup: f64,
}

/// What the comparison measured.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Comparison {
    pub dx_m: f64,
    pub sim_time_s: f64,
    pub threads: usize,
    pub pysph_wall_s: f64,
    pub ebweld_particles: u32,
    pub ebweld: Vec<EbweldRun>,
    /// of a separate start: making the simulation (particles, pipelines, first lists) (s)
    pub ebweld_setup_s: f64,
}

impl Comparison {
    pub fn table(&self) -> String {
        let rate = |wall: f64| self.sim_time_s / wall;
        let mut t = format!(
            "3D dam break (PySPH dam_break_3d geometry), dx = {} m, {} s simulated, {} threads for PySPH, {} particles in ebweld\n\
             {:<18} {:>10} {:>22} {:>8}\n\
             {:<18} {:>10.2} {:>22.3e}\n",
            self.dx_m,
            self.sim_time_s,
            self.threads,
            self.ebweld_particles,
            "",
            "wall (s)",
            "simulated s / wall s",
            "vs PySPH",
            "PySPH (EPEC)",
            self.pysph_wall_s,
            rate(self.pysph_wall_s),
        );
        for r in &self.ebweld {
            t += &format!(
                "{:<18} {:>10.2} {:>22.3e} {:>7.2}x   ({} flow steps, {} list rebuilds)\n",
                format!("ebweld ({})", r.integrator),
                r.wall_s,
                rate(r.wall_s),
                r.speedup,
                r.steps,
                r.rebuilds
            );
        }
        t += &format!(
            "ebweld's start alone (particles, pipelines, first lists) takes {:.2} s of each run\n",
            self.ebweld_setup_s
        );
        t
    }
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The peer's command, installed first if it is missing.
fn pysph() -> Result<PathBuf> {
    let exe = root().join("target/pysph-venv/bin/pysph");
    if !exe.exists() {
        let script = root().join("scripts/pysph_env.sh");
        let ok = Command::new("bash")
            .arg(&script)
            .status()
            .map_err(|e| Error::Other(format!("{}: {e}", script.display())))?
            .success();
        if !ok || !exe.exists() {
            return Err(Error::Other(format!(
                "PySPH could not be installed by {} (it needs python3 with venv and the network once)",
                script.display()
            )));
        }
    }
    Ok(exe)
}

/// One PySPH run of `dam_break_3d` to `end` seconds; its wall time (s).
fn run_pysph(exe: &PathBuf, dx: f64, end: f64, threads: usize, dir: &PathBuf) -> Result<f64> {
    let start = Instant::now();
    let out = Command::new(exe)
        .args(["run", "dam_break_3d", "--openmp", "--disable-output"])
        .args(["--dx", &dx.to_string(), "--tf", &end.to_string()])
        .arg("-d")
        .arg(dir)
        .env("OMP_NUM_THREADS", threads.to_string())
        .output()
        .map_err(|e| Error::Other(format!("{}: {e}", exe.display())))?;
    let wall = start.elapsed().as_secs_f64();
    if !out.status.success() {
        return Err(Error::Other(format!(
            "PySPH dam_break_3d failed: {}",
            String::from_utf8_lossy(&out.stderr)
        )));
    }
    Ok(wall)
}

/// Runs both for `end` seconds at spacing `dx` (PySPH's default 0.02 m) and compares them.
pub fn compare(gpu: &Gpu, dx: f64, end: f64, progress: &dyn Fn(&str)) -> Result<Comparison> {
    let exe = pysph()?;
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let scratch = std::env::temp_dir().join(format!("ebweld-vs-pysph-{}", std::process::id()));
    progress("PySPH warm-up (compiles its kernels once)");
    run_pysph(
        &exe,
        dx,
        end.min(1e-4),
        threads,
        &scratch.join("pysph-warmup"),
    )?;
    progress(&format!("PySPH dam_break_3d, dx = {dx} m, to t = {end} s"));
    let pysph_wall = run_pysph(&exe, dx, end, threads, &scratch.join("pysph"))?;
    // As PySPH's --disable-output: no pictures, no frames or checkpoints on the way (the
    // summary and the series at the end only).
    let text = crate::validation::dambreak3d::case_text(dx, end)
        + &format!(
            "\n[output]\nslices = false\ninterval = {end}\ncheckpoint_interval = {}\n\
             checkpoint_wall_minutes = 0.0\n",
            10.0 * end
        );
    let mut ebweld = Vec::new();
    let mut particles = 0;
    let mut setup = 0.0;
    for integrator in ["heun", "verlet"] {
        progress(&format!(
            "ebweld, the same case, integrator {integrator}, to t = {end} s"
        ));
        let t = crate::study::keys::apply_sets(
            text.clone(),
            &[format!("flow.integrator={integrator}")],
        )?;
        let case = crate::case::from_str(&t, "dam break 3D (vs PySPH)")?;
        if integrator == "heun" {
            // What the start costs, apart (a second start, not part of the timed run).
            let t = Instant::now();
            drop(crate::sim::Simulation::new(gpu, case.clone())?);
            setup = t.elapsed().as_secs_f64();
        }
        let opts = crate::sim::run::RunOptions {
            out: scratch.join(format!("ebweld-{integrator}")),
            resume: false,
            quiet: true,
            profile: false,
        };
        let start = Instant::now();
        let s = crate::sim::run::run(gpu, case, &opts)?;
        let wall = start.elapsed().as_secs_f64();
        particles = s.particles;
        ebweld.push(EbweldRun {
            integrator: integrator.into(),
            wall_s: wall,
            steps: s.steps,
            rebuilds: s.flow.as_ref().map_or(0, |f| f.neighbour_rebuilds),
            speedup: pysph_wall / wall,
        });
    }
    let _ = std::fs::remove_dir_all(&scratch);
    Ok(Comparison {
        dx_m: dx,
        sim_time_s: end,
        threads,
        pysph_wall_s: pysph_wall,
        ebweld_particles: particles,
        ebweld,
        ebweld_setup_s: setup,
    })
}
