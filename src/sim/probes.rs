//! Probe points: Shepard-interpolated temperature, sampled every heat step.

use crate::case::Case;
use crate::gpu::{buffer, Bindings, Gpu, Kernel, Recorder, Res};
use serde::Serialize;
use std::rc::Rc;

/// A probe's time series, as summary.json holds it.
#[derive(Debug, Clone, Serialize, serde::Deserialize)]
pub struct ProbeSeries {
    pub name: String,
    /// (m)
    pub position: [f64; 3],
    /// (s)
    pub times: Vec<f64>,
    /// (K); null where no particle was within 2h
    pub temperatures: Vec<Option<f64>>,
}

pub struct Probes {
    kernel: Rc<Kernel>,
    bindings: Option<Bindings>,
    pos: wgpu::Buffer,
    pub values: wgpu::Buffer,
    pub series: Vec<ProbeSeries>,
}

impl Probes {
    pub fn new(gpu: &Gpu, case: &Case) -> Probes {
        let o = case.domain_min;
        let pos: Vec<[f32; 4]> = case
            .spec
            .probes
            .iter()
            .map(|p| {
                let r = [0, 1, 2].map(|a| (p.position[a] - o[a]) as f32);
                [r[0], r[1], r[2], 0.0]
            })
            .collect();
        let series = case
            .spec
            .probes
            .iter()
            .map(|p| ProbeSeries {
                name: p.name.clone(),
                position: p.position,
                times: Vec::new(),
                temperatures: Vec::new(),
            })
            .collect();
        Probes {
            kernel: gpu.kernel("probes", &[]),
            bindings: None,
            pos: buffer::storage_init(gpu, "probe pos", &pos),
            values: buffer::storage_zeroed(gpu, "probe values", pos.len().max(1) as u64 * 4),
            series,
        }
    }

    pub fn is_empty(&self) -> bool {
        self.series.is_empty()
    }

    /// Binds to the current particle arrays (after a rebuild of the cell grid's buffers).
    pub fn bind(&mut self, gpu: &Gpu, pool: &[(&str, Res)]) {
        let mut p = pool.to_vec();
        p.push(("probe_pos", (&self.pos).into()));
        p.push(("probe_value", (&self.values).into()));
        self.bindings = Some(self.kernel.bind(gpu, &p));
    }

    pub fn record(&self, rec: &mut Recorder) {
        if let (false, Some(b)) = (self.is_empty(), &self.bindings) {
            rec.dispatch(&self.kernel, b, self.series.len() as u32);
        }
    }

    /// Appends values read back for time t.
    pub fn push(&mut self, t: f64, values: &[f32]) {
        for (s, &v) in self.series.iter_mut().zip(values) {
            s.times.push(t);
            s.temperatures.push(v.is_finite().then_some(v as f64));
        }
    }
}
