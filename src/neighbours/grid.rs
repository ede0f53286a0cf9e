//! The uniform cell grid over the domain.

use crate::error::{Error, Result};

/// Cells of edge >= the search radius, so that every neighbour lies in the 27 cells around a
/// particle's own (periodic images included).
#[derive(Debug, Clone)]
pub struct Grid {
    pub dims: [u32; 3],
    pub periodic: [bool; 3],
    /// domain edge lengths (m)
    pub length: [f64; 3],
    /// neighbour search radius (m): the kernel support 2h plus any skin
    pub radius: f64,
}

impl Grid {
    pub fn new(length: [f64; 3], periodic: [bool; 3], radius: f64) -> Result<Grid> {
        let mut dims = [1u32; 3];
        for a in 0..3 {
            let n = (length[a] / radius).floor();
            if periodic[a] && n < 1.0 {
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
            dims[a] = n.clamp(1.0, 4096.0) as u32;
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
