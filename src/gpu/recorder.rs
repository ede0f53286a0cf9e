//! Recording GPU work: dispatches into one command encoder, each in its own compute pass so that
//! it can carry timestamps, then one submit. Per-kernel times accumulate in a [`Profile`].

use super::{Bindings, Gpu, Kernel};
use std::collections::BTreeMap;

/// Query slots per submission (two per timed dispatch); dispatches beyond it go untimed.
const MAX_QUERIES: u32 = 4096;

/// Where GPU time went, per kernel name.
#[derive(Default, Debug, Clone)]
pub struct Profile {
    /// kernel name -> (dispatches, seconds)
    pub kernels: BTreeMap<String, (u64, f64)>,
}

impl Profile {
    pub fn total_seconds(&self) -> f64 {
        self.kernels.values().map(|v| v.1).sum()
    }
    pub fn merge(&mut self, other: &Profile) {
        for (k, v) in &other.kernels {
            let e = self.kernels.entry(k.clone()).or_default();
            e.0 += v.0;
            e.1 += v.1;
        }
    }
    /// A table of kernels by time, largest first.
    pub fn table(&self) -> String {
        let total = self.total_seconds().max(1e-30);
        let mut rows: Vec<_> = self.kernels.iter().collect();
        rows.sort_by(|a, b| b.1 .1.total_cmp(&a.1 .1));
        let mut s = format!(
            "{:<28} {:>10} {:>12} {:>12} {:>7}\n",
            "kernel", "dispatches", "total ms", "mean us", "share"
        );
        for (name, (n, t)) in rows {
            s += &format!(
                "{:<28} {:>10} {:>12.3} {:>12.1} {:>6.1}%\n",
                name,
                n,
                t * 1e3,
                t * 1e6 / (*n).max(1) as f64,
                100.0 * t / total
            );
        }
        s
    }
}

struct Timing {
    set: wgpu::QuerySet,
    resolve: wgpu::Buffer,
    readback: wgpu::Buffer,
}

/// Records dispatches and copies, then submits them as one command buffer.
pub struct Recorder<'g> {
    gpu: &'g Gpu,
    encoder: wgpu::CommandEncoder,
    timer: Option<&'g Timer>,
    labels: Vec<String>,
    /// the stage being recorded (gpu::stages): dispatches are named by it, else by kernel
    stage: Option<&'static str>,
}

/// Timestamp resources, made once per [`Gpu`] user that wants profiles.
pub struct Timer {
    timing: Option<Timing>,
    period_ns: f64,
    profile: std::cell::RefCell<Profile>,
}

impl Timer {
    /// A timer; it records nothing where the adapter has no timestamp queries or `enabled` is off.
    pub fn new(gpu: &Gpu, enabled: bool) -> Timer {
        let timing = (enabled && gpu.timestamps).then(|| {
            let size = MAX_QUERIES as u64 * 8;
            Timing {
                set: gpu.device.create_query_set(&wgpu::QuerySetDescriptor {
                    label: Some("timestamps"),
                    ty: wgpu::QueryType::Timestamp,
                    count: MAX_QUERIES,
                }),
                resolve: gpu.device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some("timestamps resolve"),
                    size,
                    usage: wgpu::BufferUsages::QUERY_RESOLVE | wgpu::BufferUsages::COPY_SRC,
                    mapped_at_creation: false,
                }),
                readback: gpu.device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some("timestamps readback"),
                    size,
                    usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
                    mapped_at_creation: false,
                }),
            }
        });
        Timer {
            timing,
            period_ns: gpu.queue.get_timestamp_period() as f64,
            profile: Default::default(),
        }
    }

    pub fn enabled(&self) -> bool {
        self.timing.is_some()
    }

    /// The kernel times gathered so far.
    pub fn profile(&self) -> Profile {
        self.profile.borrow().clone()
    }

    pub fn reset(&self) {
        *self.profile.borrow_mut() = Profile::default();
    }
}

impl<'g> Recorder<'g> {
    pub fn new(gpu: &'g Gpu, timer: Option<&'g Timer>) -> Recorder<'g> {
        let encoder = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor { label: None });
        Recorder {
            gpu,
            encoder,
            timer,
            labels: Vec::new(),
            stage: None,
        }
    }

    /// Dispatches `kernel` over `items` threads (one per item).
    pub fn dispatch(&mut self, kernel: &Kernel, bindings: &Bindings, items: u32) {
        let (x, y) = kernel.groups_for(self.gpu, items);
        self.dispatch_groups(kernel, bindings, (x, y, 1));
    }

    /// Dispatches a reduction kernel over `items` elements: one workgroup per REDUCE_BLOCK.
    pub fn dispatch_reduce(&mut self, kernel: &Kernel, bindings: &Bindings, items: u32) {
        let (x, y) = super::dispatch::workgroups(
            super::dispatch::reduce_groups(items),
            1,
            self.gpu.limits.max_compute_workgroups_per_dimension,
        );
        self.dispatch_groups(kernel, bindings, (x, y, 1));
    }

    /// Dispatches `kernel` with explicit workgroup counts.
    pub fn dispatch_groups(
        &mut self,
        kernel: &Kernel,
        bindings: &Bindings,
        groups: (u32, u32, u32),
    ) {
        let slot = self.labels.len() as u32;
        let timestamp_writes = match self.timer.and_then(|t| t.timing.as_ref()) {
            Some(t) if 2 * slot + 1 < MAX_QUERIES => {
                self.labels.push(
                    self.stage
                        .map_or_else(|| kernel.name.clone(), str::to_owned),
                );
                Some(wgpu::ComputePassTimestampWrites {
                    query_set: &t.set,
                    beginning_of_pass_write_index: Some(2 * slot),
                    end_of_pass_write_index: Some(2 * slot + 1),
                })
            }
            _ => None,
        };
        let mut pass = self
            .encoder
            .begin_compute_pass(&wgpu::ComputePassDescriptor {
                label: Some(self.stage.unwrap_or(&kernel.name)),
                timestamp_writes,
            });
        pass.set_pipeline(&bindings.pipeline);
        for (g, bg) in &bindings.groups {
            pass.set_bind_group(*g, bg, &[]);
        }
        pass.dispatch_workgroups(groups.0, groups.1, groups.2);
    }

    /// Names the dispatches that follow by `stage` (None: by their kernel).
    pub fn set_stage(&mut self, stage: Option<&'static str>) {
        self.stage = stage;
    }

    pub fn copy(&mut self, src: &wgpu::Buffer, dst: &wgpu::Buffer, bytes: u64) {
        if bytes > 0 {
            self.encoder.copy_buffer_to_buffer(src, 0, dst, 0, bytes);
        }
    }

    pub fn copy_range(
        &mut self,
        src: &wgpu::Buffer,
        so: u64,
        dst: &wgpu::Buffer,
        d_o: u64,
        bytes: u64,
    ) {
        if bytes > 0 {
            self.encoder.copy_buffer_to_buffer(src, so, dst, d_o, bytes);
        }
    }

    pub fn clear(&mut self, buf: &wgpu::Buffer) {
        self.encoder.clear_buffer(buf, 0, None);
    }

    pub fn encoder(&mut self) -> &mut wgpu::CommandEncoder {
        &mut self.encoder
    }

    /// Submits the work. When timing, it waits for the work and adds its kernel times to the
    /// timer's profile.
    pub fn submit(self) {
        let Recorder {
            gpu,
            mut encoder,
            timer,
            labels,
            ..
        } = self;
        let n = labels.len() as u32;
        let timing = timer.and_then(|t| t.timing.as_ref().map(|x| (t, x)));
        if let (Some((_, t)), true) = (timing, n > 0) {
            encoder.resolve_query_set(&t.set, 0..2 * n, &t.resolve, 0);
            encoder.copy_buffer_to_buffer(&t.resolve, 0, &t.readback, 0, 16 * n as u64);
        }
        gpu.queue.submit(Some(encoder.finish()));
        let (Some((timer, t)), true) = (timing, n > 0) else {
            return;
        };
        let stamps: Vec<u64> = super::buffer::map_read(gpu, &t.readback, 16 * n as u64);
        let mut profile = timer.profile.borrow_mut();
        for (i, name) in labels.iter().enumerate() {
            let dt =
                stamps[2 * i + 1].saturating_sub(stamps[2 * i]) as f64 * timer.period_ns * 1e-9;
            let e = profile.kernels.entry(name.clone()).or_default();
            e.0 += 1;
            e.1 += dt;
        }
    }
}
