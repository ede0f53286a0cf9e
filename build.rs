//! Finds every WGSL file under shaders/ so the program embeds them without a hand-kept list,
//! and writes the WGSL twin of every `shared_struct!` declared in src/ (gpu::shared_struct).

use std::path::Path;

fn collect(dir: &Path, root: &Path, out: &mut Vec<(String, String)>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("reading {}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            collect(&p, root, out);
        } else if p.extension().is_some_and(|e| e == "wgsl") {
            let name = p
                .strip_prefix(root)
                .unwrap()
                .with_extension("")
                .to_string_lossy()
                .replace('\\', "/");
            out.push((
                name,
                p.canonicalize().unwrap().to_string_lossy().into_owned(),
            ));
        }
    }
}

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("shaders");
    println!("cargo:rerun-if-changed=shaders");
    let mut found = Vec::new();
    collect(&root, &root, &mut found);
    let mut code = String::from("&[\n");
    for (name, path) in &found {
        code += &format!("    ({name:?}, include_str!({path:?})),\n");
    }
    code += "]\n";
    let out_dir = std::env::var("OUT_DIR").unwrap();
    std::fs::write(Path::new(&out_dir).join("shader_sources.rs"), code).unwrap();

    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    println!("cargo:rerun-if-changed=src");
    let mut rust = Vec::new();
    collect_rust(&src, &mut rust);
    let mut wgsl = String::new();
    for path in &rust {
        let text = std::fs::read_to_string(path).unwrap();
        let shown = path
            .strip_prefix(env!("CARGO_MANIFEST_DIR"))
            .unwrap_or(path);
        wgsl += &shared_structs(&text, shown);
    }
    std::fs::write(Path::new(&out_dir).join("shared_structs.wgsl"), wgsl).unwrap();
}

fn collect_rust(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            collect_rust(&p, out);
        } else if p.extension().is_some_and(|e| e == "rs") {
            out.push(p);
        }
    }
}

/// The WGSL of every `shared_struct! { pub struct Name as "Wgsl" { pub f: T, ... } }` in a
/// Rust source: one `pub field: type,` per line, `///` comments kept as `//` comments.
fn shared_structs(text: &str, path: &Path) -> String {
    let mut out = String::new();
    let mut lines = text.lines();
    while let Some(line) = lines.next() {
        if !matches!(line.trim(), "shared_struct! {" | "crate::shared_struct! {") {
            continue;
        }
        let mut docs = Vec::new();
        for line in lines.by_ref() {
            let t = line.trim();
            if let Some(d) = t.strip_prefix("///") {
                docs.push(d.trim().to_owned());
                continue;
            }
            if let Some(rest) = t.strip_prefix("pub struct ") {
                let name = rest.split('"').nth(1).unwrap_or_else(|| {
                    panic!(
                        "{}: shared_struct needs `as \"WgslName\"`: {t}",
                        path.display()
                    )
                });
                let from = format!("declared in {}", path.display());
                docs.push(from);
                out += &format!("// {}\n", docs.join(" "));
                out += &format!("struct {name} {{\n");
                docs.clear();
                break;
            }
            if t.starts_with("#[") || t.is_empty() {
                continue;
            }
            panic!("{}: unexpected line before the struct: {t}", path.display());
        }
        for line in lines.by_ref() {
            let t = line.trim();
            if t == "}" {
                out += "}\n\n";
                break;
            }
            if let Some(d) = t.strip_prefix("///") {
                docs.push(d.trim().to_owned());
                continue;
            }
            let field = t
                .strip_prefix("pub ")
                .and_then(|f| f.strip_suffix(','))
                .unwrap_or_else(|| {
                    panic!(
                        "{}: a shared_struct field is `pub name: type,` on one line: {t}",
                        path.display()
                    )
                });
            let (name, ty) = field.split_once(':').unwrap();
            for d in docs.drain(..) {
                out += &format!("    // {d}\n");
            }
            out += &format!("    {}: {},\n", name.trim(), wgsl_type(ty.trim(), path));
        }
    }
    out
}

fn wgsl_type(rust: &str, path: &Path) -> String {
    let scalar = |s: &str| match s {
        "f32" | "u32" | "i32" => s.to_owned(),
        _ => panic!(
            "{}: shared_struct field type {rust} has no WGSL twin",
            path.display()
        ),
    };
    if let Some(inner) = rust.strip_prefix('[').and_then(|r| r.strip_suffix(']')) {
        let (t, n) = inner.split_once(';').unwrap();
        let n: usize = n.trim().parse().unwrap();
        assert!(
            (2..=4).contains(&n),
            "{}: {rust}: vectors have 2 to 4 parts",
            path.display()
        );
        return format!("vec{n}<{}>", scalar(t.trim()));
    }
    scalar(rust)
}
