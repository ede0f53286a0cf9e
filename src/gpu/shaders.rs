//! Every WGSL source of the program, and the one place they are composed.
//!
//! A stage file may start with lines `#import NAME`; each pulls in `shaders/shared/NAME.wgsl`
//! once, in the order written (shared files may import others). The composer also prepends the
//! constants that Rust and WGSL must agree on (dispatch sizes here, flags and modes from
//! `shared_constants`) and the structs declared with `shared_struct!`, so they are written only
//! in Rust. Last, the per-particle arrays are split into two bound ranges (`paging`).

use super::dispatch::{REDUCE_SPAN, REDUCE_WORKGROUP_SIZE, WORKGROUP_SIZE};

/// (name, source) of every stage and shared file, found in `shaders/` by build.rs; names are
/// paths under `shaders/` without `.wgsl`.
pub const SOURCES: &[(&str, &str)] = include!(concat!(env!("OUT_DIR"), "/shader_sources.rs"));

fn source(name: &str) -> Option<&'static str> {
    SOURCES.iter().find(|(n, _)| *n == name).map(|(_, s)| *s)
}

/// The full WGSL text of a stage, with its imports resolved and its per-particle arrays in two
/// bound ranges (`paging`; a stage without such arrays is its plain form).
pub fn compose(stage: &str) -> String {
    super::paging::split(&compose_plain(stage))
}

/// The full WGSL text of a stage, with its imports resolved, every array bound whole.
pub fn compose_plain(stage: &str) -> String {
    let mut out = format!(
        "// composed by ebweld from shaders/{stage}.wgsl\nconst WG: u32 = {WORKGROUP_SIZE}u;\nconst RWG: u32 = {REDUCE_WORKGROUP_SIZE}u;\nconst RSPAN: u32 = {REDUCE_SPAN}u;\n"
    );
    out.push_str(&crate::shared_constants::wgsl_prelude());
    out.push_str(super::shared_struct::WGSL);
    let mut seen = Vec::new();
    append(stage, &mut out, &mut seen);
    out
}

fn append(name: &str, out: &mut String, seen: &mut Vec<String>) {
    if seen.iter().any(|s| s == name) {
        return;
    }
    seen.push(name.to_owned());
    let src = source(name).unwrap_or_else(|| panic!("unknown shader source {name:?}"));
    for line in src.lines() {
        if let Some(dep) = line.trim().strip_prefix("#import ") {
            append(&format!("shared/{}", dep.trim()), out, seen);
        } else {
            out.push_str(line);
            out.push('\n');
        }
    }
}

/// Names of the stages (files outside `shared/`).
pub fn stages() -> impl Iterator<Item = &'static str> {
    SOURCES
        .iter()
        .map(|(n, _)| *n)
        .filter(|n| !n.starts_with("shared/"))
}

#[cfg(test)]
mod tests {
    /// Every stage composes, parses and validates (naga), without a device: its plain form
    /// and its paged one (gpu::paging).
    #[test]
    fn every_shader_validates() {
        let mut n = 0;
        for stage in super::stages() {
            for src in [super::compose_plain(stage), super::compose(stage)] {
                if let Err(e) = super::super::kernel::validate_source(stage, &src) {
                    panic!("{stage}: {e}");
                }
            }
            n += 1;
        }
        println!("{n} shaders valid");
    }
}
