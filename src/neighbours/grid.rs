//! The uniform cell grid over the domain.

use crate::error::{Error, Result};

/// Cells a search radius spans along each axis. Cells of edge >= radius / REACH put every
/// neighbour within REACH cells of a particle's own on each axis. With one cell a radius (REACH
/// 1, 27 cells, a cube 3 radii wide) a search loads 6.4 times as many candidates as its sphere
/// holds; with two (125 cells of half the edge, 2.5 radii wide) 3.7 times. Lavapipe pays per
/// candidate loaded; the extra rows cost two loads each.
pub const REACH: u32 = 2;

/// The uniform cell grid: cells of edge >= the search radius / `reach`, so that every neighbour
/// lies within `reach` cells on each axis of a particle's own (periodic images included).
#[derive(Debug, Clone)]
pub struct Grid {
    pub dims: [u32; 3],
    pub periodic: [bool; 3],
    /// domain edge lengths (m)
    pub length: [f64; 3],
    /// neighbour search radius (m): the kernel support 2h plus any skin
    pub radius: f64,
    /// cells scanned on each side of a particle's own along each axis
    pub reach: u32,
}

/// Cells along each axis for a domain and search radius, before the limits of `Grid::new`.
pub fn cell_dims(length: [f64; 3], radius: f64) -> [u64; 3] {
    length.map(|l| ((l * REACH as f64 / radius).floor().max(1.0) as u64).min(MAX_CELLS_PER_AXIS))
}

const MAX_CELLS_PER_AXIS: u64 = 4096;

impl Grid {
    pub fn new(length: [f64; 3], periodic: [bool; 3], radius: f64) -> Result<Grid> {
        let counts = cell_dims(length, radius);
        let mut dims = [1u32; 3];
        for a in 0..3 {
            if periodic[a] && length[a] < radius {
                return Err(Error::Invalid {
                    key: "domain.periodic".into(),
                    reason: format!(
                        "the domain is {:.4e} m long along periodic axis {}, less than the \
                         neighbour search radius {:.4e} m",
                        length[a],
                        ["x", "y", "z"][a],
                        radius
                    ),
                    line: None,
                });
            }
            // A periodic axis then has at least REACH cells, so that the cells within
            // REACH of any cell wrap at most once: no cell is scanned twice as one image.
            dims[a] = counts[a] as u32;
        }
        let cells = dims.iter().map(|&d| d as u64).product::<u64>();
        if cells > 1 << 28 {
            return Err(Error::Invalid {
                key: "domain".into(),
                reason: format!("{cells} neighbour cells: the domain is too large for dx"),
                line: None,
            });
        }
        Ok(Grid {
            dims,
            periodic,
            length,
            radius,
            reach: REACH,
        })
    }

    pub fn cells(&self) -> u32 {
        self.dims.iter().product()
    }

    /// Edge of one cell along each axis (m).
    pub fn cell_size(&self) -> [f64; 3] {
        [0, 1, 2].map(|a| self.length[a] / self.dims[a] as f64)
    }
}
