//! The `[beam]` table of a case file: the seed's moving cone, what it does where its metal has
//! evaporated, and the band along its path that `refine` refines (part of `spec`, which
//! re-exports it).

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Beam {
    /// beam power (W)
    pub power: f64,
    /// absorbed fraction of the power (0, 1]
    #[serde(default = "one")]
    pub efficiency: f64,
    /// travel speed along +x (m/s)
    pub speed: f64,
    /// spot radius R at the surface (m)
    pub spot_radius: f64,
    /// absorption depth L: the cone's apex lies L below the surface (m)
    pub depth: f64,
    /// (x, y) of the beam axis at t = 0 (m)
    pub start: [f64; 2],
    /// the beam switches off when its axis passes this x (m)
    #[serde(default)]
    pub stop_x: Option<f64>,
    /// the beam switches off at this time (s)
    #[serde(default)]
    pub stop_time: Option<f64>,
    /// z of the surface the cone hangs from (m); default: the top of the highest body
    #[serde(default)]
    pub surface_z: Option<f64>,
    /// what the beam does where the metal in its cone has evaporated
    #[serde(default = "default_void")]
    pub void: BeamVoid,
    /// levels of refinement of the metal along the beam's path (0 to MAX_REFINE; conduction
    /// only): each box body that the band |y - start.y| < refine_half_width crosses is cut
    /// along its own lattice lines, and the part in the band refined (as `[[body]] refine`)
    #[serde(default)]
    pub refine: u32,
    /// half the width of the refined band (m); default: two spot radii. Its edges move out to
    /// the nearest lattice lines of each body.
    #[serde(default)]
    pub refine_half_width: Option<f64>,
}

impl Beam {
    /// Half the width of the band `refine` refines (m).
    pub fn refine_half_width(&self) -> f64 {
        self.refine_half_width.unwrap_or(2.0 * self.spot_radius)
    }
}

/// Where metal in the cone has evaporated, its share of the power goes to the metal left in the
/// cone (`share`), passes through the void (`transmit`, booked as transmitted) or goes to the
/// metal around the cavity it left, within a kernel's reach (`wall`, the default;
/// beam_wall.wgsl).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum BeamVoid {
    Share,
    Transmit,
    Wall,
}

impl BeamVoid {
    /// The key's value as a case writes it.
    pub fn name(self) -> &'static str {
        match self {
            BeamVoid::Share => "share",
            BeamVoid::Transmit => "transmit",
            BeamVoid::Wall => "wall",
        }
    }
}

/// "wall" since 2026-12-24 (docs/model.md, "Beam in a void": on the no-gap CI study every
/// answer is monotone under it, not under "share", and no power is lost as under "transmit").
fn default_void() -> BeamVoid {
    BeamVoid::Wall
}

fn one() -> f64 {
    1.0
}
