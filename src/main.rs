//! The ebweld command line.

use clap::{Parser, Subcommand};
use ebweld::Error;
use std::process::ExitCode;

mod cli;
use cli::{inspect::*, run::*, studies::*};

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
    Check {
        case: String,
        /// Override a case key, KEY=VALUE (a number or a word), as `run --set` does (repeatable)
        #[arg(long)]
        set: Vec<String>,
    },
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
        /// Override a case key, KEY=VALUE: a number (numerics.dx=0.00025) or a word (beam.void=wall) (repeatable)
        #[arg(long)]
        set: Vec<String>,
        /// Continue from the newest valid checkpoint in the output directory (the same case
        /// and --set values)
        #[arg(long)]
        resume: bool,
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
        /// Override a case key (a number or a word) for every point, KEY=VALUE (repeatable)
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
        /// Override a case key (a number or a word) for every level, KEY=VALUE (repeatable)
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
        /// Override a case key (a number or a word) for every run, KEY=VALUE (repeatable)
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
        /// Instead: PySPH's dam_break_3d and ebweld's same case as whole runs, back to back
        /// (PySPH is installed into target/pysph-venv by scripts/pysph_env.sh when missing)
        #[arg(long)]
        vs_pysph: bool,
        /// --vs-pysph: the particle spacing (m)
        #[arg(long, default_value_t = 0.02)]
        dx: f64,
        /// --vs-pysph: the simulated time (s)
        #[arg(long, default_value_t = 0.01)]
        time: f64,
    },
}

fn main() -> ExitCode {
    // Output into a closed pipe (`ebweld check CASE | head`) ends the program quietly, as
    // other command-line tools do, instead of panicking in println!.
    #[cfg(unix)]
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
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
        Command::Check { case, set } => check(&case, &set),
        Command::Run {
            case,
            out,
            quiet,
            profile,
            set,
            resume,
        } => run_case(
            cli.adapter.as_deref(),
            case,
            out,
            RunFlags {
                quiet,
                profile,
                resume,
            },
            &set,
        ),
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
            vs_pysph: true,
            dx,
            time,
            json,
            ..
        } => cli::run::bench_vs_pysph(cli.adapter.as_deref(), dx, time, json),
        Command::Bench {
            json,
            sizes,
            out,
            only,
            ..
        } => bench(cli.adapter.as_deref(), json, sizes, &out, only),
    }
}
