//! summary.json
