//! The library's error type. Case errors name the key path and the reason, and the line where
//! the file gives one.

use std::fmt;

#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A case file value is missing, malformed or out of range.
    #[error("{}", fmt_invalid(key, reason, line))]
    Invalid {
        key: String,
        reason: String,
        /// (file, 1-based line)
        line: Option<(String, usize)>,
    },
    /// Several case errors, reported together.
    #[error("{}", .0.iter().map(|e| e.to_string()).collect::<Vec<_>>().join("\n"))]
    Many(Vec<Error>),
    #[error("{path}: {source}")]
    Io {
        path: String,
        source: std::io::Error,
    },
    #[error("GPU: {0}")]
    Gpu(String),
    /// The simulation went numerically wrong: a non-finite value, a particle out of the
    /// domain, a solve that did not converge.
    #[error("numerical failure: {0}")]
    Numerical(String),
    /// SIGINT or SIGTERM: the run stopped after its current step, outputs written.
    #[error("interrupted at t = {time:.6e} s: {what}")]
    Interrupted { time: f64, what: String },
    #[error("{0}")]
    Other(String),
}

fn fmt_invalid(key: &str, reason: &str, line: &Option<(String, usize)>) -> String {
    match line {
        Some((file, l)) => format!("{file}:{l}: {key}: {reason}"),
        None => format!("{key}: {reason}"),
    }
}

impl Error {
    pub fn invalid(key: impl Into<String>, reason: impl fmt::Display) -> Error {
        Error::Invalid {
            key: key.into(),
            reason: reason.to_string(),
            line: None,
        }
    }

    /// Exit status for the CLI: 2 bad input, 3 a numerical fault, 4 the GPU device (none, out
    /// of memory, a limit, lost), 130 interrupted, 1 anything else (an output that could not be
    /// written).
    pub fn exit_code(&self) -> i32 {
        match self {
            Error::Invalid { .. } | Error::Many(_) => 2,
            Error::Numerical(_) => 3,
            Error::Gpu(_) => 4,
            Error::Interrupted { .. } => 130,
            _ => 1,
        }
    }
}

pub type Result<T> = std::result::Result<T, Error>;
