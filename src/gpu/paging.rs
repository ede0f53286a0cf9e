//! Per-particle arrays past one storage binding: each 16-byte per-particle array (and the
//! reorder's word arrays) is bound as two ranges of its buffer, `X` over its first
//! `PAGE_SPLIT` bytes and `X_hi` over the rest, so that an adapter whose bindings stop at
//! 128 MiB (lavapipe) holds 2 x 8,388,608 particles. The shaders name the array as before; the
//! composer (`shaders::compose`) declares `X_hi`, writes the accessors `X_at(i)` and `X_put(i,
//! v)`, and rewrites every `X[...]` of the stage into them. `Kernel::bind` binds the two
//! ranges from the one buffer the resource pool names `X`. That form is compiled only for a
//! kernel given a buffer past one binding; every other kernel runs its plain form, indexing
//! each array directly as written.

/// The arrays bound in two ranges: every per-particle array of 16-byte elements (the widest,
/// sizes.rs) and the reorder's source and destination words (gather.wgsl).
pub const PAGED: &[&str] = &[
    "pos",
    "vel",
    "thermal",
    "system",
    "acc",
    "wall_vel",
    "vel0",
    "slice_fields",
    "pos0",
    "normal_raw",
    "normal",
    "corr",
    "acc0",
    "pos_build",
    "src",
    "dst",
];

/// Where a paged array's second range starts (bytes): the most one binding holds, down to a
/// multiple of the storage offset alignment.
pub fn split_bytes(limits: &wgpu::Limits) -> u64 {
    let align = u64::from(limits.min_storage_buffer_offset_alignment).max(16);
    limits.max_storage_buffer_binding_size / align * align
}

/// The most bytes a paged array may hold: its two ranges, within one buffer.
pub fn capacity_bytes(limits: &wgpu::Limits) -> u64 {
    (2 * split_bytes(limits)).min(limits.max_buffer_size)
}

/// The binding number of `X_hi`: the same group, this far past `X`'s own.
pub const HI_BINDING_OFFSET: u32 = 100;

/// Whether `name` is the second range of a paged array, and of which.
pub fn base_of_hi(name: &str) -> Option<&'static str> {
    let base = name.strip_suffix("_hi")?;
    PAGED.iter().find(|p| **p == base).copied()
}

struct Declared {
    name: &'static str,
    group: u32,
    binding: u32,
    access: String,
    element: String,
}

/// The element size in bytes of the WGSL types the paged arrays have.
fn element_bytes(ty: &str) -> u32 {
    match ty {
        "vec4<f32>" | "vec4<u32>" => 16,
        "vec2<f32>" => 8,
        "u32" | "f32" | "i32" => 4,
        other => panic!("paged array of unknown element type {other}"),
    }
}

/// `@group(G) @binding(B) var<storage, ACCESS> NAME: array<T>;` of a paged name, parsed.
fn declaration(line: &str) -> Option<Declared> {
    let l = line.trim();
    let rest = l.strip_prefix("@group(")?;
    let (g, rest) = rest.split_once(')')?;
    let rest = rest.trim().strip_prefix("@binding(")?;
    let (b, rest) = rest.split_once(')')?;
    let rest = rest.trim().strip_prefix("var<storage,")?;
    let (access, rest) = rest.split_once('>')?;
    let (name, ty) = rest.split_once(':')?;
    let name = PAGED.iter().find(|p| **p == name.trim())?;
    let ty = ty.trim().strip_prefix("array<")?.strip_suffix(">;")?;
    Some(Declared {
        name,
        group: g.trim().parse().ok()?,
        binding: b.trim().parse().ok()?,
        access: access.trim().to_owned(),
        element: ty.trim().to_owned(),
    })
}

fn is_ident(c: u8) -> bool {
    c.is_ascii_alphanumeric() || c == b'_'
}

/// The index of the `]` that closes the `[` at `open`.
fn closing(s: &[u8], open: usize) -> usize {
    let mut depth = 0;
    for (k, &c) in s.iter().enumerate().skip(open) {
        match c {
            b'[' | b'(' => depth += 1,
            b']' | b')' => {
                depth -= 1;
                if depth == 0 {
                    return k;
                }
            }
            _ => {}
        }
    }
    panic!("unclosed [ in {}", String::from_utf8_lossy(s));
}

/// One line's code (no comment) with every `name[e]` of a paged name rewritten: a statement
/// `name[e] = v;` (or `name[e].c = v;`) into `name_put`, every other use into `name_at(e)`.
fn rewrite_code(code: &str, names: &[&str]) -> String {
    let mut s = code.to_owned();
    'again: loop {
        let b = s.as_bytes();
        for name in names {
            let pat = format!("{name}[");
            let mut from = 0;
            while let Some(k) = s[from..].find(&pat).map(|k| k + from) {
                let before_ok = k == 0 || !(is_ident(b[k - 1]) || b[k - 1] == b'.');
                if !before_ok {
                    from = k + pat.len();
                    continue;
                }
                let open = k + name.len();
                let close = closing(b, open);
                let index = &s[open + 1..close];
                let after = &s[close + 1..];
                // A component written: `.c = v;`.
                let (component, tail) = match after.trim_start().strip_prefix('.') {
                    Some(t) => {
                        let n = t.bytes().take_while(|c| c.is_ascii_alphabetic()).count();
                        (Some(&t[..n]), &t[n..])
                    }
                    None => (None, after),
                };
                let t = tail.trim_start();
                let assigned = t.starts_with('=') && !t.starts_with("==");
                let head = &s[..k];
                let out = if assigned && head.trim().is_empty() {
                    let value = t[1..].trim().trim_end_matches(';').trim();
                    match component {
                        None => format!("{head}{name}_put({index}, {value});"),
                        Some(c) => format!(
                            "{head}{{ var paged_value = {name}_at({index}); paged_value.{c} = \
                             {value}; {name}_put({index}, paged_value); }}"
                        ),
                    }
                } else {
                    format!("{head}{name}_at({index}){after}")
                };
                s = out;
                continue 'again;
            }
        }
        return s;
    }
}

/// The composed stage with its paged arrays split in two ranges (see the module's comment);
/// a stage that declares none is returned as it is.
pub fn split(src: &str) -> String {
    let declared: Vec<Declared> = src.lines().filter_map(declaration).collect();
    if declared.is_empty() {
        return src.to_owned();
    }
    let names: Vec<&str> = declared.iter().map(|d| d.name).collect();
    let mut out = String::with_capacity(src.len() * 2);
    for line in src.lines() {
        if declaration(line).is_some() {
            out.push_str(line);
        } else {
            let (code, comment) = match line.find("//") {
                Some(k) => line.split_at(k),
                None => (line, ""),
            };
            out.push_str(&rewrite_code(code, &names));
            out.push_str(comment);
        }
        out.push('\n');
    }
    out.push_str(
        "\n// Paged per-particle arrays (gpu::paging): the first PAGE_SPLIT bytes, then the rest.\n\
         override PAGE_SPLIT: u32 = 134217728u;\n",
    );
    for d in &declared {
        let (n, t) = (d.name, &d.element);
        let split = format!("(PAGE_SPLIT / {}u)", element_bytes(t));
        out.push_str(&format!(
            "@group({}) @binding({}) var<storage, {}> {n}_hi: array<{t}>;\n\
             fn {n}_at(i: u32) -> {t} {{\n    if (i < {split}) {{\n        return {n}[i];\n    }}\n    \
             return {n}_hi[i - {split}];\n}}\n",
            d.group,
            d.binding + HI_BINDING_OFFSET,
            d.access,
        ));
        if d.access == "read_write" {
            out.push_str(&format!(
                "fn {n}_put(i: u32, v: {t}) {{\n    if (i < {split}) {{\n        {n}[i] = v;\n    \
                 }} else {{\n        {n}_hi[i - {split}] = v;\n    }}\n}}\n"
            ));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_and_writes_become_accessors() {
        let names = ["pos", "vel"];
        assert_eq!(
            rewrite_code("    let p = pos[perm[i]].xyz + vel[j].w;", &names),
            "    let p = pos_at(perm[i]).xyz + vel_at(j).w;"
        );
        assert_eq!(
            rewrite_code("    pos[i] = vec4<f32>(r, pos[i].w);", &names),
            "    pos_put(i, vec4<f32>(r, pos_at(i).w));"
        );
        assert_eq!(
            rewrite_code("    vel[i].w = summed_density(i);", &names),
            "    { var paged_value = vel_at(i); paged_value.w = summed_density(i); \
             vel_put(i, paged_value); }"
        );
        // Other names that end or start like a paged one are left alone.
        assert_eq!(
            rewrite_code("    let a = xpos[i] + s.pos[i] + pos_build2[k];", &names),
            "    let a = xpos[i] + s.pos[i] + pos_build2[k];"
        );
        assert_eq!(
            rewrite_code("    if (pos[i].x == 0.0) {", &names),
            "    if (pos_at(i).x == 0.0) {"
        );
    }
}
