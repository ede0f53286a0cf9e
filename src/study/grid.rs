//! The grid of a sweep (its varied keys and values) and the rows of its CSV: what the sweep
//! writes and the heat map draws, shared by both.

use super::keys;
use crate::error::{Error, Result};

/// The varied keys and their values.
#[derive(Debug, Clone)]
pub struct Grid {
    pub keys: Vec<String>,
    pub values: Vec<Vec<f64>>,
}

impl Grid {
    pub fn from_specs(specs: &[String]) -> Result<Grid> {
        if specs.is_empty() {
            return Err(Error::invalid("--vary", "give at least one KEY=LO:HI:N"));
        }
        let mut g = Grid {
            keys: Vec::new(),
            values: Vec::new(),
        };
        for s in specs {
            let (k, lo, hi, n) = keys::parse_vary(s, true)?;
            g.keys.push(k);
            g.values.push(
                (0..n)
                    .map(|i| {
                        if n == 1 {
                            lo
                        } else {
                            lo + (hi - lo) * i as f64 / (n - 1) as f64
                        }
                    })
                    .collect(),
            );
        }
        Ok(g)
    }

    pub fn len(&self) -> usize {
        self.values.iter().map(Vec::len).product()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Values of point `index` (the first key varies slowest).
    pub fn point(&self, mut index: usize) -> Vec<f64> {
        let mut v = vec![0.0; self.keys.len()];
        for k in (0..self.keys.len()).rev() {
            let n = self.values[k].len();
            v[k] = self.values[k][index % n];
            index /= n;
        }
        v
    }
}

/// Rows of a sweep CSV: (point index, varied values, depth, achieved, thickness, the line).
pub struct Row {
    pub index: usize,
    pub values: Vec<f64>,
    pub depth: f64,
    pub thickness: f64,
    /// 0: the point ran; else the exit status of its error
    pub status: i32,
    pub line: String,
}

impl Row {
    /// Whether this row is point `index` at `values` (a re-run of the same grid keeps it).
    pub fn is_point(&self, index: usize, values: &[f64]) -> bool {
        self.index == index
            && self.values.len() == values.len()
            && self
                .values
                .iter()
                .zip(values)
                .all(|(a, b)| (a - b).abs() <= 1e-9 * b.abs())
    }
}
