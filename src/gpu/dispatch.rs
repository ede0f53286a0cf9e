//! Workgroup sizes and dispatch counts, computed here and nowhere else.

/// Threads per workgroup of every per-particle kernel (`WG` in WGSL).
pub const WORKGROUP_SIZE: u32 = 64;

/// Threads per workgroup of the reduction and scan kernels (`RWG` in WGSL); also the number of
/// elements one workgroup of the prefix scan handles.
pub const REDUCE_WORKGROUP_SIZE: u32 = 256;

/// Elements each thread of a reduction kernel folds before the workgroup combines them: fewer
/// workgroups, so fewer barriers (costly on CPU adapters). `RSPAN` in WGSL.
pub const REDUCE_SPAN: u32 = 8;

/// Elements one workgroup of a reduction kernel covers.
pub const REDUCE_BLOCK: u32 = REDUCE_WORKGROUP_SIZE * REDUCE_SPAN;

/// Partials a reduction over `n` elements writes (one per workgroup).
pub fn reduce_groups(n: u32) -> u32 {
    n.div_ceil(REDUCE_BLOCK).max(1)
}

/// Workgroup counts (x, y) that cover `items` threads of `wg_size`, split over two dimensions
/// when one would exceed the adapter's per-dimension limit. Shaders recover the linear index as
/// `gid.x + gid.y * num_workgroups.x * wg_size`.
pub fn workgroups(items: u32, wg_size: u32, max_per_dim: u32) -> (u32, u32) {
    let groups = items.div_ceil(wg_size).max(1);
    if groups <= max_per_dim {
        (groups, 1)
    } else {
        let y = groups.div_ceil(max_per_dim);
        (groups.div_ceil(y), y)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn covers_every_item() {
        for &n in &[1u32, 63, 64, 65, 4_194_240, 4_194_305, 100_000_000] {
            let (x, y) = workgroups(n, 64, 65535);
            assert!(x <= 65535 && y <= 65535);
            assert!((x as u64) * (y as u64) * 64 >= n as u64, "n = {n}");
        }
    }
}
