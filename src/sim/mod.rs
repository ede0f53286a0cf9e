//! A simulation: the case's particles on the GPU, the solvers it needs, and its time loop.

mod audit;
pub mod checkpoint;
pub mod fault;
pub mod interrupt;
pub mod outputs;
pub mod probes;
mod record;
pub mod report_page;
pub mod run;
pub mod summary;

use crate::case::Case;
use crate::error::{Error, Result};
use crate::flow::{BatchEnd, FlowFault, FlowInputs, FlowSolver};
use crate::gpu::{buffer, Gpu, Kernel, Recorder, Timer};
use crate::heat::{HeatSolver, StepControl, StepStats};
use crate::neighbours::{Grid, Neighbours};
use crate::shared_constants::PrepareScope;
use crate::state::lattice as particles;
pub use crate::state::Snapshot;
use crate::state::{ParticleState, SimState};
pub use audit::{Audit, Energy};
pub use probes::Probes;
use serde::{Deserialize, Serialize};
use std::rc::Rc;

/// What changed since the heat solver's geometry (surface correction, pair conductances) was
/// computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Geometry {
    Current,
    /// the melt moved: only where it moves
    MeltMoved,
    /// metal boiled off in a heat-only run: only around the holes
    Evaporated,
    /// the sort or the particle set changed: everywhere
    Stale,
}

impl Geometry {
    /// Where the heat solver must recompute it; None where it is current.
    fn scope(self) -> Option<PrepareScope> {
        match self {
            Geometry::Current => None,
            Geometry::MeltMoved => Some(PrepareScope::NearMelt),
            Geometry::Evaporated => Some(PrepareScope::NearRemoved),
            Geometry::Stale => Some(PrepareScope::All),
        }
    }
}

/// The simulation's counters: everything on the CPU side of a step, kept whole by a checkpoint.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Counters {
    /// simulated time (s), as the CPU schedules it
    pub time: f64,
    pub steps: u64,
    pub iterations_total: u64,
    pub iterations_max: u32,
    /// nonlinear passes over the whole run (a checkpoint from before they were counted: 0)
    #[serde(default)]
    pub passes_total: u64,
    pub last_step: StepStats,
    /// length of the last step (s): the heat step, or the flow step the criteria allowed last
    /// when the melt flows
    pub last_dt: f64,
    /// heat steps taken (equal to `steps` without flow)
    pub heat_steps: u64,
    /// flow steps taken
    pub flow_steps: u64,
    /// neighbour-list rebuilds after the first
    pub rebuilds: u64,
    /// simulated time of the last heat step (s)
    pub last_heat: f64,
    /// the heat step's length, by its time error
    pub control: StepControl,
    /// particles evaporated by the end of the last heat step
    pub removed: u32,
    /// the last heat step removed particles
    pub removed_before_step: bool,
    /// what went wrong without stopping the run
    pub warnings: fault::Warnings,
    /// the largest speed of a moving particle at the start of any flow step (m/s), and the
    /// end of the batch of steps it was in (s)
    #[serde(default)]
    pub peak_speed: f64,
    #[serde(default)]
    pub peak_speed_time: f64,
}

pub struct Simulation {
    pub case: Case,
    pub state: ParticleState,
    pub nb: Neighbours,
    pub heat: HeatSolver,
    pub flow: Option<FlowSolver>,
    pub probes: Probes,
    sampler: crate::output::slices::Sampler,
    audit: Rc<Kernel>,
    audit_b: crate::gpu::Bindings,
    /// the CPU side of the step: clock, counts, step control (what a checkpoint keeps)
    pub counters: Counters,
    /// what changed since the heat geometry was computed
    heat_geometry: Geometry,
    /// where the fault that stopped the run is (m)
    fault_at: std::cell::Cell<Option<[f64; 3]>>,
    /// a fault the tests inject (EBWELD_INJECT)
    injection: Option<fault::Injection>,
}

impl Simulation {
    pub fn new(gpu: &Gpu, case: Case) -> Result<Simulation> {
        let flows = case.spec.physics.flow;
        let set = particles::fill(&case);
        let n = set.len() as u32;
        let state = ParticleState::upload(gpu, &case, &set);
        let grid = Grid::new(case.domain_length(), case.periodic, case.list_radius())?;
        let arrays = state.reordered();
        let mut nb = Neighbours::new(
            gpu,
            grid,
            case.h,
            case.dx(),
            case.layer(),
            n,
            &state.pos,
            &state.info,
            case.mixed_h(),
            &arrays,
        );
        nb.rebuild(gpu, None);
        let mut heat = HeatSolver::new(gpu, &case, n, !flows);
        if case.spec.physics.conduction {
            heat.prepare(gpu, &state, &nb, PrepareScope::All, None);
        }
        let flow = flows.then(|| {
            let mut f = FlowSolver::new(gpu, &case, n);
            let inp = FlowInputs::new(gpu, &state, &nb, &heat);
            f.init_phases(inp);
            f.after_rebuild(inp);
            f
        });
        let mut probes = Probes::new(gpu, &case);
        let pool = heat.common_pool(&state, &nb);
        probes.bind(gpu, &pool);
        let audit = gpu.kernel("audit", &[]);
        let audit_b = audit.bind(gpu, &pool);
        let sampler = crate::output::slices::Sampler::new(gpu, case.domain_min);
        let control = StepControl::new(&case);
        let mut sim = Simulation {
            case,
            state,
            nb,
            heat,
            flow,
            probes,
            sampler,
            audit,
            audit_b,
            counters: Counters {
                time: 0.0,
                steps: 0,
                iterations_total: 0,
                iterations_max: 0,
                passes_total: 0,
                last_step: StepStats::default(),
                last_dt: 0.0,
                heat_steps: 0,
                flow_steps: 0,
                rebuilds: 0,
                last_heat: 0.0,
                control,
                removed: 0,
                removed_before_step: false,
                warnings: Default::default(),
                peak_speed: 0.0,
                peak_speed_time: 0.0,
            },
            heat_geometry: Geometry::Current,
            fault_at: Default::default(),
            injection: fault::Injection::from_env(),
        };
        sim.sample_probes(gpu);
        // Allocations past the adapter's memory or limits show here, before the first step.
        gpu.check()?;
        Ok(sim)
    }

    pub fn particles(&self) -> u32 {
        self.state.n
    }

    /// The heat step to take next (s).
    pub fn heat_dt(&self) -> f64 {
        self.counters.control.next()
    }

    /// One heat step of length dt (heat-only runs).
    pub fn step(&mut self, gpu: &Gpu, dt: f64, timer: Option<&Timer>) -> Result<StepStats> {
        self.heat.set_dt(gpu, dt);
        let s = self.heat_step(gpu, timer)?;
        self.counters.time += dt;
        self.counters.last_dt = dt;
        self.counters.steps += 1;
        self.sample_probes(gpu);
        Ok(s)
    }

    fn heat_step(&mut self, gpu: &Gpu, timer: Option<&Timer>) -> Result<StepStats> {
        if let Some(scope) = self.heat_geometry.scope() {
            self.heat.prepare(gpu, &self.state, &self.nb, scope, timer);
            self.heat_geometry = Geometry::Current;
        }
        let s = self.heat.step(gpu, &self.state, &self.nb, timer);
        // Right after metal boiled off, the conduction around the new hole starts afresh: the
        // step's change differs from the last one's by an event, not by the step's error.
        let estimate = if self.counters.removed_before_step {
            None
        } else {
            Some(s.time_error as f64)
        };
        self.counters.control.taken(s.dt as f64, estimate);
        // Evaporated particles leave holes: the free-surface correction must see them. Without
        // flow only the holes changed; with it the melt moves as well, and all is redone.
        self.counters.removed_before_step = s.removed != self.counters.removed;
        if self.counters.removed_before_step {
            self.counters.removed = s.removed;
            self.heat_geometry = if self.flow.is_none() {
                Geometry::Evaporated
            } else {
                Geometry::Stale
            };
        }
        self.counters.heat_steps += 1;
        self.counters.iterations_total += s.iterations as u64;
        self.counters.passes_total += s.passes as u64;
        self.counters.iterations_max = self.counters.iterations_max.max(s.iterations);
        self.counters.last_step = s;
        self.guard_heat_step(gpu, &s)?;
        Ok(s)
    }

    /// Steps until `t_end`, landing on it exactly; `each` is called after every heat step (or
    /// batch of flow steps up to a heat step). Returns early after SIGINT or SIGTERM.
    pub fn advance_to(
        &mut self,
        gpu: &Gpu,
        t_end: f64,
        timer: Option<&Timer>,
        each: &mut dyn FnMut(&Simulation),
    ) -> Result<()> {
        // Flow batches stop at the clock's target in f32 on the GPU; heat steps land on it.
        let flows = self.flow.is_some();
        let reached = |t: f64| {
            if flows {
                t >= t_end * (1.0 - 1e-9)
            } else {
                t >= t_end * (1.0 - 1e-12) - 1e-15
            }
        };
        while !reached(self.counters.time) {
            if flows {
                self.flow_interval(gpu, t_end, timer)?;
            } else {
                self.heat_interval(gpu, t_end, timer)?;
            }
            each(self);
            if interrupt::received().is_some() {
                break;
            }
        }
        Ok(())
    }

    /// One heat step towards `t_end`: what is left split evenly rather than leave a sliver of
    /// a step.
    fn heat_interval(&mut self, gpu: &Gpu, t_end: f64, timer: Option<&Timer>) -> Result<()> {
        let dt = self.heat_dt();
        let left = t_end - self.counters.time;
        let k = (left / dt * (1.0 - 1e-9)).ceil().max(1.0);
        self.inject_due(gpu);
        self.step(gpu, left / k, timer)?;
        Ok(())
    }

    /// Flow steps up to the next heat step (a heat step's worth of flow time, or `heat_every`
    /// flow steps) or `t_end`, then the heat step when conduction is on.
    fn flow_interval(&mut self, gpu: &Gpu, t_end: f64, timer: Option<&Timer>) -> Result<()> {
        let conduction = self.case.spec.physics.conduction;
        let every = self.case.spec.flow.heat_every.unwrap_or(u32::MAX);
        let target = if conduction {
            t_end.min(self.counters.last_heat + self.heat_dt())
        } else {
            t_end
        };
        let mut since_heat = 0u32;
        self.inject_due(gpu);
        loop {
            let flow = self.flow.as_mut().unwrap();
            let max_steps = every.saturating_sub(since_heat).max(1);
            let inp = FlowInputs::new(gpu, &self.state, &self.nb, &self.heat);
            let (end, st) = flow
                .run(inp, target, max_steps, timer)
                .map_err(|f| self.fault(gpu, f))?;
            gpu.check()?;
            let floor = fault::FLOW_DT_FLOOR * crate::estimate::flow_dt(&self.case);
            // dt_allowed is 0 until a batch has taken a step.
            let stepped = st.flow_steps as u64 > self.counters.flow_steps;
            if stepped && st.dt_allowed > 0.0 && (st.dt_allowed as f64) < floor {
                let kind = fault::Kind::StepFloor {
                    what: "flow",
                    dt: st.dt_allowed as f64,
                    floor,
                };
                return Err(self.fault_error(gpu, kind, None));
            }
            since_heat += (st.flow_steps as u64 - self.counters.flow_steps) as u32;
            self.counters.flow_steps = st.flow_steps as u64;
            self.counters.steps = self.counters.flow_steps;
            self.counters.last_dt = st.dt_allowed as f64;
            self.counters.time = if end == BatchEnd::Target {
                target
            } else {
                st.time as f64
            };
            let fastest = self.flow.as_ref().unwrap().peak_speed as f64;
            if fastest > self.counters.peak_speed {
                self.counters.peak_speed = fastest;
                self.counters.peak_speed_time = self.counters.time;
            }
            if end == BatchEnd::Rebuild {
                self.nb.rebuild(gpu, timer);
                self.counters.rebuilds += 1;
                let flow = self.flow.as_mut().unwrap();
                flow.after_rebuild(FlowInputs::new(gpu, &self.state, &self.nb, &self.heat));
                self.heat_geometry = Geometry::Stale;
            } else if self.flow.as_ref().unwrap().outflows > 0 {
                // Particles left the domain (the flow solver's lists dropped them): a hole
                // in the heat geometry, as evaporation leaves.
                self.heat_geometry = Geometry::Stale;
            } else if self.heat_geometry == Geometry::Current {
                self.heat_geometry = Geometry::MeltMoved;
            }
            if end == BatchEnd::Target || since_heat >= every {
                break;
            }
        }
        if conduction {
            self.heat_step(gpu, timer)?;
            self.counters.last_heat = self.counters.time;
            // Melting and freezing change which solids border the liquid.
            let flow = self.flow.as_mut().unwrap();
            flow.phases_changed(FlowInputs::new(gpu, &self.state, &self.nb, &self.heat));
        }
        self.sample_probes(gpu);
        Ok(())
    }

    /// Benchmark: exactly `steps` more flow steps (rebuilds included), no heat, no target.
    pub fn flow_steps_exactly(
        &mut self,
        gpu: &Gpu,
        steps: u64,
        timer: Option<&Timer>,
    ) -> Result<()> {
        let goal = self.counters.flow_steps + steps;
        while self.counters.flow_steps < goal {
            let flow = self
                .flow
                .as_mut()
                .ok_or_else(|| Error::Other("no flow".into()))?;
            let left = (goal - self.counters.flow_steps) as u32;
            let (end, st) = flow
                .run(
                    FlowInputs::new(gpu, &self.state, &self.nb, &self.heat),
                    1e9,
                    left,
                    timer,
                )
                .map_err(|f| self.fault(gpu, f))?;
            self.counters.flow_steps = st.flow_steps as u64;
            self.counters.time = st.time as f64;
            if end == BatchEnd::Rebuild {
                self.nb.rebuild(gpu, timer);
                self.counters.rebuilds += 1;
                let flow = self.flow.as_mut().unwrap();
                flow.after_rebuild(FlowInputs::new(gpu, &self.state, &self.nb, &self.heat));
            }
        }
        Ok(())
    }

    /// The error for a fault the flow's audit found (a value not a finite number; a particle
    /// that leaves the domain is an outflow, not a fault).
    fn fault(&self, gpu: &Gpu, f: FlowFault) -> Error {
        self.fault_error(gpu, fault::Kind::NotFinite, Some(f.particle as usize))
    }

    fn sample_probes(&mut self, gpu: &Gpu) {
        if self.probes.is_empty() {
            return;
        }
        let mut rec = Recorder::new(gpu, None);
        self.probes.record(&mut rec);
        rec.submit();
        let n = self.probes.series.len() as u64;
        let v: Vec<f32> = buffer::read(gpu, &self.probes.values, 0, n);
        let t = self.counters.time;
        self.probes.push(t, &v);
    }

    pub fn read_sim(&self, gpu: &Gpu) -> SimState {
        self.heat.read_sim(gpu)
    }

    /// Frees what the pictures held (after a set of them).
    pub fn release_pictures(&mut self, gpu: &Gpu) {
        self.sampler.release(gpu);
    }

    /// Samples the fields on a plane, or the surface seen from above it (w x h pixels).
    pub fn sample_plane(
        &mut self,
        gpu: &Gpu,
        plane: &crate::output::slices::Plane,
        view: crate::output::slices::View,
        w: u32,
        h: u32,
    ) -> Vec<crate::output::slices::SlicePixel> {
        let pool = self.heat.common_pool(&self.state, &self.nb);
        let n = self.state.n as u64;
        let dx = self.case.dx();
        let raster = crate::output::slices::Raster {
            plane: plane.clone(),
            view,
            w,
            h,
        };
        self.sampler.sample(gpu, &pool, n, &raster, dx)
    }

    /// The beam's share of every particle at the last heat step (kg of its cell inside the
    /// cone), in the input order.
    pub fn beam_shares(&self, gpu: &Gpu) -> Vec<f64> {
        let n = self.state.n as u64;
        let id: Vec<u32> = buffer::read(gpu, &self.state.id, 0, n);
        let share: Vec<f32> = buffer::read(gpu, &self.heat.beam_share, 0, n);
        let mut out = vec![0.0; n as usize];
        for (slot, &i) in id.iter().enumerate() {
            out[i as usize] = share[slot] as f64;
        }
        out
    }

    /// Where the beam's axis is now (m), and where it started.
    pub fn beam_track(&self) -> Option<crate::weld::BeamTrack> {
        crate::weld::metrics::beam_track(&self.case, self.counters.time)
    }

    pub fn snapshot(&self, gpu: &Gpu) -> Snapshot {
        Snapshot::read(
            gpu,
            &self.case,
            &self.state,
            self.flow.as_ref().map(|f| &f.pc),
        )
    }
}
