//! `ebweld sweep`, `converge` and `tune`: studies over a case.

use ebweld::{gpu::Gpu, Error};

pub fn sweep(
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

pub fn converge(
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
    if let Some(w) = study.narrow_cone_warning() {
        println!("warning: {w}");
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
pub fn tune(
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
