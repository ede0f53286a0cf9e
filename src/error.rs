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
    /// The simulation went numerically wrong: a non-finite value, a solve that did not
    /// converge, a step that collapsed. Boxed: it carries where and when.
    #[error("numerical failure: {0}")]
    Numerical(Box<NumericalFault>),
    /// SIGINT or SIGTERM: the run stopped after its current step, outputs written.
    #[error("interrupted at t = {time:.6e} s: {what}")]
    Interrupted { time: f64, what: String },
    #[error("{0}")]
    Other(String),
}

/// What went numerically wrong.
#[derive(Debug, Clone, PartialEq)]
pub enum FaultKind {
    /// a position, velocity, density, enthalpy or temperature is not a finite number (found by
    /// the heat step's reductions or the flow's audit)
    NotFinite,
    /// the heat solve stopped at its iteration limit above its tolerance
    SolveStalled { iterations: u32, residual: f32 },
    /// the nonlinear passes ran out with T(H) and the solved temperature `mismatch` K apart,
    /// over `limit`
    PicardStalled { mismatch: f32, limit: f32 },
    /// the `what` ("heat" or "flow") step fell to `dt`, below its floor (s)
    StepFloor {
        what: &'static str,
        dt: f64,
        floor: f64,
    },
}

impl fmt::Display for FaultKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FaultKind::NotFinite => write!(
                f,
                "a value (position, velocity, density, enthalpy or temperature) is not a finite \
                 number"
            ),
            FaultKind::SolveStalled {
                iterations,
                residual,
            } => write!(
                f,
                "the heat solve stopped at numerics.max_iterations = {iterations} with relative \
                 residual {residual:.3e} above numerics.tolerance; its largest residual is here"
            ),
            FaultKind::StepFloor { what, dt, floor } => write!(
                f,
                "the {what} step fell to {dt:.3e} s, below its floor {floor:.3e} s; the fastest \
                 or hottest particle is here"
            ),
            FaultKind::PicardStalled { mismatch, limit } => write!(
                f,
                "the nonlinear passes ran out (numerics.nonlinear_passes) with T(H) and the \
                 solved temperature {mismatch:.3e} K apart (over {limit} K); the hottest \
                 particle is here"
            ),
        }
    }
}

/// A numerical fault: what, the particle where it started, and when.
#[derive(Debug, Clone)]
pub struct NumericalFault {
    pub kind: FaultKind,
    /// the particle (input order) where it started, when one shows it
    pub particle: Option<usize>,
    /// its position (m)
    pub position: Option<[f64; 3]>,
    /// the particle described: body, position, phase, temperature, enthalpy
    pub described: String,
    /// simulated time (s)
    pub time: f64,
    pub steps: u64,
    pub heat_steps: u64,
    pub flow_steps: u64,
}

impl fmt::Display for NumericalFault {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}: {} (t = {:.6e} s, step {}, heat step {}, flow step {})",
            self.described, self.kind, self.time, self.steps, self.heat_steps, self.flow_steps
        )
    }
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
