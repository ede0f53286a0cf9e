//! Checks that a Rust struct shared with WGSL has the size and field offsets the shader's
//! declaration gives (read from the parsed shader, not from a comment). Fields are matched by
//! name, so two fields swapped on one side fail the check even when their types agree.

use wgpu::naga;

/// (size, [(member name, offset)]) of struct `name` in a parsed module.
pub fn struct_in(module: &naga::Module, name: &str) -> Option<(u32, Vec<(String, u32)>)> {
    module.types.iter().find_map(|(_, ty)| match &ty.inner {
        naga::TypeInner::Struct { members, span } if ty.name.as_deref() == Some(name) => Some((
            *span,
            members
                .iter()
                .map(|m| (m.name.clone().unwrap_or_default(), m.offset))
                .collect(),
        )),
        _ => None,
    })
}

/// (size, [(member name, offset)]) of struct `name` as declared in the composed `stage`.
pub fn wgsl_struct(stage: &str, name: &str) -> (u32, Vec<(String, u32)>) {
    let module = super::kernel::parse_and_validate(stage).unwrap();
    struct_in(&module, name).unwrap_or_else(|| panic!("struct {name} not found in shader {stage}"))
}

/// Compares a Rust layout (its size and each named field's offset) with a WGSL one.
pub fn compare(
    rust: &str,
    size: u32,
    fields: &[(&str, u32)],
    wgsl: &str,
    wgsl_layout: &(u32, Vec<(String, u32)>),
) -> Result<(), String> {
    let (wsize, members) = wgsl_layout;
    if size != *wsize {
        return Err(format!(
            "size of {rust} is {size} bytes, WGSL {wgsl} has {wsize}"
        ));
    }
    for (f, off) in fields {
        let w = members
            .iter()
            .find(|m| m.0 == *f)
            .ok_or_else(|| format!("WGSL {wgsl} has no member {f}"))?;
        if *off != w.1 {
            return Err(format!(
                "{rust}.{f} is at byte {off}, WGSL {wgsl}.{f} at byte {}",
                w.1
            ));
        }
    }
    // Every WGSL member must have its Rust counterpart listed: a member left out is a meaning
    // nobody checks.
    if let Some(m) = members.iter().find(|m| !fields.iter().any(|f| f.0 == m.0)) {
        return Err(format!(
            "WGSL {wgsl}.{} is not among the fields of {rust}",
            m.0
        ));
    }
    Ok(())
}

/// Asserts that Rust type `$t` matches WGSL struct `$w` of stage `$stage`: same size, and every
/// member at the offset of the Rust field of the same name.
#[macro_export]
macro_rules! assert_wgsl_layout {
    ($t:ty, $stage:expr, $w:expr, [$($f:ident),* $(,)?]) => {{
        let wgsl = $crate::gpu::layout::wgsl_struct($stage, $w);
        let fields = [$((stringify!($f), std::mem::offset_of!($t, $f) as u32)),*];
        if let Err(e) = $crate::gpu::layout::compare(
            stringify!($t), std::mem::size_of::<$t>() as u32, &fields, $w, &wgsl,
        ) {
            panic!("{e}");
        }
        println!("{} matches WGSL {} ({} bytes)", stringify!($t), $w, wgsl.0);
    }};
}

#[cfg(test)]
mod tests {
    use super::*;

    #[repr(C)]
    struct Right {
        conductivity: f32,
        density: f32,
        spacing: [f32; 2],
    }
    /// The same fields with two of one type swapped.
    #[repr(C)]
    struct Swapped {
        density: f32,
        conductivity: f32,
        spacing: [f32; 2],
    }

    fn offsets<const N: usize>(f: [(&'static str, usize); N]) -> Vec<(&'static str, u32)> {
        f.iter().map(|&(n, o)| (n, o as u32)).collect()
    }

    #[test]
    fn swapped_fields_fail_the_check() {
        let src = "struct Props { conductivity: f32, density: f32, spacing: vec2<f32> }\n\
                   @group(0) @binding(0) var<uniform> props: Props;\n\
                   @compute @workgroup_size(1) fn main() { let x = props.density; }";
        let module = naga::front::wgsl::parse_str(src).unwrap();
        let wgsl = struct_in(&module, "Props").unwrap();
        let right = offsets([
            ("conductivity", std::mem::offset_of!(Right, conductivity)),
            ("density", std::mem::offset_of!(Right, density)),
            ("spacing", std::mem::offset_of!(Right, spacing)),
        ]);
        let swapped = offsets([
            ("conductivity", std::mem::offset_of!(Swapped, conductivity)),
            ("density", std::mem::offset_of!(Swapped, density)),
            ("spacing", std::mem::offset_of!(Swapped, spacing)),
        ]);
        let size = std::mem::size_of::<Right>() as u32;
        assert_eq!(compare("Right", size, &right, "Props", &wgsl), Ok(()));
        let e = compare("Swapped", size, &swapped, "Props", &wgsl).unwrap_err();
        println!("swapped fields: {e}");
        assert!(e.contains("Swapped.conductivity is at byte 4"), "{e}");
        // A WGSL member without its Rust field is refused too.
        let e = compare("Right", size, &right[..2], "Props", &wgsl).unwrap_err();
        assert!(e.contains("spacing"), "{e}");
    }
}
