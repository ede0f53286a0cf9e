//! The ebweld command line.

use clap::{Parser, Subcommand};
use ebweld::{case, estimate, gpu::Gpu, Error};
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "ebweld",
    version,
    about = "Electron beam welding simulated with SPH on the GPU"
)]
struct Cli {
    /// Pick the GPU adapter whose name contains this (also: EBWELD_ADAPTER)
    #[arg(long, global = true)]
    adapter: Option<String>,
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// List every GPU adapter wgpu can see
    Info {
        /// Print JSON instead of text
        #[arg(long)]
        json: bool,
    },
    /// Validate a case file and print what it resolves to, without running it
    Check { case: String },
    /// Run a case (without one: the built-in default weld)
    Run {
        /// The case file (TOML); see cases/README.md
        case: Option<String>,
        /// Directory for the outputs
        #[arg(long, default_value = "out")]
        out: String,
        /// No progress bar
        #[arg(long)]
        quiet: bool,
        /// Time every GPU kernel and print where the time went
        #[arg(long)]
        profile: bool,
        /// Override a numeric case key, KEY=VALUE, e.g. numerics.dx=0.00025 (repeatable)
        #[arg(long)]
        set: Vec<String>,
    },
    /// A process map: one run per grid point of the varied keys, as CSV and a heat map
    Sweep {
        /// The case file (not needed with --merge)
        case: Option<String>,
        /// KEY=LO:HI:N, e.g. beam.power=2000:8000:4 (repeat for more keys)
        #[arg(long)]
        vary: Vec<String>,
        /// Run only the K-th of N parts of the grid (1-based), e.g. for a cluster job array
        #[arg(long)]
        shard: Option<String>,
        /// Join the shard CSVs in these directories instead of running
        #[arg(long, num_args = 1..)]
        merge: Vec<String>,
        /// Override a numeric case key for every point, KEY=VALUE (repeatable)
        #[arg(long)]
        set: Vec<String>,
        /// Directory for the map and the runs' outputs
        #[arg(long, default_value = "sweep")]
        out: String,
    },
    /// Run a case at several particle spacings: every weld answer's order of convergence, its
    /// extrapolation to dx -> 0 and the estimated error of the finest level
    Converge {
        /// The case file (not needed with --merge)
        case: Option<String>,
        /// Spacings: dx, dx/R, dx/R^2, ... (with --target-error: at most this many)
        #[arg(long, default_value_t = 3)]
        levels: usize,
        /// Ratio R of one spacing to the next (2^(1/3): each level has twice the particles)
        #[arg(long, default_value_t = 2f64.powf(1.0 / 3.0))]
        ratio: f64,
        /// Stop at the coarsest level whose estimated relative error of the penetration depth
        /// is below this, and say which dx to use
        #[arg(long)]
        target_error: Option<f64>,
        /// Override a numeric case key for every level, KEY=VALUE (repeatable)
        #[arg(long)]
        set: Vec<String>,
        /// Run only the K-th of N parts of the levels (1-based)
        #[arg(long)]
        shard: Option<String>,
        /// Join the studies in these directories instead of running
        #[arg(long, num_args = 1..)]
        merge: Vec<String>,
        /// Directory for converge.json, .csv, .png and the levels' outputs
        #[arg(long, default_value = "converge")]
        out: String,
    },
    /// Find the value of one key that gives a target penetration depth
    Tune {
        case: String,
        /// Target penetration depth (m)
        #[arg(long)]
        target_depth: f64,
        /// KEY=LO:HI, e.g. beam.power=1000:10000
        #[arg(long)]
        vary: String,
        /// Stop when the depth is within this of the target (m); default 2% of the target
        #[arg(long)]
        tolerance: Option<f64>,
        /// Most runs
        #[arg(long, default_value_t = 12)]
        max_runs: usize,
        /// Override a numeric case key for every run, KEY=VALUE (repeatable)
        #[arg(long)]
        set: Vec<String>,
        #[arg(long, default_value = "tune")]
        out: String,
    },
    /// Benchmark the GPU kernels on this adapter
    Bench {
        /// Also write the numbers as JSON
        #[arg(long)]
        json: Option<String>,
        /// Particle counts (default: 1e5 and 1e6, and 1e7 where the adapter allows)
        #[arg(long, value_delimiter = ',')]
        sizes: Option<Vec<u64>>,
        /// Directory for the benchmark's plots
        #[arg(long, default_value = "bench")]
        out: String,
        /// Run only these parts: neighbours, heat, accuracy, flow (default: all)
        #[arg(long, value_delimiter = ',')]
        only: Option<Vec<String>>,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(e.exit_code() as u8)
        }
    }
}

fn run(cli: Cli) -> Result<(), Error> {
    match cli.command {
        Command::Info { json } => info(json),
        Command::Check { case } => check(&case),
        Command::Run {
            case,
            out,
            quiet,
            profile,
            set,
        } => run_case(cli.adapter.as_deref(), case, out, quiet, profile, &set),
        Command::Sweep {
            case,
            vary,
            shard,
            merge,
            set,
            out,
        } => sweep(cli.adapter.as_deref(), case, vary, shard, merge, &set, &out),
        Command::Converge {
            case,
            levels,
            ratio,
            target_error,
            set,
            shard,
            merge,
            out,
        } => converge(
            cli.adapter.as_deref(),
            case,
            ebweld::study::converge::Options {
                levels,
                ratio,
                target_error,
                sets: set,
                shard: shard
                    .as_deref()
                    .map(ebweld::study::sweep::parse_shard)
                    .transpose()?,
            },
            merge,
            &out,
        ),
        Command::Tune {
            case,
            target_depth,
            vary,
            tolerance,
            max_runs,
            set,
            out,
        } => tune(
            cli.adapter.as_deref(),
            &case,
            &set,
            target_depth,
            &vary,
            tolerance,
            max_runs,
            &out,
        ),
        Command::Bench {
            json,
            sizes,
            out,
            only,
        } => bench(cli.adapter.as_deref(), json, sizes, &out, only),
    }
}

fn info(json: bool) -> Result<(), Error> {
    let list = ebweld::gpu::context::list_adapters();
    if json {
        println!("{}", serde_json::to_string_pretty(&list).unwrap());
        return Ok(());
    }
    if list.is_empty() {
        return Err(Gpu::open(None).err().unwrap());
    }
    for (i, a) in list.iter().enumerate() {
        println!(
            "adapter {i}{}: {}",
            if i == 0 { " (default)" } else { "" },
            a.name
        );
        println!("  backend:                  {}", a.backend);
        println!("  device type:              {}", a.device_type);
        println!("  driver:                   {} {}", a.driver, a.driver_info);
        println!(
            "  max buffer size:          {} MiB",
            a.max_buffer_size >> 20
        );
        println!(
            "  max storage binding size: {} MiB",
            a.max_storage_buffer_binding_size >> 20
        );
        println!(
            "  workgroup size limits:    {:?}, {} invocations, {} per dimension, {} B shared",
            a.max_compute_workgroup_size,
            a.max_compute_invocations_per_workgroup,
            a.max_compute_workgroups_per_dimension,
            a.max_compute_workgroup_storage_size
        );
        println!(
            "  storage buffers / stage:  {}",
            a.max_storage_buffers_per_shader_stage
        );
        println!("  timestamp queries:        {}", a.timestamp_query);
    }
    Ok(())
}

fn check(path: &str) -> Result<(), Error> {
    let c = case::load(path)?;
    println!("{path}: valid");
    if let Some(t) = &c.spec.title {
        println!("  title: {t}");
    }
    let l = c.domain_length();
    println!(
        "  domain: {:.4} x {:.4} x {:.4} mm, periodic: {}",
        l[0] * 1e3,
        l[1] * 1e3,
        l[2] * 1e3,
        if c.spec.domain.periodic.is_empty() {
            "none".to_owned()
        } else {
            c.spec.domain.periodic.join(", ")
        }
    );
    println!(
        "  dx = {:.4} mm, h = {:.4} mm ({} x dx)",
        c.dx() * 1e3,
        c.h * 1e3,
        c.spec.numerics.h_over_dx
    );
    for b in &c.bodies {
        let mut extra = String::new();
        if let Some(t) = b.fixed_temperature {
            extra += &format!(", held at {t} K");
        }
        if b.rigid {
            extra += ", rigid";
        }
        println!(
            "  {}: {} particles ({} x {} x {}), {}, {} K{}",
            b.name,
            b.particles(),
            b.counts[0],
            b.counts[1],
            b.counts[2],
            c.materials[b.material].name,
            b.initial_temperature,
            extra
        );
        let dev = b
            .spacing
            .iter()
            .map(|s| (s / c.dx() - 1.0).abs())
            .fold(0.0, f64::max);
        if dev > 0.01 {
            println!(
                "    lattice spacing {:.4?} mm differs from dx by {:.1}% to fit the body",
                b.spacing.map(|s| s * 1e3),
                dev * 100.0
            );
        }
    }
    println!("  particles: {}", c.particles());
    println!(
        "  GPU memory estimate: {:.1} MiB",
        estimate::gpu_memory_bytes(&c) as f64 / (1u64 << 20) as f64
    );
    let p = &c.spec.physics;
    println!(
        "  physics: conduction {}, flow {}, gravity {}, vapour {:?}",
        p.conduction, p.flow, c.gravity, p.vapour
    );
    if p.conduction {
        let dt = estimate::heat_dt(&c);
        println!(
            "  heat step: {:.4e} s, {} steps to {} s",
            dt,
            (c.spec.numerics.end_time / dt).ceil(),
            c.spec.numerics.end_time
        );
    }
    if p.flow {
        let dt = estimate::flow_dt(&c);
        println!(
            "  flow step at rest: {:.4e} s (sound speed {:.3} m/s, Courant {}), ~{} steps",
            dt,
            estimate::sound_speed(&c),
            c.spec.numerics.courant,
            (c.spec.numerics.end_time / dt).ceil()
        );
    }
    if let Some(b) = c.beam() {
        println!(
            "  beam: {} W x {} absorbed, {} mm/s, spot radius {} mm, depth {} mm",
            b.power,
            b.efficiency,
            b.speed * 1e3,
            b.spot_radius * 1e3,
            b.depth * 1e3
        );
    }
    Ok(())
}

fn sweep(
    adapter: Option<&str>,
    case: Option<String>,
    vary: Vec<String>,
    shard: Option<String>,
    merge: Vec<String>,
    sets: &[String],
    out: &str,
) -> Result<(), Error> {
    use ebweld::study::sweep;
    let out = std::path::Path::new(out);
    if !merge.is_empty() {
        let path = sweep::merge(&merge, out)?;
        println!(
            "merged map: {} and {}",
            path.display(),
            out.join("sweep.png").display()
        );
        return Ok(());
    }
    let case =
        case.ok_or_else(|| Error::invalid("sweep", "give a case file, or --merge DIR..."))?;
    let grid = sweep::Grid::from_specs(&vary)?;
    let shard = shard.as_deref().map(sweep::parse_shard).transpose()?;
    let gpu = Gpu::open(adapter)?;
    eprintln!(
        "sweep of {case}: {} points over {}{}",
        grid.len(),
        grid.keys.join(", "),
        shard.map_or(String::new(), |(k, n)| format!(", shard {k} of {n}"))
    );
    let progress = |s: &str| eprintln!("{s}");
    let path = sweep::sweep(&gpu, &case, sets, &grid, shard, out, &progress)?;
    println!("map: {}", path.display());
    if shard.is_none_or(|(_, n)| n == 1) {
        println!("picture: {}", out.join("sweep.png").display());
    }
    Ok(())
}

fn converge(
    adapter: Option<&str>,
    case: Option<String>,
    opts: ebweld::study::converge::Options,
    merge: Vec<String>,
    out: &str,
) -> Result<(), Error> {
    use ebweld::study::converge;
    let out = std::path::Path::new(out);
    let study = if !merge.is_empty() {
        converge::merge(&merge, out)?
    } else {
        let case =
            case.ok_or_else(|| Error::invalid("converge", "give a case file, or --merge DIR..."))?;
        let gpu = Gpu::open(adapter)?;
        eprintln!(
            "convergence study of {case}: up to {} levels, spacing ratio {:.4}{}",
            opts.levels,
            opts.ratio,
            opts.target_error
                .map_or(String::new(), |e| format!(", target relative error {e}"))
        );
        let progress = |s: &str| eprintln!("{s}");
        converge::converge(&gpu, &case, &opts, out, &progress)?
    };
    print!("{}", study.table());
    if let Some(e) = study.extrapolated.get("penetration_depth_m") {
        println!(
            "penetration depth: {:.4} mm at the finest level, extrapolated {:.4} mm, estimated \
             error of the finest level {:.4} mm ({:.2}%), observed order {}",
            study
                .levels
                .last()
                .map_or(f64::NAN, |l| l.answers["penetration_depth_m"])
                * 1e3,
            e.value * 1e3,
            e.error * 1e3,
            e.relative_error * 100.0,
            e.order
                .map_or("- (not monotone or two levels)".to_owned(), |p| format!(
                    "{p:.2}"
                ))
        );
        if !e.asymptotic {
            println!(
                "penetration depth: the levels are not in the asymptotic range (the changes do \
                 not shrink as dx does): the extrapolation and its error are a rough bound; \
                 refine further (more --levels)"
            );
        }
    }
    if let Some(target) = opts.target_error {
        match study.recommended_dx_m {
            Some(dx) => println!(
                "target error {target}: met at dx = {:.4} mm; use that spacing",
                dx * 1e3
            ),
            None => println!(
                "target error {target}: not met within {} levels",
                study.levels.len()
            ),
        }
    }
    println!(
        "study: {}, {}, {}",
        out.join("converge.json").display(),
        out.join("converge.csv").display(),
        out.join("converge.png").display()
    );
    Ok(())
}

#[allow(clippy::too_many_arguments)]
fn tune(
    adapter: Option<&str>,
    case: &str,
    sets: &[String],
    target: f64,
    vary: &str,
    tolerance: Option<f64>,
    max_runs: usize,
    out: &str,
) -> Result<(), Error> {
    let tol = tolerance.unwrap_or(0.02 * target);
    let gpu = Gpu::open(adapter)?;
    let progress = |s: &str| eprintln!("{s}");
    let t = ebweld::study::tune::tune(
        &gpu,
        case,
        sets,
        vary,
        target,
        tol,
        max_runs,
        std::path::Path::new(out),
        &progress,
    )?;
    let key = vary.split('=').next().unwrap_or(vary);
    println!(
        "{}: {key} = {:.6} gives a penetration of {:.3} mm (target {:.3} +- {:.3} mm) after {} runs; runs in {}/tune.csv",
        if t.converged { "tuned" } else { "not converged" },
        t.value,
        t.depth * 1e3,
        target * 1e3,
        tol * 1e3,
        t.runs.len(),
        out
    );
    if t.converged {
        Ok(())
    } else {
        Err(Error::Other(
            "the target depth was not reached within the tolerance".into(),
        ))
    }
}

/// The built-in default weld, run when `ebweld run` is given no case.
const DEFAULT_CASE: &str = include_str!("../cases/iron_gap_ci.toml");

fn run_case(
    adapter: Option<&str>,
    path: Option<String>,
    out: String,
    quiet: bool,
    profile: bool,
    set: &[String],
) -> Result<(), Error> {
    let (mut text, file) = match &path {
        Some(p) => (
            std::fs::read_to_string(p).map_err(|e| Error::Io {
                path: p.clone(),
                source: e,
            })?,
            p.clone(),
        ),
        None => {
            eprintln!("no case given: running the built-in default weld (cases/iron_gap_ci.toml: the seed's joint gap closing, scaled)");
            (DEFAULT_CASE.to_owned(), "cases/iron_gap_ci.toml".to_owned())
        }
    };
    for kv in set {
        let (key, value) = ebweld::study::keys::parse_set(kv)?;
        text = ebweld::study::keys::set(&text, &key, value)?;
    }
    let c = case::from_str(&text, &file)?;
    let gpu = Gpu::open(adapter)?;
    if !quiet {
        eprintln!(
            "{}: {} particles on {}",
            c.file,
            c.particles(),
            gpu.describe()
        );
    }
    let opts = ebweld::sim::run::RunOptions {
        out: out.clone().into(),
        quiet,
        profile,
    };
    let summary = ebweld::sim::run::run(&gpu, c, &opts)?;
    print!(
        "{}",
        ebweld::sim::run::report(&summary, std::path::Path::new(&out))
    );
    Ok(())
}

fn bench(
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
    let sizes = sizes.unwrap_or_else(|| {
        let mut s = vec![100_000, 1_000_000];
        if gpu.info.device_type != wgpu::DeviceType::Cpu && gpu.limits.max_buffer_size >= 4 << 30 {
            s.push(10_000_000);
        }
        s
    });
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
        let text = serde_json::to_string_pretty(&report).unwrap();
        std::fs::write(&path, text).map_err(|e| Error::Io { path, source: e })?;
    }
    Ok(())
}
