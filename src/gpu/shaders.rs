//! Every WGSL source of the program, and the one place they are composed.
//!
//! A stage file may start with lines `#import NAME`; each pulls in `shaders/shared/NAME.wgsl`
//! once, in the order written (shared files may import others). The composer also prepends the
//! constants that Rust and WGSL must agree on, so they are written only here.

use super::dispatch::{REDUCE_SPAN, REDUCE_WORKGROUP_SIZE, WORKGROUP_SIZE};

macro_rules! sources {
    ($($name:literal),* $(,)?) => {
        &[$(($name, include_str!(concat!("../../shaders/", $name, ".wgsl")))),*]
    };
}

/// (name, source) of every stage and shared file; names are paths under `shaders/`.
pub const SOURCES: &[(&str, &str)] = sources![
    "shared/params",
    "shared/index",
    "shared/cells",
    "shared/kernel",
    "shared/scan",
    "shared/chunk",
    "shared/flags",
    "shared/material",
    "shared/reduce",
    "shared/fold",
    "shared/kahan",
    "shared/cone",
    "shared/heat",
    "shared/solver",
    "shared/correction",
    "shared/flow",
    "scan_blocks",
    "scan_add",
    "cells_count",
    "cells_scatter",
    "cells_sort_within",
    "gather",
    "neighbours",
    "density_list",
    "probes",
    "slice",
    "heat_moments",
    "heat_geometry",
    "heat_state",
    "heat_coefficients",
    "beam_share",
    "heat_ledger",
    "heat_update",
    "heat_exchange",
    "heat_error",
    "heat_finish",
    "audit",
    "cg_init",
    "cg_reduce",
    "cg_spmv",
    "cg_dot",
    "cg_update",
    "cg_direction",
    "jacobi_sweep",
    "jacobi_norm",
    "phase",
    "flow_eos",
    "flow_density",
    "flow_forces",
    "flow_wall_pressure",
    "flow_near",
    "flow_mark",
    "flow_scatter",
    "flow_dt",
    "flow_clock",
    "flow_predict",
    "flow_correct",
];

fn source(name: &str) -> Option<&'static str> {
    SOURCES.iter().find(|(n, _)| *n == name).map(|(_, s)| *s)
}

/// The full WGSL text of a stage, with its imports resolved.
pub fn compose(stage: &str) -> String {
    let mut out = format!(
        "// composed by ebweld from shaders/{stage}.wgsl\nconst WG: u32 = {WORKGROUP_SIZE}u;\nconst RWG: u32 = {REDUCE_WORKGROUP_SIZE}u;\nconst RSPAN: u32 = {REDUCE_SPAN}u;\n"
    );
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
    /// Every stage composes, parses and validates (naga), without a device.
    #[test]
    fn every_shader_validates() {
        let mut n = 0;
        for stage in super::stages() {
            if let Err(e) = super::super::kernel::parse_and_validate(stage) {
                panic!("{stage}: {e}");
            }
            n += 1;
        }
        println!("{n} shaders valid");
    }
}
