//! `ebweld info` and `ebweld check`: what the machine offers and what a case will cost.

use ebweld::{case, estimate, gpu::Gpu, Error};

pub fn info(json: bool) -> Result<(), Error> {
    let list = ebweld::gpu::context::list_adapters();
    if json {
        println!("{}", serde_json::to_string_pretty(&list).unwrap());
        return Ok(());
    }
    if list.is_empty() {
        return Err(Gpu::open(None).err().unwrap());
    }
    for (i, a) in list.iter().enumerate() {
        let note = if !a.usable {
            " (not used: ebweld does not compute on the GL backend)"
        } else if i == 0 {
            " (default)"
        } else {
            ""
        };
        println!("adapter {i}{note}: {}", a.name);
        println!("  backend:                  {}", a.backend);
        println!("  device type:              {}", a.device_type);
        println!("  driver:                   {} {}", a.driver, a.driver_info);
        println!(
            "  max buffer size:          {} MiB",
            a.max_buffer_size >> 20
        );
        println!(
            "  max storage binding size: {} MiB",
            a.max_storage_buffer_binding_size >> 20
        );
        println!(
            "  workgroup size limits:    {:?}, {} invocations, {} per dimension, {} B shared",
            a.max_compute_workgroup_size,
            a.max_compute_invocations_per_workgroup,
            a.max_compute_workgroups_per_dimension,
            a.max_compute_workgroup_storage_size
        );
        println!(
            "  storage buffers / stage:  {}",
            a.max_storage_buffers_per_shader_stage
        );
        println!("  timestamp queries:        {}", a.timestamp_query);
    }
    Ok(())
}

pub fn check(path: &str, set: &[String]) -> Result<(), Error> {
    let text = ebweld::study::case_text(path, set)?;
    let c = case::from_str(&text, path)?;
    println!("{path}: valid");
    if let Some(t) = &c.spec.title {
        println!("  title: {t}");
    }
    let l = c.domain_length();
    println!(
        "  domain: {:.4} x {:.4} x {:.4} mm, periodic: {}{}",
        l[0] * 1e3,
        l[1] * 1e3,
        l[2] * 1e3,
        if c.spec.domain.periodic.is_empty() {
            "none".to_owned()
        } else {
            c.spec.domain.periodic.join(", ")
        },
        if c.layer().is_some() {
            ", planar (2D: one layer in y, the 2D kernel)"
        } else {
            ""
        }
    );
    println!(
        "  dx = {:.4} mm, h = {:.4} mm ({} x dx)",
        c.dx() * 1e3,
        c.h * 1e3,
        c.spec.numerics.h_over_dx
    );
    print_bodies(&c);
    println!("  particles: {}", c.particles());
    print_memory(&c)?;
    let p = &c.spec.physics;
    println!(
        "  physics: conduction {}, flow {}, gravity {}, vapour {:?}",
        p.conduction, p.flow, c.gravity, p.vapour
    );
    if p.conduction {
        let dt = estimate::heat_dt(&c);
        let steps = (c.spec.numerics.end_time / dt).ceil();
        let end = c.spec.numerics.end_time;
        match c.spec.numerics.heat_dt {
            Some(_) => println!("  heat step: {dt:.4e} s (heat_dt), {steps} steps to {end} s"),
            None => println!(
                "  heat step: at most {dt:.4e} s (stability and beam travel), so at least {steps} \
                 steps to {end} s; within that, time_error = {} chooses each step ({})",
                c.spec.numerics.time_error,
                c.spec.numerics.time_scheme.label()
            ),
        }
    }
    if p.flow {
        let dt = estimate::flow_dt(&c);
        println!(
            "  flow step at rest: {:.4e} s (sound speed {:.3} m/s, Courant {}), ~{} steps; \
             artificial viscosity alpha {:.3}",
            dt,
            estimate::sound_speed(&c),
            c.spec.numerics.courant,
            (c.spec.numerics.end_time / dt).ceil(),
            c.spec.flow.alpha()
        );
        if c.spec.flow.physical_melt() {
            print_capillary_compression(&c);
        }
    }
    if let Some(b) = c.beam() {
        println!(
            "  beam: {} W x {} absorbed, {} mm/s, spot radius {} mm ({:.2} spacings), depth {} mm; \
             where the cone's metal has boiled off: \"{}\"",
            b.power,
            b.efficiency,
            b.speed * 1e3,
            b.spot_radius * 1e3,
            c.cone_radius_spacings().unwrap_or_default(),
            b.depth * 1e3,
            b.void.name()
        );
        if b.refine > 0 {
            println!(
                "  beam.refine = {}: the metal within {} mm of y = {} mm (out to its bodies' \
                 lattice lines) refined along the beam's path",
                b.refine,
                b.refine_half_width() * 1e3,
                b.start[1] * 1e3
            );
        }
        println!(
            "  weld answers: the fusion field read by \"{}\" (weld.reading)",
            c.spec.weld.reading.name()
        );
        if let Some(w) = c.narrow_cone_warning() {
            println!("  warning: {w}");
        }
    }
    Ok(())
}

/// Under the "metal" model: how far the density swings under the capillary pressure at the
/// curvature's clamp, 2 sigma / h, against rho c0^2 (the equation of state's stiffness near
/// rest), for each material that can flow at its lightest liquid density and largest surface
/// tension (as the step's capillary limit takes them): weakly compressible flow assumes about
/// 1%. Above that the melt compresses and rebounds (the slot bridge of tests/suite/flow_melt.rs
/// at 10 m/s: 6.2%, its melt 14% denser over the slot; it now runs at the speed advised here).
fn print_capillary_compression(c: &case::Case) {
    use ebweld::flow::gpu_types::{flowing_melts, WEAKLY_COMPRESSIBLE_SWING};
    let c0 = estimate::sound_speed(c);
    for melt in flowing_melts(c) {
        if melt.surface_tension <= 0.0 {
            continue;
        }
        let pressure = melt.capillary_pressure(c.h);
        let swing = pressure / (melt.density * c0 * c0);
        let advice = if swing > WEAKLY_COMPRESSIBLE_SWING {
            format!(
                ": above the 1% weakly compressible flow assumes; flow.sound_speed = {:.1} m/s \
                 brings it to 1%",
                melt.capillary_sound_speed(c.h, WEAKLY_COMPRESSIBLE_SWING)
            )
        } else {
            String::new()
        };
        println!(
            "  {}: capillary pressure at the curvature's clamp (2 sigma / h) {:.3} kPa, a \
             density swing of {:.1}% at the sound speed{advice}",
            melt.material.name,
            pressure * 1e-3,
            swing * 100.0
        );
    }
}

/// Each body: its particles, lattice, material, temperature; a spacing stretched to fit.
fn print_bodies(c: &case::Case) {
    for b in &c.bodies {
        let mut extra = String::new();
        if let Some(t) = b.fixed_temperature {
            extra += &format!(", held at {t} K");
        }
        if b.rigid {
            extra += ", rigid";
        }
        if b.level > 0 {
            extra += &format!(
                ", refine = {}: spacing and h / {}",
                b.level,
                1u32 << b.level
            );
        }
        println!(
            "  {}: {} particles ({} x {} x {}), {}, {} K{}",
            b.name,
            b.particles(),
            b.counts[0],
            b.counts[1],
            b.counts[2],
            c.materials[b.material].name,
            b.initial_temperature,
            extra
        );
        let nominal = c.dx() * case::level_scale(b.level);
        let dev = b
            .spacing
            .iter()
            .map(|s| (s / nominal - 1.0).abs())
            .fold(0.0, f64::max);
        if dev > 0.01 {
            let of = if b.level > 0 { "its spacing" } else { "dx" };
            println!(
                "    lattice spacing {:.4?} mm differs from {of} by {:.1}% to fit the body",
                b.spacing.map(|s| s * 1e3),
                dev * 100.0
            );
        }
    }
}

/// What the run would hold on the GPU, and whether the adapter a run would take can bind it.
fn print_memory(c: &case::Case) -> Result<(), Error> {
    let mib = |b: u64| b as f64 / (1u64 << 20) as f64;
    let total = estimate::gpu_memory_bytes(c);
    println!(
        "  GPU memory estimate: {:.1} MiB, {:.0} B per particle (per-particle arrays and their \
         neighbour-list entries); while pictures are drawn up to {:.1} MiB more",
        mib(total),
        total as f64 / c.particles().max(1) as f64,
        mib(estimate::picture_bytes(c))
    );
    // Against the adapter a run would take, where there is one (`check` needs none).
    let adapters = ebweld::gpu::context::list_adapters();
    if let Some(a) = adapters.first() {
        let mut limits = wgpu::Limits {
            max_buffer_size: a.max_buffer_size,
            max_storage_buffer_binding_size: a.max_storage_buffer_binding_size,
            ..wgpu::Limits::default()
        };
        if let Ok(spec) = std::env::var(ebweld::gpu::context::LIMITS_ENV) {
            ebweld::gpu::context::lower_limits(&mut limits, &spec)?;
        }
        estimate::check_fits(c, &limits)?;
        let bind = limits
            .max_storage_buffer_binding_size
            .min(limits.max_buffer_size);
        println!(
            "  fits {}: it binds {:.1} MiB in one array, two ranges of it a per-particle array, so up to {} particles (the neighbour list is paged)",
            a.name,
            mib(bind),
            estimate::most_particles(&limits)
        );
    }
    Ok(())
}
