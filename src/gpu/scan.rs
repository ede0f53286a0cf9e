//! Exclusive prefix sum of u32 arrays of any length on the GPU: blocks of RWG elements are
//! scanned in workgroup memory, their totals are scanned the same way (recursively), and each
//! level's offsets are added back.

use super::{buffer, dispatch::REDUCE_WORKGROUP_SIZE as BLOCK, Bindings, Gpu, Kernel, Recorder};

/// The two kernels of the scan, compiled once and shared by every [`Scan`].
pub struct ScanKernels {
    blocks: Kernel,
    add: Kernel,
}

impl ScanKernels {
    pub fn new(gpu: &Gpu) -> ScanKernels {
        ScanKernels {
            blocks: Kernel::new(gpu, "scan_blocks", &[]),
            add: Kernel::new(gpu, "scan_add", &[]),
        }
    }
}

crate::shared_struct! {
    pub struct ScanParams as "ScanParams" {
        /// elements at this level
        pub n: u32,
        pub _pad0: u32,
        pub _pad1: u32,
        pub _pad2: u32,
    }
}

struct Level {
    n: u32,
    _uniform: wgpu::Buffer,
    sums: wgpu::Buffer,
    blocks: Bindings,
    add: Option<Bindings>,
}

/// A prepared scan of the first `n` elements of one buffer, in place.
pub struct Scan {
    levels: Vec<Level>,
}

impl Scan {
    pub fn new(gpu: &Gpu, k: &ScanKernels, data: &wgpu::Buffer, n: u32) -> Scan {
        let mut levels: Vec<Level> = Vec::new();
        let mut len = n;
        loop {
            let blocks = len.div_ceil(BLOCK).max(1);
            let uniform = buffer::uniform(
                gpu,
                "scan params",
                &ScanParams {
                    n: len,
                    ..Default::default()
                },
            );
            let sums = buffer::storage_zeroed(gpu, "scan block sums", blocks as u64 * 4);
            let input = levels.last().map_or(data, |l| &l.sums);
            let b = k.blocks.bind(
                gpu,
                &[
                    ("sp", (&uniform).into()),
                    ("data", input.into()),
                    ("block_sums", (&sums).into()),
                ],
            );
            let add = (blocks > 1).then(|| {
                k.add.bind(
                    gpu,
                    &[
                        ("sp", (&uniform).into()),
                        ("data", input.into()),
                        ("block_sums", (&sums).into()),
                    ],
                )
            });
            levels.push(Level {
                n: len,
                _uniform: uniform,
                sums,
                blocks: b,
                add,
            });
            if blocks == 1 {
                break;
            }
            len = blocks;
        }
        Scan { levels }
    }

    pub fn record(&self, rec: &mut Recorder, k: &ScanKernels) {
        for l in &self.levels {
            rec.dispatch(&k.blocks, &l.blocks, l.n);
        }
        for l in self.levels.iter().rev() {
            if let Some(add) = &l.add {
                rec.dispatch(&k.add, add, l.n);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn layout_matches_wgsl() {
        crate::gpu::shared_struct::assert_shared_layout::<super::ScanParams>("scan_blocks");
    }
}
