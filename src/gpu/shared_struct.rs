//! Structs that Rust and WGSL share, declared once in Rust.
//!
//! `shared_struct! { pub struct Name as "WgslName" { pub field: f32, ... } }` declares the Rust
//! struct (`repr(C)`, `Pod`), and build.rs reads the same declaration from the source and
//! writes its WGSL twin (field names, types and doc comments) into the prelude that the shader
//! composer puts at the top of every stage. So a new field is one line in Rust; the WGSL has it
//! by the same name. Field types: `f32`, `u32`, `i32` and arrays `[T; 2..4]` (WGSL `vecN<T>`).
//! The layout test (`assert_shared_layout`) checks each member's offset by name against the
//! parsed WGSL, so a generator mistake or a padding rule broken fails a test.

/// A struct declared with `shared_struct!`.
pub trait SharedStruct: bytemuck::Pod {
    /// the WGSL struct's name
    const WGSL_NAME: &'static str;
    /// (field name, byte offset) of every field, in order
    fn fields() -> Vec<(&'static str, u32)>;
}

#[macro_export]
macro_rules! shared_struct {
    (
        $(#[$meta:meta])*
        pub struct $name:ident as $wgsl:literal {
            $($(#[$fmeta:meta])* pub $field:ident : $ty:ty),* $(,)?
        }
    ) => {
        $(#[$meta])*
        #[repr(C)]
        #[derive(Clone, Copy, Debug, Default, bytemuck::Pod, bytemuck::Zeroable)]
        pub struct $name {
            $($(#[$fmeta])* pub $field: $ty),*
        }
        impl $crate::gpu::shared_struct::SharedStruct for $name {
            const WGSL_NAME: &'static str = $wgsl;
            fn fields() -> Vec<(&'static str, u32)> {
                vec![$((stringify!($field), std::mem::offset_of!($name, $field) as u32)),*]
            }
        }
    };
}

/// The WGSL declarations of every shared struct (written by build.rs).
pub const WGSL: &str = include_str!(concat!(env!("OUT_DIR"), "/shared_structs.wgsl"));

/// Checks that `T` and its generated WGSL struct, as the composed `stage` declares it, have the
/// same size and each field at the same offset.
pub fn assert_shared_layout<T: SharedStruct>(stage: &str) {
    let wgsl = super::layout::wgsl_struct(stage, T::WGSL_NAME);
    let name = std::any::type_name::<T>();
    if let Err(e) = super::layout::compare(
        name,
        std::mem::size_of::<T>() as u32,
        &T::fields(),
        T::WGSL_NAME,
        &wgsl,
    ) {
        panic!("{e}");
    }
    println!("{name} matches WGSL {} ({} bytes)", T::WGSL_NAME, wgsl.0);
}
