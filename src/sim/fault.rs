//! What stops a run on a numerical fault (exit 3), how the particle where it started is named,
//! and the counted warnings a run reports instead of silence. The GPU finds a fault (a
//! non-finite value marked in a reduction, the flow's audit, a solve's residual); only then is
//! the state read back to name the particle.

use super::Simulation;
use crate::error::{Error, NumericalFault};
use crate::gpu::{buffer, Gpu};
use crate::state::lattice::flags;
use crate::state::Snapshot;
use serde::Serialize;

/// Picard passes that end further than this from agreeing (K) stop the run; between
/// `numerics.pass_tolerance` and this they are a counted warning.
pub const PICARD_FAULT_K: f32 = 50.0;

/// A step shorter than this fraction of its case's limit (the heat step's, or the flow step at
/// rest) stops the run: something is going wrong faster than the physics should allow.
pub const HEAT_DT_FLOOR: f64 = 1e-6;
pub const FLOW_DT_FLOOR: f64 = 1e-3;

/// Warnings counted over a run (summary.json `warnings`).
#[derive(Debug, Clone, Copy, Default, Serialize, serde::Deserialize)]
pub struct Warnings {
    /// heat steps whose Picard passes ran out with T(H) and the solved T further apart than
    /// the pass tolerance (but within PICARD_FAULT_K)
    pub picard_passes_exhausted: u64,
    /// the largest such disagreement (K)
    pub picard_mismatch_max_k: f64,
}

pub use crate::error::FaultKind as Kind;

/// "particle i (body name) at (x, y, z) mm, phase, T = .. K"
pub fn describe(sim: &Simulation, snap: &Snapshot, i: usize) -> String {
    let Some(info) = snap.info.get(i).copied() else {
        return format!("particle {i}");
    };
    let body = ((info >> flags::BODY_SHIFT) & 0xff) as usize;
    let name = sim
        .case
        .bodies
        .get(body)
        .map_or_else(|| format!("body {body}"), |b| b.name.clone());
    let p = snap.pos[i];
    let t = snap.temperature[i];
    let f = snap.liquid_fraction[i];
    let phase = if info & flags::REMOVED != 0 {
        "evaporated"
    } else if !t.is_finite() || !f.is_finite() {
        "phase unknown"
    } else if f >= 1.0 {
        "liquid"
    } else if f > 0.0 {
        "melting"
    } else {
        "solid"
    };
    format!(
        "particle {i} (body {body}, {name:?}) at ({:.4}, {:.4}, {:.4}) mm, {phase}, T = {t:.6e} K, \
         H = {:.6e} J/kg",
        p[0] * 1e3,
        p[1] * 1e3,
        p[2] * 1e3,
        snap.enthalpy[i]
    )
}

/// The first particle (input order) with a value that is not finite.
pub fn first_non_finite(snap: &Snapshot) -> Option<usize> {
    (0..snap.len()).find(|&i| {
        let v = [
            snap.enthalpy[i],
            snap.temperature[i],
            snap.density[i],
            snap.pos[i][0],
            snap.pos[i][1],
            snap.pos[i][2],
            snap.velocity[i][0],
            snap.velocity[i][1],
            snap.velocity[i][2],
        ];
        v.iter().any(|x| !x.is_finite())
    })
}

/// The hottest particle still present (input order).
fn hottest(snap: &Snapshot) -> usize {
    (0..snap.len())
        .filter(|&i| snap.info[i] & flags::REMOVED == 0)
        .max_by(|&a, &b| snap.temperature[a].total_cmp(&snap.temperature[b]))
        .unwrap_or(0)
}

/// The fastest moving particle (input order).
fn fastest(snap: &Snapshot) -> usize {
    let speed = |i: usize| snap.velocity[i].iter().map(|v| v * v).sum::<f64>();
    (0..snap.len())
        .filter(|&i| snap.info[i] & flags::REMOVED == 0)
        .max_by(|&a, &b| speed(a).total_cmp(&speed(b)))
        .unwrap_or(0)
}

impl Simulation {
    /// The error for a fault of `kind`, naming the particle: `particle` when the GPU named it,
    /// else the one the state shows.
    pub(super) fn fault_error(&self, gpu: &Gpu, kind: Kind, particle: Option<usize>) -> Error {
        let snap = self.snapshot(gpu);
        let i = particle.or_else(|| match kind {
            Kind::SolveStalled { .. } => self.worst_residual(gpu),
            Kind::PicardStalled { .. } => Some(hottest(&snap)),
            Kind::StepFloor { what: "flow", .. } => Some(fastest(&snap)),
            Kind::StepFloor { .. } => Some(hottest(&snap)),
            _ => self
                .non_finite_origin(gpu)
                .or_else(|| first_non_finite(&snap)),
        });
        let position = i.and_then(|i| snap.pos.get(i)).copied();
        if position.is_some() {
            self.fault_at.set(position);
        }
        let described = i.map_or_else(
            || "no particle shows it".to_owned(),
            |i| describe(self, &snap, i),
        );
        Error::Numerical(Box::new(NumericalFault {
            kind,
            particle: i,
            position,
            described,
            time: self.counters.time,
            steps: self.counters.steps,
            heat_steps: self.counters.heat_steps,
            flow_steps: self.counters.flow_steps,
        }))
    }

    /// The heat step's guards: a non-finite value anywhere, a linear solve stopped above its
    /// tolerance, nonlinear passes far from agreeing stop the run; passes that ran out close to
    /// agreeing are counted.
    pub(super) fn guard_heat_step(
        &mut self,
        gpu: &Gpu,
        s: &crate::heat::StepStats,
    ) -> crate::Result<()> {
        gpu.check()?;
        if !s.mismatch.is_finite()
            || !s.residual.is_finite()
            || !s.max_temperature.is_finite()
            || s.max_temperature >= crate::shared_constants::NOT_FINITE_MARK
        {
            return Err(self.fault_error(gpu, Kind::NotFinite, None));
        }
        if s.unconverged_solves > 0 {
            let kind = Kind::SolveStalled {
                iterations: self.case.spec.numerics.max_iterations,
                residual: s.residual,
            };
            return Err(self.fault_error(gpu, kind, None));
        }
        if s.mismatch > self.case.spec.numerics.pass_tolerance as f32 {
            if s.mismatch > PICARD_FAULT_K {
                let kind = Kind::PicardStalled {
                    mismatch: s.mismatch,
                    limit: PICARD_FAULT_K,
                };
                return Err(self.fault_error(gpu, kind, None));
            }
            self.counters.warnings.picard_passes_exhausted += 1;
            let m = s.mismatch as f64;
            self.counters.warnings.picard_mismatch_max_k =
                self.counters.warnings.picard_mismatch_max_k.max(m);
        }
        let floor = HEAT_DT_FLOOR * self.counters.control.limit();
        if self.counters.control.next() < floor {
            let kind = Kind::StepFloor {
                what: "heat",
                dt: self.counters.control.next(),
                floor,
            };
            return Err(self.fault_error(gpu, kind, None));
        }
        Ok(())
    }

    /// Where the fault that stopped the run is (m), once one has.
    pub fn fault_position(&self) -> Option<[f64; 3]> {
        self.fault_at
            .get()
            .filter(|p| p.iter().all(|v| v.is_finite()))
    }

    /// Input index of the particle whose own heat-equation terms went non-finite first (the
    /// heat guard), if any did.
    fn non_finite_origin(&self, gpu: &Gpu) -> Option<usize> {
        let slot = buffer::read::<u32>(gpu, &self.heat.guard, 0, 1)[0];
        if slot == u32::MAX {
            return None;
        }
        let id: Vec<u32> = buffer::read(gpu, &self.state.id, slot as u64, 1);
        Some(id[0] as usize)
    }

    /// Input index of the particle with the largest linear-solve residual.
    fn worst_residual(&self, gpu: &Gpu) -> Option<usize> {
        let n = self.state.n as u64;
        let r: Vec<f32> = buffer::read(gpu, self.heat.residual(), 0, n);
        let id: Vec<u32> = buffer::read(gpu, &self.state.id, 0, n);
        let slot = (0..r.len()).max_by(|&a, &b| r[a].abs().total_cmp(&r[b].abs()))?;
        Some(id[slot] as usize)
    }
}

/// The fault tests' developer switch: `EBWELD_INJECT=nan:I@T` writes NaN into the enthalpy of
/// particle I (input order) at the first step from simulated time T (s); `escape:I@T` moves
/// it outside the domain. Never set in normal use.
pub const INJECT_ENV: &str = "EBWELD_INJECT";

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Injected {
    NotFinite,
    Escape,
}

#[derive(Debug, Clone, Copy)]
pub struct Injection {
    what: Injected,
    particle: usize,
    time: f64,
}

impl Injection {
    /// From the environment; a malformed value is reported and ignored.
    pub fn from_env() -> Option<Injection> {
        let v = std::env::var(INJECT_ENV).ok()?;
        let parsed = (|| {
            let (what, rest) = v.split_once(':')?;
            let (i, t) = rest.split_once('@')?;
            let what = match what {
                "nan" => Injected::NotFinite,
                "escape" => Injected::Escape,
                _ => return None,
            };
            Some(Injection {
                what,
                particle: i.parse().ok()?,
                time: t.parse().ok()?,
            })
        })();
        if parsed.is_none() {
            eprintln!("warning: {INJECT_ENV}={v:?} ignored: use nan:PARTICLE@TIME or escape:PARTICLE@TIME");
        }
        parsed
    }
}

impl Simulation {
    /// Applies a pending injection once its time has come.
    pub(super) fn inject_due(&mut self, gpu: &Gpu) {
        let Some(inj) = self.injection else {
            return;
        };
        if self.counters.time < inj.time {
            return;
        }
        self.injection = None;
        let n = self.state.n as u64;
        let id: Vec<u32> = buffer::read(gpu, &self.state.id, 0, n);
        let Some(slot) = id.iter().position(|&v| v as usize == inj.particle) else {
            return;
        };
        let slot = slot as u64;
        match inj.what {
            Injected::NotFinite => {
                let v = [f32::NAN; 2];
                let at = slot * 8;
                gpu.queue
                    .write_buffer(&self.state.enthalpy, at, bytemuck::cast_slice(&v));
            }
            Injected::Escape => {
                let mut p: Vec<[f32; 4]> = buffer::read(gpu, &self.state.pos, slot, 1);
                let l = self.case.domain_length();
                for a in 0..3 {
                    p[0][a] = -(l[a] as f32);
                }
                gpu.queue
                    .write_buffer(&self.state.pos, slot * 16, bytemuck::cast_slice(&p));
            }
        }
    }
}
