//! Checks that a Rust struct shared with WGSL has the size and field offsets the shader's
//! declaration gives (read from the parsed shader, not from a comment).

/// (size, [(member name, offset)]) of struct `name` as declared in the composed `stage`.
pub fn wgsl_struct(stage: &str, name: &str) -> (u32, Vec<(String, u32)>) {
    use wgpu::naga::TypeInner;
    let module = super::kernel::parse_and_validate(stage).unwrap();
    for (_, ty) in module.types.iter() {
        if ty.name.as_deref() == Some(name) {
            if let TypeInner::Struct { members, span } = &ty.inner {
                let m = members
                    .iter()
                    .map(|m| (m.name.clone().unwrap_or_default(), m.offset))
                    .collect();
                return (*span, m);
            }
        }
    }
    panic!("struct {name} not found in shader {stage}");
}

/// Asserts that Rust type `$t` matches WGSL struct `$w` of stage `$stage`: same size, and each
/// listed field at the offset WGSL gives the member of the same name.
#[macro_export]
macro_rules! assert_wgsl_layout {
    ($t:ty, $stage:expr, $w:expr, [$($f:ident),* $(,)?]) => {{
        let (size, members) = $crate::gpu::layout::wgsl_struct($stage, $w);
        assert_eq!(std::mem::size_of::<$t>() as u32, size,
            "size of {} vs WGSL {}", stringify!($t), $w);
        $(
            let off = std::mem::offset_of!($t, $f) as u32;
            let w = members.iter().find(|m| m.0 == stringify!($f))
                .unwrap_or_else(|| panic!("WGSL {} has no member {}", $w, stringify!($f)));
            assert_eq!(off, w.1, "offset of {}.{}", stringify!($t), stringify!($f));
        )*
        println!("{} matches WGSL {} ({} bytes)", stringify!($t), $w, size);
    }};
}
