//! Case files: parsing, validation, and the resolved [`Case`] the solver runs.

pub mod locate;
pub mod material;
mod refine_band;
mod resolved;
pub mod spec;
mod spec_beam;
mod spec_flow;
pub mod steps;
mod validate;
mod validate_cost;
mod validate_domain;
mod validate_material;

pub use material::Material;
pub use resolved::{cone_under_resolved, level_scale, RESOLVED_CONE_SPACINGS};
pub use spec::CaseFile;
pub use validate::{Body, Case};

use crate::error::{Error, Result};

/// Reads and validates a case file.
pub fn load(path: &str) -> Result<Case> {
    from_str(&read_text(path)?, path)
}

/// A case file's text. A file that cannot be read or is not UTF-8 text is bad input (exit 2),
/// named with the byte where the text breaks.
pub fn read_text(path: &str) -> Result<String> {
    let bytes = std::fs::read(path).map_err(|e| Error::Invalid {
        key: "case".into(),
        reason: format!("cannot read {path}: {e}"),
        line: None,
    })?;
    String::from_utf8(bytes).map_err(|e| {
        let at = e.utf8_error().valid_up_to();
        let text = String::from_utf8_lossy(&e.as_bytes()[..at]).into_owned();
        Error::Invalid {
            key: "case".into(),
            reason: format!("not a text file: invalid UTF-8 at byte {at}"),
            line: Some((path.to_owned(), locate::line_of_offset(&text, at))),
        }
    })
}

/// Parses and validates case text; `file` names it in messages.
pub fn from_str(text: &str, file: &str) -> Result<Case> {
    let spec = parse(text, file)?;
    validate::resolve(spec, text, file)
}

/// Parses case text into the file's structure (types and unknown keys checked, values not).
pub fn parse(text: &str, file: &str) -> Result<CaseFile> {
    let de = toml::Deserializer::parse(text).map_err(|e| toml_error(&e, "", text, file))?;
    serde_path_to_error::deserialize(de).map_err(|e| {
        let path = e.path().to_string();
        toml_error(e.inner(), &path, text, file)
    })
}

fn toml_error(e: &toml::de::Error, path: &str, text: &str, file: &str) -> Error {
    let line = e
        .span()
        .map(|s| locate::line_of_offset(text, s.start))
        .or_else(|| locate::line_of(text, path));
    let mut key = if path.is_empty() || path == "." {
        "case".to_owned()
    } else {
        path.to_owned()
    };
    let mut reason = e.message().trim().to_owned();
    // serde names a missing field in the message; put it in the key path instead.
    if let Some(f) = reason
        .strip_prefix("missing field `")
        .and_then(|r| r.strip_suffix('`'))
    {
        key = if key == "case" {
            f.to_owned()
        } else {
            format!("{key}.{f}")
        };
        reason = "missing: this key is required".to_owned();
    }
    Error::Invalid {
        key,
        reason,
        line: line.map(|l| (file.to_owned(), l)),
    }
}
