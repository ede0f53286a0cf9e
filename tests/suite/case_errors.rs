//! Every broken case file is refused by `ebweld check` with exit status 2 and a message that
//! names the key (each file's first line says which), never a panic.

use std::process::Command;

fn check(path: &std::path::Path) -> (i32, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_ebweld"))
        .arg("check")
        .arg(path)
        .output()
        .expect("run ebweld");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn broken_cases_are_refused_with_the_key_named() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/cases/broken");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    assert!(files.len() >= 50, "expected the whole set of broken cases");
    // Files that cannot carry a first line saying what they break.
    let named = [("empty.toml", "domain"), ("binary_garbage.toml", "case")];
    for f in files {
        let name = f.file_name().unwrap().to_string_lossy().into_owned();
        let text = String::from_utf8_lossy(&std::fs::read(&f).unwrap()).into_owned();
        let expect = named
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, k)| k.to_string())
            .or_else(|| {
                let l = text.lines().next()?;
                Some(l.strip_prefix("# expect: ")?.trim().to_owned())
            })
            .unwrap_or_else(|| panic!("{}: first line must be '# expect: KEY'", f.display()));
        let (code, err) = check(&f);
        println!(
            "{}: exit {code}: {}",
            f.file_name().unwrap().to_string_lossy(),
            err.trim()
        );
        assert_eq!(code, 2, "{}: exit status", f.display());
        assert!(!err.contains("panicked"), "{}: panicked", f.display());
        assert!(
            err.contains(&format!("{expect}:")),
            "{}: message does not name {expect}: {err}",
            f.display()
        );
        assert!(
            err.contains(".toml:"),
            "{}: no file and line in {err}",
            f.display()
        );
    }
}

#[test]
fn the_valid_base_case_passes() {
    let f = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/cases/valid_block.toml");
    let (code, err) = check(&f);
    assert_eq!(code, 0, "{err}");
}

#[test]
fn a_missing_file_is_bad_input_not_a_panic() {
    let (code, err) = check(std::path::Path::new("/nonexistent/case.toml"));
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("/nonexistent/case.toml"));
}
