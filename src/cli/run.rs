//! `ebweld run` (a case, or the built-in default weld) and `ebweld bench`.

use ebweld::{case, gpu::Gpu, Error};

/// The built-in default weld, run when `ebweld run` is given no case.
const DEFAULT_CASE: &str = include_str!("../../cases/iron_gap_ci.toml");

/// The switches of `ebweld run`.
pub struct RunFlags {
    pub quiet: bool,
    pub profile: bool,
    pub resume: bool,
}

pub fn run_case(
    adapter: Option<&str>,
    path: Option<String>,
    out: String,
    flags: RunFlags,
    set: &[String],
) -> Result<(), Error> {
    let RunFlags {
        quiet,
        profile,
        resume,
    } = flags;
    let (text, file) = match &path {
        Some(p) => (ebweld::case::read_text(p)?, p.clone()),
        None => {
            eprintln!("no case given: running the built-in default weld (cases/iron_gap_ci.toml: the seed's joint gap closing, scaled)");
            (DEFAULT_CASE.to_owned(), "cases/iron_gap_ci.toml".to_owned())
        }
    };
    let text = ebweld::study::keys::apply_sets(text, set)?;
    let c = case::from_str(&text, &file)?;
    let gpu = Gpu::open(adapter)?;
    if !quiet {
        eprintln!(
            "{}: {} particles on {}",
            c.file,
            c.particles(),
            gpu.describe()
        );
        if gpu.lowered {
            eprintln!("device limits: {}", gpu.describe_limits());
        }
    }
    if let Some(w) = c.narrow_cone_warning() {
        eprintln!("warning: {w}");
    }
    let opts = ebweld::sim::run::RunOptions {
        out: out.clone().into(),
        resume,
        quiet,
        profile,
    };
    let summary = ebweld::sim::run::run(&gpu, c, &opts)?;
    print!(
        "{}",
        ebweld::sim::summary::report(&summary, std::path::Path::new(&out))
    );
    Ok(())
}

/// `bench --vs-pysph`: the peer and ebweld on PySPH's 3D dam break, whole runs back to back.
pub fn bench_vs_pysph(
    adapter: Option<&str>,
    dx: f64,
    time: f64,
    json: Option<String>,
) -> Result<(), Error> {
    if !(dx > 0.0 && time > 0.0) {
        return Err(Error::invalid("--dx, --time", "must be > 0"));
    }
    let gpu = Gpu::open(adapter)?;
    println!("adapter: {}", gpu.describe());
    let progress = |s: &str| eprintln!("bench: {s}");
    let c = ebweld::bench::vs_pysph::compare(&gpu, dx, time, &progress)?;
    print!("{}", c.table());
    if let Some(path) = json {
        let text = serde_json::to_string_pretty(&c).map_err(|e| Error::Other(e.to_string()))?;
        ebweld::output::write_atomic(std::path::Path::new(&path), text.as_bytes())?;
    }
    Ok(())
}

pub fn bench(
    adapter: Option<&str>,
    json: Option<String>,
    sizes: Option<Vec<u64>>,
    out: &str,
    only: Option<Vec<String>>,
) -> Result<(), Error> {
    let parts = ["neighbours", "heat", "accuracy", "flow"];
    if let Some(o) = &only {
        if let Some(bad) = o.iter().find(|p| !parts.contains(&p.as_str())) {
            return Err(Error::invalid(
                "--only",
                format!("unknown part {bad:?}; parts are {}", parts.join(", ")),
            ));
        }
    }
    let wants = |p: &str| only.as_ref().is_none_or(|o| o.iter().any(|x| x == p));
    let gpu = Gpu::open(adapter)?;
    let most = ebweld::estimate::most_particles(&gpu.limits);
    let sizes = match sizes {
        Some(s) => {
            if let Some(n) = s.iter().find(|&&n| n > most) {
                return Err(Error::invalid(
                    "--sizes",
                    format!(
                        "{n} particles: {} binds per-particle arrays of at most {most} particles",
                        gpu.info.name
                    ),
                ));
            }
            s
        }
        None => {
            let mut s = vec![100_000, 1_000_000];
            if gpu.info.device_type != wgpu::DeviceType::Cpu
                && gpu.limits.max_buffer_size >= 4 << 30
                && most >= 10_000_000
            {
                s.push(10_000_000);
            }
            s
        }
    };
    let mut report = ebweld::bench::Report {
        adapter: gpu.describe(),
        rows: Vec::new(),
        heat_accuracy: Vec::new(),
    };
    let progress = |s: &str| eprintln!("bench: {s}");
    let software = gpu.info.device_type == wgpu::DeviceType::Cpu;
    if wants("neighbours") {
        ebweld::bench::neighbours(&gpu, &sizes, &mut report, &progress);
        // The neighbour table first: it is the quick part.
        print!("{}", report.table());
    }
    let first = report.rows.len();
    if wants("heat") {
        ebweld::bench::heat_iterations(&gpu, &sizes, &mut report, &progress)?;
    }
    let mut kernel_tables = String::new();
    if wants("flow") {
        // The 3D dam break at PySPH's spacing, and at about a million particles.
        let steps = if software { 10 } else { 100 };
        kernel_tables += &ebweld::bench::flow_step(&gpu, 0.02, steps, &mut report, &progress)?;
        let big = if software { 3 } else { 50 };
        kernel_tables += &ebweld::bench::flow_step(&gpu, 0.0103, big, &mut report, &progress)?;
        // Each size past two million: the dam break at about that many particles.
        for &n in sizes.iter().filter(|&&n| n > 2_000_000) {
            let dx = ebweld::bench::dam_break_dx_for(n)?;
            kernel_tables += &ebweld::bench::flow_step(&gpu, dx, big, &mut report, &progress)?;
        }
        // The flow step's scaling on a case whose mix does not change with its size: the
        // periodic liquid block at every size, each over as many steps, so that each counts
        // the same list rebuilds (its steps are the same at every size).
        for &n in &sizes {
            kernel_tables +=
                &ebweld::bench::flow_step_block(&gpu, n, steps, &mut report, &progress)?;
        }
    }
    if report.rows.len() > first {
        let rest = ebweld::bench::Report {
            adapter: report.adapter.clone(),
            rows: report.rows[first..].to_vec(),
            heat_accuracy: Vec::new(),
        };
        print!("{}", rest.table());
    }
    print!("{kernel_tables}");
    print!("{}", report.scaling_table());
    if wants("accuracy") {
        let resolutions: &[u32] = if software {
            &[5, 10, 20]
        } else {
            &[5, 10, 20, 40]
        };
        report.heat_accuracy =
            ebweld::bench::heat_accuracy(&gpu, resolutions, &[0.5, 2.0, 8.0], &progress)?;
        print!("{}", ebweld::bench::accuracy_table(&report.heat_accuracy));
        std::fs::create_dir_all(out).map_err(|e| Error::Io {
            path: out.to_owned(),
            source: e,
        })?;
        let plot = std::path::Path::new(out).join("heat_speed_error.png");
        ebweld::bench::accuracy_plot(&report.heat_accuracy, &plot)?;
        println!("plot: {}", plot.display());
    }
    if let Some(path) = json {
        let mut value = serde_json::to_value(&report).unwrap();
        value["scaling"] = serde_json::to_value(report.scaling()).unwrap();
        let text = serde_json::to_string_pretty(&value).unwrap();
        ebweld::output::write_atomic(std::path::Path::new(&path), text.as_bytes())?;
    }
    Ok(())
}
