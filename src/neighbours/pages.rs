//! The pages of a neighbour list and of its per-pair arrays: a list longer than one storage
//! binding is split into chunks of particles, each on a page (buffer) of its own, and every
//! per-pair array has a page for each of the list's (neighbours/list.rs).

use super::list::NeighbourList;
use crate::gpu::{buffer, Gpu};
use crate::sizes;

/// Largest bytes per entry of a per-pair array: pages are sized so that such an array's page
/// fits one buffer.
pub const MAX_PAIR_BYTES: u64 = 4;

/// One buffer of list entries.
pub(super) struct Page {
    pub(super) buf: wgpu::Buffer,
    /// entries it holds
    pub(super) capacity: u64,
}

pub(super) fn page_label(base: &str, k: usize) -> String {
    if k == 0 {
        base.to_owned()
    } else {
        format!("{base} page {k}")
    }
}

/// A per-pair array (one value per list entry) on the same pages as the list.
pub struct PairArray {
    label: &'static str,
    pub(super) bytes_per_entry: u64,
    pub(super) pages: Vec<wgpu::Buffer>,
}

impl PairArray {
    /// An empty array of the size table's kind `a` (pages are made by `fit`).
    pub fn new(gpu: &Gpu, a: &sizes::Array) -> PairArray {
        assert!(a.bytes <= MAX_PAIR_BYTES && a.bytes.is_multiple_of(4));
        PairArray {
            label: a.label,
            bytes_per_entry: a.bytes,
            pages: vec![a.zeroed(gpu, 1)],
        }
    }

    /// Gives every page of `list` a page here at least as large; true when any was remade
    /// (its values are then undefined).
    pub fn fit(&mut self, gpu: &Gpu, list: &NeighbourList) -> bool {
        let mut changed = false;
        for (k, p) in list.pages.iter().enumerate() {
            let bytes = p.capacity * self.bytes_per_entry;
            if k >= self.pages.len() || self.pages[k].size() < bytes {
                let b = buffer::storage_zeroed(gpu, &page_label(self.label, k), bytes);
                if k < self.pages.len() {
                    self.pages[k] = b;
                } else {
                    self.pages.push(b);
                }
                changed = true;
            }
        }
        for k in list.pages.len()..self.pages.len() {
            gpu.forget_storage(&page_label(self.label, k));
        }
        self.pages.truncate(list.pages.len());
        changed
    }
}

pub(super) fn new_page(gpu: &Gpu, k: usize, capacity: u64) -> Page {
    Page {
        buf: buffer::storage_zeroed(
            gpu,
            &page_label(sizes::NBR_LIST.label, k),
            sizes::NBR_LIST.bytes_for(capacity),
        ),
        capacity,
    }
}
