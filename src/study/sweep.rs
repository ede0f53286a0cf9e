//! `ebweld sweep`: a process map, one run per grid point, written as CSV and a heat map of the
//! penetration depth. `--shard K/N` runs every N-th point from the K-th, so a job array
//! (one job per shard) splits the map over machines; `--merge` joins the shards' CSVs.

pub use super::grid::{Grid, Row};
use super::{heatmap, keys, run_point, Point};
use crate::error::{Error, Result};
use crate::gpu::Gpu;
use std::path::{Path, PathBuf};

/// "K/N" with 1 <= K <= N.
pub fn parse_shard(s: &str) -> Result<(usize, usize)> {
    let bad = || Error::invalid("--shard", format!("{s:?}: expected K/N with 1 <= K <= N"));
    let (k, n) = s.split_once('/').ok_or_else(bad)?;
    let (k, n): (usize, usize) = (
        k.trim().parse().map_err(|_| bad())?,
        n.trim().parse().map_err(|_| bad())?,
    );
    if k == 0 || n == 0 || k > n {
        return Err(bad());
    }
    Ok((k, n))
}

pub const CSV_HEADER_ANSWERS: &str = "penetration_depth_m,width_m,fusion_area_m2,achieved,\
thickness_m,gap_bridged_fraction,evaporated_mass_kg,evaporated_depth_m,transmitted_J,peak_temperature_K,\
top_underfill_m,top_reinforcement_m,bead_top_width_m,root_sag_m";

fn csv_row(index: usize, p: &Point) -> String {
    let w = &p.weld;
    let mut cols = vec![index.to_string()];
    cols.extend(p.values.iter().map(|v| format!("{v:e}")));
    cols.extend([
        format!("{:.6e}", w.penetration_depth_m),
        format!("{:.6e}", w.width_m),
        format!("{:.6e}", w.fusion_area_m2),
        w.achieved.to_string(),
        format!("{:.6e}", w.thickness_m),
        w.gap_bridged_fraction
            .map_or(String::new(), |g| format!("{g:.4}")),
        format!("{:.6e}", w.evaporated_mass_kg),
        format!("{:.6e}", w.evaporated_depth_m),
        format!("{:.6e}", w.transmitted_j),
        format!("{:.1}", p.peak_temperature),
    ]);
    cols.extend(crate::weld::bead::csv_columns(w.bead.as_ref()));
    cols.join(",")
}

/// The columns after the answers: 0 and nothing for a point that ran, else the exit status its
/// error gives and the error.
pub const CSV_HEADER_STATUS: &str = "exit_status,error";

fn header(keys: &[String]) -> String {
    format!(
        "point,{},{CSV_HEADER_ANSWERS},{CSV_HEADER_STATUS}",
        keys.join(",")
    )
}

/// A point that failed: its values, empty answers, the exit status and the error on one line.
fn failed_row(index: usize, values: &[f64], e: &Error) -> String {
    let mut cols = vec![index.to_string()];
    cols.extend(values.iter().map(|v| format!("{v:e}")));
    cols.extend(CSV_HEADER_ANSWERS.split(',').map(|_| String::new()));
    cols.push(e.exit_code().to_string());
    cols.push(e.to_string().replace([',', '\n', '\r'], ";"));
    cols.join(",")
}

/// Rows of an earlier run of the same sweep (same columns) that finished, by point index.
fn finished_rows(path: &Path, head: &str) -> Vec<Row> {
    match read_points(path) {
        Ok((h, rows)) if h == head => rows.into_iter().filter(|r| r.status == 0).collect(),
        _ => Vec::new(),
    }
}

/// The CSV lines as a file, written atomically.
fn write_rows(path: &Path, rows: &[String]) -> Result<()> {
    crate::output::write_atomic(path, (rows.join("\n") + "\n").as_bytes())
}

fn io(path: &Path, e: std::io::Error) -> Error {
    Error::Io {
        path: path.display().to_string(),
        source: e,
    }
}

/// Runs the points of `shard` (all when None) and writes the CSV (and, unsharded, the map).
#[allow(clippy::too_many_arguments)]
pub fn sweep(
    gpu: &Gpu,
    case_path: &str,
    sets: &[String],
    grid: &Grid,
    shard: Option<(usize, usize)>,
    out: &Path,
    progress: &dyn Fn(&str),
) -> Result<PathBuf> {
    let text = super::case_text(case_path, sets)?;
    // Fail on a bad case or a bad key before the first run, not in the middle; a point whose
    // values the case refuses is recorded as failed and the map goes on.
    crate::case::from_str(&text, case_path)?;
    let mut t = text.clone();
    for (k, v) in grid.keys.iter().zip(grid.point(0)) {
        t = keys::set(&t, k, v)?;
    }
    std::fs::create_dir_all(out).map_err(|e| io(out, e))?;
    let (k, n) = shard.unwrap_or((1, 1));
    let mine: Vec<usize> = (0..grid.len()).filter(|i| i % n == k - 1).collect();
    let name = match shard {
        Some((k, n)) if n > 1 => format!("sweep_shard_{k}_of_{n}.csv"),
        _ => "sweep.csv".to_owned(),
    };
    let path = out.join(name);
    let head = header(&grid.keys);
    // A re-run of the same command keeps the points that finished.
    let before = finished_rows(&path, &head);
    let mut rows = vec![head];
    let mut failed = 0;
    for (done, &i) in mine.iter().enumerate() {
        let v = grid.point(i);
        if let Some(r) = before.iter().find(|r| r.is_point(i, &v)) {
            progress(&format!(
                "point {}/{}: finished before, kept",
                done + 1,
                mine.len()
            ));
            rows.push(r.line.clone());
            continue;
        }
        let tag = format!("point {}/{}", done + 1, mine.len());
        let (row, bad) = point_row(gpu, &text, case_path, grid, i, &v, out, &tag, progress);
        failed += bad as usize;
        rows.push(row);
        write_rows(&path, &rows)?;
    }
    // Also when every point was kept from before.
    write_rows(&path, &rows)?;
    if shard.is_none_or(|(_, n)| n == 1) {
        heatmap::draw(grid, &read_points(&path)?, &out.join("sweep.png"))?;
        page(out, &path)?;
    }
    if failed > 0 {
        progress(&format!(
            "{failed} of {} points failed: their rows in {} say why",
            mine.len(),
            path.display()
        ));
    }
    Ok(path)
}

/// Runs point `i` of the grid: its csv row and whether it failed (a failed point is recorded
/// with its reason, and the map goes on).
#[allow(clippy::too_many_arguments)]
fn point_row(
    gpu: &Gpu,
    text: &str,
    case_path: &str,
    grid: &Grid,
    i: usize,
    v: &[f64],
    out: &Path,
    tag: &str,
    progress: &dyn Fn(&str),
) -> (String, bool) {
    let label: Vec<String> = grid
        .keys
        .iter()
        .zip(v)
        .map(|(k, v)| format!("{k} = {v}"))
        .collect();
    let dir = out.join("runs").join(format!("point_{i:04}"));
    match run_point(gpu, text, case_path, &grid.keys, v, &dir) {
        Ok(p) => {
            progress(&format!(
                "{tag} ({}): penetration {:.3} mm{} in {:.1} s",
                label.join(", "),
                p.weld.penetration_depth_m * 1e3,
                if p.weld.achieved { " (achieved)" } else { "" },
                p.wall_s
            ));
            (csv_row(i, &p) + ",0,", false)
        }
        Err(e) => {
            progress(&format!(
                "{tag} ({}): failed (exit {}): {e}",
                label.join(", "),
                e.exit_code()
            ));
            (failed_row(i, v, &e), true)
        }
    }
}

pub fn read_points(path: &Path) -> Result<(String, Vec<Row>)> {
    let text = std::fs::read_to_string(path).map_err(|e| io(path, e))?;
    let mut lines = text.lines();
    let head = lines
        .next()
        .ok_or_else(|| Error::Other(format!("{}: empty", path.display())))?;
    let fixed = 1 + CSV_HEADER_ANSWERS.split(',').count() + CSV_HEADER_STATUS.split(',').count();
    let nkeys = head.split(',').count().checked_sub(fixed).ok_or_else(|| {
        Error::Other(format!(
            "{}: not a sweep CSV (columns: {head})",
            path.display()
        ))
    })?;
    let mut rows = Vec::new();
    for l in lines.filter(|l| !l.trim().is_empty()) {
        let c: Vec<&str> = l.split(',').collect();
        let bad = || Error::Other(format!("{}: bad row {l:?}", path.display()));
        if c.len() < fixed + nkeys {
            return Err(bad());
        }
        let num = |s: &str| s.parse::<f64>().map_err(|_| bad());
        let status: i32 = c[fixed + nkeys - 2].parse().map_err(|_| bad())?;
        // A failed point has no answers.
        let answer = |s: &str| if status == 0 { num(s) } else { Ok(f64::NAN) };
        rows.push(Row {
            index: c[0].parse().map_err(|_| bad())?,
            values: c[1..=nkeys].iter().map(|s| num(s)).collect::<Result<_>>()?,
            depth: answer(c[1 + nkeys])?,
            thickness: answer(c[5 + nkeys])?,
            status,
            line: l.to_owned(),
        });
    }
    Ok((head.to_owned(), rows))
}

/// Joins the shard CSVs found in `dirs` into `out`/sweep.csv and its map.
pub fn merge(dirs: &[String], out: &Path) -> Result<PathBuf> {
    let mut head: Option<String> = None;
    let mut rows: Vec<Row> = Vec::new();
    for d in dirs {
        let entries = std::fs::read_dir(d).map_err(|e| io(Path::new(d), e))?;
        for e in entries {
            let p = e.map_err(|e| io(Path::new(d), e))?.path();
            let name = p.file_name().unwrap().to_string_lossy().to_string();
            if !(name.starts_with("sweep_shard_") && name.ends_with(".csv")) {
                continue;
            }
            let (h, r) = read_points(&p)?;
            if head.as_ref().is_some_and(|x| *x != h) {
                return Err(Error::Other(format!(
                    "{}: its columns differ from the other shards'",
                    p.display()
                )));
            }
            head = Some(h);
            rows.extend(r);
        }
    }
    let head =
        head.ok_or_else(|| Error::Other("no sweep_shard_*.csv in the given directories".into()))?;
    rows.sort_by_key(|r| r.index);
    rows.dedup_by_key(|r| r.index);
    for (k, r) in rows.iter().enumerate() {
        if r.index != k {
            return Err(Error::Other(format!(
                "point {k} is missing from the shards"
            )));
        }
    }
    std::fs::create_dir_all(out).map_err(|e| io(out, e))?;
    let path = out.join("sweep.csv");
    let text: Vec<String> = std::iter::once(head.clone())
        .chain(rows.iter().map(|r| r.line.clone()))
        .collect();
    write_rows(&path, &text)?;
    // The grid's values, recovered from the rows.
    let keys: Vec<String> = head
        .split(',')
        .skip(1)
        .take(rows[0].values.len())
        .map(str::to_owned)
        .collect();
    let values = (0..keys.len())
        .map(|k| {
            let mut v: Vec<f64> = rows.iter().map(|r| r.values[k]).collect();
            v.sort_by(f64::total_cmp);
            v.dedup();
            v
        })
        .collect();
    let grid = Grid { keys, values };
    heatmap::draw(&grid, &read_points(&path)?, &out.join("sweep.png"))?;
    page(out, &path)?;
    Ok(path)
}

/// `out`/report.html: the process map and the table of points.
fn page(out: &Path, csv: &Path) -> Result<()> {
    let mut r = crate::output::report::Report::new("ebweld sweep: process map");
    r.picture(&out.join("sweep.png"), "process map")?;
    let text = std::fs::read_to_string(csv).map_err(|e| Error::Io {
        path: csv.display().to_string(),
        source: e,
    })?;
    let rows: Vec<Vec<String>> = text
        .lines()
        .map(|l| l.split(',').map(str::to_owned).collect())
        .collect();
    r.heading("Points");
    r.table(&rows);
    r.write(&out.join("report.html"))
}
