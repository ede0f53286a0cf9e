//! The GPU runtime: device, kernels, buffers, recording and timing.

pub mod buffer;
pub mod context;
pub mod dispatch;
pub mod kernel;
pub mod layout;
pub mod paging;
pub mod recorder;
pub mod scan;
pub mod shaders;
pub mod shared_struct;
pub mod stages;

pub use context::Gpu;
pub use kernel::{Bindings, Kernel, Res};
pub use recorder::{Profile, Recorder, Timer};
