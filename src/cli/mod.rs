//! The command-line front end's commands, one module per group; `main.rs` parses and
//! dispatches.

pub mod inspect;
pub mod run;
pub mod studies;
