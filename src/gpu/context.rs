//! Adapter choice and device creation.
//!
//! Order of preference: a discrete GPU, then an integrated one, then anything else, with a
//! software adapter (lavapipe, llvmpipe) last. Within one device type Vulkan, Metal and DX12 come
//! before GL. `--adapter SUBSTRING` or `EBWELD_ADAPTER` picks by name instead.

use super::Kernel;
use crate::error::{Error, Result};
use std::cell::RefCell;
use std::collections::HashMap;
use std::rc::Rc;

/// The environment variable that selects an adapter by a substring of its name.
pub const ADAPTER_ENV: &str = "EBWELD_ADAPTER";

/// The developer switch that lowers the device's buffer limits below the adapter's, e.g.
/// `EBWELD_LIMITS=binding=32KiB,buffer=64KiB`: every chunked and paged path then runs on a
/// small case (tests/suite/limits.rs). wgpu enforces the lowered limits like real ones.
pub const LIMITS_ENV: &str = "EBWELD_LIMITS";

/// `binding=SIZE,buffer=SIZE` (either may be left out; SIZE in bytes, or with K, KiB, M, MiB,
/// G, GiB) applied to `limits`; only lowers them.
pub fn lower_limits(limits: &mut wgpu::Limits, spec: &str) -> Result<()> {
    let bad = |why: String| Error::Gpu(format!("{LIMITS_ENV}={spec:?}: {why}"));
    for part in spec.split(',').map(str::trim).filter(|p| !p.is_empty()) {
        let (key, value) = part
            .split_once('=')
            .ok_or_else(|| bad(format!("{part:?} is not KEY=SIZE")))?;
        let value = value.trim();
        let digits = value.trim_end_matches(|c: char| c.is_ascii_alphabetic());
        let scale: u64 = match &value[digits.len()..] {
            "" | "B" => 1,
            "K" | "KiB" => 1 << 10,
            "M" | "MiB" => 1 << 20,
            "G" | "GiB" => 1 << 30,
            other => return Err(bad(format!("unknown unit {other:?} (B, KiB, MiB, GiB)"))),
        };
        let bytes = digits
            .parse::<u64>()
            .map_err(|_| bad(format!("{value:?} is not a size")))?
            * scale;
        // A picture row (32 B a pixel) must fit one binding.
        if bytes < 32 << 10 {
            return Err(bad(format!("{key} = {bytes} B is below 32 KiB")));
        }
        match key.trim() {
            "binding" => {
                limits.max_storage_buffer_binding_size =
                    limits.max_storage_buffer_binding_size.min(bytes)
            }
            "buffer" => limits.max_buffer_size = limits.max_buffer_size.min(bytes),
            other => return Err(bad(format!("unknown limit {other:?} (binding, buffer)"))),
        }
    }
    Ok(())
}

/// One wgpu device with what the rest of the program needs to know about it.
pub struct Gpu {
    pub device: wgpu::Device,
    pub queue: wgpu::Queue,
    pub info: wgpu::AdapterInfo,
    pub limits: wgpu::Limits,
    /// the limits were lowered by `EBWELD_LIMITS`
    pub lowered: bool,
    /// Timestamp queries at pass boundaries are available.
    pub timestamps: bool,
    kernels: RefCell<HashMap<String, Rc<Kernel>>>,
    /// bytes of the storage buffers made, by label (a buffer remade under its label replaces
    /// its entry): what `ebweld check`'s estimate is tested against
    storage: RefCell<HashMap<String, u64>>,
    /// errors the device reported outside any error scope (out of memory, a limit, a lost
    /// device), in order; wgpu's default would panic
    errors: std::sync::Arc<std::sync::Mutex<Vec<String>>>,
}

/// What `ebweld info` prints for one adapter.
#[derive(Debug, Clone, serde::Serialize)]
pub struct AdapterSummary {
    /// false for a GL adapter, which ebweld lists but never opens
    pub usable: bool,
    pub name: String,
    pub backend: String,
    pub device_type: String,
    pub driver: String,
    pub driver_info: String,
    pub max_buffer_size: u64,
    pub max_storage_buffer_binding_size: u64,
    pub max_compute_workgroup_size: [u32; 3],
    pub max_compute_invocations_per_workgroup: u32,
    pub max_compute_workgroups_per_dimension: u32,
    pub max_compute_workgroup_storage_size: u32,
    pub max_storage_buffers_per_shader_stage: u32,
    pub timestamp_query: bool,
}

fn instance() -> wgpu::Instance {
    // Silence lavapipe's harmless complaint about a missing runtime directory.
    if std::env::var_os("XDG_RUNTIME_DIR").is_none() {
        let dir = std::env::temp_dir().join("ebweld-xdg");
        let _ = std::fs::create_dir_all(&dir);
        // SAFETY: set before any other thread of ours exists that could read the environment.
        unsafe { std::env::set_var("XDG_RUNTIME_DIR", dir) };
    }
    let mut desc = wgpu::InstanceDescriptor::new_without_display_handle_from_env();
    if std::env::var_os("WGPU_BACKEND").is_none() {
        desc.backends = wgpu::Backends::PRIMARY | wgpu::Backends::GL;
    }
    wgpu::Instance::new(desc)
}

fn type_rank(t: wgpu::DeviceType) -> u32 {
    match t {
        wgpu::DeviceType::DiscreteGpu => 0,
        wgpu::DeviceType::IntegratedGpu => 1,
        wgpu::DeviceType::VirtualGpu => 2,
        wgpu::DeviceType::Other => 3,
        wgpu::DeviceType::Cpu => 4,
    }
}

fn backend_rank(b: wgpu::Backend) -> u32 {
    u32::from(!usable_backend(b))
}

/// The backends ebweld computes on. wgpu's GL backend is listed but never opened: measured on
/// llvmpipe's GL, the same kernels give other answers (see `Gpu::open_with_limits`).
fn usable_backend(b: wgpu::Backend) -> bool {
    matches!(
        b,
        wgpu::Backend::Vulkan | wgpu::Backend::Metal | wgpu::Backend::Dx12
    )
}

fn all_adapters() -> Vec<wgpu::Adapter> {
    let inst = instance();
    let mut adapters = pollster::block_on(inst.enumerate_adapters(wgpu::Backends::all()));
    adapters.sort_by_key(|a| {
        let i = a.get_info();
        (type_rank(i.device_type), backend_rank(i.backend))
    });
    adapters
}

/// Every adapter wgpu can see, best first.
pub fn list_adapters() -> Vec<AdapterSummary> {
    all_adapters().iter().map(summarize).collect()
}

fn summarize(a: &wgpu::Adapter) -> AdapterSummary {
    let i = a.get_info();
    let l = a.limits();
    AdapterSummary {
        usable: usable_backend(i.backend),
        name: i.name.clone(),
        backend: format!("{:?}", i.backend),
        device_type: format!("{:?}", i.device_type),
        driver: i.driver.clone(),
        driver_info: i.driver_info.clone(),
        max_buffer_size: l.max_buffer_size,
        max_storage_buffer_binding_size: l.max_storage_buffer_binding_size,
        max_compute_workgroup_size: [
            l.max_compute_workgroup_size_x,
            l.max_compute_workgroup_size_y,
            l.max_compute_workgroup_size_z,
        ],
        max_compute_invocations_per_workgroup: l.max_compute_invocations_per_workgroup,
        max_compute_workgroups_per_dimension: l.max_compute_workgroups_per_dimension,
        max_compute_workgroup_storage_size: l.max_compute_workgroup_storage_size,
        max_storage_buffers_per_shader_stage: l.max_storage_buffers_per_shader_stage,
        timestamp_query: a.features().contains(wgpu::Features::TIMESTAMP_QUERY),
    }
}

const NO_ADAPTER_HELP: &str = "no GPU adapter found. ebweld needs a Vulkan, Metal or DX12 \
driver; without a GPU, install the software Vulkan driver lavapipe (Debian/Ubuntu: `sudo apt-get \
install mesa-vulkan-drivers`, Fedora: `mesa-vulkan-drivers`, Arch: `vulkan-swrast`)";

impl Gpu {
    /// Opens the adapter named by `wanted` (a case-insensitive substring of the adapter name),
    /// else by `EBWELD_ADAPTER`, else the best one.
    pub fn open(wanted: Option<&str>) -> Result<Gpu> {
        let lowered = std::env::var(LIMITS_ENV).ok().filter(|s| !s.is_empty());
        Self::open_with_limits(wanted, lowered.as_deref())
    }

    /// As `open`, the buffer limits lowered by `lowered` (the form of `EBWELD_LIMITS`).
    pub fn open_with_limits(wanted: Option<&str>, lowered: Option<&str>) -> Result<Gpu> {
        let env = std::env::var(ADAPTER_ENV).ok().filter(|s| !s.is_empty());
        let wanted = wanted.map(str::to_owned).or(env);
        let (adapters, gl): (Vec<_>, Vec<_>) = all_adapters()
            .into_iter()
            .partition(|a| usable_backend(a.get_info().backend));
        if adapters.is_empty() {
            let help = match gl.first() {
                Some(a) => format!(
                    "only a GL adapter was found ({}), and ebweld does not run on wgpu's GL \
                     backend: its answers differ there (the conduction CI weld's depth 8.85 mm \
                     against 7.92 mm on Vulkan, the beam's deposit per particle 85% off); {}",
                    a.get_info().name,
                    NO_ADAPTER_HELP.trim_start_matches("no GPU adapter found. ")
                ),
                None => NO_ADAPTER_HELP.into(),
            };
            return Err(Error::Gpu(help));
        }
        let adapter = match &wanted {
            Some(w) => {
                let lw = w.to_lowercase();
                adapters
                    .into_iter()
                    .find(|a| a.get_info().name.to_lowercase().contains(&lw))
                    .ok_or_else(|| {
                        let names: Vec<String> =
                            list_adapters().into_iter().map(|s| s.name).collect();
                        Error::Gpu(format!(
                            "no adapter whose name contains {w:?}; available: {}",
                            names.join(", ")
                        ))
                    })?
            }
            None => adapters.into_iter().next().unwrap(),
        };
        Self::from_adapter(adapter, lowered)
    }

    fn from_adapter(adapter: wgpu::Adapter, lowered: Option<&str>) -> Result<Gpu> {
        let info = adapter.get_info();
        // Ask for the adapter's own limits: a real GPU gets its large buffers.
        let mut limits = adapter.limits();
        if let Some(spec) = lowered {
            lower_limits(&mut limits, spec)?;
        }
        let timestamps = adapter.features().contains(wgpu::Features::TIMESTAMP_QUERY);
        let mut features = wgpu::Features::empty();
        if timestamps {
            features |= wgpu::Features::TIMESTAMP_QUERY;
        }
        let desc = wgpu::DeviceDescriptor {
            label: Some("ebweld"),
            required_features: features,
            required_limits: limits.clone(),
            experimental_features: wgpu::ExperimentalFeatures::disabled(),
            memory_hints: wgpu::MemoryHints::Performance,
            trace: wgpu::Trace::Off,
        };
        let (device, queue) = pollster::block_on(adapter.request_device(&desc))
            .map_err(|e| Error::Gpu(format!("could not open {}: {e}", info.name)))?;
        let errors = std::sync::Arc::new(std::sync::Mutex::new(Vec::new()));
        let sink = errors.clone();
        device.on_uncaptured_error(std::sync::Arc::new(move |e: wgpu::Error| {
            if let Ok(mut v) = sink.lock() {
                v.push(e.to_string());
            }
        }));
        let sink = errors.clone();
        device.set_device_lost_callback(move |reason, msg| {
            if let Ok(mut v) = sink.lock() {
                v.push(format!("the device was lost ({reason:?}): {msg}"));
            }
        });
        Ok(Gpu {
            device,
            queue,
            info,
            limits,
            lowered: lowered.is_some(),
            timestamps,
            kernels: RefCell::default(),
            storage: RefCell::default(),
            errors,
        })
    }

    /// "name (backend, type)" for reports.
    pub fn describe(&self) -> String {
        format!(
            "{} ({:?}, {:?})",
            self.info.name, self.info.backend, self.info.device_type
        )
    }

    /// Where a paged per-particle array's second bound range starts (bytes): the most one
    /// binding holds, down to a multiple of the storage offset alignment (gpu::paging).
    pub fn page_split(&self) -> u64 {
        super::paging::split_bytes(&self.limits)
    }

    /// The buffer limits in force, for reports: "binding 128.0 MiB, buffer 256.0 MiB" (and
    /// "lowered by EBWELD_LIMITS" where they were).
    pub fn describe_limits(&self) -> String {
        let mib = |b: u64| b as f64 / (1u64 << 20) as f64;
        format!(
            "storage binding {:.3} MiB, buffer {:.3} MiB{}",
            mib(self.limits.max_storage_buffer_binding_size),
            mib(self.limits.max_buffer_size),
            if self.lowered {
                format!(" (lowered by {LIMITS_ENV})")
            } else {
                String::new()
            }
        )
    }

    /// The kernel of `stage` with `constants` for its overrides, compiled on first use.
    pub fn kernel(&self, stage: &str, constants: &[(&str, f64)]) -> Rc<Kernel> {
        let key = format!("{stage}{constants:?}");
        if let Some(k) = self.kernels.borrow().get(&key) {
            return k.clone();
        }
        let k = Rc::new(Kernel::new(self, stage, constants));
        self.kernels.borrow_mut().insert(key, k.clone());
        k
    }

    /// Waits until all submitted work is done.
    pub(crate) fn note_storage(&self, label: &str, bytes: u64) {
        self.storage.borrow_mut().insert(label.to_owned(), bytes);
    }

    /// A buffer noted under `label` was dropped and not remade.
    pub(crate) fn forget_storage(&self, label: &str) {
        self.storage.borrow_mut().remove(label);
    }

    /// Bytes of storage buffers now held, by label (see the field).
    pub fn storage_bytes(&self) -> Vec<(String, u64)> {
        let mut v: Vec<_> = self
            .storage
            .borrow()
            .iter()
            .map(|(k, v)| (k.clone(), *v))
            .collect();
        v.sort();
        v
    }

    /// The first error the device reported since it opened, as an error (exit 4).
    pub fn check(&self) -> Result<()> {
        self.wait();
        let v = self.errors.lock().map(|v| v.clone()).unwrap_or_default();
        match v.first() {
            None => Ok(()),
            Some(first) => Err(Error::Gpu(format!(
                "{}{}",
                first.trim(),
                if v.len() > 1 {
                    format!(" (and {} more)", v.len() - 1)
                } else {
                    String::new()
                }
            ))),
        }
    }

    /// Stops the program on a device failure that leaves nothing to continue with (a readback
    /// that failed, a buffer past the adapter's limit): the message, exit status 4. The run's
    /// last checkpoint stays on disk.
    pub fn abort(&self, what: &str) -> ! {
        let recorded = self
            .check()
            .err()
            .map(|e| format!(": {e}"))
            .unwrap_or_default();
        eprintln!("error: GPU: {what}{recorded}");
        std::process::exit(4)
    }

    pub fn wait(&self) {
        let _ = self.device.poll(wgpu::PollType::wait_indefinitely());
    }
}

#[cfg(test)]
mod tests {
    use super::lower_limits;

    #[test]
    fn limits_are_lowered_never_raised() {
        let mut l = wgpu::Limits::default();
        let (bind, buf) = (l.max_storage_buffer_binding_size, l.max_buffer_size);
        lower_limits(&mut l, "binding=32KiB, buffer=1M").unwrap();
        assert_eq!(l.max_storage_buffer_binding_size, 32 << 10);
        assert_eq!(l.max_buffer_size, 1 << 20);
        let mut l = wgpu::Limits::default();
        lower_limits(&mut l, "binding=64GiB,buffer=70000000000").unwrap();
        assert_eq!(
            (l.max_storage_buffer_binding_size, l.max_buffer_size),
            (bind, buf)
        );
        for bad in ["binding=1K", "binding=32 KB", "stack=1M", "binding"] {
            let e = lower_limits(&mut wgpu::Limits::default(), bad).unwrap_err();
            println!("{bad:?}: {e}");
            assert!(e.to_string().contains("EBWELD_LIMITS"));
        }
    }
}
