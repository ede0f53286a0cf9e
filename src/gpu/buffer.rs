//! Buffer creation, upload and readback.

use super::Gpu;
use bytemuck::Pod;
use wgpu::util::DeviceExt;

const STORAGE: wgpu::BufferUsages = wgpu::BufferUsages::STORAGE
    .union(wgpu::BufferUsages::COPY_SRC)
    .union(wgpu::BufferUsages::COPY_DST);

/// A storage buffer holding `data`.
pub fn storage_init<T: Pod>(gpu: &Gpu, label: &str, data: &[T]) -> wgpu::Buffer {
    if data.is_empty() {
        return storage_zeroed(gpu, label, 16);
    }
    gpu.note_storage(label, std::mem::size_of_val(data) as u64);
    gpu.device
        .create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some(label),
            contents: bytemuck::cast_slice(data),
            usage: STORAGE,
        })
}

/// A zero-filled storage buffer of `bytes` (at least 16: one element of any array type).
pub fn storage_zeroed(gpu: &Gpu, label: &str, bytes: u64) -> wgpu::Buffer {
    let size = bytes.max(16).next_multiple_of(4);
    gpu.note_storage(label, size);
    gpu.device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size,
        usage: STORAGE,
        mapped_at_creation: false,
    })
}

/// A uniform buffer holding `value`.
pub fn uniform<T: Pod>(gpu: &Gpu, label: &str, value: &T) -> wgpu::Buffer {
    gpu.device
        .create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some(label),
            contents: bytemuck::bytes_of(value),
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        })
}

pub fn write<T: Pod>(gpu: &Gpu, buf: &wgpu::Buffer, data: &[T]) {
    gpu.queue.write_buffer(buf, 0, bytemuck::cast_slice(data));
}

/// Maps a MAP_READ buffer, copies out `bytes` of it and unmaps it; waits for the GPU.
pub fn map_read<T: Pod>(gpu: &Gpu, buf: &wgpu::Buffer, bytes: u64) -> Vec<T> {
    let slice = buf.slice(0..bytes);
    let (tx, rx) = std::sync::mpsc::channel();
    slice.map_async(wgpu::MapMode::Read, move |r| {
        let _ = tx.send(r);
    });
    gpu.wait();
    match rx.recv() {
        Ok(Ok(())) => {}
        Ok(Err(e)) => gpu.abort(&format!("reading a buffer back failed ({e})")),
        Err(_) => gpu.abort("reading a buffer back failed (no answer from the device)"),
    }
    let out = {
        let view = slice
            .get_mapped_range()
            .unwrap_or_else(|e| gpu.abort(&format!("a mapped buffer could not be read ({e})")));
        bytemuck::cast_slice::<u8, T>(&view).to_vec()
    };
    buf.unmap();
    out
}

/// Reads `count` elements of `T` from `buf` starting at element `first`; waits for the GPU.
pub fn read<T: Pod>(gpu: &Gpu, buf: &wgpu::Buffer, first: u64, count: u64) -> Vec<T> {
    let size = std::mem::size_of::<T>() as u64;
    let bytes = (count * size).next_multiple_of(4);
    if bytes == 0 {
        return Vec::new();
    }
    let staging = gpu.device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("readback"),
        size: bytes,
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let mut enc = gpu
        .device
        .create_command_encoder(&wgpu::CommandEncoderDescriptor { label: None });
    enc.copy_buffer_to_buffer(buf, first * size, &staging, 0, bytes);
    gpu.queue.submit(Some(enc.finish()));
    let mut v: Vec<T> = map_read(gpu, &staging, bytes);
    v.truncate(count as usize);
    v
}

/// Reads a whole buffer of `T`.
pub fn read_all<T: Pod>(gpu: &Gpu, buf: &wgpu::Buffer) -> Vec<T> {
    read(gpu, buf, 0, buf.size() / std::mem::size_of::<T>() as u64)
}

/// A reusable MAP_READ buffer for small, frequent readbacks.
pub struct Staging {
    buf: wgpu::Buffer,
}

impl Staging {
    pub fn new(gpu: &Gpu, bytes: u64) -> Staging {
        Staging {
            buf: gpu.device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("staging"),
                size: bytes.max(4).next_multiple_of(4),
                usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            }),
        }
    }
    pub fn buffer(&self) -> &wgpu::Buffer {
        &self.buf
    }
    /// Waits for the GPU and returns the first `bytes` as `T`.
    pub fn read<T: Pod>(&self, gpu: &Gpu, bytes: u64) -> Vec<T> {
        map_read(gpu, &self.buf, bytes.next_multiple_of(4))
    }
}
