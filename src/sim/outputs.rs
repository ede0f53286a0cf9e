//! What a run writes at every output: a row of series.csv, the PNG slices, VTK particles.

use super::{Simulation, Snapshot};
use crate::error::{Error, Result};
use crate::gpu::Gpu;
use crate::output::pictures::{self, Caption};
use crate::output::slices::{Plane, View};
use crate::output::vtk;
use std::path::{Path, PathBuf};

fn io_err(path: &Path, e: std::io::Error) -> Error {
    Error::Io {
        path: path.display().to_string(),
        source: e,
    }
}

/// The melt pool now: extents of the particles that are liquid (m).
#[derive(Debug, Clone, Copy, Default, serde::Serialize, serde::Deserialize)]
pub struct MeltPool {
    pub depth: f64,
    pub width: f64,
    pub length: f64,
    pub particles: u64,
}

pub fn melt_pool(sim: &Simulation, s: &Snapshot) -> MeltPool {
    let top = crate::weld::metrics::surface(&sim.case);
    let dx = sim.case.dx();
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    let mut n = 0;
    for i in 0..s.len() {
        if !s.removed(i) && s.mobile(i) && s.liquid_fraction[i] >= 0.5 {
            n += 1;
            for a in 0..3 {
                lo[a] = lo[a].min(s.pos[i][a]);
                hi[a] = hi[a].max(s.pos[i][a]);
            }
        }
    }
    if n == 0 {
        return MeltPool::default();
    }
    MeltPool {
        depth: (top - lo[2] + 0.5 * dx).max(0.0),
        width: hi[1] - lo[1] + dx,
        length: hi[0] - lo[0] + dx,
        particles: n,
    }
}

/// The largest speed of a moving particle present (m/s; 0 where nothing moves).
pub fn max_speed(s: &Snapshot) -> f64 {
    (0..s.len())
        .filter(|&i| !s.removed(i) && s.mobile(i))
        .map(|i| {
            let v = s.velocity[i];
            (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
        })
        .fold(0.0, f64::max)
}

/// One row of series.csv.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct SeriesRow {
    pub time: f64,
    pub beam_x: f64,
    pub max_temperature: f64,
    pub pool: MeltPool,
    pub absorbed: f64,
    pub stored: f64,
    pub dt: f64,
    pub iterations: u32,
    /// the largest speed of a moving particle now (m/s)
    #[serde(default)]
    pub max_speed: f64,
}

pub const SERIES_HEADER: &str = "time_s,beam_x_m,max_temperature_K,melt_depth_m,melt_width_m,\
melt_length_m,liquid_particles,absorbed_J,stored_J,dt_s,heat_iterations,max_speed_m_s";

impl SeriesRow {
    pub fn csv(&self) -> String {
        format!(
            "{:.9e},{:.9e},{:.6e},{:.6e},{:.6e},{:.6e},{},{:.9e},{:.9e},{:.6e},{},{:.6e}",
            self.time,
            self.beam_x,
            self.max_temperature,
            self.pool.depth,
            self.pool.width,
            self.pool.length,
            self.pool.particles,
            self.absorbed,
            self.stored,
            self.dt,
            self.iterations,
            self.max_speed
        )
    }
}

/// The planes of the pictures, around the bodies with a margin of two spacings: the joint
/// plane through the beam axis (side), the top layer (top), across the beam (cross). A planar
/// case is its side view only: the others would be one spacing wide.
pub fn planes(
    c: &crate::case::Case,
    beam: Option<&crate::weld::BeamTrack>,
    through: Option<[f64; 3]>,
) -> Vec<(&'static str, Plane)> {
    let dx = c.dx();
    let m = 2.0 * dx;
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for b in &c.bodies {
        for a in 0..3 {
            lo[a] = lo[a].min(b.min[a] - m);
            hi[a] = hi[a].max(b.max[a] + m);
        }
    }
    for a in 0..3 {
        lo[a] = lo[a].max(c.domain_min[a]);
        hi[a] = hi[a].min(c.domain_max[a]);
    }
    let (bx, by) = beam.map_or((0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1])), |b| {
        (b.now_x, b.y)
    });
    let (bx, by) = through.map_or((bx, by), |p| (p[0], p[1]));
    let bx = bx.clamp(lo[0], hi[0]);
    let side = Plane {
        origin: [lo[0], by, lo[2]],
        u: [hi[0] - lo[0], 0.0, 0.0],
        v: [0.0, 0.0, hi[2] - lo[2]],
        u_name: "x",
        v_name: "z",
        u0: lo[0],
        v0: lo[2],
    };
    // The top view looks down on the surface from above the bodies (a slice at the point's
    // height when pictures are taken through a point).
    let zt = through.map_or(hi[2], |p| p[2]);
    let top_plane = Plane {
        origin: [lo[0], lo[1], zt],
        u: [hi[0] - lo[0], 0.0, 0.0],
        v: [0.0, hi[1] - lo[1], 0.0],
        u_name: "x",
        v_name: "y",
        u0: lo[0],
        v0: lo[1],
    };
    let cross = Plane {
        origin: [bx, lo[1], lo[2]],
        u: [0.0, hi[1] - lo[1], 0.0],
        v: [0.0, 0.0, hi[2] - lo[2]],
        u_name: "y",
        v_name: "z",
        u0: lo[1],
        v0: lo[2],
    };
    if c.layer().is_some() {
        return vec![("side", side)];
    }
    vec![("side", side), ("top", top_plane), ("cross", cross)]
}

/// Writes side, top, cross and phase pictures into `dir` with file names `<view><suffix>.png`.
pub fn pictures(gpu: &Gpu, sim: &mut Simulation, dir: &Path, suffix: &str) -> Result<Vec<PathBuf>> {
    pictures_at(gpu, sim, dir, suffix, None)
}

/// The three views through point `p` (m): where a fault started.
pub fn pictures_through(
    gpu: &Gpu,
    sim: &mut Simulation,
    dir: &Path,
    suffix: &str,
    p: [f64; 3],
) -> Result<Vec<PathBuf>> {
    pictures_at(gpu, sim, dir, suffix, Some(p))
}

/// The pictures' temperature scale: the coldest body's start (or fixed) temperature, and the
/// first body's melting and boiling points (K).
fn temperature_scale(c: &crate::case::Case) -> (f64, f64, f64) {
    let t_min = c
        .bodies
        .iter()
        .map(|b| b.fixed_temperature.unwrap_or(b.initial_temperature))
        .fold(f64::INFINITY, f64::min);
    let main = &c.materials[c.bodies[0].material];
    (t_min, main.melting_temperature, main.boiling_temperature)
}

/// What a temperature picture shows, for its caption.
fn view_label(name: &str, from_above: bool, plane: &Plane) -> String {
    match name {
        "side" => format!("side view, joint plane y = {:.2} mm", plane.origin[1] * 1e3),
        "top" if from_above => "top surface seen from above".to_owned(),
        "top" => format!("plane z = {:.2} mm", plane.origin[2] * 1e3),
        _ => format!("cross-section x = {:.2} mm", plane.origin[0] * 1e3),
    }
}

fn pictures_at(
    gpu: &Gpu,
    sim: &mut Simulation,
    dir: &Path,
    suffix: &str,
    through: Option<[f64; 3]>,
) -> Result<Vec<PathBuf>> {
    std::fs::create_dir_all(dir).map_err(|e| io_err(dir, e))?;
    let width = sim.case.spec.output.image_width;
    let (t_min, t_melt, t_boil) = temperature_scale(&sim.case);
    let beam = sim.beam_track();
    let time = sim.counters.time;
    let title = |view: &str| {
        let b = beam.as_ref().map_or(String::new(), |b| {
            format!(", beam x = {:.2} mm", b.now_x * 1e3)
        });
        format!("{view}, t = {time:.4} s{b}")
    };
    let surface_z = crate::weld::metrics::surface(&sim.case);
    let mut out = Vec::new();
    let mut save = |pic: crate::output::canvas::Canvas, view: &str| -> Result<()> {
        let path = dir.join(format!("{view}{suffix}.png"));
        pictures::save(&pic, &path)?;
        out.push(path);
        Ok(())
    };
    for (name, plane) in planes(&sim.case, beam.as_ref(), through) {
        let (w, h) = pictures::grid_for(width, &plane);
        let from_above = name == "top" && through.is_none();
        let view = if from_above {
            View::SurfaceFromAbove
        } else {
            View::Plane
        };
        let px = sim.sample_plane(gpu, &plane, view, w, h);
        let beam_uv = beam.as_ref().map(|b| match name {
            "side" => (b.now_x, surface_z, b.spot_radius),
            "top" => (b.now_x, b.y, b.spot_radius),
            _ => (b.y, surface_z, b.spot_radius),
        });
        let caption = |view: &str| Caption {
            title: title(view),
            t_min,
            t_max: t_boil,
            t_melt,
            t_boil,
            beam: beam_uv,
        };
        let label = view_label(name, from_above, &plane);
        let pic =
            pictures::temperature_picture(width, &plane, &px, &caption(&label), name == "top");
        save(pic, name)?;
        match name {
            "side" => {
                let cap = caption("phases, joint plane");
                save(pictures::phase_picture(width, &plane, &px, &cap), "phase")?;
            }
            "top" if from_above => {
                let cap = caption("height of the top surface");
                let pic = pictures::height_picture(width, &plane, &px, surface_z, &cap);
                save(pic, "height")?;
            }
            "cross" if through.is_none() => {
                // The macrosection at the weld's section, behind the beam, where the metal has
                // solidified (the cross view above is at the beam).
                let mut section = plane.clone();
                if let Some(b) = beam.as_ref() {
                    section.origin[0] = crate::weld::metrics::section_x(&sim.case, b);
                }
                let px = sim.sample_plane(gpu, &section, View::Plane, w, h);
                let label = format!("macrosection x = {:.2} mm", section.origin[0] * 1e3);
                let haz = sim.case.spec.weld.haz_temperature;
                let pic =
                    pictures::macrosection_picture(width, &section, &px, haz, &caption(&label));
                save(pic, "macro")?;
            }
            _ => {}
        }
    }
    sim.release_pictures(gpu);
    Ok(out)
}

/// Writes the VTK file of frame `frame` into `dir`.
pub fn vtk_frame(sim: &Simulation, s: &Snapshot, dir: &Path, frame: usize) -> Result<PathBuf> {
    std::fs::create_dir_all(dir).map_err(|e| io_err(dir, e))?;
    let path = dir.join(format!("particles_{frame:04}.vtu"));
    let t_boil: Vec<f64> = sim
        .case
        .materials
        .iter()
        .map(|m| m.boiling_temperature)
        .collect();
    vtk::write(&path, s, &t_boil, sim.counters.time)?;
    Ok(path)
}

/// A ParaView collection of the VTK frames, with their times.
pub fn vtk_collection(dir: &Path, frames: &[(f64, PathBuf)]) -> Result<()> {
    let path = dir.join("particles.pvd");
    let mut text = String::from(
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\">\n<Collection>\n",
    );
    for (t, p) in frames {
        let name = p.file_name().unwrap().to_string_lossy();
        text += &format!("<DataSet timestep=\"{t:.9e}\" file=\"{name}\"/>\n");
    }
    text += "</Collection>\n</VTKFile>\n";
    crate::output::write_atomic(&path, text.as_bytes())
}
