//! What a case will cost before it runs: memory, and (from `case::steps`, re-exported) its
//! time steps and sound speed.

pub use crate::case::steps::{
    expected_velocity, flow_dt, heat_dt, heat_dt_and_limit, sound_speed, HeatStepLimit, GRAVITY,
};
use crate::case::Case;

/// Tait exponent of the liquid.
pub const TAIT_GAMMA: f64 = 7.0;

/// Neighbours of an interior lattice particle within the kernel support 2h.
pub fn lattice_neighbours(h_over_dx: f64) -> u64 {
    let n = (2.0 * h_over_dx).ceil() as i64;
    let r2 = (2.0 * h_over_dx).powi(2);
    let mut c = 0;
    for i in -n..=n {
        for j in -n..=n {
            for k in -n..=n {
                let d2 = (i * i + j * j + k * k) as f64;
                if d2 > 0.0 && d2 < r2 {
                    c += 1;
                }
            }
        }
    }
    c
}

/// Bytes of GPU storage a case needs: the size table's arrays (`sizes`) for its particles,
/// its neighbour-list entries (at the list's first capacity) and its grid cells.
pub fn gpu_memory_bytes(case: &Case) -> u64 {
    let n = case.particles();
    let flow = case.spec.physics.flow;
    let radius = case.list_radius();
    let pairs =
        crate::neighbours::list_entries_per_particle(radius, case.dx(), case.layer().is_some())
            as u64;
    let melt = flow && case.spec.flow.physical_melt();
    let cells: u64 = crate::neighbours::cell_dims(case.domain_length(), radius)
        .iter()
        .product();
    crate::sizes::total_bytes(n, n * pairs, cells, flow, melt)
}

/// Bytes the pictures hold while they are drawn (released after each set): the per-particle
/// fields they average (16 B a particle) and the samples of the largest view (32 B a pixel, at
/// most the whole picture).
pub fn picture_bytes(case: &Case) -> u64 {
    if !case.spec.output.slices {
        return 0;
    }
    let w = case.spec.output.image_width as u64;
    case.particles() * 16 + w * (w * 3 / 4) * 32
}

/// The most particles an adapter with these limits takes: the widest per-particle arrays are
/// bound in two ranges of one buffer (gpu::paging), the others whole; the neighbour list and
/// the per-pair arrays are paged (neighbours/list.rs).
pub fn most_particles(limits: &wgpu::Limits) -> u64 {
    crate::gpu::paging::capacity_bytes(limits) / crate::sizes::widest_per_particle()
}

/// Refuses a case whose per-particle arrays pass what the adapter binds or holds in one buffer,
/// before anything is allocated: the sizes, the adapter's limit and the particle count it
/// allows in the message (exit 4).
pub fn check_fits(case: &Case, limits: &wgpu::Limits) -> crate::Result<()> {
    let n = case.particles();
    let mib = |b: u64| b as f64 / (1u64 << 20) as f64;
    // The widest per-particle arrays are bound in two ranges (gpu::paging); the neighbour
    // list and the per-pair arrays are paged (neighbours/list.rs) and have no such bound.
    let widest = crate::sizes::widest_per_particle();
    let bytes = n * widest;
    let limit = crate::gpu::paging::capacity_bytes(limits);
    let name = if 2 * crate::gpu::paging::split_bytes(limits) <= limits.max_buffer_size {
        "max_storage_buffer_binding_size, two ranges of it"
    } else {
        "max_buffer_size"
    };
    if bytes > limit {
        return Err(crate::Error::Gpu(format!(
            "{n} particles need per-particle arrays of {:.1} MiB ({widest} B a particle) bound in two ranges; this adapter binds {:.1} MiB ({name}): at most {} particles. A coarser numerics.dx, a smaller domain or an adapter with larger bindings",
            mib(bytes),
            mib(limit),
            most_particles(limits)
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_case_past_the_adapters_binding_is_refused_with_its_sizes() {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
        let c =
            crate::case::load(&root.join("cases/iron_nogap_ci.toml").to_string_lossy()).unwrap();
        let mut limits = wgpu::Limits::default();
        assert!(super::check_fits(&c, &limits).is_ok());
        // The widest per-particle array in two bound ranges (gpu::paging), each a multiple of
        // the offset alignment: the binding that holds half of it passes, one alignment less
        // is refused.
        let need = c.particles() * crate::sizes::widest_per_particle();
        let align = u64::from(limits.min_storage_buffer_offset_alignment);
        let half = need.div_ceil(2).div_ceil(align) * align;
        limits.max_storage_buffer_binding_size = half;
        assert!(super::check_fits(&c, &limits).is_ok());
        limits.max_storage_buffer_binding_size = half - align;
        let e = super::check_fits(&c, &limits).unwrap_err();
        println!("{e}");
        assert_eq!(e.exit_code(), 4);
        let most = format!("at most {} particles", 2 * (half - align) / 16);
        assert!(e.to_string().contains("max_storage_buffer_binding_size"));
        assert!(e.to_string().contains(&most), "{e}");
    }

    #[test]
    fn lattice_neighbour_counts() {
        // h = 1.3 dx: radius 2.6 dx holds 80 lattice neighbours.
        assert_eq!(super::lattice_neighbours(1.3), 80);
    }
}
