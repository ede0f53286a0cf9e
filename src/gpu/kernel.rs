//! Compute kernels: one WGSL stage compiled into a pipeline, with its resources bound by name.
//!
//! The shader owns its binding list: we read it back from the parsed module (naga), so Rust never
//! keeps a hand-written copy of group and binding numbers.

use super::{dispatch, shaders, Gpu};
use std::collections::BTreeMap;

#[derive(Debug, Clone)]
struct BindingSlot {
    name: String,
    group: u32,
    binding: u32,
}

/// One compiled form of a stage: its pipeline and the bindings it uses.
struct Variant {
    pipeline: wgpu::ComputePipeline,
    slots: Vec<BindingSlot>,
}

/// A compute pipeline with the names of its bindings. A stage that indexes per-particle arrays
/// has a second form, compiled the first time a binding needs it: the arrays in two ranges
/// (gpu::paging); every run whose arrays fit one binding keeps the plain form.
pub struct Kernel {
    pub name: String,
    plain: Variant,
    paged: std::cell::OnceCell<Variant>,
    constants: Vec<(String, f64)>,
    pub workgroup_size: u32,
}

/// A resource given to a kernel: a whole buffer or a byte range of one.
#[derive(Clone, Copy)]
pub enum Res<'a> {
    Buf(&'a wgpu::Buffer),
    Range(&'a wgpu::Buffer, u64, u64),
}

impl<'a> From<&'a wgpu::Buffer> for Res<'a> {
    fn from(b: &'a wgpu::Buffer) -> Self {
        Res::Buf(b)
    }
}

/// Parses a composed stage (its paged form: gpu::paging) and returns the module, or the
/// parse/validation error as text.
pub fn parse_and_validate(stage: &str) -> Result<wgpu::naga::Module, String> {
    validate_source(stage, &shaders::compose(stage))
}

/// The same for composed source `src` of `stage`.
pub fn validate_source(stage: &str, src: &str) -> Result<wgpu::naga::Module, String> {
    use wgpu::naga;
    let module = naga::front::wgsl::parse_str(src).map_err(|e| e.emit_to_string(src))?;
    let mut v = naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::empty(),
    );
    v.validate(&module)
        .map_err(|e| format!("{stage}: {}", e.emit_to_string(src)))?;
    Ok(module)
}

/// A compute pipeline for `src` (composed `stage`) with its `override` constants.
fn compile(gpu: &Gpu, stage: &str, src: &str, constants: &[(&str, f64)]) -> wgpu::ComputePipeline {
    let sm = gpu
        .device
        .create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some(stage),
            source: wgpu::ShaderSource::Wgsl(src.into()),
        });
    gpu.device
        .create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
            label: Some(stage),
            layout: None,
            module: &sm,
            entry_point: Some("main"),
            compilation_options: wgpu::PipelineCompilationOptions {
                constants,
                zero_initialize_workgroup_memory: false,
            },
            cache: None,
        })
}

/// The resource globals the entry point `main` uses, directly or through the functions it
/// calls: exactly the bindings wgpu's automatic layout will hold.
fn used_slots(module: &wgpu::naga::Module) -> Vec<BindingSlot> {
    use std::collections::BTreeSet;
    use wgpu::naga::{Block, Expression, Function, Handle, Statement};
    fn calls(block: &Block, out: &mut Vec<Handle<Function>>) {
        for st in block.iter() {
            match st {
                Statement::Call { function, .. } => out.push(*function),
                Statement::Block(b) => calls(b, out),
                Statement::If { accept, reject, .. } => {
                    calls(accept, out);
                    calls(reject, out);
                }
                Statement::Loop {
                    body, continuing, ..
                } => {
                    calls(body, out);
                    calls(continuing, out);
                }
                Statement::Switch { cases, .. } => {
                    for c in cases {
                        calls(&c.body, out);
                    }
                }
                _ => {}
            }
        }
    }
    let ep = module.entry_points.iter().find(|e| e.name == "main");
    let Some(ep) = ep else { return Vec::new() };
    let mut used = BTreeSet::new();
    let mut seen = BTreeSet::new();
    let mut stack: Vec<&Function> = vec![&ep.function];
    while let Some(f) = stack.pop() {
        for (_, e) in f.expressions.iter() {
            if let Expression::GlobalVariable(h) = e {
                used.insert(*h);
            }
        }
        let mut called = Vec::new();
        calls(&f.body, &mut called);
        for h in called {
            if seen.insert(h) {
                stack.push(&module.functions[h]);
            }
        }
    }
    module
        .global_variables
        .iter()
        .filter(|(h, _)| used.contains(h))
        .filter_map(|(_, g)| {
            g.binding.as_ref().map(|b| BindingSlot {
                name: g.name.clone().unwrap_or_default(),
                group: b.group,
                binding: b.binding,
            })
        })
        .collect()
}

impl Kernel {
    /// Compiles `stage` (a file under `shaders/`) with entry point `main`; `constants` set its
    /// `override` declarations.
    pub fn new(gpu: &Gpu, stage: &str, constants: &[(&str, f64)]) -> Kernel {
        let src = shaders::compose_plain(stage);
        let module = validate_source(stage, &src).unwrap_or_else(|e| panic!("shader {stage}: {e}"));
        let ep = module
            .entry_points
            .iter()
            .find(|e| e.name == "main")
            .unwrap_or_else(|| panic!("shader {stage} has no entry point main"));
        let workgroup_size = ep.workgroup_size.iter().product();
        let plain = Variant {
            pipeline: compile(gpu, stage, &src, constants),
            slots: used_slots(&module),
        };
        Kernel {
            name: stage.to_owned(),
            plain,
            paged: std::cell::OnceCell::new(),
            constants: constants
                .iter()
                .map(|(k, v)| ((*k).to_owned(), *v))
                .collect(),
            workgroup_size,
        }
    }

    /// The paged form (gpu::paging), compiled on first use.
    fn paged(&self, gpu: &Gpu) -> &Variant {
        self.paged.get_or_init(|| {
            let src = shaders::compose(&self.name);
            let module = validate_source(&self.name, &src)
                .unwrap_or_else(|e| panic!("shader {}: {e}", self.name));
            let mut constants: Vec<(&str, f64)> = self
                .constants
                .iter()
                .map(|(k, v)| (k.as_str(), *v))
                .collect();
            constants.push(("PAGE_SPLIT", gpu.page_split() as f64));
            Variant {
                pipeline: compile(gpu, &self.name, &src, &constants),
                slots: used_slots(&module),
            }
        })
    }

    /// Bind groups for every group the shader uses, from a pool of (name, resource) pairs:
    /// each binding the shader uses takes the resource of its name; others in the pool are
    /// ignored. A binding with no resource in the pool is a programming error. Where a paged
    /// array's buffer passes one binding, the paged form binds it in two ranges.
    pub fn bind(&self, gpu: &Gpu, resources: &[(&str, Res)]) -> Bindings {
        let find = |name: &str| {
            resources
                .iter()
                .find(|(n, _)| *n == name)
                .unwrap_or_else(|| panic!("kernel {}: binding {name:?} not given", self.name))
                .1
        };
        let split = gpu.page_split();
        let too_big = |name: &str| {
            super::paging::PAGED.contains(&name)
                && matches!(find(name), Res::Buf(b) if b.size() > split)
        };
        let paged = self.plain.slots.iter().any(|s| too_big(&s.name));
        let variant = if paged { self.paged(gpu) } else { &self.plain };
        let mut groups: BTreeMap<u32, Vec<wgpu::BindGroupEntry>> = BTreeMap::new();
        for s in &variant.slots {
            // A paged array's two ranges come from the one buffer the pool names.
            let res = if let Some(base) = super::paging::base_of_hi(&s.name) {
                match find(base) {
                    Res::Buf(b) if b.size() > split => Res::Range(b, split, b.size() - split),
                    // Never read: the whole array lies under the split.
                    Res::Buf(b) => Res::Range(b, 0, b.size().min(16)),
                    Res::Range(..) => panic!("kernel {}: paged {base} given as a range", self.name),
                }
            } else {
                match find(&s.name) {
                    Res::Buf(b) if paged && too_big(&s.name) => Res::Range(b, 0, split),
                    r => r,
                }
            };
            let resource = match res {
                Res::Buf(b) => b.as_entire_binding(),
                Res::Range(b, offset, size) => wgpu::BindingResource::Buffer(wgpu::BufferBinding {
                    buffer: b,
                    offset,
                    size: std::num::NonZeroU64::new(size),
                }),
            };
            groups
                .entry(s.group)
                .or_default()
                .push(wgpu::BindGroupEntry {
                    binding: s.binding,
                    resource,
                });
        }
        let groups = groups
            .into_iter()
            .map(|(g, entries)| {
                let layout = variant.pipeline.get_bind_group_layout(g);
                let bg = gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
                    label: Some(&self.name),
                    layout: &layout,
                    entries: &entries,
                });
                (g, bg)
            })
            .collect();
        Bindings {
            groups,
            pipeline: variant.pipeline.clone(),
        }
    }

    /// Workgroup counts to cover `items` threads.
    pub fn groups_for(&self, gpu: &Gpu, items: u32) -> (u32, u32) {
        dispatch::workgroups(
            items,
            self.workgroup_size,
            gpu.limits.max_compute_workgroups_per_dimension,
        )
    }
}

/// The bind groups of one kernel invocation.
pub struct Bindings {
    pub(super) groups: Vec<(u32, wgpu::BindGroup)>,
    /// the kernel's form these groups were made for
    pub(super) pipeline: wgpu::ComputePipeline,
}
