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

/// A compute pipeline with the names of its bindings.
pub struct Kernel {
    pub name: String,
    pipeline: wgpu::ComputePipeline,
    slots: Vec<BindingSlot>,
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

/// Parses a composed stage and returns the module, or the parse/validation error as text.
pub fn parse_and_validate(stage: &str) -> Result<wgpu::naga::Module, String> {
    use wgpu::naga;
    let src = shaders::compose(stage);
    let module = naga::front::wgsl::parse_str(&src).map_err(|e| e.emit_to_string(&src))?;
    let mut v = naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::empty(),
    );
    v.validate(&module)
        .map_err(|e| format!("{stage}: {}", e.emit_to_string(&src)))?;
    Ok(module)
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
        let module = parse_and_validate(stage).unwrap_or_else(|e| panic!("shader {stage}: {e}"));
        let ep = module
            .entry_points
            .iter()
            .find(|e| e.name == "main")
            .unwrap_or_else(|| panic!("shader {stage} has no entry point main"));
        let workgroup_size = ep.workgroup_size.iter().product();
        let slots = used_slots(&module);
        let src = shaders::compose(stage);
        let sm = gpu
            .device
            .create_shader_module(wgpu::ShaderModuleDescriptor {
                label: Some(stage),
                source: wgpu::ShaderSource::Wgsl(src.into()),
            });
        let pipeline = gpu
            .device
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
            });
        Kernel {
            name: stage.to_owned(),
            pipeline,
            slots,
            workgroup_size,
        }
    }

    /// Bind groups for every group the shader uses, from a pool of (name, resource) pairs:
    /// each binding the shader uses takes the resource of its name; others in the pool are
    /// ignored. A binding with no resource in the pool is a programming error.
    pub fn bind(&self, gpu: &Gpu, resources: &[(&str, Res)]) -> Bindings {
        let mut groups: BTreeMap<u32, Vec<wgpu::BindGroupEntry>> = BTreeMap::new();
        for s in &self.slots {
            let res = resources
                .iter()
                .find(|(n, _)| *n == s.name)
                .unwrap_or_else(|| panic!("kernel {}: binding {:?} not given", self.name, s.name))
                .1;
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
                let layout = self.pipeline.get_bind_group_layout(g);
                let bg = gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
                    label: Some(&self.name),
                    layout: &layout,
                    entries: &entries,
                });
                (g, bg)
            })
            .collect();
        Bindings { groups }
    }

    pub(super) fn pipeline(&self) -> &wgpu::ComputePipeline {
        &self.pipeline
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
}
