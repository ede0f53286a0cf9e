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
thickness_m,gap_bridged_fraction,evaporated_mass_kg,evaporated_depth_m,transmitted_J,peak_temperature_K";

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
    cols.join(",")
}

fn header(keys: &[String]) -> String {
    format!("point,{},{CSV_HEADER_ANSWERS}", keys.join(","))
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
    // Fail on a bad key before the first run, not in the middle.
    let mut t = text.clone();
    for (k, v) in grid.keys.iter().zip(grid.point(0)) {
        t = keys::set(&t, k, v)?;
    }
    crate::case::from_str(&t, case_path)?;
    std::fs::create_dir_all(out).map_err(|e| io(out, e))?;
    let (k, n) = shard.unwrap_or((1, 1));
    let mine: Vec<usize> = (0..grid.len()).filter(|i| i % n == k - 1).collect();
    let mut rows = vec![header(&grid.keys)];
    let mut points = Vec::new();
    for (done, &i) in mine.iter().enumerate() {
        let v = grid.point(i);
        let label: Vec<String> = grid
            .keys
            .iter()
            .zip(&v)
            .map(|(k, v)| format!("{k} = {v}"))
            .collect();
        let p = run_point(
            gpu,
            &text,
            case_path,
            &grid.keys,
            &v,
            &out.join("runs").join(format!("point_{i:04}")),
        )?;
        progress(&format!(
            "point {}/{} ({}): penetration {:.3} mm{} in {:.1} s",
            done + 1,
            mine.len(),
            label.join(", "),
            p.weld.penetration_depth_m * 1e3,
            if p.weld.achieved { " (achieved)" } else { "" },
            p.wall_s
        ));
        rows.push(csv_row(i, &p));
        points.push((i, p));
    }
    let name = match shard {
        Some((k, n)) if n > 1 => format!("sweep_shard_{k}_of_{n}.csv"),
        _ => "sweep.csv".to_owned(),
    };
    let path = out.join(name);
    std::fs::write(&path, rows.join("\n") + "\n").map_err(|e| io(&path, e))?;
    if shard.is_none_or(|(_, n)| n == 1) {
        heatmap::draw(grid, &read_points(&path)?, &out.join("sweep.png"))?;
    }
    Ok(path)
}

pub fn read_points(path: &Path) -> Result<(String, Vec<Row>)> {
    let text = std::fs::read_to_string(path).map_err(|e| io(path, e))?;
    let mut lines = text.lines();
    let head = lines
        .next()
        .ok_or_else(|| Error::Other(format!("{}: empty", path.display())))?;
    let nkeys = head.split(',').count() - 1 - CSV_HEADER_ANSWERS.split(',').count();
    let mut rows = Vec::new();
    for l in lines.filter(|l| !l.trim().is_empty()) {
        let c: Vec<&str> = l.split(',').collect();
        let bad = || Error::Other(format!("{}: bad row {l:?}", path.display()));
        let num = |s: &str| s.parse::<f64>().map_err(|_| bad());
        rows.push(Row {
            index: c[0].parse().map_err(|_| bad())?,
            values: c[1..=nkeys].iter().map(|s| num(s)).collect::<Result<_>>()?,
            depth: num(c[1 + nkeys])?,
            thickness: num(c[5 + nkeys])?,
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
    std::fs::write(&path, text.join("\n") + "\n").map_err(|e| io(&path, e))?;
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
    Ok(path)
}
